// Drucker-Prager (R23-R30): return mapping on random states, apex, plane-strain uniaxial
// compression against the analytic onset and limit (physics.md 3.3, checks 4 and 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "backends.hpp"
#include "material/drucker_prager.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class DruckerPrager : public ::testing::Test {};
TYPED_TEST_SUITE(DruckerPrager, Backends, BackendName);

constexpr double kDegree = kPi / 180.0;

TEST(DruckerPragerCalibration, PlaneStrainConstantsAndCohesionFromUcs) {
  // physics.md 3.3 table, phi = 30 deg row.
  const auto dp = DruckerPragerParams::plane_strain(30.0 * kDegree, 10.77e6, 0.0);
  EXPECT_NEAR(dp.alpha_phi, 0.1601, 1e-4);
  EXPECT_NEAR(dp.kc_per_cohesion * dp.cohesion_Pa, 8.96e6, 0.01e6);
  for (const auto& [phi_deg, cohesion] : {std::pair{30.0, 10.77e6}, std::pair{45.0, 9.10e6}})
    EXPECT_NEAR(cohesion_from_ucs(34.5e6, drucker_prager_match(DruckerPragerCone::plane_strain, phi_deg * kDegree), 2),
                cohesion, 0.01e6);
}

// The 3-D cones against Mohr-Coulomb written out here: the outer cone shares MC's
// compression meridian (sigma_1 = sigma_2 > sigma_3), the inner one its extension meridian,
// and with free lateral faces the outer cone's UCS is MC's 2 c cos phi / (1 - sin phi).
TEST(DruckerPragerCalibration, ThreeDimensionalConesMatchMohrCoulomb) {
  for (const double phi_deg : {20.0, 30.0, 45.0}) {
    const double phi = phi_deg * kDegree, s = std::sin(phi), c = std::cos(phi);
    const DruckerPragerMatch outer = drucker_prager_match(DruckerPragerCone::outer, phi);
    const DruckerPragerMatch inner = drucker_prager_match(DruckerPragerCone::inner, phi);
    // MC (sigma_1 - sigma_3 = -(sigma_1 + sigma_3) sin phi + 2 c cos phi, tension positive)
    // fails at q = (2 c cos phi + 2 p sin phi) / (1 - sin phi) both in triaxial compression
    // (-p, -p, -p - q) and in triaxial extension (-p, -p - q, -p - q), p the confinement;
    // sqrt(J2) = q / sqrt3 in both, I1 = -3p - q and -3p - 2q.
    for (const double p : {0.0, 5e6, 20e6}) {
      const double q = (2.0 * kCohesion * c + 2.0 * p * s) / (1.0 - s);
      EXPECT_NEAR(q / std::sqrt(3.0) + outer.alpha_phi * (-3.0 * p - q), outer.kc_per_cohesion * kCohesion,
                  1e-6 * kCohesion) << phi_deg << " deg, p = " << p;
      EXPECT_NEAR(q / std::sqrt(3.0) + inner.alpha_phi * (-3.0 * p - 2.0 * q), inner.kc_per_cohesion * kCohesion,
                  1e-6 * kCohesion) << phi_deg << " deg, p = " << p;
    }
    EXPECT_NEAR(cohesion_from_ucs(34.5e6, outer, 3), 34.5e6 * (1.0 - s) / (2.0 * c), 1.0);
  }
  // The outer cone is too wide for plane strain past sin phi = 3 sqrt3 / (6 + sqrt3),
  // phi = 42.2 deg: no uniaxial limit there; the inner cone always has one.
  EXPECT_GT(uniaxial_limit_denominator(drucker_prager_match(DruckerPragerCone::outer, 42.0 * kDegree), 2), 0.0);
  EXPECT_LT(uniaxial_limit_denominator(drucker_prager_match(DruckerPragerCone::outer, 42.5 * kDegree), 2), 0.0);
  EXPECT_GT(uniaxial_limit_denominator(drucker_prager_match(DruckerPragerCone::inner, 69.9 * kDegree), 2), 0.0);
}

struct ReturnResult {
  Sym3 bui;
  PlasticStep implicit;
};

