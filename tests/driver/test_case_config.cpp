// Case-file reader: the shipped cases parse, defaults are filled, overrides apply, and every
// malformed or out-of-range input throws CaseError naming the offending key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case_config.hpp"
#include "driver/expect_case_error.hpp"

#ifndef SPHFRAC_CASES_DIR
#error "SPHFRAC_CASES_DIR must point at the repository's cases/ folder"
#endif

namespace sphfrac {
namespace {

const std::string kCasesDir = SPHFRAC_CASES_DIR;

const std::string kSpecimen = R"(
[specimen]
shape = "rectangle"
width_m = 0.02
height_m = 0.04
particle_spacing_m = 1.0e-3
)";
const std::string kRun = R"(
[run]
max_steps = 100
)";

// The smallest valid case, with extra text (dotted keys or other sections) in front.
std::string minimal_case_with(const std::string& extra = "") { return extra + kSpecimen + kRun; }

using testing::expect_case_error;

std::string read_text(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// ---- shipped cases ---------------------------------------------------------------------

const std::vector<std::string> kShippedCases = {"gypsum_intact", "wong_flaw_0",  "wong_flaw_30",
                                                "wong_flaw_45",  "wong_flaw_60", "wong_flaw_75",
                                                "wong_flaw_90",  "wong_two_flaw_2a_30_30",
                                                "wong_two_flaw_2a_30_0", "wong_two_flaw_2a_30_90",
                                                "brazilian_disc_40", "brazilian_disc_54", "brazilian_flattened_40",
                                                "brazilian_flattened_54", "brazilian_jaws_40", "brazilian_jaws_54",
                                                "elastic_block", "wong_flaw_45_3d", "brazilian_cylinder_40_3d",
                                                "brazilian_flattened_40_3d", "brazilian_jaws_40_3d", "wong_flaw_45_refined",
                                                "three_point_bending", "three_point_bending_3d"};

TEST(ShippedCases, EveryCaseParsesAndIsNamedAfterItsFile) {
  for (const std::string& name : kShippedCases) {
    SCOPED_TRACE(name);
    const CaseConfig config = load_case(kCasesDir + "/" + name + ".toml", {});
    EXPECT_EQ(config.name, name);
  }
}

TEST(ShippedCases, WongFlawCasesHaveOneCentredFlawAtTheAngleInTheirName) {
  for (const double angle_deg : {0.0, 30.0, 45.0, 60.0, 75.0, 90.0}) {
    const std::string name = "wong_flaw_" + std::to_string(static_cast<int>(angle_deg));
    SCOPED_TRACE(name);
    const CaseConfig config = load_case(kCasesDir + "/" + name + ".toml", {});
    ASSERT_EQ(config.flaws.size(), 1u);
    EXPECT_DOUBLE_EQ(config.flaws[0].angle_deg, angle_deg);
    EXPECT_DOUBLE_EQ(config.flaws[0].length_m, 0.0127);
    EXPECT_DOUBLE_EQ(config.flaws[0].aperture_m, 0.0013);
    EXPECT_DOUBLE_EQ(config.flaws[0].center_x_m, 0.0);
    EXPECT_DOUBLE_EQ(config.flaws[0].center_y_m, 0.0);
  }
}

TEST(ShippedCases, GypsumIntactIsTheCoupledModelWithoutFlaw) {
  const CaseConfig config = load_case(kCasesDir + "/gypsum_intact.toml", {});
  EXPECT_TRUE(config.flaws.empty());
  EXPECT_DOUBLE_EQ(config.specimen.width_m, 0.0762);
  EXPECT_DOUBLE_EQ(config.specimen.height_m, 0.1524);
  EXPECT_DOUBLE_EQ(config.specimen.particle_spacing_m, 1.0e-3);
  const MaterialConfig& m = config.material;
  EXPECT_EQ(m.plasticity, MaterialConfig::Plasticity::drucker_prager);
  EXPECT_DOUBLE_EQ(m.friction_angle_deg, 30.0);
  EXPECT_DOUBLE_EQ(m.dilatancy_angle_deg, 0.0);
  EXPECT_EQ(m.ucs_Pa, 34.5e6);
  EXPECT_FALSE(m.cohesion_Pa.has_value());
  EXPECT_EQ(m.damage, MaterialConfig::Damage::grady_kipp);
  EXPECT_DOUBLE_EQ(m.weibull_m, 9.0);
  EXPECT_EQ(m.tensile_strength_Pa, 3.2e6);
  EXPECT_EQ(m.coupling, MaterialConfig::Coupling::spectral_split);
  EXPECT_DOUBLE_EQ(config.loading.platen_speed_m_s, 0.0625);
  EXPECT_EQ(config.loading.contact, LoadingConfig::Contact::frictionless);
  EXPECT_EQ(config.run.stop_after_peak_fraction, 0.7);
  EXPECT_EQ(config.run.target_axial_strain, 0.015);
  EXPECT_DOUBLE_EQ(m.softening_onset_plastic_multiplier, 0.01);
  EXPECT_DOUBLE_EQ(m.softening_onset_averaging_radius_m, 3.0e-3);  // the nonlocal onset, over 3 mm
  EXPECT_DOUBLE_EQ(m.softening_onset_slip_m, 0.0);
  EXPECT_DOUBLE_EQ(m.softening_modulus_Pa, 0.0);
  EXPECT_DOUBLE_EQ(m.shear_fracture_energy_J_m2, 139.07);  // crack band, 1 GPa per unit kappa^p at 1 mm
  EXPECT_DOUBLE_EQ(m.shear_band_width_spacings, 3.0);
  EXPECT_DOUBLE_EQ(m.residual_cohesion_Pa, 2.15e6);
}

TEST(ShippedCases, ElasticBlockIsASmallElasticSquare) {
  const CaseConfig config = load_case(kCasesDir + "/elastic_block.toml", {});
  EXPECT_DOUBLE_EQ(config.specimen.width_m, 0.02);
  EXPECT_DOUBLE_EQ(config.specimen.height_m, 0.02);
  EXPECT_EQ(config.material.plasticity, MaterialConfig::Plasticity::none);
  EXPECT_EQ(config.material.damage, MaterialConfig::Damage::none);
}

std::string shortest(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// cases/README.md and README.md state the gypsum cases' loading and stops: every gypsum case
// has the same ones, and the text gives the numbers the files hold.
TEST(ShippedCases, ReadmesStateTheGypsumCasesLoadingAndStops) {
  const CaseConfig reference = load_case(kCasesDir + "/gypsum_intact.toml", {});
  for (const std::string& name : kShippedCases) {
    if (name == "elastic_block") continue;
    SCOPED_TRACE(name);
    const CaseConfig config = load_case(kCasesDir + "/" + name + ".toml", {});
    if (is_disc(config.specimen.shape)) continue;  // loaded slower, stops at half
    if (!config.experiment.kind.empty()) continue;  // not compression (the beams)
    EXPECT_EQ(config.loading.platen_speed_m_s, reference.loading.platen_speed_m_s);
    EXPECT_EQ(config.run.stop_after_peak_fraction, reference.run.stop_after_peak_fraction);
    EXPECT_EQ(config.run.target_axial_strain, reference.run.target_axial_strain);
  }
  ASSERT_TRUE(reference.run.stop_after_peak_fraction && reference.run.target_axial_strain);
  const std::string speed = shortest(reference.loading.platen_speed_m_s) + " m/s";
  const std::string peak = shortest(100.0 * *reference.run.stop_after_peak_fraction) + " % of the peak";
  const std::string strain = shortest(100.0 * *reference.run.target_axial_strain) + " % axial strain";
  const std::string cases_readme = read_text(kCasesDir + "/README.md");
  const std::string shipped =
      cases_readme.substr(0, cases_readme.find("## Overrides"));  // the "Shipped cases" part
  for (const std::string& fragment : {"each platen at " + speed, "below " + peak, "at " + strain}) {
    EXPECT_NE(shipped.find(fragment), std::string::npos) << "cases/README.md lacks: " << fragment;
  }
  const std::string readme = read_text(kCasesDir + "/../README.md");
  for (const std::string& fragment :
       {speed + " per platen", "below " + peak, "at " + strain}) {
    EXPECT_NE(readme.find(fragment), std::string::npos) << "README.md lacks: " << fragment;
  }
}

// Truncating a valid file anywhere must give a valid case or a CaseError, nothing else.
TEST(ShippedCases, EveryTruncationParsesOrThrowsCaseError) {
  const std::string text = read_text(kCasesDir + "/wong_flaw_30.toml");
  ASSERT_FALSE(text.empty());
  for (std::size_t length = 0; length <= text.size(); ++length) {
    try {
      parse_case(text.substr(0, length), {}, "truncated");
    } catch (const CaseError&) {
    }
  }
}

// ---- defaults and overrides ------------------------------------------------------------

TEST(Defaults, MinimalCaseFillsTheDocumentedDefaults) {
  const CaseConfig config = parse_case(minimal_case_with(), {}, "minimal");
  EXPECT_EQ(config.name, "minimal");
  EXPECT_DOUBLE_EQ(config.specimen.thickness_m, 0.0254);
  EXPECT_EQ(config.specimen.dimension, 2);
  EXPECT_TRUE(config.flaws.empty());

  const MaterialConfig& m = config.material;
  EXPECT_DOUBLE_EQ(m.density_kg_m3, 1600.0);
  EXPECT_DOUBLE_EQ(m.young_modulus_Pa, 5.96e9);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.2);
  EXPECT_EQ(m.plasticity, MaterialConfig::Plasticity::none);
  EXPECT_DOUBLE_EQ(m.friction_angle_deg, 30.0);
  EXPECT_EQ(m.ucs_Pa, 34.5e6);
  EXPECT_FALSE(m.cohesion_Pa.has_value());
  EXPECT_EQ(m.dp_integration, MaterialConfig::DpIntegration::implicit_return);
  EXPECT_DOUBLE_EQ(m.softening_modulus_Pa, 0.0);
  EXPECT_EQ(m.damage, MaterialConfig::Damage::none);
  EXPECT_DOUBLE_EQ(m.weibull_m, 9.0);
  EXPECT_EQ(m.tensile_strength_Pa, 3.2e6);
  EXPECT_FALSE(m.weibull_k_per_m3.has_value());
  EXPECT_DOUBLE_EQ(m.crack_speed_factor, 0.4);
  EXPECT_EQ(m.damage_exponent, MaterialConfig::DamageExponent::cube_root);
  EXPECT_EQ(m.growth_length, MaterialConfig::GrowthLength::two_h);
  EXPECT_FALSE(m.degrade_cohesion);
  EXPECT_EQ(m.seed, 1u);

  const SphConfig& s = config.sph;
  EXPECT_EQ(s.kernel, SphConfig::Kernel::cubic_spline);
  EXPECT_DOUBLE_EQ(s.h_over_dp, 1.3);
  EXPECT_DOUBLE_EQ(s.viscosity_alpha, 1.0);
  EXPECT_DOUBLE_EQ(s.viscosity_beta, 1.0);
  EXPECT_DOUBLE_EQ(s.viscosity_eta2_factor, 0.01);
  EXPECT_DOUBLE_EQ(s.artificial_stress_epsilon, 0.0);
  EXPECT_EQ(s.artificial_stress_exponent, 4);
  EXPECT_DOUBLE_EQ(s.cfl, 0.2);
  EXPECT_DOUBLE_EQ(s.skin_over_h, 0.1);
  EXPECT_FALSE(s.gradient_correction);

  EXPECT_DOUBLE_EQ(config.loading.platen_speed_m_s, 0.05);
  EXPECT_EQ(config.loading.contact, LoadingConfig::Contact::frictionless);
  EXPECT_EQ(config.loading.platen_rows, 3);

  EXPECT_EQ(config.run.max_steps, 100);
  EXPECT_FALSE(config.run.end_time_s.has_value());
  EXPECT_EQ(config.output.history_every_steps, 100);
  EXPECT_EQ(config.output.snapshot_every_steps, 0);
  EXPECT_TRUE(config.output.write_png);
}

TEST(Defaults, SpacingDefaultsToOneMillimetre) {
  const CaseConfig config = parse_case(
      "[specimen]\nshape = 'rectangle'\nwidth_m = 0.05\nheight_m = 0.05\n" + kRun, {}, "c");
  EXPECT_DOUBLE_EQ(config.specimen.particle_spacing_m, 1.0e-3);
}

TEST(Defaults, IntegerValuesAreAcceptedForFloatKeys) {
  const CaseConfig config =
      parse_case(minimal_case_with("material.young_modulus_Pa = 6000000000\n"), {}, "c");
  EXPECT_DOUBLE_EQ(config.material.young_modulus_Pa, 6.0e9);
}

TEST(Defaults, DiscSpecimenWithCohesionAndWeibullK) {
  const CaseConfig config = parse_case(R"(
[specimen]
shape = "disc"
diameter_m = 0.05
particle_spacing_m = 0.5e-3
[material]
plasticity = "drucker_prager"
cohesion_Pa = 10.77e6
damage = "grady_kipp"
weibull_k_per_m3 = 9.14e32
[run]
end_time_s = 1.0e-3
)",
                                       {}, "disc");
  EXPECT_EQ(config.specimen.shape, SpecimenConfig::Shape::disc);
  EXPECT_DOUBLE_EQ(config.specimen.diameter_m, 0.05);
  EXPECT_EQ(config.material.cohesion_Pa, 10.77e6);
  EXPECT_FALSE(config.material.ucs_Pa.has_value());
  EXPECT_EQ(config.material.weibull_k_per_m3, 9.14e32);
  EXPECT_FALSE(config.material.tensile_strength_Pa.has_value());
  EXPECT_EQ(config.run.end_time_s, 1.0e-3);
}

