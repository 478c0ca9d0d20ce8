// Benz-Asphaug flaw assignment (R31-R32): coverage, flaw count, Weibull cumulative count
// from the compact triples, reproducibility (physics.md check 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "backends.hpp"
#include "material/grady_kipp.hpp"
#include "material/weibull_flaws.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class WeibullFlaws : public ::testing::Test {};
TYPED_TEST_SUITE(WeibullFlaws, Backends, BackendName);

constexpr int kParticles = 20000;
constexpr double kParticleVolume = 0.5e-3 * 0.5e-3 * 25.4e-3;  // dp^2 x specimen thickness
constexpr double kSpecimenVolume = 76.2e-3 * 152.4e-3 * 25.4e-3;
constexpr double kEulerGamma = 0.5772156649015329;

TEST(WeibullCalibration, KFromTensileStrength) {
  // physics.md 3.3: V_ref = specimen volume, sigma_t = 3.2 MPa, E = 5.96 GPa.
  EXPECT_NEAR(weibull_k_from_strength(3.2e6, kYoung, 6.0, kSpecimenVolume) / 1.42e23, 1.0, 0.01);
  EXPECT_NEAR(weibull_k_from_strength(3.2e6, kYoung, 9.0, kSpecimenVolume) / 9.14e32, 1.0, 0.01);
}

// Sum over particles of the R34 compact-triple count at each strain, on the backend.
template <class Exec>
std::vector<double> compact_counts(const std::vector<FlawTriple>& triples, double m,
                                   const std::vector<double>& strains) {
  auto d_triples = to_backend<Exec>(triples);
  std::vector<double> counts;
  for (const double strain : strains) {
    double total = 0.0;
    Kokkos::parallel_reduce(
        "test_weibull_flaws::kernel_1", Kokkos::RangePolicy<Exec>(0, triples.size()),
        KOKKOS_LAMBDA(const int a, double& sum) {
          const FlawTriple t = d_triples(a);
          sum += active_flaws(strain, t.flaw_eps_min, t.flaw_eps_max, t.flaw_count, m);
        },
        total);
    counts.push_back(total);
  }
  return counts;
}

TYPED_TEST(WeibullFlaws, StatisticsOfEqualVolumes) {
  const std::vector<double> volumes(kParticles, kParticleVolume);
  const double n_ln_n = kParticles * std::log(double(kParticles));
  for (const double m : {6.0, 9.0}) {
    SCOPED_TRACE("m = " + std::to_string(m));
    const double k = weibull_k_from_strength(3.2e6, kYoung, m, kSpecimenVolume);
    std::vector<std::int32_t> owner;
    const FlawAssignment flaws = assign_flaws(volumes, m, k, 42, &owner);
    const std::int64_t n_f = flaws.total_flaws;
    ASSERT_EQ(std::int64_t(owner.size()), n_f);
    const double total_volume = flaws.total_volume;
    EXPECT_NEAR(total_volume, kParticles * kParticleVolume, 1e-9 * total_volume);

    // Coverage, and the triples agree with the flaws the generator handed out.
    std::vector<FlawTriple> from_owner(kParticles);
    for (std::int64_t j = 1; j <= n_f; ++j) {
      FlawTriple& t = from_owner[owner[j - 1]];
      const double eps = flaw_activation_strain(j, k, total_volume, m);
      if (t.flaw_count++ == 0) t.flaw_eps_min = eps;
      t.flaw_eps_max = eps;
    }
    for (int a = 0; a < kParticles; ++a) {
      ASSERT_GE(flaws.per_particle[a].flaw_count, 1) << "particle " << a;
      ASSERT_EQ(flaws.per_particle[a].flaw_count, from_owner[a].flaw_count);
      ASSERT_EQ(flaws.per_particle[a].flaw_eps_min, from_owner[a].flaw_eps_min);
      ASSERT_EQ(flaws.per_particle[a].flaw_eps_max, from_owner[a].flaw_eps_max);
    }
    // The last flaw is the one that covered the last empty particle.
    EXPECT_EQ(from_owner[owner[n_f - 1]].flaw_count, 1);
    EXPECT_NEAR(double(n_f), n_ln_n, 0.10 * n_ln_n);

    // Cumulative count of thresholds <= eps against k V_tot eps^m at three order statistics.
    const std::int64_t ranks[3] = {kParticles / 10, kParticles, n_f / 2};
    std::vector<double> strains;
    for (const std::int64_t r : ranks) strains.push_back(flaw_activation_strain(r, k, total_volume, m));
    const auto compact = compact_counts<TypeParam>(flaws.per_particle, m, strains);
    for (int i = 0; i < 3; ++i) {
      const double expected = k * total_volume * std::pow(strains[i], m);
      std::int64_t exact = 0;
      for (std::int64_t j = 1; j <= n_f; ++j)
        exact += flaw_activation_strain(j, k, total_volume, m) <= strains[i];
      EXPECT_NEAR(double(exact), expected, 0.05 * expected) << "exact, rank " << ranks[i];
      EXPECT_NEAR(compact[i], expected, 0.05 * expected) << "compact, rank " << ranks[i];
    }
  }
}

