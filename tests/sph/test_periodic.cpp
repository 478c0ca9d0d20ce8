// Periodic axes in the domain: ghost rows are the images of the particles near a periodic
// face. Checked against a brute-force minimum-image search, by translation invariance, by
// a uniformly stressed periodic lattice that must stay at rest, by the frequency of a
// standing P-wave, and by a bit-identical restart.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "backends.hpp"
#include "field_values.hpp"
#include "lattice.hpp"
#include "solver.hpp"
#include "standing_wave.hpp"

namespace sphfrac {
namespace {

using HostParticles = Particles<Kokkos::HostSpace, 2>;
constexpr double dp = 1e-3, rho0 = 1600.0, young = 5.96e9, poisson = 0.2, kappa = 2.0;

// nx x ny particles at ((i + 1/2) dp, (j + 1/2) dp): the periods [0, nx dp) x [0, ny dp).
HostParticles cell_centred_lattice(int nx, int ny) { return testing::square_lattice(nx, ny, dp, 1.3, rho0, 0.5 * dp, 0.5 * dp); }

Periodicity periodic_box(int nx, int ny, bool x, bool y) {
  Periodicity p;
  if (x) p.along(0, 0.0, nx * dp);
  if (y) p.along(1, 0.0, ny * dp);
  return p;
}

SolverConfig elastic_config(const Periodicity& periodicity) {
  SolverConfig c;
  c.material.elastic = ElasticModuli::from_young_poisson(young, poisson);
  c.material.density0_kg_m3 = rho0;
  c.skin_m = 0.13 * dp;
  c.periodicity = periodicity;
  return c;
}

// Largest magnitude in the owned rows of a field.
template <class View>
double max_magnitude(const HostParticles& p, const View& v) {
  const size_t columns = v.span() / v.extent(0);
  double m = 0.0;
  for (size_t k = 0; k < p.n_owned * columns; ++k) m = std::max(m, std::abs(v.data()[k]));
  return m;
}

// Largest |a - b| over the owned rows, matched by id, relative to the largest |a|, of
// every column of one field.
template <class View>
double relative_difference(const HostParticles& a, const View& va, const HostParticles& b, const View& vb) {
  const auto row_b = testing::rows_by_id(b);
  const size_t columns = va.span() / va.extent(0);
  double worst = 0.0;
  for (int i = 0; i < a.n_owned; ++i) {
    const int j = row_b.at(a.id(i));
    for (size_t c = 0; c < columns; ++c)
      worst = std::max(worst, std::abs(va.data()[i * columns + c] - vb.data()[j * columns + c]));
  }
  const double scale = max_magnitude(a, va);
  return scale > 0.0 ? worst / scale : worst;
}

template <class ExecSpace>
class Periodic : public ::testing::Test {};
TYPED_TEST_SUITE(Periodic, testing::Backends, testing::BackendName);

// (1) A jittered lattice periodic along x, and along x and y: every owned particle's
// neighbours (ghosts counted as their owners) are exactly the brute-force minimum-image
// set, none twice; ghosts have no list and are evaluated at the owned row; a ghost row
// holds its owner's halo fields, positions shifted by whole periods, and none of its
// other fields.
TYPED_TEST(Periodic, NeighboursAreTheMinimumImageSet) {
  using Mem = typename TypeParam::memory_space;
  const int nx = 20, ny = 12;
  const double skin = 0.2 * dp;
  for (const bool y_periodic : {false, true}) {
    SCOPED_TRACE(y_periodic ? "periodic in x and y" : "periodic in x");
    auto host = cell_centred_lattice(nx, ny);
    testing::jitter(host, 0.45 * dp, 7);  // some particles start outside the period: wrapped
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.9, 1.1);
    for (int k = 0; k < host.n_owned; ++k) {
      host.rho(k) = rho0 * u(rng);
      host.a(k, 0) = u(rng);  // not a halo field: ghosts must not get it
    }
    const Periodicity periodicity = periodic_box(nx, ny, true, y_periodic);
    SerialDomain<TypeParam, 2> domain(DomainBounds<2>{{-1.0, -1.0}, {1.0, 1.0}}, periodicity);
    auto p = create_device_copy<Mem>(host);
    NeighborBuilder<TypeParam, 2> builder(p.n_owned, kappa, skin, Kokkos::View<Segment*, Mem>());
    const double reach = builder.cell_size(p, domain);
    domain.update_ghosts(p, reach);
    builder.build(p, domain);
    const auto wrapped = create_host_copy(p);
    ASSERT_EQ(wrapped.n_owned, host.n_owned);
    ASSERT_GT(wrapped.n_total, wrapped.n_owned);

    const double period[2] = {nx * dp, ny * dp};
    const bool periodic[2] = {true, y_periodic};
    const auto owner_row = testing::rows_by_id(wrapped);
    int corner_images = 0;
    for (int g = wrapped.n_owned; g < wrapped.n_total; ++g) {
      const int o = owner_row.at(wrapped.id(g));
      int shifted_axes = 0;
      for (int d = 0; d < 2; ++d) {
        const double periods = (wrapped.x(g, d) - wrapped.x(o, d)) / period[d];
        EXPECT_NEAR(periods, std::round(periods), 1e-9) << "ghost " << g;
        EXPECT_NEAR(wrapped.x_initial(g, d) - wrapped.x_initial(o, d), std::round(periods) * period[d], 1e-12);
        shifted_axes += std::round(periods) != 0.0;
        EXPECT_TRUE(periodic[d] || std::round(periods) == 0.0);
      }
      EXPECT_GE(shifted_axes, 1);
      corner_images += shifted_axes == 2;
      EXPECT_EQ(wrapped.rho(g), wrapped.rho(o));
      EXPECT_EQ(wrapped.h(g), wrapped.h(o));
      EXPECT_EQ(wrapped.a(g, 0), 0.0) << "a non-halo field reached a ghost";
    }
    EXPECT_EQ(corner_images > 0, y_periodic);
    for (int i = 0; i < wrapped.n_owned; ++i)
      for (int d = 0; d < 2; ++d)
        if (periodic[d]) {
          EXPECT_GE(wrapped.x(i, d), 0.0);
          EXPECT_LT(wrapped.x(i, d), period[d]);
        }

    std::set<std::pair<int, int>> expected, listed;
    for (int i = 0; i < wrapped.n_owned; ++i)
      for (int j = 0; j < wrapped.n_owned; ++j) {
        if (i == j) continue;
        double r2 = 0.0;
        for (int d = 0; d < 2; ++d) {
          double dx = wrapped.x(i, d) - wrapped.x(j, d);
          if (periodic[d]) dx -= period[d] * std::round(dx / period[d]);
          r2 += dx * dx;
        }
        const double pair_reach = kappa * 0.5 * (wrapped.h(i) + wrapped.h(j)) + skin;
        if (r2 < pair_reach * pair_reach) expected.insert({wrapped.id(i), wrapped.id(j)});
      }
    const auto& list = builder.list();
    auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
    auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbors);
    auto reverse = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.reverse);
    EXPECT_EQ(list.total, offsets(wrapped.n_owned)) << "ghost rows must have empty lists";
    int through_images = 0;
    for (int i = 0; i < wrapped.n_owned; ++i)
      for (int k = offsets(i); k < offsets(i + 1); ++k) {
        const int j = neighbors(k);
        EXPECT_TRUE(listed.insert({wrapped.id(i), wrapped.id(j)}).second) << "pair listed twice";
        if (j >= wrapped.n_owned) {
          ++through_images;
          EXPECT_EQ(reverse(k), -1);
        }
      }
    EXPECT_GT(through_images, 2 * nx);
    EXPECT_EQ(listed, expected);
  }
}

