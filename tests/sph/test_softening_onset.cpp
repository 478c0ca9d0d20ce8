// The nonlocal softening onset (R47, stages/softening_onset.hpp): against a brute-force
// average over all pairs, and against the continuum average of a band and of homogeneous flow.
#include <cmath>
#include <random>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "stages/softening_onset.hpp"

namespace sphfrac {
namespace {

constexpr double kOnset = 0.01;  // kappa_0
constexpr double kRho0 = 1600.0;

template <class ExecSpace>
class SofteningOnset : public ::testing::Test {
 protected:
  using Mem = typename ExecSpace::memory_space;

  // Runs the stage on `host` (its kappa^p and any onsets already marked) and returns the
  // onsets it leaves.
  static std::vector<double> marked(Particles<Kokkos::HostSpace, 2> host, double radius,
                                    const std::vector<Segment>& cuts = {}) {
    for (int k = 0; k < host.n_owned; ++k) host.volume(k) = host.mass(k) / host.rho(k);
    Kokkos::deep_copy(host.x_initial, host.x);
    auto p = create_device_copy<Mem>(host);
    NeighborBuilder<ExecSpace, 2> bins(p.n_owned, 0.0, radius, segments_to_device<Mem>(cuts), CutFrame::reference);
    bins.bin(p, SerialDomain<ExecSpace, 2>());
    DruckerPragerParams dp;
    dp.softening_onset = kOnset;
    dp.onset_averaging_radius_m = radius;
    mark_softening_onsets<ExecSpace, 2>(ExecSpace(), p, bins.bins(), dp);
    const auto out = create_host_copy(p);
    std::vector<double> onsets(out.n_owned);
    for (int k = 0; k < out.n_owned; ++k) onsets[out.id(k)] = out.softening_onset(k);
    return onsets;
  }
};
TYPED_TEST_SUITE(SofteningOnset, testing::Backends, testing::BackendName);

// (R47, nonlocal onset) the average of kappa^p around particle i, summed over every pair.
double brute_force_average(const Particles<Kokkos::HostSpace, 2>& p, int i, double radius,
                           const std::vector<Segment>& cuts) {
  double weight = 0.0, weighted = 0.0;
  for (int j = 0; j < p.n_owned; ++j) {
    if (p.kind(j) != kind_solid) continue;
    const double r2 = std::pow(p.x(i, 0) - p.x(j, 0), 2) + std::pow(p.x(i, 1) - p.x(j, 1), 2);
    if (r2 >= radius * radius) continue;
    bool blocked = false;
    for (const auto& c : cuts) blocked = blocked || segment_crosses(p.x(i, 0), p.x(i, 1), p.x(j, 0), p.x(j, 1), c);
    if (blocked) continue;
    const double w = std::pow(1.0 - r2 / (radius * radius), 2) * p.mass(j) / p.rho(j);
    weight += w;
    weighted += w * p.plastic_multiplier(j);
  }
  return weighted / weight;
}

// Random kappa^p around kappa_0, a cut, platen particles with a large kappa^p (not material:
// left out) and onsets already marked (kept): the particles the stage marks are those whose
// own kappa^p and whose brute-force average both reach kappa_0, each at its own kappa^p.
TYPED_TEST(SofteningOnset, MarksExactlyWhereTheBruteForceAverageReachesTheOnset) {
  const double dp = 1e-3, radius = 3.2e-3;
  auto p = testing::square_lattice(30, 24, dp, 1.3, kRho0);
  testing::jitter(p, 0.1 * dp, 5);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < p.n_owned; ++k) {
    p.plastic_multiplier(k) = kOnset * (0.4 + 1.2 * u(rng));
    if (p.x(k, 1) < 1.5 * dp) {
      p.kind(k) = kind_boundary;
      p.plastic_multiplier(k) = 1.0;
    }
    if (k % 97 == 0) p.softening_onset(k) = 0.5;
  }
  const std::vector<Segment> cuts = {{4.5e-3, 11.5e-3, 20.5e-3, 12.5e-3}};
  const auto onsets = TestFixture::marked(p, radius, cuts);
  int newly_marked = 0, left = 0;
  for (int k = 0; k < p.n_owned; ++k) {
    if (p.softening_onset(k) > 0.0) {
      EXPECT_EQ(onsets[k], 0.5) << "particle " << k << ": an onset already marked changed";
      continue;
    }
    const bool expected = p.kind(k) == kind_solid && p.plastic_multiplier(k) >= kOnset &&
                          brute_force_average(p, k, radius, cuts) >= kOnset;
    EXPECT_EQ(onsets[k], expected ? p.plastic_multiplier(k) : 0.0) << "particle " << k;
    newly_marked += expected;
    left += !expected && p.kind(k) == kind_solid && p.plastic_multiplier(k) >= kOnset;
  }
  // Both outcomes must occur among the particles whose own kappa^p has reached kappa_0.
  EXPECT_GT(newly_marked, 20);
  EXPECT_GT(left, 20);
}

// Homogeneous flow softens at kappa_0 at every spacing (free edges included), and a straight
// band three spacings wide when its kappa^p times the continuum share of the weight that the
// band holds reaches kappa_0: at the same slip, kappa^p times width, whatever the spacing.
TYPED_TEST(SofteningOnset, HomogeneousFlowAtTheOnsetAndABandAtTheContinuumSlip) {
  const double radius = 3e-3, side = 16e-3, margin = 0.02;
  for (const double dp : {5e-4, 2.5e-4, 1.25e-4}) {
    const int n = static_cast<int>(std::lround(side / dp)) + 1;
    const double x0 = -0.5 * (n - 1) * dp;
    auto p = testing::square_lattice(n, n, dp, 1.3, kRho0, x0, x0);
    for (const double factor : {1.0 - margin, 1.0 + margin}) {
      for (int k = 0; k < p.n_owned; ++k) p.plastic_multiplier(k) = factor * kOnset;
      const auto onsets = TestFixture::marked(p, radius);
      int marked_count = 0;
      for (int k = 0; k < p.n_owned; ++k) marked_count += onsets[k] > 0.0;
      EXPECT_EQ(marked_count, factor > 1.0 ? p.n_owned : 0) << "homogeneous flow at " << factor << " kappa_0, dp " << dp;
    }
    // The band's rows y = -dp, 0, dp stand for the slab |y| < 3 dp / 2. Its share of the weight
    // (1 - r^2/R^2)^2 over the disc r < R: 3 / (pi R^2) x the integral over the slab of the chord
    // integral 16 (R^2 - y^2)^(5/2) / (15 R^4), by the midpoint rule.
    const double half_width = 1.5 * dp;
    const int pieces = 20000;
    double slab = 0.0;
    for (int q = 0; q < pieces; ++q) {
      const double y = -half_width + (q + 0.5) * (2.0 * half_width / pieces);
      slab += 16.0 * std::pow(radius * radius - y * y, 2.5) / (15.0 * std::pow(radius, 4)) * (2.0 * half_width / pieces);
    }
    const double share = 3.0 * slab / (M_PI * radius * radius);
    for (const double factor : {1.0 - margin, 1.0 + margin}) {
      const double band_kappa = factor * kOnset / share;
      for (int k = 0; k < p.n_owned; ++k) p.plastic_multiplier(k) = std::abs(p.x(k, 1)) < half_width ? band_kappa : 0.0;
      const auto onsets = TestFixture::marked(p, radius);
      int inner = 0, inner_marked = 0;
      for (int k = 0; k < p.n_owned; ++k) {
        if (std::abs(p.x(k, 1)) > 0.1 * dp || std::abs(p.x(k, 0)) > 0.5 * side - radius - dp) continue;
        ++inner;
        inner_marked += onsets[k] > 0.0;
      }
      ASSERT_GT(inner, 10);
      EXPECT_EQ(inner_marked, factor > 1.0 ? inner : 0)
          << "band centre at " << factor << " x the continuum onset, dp " << dp << " (slip "
          << band_kappa * 3.0 * dp << " m)";
    }
  }
}

}  // namespace
}  // namespace sphfrac
