// The specimen builder: lattices centred on the specimen (point-symmetric to 1e-12 m with
// and without a flaw, on every lattice kind), platens at the same gap, flaw shapes; in 3-D
// the plane specimen extruded layer by layer (prisms, cylinders, through-thickness flaws,
// slab platens, masses and loaded extents); built in blocks of ids (one per process), the
// same particles and flaws as built whole.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "field_values.hpp"
#include "model_setup.hpp"
#include "point_symmetry.hpp"
#include "shipped_case.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

using testing::point_symmetry_error;
using testing::shipped_case;

TEST(Specimen, PointSymmetricOnEveryLatticeWithAndWithoutAFlaw) {
  for (const char* lattice : {"square", "hexagonal", "jittered"})
    for (const char* name : {"gypsum_intact", "wong_flaw_30", "wong_flaw_45", "wong_flaw_60", "wong_flaw_90"})
      for (const char* spacing : {"2e-3", "1e-3", "0.7e-3"}) {
        const Specimen<2> s = build_specimen<2>(shipped_case(
            name, {std::string("specimen.particle_spacing_m=") + spacing,
                   std::string("specimen.lattice=\"") + lattice + "\""}));
        EXPECT_LT(point_symmetry_error(s), 1e-12) << name << " " << lattice << " " << spacing;
        EXPECT_EQ(s.particles.n_owned % 2, 0) << name << " " << lattice << " " << spacing;
      }
}

// (R50) A flattened disc: point-symmetric on every lattice, each flat one whole lattice row
// (to the rim), the flats' face within half a row of R cos(alpha), and it holds exactly the
// plain disc's sites below the flats.
TEST(Specimen, FlattenedDiscIsPointSymmetricWithEachFlatOneLatticeRow) {
  for (const char* lattice : {"square", "hexagonal", "jittered"})
    for (const char* angle : {"20", "30"}) {
      const std::vector<std::string> o = {std::string("specimen.lattice=\"") + lattice + "\"",
                                          std::string("specimen.flat_angle_deg=") + angle};
      const CaseConfig config = shipped_case("brazilian_flattened_40", o);
      const Specimen<2> s = build_specimen<2>(config);
      EXPECT_LT(point_symmetry_error(s), 1e-12) << lattice << " " << angle;
      const Specimen<2> plain = build_specimen<2>(shipped_case(
          "brazilian_disc_40", {std::string("specimen.lattice=\"") + lattice + "\""}));
      const double radius = 0.02, alpha = 0.5 * std::stod(angle) * M_PI / 180.0;
      const double face = 0.5 * s.loaded_height_m;
      EXPECT_LE(std::abs(face - radius * std::cos(alpha)), 0.5 * config.specimen.particle_spacing_m) << lattice;
      double top = -1.0;
      for (int i = 0; i < s.solids; ++i) top = std::max(top, s.particles.x(i, 1));
      int on_top = 0, below = 0;
      double flat_half_width = 0.0;
      for (int i = 0; i < s.solids; ++i) {
        if (std::abs(s.particles.x(i, 1) - top) < 0.3 * config.specimen.particle_spacing_m) {
          ++on_top;
          flat_half_width = std::max(flat_half_width, std::abs(s.particles.x(i, 0)));
        }
      }
      // The flat is the whole lattice row: it reaches the disc's rim at that row's height.
      EXPECT_NEAR(flat_half_width, std::sqrt(radius * radius - top * top), config.specimen.particle_spacing_m);
      for (int i = 0; i < plain.solids; ++i)
        below += std::abs(plain.particles.x(i, 1)) <= top + 0.5 * config.specimen.particle_spacing_m;
      EXPECT_EQ(below, s.solids) << lattice << " " << angle;
      EXPECT_GT(on_top, 10) << lattice << " " << angle;
    }
}