// The halo exchange of a set of fields (every halo field at a rebuild, or what one stage
// changed: field_halo_drifted, ...) copies exactly the fields flagged so from each ghost's
// owner (x and x_initial shifted by the image's period) and leaves every other field of
// the ghost rows alone; the registry decides, so a field added there is covered here.
template <class ExecSpace, unsigned Fields>
void expect_exchange_copies_exactly_its_fields() {
  using Mem = typename ExecSpace::memory_space;
  const int nx = 16, ny = 8;
  const double period = nx * dp;
  const auto lattice = cell_centred_lattice(nx, ny);
  HostParticles host(lattice.n_owned);
  testing::fill_every_field(host);  // distinct values everywhere...
  for (int k = 0; k < host.n_owned; ++k) {  // ...except where the images are decided
    host.h(k) = lattice.h(k);
    for (int d = 0; d < 2; ++d) host.x(k, d) = lattice.x(k, d);
  }
  SerialDomain<ExecSpace, 2> domain(DomainBounds<2>{{-1.0, -1.0}, {1.0, 1.0}}, periodic_box(nx, ny, true, false));
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<ExecSpace, 2> builder(p.n_owned, kappa, 0.2 * dp, Kokkos::View<Segment*, Mem>());
  domain.update_ghosts(p, builder.cell_size(p, domain));
  ASSERT_GT(domain.ghosts(), 2 * ny);
  // Each ghost's owner, by the ids the images got; then new owned values (positions and h
  // kept, ids too), and one exchange.
  const auto imaged = create_host_copy(p);
  const auto owner_row = testing::rows_by_id(imaged);
  auto before = create_host_copy(p);
  before.for_each_field([&](const FieldInfo& info, auto& v) {
    if (std::string(info.name) == "x" || std::string(info.name) == "h") return;
    const size_t row = v.span() / v.extent(0);
    for (size_t k = 0; k < before.n_owned * row; ++k) v.data()[k] += 7;
  });
  copy_fields(p, before);
  domain.template exchange_halo<Fields>(p);
  const auto after = create_host_copy(p);
  int checked = 0, copied = 0;
  after.for_each_field_with(before, [&](const FieldInfo& info, auto& now, auto& was) {
    const size_t row = now.span() / now.extent(0);
    const bool position = std::string(info.name) == "x" || std::string(info.name) == "x_initial";
    for (int g = after.n_owned; g < after.n_total; ++g) {
      const int o = owner_row.at(imaged.id(g));
      for (size_t c = 0; c < row; ++c) {
        const double ghost = now.data()[g * row + c];
        if (!info.has(Fields)) {
          EXPECT_EQ(ghost, was.data()[g * row + c]) << info.name << ": not in the set, but the exchange wrote it";
        } else if (position && c == 0) {
          const double owner = now.data()[o * row + c];
          EXPECT_TRUE(ghost == owner + period || ghost == owner - period) << info.name << " of ghost " << g;
          ++copied;
        } else {
          EXPECT_EQ(ghost, now.data()[o * row + c]) << info.name << " of ghost " << g;
          ++copied;
        }
        ++checked;
      }
    }
  });
  EXPECT_GT(checked, domain.ghosts() * HostParticles::field_count);
  EXPECT_GE(copied, domain.ghosts()) << "the set copies no field";
}

