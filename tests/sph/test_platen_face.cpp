// The platen pass (stages/boundary.hpp) on a face that is not flat: a boundary particle of a
// curved jaw copies its nearest solid's stress and, for a frictionless contact, keeps the
// normal traction on its face (normal n, radial from the jaw's axis) and drops the shear
// traction, leaves the stress along the face unchanged, and moves with the jaw along n and
// with the solid along the face. Flat platens (n = y) drop sigma_xy exactly; a bonded
// contact copies the stress whole and moves with the platen. A jaw particle whose nearest
// solid does not touch the jaw is free space to it: minus its pair-term row, its velocity.
#include <cmath>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

constexpr double kDp = 0.5e-3, kRho0 = 1600.0, kPlatenSpeed = -0.1;
const Sym3 kSolidStress = [] {
  Sym3 s;
  s.xx = -3.0e6;
  s.yy = -11.0e6;
  s.xy = 4.0e6;
  s.zz = -2.5e6;
  return s;
}();
constexpr double kSolidVelocity[2] = {0.03, -0.02};

struct PlatenParticle {
  Sym3 stress;  // in-plane, decoded from its pair-term row
  double v[2];
  std::vector<double> row, nearest_row;  // its pair-term row and its nearest solid's
};

// A 3 x 3 block of solids in a uniform stress and velocity, and one boundary particle of the
// top platen a spacing above its top right corner; the solver's first stress update runs
// the platen pass on it.
template <class ExecSpace>
PlatenParticle platen_particle_after_update(const PlatenFace& face, Contact contact) {
  auto block = testing::square_lattice(3, 3, kDp, 1.3, kRho0, -kDp, -kDp);
  Particles<Kokkos::HostSpace, 2> p(block.n_owned + 1);
  for (int i = 0; i < p.n_owned; ++i) {
    const int from = i < block.n_owned ? i : block.n_owned - 1;
    p.id(i) = i;
    p.kind(i) = i < block.n_owned ? kind_solid : kind_boundary;
    p.x(i, 0) = block.x(from, 0);
    p.x(i, 1) = block.x(from, 1) + (i < block.n_owned ? 0.0 : kDp);
    p.rho(i) = kRho0;
    p.mass(i) = block.mass(from);
    p.h(i) = block.h(from);
    if (i < block.n_owned) {
      store_sym<2>(p.stress, i, kSolidStress);
      for (int d = 0; d < 2; ++d) p.v(i, d) = kSolidVelocity[d];
    } else {
      p.v_prescribed(i) = kPlatenSpeed;
    }
  }
  SolverConfig config;
  config.material.elastic = ElasticModuli::from_young_poisson(5.96e9, 0.2);
  config.material.density0_kg_m3 = kRho0;
  config.contact = contact;
  config.platen_face = face;
  Solver<ExecSpace, 2> solver(p, config);
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().pair_terms);
  const auto kind = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().kind);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().v);
  const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().x);
  for (int i = 0; i < p.n_owned; ++i) {
    if (kind(i) != kind_boundary) continue;
    const double rho2 = kRho0 * kRho0;
    PlatenParticle out;
    for (int j = 0; j < p.n_owned; ++j)
      if (kind(j) == kind_solid && std::abs(x(j, 0) - x(i, 0)) < 1e-12 && std::abs(x(j, 1) - (x(i, 1) - kDp)) < 1e-12)
        for (int k = 0; k < pair_term_count<2>; ++k) out.nearest_row.push_back(host(j, k));
    for (int k = 0; k < pair_term_count<2>; ++k) out.row.push_back(host(i, k));
    out.stress.xx = host(i, 0) * rho2;
    out.stress.yy = host(i, 1) * rho2;
    out.stress.xy = host(i, 2) * rho2;
    out.v[0] = v(i, 0);
    out.v[1] = v(i, 1);
    return out;
  }
  ADD_FAILURE() << "no boundary particle";
  return {};
}

