// The set-up derives each physical constant once: the damage root follows the case's
// dimension, and the reader's quasi-static bound uses the solver's c_l; the Weibull flaw
// population of a 3-D prism is the plane specimen's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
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
    const std::string dim = "specimen.dimension=" + std::to_string(dimension);
    const CaseConfig root = shipped_case("wong_flaw_45", {dim, "material.damage_exponent=\"dimension_root\""});
    EXPECT_EQ(make_solver_config(root, SpecimenLayout{}).material.gk.root_exponent, dimension);
    const CaseConfig cube = shipped_case("wong_flaw_45", {dim, "material.damage_exponent=\"cube_root\""});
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

}  // namespace
}  // namespace sphfrac