TYPED_TEST(Periodic, HaloExchangeCopiesExactlyTheHaloFields) {
  expect_exchange_copies_exactly_its_fields<TypeParam, field_halo>();
  expect_exchange_copies_exactly_its_fields<TypeParam, field_halo_drifted>();
  expect_exchange_copies_exactly_its_fields<TypeParam, field_halo_particle_pass>();
  expect_exchange_copies_exactly_its_fields<TypeParam, field_halo_platen_pass>();
}

// (1, 3-D) A jittered slab periodic along z only (the 3-D issue's geometry): the same
// minimum-image check on the 3-D list.
TYPED_TEST(Periodic, SlabPeriodicAlongZListsTheMinimumImageSet) {
  using Mem = typename TypeParam::memory_space;
  const int nx = 6, ny = 5, nz = 8;
  const double skin = 0.2 * dp, period = nz * dp;
  Particles<Kokkos::HostSpace, 3> host(nx * ny * nz);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-0.4 * dp, 0.4 * dp);
  for (int k = 0; k < host.n_owned; ++k) {
    const int c[3] = {k % nx, (k / nx) % ny, k / (nx * ny)};
    host.id(k) = k;
    for (int d = 0; d < 3; ++d) host.x(k, d) = (c[d] + 0.5) * dp + u(rng);
    host.h(k) = 1.3 * dp;
  }
  SerialDomain<TypeParam, 3> domain(DomainBounds<3>{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}},
                                    Periodicity().along(2, 0.0, period));
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<TypeParam, 3> builder(p.n_owned, kappa, skin, Kokkos::View<Segment*, Mem>());
  domain.update_ghosts(p, builder.cell_size(p, domain));
  builder.build(p, domain);
  const auto wrapped = create_host_copy(p);
  std::set<std::pair<int, int>> expected, listed;
  for (int i = 0; i < wrapped.n_owned; ++i)
    for (int j = 0; j < wrapped.n_owned; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        double dx = wrapped.x(i, d) - wrapped.x(j, d);
        if (d == 2) dx -= period * std::round(dx / period);
        r2 += dx * dx;
      }
      const double reach = kappa * 1.3 * dp + skin;
      if (i != j && r2 < reach * reach) expected.insert({wrapped.id(i), wrapped.id(j)});
    }
  auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().neighbors);
  int through_images = 0;
  for (int i = 0; i < wrapped.n_owned; ++i)
    for (int k = offsets(i); k < offsets(i + 1); ++k) {
      EXPECT_TRUE(listed.insert({wrapped.id(i), wrapped.id(neighbors(k))}).second) << "pair listed twice";
      through_images += neighbors(k) >= wrapped.n_owned;
    }
  EXPECT_GT(through_images, nx * ny);
  EXPECT_EQ(listed, expected);
}