template <class Exec>
std::vector<ReturnResult> run_return_mappings(const DruckerPragerParams& dp,
                                              const ElasticModuli& moduli,
                                              const std::vector<Sym3>& states) {
  auto in = to_backend<Exec>(states);
  Kokkos::View<ReturnResult*, typename Exec::memory_space> out("out", states.size());
  const double k_c = dp_yield_strength(dp, 0.0, 1.0);
  Kokkos::parallel_for(
      "test_drucker_prager::kernel_1", Kokkos::RangePolicy<Exec>(0, states.size()), KOKKOS_LAMBDA(const int i) {
        out(i).bui = bui_return_mapping(in(i), dp.alpha_phi, k_c);
        out(i).implicit = dp_implicit_return(dp, moduli, in(i), 0.0, 1.0);
      });
  return to_host(out);
}

// Mean stress across the apex, sqrt(J2) up to 1.5x the surface: inside, cone and apex
// regions all well populated; half plane strain, half 3-D.
std::vector<Sym3> random_states(double alpha_phi, double k_c, int count) {
  Xoshiro256 rng(20240611);
  std::vector<Sym3> states(count);
  for (int i = 0; i < count; ++i) {
    const double mean = uniform(rng, -40e6, 25e6);
    const double room = std::max(k_c - 3.0 * alpha_phi * mean, 1e6);
    states[i] = uniform(rng, 0.0, 1.5 * room) * random_unit_deviator(rng, i % 2 == 0) +
                mean * Sym3::identity();
  }
  return states;
}

TYPED_TEST(DruckerPrager, ReturnMappingOnRandomStates) {
  const auto moduli = ElasticModuli::from_young_poisson(kYoung, kPoisson);
  for (const double psi_deg : {0.0, 10.0}) {
    const auto dp = DruckerPragerParams::plane_strain(30.0 * kDegree, kCohesion, psi_deg * kDegree);
    const double k_c = dp.kc_per_cohesion * dp.cohesion_Pa;
    const double apex_i1 = k_c / dp.alpha_phi;
    const auto states = random_states(dp.alpha_phi, k_c, 10000);
    const auto results = run_return_mappings<TypeParam>(dp, moduli, states);

    int inside = 0, cone = 0, apex = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const Sym3& in = states[i];
      const ReturnResult& r = results[i];
      for (const Sym3& out : {r.bui, r.implicit.stress}) {
        ASSERT_LE(reference_yield(dp.alpha_phi, k_c, out), 1e-8 * k_c) << "state " << i;
        ASSERT_LE(out.trace(), apex_i1 * (1.0 + 1e-12)) << "state " << i;
      }
      if (reference_yield(dp.alpha_phi, k_c, in) < 0.0) {
        ++inside;
        ASSERT_TRUE(bitwise_equal(r.bui, in)) << "state " << i;
        ASSERT_TRUE(bitwise_equal(r.implicit.stress, in)) << "state " << i;
        ASSERT_EQ(r.implicit.plastic_increment, 0.0);
        continue;
      }
      const double sqrt_j2_in = std::sqrt(reference_j2(in));
      if (reference_j2(r.implicit.stress) == 0.0) {
        ++apex;
        continue;
      }
      ++cone;
      // Closed-form R28 on the smooth cone: Delta lambda = F / (G + 9 K alpha_phi alpha_psi),
      // deviator scaled along itself, I1 moved by -9 K alpha_psi Delta lambda.
      const double alpha_psi = 3.0 * dp.sin_psi;
      const double dlambda = reference_yield(dp.alpha_phi, k_c, in) /
                             (moduli.shear_Pa + 9.0 * moduli.bulk_Pa * dp.alpha_phi * alpha_psi);
      EXPECT_NEAR(r.implicit.plastic_increment, dlambda, 1e-12 * std::fabs(dlambda) + 1e-300);
      const double factor = 1.0 - moduli.shear_Pa * dlambda / sqrt_j2_in;
      const Sym3 expected_s = factor * in.deviator();
      const Sym3 s_out = r.implicit.stress.deviator();
      EXPECT_NEAR(s_out.xx, expected_s.xx, 1e-9 * sqrt_j2_in);
      EXPECT_NEAR(s_out.xy, expected_s.xy, 1e-9 * sqrt_j2_in);
      EXPECT_NEAR(s_out.yz, expected_s.yz, 1e-9 * sqrt_j2_in);
      EXPECT_NEAR(r.implicit.stress.trace(),
                  in.trace() - 9.0 * moduli.bulk_Pa * alpha_psi * dlambda, 1e-9 * k_c);
      // R29 (b) keeps I1 when it only scales the deviator.
      if (in.trace() < apex_i1) {
        EXPECT_NEAR(r.bui.trace(), in.trace(), 1e-9 * k_c);
      }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(cone, 1000);
    EXPECT_GT(apex, 500);
  }
}