TEST(Specimen, LatticeFillsTheSpecimenWithEqualMarginsAndPlatensAtTheSameGap) {
  const Specimen<2> s = build_specimen<2>(shipped_case("gypsum_intact", {"specimen.particle_spacing_m=1e-3"}));
  const auto& p = s.particles;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  double top_platen = INFINITY, bottom_platen = -INFINITY;
  for (int i = 0; i < p.n_owned; ++i) {
    if (p.kind(i) == kind_solid) {
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], p.x(i, d));
        hi[d] = std::max(hi[d], p.x(i, d));
      }
    } else if (p.x(i, 1) > 0) {
      top_platen = std::min(top_platen, p.x(i, 1));
    } else {
      bottom_platen = std::max(bottom_platen, p.x(i, 1));
    }
  }
  // 76.2 mm at 1 mm: 76 columns, 0.1 mm margin on each side; 152 rows likewise.
  EXPECT_NEAR(lo[0], -37.5e-3, 1e-15);
  EXPECT_NEAR(hi[0], 37.5e-3, 1e-15);
  EXPECT_NEAR(lo[1], -75.5e-3, 1e-15);
  EXPECT_NEAR(hi[1], 75.5e-3, 1e-15);
  EXPECT_NEAR(top_platen - hi[1], 1e-3, 1e-15);
  EXPECT_NEAR(lo[1] - bottom_platen, 1e-3, 1e-15);
  EXPECT_NEAR(s.loaded_width_m, 76e-3, 1e-15);
  EXPECT_NEAR(s.loaded_height_m, 152e-3, 1e-15);
}

// Mean distance from the flaw line of the first solid particles on each side, along the
// flaw's straight part: equal (point symmetry maps one face onto the other).
TEST(Specimen, FlawFacesSitAtTheSameMeanDistanceFromTheFlawLine) {
  for (const char* name : {"wong_flaw_30", "wong_flaw_45", "wong_flaw_60"}) {
    const CaseConfig config = shipped_case(name, {"specimen.particle_spacing_m=0.5e-3"});
    const Specimen<2> s = build_specimen<2>(config);
    const FlawConfig& f = config.flaws.at(0);
    const double c = std::cos(f.angle_deg * M_PI / 180), sn = std::sin(f.angle_deg * M_PI / 180);
    std::map<long, double> nearest[2];  // per lattice-sized bin along the flaw
    for (int i = 0; i < s.solids; ++i) {
      const double along = s.particles.x(i, 0) * c + s.particles.x(i, 1) * sn;
      const double across = -s.particles.x(i, 0) * sn + s.particles.x(i, 1) * c;
      if (std::abs(along) > 0.5 * f.length_m - 1e-3 || std::abs(across) > 3e-3) continue;
      const long bin = std::lround(along / s.spacing_m);
      auto& side = nearest[across > 0 ? 0 : 1];
      const auto it = side.find(bin);
      if (it == side.end() || std::abs(across) < it->second) side[bin] = std::abs(across);
    }
    double mean[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      for (const auto& [bin, d] : nearest[k]) mean[k] += d;
      mean[k] /= nearest[k].size();
      EXPECT_GE(mean[k], 0.5 * f.aperture_m) << name;
    }
    EXPECT_NEAR(mean[0], mean[1], 1e-12) << name;
  }
}

// A large flaw (40 x 20 mm) so that the lattice's staircase error is small against the
// differences between the shapes (a rounded slot lacks (1 - pi/4) w^2 = 11 % of the area).
TEST(Specimen, RoundedTipsAndEllipsesRemoveWhatTheirShapeCovers) {
  const double a = 40e-3, w = 20e-3, dp = 0.25e-3;
  auto removed_area = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> o = {"specimen.particle_spacing_m=0.25e-3", "flaws[0].angle_deg=30",
                                  "flaws[0].length_m=0.04", "flaws[0].aperture_m=0.02"};
    o.insert(o.end(), extra.begin(), extra.end());
    const int intact = build_specimen<2>(shipped_case("gypsum_intact", {o[0]})).solids;
    return (intact - build_specimen<2>(shipped_case("wong_flaw_45", o)).solids) * dp * dp;
  };
  EXPECT_NEAR(removed_area({}), a * w, 0.01 * a * w);
  EXPECT_NEAR(removed_area({"flaws[0].tip=\"rounded\""}), a * w - (1 - M_PI / 4) * w * w, 0.01 * a * w);
  EXPECT_NEAR(removed_area({"flaws[0].shape=\"ellipse\""}), M_PI / 4 * a * w, 0.01 * a * w);
}

