// Local refinement ([[refinement]]): zones split the background lattice's square cells into
// 2^Dim children; the split cells tile the specimen exactly (the particles' measures add up
// to the unrefined lattice's), each zone's reach is covered by its finest level, no pair of
// neighbours differs by more than one level (spacing ratio 2), the arrangement is
// point-symmetric and deterministic, each particle's h and mass follow its own spacing, in
// 2-D and 3-D; and the case errors name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "model_setup.hpp"
#include "point_symmetry.hpp"
#include "shipped_case.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

using testing::point_symmetry_error;
using testing::shipped_case;

std::string zone_around_flaws(int ratio, double distance_m) {
  return "[[refinement]]\nregion = \"flaws\"\nspacing_ratio = " + std::to_string(ratio) +
         "\ndistance_m = " + std::to_string(distance_m) + "\n";
}

// A thin 3-D slab of the β = 45° specimen (4 background layers) at 2 mm (G_II raised so that
// the crack band allows the coarse spacing).
std::vector<std::string> slab_3d() {
  return {"specimen.dimension=3", "specimen.particle_spacing_m=2e-3", "specimen.thickness_m=8e-3",
          "material.shear_fracture_energy_J_m2=400"};
}

template <int Dim>
double measure_of(const Specimen<Dim>& s, int row) {
  return s.particles.mass(row) / s.particles.rho(row);
}

// Largest ratio of smoothing lengths over the pairs within a neighbour reach kappa h_ab + skin
// (brute force over a hash of cells of the background reach).
template <int Dim>
double largest_neighbour_spacing_ratio(const Specimen<Dim>& s, const CaseConfig& config) {
  const auto& p = s.particles;
  const double reach_max = 2.0 * config.sph.h_over_dp * s.spacing_m * (1.0 + config.sph.skin_over_h);
  std::map<std::tuple<long, long, long>, std::vector<int>> cells;
  auto key = [&](int i, long dx, long dy, long dz) {
    return std::make_tuple(std::lround(std::floor(p.x(i, 0) / reach_max)) + dx,
                           std::lround(std::floor(p.x(i, 1) / reach_max)) + dy,
                           (Dim == 3 ? std::lround(std::floor(p.x(i, Dim - 1) / reach_max)) : 0L) + dz);
  };
  for (int i = 0; i < p.n_owned; ++i) cells[key(i, 0, 0, 0)].push_back(i);
  double worst = 1.0;
  const double skin = config.sph.skin_over_h * config.sph.h_over_dp * s.spacing_m;
  for (int i = 0; i < p.n_owned; ++i)
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = (Dim == 3 ? -1 : 0); dz <= (Dim == 3 ? 1 : 0); ++dz) {
          const auto it = cells.find(key(i, dx, dy, dz));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) r2 += (p.x(i, d) - p.x(j, d)) * (p.x(i, d) - p.x(j, d));
            const double reach = 2.0 * 0.5 * (p.h(i) + p.h(j)) + skin;
            if (r2 < reach * reach) worst = std::max(worst, p.h(i) / p.h(j));
          }
        }
  return worst;
}

// Distance to a flaw's centre line less half its aperture (the zone's definition).
double distance_to_flaw(const FlawConfig& f, double x, double y) {
  const double a = f.angle_deg * M_PI / 180.0, dx = x - f.center_x_m, dy = y - f.center_y_m;
  const double along = dx * std::cos(a) + dy * std::sin(a), across = -dx * std::sin(a) + dy * std::cos(a);
  const double beyond = std::max(std::abs(along) - 0.5 * f.length_m, 0.0);
  return std::hypot(beyond, across) - 0.5 * f.aperture_m;
}

