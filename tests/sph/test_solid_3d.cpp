// The solid in 3-D: the Jaumann rate (R22) with the full 3-D spin and the P-wave speed in a
// fully periodic box (physics.md 5, checks 3 and 1, in 3-D).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "backends.hpp"
#include "lattice.hpp"
#include "prescribed_motion.hpp"
#include "solver.hpp"
#include "standing_wave.hpp"

namespace sphfrac {
namespace {

constexpr double dp = 1e-3, rho0 = 1600.0, young = 5.96e9, poisson = 0.2, h_over_dp = 1.3, skin = 0.13 * dp;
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

// Periodic along every axis over [0, cells[d] dp), particles at cell centres.
Periodicity fully_periodic(const int (&cells)[3]) {
  Periodicity p;
  for (int d = 0; d < 3; ++d) p.along(d, 0.0, cells[d] * dp);
  return p;
}
Particles<HostSpace, 3> cell_centred_box(const int (&cells)[3]) {
  return testing::cubic_lattice(cells[0], cells[1], cells[2], dp, h_over_dp, rho0, 0.5 * dp, 0.5 * dp, 0.5 * dp);
}

// dW/dr of the 3-D cubic spline (R16 with alpha_3 = 1/(pi h^3)), written out here so that the
// prediction below does not share the solver's kernel code.
double cubic_spline_3d_slope(double r, double h) {
  const double q = r / h, scale = 1.0 / (M_PI * h * h * h * h);
  if (q < 1.0) return scale * (-3.0 * q + 2.25 * q * q);
  return q < 2.0 ? -scale * 0.75 * (2.0 - q) * (2.0 - q) : 0.0;
}

// The frequency of the mode exp(i k x) on the cubic lattice: the rate and momentum passes
// (R17, R44, uncorrected) both act on it as i S(k), S(k) = -sum_b V_b sin(k x_b) (x_b/r_b)
// dW/dr over the lattice offsets x_b within reach, so the semi-discrete frequency is c_l S(k),
// and leapfrog (R45) with step dt turns it into (2/dt) asin(c_l S(k) dt/2).
double lattice_p_wave_frequency(double k, double c_l, double dt) {
  double s = 0.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int l = -3; l <= 3; ++l) {
        const double r = dp * std::sqrt(i * i + j * j + l * l);
        if (r > 0.0) s -= dp * dp * dp * std::sin(k * i * dp) * (i * dp / r) * cubic_spline_3d_slope(r, h_over_dp * dp);
      }
  return 2.0 / dt * std::asin(0.5 * c_l * s * dt);
}

// Check 1 in 3-D: a small standing P-wave v_axis = A sin(k x_axis), 32 particles per
// wavelength, in a fully periodic box, along x and along z (the same box turned: the same
// omega to round-off). Viscosity and artificial stress are off, as in the 2-D test
// (Periodic.StandingPWaveOscillatesAtClTimesK). omega is 1.6 % below c_l k, c_l =
// sqrt((K + 4G/3)/rho) (2-D: 2e-5): the 3-D cubic spline's lattice sums at h = 1.3 dp
// (sum V x dW/dx = 0.9935 against 1.0105 in 2-D, and the sin(k x) terms at 32 particles
// per wavelength). The frequency the lattice sums predict is met to 1e-5; physics.md's
// check 1 asks for c_l within 3 %. The cross-section is the narrowest the serial domain takes:
// a period must be at least twice the neighbour reach kappa h + skin = 2.73 dp (else a
// particle would meet two images of another), so 6 particles; 5 are refused.
TYPED_TEST(Solid3d, StandingPWaveOscillatesAtClTimesKAlongXAndZ) {
  const int wavelength = 32, across = 6;
  const double k = 2.0 * M_PI / (wavelength * dp);
  const ElasticModuli moduli = ElasticModuli::from_young_poisson(young, poisson);
  const double c_l = moduli.p_wave_speed(rho0), omega = c_l * k;
  auto config = [](const int (&cells)[3]) {
    SolverConfig c;
    c.numerics.reference_spacing_m = dp;
    c.numerics.viscosity_alpha = c.numerics.viscosity_beta = 0.0;
    c.numerics.art_stress_epsilon = 0.0;
    c.material = elastic_rock();
    c.skin_m = skin;
    c.periodicity = fully_periodic(cells);
    return c;
  };
  double errors[3] = {};
  for (const int axis : {0, 2}) {
    int cells[3] = {across, across, across};
    cells[axis] = wavelength;
    auto host = cell_centred_box(cells);
    for (int i = 0; i < host.n_owned; ++i) host.v(i, axis) = 1e-5 * c_l * std::sin(k * host.x(i, axis));  // strain 1e-5
    Solver<TypeParam, 3> solver(host, config(cells));
    const testing::StandingWave wave = testing::measure_standing_wave(solver, axis, k, 1.3 * 2.0 * M_PI / omega);
    ASSERT_GE(wave.crossings, 3);
    errors[axis] = wave.omega / omega - 1.0;
    const double predicted = lattice_p_wave_frequency(k, c_l, solver.dt()) / omega - 1.0;
    std::cout << "3-D standing P-wave along axis " << axis << ": omega / (c_l k) - 1 = " << errors[axis]
              << " (lattice sums predict " << predicted << "; " << wave.crossings << " zero crossings, "
              << solver.steps() << " steps, " << host.n_owned << " particles)\n";
    EXPECT_NEAR(errors[axis], predicted, 1e-5);
    EXPECT_LT(std::abs(errors[axis]), 0.03);
  }
  EXPECT_NEAR(errors[0], errors[2], 1e-9) << "x and z are not equivalent";
  const int narrow[3] = {wavelength, across - 1, across - 1};
  EXPECT_THROW((Solver<TypeParam, 3>(cell_centred_box(narrow), config(narrow))), std::invalid_argument);
}
}  // namespace
}  // namespace sphfrac