// Loading strips: platen particles only within half the strip width of the loading axis,
// the same strips at top and bottom, on a disc as on a prism.
TEST(Specimen, LoadingStripsKeepThePlatensWithinTheirWidth) {
  const CaseConfig config = shipped_case("brazilian_disc_40", {"loading.platen_width_m=0.004"});
  const Specimen<2> specimen = build_specimen<2>(config);
  const auto& p = specimen.particles;
  int top = 0, bottom = 0;
  for (int i = specimen.solids; i < p.n_owned; ++i) {
    EXPECT_LE(std::abs(p.x(i, 0)), 0.002 + 1e-15);
    (p.x(i, 1) > 0.0 ? top : bottom) += 1;
  }
  EXPECT_EQ(top, bottom);
  EXPECT_EQ(top, 3 * 8);  // three rows of the 8 columns at |x| <= 2 mm (0.5 mm lattice, no column at 0)
}

// Curved jaws (ISRM): each jaw particle lies on an arc about its jaw's axis, row r at radius
// R_jaw + r spacings, a spacing apart along the arc; the face touches the loading axis one
// row spacing above the highest solid; the chord is the given width; the set is
// point-symmetric; and the face normal the platen pass uses is radial from the axis. In 3-D
// the jaws run through the cylinder's length and beyond it by the platen rows.
TEST(Specimen, CurvedJawsAreArcsAboutTheirAxisOneRowAboveTheDisc) {
  for (const char* chord : {"", "loading.platen_width_m=0.012"}) {
    std::vector<std::string> o = {"loading.platens=\"curved_jaws\"", "loading.jaw_radius_m=0.03"};
    if (*chord) o.push_back(chord);
    const CaseConfig config = shipped_case("brazilian_disc_40", o);
    const Specimen<2> s = build_specimen<2>(config);
    const auto& p = s.particles;
    const double dp = 0.5e-3, half_chord = *chord ? 0.006 : 0.01;
    double top_solid = -INFINITY;
    for (int i = 0; i < s.solids; ++i) top_solid = std::max(top_solid, p.x(i, 1));
    const PlatenFace& face = s.platen_face;
    EXPECT_EQ(face.jaw_radius_m, 0.03);
    EXPECT_NEAR(face.jaw_axis_height_m + face.jaw_radius_m, top_solid + dp, 1e-15);
    std::map<long, int> per_row;
    int top = 0, on_axis = 0;
    double widest = 0.0;
    for (int i = s.solids; i < p.n_owned; ++i) {
      const double x = p.x(i, 0), y = p.x(i, 1);
      const double axis = y > 0.0 ? face.jaw_axis_height_m : -face.jaw_axis_height_m;
      const double r = std::hypot(x, y - axis);
      const double rows_out = (r - face.jaw_radius_m) / dp;
      EXPECT_NEAR(rows_out, std::round(rows_out), 1e-9) << "particle " << i;
      ++per_row[std::lround(rows_out)];
      EXPECT_LE(std::abs(x), half_chord + 1e-15);
      widest = std::max(widest, std::abs(x));
      double nx = 0.0, ny = 0.0;
      face.normal(x, y, nx, ny);
      EXPECT_NEAR(nx * (y - axis) - ny * x, 0.0, 1e-12);  // radial
      EXPECT_NEAR(nx * nx + ny * ny, 1.0, 1e-12);
      if (y > 0.0) ++top;
      if (x == 0.0) ++on_axis;
    }
    EXPECT_GT(widest, half_chord - dp);
    EXPECT_EQ(per_row.size(), 3u);
    EXPECT_EQ(on_axis, 6);  // one particle per row on the axis, in each jaw
    EXPECT_EQ(2 * top, p.n_owned - s.solids);
    EXPECT_LT(point_symmetry_error(s), 1e-12) << chord;
    // Particles a spacing apart along the face arc.
    const double face_angle = dp / face.jaw_radius_m;
    EXPECT_EQ(per_row[0], 2 * (2 * static_cast<int>(std::asin(half_chord / face.jaw_radius_m) / face_angle) + 1));
  }
  const Specimen<3> cylinder = build_specimen<3>(shipped_case(
      "brazilian_cylinder_40_3d", {"specimen.particle_spacing_m=2e-3", "loading.platens=\"curved_jaws\""}));
  EXPECT_LT(point_symmetry_error(cylinder), 1e-12);
  EXPECT_EQ(cylinder.platen_face.jaw_radius_m, 0.03);  // 1.5 R by default
  double z_max = 0.0;
  for (int i = cylinder.solids; i < cylinder.particles.n_owned; ++i)
    z_max = std::max(z_max, std::abs(cylinder.particles.x(i, 2)));
  EXPECT_NEAR(z_max, (0.5 * (13 - 1) + 3) * 2e-3, 1e-12);  // 13 layers and 3 platen rows beyond
}