template <int Dim>
void expect_refined_around_the_flaw(const std::vector<std::string>& overrides, int ratio, double distance_m) {
  const CaseConfig config = shipped_case("wong_flaw_45", overrides, zone_around_flaws(ratio, distance_m));
  const CaseConfig plain = shipped_case("wong_flaw_45", overrides);
  const Specimen<Dim> s = build_specimen<Dim>(config), unrefined = build_specimen<Dim>(plain);
  const auto& p = s.particles;
  const int finest = static_cast<int>(std::lround(std::log2(ratio)));
  const std::string what = std::to_string(Dim) + "-D, ratio " + std::to_string(ratio);
  EXPECT_EQ(s.finest_spacing_m, s.spacing_m / ratio) << what;
  EXPECT_EQ(static_cast<int>(s.solid_level.size()), s.solids) << what;
  EXPECT_GT(s.solids, unrefined.solids) << what;

  // h and mass from each particle's own spacing; the levels cover the zone.
  int in_zone = 0;
  for (int i = 0; i < p.n_owned; ++i) {
    if (p.kind(i) != kind_solid) continue;
    const int level = s.solid_level[p.id(i)];
    const double spacing = s.spacing_m / (1 << level);
    EXPECT_DOUBLE_EQ(p.h(i), config.sph.h_over_dp * spacing) << what;
    EXPECT_DOUBLE_EQ(measure_of(s, i), std::pow(spacing, Dim)) << what;
    if (distance_to_flaw(config.flaws[0], p.x(i, 0), p.x(i, 1)) <= distance_m) {
      ++in_zone;
      EXPECT_EQ(level, finest) << what << ": particle " << i << " inside the zone";
    }
  }
  EXPECT_GT(in_zone, 0) << what;

  // With the flaw's removal the only difference, the refined particles' measure is the
  // lattice's less the flaw's, to within one row of the finest cells along the flaw.
  double solid_measure = 0.0;
  for (int i = 0; i < p.n_owned; ++i)
    if (p.kind(i) == kind_solid) solid_measure += measure_of(s, i);
  const double lattice_measure = (unrefined.solids + unrefined.removed_by_flaw[0]) * unrefined.particle_measure;
  const double flaw_measure =
      config.flaws[0].length_m * config.flaws[0].aperture_m * (Dim == 3 ? config.specimen.thickness_m : 1.0);
  const double one_row = flaw_measure * s.finest_spacing_m / config.flaws[0].aperture_m;
  EXPECT_NEAR(solid_measure, lattice_measure - flaw_measure, one_row) << what;
  EXPECT_LE(largest_neighbour_spacing_ratio(s, config), 2.0) << what;
  const double volume = Dim == 2 ? solid_measure * config.specimen.thickness_m : solid_measure;
  EXPECT_NEAR(solids_volume_m3<Dim>(config, s), volume, 1e-12 * volume) << what;
}

TEST(Refinement, AroundTheFlawTheZonesTileTheSpecimenGradedByTwoWithOwnHAndMass2d) {
  for (int ratio : {2, 4, 8}) expect_refined_around_the_flaw<2>({}, ratio, 2e-3);
  // The narrowest grading band allowed still keeps neighbours within one level.
  expect_refined_around_the_flaw<2>({"specimen.refinement_band_spacings=3.52"}, 8, 2e-3);
}

TEST(Refinement, AroundTheFlawTheZonesTileTheSpecimenGradedByTwoWithOwnHAndMass3d) {
  for (int ratio : {2, 4}) expect_refined_around_the_flaw<3>(slab_3d(), ratio, 2e-3);
}

// Without a flaw the tiling is exact: the refined particles' measures add up to the lattice's.
TEST(Refinement, BoxAndDiscZonesTileTheLatticeExactly) {
  const std::string zones =
      "[[refinement]]\nregion = \"box\"\nspacing_ratio = 4\nx_min_m = -0.01\nx_max_m = 0.01\n"
      "y_min_m = -0.02\ny_max_m = 0.02\n"
      "[[refinement]]\nregion = \"disc\"\nspacing_ratio = 8\ncenter_x_m = 0.0\ncenter_y_m = 0.03\n"
      "radius_m = 0.004\n";
  const CaseConfig config = shipped_case("gypsum_intact", {}, zones);
  const Specimen<2> s = build_specimen<2>(config);
  const Specimen<2> plain = build_specimen<2>(shipped_case("gypsum_intact", {}));
  double measure = 0.0;
  for (int i = 0; i < s.particles.n_owned; ++i)
    if (s.particles.kind(i) == kind_solid) measure += measure_of(s, i);
  EXPECT_NEAR(measure, plain.solids * plain.particle_measure, 1e-12 * measure);
  int by_level[4] = {};
  for (std::uint8_t level : s.solid_level) ++by_level[level];
  for (int l = 0; l < 4; ++l) EXPECT_GT(by_level[l], 0) << "level " << l;
  EXPECT_LE(largest_neighbour_spacing_ratio(s, config), 2.0);
  // The platens keep the background lattice.
  for (int i = 0; i < s.particles.n_owned; ++i) {
    if (s.particles.kind(i) != kind_solid) {
      EXPECT_EQ(s.particles.h(i), config.sph.h_over_dp * s.spacing_m);
    }
  }
}

