// The solid in 3-D: the Jaumann rate (R22) with the full 3-D spin, the P-wave speed in a
// fully periodic box (physics.md 5, checks 3 and 1), and a z-invariant slab, periodic along
// z, against the 2-D plane-strain block. The slab is SPH with the effective 2-D kernel
// sum_l W3(sqrt(r^2 + z_l^2)), not W2, so it agrees with the block to round-off only where the
// discrete operators are exact: an affine velocity field with corrected gradients, and a
// uniform state in a fully periodic box.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "material/weibull_flaws.hpp"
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

// What both slab checks load: Drucker-Prager on the plane-strain cone (R24) with dilatancy,
// Grady-Kipp damage that also degrades the cohesion, so that the plastic multiplier differs
// where the flaws do. The damage root exponent is 3 in both dimensions (the driver's
// dimension_root choice would store D^{1/2} in 2-D and D^{1/3} in 3-D).
MaterialModel plastic_damaging_rock() {
  MaterialModel m = elastic_rock();
  m.plasticity = Plasticity::drucker_prager;
  m.drucker_prager = DruckerPragerParams::plane_strain(30.0 * M_PI / 180.0, 5e6, 10.0 * M_PI / 180.0);
  m.damage = Damage::grady_kipp;
  m.gk.weibull_m = 9.0;
  m.gk.root_exponent = 3;
  m.degrade_cohesion = true;
  return m;
}

// What the slab and the block are compared on, of particle i: groups of in-plane values
// (what a 2-D particle has).
enum QuantityGroup : int {
  stress_group,
  plastic_multiplier_group,
  damage_group,
  active_flaws_group,
  density_group,
  velocity_group,
  displacement_group,
  group_count
};
constexpr const char* group_names[group_count] = {
    "stress (xx, yy, zz, xy)", "plastic multiplier", "damage", "active flaws", "density", "velocity", "displacement"};
template <int Dim>
std::vector<std::vector<double>> quantities_of(const Particles<HostSpace, Dim>& p, int i, const MaterialModel& model) {
  const Sym3 s = load_sym<Dim>(p.stress, i);
  return {{s.xx, s.yy, s.zz, s.xy},
          {p.plastic_multiplier(i)},
          {damage_at<Dim>(model, p, i)},
          {p.flaw_active(i)},
          {p.rho(i)},
          {p.v(i, 0), p.v(i, 1)},
          {p.x(i, 0) - p.x_initial(i, 0), p.x(i, 1) - p.x_initial(i, 1)}};
}

struct SlabAgreement {
  std::vector<double> relative;   // per quantity: largest |slab - block| / the block's largest magnitude
  double off_plane_stress = 0.0;  // the slab's largest |xz|, |yz| / the block's largest stress component
  std::vector<double> largest;    // per quantity: the block's largest magnitude
};

// Each particle of the slab against its 2-D counterpart: the block's particle whose id is
// the slab particle's id modulo the block's count (cubic_lattice numbers layer by layer).
SlabAgreement compare_slab_with_block(const Particles<HostSpace, 3>& slab, const Particles<HostSpace, 2>& block,
                                      const MaterialModel& model) {
  const auto block_row = testing::rows_by_id(block);
  SlabAgreement out;
  out.largest.assign(group_count, 0.0);
  std::vector<double> worst(group_count, 0.0);
  for (int j = 0; j < block.n_owned; ++j) {
    const auto values = quantities_of(block, j, model);
    for (int g = 0; g < group_count; ++g)
      for (const double v : values[g]) out.largest[g] = std::max(out.largest[g], std::abs(v));
  }
  for (int i = 0; i < slab.n_owned; ++i) {
    const auto a = quantities_of(slab, i, model);
    const auto b = quantities_of(block, block_row.at(slab.id(i) % block.n_owned), model);
    for (int g = 0; g < group_count; ++g)
      for (size_t c = 0; c < a[g].size(); ++c) worst[g] = std::max(worst[g], std::abs(a[g][c] - b[g][c]));
    const Sym3 s = load_sym<3>(slab.stress, i);
    out.off_plane_stress = std::max({out.off_plane_stress, std::abs(s.xz), std::abs(s.yz)});
  }
  out.off_plane_stress /= out.largest[stress_group];
  for (int g = 0; g < group_count; ++g)
    out.relative.push_back(out.largest[g] > 0.0 ? worst[g] / out.largest[g] : worst[g]);
  return out;
}