TEST(Overrides, ReplaceFileValuesAndFillMissingSections) {
  const CaseConfig config = parse_case(
      minimal_case_with("[sph]\ncfl = 0.3\n"),
      {"sph.cfl=0.1", "sph.kernel=\"wendland_c2\"", "output.write_png=false", "run.max_steps=7",
       " material.plasticity = drucker_prager ", "loading.contact=bonded"},
      "c");
  EXPECT_DOUBLE_EQ(config.sph.cfl, 0.1);
  EXPECT_EQ(config.sph.kernel, SphConfig::Kernel::wendland_c2);
  EXPECT_FALSE(config.output.write_png);
  EXPECT_EQ(config.run.max_steps, 7);
  EXPECT_EQ(config.material.plasticity, MaterialConfig::Plasticity::drucker_prager);
  EXPECT_EQ(config.loading.contact, LoadingConfig::Contact::bonded);
}

TEST(Overrides, LastOverrideOfAKeyWins) {
  const CaseConfig config = parse_case(minimal_case_with(), {"sph.cfl=0.1", "sph.cfl=0.15"}, "c");
  EXPECT_DOUBLE_EQ(config.sph.cfl, 0.15);
}

TEST(Overrides, FlawKeysAreAddressedByIndex) {
  const CaseConfig config = load_case(kCasesDir + "/wong_flaw_30.toml", {"flaws[0].angle_deg=60"});
  ASSERT_EQ(config.flaws.size(), 1u);
  EXPECT_DOUBLE_EQ(config.flaws[0].angle_deg, 60.0);
}