// (t . s n) for unit vectors t, n in the x-y plane.
double traction(const Sym3& s, const double t[2], const double n[2]) {
  return t[0] * (s.xx * n[0] + s.xy * n[1]) + t[1] * (s.xy * n[0] + s.yy * n[1]);
}

template <class ExecSpace>
class PlatenFaces : public ::testing::Test {};
TYPED_TEST_SUITE(PlatenFaces, testing::Backends, testing::BackendName);

TYPED_TEST(PlatenFaces, FrictionlessJawKeepsTheNormalTractionAndSlidesAlongItsFace) {
  // The particle sits at (x0, y0); an axis at (0, y0 - x0 / tan 35 deg) makes its normal 35 deg from y.
  const double x0 = kDp, y0 = 2.0 * kDp, angle = 35.0 * M_PI / 180.0;
  PlatenFace face;
  face.jaw_axis_height_m = y0 - x0 / std::tan(angle);
  face.jaw_radius_m = std::hypot(x0, y0 - face.jaw_axis_height_m);
  face.contact_gap_m = kDp;  // the solid below is 0.66 spacings nearer the axis than the face row: it touches
  face.contact_ramp_m = 0.25 * kDp;
  double n[2], tangent[2];
  face.normal(x0, y0, n[0], n[1]);
  ASSERT_NEAR(n[0], std::sin(angle), 1e-12);
  ASSERT_NEAR(n[1], std::cos(angle), 1e-12);
  tangent[0] = n[1];
  tangent[1] = -n[0];

  const PlatenParticle b = platen_particle_after_update<TypeParam>(face, Contact::frictionless);
  const double scale = 1e-12 * 11.0e6;
  EXPECT_NEAR(traction(b.stress, tangent, n), 0.0, scale);  // no shear traction on the face
  EXPECT_NEAR(traction(b.stress, n, n), traction(kSolidStress, n, n), scale);
  EXPECT_NEAR(traction(b.stress, tangent, tangent), traction(kSolidStress, tangent, tangent), scale);
  const double v_normal = b.v[0] * n[0] + b.v[1] * n[1], v_tangent = b.v[0] * tangent[0] + b.v[1] * tangent[1];
  EXPECT_NEAR(v_normal, kPlatenSpeed * n[1], 1e-15);
  EXPECT_NEAR(v_tangent, kSolidVelocity[0] * tangent[0] + kSolidVelocity[1] * tangent[1], 1e-15);
}

// contact_weight(): 1 once a solid's distance from the jaw's (moving) axis reaches the face
// radius less the contact gap, 0 beyond the ramp short of that, linear between.
TEST(PlatenFace, AJawGripsASolidWithinTheGapAndRampsUpOverTheLastQuarterRow) {
  const double gap = 0.5e-3, ramp = 0.25 * gap;
  const PlatenFace face{0.03, -0.01, gap, ramp};
  const double touching = -0.01 + 0.03 - gap;  // the height where a solid on the axis touches
  EXPECT_EQ(face.contact_weight(0.02, 0.0, 0.0, touching), 1.0);
  EXPECT_NEAR(face.contact_weight(0.02, 0.0, 0.0, touching - 0.5 * ramp), 0.5, 1e-5);
  EXPECT_EQ(face.contact_weight(0.02, 0.0, 0.0, touching - 1.01 * ramp), 0.0);
  EXPECT_EQ(face.contact_weight(0.02, -1.02 * ramp, 0.0, touching - ramp), 1.0);  // the jaw came down
  EXPECT_EQ(face.contact_weight(-0.02, 0.0, 0.0, -touching), 1.0);               // the bottom jaw: the point image
  EXPECT_NEAR(face.contact_weight(-0.02, 0.0, 0.0, -touching + 0.5 * ramp), 0.5, 1e-5);
  // Off the axis the solid must be as far from the axis: 3 mm out, lower by R - sqrt(R^2 - x^2);
  // three quarters of the ramp nearer the axis along the radius, a quarter grip.
  const double r = 0.03 - gap, x = 3e-3, angle = std::asin(x / r), nearer = r - 0.75 * ramp;
  EXPECT_EQ(face.contact_weight(0.02, 0.0, x, -0.01 + std::sqrt(r * r - x * x) + 1e-9), 1.0);
  EXPECT_NEAR(face.contact_weight(0.02, 0.0, nearer * std::sin(angle), -0.01 + nearer * std::cos(angle)), 0.25, 1e-4);
}