// Prints the agreement and expects every quantity within `tolerance`, xz and yz too.
void expect_slab_agrees(const SlabAgreement& agreement, const std::string& check, double tolerance) {
  std::cout << check << ": largest relative difference, slab against 2-D block:";
  for (int g = 0; g < group_count; ++g) std::cout << " " << group_names[g] << " " << agreement.relative[g] << ";";
  std::cout << " stress xz, yz " << agreement.off_plane_stress << "; largest of all "
            << std::max(agreement.off_plane_stress,
                        *std::max_element(agreement.relative.begin(), agreement.relative.end()))
            << "\n";
  for (int g = 0; g < group_count; ++g) EXPECT_LT(agreement.relative[g], tolerance) << group_names[g];
  EXPECT_LT(agreement.off_plane_stress, tolerance) << "stress xz, yz";
}

// Stress `stress` everywhere, and every particle the flaws of its 2-D counterpart
// (flaws_by_block_id[id modulo its size]).
template <int Dim>
void load_initial_state(Particles<HostSpace, Dim>& p, const Sym3& stress,
                        const std::vector<FlawTriple>& flaws_by_block_id) {
  for (int i = 0; i < p.n_owned; ++i) {
    store_sym<Dim>(p.stress, i, stress);
    const FlawTriple& f = flaws_by_block_id[p.id(i) % flaws_by_block_id.size()];
    p.flaw_eps_min(i) = f.flaw_eps_min;
    p.flaw_eps_max(i) = f.flaw_eps_max;
    p.flaw_count(i) = f.flaw_count;
  }
}

// The rate and particle passes under the in-plane velocity gradient L (zero out of plane),
// v = L x prescribed each step and the positions moved by x <- (I + dt L) x; the neighbour
// list built once (skin) and the periodic images refreshed each step. Corrected gradients
// differentiate the affine field exactly, at the free faces too.
template <class ExecSpace, int Dim>
Particles<HostSpace, Dim> affine_history(const Particles<HostSpace, Dim>& initial, const Periodicity& periodicity,
                                         const testing::Matrix<2>& in_plane_gradient, int steps, double dt,
                                         const MaterialModel& model) {
  using Mem = typename ExecSpace::memory_space;
  testing::Matrix<Dim> gradient{}, move{};
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      gradient.m[a][b] = a < 2 && b < 2 ? in_plane_gradient.m[a][b] : 0.0;
      move.m[a][b] = (a == b ? 1.0 : 0.0) + dt * gradient.m[a][b];
    }
  SphNumerics numerics;
  numerics.gradient_correction = true;
  SerialDomain<ExecSpace, Dim> domain(DomainBounds<Dim>{}, periodicity);
  auto p = create_device_copy<Mem>(initial);
  NeighborBuilder<ExecSpace, Dim> builder(p.n_owned, 2.0, skin, Kokkos::View<Segment*, Mem>());
  domain.update_ghosts(p, builder.cell_size(p, domain));
  builder.build(p, domain);
  for (int n = 0; n < steps; ++n) {
    testing::set_affine_velocity<ExecSpace>(p, gradient);
    domain.exchange_halo(p);
    compute_rates(ExecSpace(), p, builder.list(), numerics, CubicSpline<Dim>{});
    update_particles<ExecSpace, Dim>(ExecSpace(), p, model, numerics, CrackMarks{}, model.elastic.p_wave_modulus(),
                                     {dt, (n + 1) * dt, n + 1});
    testing::map_positions<ExecSpace>(p, move);
  }
  return create_host_copy(p);
}