TEST(Refinement, PointSymmetricAndDeterministicIn2dAnd3d) {
  for (int ratio : {2, 4, 8}) {
    const CaseConfig config = shipped_case("wong_flaw_45", {}, zone_around_flaws(ratio, 3e-3));
    const Specimen<2> s = build_specimen<2>(config), again = build_specimen<2>(config);
    EXPECT_EQ(point_symmetry_error(s), 0.0) << "ratio " << ratio;
    EXPECT_EQ(s.particles.n_owned % 2, 0);
    ASSERT_EQ(again.particles.n_owned, s.particles.n_owned);
    for (int i = 0; i < s.particles.n_owned; ++i)
      for (int d = 0; d < 2; ++d) ASSERT_EQ(again.particles.x(i, d), s.particles.x(i, d));
  }
  const CaseConfig solid = shipped_case("wong_flaw_45", slab_3d(), zone_around_flaws(4, 2e-3));
  EXPECT_EQ(point_symmetry_error(build_specimen<3>(solid)), 0.0);
}

// Blocks of ids (one per process) make the same particles as the whole build.
TEST(Refinement, BuiltInBlocksOfIdsTheBlocksMakeTheWholeSpecimen) {
  const CaseConfig config = shipped_case("wong_flaw_45", {}, zone_around_flaws(4, 2e-3));
  const Specimen<2> whole = build_specimen<2>(config);
  int row = 0;
  for (int part = 0; part < 3; ++part) {
    const Specimen<2> block = build_specimen<2>(config, part, 3);
    for (int i = 0; i < block.particles.n_owned; ++i, ++row) {
      ASSERT_EQ(block.particles.id(i), whole.particles.id(row));
      EXPECT_EQ(block.particles.h(i), whole.particles.h(row));
      EXPECT_EQ(block.particles.mass(i), whole.particles.mass(row));
    }
  }
  EXPECT_EQ(row, whole.particles.n_owned);
}

template <class Build>
void expect_case_error(Build&& build, const std::string& fragment) {
  try {
    build();
    ADD_FAILURE() << "no CaseError; expected one mentioning '" << fragment << "'";
  } catch (const CaseError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << "message: " << error.what();
  }
}

TEST(Refinement, CaseErrorsNameTheKeyAndTheAllowedRange) {
  const std::string flaws = zone_around_flaws(4, 2e-3);
  expect_case_error([&] { shipped_case("wong_flaw_45", {"specimen.lattice=\"hexagonal\""}, flaws); },
                    "specimen.lattice");
  expect_case_error([&] { shipped_case("wong_flaw_45", {"refinement[0].spacing_ratio=3"}, flaws); },
                    "refinement[0].spacing_ratio = 3 is not one of 2, 4, 8");
  expect_case_error([&] { shipped_case("wong_flaw_45", {"refinement[1].spacing_ratio=2"}, flaws); },
                    "the case has 1 refinement entry");
  expect_case_error([&] { shipped_case("gypsum_intact", {}, flaws); }, "refinement[0].region = \"flaws\"");
  expect_case_error([&] { shipped_case("wong_flaw_45", {"specimen.refinement_band_spacings=3"}, flaws); },
                    "specimen.refinement_band_spacings = 3 is outside the allowed range [3.51");
  expect_case_error([&] { shipped_case("wong_flaw_45", {}, flaws + "radius_m = 0.01\n"); },
                    "refinement[0].radius_m applies only to region = \"disc\"");
  const std::string outside = "[[refinement]]\nregion = \"disc\"\ncenter_x_m = 1.0\ncenter_y_m = 0.0\nradius_m = 0.01\n";
  expect_case_error([&] { build_specimen<2>(shipped_case("wong_flaw_45", {}, outside)); },
                    "refinement[0] refines no particle");
  const std::string at_platen = "[[refinement]]\nregion = \"disc\"\ncenter_x_m = 0.0\ncenter_y_m = 0.075\nradius_m = 0.002\n";
  expect_case_error([&] { build_specimen<2>(shipped_case("wong_flaw_45", {}, at_platen)); },
                    "reaches the rows the platens load");
}

}  // namespace
}  // namespace sphfrac