// The jaw above with the gap set so that the solid below is `short_of_contact` from touching.
PlatenFace jaw_short_of_its_solid(double short_of_contact) {
  const double x0 = kDp, y0 = 2.0 * kDp, angle = 35.0 * M_PI / 180.0;
  PlatenFace face;
  face.jaw_axis_height_m = y0 - x0 / std::tan(angle);
  face.jaw_radius_m = std::hypot(x0, y0 - face.jaw_axis_height_m);
  face.contact_gap_m = face.jaw_radius_m - std::hypot(x0, y0 - kDp - face.jaw_axis_height_m) - short_of_contact;
  face.contact_ramp_m = 0.25 * kDp;
  return face;
}

TYPED_TEST(PlatenFaces, JawParticleOutOfContactIsFreeSpaceToItsNearestSolidAndHalfWayUpTheRampHalfOfIt) {
  const PlatenParticle free = platen_particle_after_update<TypeParam>(jaw_short_of_its_solid(0.3 * kDp), Contact::frictionless);
  ASSERT_EQ(free.nearest_row.size(), free.row.size());
  for (int k = 0; k < 2 * inplane_components<2>; ++k) EXPECT_EQ(free.row[k], -free.nearest_row[k]) << "term " << k;
  EXPECT_EQ(free.row[2 * inplane_components<2> + 1], kRho0);
  EXPECT_EQ(free.v[0], kSolidVelocity[0]);
  EXPECT_EQ(free.v[1], kSolidVelocity[1]);

  const PlatenParticle held = platen_particle_after_update<TypeParam>(jaw_short_of_its_solid(-0.1 * kDp), Contact::frictionless);
  const PlatenParticle half = platen_particle_after_update<TypeParam>(jaw_short_of_its_solid(0.125 * kDp), Contact::frictionless);
  for (int k = 0; k < 2 * inplane_components<2>; ++k) {
    const double expected = 0.5 * held.row[k] - 0.5 * held.nearest_row[k];
    EXPECT_NEAR(half.row[k], expected, 1e-5 * std::abs(held.nearest_row[k]) + 1e-30) << "term " << k;
  }
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(half.v[d], 0.5 * held.v[d] + 0.5 * kSolidVelocity[d], 1e-6) << "v " << d;
}

TYPED_TEST(PlatenFaces, FlatPlatenDropsSigmaXyExactlyAndBondedCopiesTheWholeStress) {
  const PlatenParticle flat = platen_particle_after_update<TypeParam>(PlatenFace{}, Contact::frictionless);
  EXPECT_EQ(flat.stress.xy, 0.0);
  EXPECT_EQ(flat.stress.xx, kSolidStress.xx);
  EXPECT_EQ(flat.stress.yy, kSolidStress.yy);
  EXPECT_EQ(flat.v[0], kSolidVelocity[0]);
  EXPECT_EQ(flat.v[1], kPlatenSpeed);
  const PlatenFace jaw{0.03, 0.02, 0.02, 0.001};  // touching
  const PlatenParticle bonded = platen_particle_after_update<TypeParam>(jaw, Contact::bonded);
  EXPECT_EQ(bonded.stress.xy, kSolidStress.xy);
  EXPECT_EQ(bonded.stress.yy, kSolidStress.yy);
  EXPECT_EQ(bonded.v[0], 0.0);
  EXPECT_EQ(bonded.v[1], kPlatenSpeed);
}

}  // namespace
}  // namespace sphfrac