// ---- errors: files, syntax, structure ---------------------------------------------------

TEST(CaseErrors, MissingFile) {
  EXPECT_THROW(load_case(kCasesDir + "/no_such_case.toml", {}), CaseError);
  EXPECT_THROW(load_case(kCasesDir, {}), CaseError);  // a directory
}

TEST(CaseErrors, SyntaxErrorNamesTheLine) {
  expect_case_error(minimal_case_with("[sph\ncfl = 0.1\n"), "line 1");
}

TEST(CaseErrors, DuplicateKeyIsASyntaxError) {
  expect_case_error(minimal_case_with("[sph]\ncfl = 0.1\ncfl = 0.2\n"), "line 3");
}

TEST(CaseErrors, UnknownSection) {
  expect_case_error(minimal_case_with("[solver]\ncfl = 0.1\n"), "unknown section 'solver'");
}

TEST(CaseErrors, UnknownTopLevelKey) {
  expect_case_error(minimal_case_with("title = 'x'\n"), "unknown key 'title'");
}

TEST(CaseErrors, UnknownKeyInSection) {
  expect_case_error(minimal_case_with("[sph]\nkernal = 'cubic_spline'\n"),
                    "unknown key 'sph.kernal'");
}

TEST(CaseErrors, MisspeltRequiredKeyIsReportedAsUnknownFirst) {
  expect_case_error("[specimen]\nshape = 'rectangle'\nwidht_m = 0.02\nheight_m = 0.02\n" + kRun,
                    "unknown key 'specimen.widht_m'");
}