// A jittered lattice periodic in x (free surfaces in y) with random velocities and
// stresses, one step of the full solver.
HostParticles randomised_strip(int nx, int ny) {
  auto p = cell_centred_lattice(nx, ny);
  testing::jitter(p, 0.2 * dp, 5);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < p.n_owned; ++k) {
    for (int d = 0; d < 2; ++d) p.v(k, d) = 0.5 * u(rng);
    for (int c = 0; c < 4; ++c) p.stress(k, c) = 2e6 * u(rng);
  }
  return p;
}

// (2) Shifting every particle by a non-lattice fraction of the period along the periodic
// axis (the solver wraps them) changes no particle's acceleration, rates, stress or
// displacement beyond round-off.
TYPED_TEST(Periodic, TranslationAlongThePeriodChangesNothing) {
  const int nx = 24, ny = 14;
  const auto initial = randomised_strip(nx, ny);
  auto shifted = randomised_strip(nx, ny);
  const double shift = 0.3719 * nx * dp;
  for (int k = 0; k < shifted.n_owned; ++k) shifted.x(k, 0) += shift;
  const SolverConfig config = elastic_config(periodic_box(nx, ny, true, false));
  auto run = [&](const HostParticles& start) {
    Solver<TypeParam, 2> solver(start, config);
    for (int n = 0; n < 3; ++n) solver.step();
    EXPECT_GT(solver.domain().ghosts(), 0);
    return create_host_copy(solver.particles());
  };
  const auto a = run(initial), b = run(shifted);
  auto displacement = [](const HostParticles& p) {
    Kokkos::View<double* [2], Kokkos::HostSpace> u("u", p.capacity());
    for (int i = 0; i < p.n_owned; ++i)
      for (int d = 0; d < 2; ++d) u(i, d) = p.x(i, d) - p.x_initial(i, d);
    return u;
  };
  // Displacements are small differences of positions: their round-off is that of the
  // positions, so they are measured against the period.
  const auto ua = displacement(a), ub = displacement(b);
  const double displacement_scale = nx * dp / max_magnitude(a, ua);
  const double errors[] = {relative_difference(a, a.a, b, b.a), relative_difference(a, a.grad_v, b, b.grad_v),
                           relative_difference(a, a.drho, b, b.drho), relative_difference(a, a.stress, b, b.stress),
                           relative_difference(a, a.v, b, b.v), relative_difference(a, ua, b, ub) / displacement_scale};
  const char* names[] = {"acceleration", "velocity gradient", "density rate", "stress", "velocity",
                         "displacement (relative to the period)"};
  for (int k = 0; k < 6; ++k) {
    EXPECT_LT(errors[k], 1e-12) << names[k];
    std::cout << "translation invariance: " << names[k] << " relative difference " << errors[k] << "\n";
  }
}

// (3) A uniformly stressed lattice periodic in x and y has no surface: every particle is
// at rest to round-off. The same block without periodic axes is pulled at its surface.
TYPED_TEST(Periodic, UniformlyStressedPeriodicLatticeIsInEquilibrium) {
  const int n = 16;
  auto host = cell_centred_lattice(n, n);
  for (int k = 0; k < host.n_owned; ++k) {
    host.stress(k, 0) = -5e6;
    host.stress(k, 1) = 2e6;
    host.stress(k, 2) = 1e6;
    host.stress(k, 3) = -1e6;
  }
  const double surface_acceleration = 5e6 / (rho0 * dp);  // |sigma| / (rho dp)
  auto largest_acceleration = [&](const Periodicity& periodicity) {
    Solver<TypeParam, 2> solver(host, elastic_config(periodicity));
    const auto p = create_host_copy(solver.particles());
    double largest = 0.0;
    for (int i = 0; i < p.n_owned; ++i) largest = std::max(largest, std::hypot(p.a(i, 0), p.a(i, 1)));
    return largest / surface_acceleration;
  };
  const double periodic = largest_acceleration(periodic_box(n, n, true, true));
  const double block = largest_acceleration(Periodicity());
  std::cout << "uniform stress: largest |a| / (|sigma|/(rho dp)) periodic " << periodic << ", block " << block << "\n";
  EXPECT_LT(periodic, 1e-10);
  EXPECT_GT(block, 0.1);
}

