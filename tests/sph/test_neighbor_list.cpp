// The device neighbour list against a brute-force O(N^2) search on the host.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "neighbors/neighbor_list.hpp"

namespace sphfrac {
namespace {

using PairSet = std::set<std::pair<int, int>>;
constexpr double kappa = 2.0;

// Cuts are tested on the reference positions (x_initial) or on the current ones.
PairSet brute_force_pairs(const Particles<Kokkos::HostSpace, 2>& p, double skin,
                          const std::vector<Segment>& cuts, CutFrame frame = CutFrame::current) {
  const auto& at = frame == CutFrame::reference ? p.x_initial : p.x;
  PairSet pairs;
  for (int i = 0; i < p.n_owned; ++i)
    for (int j = 0; j < p.n_owned; ++j) {
      if (i == j) continue;
      const double dx = p.x(i, 0) - p.x(j, 0), dy = p.x(i, 1) - p.x(j, 1);
      const double reach = kappa * 0.5 * (p.h(i) + p.h(j)) + skin;
      if (dx * dx + dy * dy >= reach * reach) continue;
      bool blocked = false;
      for (const auto& c : cuts)
        blocked = blocked || segment_crosses(at(i, 0), at(i, 1), at(j, 0), at(j, 1), c);
      if (!blocked) pairs.insert({i, j});
    }
  return pairs;
}

template <class ExecSpace>
class NeighborListTest : public ::testing::Test {
 public:
  using Mem = typename ExecSpace::memory_space;

  static Kokkos::View<Segment*, Mem> to_device(const std::vector<Segment>& cuts) {
    return segments_to_device<Mem>(cuts);
  }

  // Pairs in the device list, checking along the way that no particle lists one
  // neighbour twice and that each entry's reverse index is the other orientation's entry.
  static PairSet device_pairs(const NeighborList<Mem>& nl, int n) {
    auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.offsets);
    auto indices = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.neighbors);
    auto reverse = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.reverse);
    PairSet pairs;
    EXPECT_EQ(offsets(n), nl.total);
    for (int i = 0; i < n; ++i)
      for (int k = offsets(i); k < offsets(i + 1); ++k) {
        const int j = indices(k), m = reverse(k);
        EXPECT_TRUE(pairs.insert({i, j}).second) << "duplicate pair " << i;
        if (!(m >= offsets(j) && m < offsets(j + 1))) {
          ADD_FAILURE() << "entry " << k << " (" << i << ", " << j << "): reverse " << m << " not in " << j << "'s list";
          continue;
        }
        EXPECT_EQ(indices(m), i);
        EXPECT_EQ(reverse(m), k);
      }
    return pairs;
  }

  static void expect_matches_brute_force(Particles<Kokkos::HostSpace, 2>& host, double skin,
                                         const std::vector<Segment>& cuts, CutFrame frame = CutFrame::current) {
    auto p = create_device_copy<Mem>(host);
    NeighborBuilder<ExecSpace, 2> builder(p.n_owned, kappa, skin, to_device(cuts), frame);
    builder.build(p);
    const PairSet expected = brute_force_pairs(host, skin, cuts, frame);
    const PairSet actual = device_pairs(builder.list(), p.n_owned);
    EXPECT_GT(expected.size(), 0u);
    EXPECT_EQ(actual, expected);
  }
};
TYPED_TEST_SUITE(NeighborListTest, testing::Backends, testing::BackendName);

TYPED_TEST(NeighborListTest, LatticeMatchesBruteForce) {
  auto host = testing::square_lattice(37, 23, 1e-3, 1.3, 1600.0);
  this->expect_matches_brute_force(host, 0.13e-3, {});
}

TYPED_TEST(NeighborListTest, RandomParticlesWithVaryingSmoothingLengthMatchBruteForce) {
  auto host = testing::square_lattice(30, 30, 1e-3, 1.3, 1600.0);
  testing::jitter(host, 0.45e-3, 7);
  for (int k = 0; k < host.n_owned; ++k) host.h(k) *= 1.0 + 0.3 * ((k * 7919) % 13) / 13.0;
  this->expect_matches_brute_force(host, 0.2e-3, {});
}

TYPED_TEST(NeighborListTest, CutsRemoveExactlyThePairsThatCrossThem) {
  auto host = testing::square_lattice(40, 40, 1e-3, 1.3, 1600.0);
  testing::jitter(host, 0.3e-3, 11);
  // An inclined flaw through the middle and a vertical one touching a lattice column.
  const std::vector<Segment> cuts = {{12.3e-3, 14.1e-3, 25.7e-3, 23.9e-3},
                                     {30e-3, 5e-3, 30e-3, 15e-3}};
  this->expect_matches_brute_force(host, 0.13e-3, cuts);
  // The cut must actually remove pairs, or this test would not test it.
  EXPECT_LT(brute_force_pairs(host, 0.13e-3, cuts).size(),
            brute_force_pairs(host, 0.13e-3, {}).size());
}