// A 3-D prism is the plane specimen extruded: every layer holds the 2-D solids at their
// x-y positions, layers dp apart centred on z = 0, through-thickness flaws remove the same
// sites from every layer, masses are rho dp^3, and the platens are slabs whose x-z extent
// exceeds the specimen's by the platen rows on every side.
TEST(Specimen, PrismIsThePlaneSpecimenExtrudedThroughItsThickness) {
  const std::vector<std::string> o = {"specimen.particle_spacing_m=2e-3"};
  const CaseConfig plane_config = shipped_case("wong_flaw_45", o);
  const CaseConfig solid_config = shipped_case("wong_flaw_45_3d", o);
  const Specimen<2> plane = build_specimen<2>(plane_config);
  const Specimen<3> solid = build_specimen<3>(solid_config);
  const double dp = 2e-3, rho = solid_config.material.density_kg_m3;
  const int layers = 13;  // 25.4 mm at 2 mm
  ASSERT_EQ(solid.solids, layers * plane.solids);
  ASSERT_EQ(solid.removed_by_flaw.size(), 1u);
  EXPECT_EQ(solid.removed_by_flaw[0], layers * plane.removed_by_flaw[0]);
  EXPECT_GT(plane.removed_by_flaw[0], 0);
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < plane.solids; ++i) {
      const int j = k * plane.solids + i;
      ASSERT_EQ(solid.particles.x(j, 0), plane.particles.x(i, 0)) << "layer " << k << " particle " << i;
      ASSERT_EQ(solid.particles.x(j, 1), plane.particles.x(i, 1)) << "layer " << k << " particle " << i;
      ASSERT_NEAR(solid.particles.x(j, 2), (k - 0.5 * (layers - 1)) * dp, 1e-15);
      ASSERT_EQ(solid.particles.mass(j), rho * dp * dp * dp);
    }
  EXPECT_EQ(solid.particle_measure, dp * dp * dp);
  EXPECT_EQ(particle_volume_m3<3>(solid_config, solid), dp * dp * dp);
  EXPECT_NEAR(particle_volume_m3<2>(plane_config, plane), dp * dp * 0.0254, 1e-18);
  EXPECT_EQ(solid.loaded_width_m, plane.loaded_width_m);
  EXPECT_EQ(solid.loaded_height_m, plane.loaded_height_m);
  EXPECT_NEAR(solid.loaded_depth_m, layers * dp, 1e-15);
  EXPECT_EQ(solid.specimen_totals_per_solver_total, 1.0);
  EXPECT_EQ(plane.loaded_depth_m, 1.0);
  EXPECT_EQ(plane.specimen_totals_per_solver_total, 0.0254);
  EXPECT_LT(point_symmetry_error(solid), 1e-12);

  // Platens: rows x (columns + 2 rows) x (layers + 2 rows) at each end, at the plane
  // platens' heights, moving along y only.
  const int rows = solid_config.loading.platen_rows, columns = 38;
  const int plane_platens = plane.particles.n_owned - plane.solids;
  ASSERT_EQ(solid.particles.n_owned - solid.solids, 2 * rows * (columns + 2 * rows) * (layers + 2 * rows));
  ASSERT_EQ(plane_platens, 2 * rows * (columns + 2 * rows));
  double z_lo = INFINITY, z_hi = -INFINITY, plane_top = -INFINITY, solid_top = -INFINITY;
  for (int i = plane.solids; i < plane.particles.n_owned; ++i) plane_top = std::max(plane_top, plane.particles.x(i, 1));
  for (int i = solid.solids; i < solid.particles.n_owned; ++i) {
    z_lo = std::min(z_lo, solid.particles.x(i, 2));
    z_hi = std::max(z_hi, solid.particles.x(i, 2));
    solid_top = std::max(solid_top, solid.particles.x(i, 1));
    EXPECT_EQ(solid.particles.v(i, 0), 0.0);
    EXPECT_EQ(solid.particles.v(i, 2), 0.0);
    EXPECT_EQ(std::abs(solid.particles.v(i, 1)), solid_config.loading.platen_speed_m_s);
  }
  EXPECT_EQ(solid_top, plane_top);
  EXPECT_NEAR(z_hi, (0.5 * (layers - 1) + rows) * dp, 1e-15);
  EXPECT_NEAR(z_lo, -z_hi, 1e-15);
}

