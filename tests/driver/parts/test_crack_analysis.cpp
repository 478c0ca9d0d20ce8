// The crack analysis on synthetic crack records with known answers: straight wings at a
// known kink, a coplanar crack, an anti-wing, two cracks that touch, and a deformed state
// whose reference positions are given; in 3-D, through-thickness and inclined planar
// cracks with known normals, and cracks that overlap in x-y but not in z.
#include <gtest/gtest.h>

#include <cmath>

#include "crack_analysis.hpp"

namespace sphfrac {
namespace {

constexpr double deg = M_PI / 180.0;
constexpr double dp = 0.5e-3;
FlawConfig flaw_at_45_deg() {
  FlawConfig f;
  f.length_m = 12.7e-3;
  f.aperture_m = 1.3e-3;
  f.angle_deg = 45.0;
  return f;
}
const FlawConfig flaw45 = flaw_at_45_deg();

struct V {
  double x, y;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y}; }
V operator*(double s, V a) { return {s * a.x, s * a.y}; }
V rotated(V a, double angle_deg) {
  const double c = std::cos(angle_deg * deg), s = std::sin(angle_deg * deg);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// Particles along start + s d, s = 0, 0.9 dp, ... up to `length`, cracking one after the
// other from t0 on, with ids from id0.
void add_line(std::vector<CrackRecord>& out, V start, V d, double length, double t0, int id0,
              CrackKind kind = CrackKind::tensile) {
  for (int k = 0; k * 0.9 * dp <= length; ++k) {
    const V q = start + (k * 0.9 * dp) * d;
    CrackRecord r;
    r.id = id0 + k;
    r.kind = kind;
    r.time_s = t0 + k * 1e-6;
    r.step = static_cast<std::int64_t>(r.time_s / 1e-8);
    r.x_ref_m = r.x_m = q.x;
    r.y_ref_m = r.y_m = q.y;
    out.push_back(r);
  }
}

double no_stress(double) { return 0.0; }

// The wing at the upper tip of a 45-degree flaw, kinked by `kink` from the flaw plane,
// starting on the upper face 0.4 mm in from the tip; and its point-mirror image.
std::vector<CrackRecord> wings(double kink) {
  const V along{std::cos(45 * deg), std::sin(45 * deg)}, normal{-along.y, along.x};
  const V start = (0.5 * flaw45.length_m - 0.4e-3) * along + 0.9e-3 * normal;
  const V d = rotated(along, kink);
  std::vector<CrackRecord> r;
  add_line(r, start, d, 15e-3, 1e-3, 0);
  add_line(r, -1.0 * start, -1.0 * d, 15e-3, 1.0005e-3, 1000);
  return r;
}

TEST(CrackAnalysis, StraightWingsAtAKnownKink) {
  for (double kink : {30.0, 45.0, 60.0, 80.0}) {
    const CrackSet set = find_cracks(wings(kink), {flaw45}, dp, 2, no_stress);
    ASSERT_EQ(set.cracks.size(), 2u) << kink;
    EXPECT_TRUE(set.links.empty());
    EXPECT_TRUE(set.coalescences.empty());
    for (const Crack& c : set.cracks) {
      EXPECT_EQ(c.type, "tensile");
      EXPECT_NEAR(c.kink_angle_deg, kink, 3.0);
      EXPECT_EQ(c.branch, "wing");
      EXPECT_GE(c.kink_particles, 3);
      EXPECT_NEAR(c.initial_angle_from_flaw_deg, kink > 90 ? 180 - kink : kink, 3.0);
      EXPECT_NEAR(c.initial_angle_from_vertical_deg, std::abs(45.0 + kink - 90.0), 3.0);
      EXPECT_NEAR(c.overall_angle_from_vertical_deg, std::abs(45.0 + kink - 90.0), 3.0);
      EXPECT_NEAR(c.length_m, 15e-3, dp);
      EXPECT_LT(c.tip_distance_m, 1.2e-3);
    }
    // The first crack is the upper tip's (it starts first), on the upper face.
    EXPECT_EQ(set.cracks[0].nearest_tip, 1);
    EXPECT_EQ(set.cracks[0].face, "upper");
    EXPECT_EQ(set.cracks[1].nearest_tip, 0);
    EXPECT_EQ(set.cracks[1].face, "lower");
    EXPECT_DOUBLE_EQ(set.cracks[0].first.time_s, 1e-3);
  }
}

TEST(CrackAnalysis, AntiWingHasANegativeKink) {
  const CrackSet set = find_cracks(wings(-60.0), {flaw45}, dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 2u);
  for (const Crack& c : set.cracks) {
    EXPECT_NEAR(c.kink_angle_deg, -60.0, 3.0);
    EXPECT_EQ(c.branch, "anti_wing");
  }
}

TEST(CrackAnalysis, CoplanarCrackBeyondTheTip) {
  const V along{std::cos(45 * deg), std::sin(45 * deg)};
  std::vector<CrackRecord> r;
  add_line(r, (0.5 * flaw45.length_m + 0.3e-3) * along, along, 10e-3, 2e-3, 0);
  const CrackSet set = find_cracks(r, {flaw45}, dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 1u);
  const Crack& c = set.cracks[0];
  EXPECT_NEAR(c.kink_angle_deg, 0.0, 3.0);
  EXPECT_EQ(c.branch, "coplanar");
  EXPECT_EQ(c.face, "tip");
  EXPECT_NEAR(c.overall_angle_from_vertical_deg, 45.0, 3.0);
}

// A vertical crack, then a horizontal one growing into it: two cracks and one link at
// the moment they touch.
TEST(CrackAnalysis, TwoCracksThatTouchStayTwoAndLink) {
  std::vector<CrackRecord> r;
  add_line(r, {0.0, 10e-3}, {0.0, 1.0}, 10e-3, 1e-3, 0);
  add_line(r, {10e-3, 15.3e-3}, {-1.0, 0.0}, 9.6e-3, 2e-3, 100);
  const CrackSet set = find_cracks(r, {}, dp, 2, [](double t) { return 1e9 * t; });
  ASSERT_EQ(set.cracks.size(), 2u);
  EXPECT_NEAR(set.cracks[0].overall_angle_from_vertical_deg, 0.0, 3.0);
  EXPECT_NEAR(set.cracks[1].overall_angle_from_vertical_deg, 90.0, 3.0);
  ASSERT_EQ(set.links.size(), 1u);
  const CrackLink& l = set.links[0];
  EXPECT_EQ(l.crack_a, 0);
  EXPECT_EQ(l.crack_b, 1);
  EXPECT_LT(std::abs(l.x_ref_m), 1.5 * dp);
  EXPECT_NEAR(l.axial_stress_Pa, 1e9 * l.time_s, 1e-6);
  EXPECT_GT(l.time_s, 2e-3);
  // Without flaws there is no tip: no kink.
  EXPECT_EQ(set.cracks[0].nearest_tip, -1);
  EXPECT_TRUE(std::isnan(set.cracks[0].kink_angle_deg));
}

// Two 30-degree flaws whose inner tips lie one above the other (a wing-to-wing geometry,
// ligament 6.35 mm, bridging angle 90 degrees): flaw 0's tip 1 at (0, -L/2), flaw 1's
// tip 0 at (0, +L/2).
std::vector<FlawConfig> stacked_flaws() {
  const double ligament = 6.35e-3;
  const V along{std::cos(30 * deg), std::sin(30 * deg)};
  std::vector<FlawConfig> flaws(2, flaw45);
  for (int f = 0; f < 2; ++f) {
    const double sign = f == 0 ? -1.0 : 1.0;
    const V centre = V{0.0, sign * 0.5 * ligament} + (sign * 0.5 * flaw45.length_m) * along;
    flaws[f].angle_deg = 30.0;
    flaws[f].center_x_m = centre.x;
    flaws[f].center_y_m = centre.y;
  }
  return flaws;
}

// One tensile crack runs straight up from flaw 0's inner tip to flaw 1's: one coalescence,
// tensile, tip to tip, when the crack first borders flaw 1.
TEST(CrackAnalysis, OneCrackBridgingTwoFlawsIsATensileCoalescence) {
  std::vector<CrackRecord> r;
  add_line(r, {0.0, -3.175e-3 + 0.9e-3}, {0.0, 1.0}, 6.35e-3 - 1.8e-3, 1e-3, 0);
  const CrackSet set = find_cracks(r, stacked_flaws(), dp, 2, [](double t) { return 1e9 * t; });
  ASSERT_EQ(set.cracks.size(), 1u);
  ASSERT_EQ(set.coalescences.size(), 1u);
  const Coalescence& c = set.coalescences[0];
  EXPECT_EQ(c.flaw_a, 0);
  EXPECT_EQ(c.flaw_b, 1);
  EXPECT_EQ(c.tip_a, 1);  // flaw 0, its tip at +half length
  EXPECT_EQ(c.tip_b, 2);  // flaw 1, its tip at -half length
  EXPECT_EQ(c.mechanism, "tensile");
  EXPECT_EQ(c.cracks, std::vector<int>{0});
  // The bridge closes at the first particle within 1.5 dp of flaw 1's slot, below its tip.
  EXPECT_GT(c.y_ref_m, 3.175e-3 - 1.5 * dp - 0.9 * dp);
  EXPECT_LT(c.y_ref_m, 3.175e-3);
  EXPECT_NEAR(c.axial_stress_Pa, 1e9 * c.time_s, 1e-6);
}

// A tensile crack from flaw 0 and a shear crack from flaw 1 meet half way: the flaws
// coalesce when the two cracks link, by a mixed mechanism; a third crack elsewhere is not
// part of it.
TEST(CrackAnalysis, TwoCracksThatLinkBridgeTheFlawsAtTheLinkTime) {
  std::vector<CrackRecord> r;
  add_line(r, {0.0, -3.175e-3 + 0.9e-3}, {0.0, 1.0}, 2.3e-3, 1e-3, 0);
  add_line(r, {0.0, 3.175e-3 - 0.9e-3}, {0.0, -1.0}, 2.0e-3, 1.5e-3, 100, CrackKind::shear);
  add_line(r, {20e-3, 20e-3}, {1.0, 0.0}, 3e-3, 0.5e-3, 200);
  const CrackSet set = find_cracks(r, stacked_flaws(), dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 3u);
  ASSERT_EQ(set.links.size(), 1u);
  ASSERT_EQ(set.coalescences.size(), 1u);
  const Coalescence& c = set.coalescences[0];
  EXPECT_DOUBLE_EQ(c.time_s, set.links[0].time_s);
  EXPECT_EQ(c.mechanism, "mixed");
  EXPECT_EQ(c.tip_a, 1);
  EXPECT_EQ(c.tip_b, 2);
  EXPECT_EQ(c.cracks, (std::vector<int>{1, 2}));  // by initiation: the far crack is crack 0
}

// Shear-first and tensile-first particles make separate cracks; a shear crack whose
// particles mostly crack in tension later is mixed.
TEST(CrackAnalysis, CrackTypeFollowsWhichRecordCameFirst) {
  std::vector<CrackRecord> r;
  add_line(r, {-20e-3, 0.0}, {0.0, 1.0}, 5e-3, 1e-3, 0, CrackKind::tensile);
  add_line(r, {-19.6e-3, 0.0}, {0.0, 1.0}, 5e-3, 1.5e-3, 100, CrackKind::shear);
  add_line(r, {20e-3, 0.0}, {0.0, 1.0}, 5e-3, 3e-3, 200, CrackKind::shear);
  for (auto& rec : r)
    if (rec.id >= 200) rec.later_tensile_time_s = 4e-3;
  const CrackSet set = find_cracks(r, {}, dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 3u);
  EXPECT_EQ(set.cracks[0].type, "tensile");
  EXPECT_EQ(set.cracks[1].type, "shear");
  EXPECT_EQ(set.cracks[2].type, "mixed");
  ASSERT_EQ(set.links.size(), 1u);  // the tensile and the shear crack side by side
}

// Refined particles link at their own spacing (two of different sizes at the coarser's): two
// vertical lines of particles 0.2 mm apart along, 0.6 mm apart across, are two cracks at
// 0.25 mm spacing (link 1.5 x 0.25 mm) and one at the background 0.5 mm (link 0.75 mm); a
// 0.25 mm line 0.6 mm from a 0.5 mm one joins it.
TEST(CrackAnalysis, RefinedRecordsLinkAtTheirOwnSpacing) {
  auto cracks_of_two_lines = [](double spacing_a, double spacing_b) {
    std::vector<CrackRecord> r;
    for (int line = 0; line < 2; ++line)
      for (int k = 0; k < 15; ++k) {
        CrackRecord rec;
        rec.id = 100 * line + k;
        rec.time_s = 1e-3 * (line + 1) + 1e-6 * k;
        rec.x_ref_m = rec.x_m = -5e-3 + 0.6e-3 * line;
        rec.y_ref_m = rec.y_m = 0.2e-3 * k;
        rec.spacing_m = line == 0 ? spacing_a : spacing_b;
        r.push_back(rec);
      }
    return find_cracks(r, {}, dp, 2, no_stress).cracks.size();
  };
  EXPECT_EQ(cracks_of_two_lines(0.25e-3, 0.25e-3), 2u);
  EXPECT_EQ(cracks_of_two_lines(dp, dp), 1u);
  EXPECT_EQ(cracks_of_two_lines(0.25e-3, dp), 1u);
}

// The analysis reads the reference positions: the same cracks on a strongly deformed
// state (sheared, stretched and moved) give the same kink.
TEST(CrackAnalysis, DeformedStateMeasuredOnReferencePositions) {
  const auto base = wings(60.0);
  Particles<Kokkos::HostSpace, 2> p(static_cast<int>(base.size()) + 1);
  for (int i = 0; i < p.n_owned - 1; ++i) {
    const auto& b = base[i];
    p.id(i) = b.id;
    p.kind(i) = kind_solid;
    p.x_initial(i, 0) = b.x_ref_m;
    p.x_initial(i, 1) = b.y_ref_m;
    p.x(i, 0) = p.crack_position(i, 0) = 1.3 * b.x_ref_m + 0.4 * b.y_ref_m + 2e-3;
    p.x(i, 1) = p.crack_position(i, 1) = 0.8 * b.y_ref_m - 1e-3;
    p.tensile_crack_time(i) = b.time_s;
    p.tensile_crack_step(i) = b.step;
  }
  p.kind(p.n_owned - 1) = kind_solid;  // an uncracked particle: no record
  const auto records = crack_records(p, 1.3);
  ASSERT_EQ(records.size(), base.size());
  EXPECT_DOUBLE_EQ(records[0].x_m, 1.3 * base[0].x_ref_m + 0.4 * base[0].y_ref_m + 2e-3);
  const CrackSet set = find_cracks(records, {flaw45}, dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 2u);
  for (const Crack& c : set.cracks) EXPECT_NEAR(c.kink_angle_deg, 60.0, 3.0);
}

// A plane of crack particles on a cubic grid: u-v spans it (unit, orthogonal), s steps
// of dp, cracking in order of distance from the centre.
std::vector<CrackRecord> planar_crack(const double u[3], const double v[3], int steps, double t0, int id0,
                                      const double centre[3] = nullptr) {
  std::vector<CrackRecord> out;
  for (int a = -steps; a <= steps; ++a)
    for (int b = -steps; b <= steps; ++b) {
      CrackRecord r;
      r.id = id0 + static_cast<int>(out.size());
      r.time_s = t0 + 1e-6 * (a * a + b * b) + 1e-9 * r.id;
      r.step = static_cast<std::int64_t>(r.time_s / 1e-8);
      double q[3];
      for (int d = 0; d < 3; ++d) q[d] = (centre ? centre[d] : 0.0) + dp * (a * u[d] + b * v[d]);
      r.x_ref_m = r.x_m = q[0];
      r.y_ref_m = r.y_m = q[1];
      r.z_ref_m = r.z_m = q[2];
      out.push_back(r);
    }
  return out;
}

// In 3-D the plane normal is the least principal axis: a through-thickness crack at 60
// degrees in x-y (normal in the x-y plane) and a crack inclined through the thickness.
TEST(CrackAnalysis, ThreeDimensionalPlaneNormals) {
  const double c = std::cos(60 * deg), s = std::sin(60 * deg);
  const double along[3] = {c, s, 0.0}, through[3] = {0.0, 0.0, 1.0};
  const CrackSet vertical = find_cracks(planar_crack(along, through, 6, 1e-3, 0), {}, dp, 3, no_stress);
  ASSERT_EQ(vertical.cracks.size(), 1u);
  const Crack& v = vertical.cracks[0];
  EXPECT_NEAR(v.plane_normal[0], s, 1e-12);  // (-s, c, 0) turned to a positive first component
  EXPECT_NEAR(v.plane_normal[1], -c, 1e-12);
  EXPECT_NEAR(v.plane_normal[2], 0.0, 1e-12);
  EXPECT_NEAR(v.overall_angle_from_vertical_deg, 30.0, 1e-9);  // its x-y trace
  EXPECT_EQ(v.first.z_ref_m, 0.0);  // it starts at the centre

  // Spanned by x and (0, 0.8, -0.6): normal (0, 0.6, 0.8).
  const double x[3] = {1.0, 0.0, 0.0}, tilted[3] = {0.0, 0.8, -0.6};
  const CrackSet inclined = find_cracks(planar_crack(x, tilted, 6, 1e-3, 0), {}, dp, 3, no_stress);
  ASSERT_EQ(inclined.cracks.size(), 1u);
  EXPECT_NEAR(inclined.cracks[0].plane_normal[0], 0.0, 1e-12);
  EXPECT_NEAR(inclined.cracks[0].plane_normal[1], 0.6, 1e-12);
  EXPECT_NEAR(inclined.cracks[0].plane_normal[2], 0.8, 1e-12);

  // One line of particles spans no plane.
  std::vector<CrackRecord> line;
  add_line(line, {0.0, 0.0}, {0.0, 1.0}, 5e-3, 1e-3, 0);
  EXPECT_TRUE(std::isnan(find_cracks(line, {}, dp, 3, no_stress).cracks[0].plane_normal[0]));
}

// The 2-D normal is the x-y normal of the crack's trace (a crack through the thickness).
TEST(CrackAnalysis, PlaneNormalOfATwoDimensionalCrackLiesInThePlane) {
  std::vector<CrackRecord> r;
  add_line(r, {0.0, 0.0}, {std::cos(60 * deg), std::sin(60 * deg)}, 8e-3, 1e-3, 0);
  const CrackSet set = find_cracks(r, {}, dp, 2, no_stress);
  ASSERT_EQ(set.cracks.size(), 1u);
  EXPECT_NEAR(set.cracks[0].plane_normal[0], std::sin(60 * deg), 1e-12);
  EXPECT_NEAR(set.cracks[0].plane_normal[1], -std::cos(60 * deg), 1e-12);
  EXPECT_EQ(set.cracks[0].plane_normal[2], 0.0);
}

// Particles link in 3-D: two cracks with the same x-y trace, 3 dp apart through the
// thickness, stay two cracks; at 1 dp apart (neighbouring layers) they are one.
TEST(CrackAnalysis, ThreeDimensionalLinksNeedNearnessInZ) {
  const double along[3] = {1.0, 0.0, 0.0}, up[3] = {0.0, 1.0, 0.0};
  for (const double gap : {3.0, 1.0}) {
    const double front[3] = {0.0, 0.0, 0.5 * gap * dp}, back[3] = {0.0, 0.0, -0.5 * gap * dp};
    auto records = planar_crack(along, up, 4, 1e-3, 0, front);
    const auto other = planar_crack(along, up, 4, 2e-3, 1000, back);
    records.insert(records.end(), other.begin(), other.end());
    EXPECT_EQ(find_cracks(records, {}, dp, 3, no_stress).cracks.size(), gap > 2.0 ? 2u : 1u) << gap << " dp apart";
  }
}

TEST(CrackAnalysis, BranchNames) {
  EXPECT_STREQ(branch_name(10.0), "coplanar");
  EXPECT_STREQ(branch_name(-19.0), "coplanar");
  EXPECT_STREQ(branch_name(45.0), "wing");
  EXPECT_STREQ(branch_name(-45.0), "anti_wing");
  EXPECT_STREQ(branch_name(170.0), "along_face");
  EXPECT_STREQ(branch_name(-160.0), "along_face");
}

}  // namespace
}  // namespace sphfrac
