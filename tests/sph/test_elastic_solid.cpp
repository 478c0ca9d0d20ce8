// The elastic SPH solid as a whole: wave speed, objectivity, conservation laws, and
// backend independence (physics.md 5, checks 1 and 3).
#include <cmath>
#include <iostream>

#include "backends.hpp"
#include "lattice.hpp"
#include "prescribed_motion.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

constexpr double young = 5.96e9, poisson = 0.2, rho0 = 1600.0;

MaterialModel elastic_gypsum() {
  MaterialModel m;
  m.elastic = ElasticModuli::from_young_poisson(young, poisson);
  m.density0_kg_m3 = rho0;
  m.plasticity = Plasticity::none;
  m.damage = Damage::none;
  return m;
}

SolverConfig elastic_config(double dp) {
  SolverConfig c;
  c.material = elastic_gypsum();
  c.skin_m = 0.1 * 1.3 * dp;
  return c;
}

template <class ExecSpace>
class ElasticSolid : public ::testing::Test {};
TYPED_TEST_SUITE(ElasticSolid, testing::Backends, testing::BackendName);

// Check 1: a velocity pulse in a bar under uniaxial strain (the 1-D solver, equivalent to
// a laterally periodic column) travels at c_l = sqrt((K + 4G/3)/rho).
TYPED_TEST(ElasticSolid, PWaveSpeedInUniaxialStrain) {
  const double dp = 0.5e-3, length = 1.0, width = 10.0 * dp;  // ~40 particles per wavelength
  const int n = static_cast<int>(length / dp);
  Particles<Kokkos::HostSpace, 1> host(n);
  for (int k = 0; k < n; ++k) {
    host.id(k) = k;
    host.x(k, 0) = k * dp;
    host.rho(k) = rho0;
    host.mass(k) = rho0 * dp;
    host.h(k) = 1.3 * dp;
    const double s = (host.x(k, 0) - 0.5 * length) / width;
    host.v(k, 0) = 0.01 * std::exp(-0.5 * s * s);
  }
  Solver<TypeParam, 1> solver(host, elastic_config(dp));
  const double c_l = ElasticModuli::from_young_poisson(young, poisson).p_wave_speed(rho0);
  // Centroid of v^2 over the right-moving half of the split pulse.
  auto front = [&]() {
    auto p = create_host_copy(solver.particles());
    double weighted = 0.0, total = 0.0;
    for (int k = 0; k < p.n_owned; ++k)
      if (p.x(k, 0) > 0.5 * length) {
        const double w = p.v(k, 0) * p.v(k, 0);
        weighted += w * p.x(k, 0);
        total += w;
      }
    return weighted / total;
  };
  while (solver.time() < 0.05 / c_l) solver.step();  // let the pulse split
  const double t1 = solver.time(), x1 = front();
  while (solver.time() < 0.25 / c_l) solver.step();
  const double speed = (front() - x1) / (solver.time() - t1);
  std::cout << "P-wave: measured " << speed << " m/s, c_l = " << c_l << " m/s\n";
  EXPECT_NEAR(speed / c_l, 1.0, 0.03);
}