TEST(CaseErrors, SectionThatIsNotATable) {
  expect_case_error(minimal_case_with("sph = 3\n"), "'sph' must be a table");
}

TEST(CaseErrors, MissingSpecimenShape) {
  expect_case_error("[specimen]\nwidth_m = 0.02\nheight_m = 0.02\n" + kRun,
                    "missing required key 'specimen.shape'");
}

TEST(CaseErrors, MissingRectangleHeight) {
  expect_case_error("[specimen]\nshape = 'rectangle'\nwidth_m = 0.02\n" + kRun,
                    "missing required key 'specimen.height_m'");
}

TEST(CaseErrors, DiameterOfARectangle) {
  expect_case_error(
      "[specimen]\nshape = 'rectangle'\nwidth_m = 0.02\nheight_m = 0.02\ndiameter_m = 0.02\n" +
          kRun,
      "specimen.diameter_m");
}

TEST(CaseErrors, MissingStopCriterion) { expect_case_error(kSpecimen, "run.max_steps"); }

// ---- errors: types ------------------------------------------------------------------------

TEST(CaseErrors, StringForANumber) {
  expect_case_error(minimal_case_with("material.young_modulus_Pa = 'big'\n"),
                    "material.young_modulus_Pa must be a number");
}

TEST(CaseErrors, FloatForAnInteger) {
  expect_case_error(minimal_case_with("loading.platen_rows = 3.0\n"),
                    "loading.platen_rows must be an integer");
}

TEST(CaseErrors, FractionalArtificialStressExponent) {
  expect_case_error(minimal_case_with("sph.artificial_stress_exponent = 2.5\n"),
                    "sph.artificial_stress_exponent must be an integer");
  expect_case_error(minimal_case_with("sph.artificial_stress_exponent = 9\n"), "sph.artificial_stress_exponent");
}

TEST(CaseErrors, DimensionIsTwoOrThree) {
  EXPECT_EQ(parse_case(minimal_case_with(), {"specimen.dimension=3"}, "c").specimen.dimension, 3);
  for (const char* bad : {"specimen.dimension=1", "specimen.dimension=4"})
    expect_case_error(minimal_case_with(), {bad}, "specimen.dimension = " + std::string(bad).substr(19) +
                                                      " is outside the allowed range [2, 3]");
  expect_case_error(minimal_case_with(), {"specimen.dimension=2.5"}, "specimen.dimension must be an integer");
}

// A 3-D specimen has at least one particle layer through its thickness, and its particle
// count (checked against the limit) counts the layers.
TEST(CaseErrors, ThreeDimensionalThicknessHoldsALayerAndCountsInTheParticleLimit) {
  EXPECT_EQ(parse_case(minimal_case_with(), {"specimen.dimension=3", "specimen.thickness_m=1e-3"}, "c").specimen.thickness_m,
            1e-3);
  expect_case_error(minimal_case_with(), {"specimen.dimension=3", "specimen.thickness_m=0.9e-3"},
                    "specimen.thickness_m = 0.0009 is outside the allowed range [0.001, inf) in 3-D");
  // 2-D: the thickness is only the out-of-plane extent of the plane-strain forces.
  EXPECT_EQ(parse_case(minimal_case_with(), {"specimen.thickness_m=0.9e-3"}, "c").specimen.thickness_m, 0.9e-3);
  // 20 x 40 mm at 0.01 mm is 8e6 particles in 2-D; 1 m thick in 3-D it is 8e11.
  const std::vector<std::string> fine = {"specimen.particle_spacing_m=1e-5", "specimen.thickness_m=1"};
  EXPECT_NO_THROW(parse_case(minimal_case_with(), fine, "c"));
  std::vector<std::string> fine_3d = fine;
  fine_3d.push_back("specimen.dimension=3");
  expect_case_error(minimal_case_with(), fine_3d, "particles, more than the limit");
}