// (a) An nx x ny block and the same block extruded into nz layers, periodic along z,
// through a homogeneous plane-strain history with spin: compression along y, extension along
// x and shear (L = rate [[0.9, 1], [-0.2, -1]], spin 0.6 rate), from a compressive pre-stress,
// with Drucker-Prager and Grady-Kipp on and Weibull flaws per particle. The stress goes
// through the DP return and the flaws activate in tension along x; every slab particle
// matches its 2-D counterpart to round-off (1e-10 relative) and keeps xz = yz = 0.
TYPED_TEST(Solid3d, ExtrudedSlabMatchesThePlaneStrainBlockThroughAnAffineHistory) {
  const int nx = 8, ny = 8, nz = 6, steps = 400;
  const double dt = 1e-7, rate = 50.0;  // s, 1/s: 2e-3 compression along y in all
  const testing::Matrix<2> gradient{{{0.9 * rate, 1.0 * rate}, {-0.2 * rate, -1.0 * rate}}};
  const double corner = -0.5 * (nx - 1) * dp;
  auto block = testing::square_lattice(nx, ny, dp, h_over_dp, rho0, corner, corner);
  auto slab = testing::cubic_lattice(nx, ny, nz, dp, h_over_dp, rho0, corner, corner, 0.5 * dp);
  const MaterialModel model = plastic_damaging_rock();
  const std::vector<double> areas(block.n_owned, dp * dp);
  const double weibull_k = weibull_k_from_strength(2e6, young, model.gk.weibull_m, block.n_owned * dp * dp);
  const FlawAssignment flaws = assign_flaws(areas, model.gk.weibull_m, weibull_k, 2026);
  Sym3 sigma0;
  sigma0.xx = -1e6, sigma0.yy = -2e6, sigma0.zz = -0.8e6, sigma0.xy = 0.5e6;
  load_initial_state(block, sigma0, flaws.per_particle);
  load_initial_state(slab, sigma0, flaws.per_particle);
  const auto block_end = affine_history<TypeParam, 2>(block, Periodicity(), gradient, steps, dt, model);
  const auto slab_end =
      affine_history<TypeParam, 3>(slab, Periodicity().along(2, 0.0, nz * dp), gradient, steps, dt, model);
  const SlabAgreement agreement = compare_slab_with_block(slab_end, block_end, model);
  expect_slab_agrees(agreement, "extruded slab, affine history (update_particles)", 1e-10);
  std::cout << "  largest plastic multiplier " << agreement.largest[plastic_multiplier_group] << ", largest damage "
            << agreement.largest[damage_group] << "\n";
  EXPECT_GT(agreement.largest[plastic_multiplier_group], 0.0) << "no Drucker-Prager return";
  EXPECT_GT(agreement.largest[damage_group], 0.0) << "no damage";
}

template <int Dim>
struct Finished {
  Particles<HostSpace, Dim> particles;
  double time_s;
  int neighbour_builds;
};
template <class ExecSpace, int Dim>
Finished<Dim> run_solver(const Particles<HostSpace, Dim>& initial, const SolverConfig& config, int steps) {
  Solver<ExecSpace, Dim> solver(initial, config);
  for (int n = 0; n < steps; ++n) solver.step();
  return {create_host_copy(solver.particles()), solver.time(), solver.neighbors().builds()};
}

// Largest |a| relative to that of a surface particle under the stress `scale`, |sigma|/(rho dp).
template <int Dim>
double largest_acceleration(const Particles<HostSpace, Dim>& p, double scale) {
  double largest = 0.0;
  for (int i = 0; i < p.n_owned; ++i) {
    double a2 = 0.0;
    for (int d = 0; d < Dim; ++d) a2 += p.a(i, d) * p.a(i, d);
    largest = std::max(largest, std::sqrt(a2));
  }
  return largest / (scale / (rho0 * dp));
}