template <class Exec>
std::vector<Sym3> run_hydrostatic_extension(const std::vector<MaterialModel>& models) {
  auto d_models = to_backend<Exec>(models);
  Kokkos::View<Sym3*, typename Exec::memory_space> out("out", models.size());
  Kokkos::parallel_for(
      "test_drucker_prager::kernel_2", Kokkos::RangePolicy<Exec>(0, models.size()), KOKKOS_LAMBDA(const int i) {
        MaterialState state;
        // Volumetric extension to a total 1% per axis: an elastic mean stress of ~100 MPa,
        // far past the apex mean stress c cot(phi) = 18.7 MPa.
        const Sym3 rate = 10.0 * Sym3::identity();
        for (int step = 0; step < 100; ++step)
          update_material(d_models(i), state, rate, Spin{}, 1e-5, kDensity, 1e-3);
        out(i) = state.stress;
      });
  return to_host(out);
}

TYPED_TEST(DruckerPrager, HydrostaticTensionEndsExactlyAtApex) {
  const std::vector<MaterialModel> models = {
      gypsum_model(Plasticity::drucker_prager, DpIntegration::implicit_return),
      gypsum_model(Plasticity::drucker_prager, DpIntegration::bui_explicit)};
  const auto stresses = run_hydrostatic_extension<TypeParam>(models);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double k_c = models[i].drucker_prager.kc_per_cohesion * models[i].drucker_prager.cohesion_Pa;
    const Sym3& s = stresses[i];
    EXPECT_EQ(s.xx, s.yy);
    EXPECT_EQ(s.yy, s.zz);
    EXPECT_EQ(s.xy, 0.0);
    EXPECT_EQ(s.xz, 0.0);
    EXPECT_EQ(s.yz, 0.0);
    EXPECT_NEAR(s.trace(), k_c / models[i].drucker_prager.alpha_phi, 1e-14 * k_c / models[i].drucker_prager.alpha_phi);
  }
}

constexpr int kUniaxialSteps = 3000;

template <class Exec>
std::vector<MaterialState> run_uniaxial_compression(const std::vector<MaterialModel>& models) {
  auto d_models = to_backend<Exec>(models);
  Kokkos::View<MaterialState**, Kokkos::LayoutRight, typename Exec::memory_space> history(
      "history", models.size(), kUniaxialSteps);
  Kokkos::parallel_for(
      "test_drucker_prager::kernel_3", Kokkos::RangePolicy<Exec>(0, models.size()), KOKKOS_LAMBDA(const int i) {
        MaterialState state;
        for (int step = 0; step < kUniaxialSteps; ++step) {
          // 1.5e-5 axial strain per step: ~0.5% of the yield stress per step.
          state = uniaxial_stress_step(d_models(i), state, -15.0, 1e-6, kDensity, 1e-3);
          history(i, step) = state;
        }
      });
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), history);
  return std::vector<MaterialState>(host.data(), host.data() + host.size());
}