TEST(CaseErrors, DruckerPragerConeNeedsAUniaxialLimitToMatchTheUcs) {
  const CaseConfig defaults = parse_case(minimal_case_with(), {}, "c");
  EXPECT_EQ(defaults.material.drucker_prager_cone, DruckerPragerCone::plane_strain);
  EXPECT_EQ(parse_case(minimal_case_with(), {"material.drucker_prager_cone=\"inner\""}, "c").material.drucker_prager_cone,
            DruckerPragerCone::inner);
  expect_case_error(minimal_case_with(), {"material.drucker_prager_cone=\"middle\""}, "material.drucker_prager_cone");
  // The outer cone has no plane-strain uniaxial limit past phi = 42.2 deg: no cohesion
  // matches a UCS there, but a given cohesion is fine, and so is 3-D.
  const std::vector<std::string> wide = {"material.drucker_prager_cone=\"outer\"", "material.friction_angle_deg=45"};
  expect_case_error(minimal_case_with(), wide, "material.friction_angle_deg = 45 with drucker_prager_cone = outer in 2-D");
  std::vector<std::string> given = wide;
  given.push_back("material.cohesion_Pa=5e6");
  EXPECT_NO_THROW(parse_case(minimal_case_with(), given, "c"));
  std::vector<std::string> solid = wide;
  solid.push_back("specimen.dimension=3");
  EXPECT_NO_THROW(parse_case(minimal_case_with(), solid, "c"));
}

TEST(CaseErrors, FractionalMaxSteps) {
  expect_case_error(kSpecimen + "[run]\nmax_steps = 10.5\n", "run.max_steps must be an integer");
}

TEST(CaseErrors, IntegerForABoolean) {
  expect_case_error(minimal_case_with("output.write_png = 1\n"),
                    "output.write_png must be a boolean");
}

TEST(CaseErrors, StringForABoolean) {
  expect_case_error(minimal_case_with("material.degrade_cohesion = 'yes'\n"),
                    "material.degrade_cohesion");
}

TEST(CaseErrors, NumberForAChoice) {
  expect_case_error(minimal_case_with("sph.kernel = 2\n"), "sph.kernel must be a string");
}

TEST(CaseErrors, FlawsAsATableInsteadOfAnArray) {
  expect_case_error(minimal_case_with("[flaws]\nlength_m = 0.001\n"), "flaws must be an array");
}

// ---- errors: enumerations -------------------------------------------------------------------

TEST(CaseErrors, UnknownKernel) {
  expect_case_error(minimal_case_with("sph.kernel = 'gaussian'\n"), "sph.kernel = \"gaussian\"");
}

TEST(CaseErrors, UnknownPlasticity) {
  expect_case_error(minimal_case_with("material.plasticity = 'von_mises'\n"),
                    "material.plasticity");
}

TEST(CaseErrors, UnknownShape) {
  expect_case_error("[specimen]\nshape = 'square'\nwidth_m = 0.02\n" + kRun, "specimen.shape");
}

TEST(CaseErrors, EnumStringsAreCaseSensitive) {
  expect_case_error(minimal_case_with("loading.contact = 'Bonded'\n"), "loading.contact");
}

// ---- errors: ranges ---------------------------------------------------------------------

TEST(CaseErrors, ZeroYoungModulus) {
  expect_case_error(minimal_case_with("material.young_modulus_Pa = 0.0\n"),
                    "material.young_modulus_Pa = 0 is outside the allowed range (0, inf)");
}

TEST(CaseErrors, NegativeYoungModulus) {
  expect_case_error(minimal_case_with("material.young_modulus_Pa = -5.96e9\n"),
                    "material.young_modulus_Pa");
}

TEST(CaseErrors, InfiniteYoungModulus) {
  expect_case_error(minimal_case_with("material.young_modulus_Pa = inf\n"),
                    "material.young_modulus_Pa must be a finite number");
}

TEST(CaseErrors, ZeroDensity) {
  expect_case_error(minimal_case_with("material.density_kg_m3 = 0\n"), "material.density_kg_m3");
}

TEST(CaseErrors, PoissonRatioOfOneHalf) {
  expect_case_error(minimal_case_with("material.poisson_ratio = 0.5\n"),
                    "material.poisson_ratio = 0.5 is outside the allowed range (-1, 0.5)");
}

TEST(CaseErrors, PoissonRatioNotANumber) {
  expect_case_error(minimal_case_with("material.poisson_ratio = nan\n"), "material.poisson_ratio");
}

TEST(CaseErrors, FrictionAngleOf70Degrees) {
  expect_case_error(minimal_case_with("material.friction_angle_deg = 70\n"),
                    "material.friction_angle_deg");
}