// A cut on reference positions keeps a particle on its side of the flaw after it has
// moved across the flaw line; on current positions it changes sides with the particle.
TYPED_TEST(NeighborListTest, ReferenceCutsIgnoreCurrentPositions) {
  auto host = testing::square_lattice(30, 30, 1e-3, 1.3, 1600.0);
  Kokkos::deep_copy(host.x_initial, host.x);
  const std::vector<Segment> cuts = {{8.3e-3, 14.6e-3, 21.7e-3, 14.6e-3}};
  // The row just above the cut moves down across it, by 0.6 dp.
  int moved = 0;
  for (int k = 0; k < host.n_owned; ++k)
    if (std::abs(host.x(k, 1) - 15e-3) < 1e-9 && host.x(k, 0) > 9e-3 && host.x(k, 0) < 21e-3) {
      host.x(k, 1) -= 0.6e-3;
      ++moved;
    }
  ASSERT_GT(moved, 5);
  this->expect_matches_brute_force(host, 0.13e-3, cuts, CutFrame::reference);
  this->expect_matches_brute_force(host, 0.13e-3, cuts, CutFrame::current);
  // The two frames must disagree here, or this test would not tell them apart.
  EXPECT_NE(brute_force_pairs(host, 0.13e-3, cuts, CutFrame::reference),
            brute_force_pairs(host, 0.13e-3, cuts, CutFrame::current));
}

// After moving less than half the skin the old list still holds every pair within the
// kernel support; after moving more, a rebuild again equals brute force.
TYPED_TEST(NeighborListTest, SkinCoversSmallMotionAndRebuildHandlesLargeMotion) {
  const double dp = 1e-3, skin = 0.3e-3;
  auto host = testing::square_lattice(25, 25, dp, 1.3, 1600.0);
  auto p = create_device_copy<typename TypeParam::memory_space>(host);
  NeighborBuilder<TypeParam, 2> builder(p.n_owned, kappa, skin, this->to_device({}));
  builder.build(p);
  const PairSet old_pairs = this->device_pairs(builder.list(), p.n_owned);

  testing::jitter(host, 0.49 * skin / std::sqrt(2.0), 3);  // |displacement| < skin/2
  for (const auto& pair : brute_force_pairs(host, 0.0, {}))
    EXPECT_TRUE(old_pairs.count(pair)) << "pair within support lost inside the skin";

  testing::jitter(host, 2.0 * skin, 5);  // beyond the skin: the old list is stale
  const PairSet in_support = brute_force_pairs(host, 0.0, {});
  bool stale = false;
  for (const auto& pair : in_support) stale = stale || !old_pairs.count(pair);
  EXPECT_TRUE(stale);
  copy_view(p.x, host.x);
  builder.build(p);
  EXPECT_EQ(this->device_pairs(builder.list(), p.n_owned), brute_force_pairs(host, skin, {}));
  EXPECT_EQ(builder.builds(), 2);
}

// The rows of `p` in the order `order` (new row i is old row order[i]), every field.
Particles<Kokkos::HostSpace, 2> permuted(const Particles<Kokkos::HostSpace, 2>& p, const std::vector<int>& order) {
  Particles<Kokkos::HostSpace, 2> out(p.n_owned);
  p.for_each_field_with(out, [&](const FieldInfo&, auto& from, auto& to) {
    const size_t row = from.span() / p.n_owned;
    for (size_t i = 0; i < order.size(); ++i)
      for (size_t c = 0; c < row; ++c) to.data()[i * row + c] = from.data()[order[i] * row + c];
  });
  return out;
}

// The order a particle's neighbours are listed in (which fixes the order of every sum
// over them) depends on the particles' ids and positions, not on their rows: the same
// set in shuffled rows lists, for every id, the same neighbour ids in the same order.
TYPED_TEST(NeighborListTest, NeighbourOrderFollowsIdsNotRows) {
  auto host = testing::square_lattice(30, 20, 1e-3, 1.3, 1600.0);
  testing::jitter(host, 0.4e-3, 17);
  std::vector<int> order(host.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  auto listed_ids = [&](const Particles<Kokkos::HostSpace, 2>& h) {
    auto p = create_device_copy<typename TestFixture::Mem>(h);
    NeighborBuilder<TypeParam, 2> builder(p.n_owned, kappa, 0.2e-3, this->to_device({}));
    builder.build(p);
    auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().offsets);
    auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().neighbors);
    std::map<int, std::vector<int>> by_id;
    for (int i = 0; i < h.n_owned; ++i)
      for (int k = offsets(i); k < offsets(i + 1); ++k) by_id[h.id(i)].push_back(h.id(neighbors(k)));
    return by_id;
  };
  const auto in_order = listed_ids(host);
  const auto shuffled = listed_ids(permuted(host, order));
  ASSERT_EQ(in_order.size(), size_t(host.n_owned));
  EXPECT_EQ(in_order, shuffled);
}