// The 3-D gypsum's crack band is refused (snap-back) above 2.24 mm and its nonlocal onset at 3 mm
// and coarser; these coarse lattices test geometry only, with perfect plasticity.
const std::string kNoCrackBand = "material.shear_fracture_energy_J_m2=0";
const std::string kNoNonlocalOnset = "material.softening_onset_averaging_radius_m=0";

// Point-symmetric in 3-D on every lattice, with the flaw; a disc becomes a cylinder.
TEST(Specimen, ThreeDimensionalLatticesArePointSymmetricAndDiscsBecomeCylinders) {
  for (const char* lattice : {"square", "hexagonal", "jittered"}) {
    const Specimen<3> s = build_specimen<3>(shipped_case(
        "wong_flaw_45_3d", {"specimen.particle_spacing_m=3e-3", kNoCrackBand, kNoNonlocalOnset,
                            std::string("specimen.lattice=\"") + lattice + "\""}));
    EXPECT_LT(point_symmetry_error(s), 1e-12) << lattice;
  }
  const std::vector<std::string> o = {"specimen.particle_spacing_m=1e-3", "specimen.thickness_m=0.005"};
  const Specimen<2> disc = build_specimen<2>(shipped_case("brazilian_disc_40", o));
  const Specimen<3> cylinder = build_specimen<3>(shipped_case("brazilian_cylinder_40_3d", o));
  EXPECT_EQ(cylinder.solids, 5 * disc.solids);
  EXPECT_EQ(cylinder.loaded_width_m, 0.04);
  EXPECT_NEAR(cylinder.loaded_depth_m, 5e-3, 1e-15);
  for (int i = 0; i < cylinder.solids; ++i)
    ASSERT_LE(std::hypot(cylinder.particles.x(i, 0), cylinder.particles.x(i, 1)), 0.02);
}

// What each of many processes builds: its block of ids. The blocks, in order, are the
// whole specimen's rows, every field equal (positions, kinds, masses, platen speeds and the
// Weibull flaws drawn by id), and every block carries the whole layout.
template <int Dim>
void expect_blocks_make_the_whole(const CaseConfig& config, int parts) {
  Specimen<Dim> whole = build_specimen<Dim>(config);
  const long flaws = assign_weibull_flaws(config, whole);
  ASSERT_GT(flaws, 0);
  const auto expected = testing::flattened(whole.particles);
  std::vector<std::vector<double>> joined(expected.size());
  for (int part = 0; part < parts; ++part) {
    Specimen<Dim> block = build_specimen<Dim>(config, part, parts);
    EXPECT_EQ(assign_weibull_flaws(config, block), flaws);
    EXPECT_EQ(block.particles_total, whole.particles_total);
    EXPECT_EQ(block.solids, whole.solids);
    EXPECT_EQ(block.removed_by_flaw, whole.removed_by_flaw);
    EXPECT_EQ(block.cuts.size(), whole.cuts.size());
    const auto fields = testing::flattened(block.particles);
    for (size_t f = 0; f < fields.size(); ++f) joined[f].insert(joined[f].end(), fields[f].begin(), fields[f].end());
  }
  EXPECT_EQ(whole.particles.n_owned, whole.particles_total);
  for (size_t f = 0; f < expected.size(); ++f)
    EXPECT_EQ(joined[f], expected[f]) << Particles<Kokkos::HostSpace, Dim>::field_info[f].name;
}

TEST(Specimen, BuiltInBlocksOfIdsTheBlocksMakeTheWholeSpecimenAndItsFlaws) {
  expect_blocks_make_the_whole<2>(
      shipped_case("wong_flaw_45", {"specimen.particle_spacing_m=2e-3", "specimen.lattice=\"jittered\""}), 3);
  expect_blocks_make_the_whole<3>(
      shipped_case("wong_flaw_45_3d", {"specimen.particle_spacing_m=4e-3", kNoCrackBand, kNoNonlocalOnset}), 4);
}

}  // namespace
}  // namespace sphfrac