TEST(CaseErrors, DilatancyAboveFriction) {
  expect_case_error(
      minimal_case_with("material.friction_angle_deg = 30\nmaterial.dilatancy_angle_deg = 31\n"),
      "material.dilatancy_angle_deg");
}

TEST(CaseErrors, BothCohesionAndUcs) {
  expect_case_error(minimal_case_with("material.cohesion_Pa = 1e7\nmaterial.ucs_Pa = 3e7\n"),
                    "material.ucs_Pa");
}

TEST(CaseErrors, BothWeibullKAndTensileStrength) {
  expect_case_error(
      minimal_case_with("material.weibull_k_per_m3 = 1e30\nmaterial.tensile_strength_Pa = 3e6\n"),
      "material.tensile_strength_Pa");
}

TEST(CaseErrors, ResidualCohesionAboveCohesion) {
  expect_case_error(
      minimal_case_with("material.cohesion_Pa = 1e6\nmaterial.residual_cohesion_Pa = 2e6\n"),
      "material.residual_cohesion_Pa = 2e+06 is outside the allowed range "
      "[0, material.cohesion_Pa = 1e+06]");
}

// With ucs_Pa (the default, and every shipped case) the bound is the cohesion the solver
// derives from it and the friction angle: 10.77 MPa for 34.5 MPa at 30 deg, 9.10 MPa at 45 deg.
TEST(CaseErrors, ResidualCohesionAboveCohesionFromUcs) {
  expect_case_error(minimal_case_with("material.residual_cohesion_Pa = 11e6\n"),
                    "material.residual_cohesion_Pa = 1.1e+07 is outside the allowed range "
                    "[0, c = 1.07726e+07] (c derived from the default material.ucs_Pa = 3.45e+07 "
                    "and material.friction_angle_deg = 30)");
  expect_case_error(minimal_case_with("material.ucs_Pa = 10e6\nmaterial.residual_cohesion_Pa = 3.2e6\n"),
                    "[0, c = 3.1225e+06] (c derived from material.ucs_Pa = 1e+07 and "
                    "material.friction_angle_deg = 30)");
  expect_case_error(
      minimal_case_with("material.friction_angle_deg = 45\nmaterial.residual_cohesion_Pa = 10e6\n"),
      "material.residual_cohesion_Pa");
  EXPECT_NO_THROW(
      parse_case(minimal_case_with("material.residual_cohesion_Pa = 10e6\n"), {}, "c_res_below_c"));
  EXPECT_NO_THROW(parse_case(
      minimal_case_with("material.ucs_Pa = 10e6\nmaterial.residual_cohesion_Pa = 3.1e6\n"), {},
      "c_res_below_c_from_ucs"));
}

TEST(CaseErrors, SofteningFasterThanShearModulus) {
  expect_case_error(minimal_case_with("material.softening_modulus_Pa = 1e10\n"),
                    "material.softening_modulus_Pa");
}

// (R47) The crack band's H grows with the spacing; near G the band would snap back. The
// minimal case is 1 mm: G_II = 10 J/m^2 with beta = 3 gives H of about 14 GPa there.
TEST(CaseErrors, CrackBandTooSteepAtThisSpacingNamesTheCoarsestAllowed) {
  const std::string text = minimal_case_with(
      "material.plasticity = \"drucker_prager\"\nmaterial.residual_cohesion_Pa = 2e6\n"
      "material.shear_fracture_energy_J_m2 = 10\n");
  expect_case_error(text, "material.shear_fracture_energy_J_m2");
  expect_case_error(text, "the coarsest spacing allowed is");
  expect_case_error(text, "specimen.particle_spacing_m = 0.001");
  // The coarsest spacing it names is accepted, and G_II that makes H stay below the limit.
  EXPECT_NO_THROW(parse_case(text, {"specimen.particle_spacing_m=1e-4"}, "c"));
  EXPECT_NO_THROW(parse_case(text, {"material.shear_fracture_energy_J_m2=200"}, "c"));
}

TEST(CaseErrors, CrackBandAndSofteningModulusBothGiven) {
  expect_case_error(minimal_case_with("material.shear_fracture_energy_J_m2 = 100\n"
                                      "material.softening_modulus_Pa = 1e9\n"),
                    "give at most one");
}

// (R47) The onset slip sets kappa_0 = slip / (beta dp) per particle, not where kappa_0 would pass
// 1 (the minimal case is 1 mm, beta = 3: 3 mm of slip gives 1).
TEST(CaseErrors, SofteningOnsetSlipTooLargeForTheSpacingNamesTheFinestAllowed) {
  const std::string text = minimal_case_with("material.softening_onset_slip_m = 6e-3\n");
  expect_case_error(text, "material.softening_onset_slip_m");
  expect_case_error(text, "the finest spacing allowed is 0.002 m");
  EXPECT_NO_THROW(parse_case(text, {"specimen.particle_spacing_m=2e-3"}, "c"));
}