TEST(WeibullFlawsHost, FlawCountMatchesCouponCollectorOverSeeds) {
  // N_f = N (ln N + G) with G Gumbel-distributed (mean gamma, sd pi/sqrt 6): the mean over
  // 8 seeds must lie within 3 standard errors.
  const std::vector<double> volumes(kParticles, kParticleVolume);
  double mean_excess = 0.0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed)
    mean_excess += double(assign_flaws(volumes, 6.0, 1e23, seed).total_flaws) / kParticles -
                   std::log(double(kParticles));
  mean_excess /= seeds;
  EXPECT_NEAR(mean_excess, kEulerGamma, 3.0 * (kPi / std::sqrt(6.0)) / std::sqrt(double(seeds)));
}

TEST(WeibullFlawsHost, SameSeedSameFlawsOtherSeedOtherFlaws) {
  const std::vector<double> volumes(kParticles, kParticleVolume);
  const auto a = assign_flaws(volumes, 9.0, 1e33, 123);
  const auto b = assign_flaws(volumes, 9.0, 1e33, 123);
  const auto c = assign_flaws(volumes, 9.0, 1e33, 124);
  ASSERT_EQ(a.total_flaws, b.total_flaws);
  int differing = 0;
  for (int i = 0; i < kParticles; ++i) {
    ASSERT_EQ(a.per_particle[i].flaw_eps_min, b.per_particle[i].flaw_eps_min);
    ASSERT_EQ(a.per_particle[i].flaw_eps_max, b.per_particle[i].flaw_eps_max);
    ASSERT_EQ(a.per_particle[i].flaw_count, b.per_particle[i].flaw_count);
    differing += a.per_particle[i].flaw_count != c.per_particle[i].flaw_count ||
                 a.per_particle[i].flaw_eps_min != c.per_particle[i].flaw_eps_min;
  }
  EXPECT_GT(differing, kParticles / 2);
}

TEST(WeibullFlawsHost, UnequalVolumesDrawProportionally) {
  // Alternate volumes 1 : 3, so three quarters of the flaws belong to the large particles.
  std::vector<double> volumes(kParticles);
  for (int i = 0; i < kParticles; ++i) volumes[i] = (i % 2 ? 3.0 : 1.0) * kParticleVolume;
  std::vector<std::int32_t> owner;
  const auto flaws = assign_flaws(volumes, 6.0, 1e23, 99, &owner);
  std::int64_t on_large = 0;
  for (const auto a : owner) on_large += a % 2;
  EXPECT_NEAR(double(on_large) / flaws.total_flaws, 0.75, 0.005);
  for (int i = 0; i < kParticles; ++i) ASSERT_GE(flaws.per_particle[i].flaw_count, 1);
  EXPECT_THROW(assign_flaws({1.0, 0.0}, 6.0, 1.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sphfrac::testing