// 3-D: a jittered cubic block against brute force, without and with a through-thickness
// cut (a segment in x-y standing for the plane through it along z: no pair whose x-y
// projection crosses it); a 1-D builder refuses cuts rather than ignoring them.
TYPED_TEST(NeighborListTest, ThreeDimensionalListMatchesBruteForceWithAThroughThicknessCut) {
  const int side = 7;
  const double dp = 1.0;
  Particles<Kokkos::HostSpace, 3> host(side * side * side);
  unsigned state = 5;
  auto jitter = [&] {
    state = state * 1103515245u + 12345u;
    return 0.3 * dp * ((state >> 8) % 1000 / 1000.0 - 0.5);
  };
  for (int k = 0; k < host.n_owned; ++k) {
    const int c[3] = {k % side, (k / side) % side, k / (side * side)};
    for (int d = 0; d < 3; ++d) host.x(k, d) = host.x_initial(k, d) = c[d] * dp + jitter();
    host.h(k) = 1.3 * dp;
  }
  const double skin = 0.2 * dp;
  const Segment flaw{1.2 * dp, 2.1 * dp, 4.9 * dp, 3.7 * dp};
  auto brute_force = [&](bool with_cut) {
    PairSet pairs;
    for (int i = 0; i < host.n_owned; ++i)
      for (int j = 0; j < host.n_owned; ++j) {
        double r2 = 0.0;
        for (int d = 0; d < 3; ++d) r2 += (host.x(i, d) - host.x(j, d)) * (host.x(i, d) - host.x(j, d));
        const double reach = kappa * 1.3 * dp + skin;
        if (i == j || r2 >= reach * reach) continue;
        if (with_cut && segment_crosses(host.x(i, 0), host.x(i, 1), host.x(j, 0), host.x(j, 1), flaw)) continue;
        pairs.insert({i, j});
      }
    return pairs;
  };
  auto p = create_device_copy<typename TestFixture::Mem>(host);
  for (const bool with_cut : {false, true}) {
    const std::vector<Segment> cuts = with_cut ? std::vector<Segment>{flaw} : std::vector<Segment>{};
    NeighborBuilder<TypeParam, 3> builder(p.n_owned, kappa, skin, this->to_device(cuts));
    builder.build(p);
    const auto& list = builder.list();
    auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
    auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbors);
    PairSet got;
    for (int i = 0; i < host.n_owned; ++i)
      for (int k = offsets(i); k < offsets(i + 1); ++k) got.insert({i, neighbors(k)});
    EXPECT_EQ(got, brute_force(with_cut)) << (with_cut ? "with the cut" : "without cuts");
  }
  EXPECT_GT(brute_force(false).size(), size_t(host.n_owned) * 40);
  // The cut must remove pairs at every height, or it would not be a through-thickness cut.
  EXPECT_GT(brute_force(false).size(), brute_force(true).size() + 7 * side);

  Particles<Kokkos::HostSpace, 1> line(4);
  auto line_on_device = create_device_copy<typename TestFixture::Mem>(line);
  EXPECT_THROW((NeighborBuilder<TypeParam, 1>(line_on_device.n_owned, kappa, skin, this->to_device({flaw}))),
               std::invalid_argument);
}

// Mixed supports: a zone of particles 4 or 8 times finer than the lattice around it, the
// spacing jumping at once (harder than the graded zones the specimen builder makes), in 2-D
// and 3-D, with the pairs (full list, reverse entries) equal to brute force's.
template <int Dim, class ExecSpace>
void expect_nested_zone_matches_brute_force(int side, int ratio) {
  const double dp = 1e-3, skin = 0.13e-3;
  auto host = testing::nested_lattice<Dim>(side, dp, ratio, 1.5 * dp);
  PairSet expected;
  for (int i = 0; i < host.n_owned; ++i)
    for (int j = 0; j < host.n_owned; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += (host.x(i, d) - host.x(j, d)) * (host.x(i, d) - host.x(j, d));
      const double reach = kappa * 0.5 * (host.h(i) + host.h(j)) + skin;
      if (i != j && r2 < reach * reach) expected.insert({i, j});
    }
  auto p = create_device_copy<typename ExecSpace::memory_space>(host);
  NeighborBuilder<ExecSpace, Dim> builder(p.n_owned, kappa, skin,
                                          segments_to_device<typename ExecSpace::memory_space>({}));
  builder.build(p);
  const PairSet actual = NeighborListTest<ExecSpace>::device_pairs(builder.list(), p.n_owned);
  EXPECT_EQ(actual, expected) << Dim << "-D, ratio " << ratio;
  // Both kinds of mixed pair occur, or the test would not test mixed supports.
  int mixed = 0;
  for (const auto& [i, j] : expected) mixed += host.h(i) > 2.0 * host.h(j);
  EXPECT_GT(mixed, 10 * ratio) << Dim << "-D, ratio " << ratio;
}

TYPED_TEST(NeighborListTest, ZonesFourAndEightTimesFinerMatchBruteForceIn2dAnd3d) {
  for (int ratio : {4, 8}) {
    expect_nested_zone_matches_brute_force<2, TypeParam>(15, ratio);
    expect_nested_zone_matches_brute_force<3, TypeParam>(7, ratio);
  }
}

}  // namespace
}  // namespace sphfrac
