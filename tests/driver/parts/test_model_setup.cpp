// The set-up derives each physical constant once: the damage root follows the case's
// dimension, and the reader's quasi-static bound uses the solver's c_l; the Weibull flaw
// population of a 3-D prism is the plane specimen's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "model_setup.hpp"
#include "shipped_case.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

using testing::shipped_case;

TEST(ModelSetup, DimensionRootDamageUsesTheCaseDimension) {
  for (int dimension : {2, 3}) {
    // The 3-D cohesion from the UCS is higher, so is its crack-band modulus: the 3-D gypsum's G_II.
    const std::string dim = "specimen.dimension=" + std::to_string(dimension), toughness = "material.shear_fracture_energy_J_m2=367.75";
    const CaseConfig root = shipped_case("wong_flaw_45", {dim, toughness, "material.damage_exponent=\"dimension_root\""});
    EXPECT_EQ(make_solver_config(root, SpecimenLayout{}).material.gk.root_exponent, dimension);
    const CaseConfig cube = shipped_case("wong_flaw_45", {dim, toughness, "material.damage_exponent=\"cube_root\""});
    EXPECT_EQ(make_solver_config(cube, SpecimenLayout{}).material.gk.root_exponent, 3);
  }
}

// c_l = sqrt((K + 4G/3) / rho) from E and nu written out here, against the bound the reader
// enforces (loading.platen_speed_m_s <= 0.01 c_l) and the modulus the solver steps with.
TEST(ModelSetup, ReaderBoundAndSolverShareThePWaveSpeed) {
  const CaseConfig base = shipped_case("wong_flaw_45", {});
  const auto& m = base.material;
  const double K = m.young_modulus_Pa / (3.0 * (1.0 - 2.0 * m.poisson_ratio));
  const double G = m.young_modulus_Pa / (2.0 * (1.0 + m.poisson_ratio));
  const double c_l = std::sqrt((K + 4.0 * G / 3.0) / m.density_kg_m3);
  EXPECT_NEAR(make_solver_config(base, SpecimenLayout{}).material.elastic.p_wave_modulus(), K + 4.0 * G / 3.0,
              1e-12 * K);
  std::ostringstream below, above;
  below.precision(17);
  above.precision(17);
  below << "loading.platen_speed_m_s=" << 0.01 * c_l * (1.0 - 1e-9);
  above << "loading.platen_speed_m_s=" << 0.01 * c_l * (1.0 + 1e-9);
  EXPECT_NO_THROW(shipped_case("wong_flaw_45", {below.str()}));
  EXPECT_THROW(shipped_case("wong_flaw_45", {above.str()}), CaseError);
}

// Weibull flaws per particle volume (physics.md 3.3): k comes from sigma_t over the
// specimen's volume (lattice area x thickness in 2-D, lattice volume in 3-D), so the
// thickness drops out of the population: its j-th flaw activates at (j / (k V))^(1/m)
// E-strain in both. The weakest flaws of the specimen are the same thresholds; a 3-D
// particle, holding dp/T of a 2-D particle's volume, holds that fraction of its flaws.
template <int Dim>
std::vector<double> weakest_thresholds(const Specimen<Dim>& s, int count) {
  std::vector<double> eps;
  for (int i = 0; i < s.solids; ++i) eps.push_back(s.particles.flaw_eps_min(i));
  std::partial_sort(eps.begin(), eps.begin() + count, eps.end());
  eps.resize(count);
  return eps;
}