TYPED_TEST(DruckerPrager, PlaneStrainUniaxialCompressionOnsetAndLimit) {
  const std::vector<MaterialModel> models = {
      gypsum_model(Plasticity::drucker_prager, DpIntegration::implicit_return),
      gypsum_model(Plasticity::drucker_prager, DpIntegration::bui_explicit)};
  const auto history = run_uniaxial_compression<TypeParam>(models);
  const double alpha = models[0].drucker_prager.alpha_phi;
  const double k_c = models[0].drucker_prager.kc_per_cohesion * models[0].drucker_prager.cohesion_Pa;
  const double nu = kPoisson;
  const double onset = k_c / (std::sqrt((1.0 - nu + nu * nu) / 3.0) - alpha * (1.0 + nu));
  const double limit = k_c / (0.5 - 1.5 * alpha);
  EXPECT_NEAR(onset, 26.59e6, 0.01e6);  // physics.md 3.3 numbers
  EXPECT_NEAR(limit, 34.49e6, 0.01e6);

  for (std::size_t m = 0; m < models.size(); ++m) {
    SCOPED_TRACE(m == 0 ? "implicit" : "bui explicit");
    const MaterialState* run = history.data() + m * kUniaxialSteps;
    int first_plastic = -1;
    double peak = 0.0;
    for (int n = 0; n < kUniaxialSteps; ++n) {
      const Sym3& s = run[n].stress;
      const double axial = -s.yy;
      ASSERT_LE(std::fabs(s.xx), 1e-3) << "lateral stress not held at 0, step " << n;
      ASSERT_LE(reference_yield(alpha, k_c, s), 1e-8 * k_c) << "step " << n;
      peak = std::max(peak, axial);
      const double increment = run[n].plastic_multiplier - (n > 0 ? run[n - 1].plastic_multiplier : 0.0);
      if (axial < 0.99 * onset) {
        ASSERT_EQ(increment, 0.0) << "plastic increment below yield, step " << n;
        ASSERT_NEAR(s.zz / s.yy, nu, 1e-9) << "elastic plane strain, step " << n;
      }
      if (first_plastic < 0 && increment > 0.0) first_plastic = n;
    }
    ASSERT_GT(first_plastic, 0);
    EXPECT_NEAR(-run[first_plastic - 1].stress.yy, onset, 0.01 * onset);
    EXPECT_LE(peak, limit * (1.0 + 1e-6));
    const Sym3& last = run[kUniaxialSteps - 1].stress;
    EXPECT_NEAR(-last.yy, limit, 0.01 * limit);
    EXPECT_NEAR(last.zz / last.yy, 0.5, 0.005);
    EXPECT_GT(run[kUniaxialSteps - 1].plastic_multiplier, 0.0);
  }
}

template <class Exec>
std::vector<double> run_stress_free_limits(const std::vector<MaterialModel>& models, const LoadedAxes& axes) {
  auto d_models = to_backend<Exec>(models);
  Kokkos::View<double*, typename Exec::memory_space> out("out", models.size());
  Kokkos::parallel_for(
      "test_drucker_prager::kernel_5", Kokkos::RangePolicy<Exec>(0, models.size()), KOKKOS_LAMBDA(const int i) {
        MaterialState state;
        for (int step = 0; step < kUniaxialSteps; ++step)
          state = stress_free_step(d_models(i), state, axes, -15.0, 1e-6, kDensity, 1e-3);
        out(i) = -state.stress.yy;
      });
  return to_host(out);
}

// A single point with free lateral faces in 3-D, perfectly plastic, psi = 0: the stress
// path is proportional, so the load climbs straight to the cone's limit k_c / (1/sqrt3 -
// alpha) in uniaxial compression and k_c / (1/sqrt3 - 2 alpha) in equal biaxial
// compression, for every cone; and the outer (inner) cone's uniaxial (biaxial) limit is
// Mohr-Coulomb's 2 c cos phi / (1 - sin phi) for the same c.
TYPED_TEST(DruckerPrager, ThreeDimensionalConesReachTheirUniaxialAndBiaxialLimits) {
  const double phi = 30.0 * kDegree;
  const double mohr_coulomb_ucs = 2.0 * kCohesion * std::cos(phi) / (1.0 - std::sin(phi));
  std::vector<MaterialModel> models;
  for (const DruckerPragerCone cone : {DruckerPragerCone::plane_strain, DruckerPragerCone::outer, DruckerPragerCone::inner})
    for (const DpIntegration integration : {DpIntegration::implicit_return, DpIntegration::bui_explicit}) {
      MaterialModel m = gypsum_model(Plasticity::drucker_prager, integration);
      m.drucker_prager = DruckerPragerParams::matched(cone, phi, kCohesion, 0.0);
      m.drucker_prager.integration = integration;
      models.push_back(m);
    }
  const auto uniaxial = run_stress_free_limits<TypeParam>(models, triaxial_uniaxial);
  const auto biaxial = run_stress_free_limits<TypeParam>(models, equal_biaxial);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double alpha = models[i].drucker_prager.alpha_phi;
    const double k_c = models[i].drucker_prager.kc_per_cohesion * kCohesion;
    SCOPED_TRACE(i);
    EXPECT_NEAR(uniaxial[i], k_c / (1.0 / std::sqrt(3.0) - alpha), 1e-3 * uniaxial[i]);
    EXPECT_NEAR(biaxial[i], k_c / (1.0 / std::sqrt(3.0) - 2.0 * alpha), 1e-3 * biaxial[i]);
  }
  EXPECT_NEAR(uniaxial[2], mohr_coulomb_ucs, 1e-3 * mohr_coulomb_ucs);  // outer, implicit
  EXPECT_NEAR(uniaxial[3], mohr_coulomb_ucs, 1e-3 * mohr_coulomb_ucs);  // outer, Bui
  EXPECT_NEAR(biaxial[4], mohr_coulomb_ucs, 1e-3 * mohr_coulomb_ucs);   // inner, implicit
  EXPECT_NEAR(biaxial[5], mohr_coulomb_ucs, 1e-3 * mohr_coulomb_ucs);   // inner, Bui
}

