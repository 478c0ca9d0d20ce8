// Owned and ghost rows (Particles: n_owned <= n_total) and the serial domain. A block cut
// in two: the left part owned, the right part's particles near the cut appended as ghost
// rows. The neighbour list has rows for the owned particles only and lists ghosts as
// their neighbours; both pair passes then give every owned particle what the whole block
// gives it, and the integrator leaves the ghost rows alone.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/integrator.hpp"
#include "stages/pair_pass_momentum.hpp"
#include "stages/pair_pass_rates.hpp"
#include "stages/pair_terms.hpp"

namespace sphfrac {
namespace {

using HostParticles = Particles<Kokkos::HostSpace, 2>;
constexpr double dp = 1e-3, rho0 = 1600.0, p_wave_modulus = 6e9;

// A jittered block with random velocities and pair-term rows (every field a pair pass reads).
HostParticles random_block() {
  auto p = testing::square_lattice(24, 16, dp, 1.3, rho0);
  testing::jitter(p, 0.3 * dp, 3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < p.n_owned; ++k) {
    for (int d = 0; d < 2; ++d) p.v(k, d) = 0.2 * u(rng);
    p.rho(k) = rho0 * (1.0 + 0.05 * u(rng));
    Sym3 s, r;
    s.xx = 2e7 * u(rng), s.yy = 2e7 * u(rng), s.xy = 2e7 * u(rng), s.zz = 2e7 * u(rng);
    r.xx = 3e-3 * u(rng), r.yy = 3e-3 * u(rng), r.xy = 3e-3 * u(rng);
    store_pair_terms<2>(p, k, s, r, p_wave_modulus);
  }
  return p;
}

// The owned rows (x < cut) followed by ghost copies of the particles beyond the cut that
// lie within reach of it.
HostParticles split_at(const HostParticles& all, double cut, double reach, std::vector<int>& source_row) {
  std::vector<int> owned, ghosts;
  for (int k = 0; k < all.n_owned; ++k) {
    if (all.x(k, 0) < cut) owned.push_back(k);
    else if (all.x(k, 0) < cut + reach) ghosts.push_back(k);
  }
  source_row = owned;
  source_row.insert(source_row.end(), ghosts.begin(), ghosts.end());
  HostParticles out(static_cast<int>(source_row.size()));
  out.n_owned = static_cast<int>(owned.size());
  all.for_each_field_with(out, [&](const FieldInfo&, auto& from, auto& to) {
    const size_t row = from.span() / all.n_total;
    for (size_t i = 0; i < source_row.size(); ++i)
      for (size_t c = 0; c < row; ++c) to.data()[i * row + c] = from.data()[source_row[i] * row + c];
  });
  return out;
}

template <class ExecSpace>
class OwnedAndGhostRows : public ::testing::Test {};
TYPED_TEST_SUITE(OwnedAndGhostRows, testing::Backends, testing::BackendName);

TYPED_TEST(OwnedAndGhostRows, GhostsAreNeighboursWithoutRowsAndOwnedResultsMatchTheWholeBlock) {
  using Mem = typename TypeParam::memory_space;
  SphNumerics num;
  const auto whole_host = random_block();
  const double skin = 0.2 * dp, reach = 2.0 * 1.3 * dp + skin;
  std::vector<int> source_row;
  const auto part_host = split_at(whole_host, 11.5 * dp, reach, source_row);
  ASSERT_GT(part_host.n_total - part_host.n_owned, 30);

  auto run = [&](const HostParticles& host) {
    auto p = create_device_copy<Mem>(host);
    NeighborBuilder<TypeParam, 2> builder(p.n_total, 2.0, skin, Kokkos::View<Segment*, Mem>());
    builder.build(p);
    compute_rates(TypeParam(), p, builder.list(), num, CubicSpline<2>{});
    compute_accelerations(TypeParam(), p, builder.list(), num, CubicSpline<2>{});
    kick<TypeParam, 2>(TypeParam(), p, 1e-7);
    drift<TypeParam, 2>(TypeParam(), p, 1e-7);
    return create_host_copy(p);
  };
  const auto whole = run(whole_host);
  const auto part = run(part_host);

  // Rows for the owned particles only; some owned particle lists a ghost.
  EXPECT_EQ(part.n_owned, part_host.n_owned);
  EXPECT_EQ(part.n_total, part_host.n_total);
  int ghost_neighbours = 0;
  {
    auto p = create_device_copy<Mem>(part_host);
    NeighborBuilder<TypeParam, 2> builder(p.n_total, 2.0, skin, Kokkos::View<Segment*, Mem>());
    builder.build(p);
    auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().offsets);
    auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().neighbors);
    for (int k = 0; k < offsets(part.n_owned); ++k) ghost_neighbours += neighbors(k) >= part.n_owned;
    EXPECT_EQ(builder.list().total, offsets(part.n_owned)) << "ghost rows must have empty lists";
  }
  EXPECT_GT(ghost_neighbours, 30);

  double worst = 0.0;
  for (int i = 0; i < part.n_owned; ++i) {
    const int w = source_row[i];
    for (int d = 0; d < 2; ++d) {
      worst = std::max(worst, std::abs(part.a(i, d) - whole.a(w, d)) / (std::abs(whole.a(w, d)) + 1.0));
      EXPECT_NEAR(part.x(i, d), whole.x(w, d), 1e-18) << "owned particle " << i;
      for (int e = 0; e < 2; ++e)
        EXPECT_NEAR(part.grad_v(i, d, e), whole.grad_v(w, d, e), 1e-9 * (std::abs(whole.grad_v(w, d, e)) + 1.0));
    }
    EXPECT_NEAR(part.drho(i), whole.drho(w), 1e-9 * (std::abs(whole.drho(w)) + 1.0));
  }
  EXPECT_LT(worst, 1e-12) << "owned accelerations differ from the whole block's";
  // The integrator moved no ghost.
  for (int i = part.n_owned; i < part.n_total; ++i)
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(part.x(i, d), part_host.x(i, d)) << "ghost " << i << " moved";
      EXPECT_EQ(part.v(i, d), part_host.v(i, d)) << "ghost " << i << " kicked";
    }
}

TEST(SerialDomain, OwnsEverythingAndReducesToTheLocalValue) {
  DomainBounds<2> box{{-1.0, -2.0}, {3.0, 4.0}};
  const SerialDomain<Kokkos::DefaultHostExecutionSpace, 2> domain(box);
  EXPECT_EQ(domain.ranks(), 1);
  EXPECT_EQ(domain.rank(), 0);
  EXPECT_EQ(domain.local_box().lo[1], -2.0);
  EXPECT_EQ(domain.local_box().hi[0], 3.0);
  EXPECT_EQ(domain.global_min(2.5), 2.5);
  EXPECT_EQ(domain.global_max(-1.5), -1.5);
  EXPECT_EQ(domain.global_sum(7L), 7L);
  HostParticles owned_only(4);
  EXPECT_NO_THROW(domain.exchange_halo(owned_only));
  HostParticles with_ghosts(4);
  with_ghosts.n_owned = 3;  // one ghost row the domain did not make
  EXPECT_THROW(domain.exchange_halo(with_ghosts), std::logic_error);
  // An axis the run does not have cannot wrap.
  EXPECT_THROW((SerialDomain<Kokkos::DefaultHostExecutionSpace, 2>(box, Periodicity().along(2, 0.0, 1.0))),
               std::invalid_argument);
}

}  // namespace
}  // namespace sphfrac