// (R47, nonlocal onset) one rule for the onset, a multiplier to compare the average with, and a
// radius that reaches past the particle (the minimal case is 1 mm: above 1 mm).
TEST(CaseErrors, NonlocalOnsetNeedsAMultiplierNoSlipAndARadiusAboveTheSpacing) {
  expect_case_error(minimal_case_with("material.softening_onset_plastic_multiplier = 0.01\n"
                                      "material.softening_onset_slip_m = 3e-5\n"
                                      "material.softening_onset_averaging_radius_m = 3e-3\n"),
                    "give at most one");
  expect_case_error(minimal_case_with("material.softening_onset_averaging_radius_m = 3e-3\n"),
                    "needs material.softening_onset_plastic_multiplier in (0, 1]");
  const std::string small = minimal_case_with("material.softening_onset_plastic_multiplier = 0.01\n"
                                              "material.softening_onset_averaging_radius_m = 1e-3\n");
  expect_case_error(small, "material.softening_onset_averaging_radius_m = 0.001 is outside the allowed range (0.001, 0.1]");
  EXPECT_NO_THROW(parse_case(small, {"specimen.particle_spacing_m=9e-4"}, "c"));
}

TEST(CaseErrors, WeibullExponentBelowOne) {
  expect_case_error(minimal_case_with("material.weibull_m = 0.5\n"), "material.weibull_m");
}

TEST(CaseErrors, ZeroCrackSpeedFactor) {
  expect_case_error(minimal_case_with("material.crack_speed_factor = 0\n"),
                    "material.crack_speed_factor");
}

TEST(CaseErrors, NegativeSeed) {
  expect_case_error(minimal_case_with("material.seed = -1\n"), "material.seed");
}

TEST(CaseErrors, SmoothingLengthRatioAboveTwo) {
  expect_case_error(minimal_case_with("sph.h_over_dp = 2.5\n"), "sph.h_over_dp");
}

TEST(CaseErrors, ZeroCfl) {
  expect_case_error(minimal_case_with("sph.cfl = 0\n"),
                    "sph.cfl = 0 is outside the allowed range (0, 0.5]");
}

TEST(CaseErrors, CflAboveOneHalf) {
  expect_case_error(minimal_case_with("sph.cfl = 0.6\n"), "sph.cfl");
}

TEST(CaseErrors, ZeroHistoryCadence) {
  expect_case_error(minimal_case_with("output.history_every_steps = 0\n"),
                    "output.history_every_steps");
}

TEST(CaseErrors, PeakFractionOfOne) {
  expect_case_error(kSpecimen + "[run]\nstop_after_peak_fraction = 1.0\n",
                    "run.stop_after_peak_fraction");
}

TEST(CaseErrors, PlatenTooFastForQuasiStaticLoading) {
  expect_case_error(minimal_case_with("loading.platen_speed_m_s = 30.0\n"), "quasi-static");
  expect_case_error(minimal_case_with("loading.platen_speed_m_s = 30.0\n"),
                    "loading.platen_speed_m_s");
}

TEST(CaseErrors, TooFewPlatenRowsForTheKernelSupport) {
  expect_case_error(minimal_case_with("sph.h_over_dp = 2.0\n"), "loading.platen_rows");
}

// Curved jaws load a plain disc only, with a radius above the disc's and at most 10 R; a jaw
// radius without jaws, or a chord wider than the disc, names its key.
TEST(CaseErrors, CurvedJawsNeedAPlainDiscAndARadiusAboveItsOwn) {
  const std::string jaws = "loading.platens=\"curved_jaws\"";
  expect_case_error(minimal_case_with(), {jaws}, "loading.platens");
  expect_case_error(minimal_case_with(), {jaws}, "applies only to specimen.shape = \"disc\"");
  const std::string disc = read_text(kCasesDir + "/brazilian_disc_40.toml");
  expect_case_error(disc, {jaws, "loading.jaw_radius_m=0.02"}, "loading.jaw_radius_m = 0.02 is outside the allowed range (0.02, 0.2]");
  expect_case_error(disc, {jaws, "loading.jaw_radius_m=0.3"}, "loading.jaw_radius_m");
  expect_case_error(disc, {"loading.jaw_radius_m=0.03"}, "loading.jaw_radius_m applies only to platens = \"curved_jaws\"");
  expect_case_error(disc, {jaws, "loading.platen_width_m=0.05"}, "loading.platen_width_m = 0.05 is outside the allowed range (0, 0.04]");
  expect_case_error(read_text(kCasesDir + "/brazilian_flattened_40.toml"), {jaws}, "loading.platens");
  EXPECT_NO_THROW(parse_case(disc, {jaws, "loading.jaw_radius_m=0.2"}, "jaws"));
}

TEST(CaseErrors, TwoPlatenRows) {
  expect_case_error(minimal_case_with("loading.platen_rows = 2\n"), "loading.platen_rows");
}

// ---- errors: specimen resolution and flaws -----------------------------------------------

TEST(CaseErrors, SpacingCoarserThanATenthOfTheSpecimen) {
  expect_case_error(minimal_case_with(), {"specimen.particle_spacing_m=0.003"},
                    "specimen.particle_spacing_m");
}