// (b) The whole solver step (neighbour lists, periodic images and halo, both pair passes,
// the particle pass, the integrator) on a fully periodic block (2-D: x and y; 3-D: x, y and
// z) from a uniform stress beyond the DP surface with a tensile principal stress, every
// particle with the same flaws and a uniform drift across the periodic faces: the first step
// returns the stress to the cone, damage grows (degrading the cohesion, so the return goes
// on), and the state stays uniform, so the accelerations stay at round-off. Flaws that differ
// between particles would make the damaged stress non-uniform and the motion a genuine SPH
// solution, which the slab's effective kernel changes.
TYPED_TEST(Solid3d, ExtrudedSlabMatchesThePlaneStrainBlockThroughTheFullStep) {
  const int nx = 8, ny = 8, nz = 6, steps = 300;
  auto block = testing::square_lattice(nx, ny, dp, h_over_dp, rho0, 0.5 * dp, 0.5 * dp);
  auto slab = cell_centred_box({nx, ny, nz});
  Sym3 sigma0;  // principal stresses 5.35, -1 and -6.35 MPa: F = 1.4 MPa beyond the cone
  sigma0.xx = 5e6, sigma0.yy = -6e6, sigma0.zz = -1e6, sigma0.xy = 2e6;
  const std::vector<FlawTriple> flaws(nx * ny, FlawTriple{3e-4, 6e-4, 8});
  load_initial_state(block, sigma0, flaws);
  load_initial_state(slab, sigma0, flaws);
  const double drift[2] = {60.0, -40.0};  // m/s: about 2 dp in the run, across the faces
  for (int i = 0; i < block.n_owned; ++i)
    for (int d = 0; d < 2; ++d) block.v(i, d) = drift[d];
  for (int i = 0; i < slab.n_owned; ++i)
    for (int d = 0; d < 2; ++d) slab.v(i, d) = drift[d];
  SolverConfig config;
  config.material = plastic_damaging_rock();
  config.material.gk.crack_speed_factor = 0.04;  // damage grows over about 130 steps instead of 13
  config.skin_m = skin;
  config.periodicity = Periodicity().along(0, 0.0, nx * dp).along(1, 0.0, ny * dp);
  const auto block_end = run_solver<TypeParam, 2>(block, config, steps);
  config.periodicity.along(2, 0.0, nz * dp);
  const auto slab_end = run_solver<TypeParam, 3>(slab, config, steps);
  const SlabAgreement agreement = compare_slab_with_block(slab_end.particles, block_end.particles, config.material);
  expect_slab_agrees(agreement, "extruded slab, Solver::step", 1e-10);
  const double accelerations[2] = {largest_acceleration(block_end.particles, 6e6),
                                   largest_acceleration(slab_end.particles, 6e6)};
  std::cout << "  largest plastic multiplier " << agreement.largest[plastic_multiplier_group] << ", largest damage "
            << agreement.largest[damage_group] << "; largest |a| / (|sigma|/(rho dp)): block " << accelerations[0]
            << ", slab " << accelerations[1] << "; time " << block_end.time_s << " / " << slab_end.time_s
            << " s; neighbour builds " << block_end.neighbour_builds << " / " << slab_end.neighbour_builds << "\n";
  EXPECT_GT(agreement.largest[plastic_multiplier_group], 0.0) << "no Drucker-Prager return";
  EXPECT_GT(agreement.largest[damage_group], 0.0) << "no damage";
  for (const double a : accelerations) EXPECT_LT(a, 1e-10);
  EXPECT_NEAR(slab_end.time_s, block_end.time_s, 1e-12 * block_end.time_s);
  EXPECT_GT(std::min(block_end.neighbour_builds, slab_end.neighbour_builds), 2) << "no rebuild: nothing wrapped";
}

}  // namespace
}  // namespace sphfrac