// (4) A small standing P-wave v_axis = A sin(k x_axis) in a box periodic along x and y
// oscillates at omega = c_l k, c_l = sqrt((K + 4G/3)/rho), along either axis. Artificial
// viscosity and Gray's artificial stress are off: the check is on the elastic response
// (the viscosity damps the wave; the artificial stress, linear in the tensile stress,
// stiffens the tensile half-cycles: omega 3 % low with it at this resolution).
TYPED_TEST(Periodic, StandingPWaveOscillatesAtClTimesK) {
  const int n = 32;
  SolverConfig config = elastic_config(periodic_box(n, n, true, true));
  config.numerics.viscosity_alpha = 0.0;
  config.numerics.viscosity_beta = 0.0;
  config.numerics.art_stress_epsilon = 0.0;
  const double length = n * dp, k = 2.0 * M_PI / length;
  const double c_l = std::sqrt(config.material.elastic.p_wave_modulus() / rho0);
  const double omega = c_l * k;
  for (const int axis : {0, 1}) {
    auto host = cell_centred_lattice(n, n);
    const double amplitude = 1e-5 * c_l;  // strain amplitude 1e-5
    for (int i = 0; i < host.n_owned; ++i) host.v(i, axis) = amplitude * std::sin(k * host.x(i, axis));
    Solver<TypeParam, 2> solver(host, config);
    const testing::StandingWave wave = testing::measure_standing_wave(solver, axis, k, 2.4 * 2.0 * M_PI / omega);
    ASSERT_GE(wave.crossings, 4);
    const double error = wave.omega / omega - 1.0;
    std::cout << "standing P-wave along axis " << axis << ": omega / (c_l k) - 1 = " << error << " ("
              << wave.crossings << " zero crossings, " << solver.steps() << " steps)\n";
    EXPECT_LT(std::abs(error), 0.01);
  }
}

// (5) A periodic run saved part-way, with particles drifting across the periodic faces
// (wrapped at rebuilds), continues bit for bit: the ghosts are made again at restart.
TYPED_TEST(Periodic, RestartAcrossPeriodicFacesIsBitIdentical) {
  const int nx = 20, ny = 12;
  auto initial = randomised_strip(nx, ny);
  const double drift = 100.0;  // m/s along x (c_l ~ 2 km/s): particles cross the faces x = 0 and x = L
  for (int k = 0; k < initial.n_owned; ++k) initial.v(k, 0) += drift;
  const SolverConfig config = elastic_config(periodic_box(nx, ny, true, true));
  const int first_leg = 150, second_leg = 150;

  Solver<TypeParam, 2> uninterrupted(initial, config);
  for (int n = 0; n < first_leg + second_leg; ++n) uninterrupted.step();
  Solver<TypeParam, 2> first(initial, config);
  for (int n = 0; n < first_leg; ++n) first.step();
  SolverState<2> saved(first.particles().n_owned);
  first.save_state(saved);
  Solver<TypeParam, 2> continued(saved, config);
  for (int n = 0; n < second_leg; ++n) continued.step();

  EXPECT_EQ(continued.time(), uninterrupted.time());
  EXPECT_EQ(continued.dt(), uninterrupted.dt());
  EXPECT_GE(continued.neighbors().builds(), 3) << "no neighbour rebuild after the restart";
  EXPECT_EQ(continued.particles().n_total, uninterrupted.particles().n_total);
  const auto a = create_host_copy(uninterrupted.particles());
  const auto b = create_host_copy(continued.particles());
  // Particles must have been wrapped in both legs, or this tests little.
  const auto start_row = testing::rows_by_id(initial);
  int wrapped_first = 0, wrapped_end = 0;
  for (int i = 0; i < a.n_owned; ++i) {
    const int s = start_row.at(a.id(i));
    wrapped_first += saved.particles.x_initial(i, 0) != initial.x(start_row.at(saved.particles.id(i)), 0);
    wrapped_end += a.x_initial(i, 0) != initial.x(s, 0);
  }
  EXPECT_GT(wrapped_first, ny);
  EXPECT_GT(wrapped_end, wrapped_first + ny);
  int mismatched_fields = 0;
  a.for_each_field_with(b, [&](const FieldInfo& field, auto& va, auto& vb) {
    const size_t row = va.span() / va.extent(0);
    for (size_t k = 0; k < a.n_owned * row; ++k)
      if (va.data()[k] != vb.data()[k]) {
        ADD_FAILURE() << "field " << field.name << " differs at flat index " << k;
        ++mismatched_fields;
        return;
      }
  });
  EXPECT_EQ(mismatched_fields, 0);
}

}  // namespace
}  // namespace sphfrac