// Check 3: a block pre-stressed to sigma_xx = -10 MPa, driven through a 90 degree rigid
// rotation, ends with sigma_yy = -10 MPa: the Jaumann rate (R22) rotates the stress.
TYPED_TEST(ElasticSolid, JaumannRateRotatesStressWithTheBody) {
  using Mem = typename TypeParam::memory_space;
  const double dp = 1e-3, omega = 100.0;  // rad/s
  auto host = testing::square_lattice(20, 20, dp, 1.3, rho0, -9.5 * dp, -9.5 * dp);
  for (int k = 0; k < host.n_owned; ++k) host.stress(k, 0) = -10e6;
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<TypeParam, 2> builder(p.n_owned, 2.0, 0.0, Kokkos::View<Segment*, Mem>());
  builder.build(p);  // rigid motion: the neighbour set never changes
  SolverConfig config = elastic_config(dp);
  // Corrected gradients make L of a rigid rotation exact at the block's free edges too, so
  // only the Jaumann update itself is under test.
  config.numerics.gradient_correction = true;
  const int steps = 2000;
  const double dt = 0.5 * M_PI / omega / steps;
  const double c = std::cos(omega * dt), s = std::sin(omega * dt);
  // Rigid rotation about the origin: v = omega e_z x x, and positions turned by omega dt.
  const testing::Matrix<2> spin{{{0.0, -omega}, {omega, 0.0}}}, turn{{{c, -s}, {s, c}}};
  const double p_wave_modulus = config.material.elastic.p_wave_modulus();
  for (int n = 0; n < steps; ++n) {
    testing::set_affine_velocity<TypeParam>(p, spin);
    compute_rates(TypeParam(), p, builder.list(), config.numerics, CubicSpline<2>{});
    update_particles<TypeParam, 2>(TypeParam(), p, config.material, config.numerics, config.crack_marks,
                                   p_wave_modulus, {dt, (n + 1) * dt, n + 1});
    testing::map_positions<TypeParam>(p, turn);
  }
  auto stress = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.stress);
  for (int k = 0; k < p.n_owned; ++k) {
    EXPECT_NEAR(stress(k, 0), 0.0, 0.1e6) << "particle " << k;
    EXPECT_NEAR(stress(k, 1), -10e6, 0.1e6) << "particle " << k;
    EXPECT_NEAR(stress(k, 2), 0.0, 0.1e6) << "particle " << k;
    const double mean = 0.5 * (stress(k, 0) + stress(k, 1));
    const double radius = std::hypot(0.5 * (stress(k, 0) - stress(k, 1)), stress(k, 2));
    EXPECT_NEAR(mean - radius, -10e6, 0.1e6);  // principal stresses keep their magnitudes
    EXPECT_NEAR(mean + radius, 0.0, 0.1e6);
  }
}

template <class ExecSpace>
void random_velocities(Particles<Kokkos::HostSpace, 2>& host, double amplitude) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (int k = 0; k < host.n_owned; ++k)
    for (int d = 0; d < 2; ++d) host.v(k, d) = u(rng);
}

// Without boundaries every pair force is equal and opposite: total momentum is
// conserved to round-off.
TYPED_TEST(ElasticSolid, LinearMomentumConservedToRoundOff) {
  const double dp = 1e-3;
  auto host = testing::square_lattice(16, 16, dp, 1.3, rho0);
  testing::jitter(host, 0.1 * dp, 9);
  random_velocities<TypeParam>(host, 1.0);
  Solver<TypeParam, 2> solver(host, elastic_config(dp));
  auto momentum = [&](double& px, double& py, double& scale) {
    auto p = create_host_copy(solver.particles());
    px = py = scale = 0.0;
    for (int k = 0; k < p.n_owned; ++k) {
      px += p.mass(k) * p.v(k, 0);
      py += p.mass(k) * p.v(k, 1);
      scale += p.mass(k) * std::hypot(p.v(k, 0), p.v(k, 1));
    }
  };
  double px0, py0, scale0;
  momentum(px0, py0, scale0);
  for (int n = 0; n < 300; ++n) solver.step();
  double px, py, scale;
  momentum(px, py, scale);
  EXPECT_NEAR(px, px0, 1e-12 * scale0);
  EXPECT_NEAR(py, py0, 1e-12 * scale0);
  EXPECT_GT(solver.neighbors().builds(), 1);  // the particles moved through the skin
}