template <class Exec>
std::vector<PlasticStep> run_softening_returns(const DruckerPragerParams& dp,
                                               const ElasticModuli& moduli,
                                               const std::vector<Sym3>& trials, double kappa) {
  auto in = to_backend<Exec>(trials);
  Kokkos::View<PlasticStep*, typename Exec::memory_space> out("out", trials.size());
  Kokkos::parallel_for(
      "test_drucker_prager::kernel_4", Kokkos::RangePolicy<Exec>(0, trials.size()), KOKKOS_LAMBDA(const int i) {
        out(i) = dp_implicit_return(dp, moduli, in(i), kappa, 1.0);
      });
  return to_host(out);
}

TYPED_TEST(DruckerPrager, LinearSofteningEndsOnTheSoftenedSurface) {
  const auto moduli = ElasticModuli::from_young_poisson(kYoung, kPoisson);
  auto dp = DruckerPragerParams::plane_strain(30.0 * kDegree, kCohesion, 0.0);
  dp.softening_Pa = 2e8;  // c drops 2 MPa per 1% of kappa^p
  dp.residual_cohesion_Pa = 2e6;
  const double kappa = 1e-3;
  const double k_now = dp_yield_strength(dp, kappa, 1.0);
  // Two trials on the cone side of the compressive meridian: one softens within the step,
  // one overshoots the residual cohesion.
  Xoshiro256 rng(7);
  const Sym3 direction = random_unit_deviator(rng, true);
  const Sym3 small_overshoot = (k_now + 3.0 * dp.alpha_phi * 20e6 + 1e6) * direction +
                               -20e6 * Sym3::identity();
  const Sym3 large_overshoot = small_overshoot.deviator() * 10.0 + -20e6 * Sym3::identity();
  const auto out = run_softening_returns<TypeParam>(dp, moduli, {small_overshoot, large_overshoot}, kappa);

  const double k_softened = dp_yield_strength(dp, kappa + out[0].plastic_increment, 1.0);
  EXPECT_LT(k_softened, k_now);
  EXPECT_GT(k_softened, dp.kc_per_cohesion * dp.residual_cohesion_Pa);
  EXPECT_NEAR(reference_yield(dp.alpha_phi, k_softened, out[0].stress), 0.0, 1e-8 * k_now);
  // Softening needs a larger multiplier than perfect plasticity would.
  EXPECT_GT(out[0].plastic_increment,
            reference_yield(dp.alpha_phi, k_now, small_overshoot) / moduli.shear_Pa);

  const double k_residual = dp.kc_per_cohesion * dp.residual_cohesion_Pa;
  EXPECT_DOUBLE_EQ(dp_yield_strength(dp, kappa + out[1].plastic_increment, 1.0), k_residual);
  EXPECT_NEAR(reference_yield(dp.alpha_phi, k_residual, out[1].stress), 0.0, 1e-8 * k_now);
}