TEST(CaseErrors, TooManyParticles) {
  expect_case_error(
      "[specimen]\nshape = 'rectangle'\nwidth_m = 1.0\nheight_m = 1.0\nparticle_spacing_m = "
      "1e-4\n" +
          kRun,
      "specimen.particle_spacing_m = 0.0001 gives about 1e+08 particles");
}

const std::string kFlawHeader = "[[flaws]]\nlength_m = 0.005\naperture_m = 0.001\n";

TEST(CaseErrors, FlawOutsideTheSpecimen) {
  expect_case_error(minimal_case_with(kFlawHeader + "angle_deg = 0\ncenter_x_m = 0.009\n"),
                    "flaws[0] reaches outside the specimen");
}

TEST(CaseErrors, FlawThatOnlyFitsWhenUnrotated) {
  // 30 mm long: fits vertically in the 20 x 40 mm specimen, not horizontally.
  const std::string flaw = "[[flaws]]\nlength_m = 0.03\naperture_m = 0.001\nangle_deg = ";
  EXPECT_NO_THROW(parse_case(minimal_case_with(flaw + "90\n"), {}, "vertical"));
  expect_case_error(minimal_case_with(flaw + "0\n"), "flaws[0] reaches outside");
}

TEST(CaseErrors, CrossingFlawsOverlap) {
  expect_case_error(
      minimal_case_with(kFlawHeader + "angle_deg = 45\n" + kFlawHeader + "angle_deg = 135\n"),
      "flaws[1] overlaps flaws[0]");
}

TEST(CaseErrors, SeparateFlawsDoNotOverlap) {
  const CaseConfig config =
      parse_case(minimal_case_with(kFlawHeader + "angle_deg = 45\ncenter_y_m = -0.01\n" +
                                   kFlawHeader + "angle_deg = 45\ncenter_y_m = 0.01\n"),
                 {}, "two flaws");
  EXPECT_EQ(config.flaws.size(), 2u);
}

TEST(CaseErrors, ZeroFlawLength) {
  expect_case_error(minimal_case_with("[[flaws]]\nlength_m = 0\naperture_m = 0\nangle_deg = 0\n"),
                    "flaws[0].length_m");
}

TEST(CaseErrors, NegativeFlawAperture) {
  expect_case_error(
      minimal_case_with("[[flaws]]\nlength_m = 0.005\naperture_m = -1e-4\nangle_deg = 0\n"),
      "flaws[0].aperture_m");
}

TEST(CaseErrors, FlawAngleOf180Degrees) {
  expect_case_error(minimal_case_with(kFlawHeader + "angle_deg = 180\n"), "flaws[0].angle_deg");
}

TEST(CaseErrors, FlawWithoutAngle) {
  expect_case_error(minimal_case_with(kFlawHeader), "missing required key 'flaws[0].angle_deg'");
}

TEST(CaseErrors, UnknownFlawKey) {
  expect_case_error(minimal_case_with(kFlawHeader + "angle_deg = 0\nwidth_m = 0.001\n"),
                    "unknown key 'flaws[0].width_m'");
}

// ---- errors: overrides ------------------------------------------------------------------

TEST(CaseErrors, OverrideOfAnUnknownKey) {
  expect_case_error(minimal_case_with(), {"sph.kernal=cubic_spline"}, "unknown key 'sph.kernal'");
}

TEST(CaseErrors, OverrideOfAnUnknownSection) {
  expect_case_error(minimal_case_with(), {"solver.cfl=0.1"}, "unknown key 'solver.cfl'");
}

TEST(CaseErrors, OverrideWithAnOutOfRangeValue) {
  expect_case_error(minimal_case_with(), {"material.poisson_ratio=0.7"},
                    "material.poisson_ratio = 0.7 is outside the allowed range (-1, 0.5) (value "
                    "set by override)");
}

TEST(CaseErrors, OverrideWithAWrongType) {
  expect_case_error(minimal_case_with(), {"loading.platen_rows=3.0"},
                    "loading.platen_rows must be an integer");
}

TEST(CaseErrors, OverrideWithUnparsableNumberBecomesAStringAndFails) {
  expect_case_error(minimal_case_with(), {"sph.cfl=0.1.2"}, "sph.cfl must be a number");
}

TEST(CaseErrors, OverrideWithBadEnumValue) {
  expect_case_error(minimal_case_with(), {"material.damage=grady"}, "material.damage");
}

TEST(CaseErrors, OverrideWithoutEqualsSign) {
  expect_case_error(minimal_case_with(), {"sph.cfl"}, "override 'sph.cfl'");
}

TEST(CaseErrors, OverrideWithoutSection) {
  expect_case_error(minimal_case_with(), {"cfl=0.1"}, "override 'cfl=0.1'");
}

TEST(CaseErrors, OverrideOfAMissingFlaw) {
  expect_case_error(minimal_case_with(), {"flaws[0].angle_deg=10"}, "flaws[0].angle_deg");
}

TEST(CaseErrors, OverrideValueCannotInjectKeys) {
  expect_case_error(minimal_case_with(), {"sph.cfl=0.1\nviscosity_alpha = 9"}, "sph.cfl");
}

}  // namespace
}  // namespace sphfrac