TEST(ModelSetup, ThreeDimensionalPrismKeepsThePlaneSpecimensFlawPopulation) {
  const std::vector<std::string> o = {"specimen.particle_spacing_m=2e-3"};
  const CaseConfig plane_config = shipped_case("wong_flaw_45", o);
  const CaseConfig solid_config = shipped_case("wong_flaw_45_3d", o);
  Specimen<2> plane = build_specimen<2>(plane_config);
  Specimen<3> solid = build_specimen<3>(solid_config);
  const long plane_flaws = assign_weibull_flaws(plane_config, plane);
  const long solid_flaws = assign_weibull_flaws(solid_config, solid);
  const auto plane_weakest = weakest_thresholds(plane, 5), solid_weakest = weakest_thresholds(solid, 5);
  for (int j = 0; j < 5; ++j) {
    const double expected = 3.2e6 / 5.96e9 * std::pow(j + 1.0, 1.0 / 9.0);  // (sigma_t / E) j^(1/m)
    EXPECT_NEAR(plane_weakest[j] / expected, 1.0, 1e-12) << "flaw " << j + 1;
    EXPECT_NEAR(solid_weakest[j] / expected, 1.0, 1e-12) << "flaw " << j + 1;
  }
  // Flaws are drawn until every particle has one (about N ln N): the 13 layers draw more,
  // at higher thresholds (coupon-collector statistics; not asserted here, see
  // tests/material/test_weibull_flaws.cpp).
  double plane_mean = 0.0, solid_mean = 0.0;
  for (int i = 0; i < plane.solids; ++i) plane_mean += plane.particles.flaw_count(i);
  for (int i = 0; i < solid.solids; ++i) solid_mean += solid.particles.flaw_count(i);
  plane_mean /= plane.solids;
  solid_mean /= solid.solids;
  std::cout << "Weibull flaws at 2 mm: 2-D " << plane_flaws << " (" << plane_mean << " per particle), 3-D "
            << solid_flaws << " (" << solid_mean << " per particle)\n";
}

// (R47) The shipped gypsum's G_II = 139.07 J/m^2 with a band 3 spacings wide:
// H = 3 dp A (c0^2 - c_res^2) / (2 G_II) with A = 3/sqrt(13) (phi = 30 deg), c0 = 10.7726 MPa,
// c_res = 2.15 MPa, i.e. 1 GPa per unit kappa^p at dp = 1 mm and 0.5 GPa at 0.5 mm, each
// particle by its own smoothing length h = 1.3 dp.
TEST(ModelSetup, CrackBandSofteningFollowsTheParticleSize) {
  const DruckerPragerParams dp = make_solver_config(shipped_case("wong_flaw_45", {}), SpecimenLayout{}).material.drucker_prager;
  EXPECT_EQ(dp.softening_Pa, 0.0);
  EXPECT_NEAR(dp.at_smoothing_length(1.3e-3).softening_Pa / 1e9, 1.0, 1e-5);
  EXPECT_NEAR(dp.at_smoothing_length(0.65e-3).softening_Pa / 0.5e9, 1.0, 1e-5);
  // The unregularised choice: one modulus at every spacing.
  const DruckerPragerParams plain = make_solver_config(shipped_case("wong_flaw_45", {"material.shear_fracture_energy_J_m2=0",
                                                                                     "material.softening_modulus_Pa=1e9"}),
                                                       SpecimenLayout{})
                                        .material.drucker_prager;
  EXPECT_EQ(plain.at_smoothing_length(0.65e-3).softening_Pa, 1e9);
}

// (R47) The plateau regularised by a band slip: 30 um over a band 3 spacings wide needs
// kappa^p = 0.01 at dp = 1 mm and 0.02 at 0.5 mm, and the multiplier 0.01 is the floor (2 mm:
// 0.01, not 0.005). The slip alone scales at every spacing; the multiplier alone is the same
// everywhere.
TEST(ModelSetup, SofteningOnsetSlipGivesEachParticleSizeItsOwnOnset) {
  const auto onset = [](std::vector<std::string> overrides, double h) {
    overrides.insert(overrides.begin(), {"material.softening_onset_averaging_radius_m=0",
                                         "material.softening_onset_slip_m=3e-5"});
    return make_solver_config(shipped_case("wong_flaw_45", overrides), SpecimenLayout{})
        .material.drucker_prager.at_smoothing_length(h)
        .softening_onset;
  };
  EXPECT_EQ(onset({}, 2.6e-3), 0.01);
  EXPECT_EQ(onset({}, 1.3e-3), 0.01);
  EXPECT_NEAR(onset({}, 0.65e-3), 0.02, 1e-12);
  EXPECT_NEAR(onset({"material.softening_onset_plastic_multiplier=0"}, 2.6e-3), 0.005, 1e-12);
  EXPECT_EQ(onset({"material.softening_onset_slip_m=0"}, 0.65e-3), 0.01);
}