TYPED_TEST(DruckerPrager, SofteningWaitsForItsOnsetThenEndsOnTheSoftenedSurface) {
  const auto moduli = ElasticModuli::from_young_poisson(kYoung, kPoisson);
  auto dp = DruckerPragerParams::plane_strain(30.0 * kDegree, kCohesion, 0.0);
  dp.softening_Pa = 2e8;
  dp.softening_onset = 2e-3;
  dp.residual_cohesion_Pa = 2e6;
  const double kappa = 1e-3;  // below the onset: k_c is still the intact one
  const double k_intact = dp.kc_per_cohesion * dp.cohesion_Pa;
  EXPECT_DOUBLE_EQ(dp_yield_strength(dp, kappa, 1.0), k_intact);
  Xoshiro256 rng(11);
  const Sym3 direction = random_unit_deviator(rng, true);
  const double pressure_term = 3.0 * dp.alpha_phi * 20e6;
  // Overshoots F by 1 kPa (stays below the onset), 5 MPa (Delta lambda ~ F / G = 2e-3
  // crosses it) and 300 MPa (crosses the residual cohesion too, at kappa ~ 0.046).
  std::vector<Sym3> trials;
  for (const double overshoot : {1e3, 5e6, 3e8})
    trials.push_back((k_intact + pressure_term + overshoot) * direction + -20e6 * Sym3::identity());
  const auto out = run_softening_returns<TypeParam>(dp, moduli, trials, kappa);

  // Before the onset the return is the perfectly plastic one: Delta lambda = F / G.
  EXPECT_NEAR(out[0].plastic_increment, reference_yield(dp.alpha_phi, k_intact, trials[0]) / moduli.shear_Pa,
              1e-12);
  EXPECT_LT(kappa + out[0].plastic_increment, dp.softening_onset);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double k_after = dp_yield_strength(dp, kappa + out[i].plastic_increment, 1.0);
    EXPECT_NEAR(reference_yield(dp.alpha_phi, k_after, out[i].stress), 0.0, 1e-8 * k_intact) << i;
  }
  const double k_mid = dp_yield_strength(dp, kappa + out[1].plastic_increment, 1.0);
  EXPECT_GT(kappa + out[1].plastic_increment, dp.softening_onset);
  EXPECT_LT(k_mid, k_intact);
  EXPECT_GT(k_mid, dp.kc_per_cohesion * dp.residual_cohesion_Pa);
  EXPECT_DOUBLE_EQ(dp_yield_strength(dp, kappa + out[2].plastic_increment, 1.0),
                   dp.kc_per_cohesion * dp.residual_cohesion_Pa);
}

// (R47, nonlocal onset) with an averaging radius the onset is the particle's marked one: no
// softening before the stage marks it, however large kappa^p, and from the marked kappa^p after.
TEST(DruckerPragerOnset, NonlocalOnsetSoftensFromTheMarkedPlasticMultiplier) {
  auto dp = DruckerPragerParams::plane_strain(30.0 * kDegree, kCohesion, 0.0);
  dp.softening_Pa = 2e8;
  dp.softening_onset = 2e-3;
  dp.residual_cohesion_Pa = 2e6;
  const double k_intact = dp.kc_per_cohesion * dp.cohesion_Pa;
  EXPECT_LT(dp_yield_strength(dp.with_marked_onset(0.0), 5e-3, 1.0), k_intact);  // local: no radius, kappa_0 rules
  dp.onset_averaging_radius_m = 3e-3;
  EXPECT_DOUBLE_EQ(dp_yield_strength(dp.with_marked_onset(0.0), 0.5, 1.0), k_intact);
  const auto marked = dp.with_marked_onset(4e-3);
  EXPECT_DOUBLE_EQ(dp_yield_strength(marked, 4e-3, 1.0), k_intact);
  EXPECT_DOUBLE_EQ(dp_yield_strength(marked, 5e-3, 1.0), dp.kc_per_cohesion * (dp.cohesion_Pa - 2e8 * 1e-3));
  EXPECT_DOUBLE_EQ(marked.residual_kappa(), 4e-3 + (dp.cohesion_Pa - 2e6) / 2e8);
}

}  // namespace
}  // namespace sphfrac::testing