// Kinetic + elastic strain energy of a freely vibrating block without artificial viscosity
// (it dissipates by design): the largest relative drift from the initial energy, sampled
// every `every` steps, over `steps` steps or until the drift exceeds `stop_above`. The
// solver's own per-step health check throws on any NaN.
struct EnergyDrift {
  double largest;
  long steps;
};
template <class ExecSpace>
EnergyDrift largest_energy_drift(long steps, long every, double art_stress_epsilon = 0.0, double stop_above = 1e300) {
  const double dp = 1e-3, side = 20;
  auto host = testing::square_lattice(side, side, dp, 1.3, rho0);
  for (int k = 0; k < host.n_owned; ++k) host.v(k, 0) = 0.5 * std::sin(M_PI * host.x(k, 1) / (side * dp));
  SolverConfig config = elastic_config(dp);
  config.numerics.viscosity_alpha = config.numerics.viscosity_beta = 0.0;
  config.numerics.art_stress_epsilon = art_stress_epsilon;
  Solver<ExecSpace, 2> solver(host, config);
  const ElasticModuli m = config.material.elastic;
  auto energy = [&]() {
    auto p = create_host_copy(solver.particles());
    double e = 0.0;
    for (int k = 0; k < p.n_owned; ++k) {
      const Sym3 sigma = load_sym<2>(p.stress, k);
      const Sym3 dev = sigma.deviator();
      const double strain_energy_density =
          dev.ddot(dev) / (4.0 * m.shear_Pa) + sigma.trace() * sigma.trace() / (18.0 * m.bulk_Pa);
      e += 0.5 * p.mass(k) * (p.v(k, 0) * p.v(k, 0) + p.v(k, 1) * p.v(k, 1)) +
           p.mass(k) / p.rho(k) * strain_energy_density;
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0.0;
  while (solver.steps() < steps && worst <= stop_above) {
    for (long n = 0; n < every; ++n) solver.step();
    const double drift = std::abs(energy() - e0) / e0;
    EXPECT_TRUE(std::isfinite(drift)) << "energy not finite after " << solver.steps() << " steps";
    worst = std::max(worst, drift);
  }
  return {worst, solver.steps()};
}

TYPED_TEST(ElasticSolid, TotalEnergyDriftBelowOnePercentOverTenThousandSteps) {
  const EnergyDrift drift = largest_energy_drift<TypeParam>(10000, 500);
  std::cout << "energy: largest relative drift over 10^4 steps " << drift.largest << "\n";
  EXPECT_EQ(drift.steps, 10000);
  EXPECT_LT(drift.largest, 0.01);
}

// Why Gray's artificial stress is off by default: it is not derived from a potential, and
// where the stress oscillates through zero its tensile-only term (R40) pumps energy into
// the lattice's short waves at a rate of order epsilon c_l / h, whatever the stress level.
// Without viscosity the same block then gains energy without bound; with it, the
// viscosity must remove that energy, and the noise left triggers fracture earlier the
// slower the loading (tests/validation/results/resolution_independence.md).
TYPED_TEST(ElasticSolid, GrayArtificialStressFeedsEnergyIntoAnUndampedBlock) {
  const EnergyDrift drift = largest_energy_drift<TypeParam>(10000, 500, 0.3, 1.0);
  std::cout << "energy with artificial stress 0.3 and no viscosity: relative drift " << drift.largest << " after "
            << drift.steps << " steps\n";
  EXPECT_GT(drift.largest, 1.0);
}

// The soak test: ten times longer, the same bound (excluded from the sanitizer run by name).
TYPED_TEST(ElasticSolid, SoakHundredThousandStepsEnergyDriftBelowOnePercent) {
  const EnergyDrift drift = largest_energy_drift<TypeParam>(100000, 5000);
  std::cout << "energy: largest relative drift over 10^5 steps " << drift.largest << "\n";
  EXPECT_EQ(drift.steps, 100000);
  EXPECT_LT(drift.largest, 0.01);
}

// With the default viscosity on, the same block may only lose energy.
TYPED_TEST(ElasticSolid, DefaultNumericsNeverGainEnergy) {
  const double dp = 1e-3, side = 20;
  auto host = testing::square_lattice(side, side, dp, 1.3, rho0);
  for (int k = 0; k < host.n_owned; ++k) host.v(k, 0) = 0.5 * std::sin(M_PI * host.x(k, 1) / (side * dp));
  Solver<TypeParam, 2> solver(host, elastic_config(dp));
  auto kinetic = [&]() {
    auto p = create_host_copy(solver.particles());
    double e = 0.0;
    for (int k = 0; k < p.n_owned; ++k)
      e += 0.5 * p.mass(k) * (p.v(k, 0) * p.v(k, 0) + p.v(k, 1) * p.v(k, 1));
    return e;
  };
  const double e0 = kinetic();
  for (int block = 0; block < 10; ++block) {
    for (int n = 0; n < 500; ++n) solver.step();
    EXPECT_LT(kinetic(), e0) << "after " << solver.steps() << " steps";
  }
}

}  // namespace
}  // namespace sphfrac