// (R47, nonlocal onset, shipped) the radius reaches the solver, the multiplier is the onset the
// average is compared with at every spacing, and no slip rule is left beside it.
TEST(ModelSetup, NonlocalOnsetHandsTheRadiusAndOneOnsetToTheSolver) {
  const auto dp = make_solver_config(shipped_case("wong_flaw_45", {}), SpecimenLayout{}).material.drucker_prager;
  EXPECT_EQ(dp.onset_averaging_radius_m, 3e-3);
  EXPECT_EQ(dp.softening_onset_h_m, 0.0);
  EXPECT_EQ(dp.at_smoothing_length(0.325e-3).softening_onset, 0.01);
  EXPECT_EQ(dp.at_smoothing_length(2.6e-3).softening_onset, 0.01);
  EXPECT_EQ(dp.with_marked_onset(0.0).softening_onset, kDpNoBreak);
}

// Fraction of the solids whose weakest flaw opens above strain eps.
template <int Dim>
double fraction_weakest_above(const Specimen<Dim>& specimen, double eps) {
  int above = 0;
  for (int i = 0; i < specimen.solids; ++i) above += specimen.particles.flaw_eps_min(i) > eps;
  return double(above) / specimen.solids;
}

// Draws the case's flaws and compares the solids' weakest flaws with exp(-k V eps^m), the
// probability that a particle drawing for volume V has none below eps.
template <int Dim>
void expect_weakest_flaws_drawn_for(const CaseConfig& config, std::optional<double> draw_volume_m3) {
  Specimen<Dim> specimen = build_specimen<Dim>(config);
  assign_weibull_flaws(config, specimen);
  const double volume = particle_volume_m3<Dim>(config, specimen);
  const double k = weibull_k_per_m3(config, specimen.solids * volume);
  const double v = draw_volume_m3.value_or(volume);
  for (const double p_above : {0.8, 0.5, 0.2}) {
    const double eps = std::pow(-std::log(p_above) / (k * v), 1.0 / config.material.weibull_m);
    EXPECT_NEAR(fraction_weakest_above(specimen, eps), p_above, 0.03) << "eps = " << eps;
    if (p_above == 0.5)
      std::cout << specimen.solids << " particles: median weakest flaw " << config.material.young_modulus_Pa * eps * 1e-6
                << " MPa\n";
  }
}

// (R32 against R48) By default a particle draws the flaws of its own volume, so one 4 times
// smaller (1 mm against 2 mm) is stronger; with material.flaw_reference_volume_m3 every
// particle, at any spacing and in 3-D too, draws for V_ref.
TEST(ModelSetup, FlawsByReferenceVolumeDoNotDependOnTheSpacing) {
  const double v_ref = 2.54e-8;  // m^3, the 1 mm plane particle's volume (1 mm x 1 mm x 25.4 mm)
  const std::string by_reference = "material.flaw_reference_volume_m3=2.54e-8";
  for (const std::string spacing : {"2e-3", "1e-3"}) {
    SCOPED_TRACE("2-D at " + spacing + " m");
    const std::string o = "specimen.particle_spacing_m=" + spacing;
    expect_weakest_flaws_drawn_for<2>(shipped_case("wong_flaw_45", {o}), std::nullopt);
    expect_weakest_flaws_drawn_for<2>(shipped_case("wong_flaw_45", {o, by_reference}), v_ref);
  }
  SCOPED_TRACE("3-D at 2 mm");
  expect_weakest_flaws_drawn_for<3>(shipped_case("wong_flaw_45_3d", {"specimen.particle_spacing_m=2e-3", by_reference}),
                                    v_ref);
}

}  // namespace
}  // namespace sphfrac
