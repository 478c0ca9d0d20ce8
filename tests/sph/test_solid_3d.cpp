// The solid in 3-D: the Jaumann rate (R22) with the full 3-D spin (physics.md 5, check 3, in
// 3-D).
#include <algorithm>
#include <cmath>
#include <iostream>

#include "backends.hpp"
#include "lattice.hpp"
#include "prescribed_motion.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

constexpr double dp = 1e-3, rho0 = 1600.0, young = 5.96e9, poisson = 0.2, h_over_dp = 1.3;
using HostSpace = Kokkos::HostSpace;
using Matrix3 = testing::Matrix<3>;

Matrix3 product(const Matrix3& a, const Matrix3& b) {
  Matrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c.m[i][j] += a.m[i][k] * b.m[k][j];
  return c;
}
Matrix3 transpose(const Matrix3& a) {
  Matrix3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
  return t;
}
// a + t b
Matrix3 plus(const Matrix3& a, double t, const Matrix3& b) {
  Matrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.m[i][j] = a.m[i][j] + t * b.m[i][j];
  return c;
}
Matrix3 scaled(double t, const Matrix3& a) { return plus(Matrix3{}, t, a); }
Matrix3 commutator(const Matrix3& a, const Matrix3& b) { return plus(product(a, b), -1.0, product(b, a)); }
// K with K x = n x x.
Matrix3 cross_matrix(const Vec<3>& n) { return Matrix3{{{0.0, -n[2], n[1]}, {n[2], 0.0, -n[0]}, {-n[1], n[0], 0.0}}}; }
// Rodrigues: the rotation by `angle` about the unit axis n, I + sin K + (1 - cos) K^2.
Matrix3 rotation(const Vec<3>& n, double angle) {
  const Matrix3 k = cross_matrix(n), identity{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  return plus(plus(identity, std::sin(angle), k), 1.0 - std::cos(angle), product(k, k));
}
Vec<3> unit(double x, double y, double z) {
  const double norm = std::sqrt(x * x + y * y + z * z);
  return Vec<3>{{x / norm, y / norm, z / norm}};
}
Matrix3 as_matrix(const Sym3& s) { return Matrix3{{{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}}}; }
Sym3 as_sym(const Matrix3& a) {
  Sym3 s;
  s.xx = a.m[0][0], s.yy = a.m[1][1], s.zz = a.m[2][2];
  s.xy = a.m[0][1], s.xz = a.m[0][2], s.yz = a.m[1][2];
  return s;
}
double max_abs(const Matrix3& a) {
  double m = 0.0;
  for (const auto& row : a.m)
    for (const double v : row) m = std::max(m, std::abs(v));
  return m;
}

MaterialModel elastic_rock() {
  MaterialModel m;
  m.elastic = ElasticModuli::from_young_poisson(young, poisson);
  m.density0_kg_m3 = rho0;
  return m;
}

template <class ExecSpace>
class Solid3d : public ::testing::Test {};
TYPED_TEST_SUITE(Solid3d, testing::Backends, testing::BackendName);

// Check 3 in 3-D: a cube pre-stressed with distinct principal stresses and shear in every
// plane, turned 90 deg about the tilted axis n = (1, 2, 2)/3 by a prescribed rigid rotation
// (v = omega n x x, positions rotated exactly each step, gradient correction on so that L is
// exact at the free faces too), ends at R sigma0 R^T. Forward Euler of the Jaumann rate,
// d sigma/dt = W sigma - sigma W with W = omega K constant, multiplies the part of sigma that
// turns at k omega (k = 0, 1, 2 about n) by (1 + (k omega dt)^2)^(N/2) ~ 1 + N (k omega dt)^2/2
// and gets its phase right to O(N (omega dt)^3): the expected error after N steps is the
// first-order term -(N dt^2/2) [W, [W, R sigma0 R^T]] (2.5e-3 relative for the k = 2 part at
// N = 2000). A spin about another axis, or the 2-D spin w_xy alone, misses by over 50 %.
TYPED_TEST(Solid3d, JaumannRateRotatesStressAboutATiltedAxis) {
  using Mem = typename TypeParam::memory_space;
  const int side = 8, steps = 2000;
  const double omega = 100.0, angle = 0.5 * M_PI, dt = angle / omega / steps;  // rad/s, rad, s
  const double corner = -0.5 * (side - 1) * dp;  // centred on the origin, the rotation's fixed point
  auto host = testing::cubic_lattice(side, side, side, dp, h_over_dp, rho0, corner, corner, corner);
  // sigma0 = Q diag(-10, -4, 2) MPa Q^T, Q a fixed rotation about neither n nor an axis.
  const Matrix3 q = product(rotation(unit(0, 0, 1), 0.4), rotation(unit(1, 1, 0), 0.7));
  const Matrix3 principal{{{-10e6, 0.0, 0.0}, {0.0, -4e6, 0.0}, {0.0, 0.0, 2e6}}};
  const Matrix3 sigma0 = product(product(q, principal), transpose(q));
  for (int k = 0; k < host.n_owned; ++k) store_sym<3>(host.stress, k, as_sym(sigma0));
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<TypeParam, 3> builder(p.n_owned, 2.0, 0.0, Kokkos::View<Segment*, Mem>());
  builder.build(p);  // rigid motion: the neighbour set never changes
  SphNumerics numerics;
  numerics.reference_spacing_m = dp;
  numerics.gradient_correction = true;
  const MaterialModel model = elastic_rock();
  const Vec<3> axis = unit(1, 2, 2);
  const Matrix3 spin = scaled(omega, cross_matrix(axis));
  const Matrix3 turn = rotation(axis, omega * dt);
  for (int n = 0; n < steps; ++n) {
    testing::set_affine_velocity<TypeParam>(p, spin);
    compute_rates(TypeParam(), p, builder.list(), numerics, CubicSpline<3>{});
    update_particles<TypeParam, 3>(TypeParam(), p, model, numerics, CrackMarks{}, model.elastic.p_wave_modulus(),
                                   {dt, (n + 1) * dt, n + 1});
    testing::map_positions<TypeParam>(p, turn);
  }
  const Matrix3 r = rotation(axis, angle);
  const Matrix3 exact = product(product(r, sigma0), transpose(r));
  const Matrix3 first_order = scaled(-0.5 * steps * dt * dt, commutator(spin, commutator(spin, exact)));
  const double predicted = max_abs(first_order) / max_abs(sigma0);
  auto stress = Kokkos::create_mirror_view_and_copy(HostSpace(), p.stress);
  double error = 0.0, beyond_first_order = 0.0;
  for (int k = 0; k < p.n_owned; ++k) {
    const Matrix3 deviation = plus(as_matrix(load_sym<3>(stress, k)), -1.0, exact);
    error = std::max(error, max_abs(deviation) / max_abs(sigma0));
    beyond_first_order =
        std::max(beyond_first_order, max_abs(plus(deviation, -1.0, first_order)) / max_abs(first_order));
  }
  std::cout << "Jaumann 3-D, 90 deg about (1, 2, 2)/3 in " << steps
            << " steps: max |sigma - R sigma0 R^T| / max |sigma0| = " << error << " (first-order Euler error predicted "
            << predicted << "; beyond it: " << beyond_first_order << " of it)\n";
  EXPECT_LT(error, 1.1 * predicted);
  EXPECT_LT(beyond_first_order, 0.02);
}
}  // namespace
}  // namespace sphfrac
