// The set-up derives each physical constant once: the damage root follows the case's
// dimension, and the reader's quasi-static bound uses the solver's c_l.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "model_setup.hpp"
#include "shipped_case.hpp"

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

}  // namespace
}  // namespace sphfrac
