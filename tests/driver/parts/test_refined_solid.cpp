// The elastic SPH solid across a refinement zone (issue 27's verification): the leaves of
// [[refinement]] (refinement.hpp) in a periodic box, each particle with h = 1.3 of its own
// spacing and the mass of its own cell, run by the solver on every backend.
//  - Patch test: a uniform stress is an equilibrium of the continuum; the interfaces between
//    levels must not turn it into spurious stresses (< 1 % of the applied after 10^4 steps)
//    nor make energy (kinetic + elastic strain energy does not grow). Without the gradient
//    offsets (RF1) the interface pushes like a free surface.
//  - Interface reflection: a P-wave pulse in uniaxial strain (a strip periodic along y)
//    crossing from the background into a zone 2 or 4 times finer reflects < 2 % of its
//    energy (no viscosity, so that energy is only carried).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "backends.hpp"
#include "gradient_offsets.hpp"
#include "refinement.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

constexpr double dp = 1e-3, rho0 = 1600.0, young = 5.96e9, poisson = 0.2;

// A periodic box of side x side background cells with a disc zone `ratio` times finer at its
// centre (grading bands of 4 spacings), every particle at the stress `sigma`.
Particles<Kokkos::HostSpace, 2> refined_periodic_box(int side, int ratio, double zone_radius_m, const Sym3& sigma) {
  CaseConfig config;
  config.specimen.particle_spacing_m = dp;
  RefinementConfig zone;
  zone.region = RefinementConfig::Region::disc;
  zone.spacing_ratio = ratio;
  zone.center_x_m = zone.center_y_m = 0.5 * side * dp;
  zone.radius_m = zone_radius_m;
  config.refinements = {zone};
  RefinementLevels levels(config);
  struct Leaf {
    double x, y;
    int level;
  };
  std::vector<Leaf> leaves;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      for_each_leaf<2>(levels, {(i + 0.5) * dp, (j + 0.5) * dp, 0.0}, 0,
                       [&](const std::array<double, 3>& c, int level) { leaves.push_back({c[0], c[1], level}); });
  Particles<Kokkos::HostSpace, 2> p(static_cast<int>(leaves.size()));
  for (int k = 0; k < p.n_owned; ++k) {
    const double spacing = std::ldexp(dp, -leaves[k].level);
    p.id(k) = k;
    p.kind(k) = kind_solid;
    p.x(k, 0) = leaves[k].x;
    p.x(k, 1) = leaves[k].y;
    p.rho(k) = rho0;
    p.mass(k) = rho0 * spacing * spacing;
    p.h(k) = 1.3 * spacing;
    store_sym<2>(p.stress, k, sigma);
  }
  return p;
}

Periodicity periodic_box(int side) {
  Periodicity box;
  box.along(0, 0.0, side * dp).along(1, 0.0, side * dp);
  return box;
}

SolverConfig periodic_elastic(int side) {
  SolverConfig c;
  c.material.elastic = ElasticModuli::from_young_poisson(young, poisson);
  c.material.density0_kg_m3 = rho0;
  c.skin_m = 0.13 * dp;
  c.periodicity = periodic_box(side);
  c.numerics.gradient_offsets = true;
  return c;
}

template <class ExecSpace>
double total_energy(const Solver<ExecSpace, 2>& solver, const ElasticModuli& m) {
  const auto p = create_host_copy(solver.particles());
  double e = 0.0;
  for (int k = 0; k < p.n_owned; ++k) {
    const Sym3 sigma = load_sym<2>(p.stress, k), dev = sigma.deviator();
    e += 0.5 * p.mass(k) * (p.v(k, 0) * p.v(k, 0) + p.v(k, 1) * p.v(k, 1)) +
         p.mass(k) / p.rho(k) * (dev.ddot(dev) / (4.0 * m.shear_Pa) + sigma.trace() * sigma.trace() / (18.0 * m.bulk_Pa));
  }
  return e;
}

template <class ExecSpace>
class RefinedSolid : public ::testing::Test {};
TYPED_TEST_SUITE(RefinedSolid, testing::Backends, testing::BackendName);

TYPED_TEST(RefinedSolid, RefinedPatchUniformStressStaysUniformWithoutEnergyGrowth) {
  const int side = 24;
  Sym3 sigma{};
  sigma.xx = -5e6;
  sigma.yy = 2e6;
  sigma.zz = -1e6;
  sigma.xy = 1e6;
  const double applied = 5e6;
  auto host = refined_periodic_box(side, 4, 2.5e-3, sigma);
  SolverConfig config = periodic_elastic(side);
  // The largest initial acceleration, in units of a free surface's |sigma| / (rho dp).
  auto initial_acceleration = [&](const SolverConfig& c) {
    Solver<TypeParam, 2> at_rest(host, c);
    const auto p = create_host_copy(at_rest.particles());
    double largest = 0.0;
    for (int i = 0; i < p.n_owned; ++i) largest = std::max(largest, std::hypot(p.a(i, 0), p.a(i, 1)));
    return largest * rho0 * dp / applied;
  };
  const GradientOffsetReport offsets =
      solve_gradient_offsets<2>(host, std::vector<bool>(host.n_owned, false), {}, KernelKind::cubic_spline,
                                periodic_box(side));
  SolverConfig plain = config;
  plain.numerics.gradient_offsets = false;
  const double plain_acceleration = initial_acceleration(plain), corrected_acceleration = initial_acceleration(config);
  Solver<TypeParam, 2> solver(host, config);
  const double e0 = total_energy(solver, config.material.elastic);
  double largest_gain = 0.0;
  while (solver.steps() < 10000) {
    for (int n = 0; n < 500; ++n) solver.step();
    largest_gain = std::max(largest_gain, (total_energy(solver, config.material.elastic) - e0) / e0);
  }
  const auto p = create_host_copy(solver.particles());
  double spurious = 0.0;
  for (int i = 0; i < p.n_owned; ++i) {
    const Sym3 s = load_sym<2>(p.stress, i);
    for (double d : {s.xx - sigma.xx, s.yy - sigma.yy, s.zz - sigma.zz, s.xy - sigma.xy})
      spurious = std::max(spurious, std::abs(d) / applied);
  }
  std::cout << "refined patch (ratio 4, " << p.n_owned << " particles): sum V grad W h, largest "
            << offsets.largest_before << " -> " << offsets.largest_after << " (" << offsets.iterations
            << " CG iterations); initial largest |a| rho dp/|sigma| " << plain_acceleration << " plain, "
            << corrected_acceleration << " with the offsets; with them, largest stress error after 10^4 steps "
            << spurious << " of the applied, largest energy gain " << largest_gain << " of E0\n";
  EXPECT_GT(plain_acceleration, 0.3) << "the plain interface must push, or this test would not test the offsets";
  EXPECT_LT(corrected_acceleration, 1e-6);
  EXPECT_LT(spurious, 0.01);
  EXPECT_LT(largest_gain, 1e-4);
}

// Under a large uniform compression (2 % of E, elastic: far beyond what gypsum carries) a
// refined box whose velocities carry a small deterministic noise must stay at the applied
// stress, the noise damped by the viscosity. Without the interface particles' difference
// form (RF3) the noise grows: the pre-stress acting through the interface's uneven
// stencils has a geometric stiffness that a short mode there grows from (measured with
// RF1 + RF2 alone: 1e-3 -> 0.6 m/s in 2000 steps at ratio 2, docs/refinement.md). RF3 gives
// up exact momentum conservation at the interface particles: the drift is measured.
TYPED_TEST(RefinedSolid, CompressedRefinedBoxDampsANoiseInsteadOfGrowingIt) {
  const int side = 24;
  Sym3 sigma{};
  sigma.yy = -0.02 * young;
  sigma.xx = sigma.zz = 0.25 * sigma.yy;
  const double noise = 1e-3;  // m/s, against c_l ~ 2 km/s
  for (int ratio : {2, 4}) {
    auto host = refined_periodic_box(side, ratio, 3.5e-3, sigma);
    for (int k = 0; k < host.n_owned; ++k)
      for (int d = 0; d < 2; ++d) host.v(k, d) = noise * std::sin(12.9898 * (k + 1) + 78.233 * (d + 1));
    solve_gradient_offsets<2>(host, std::vector<bool>(host.n_owned, false), {}, KernelKind::cubic_spline,
                              periodic_box(side));
    auto momentum = [](const auto& p) {
      std::array<double, 2> sum{};
      for (int i = 0; i < p.n_owned; ++i)
        for (int d = 0; d < 2; ++d) sum[d] += p.mass(i) * p.v(i, d);
      return sum;
    };
    double mass = 0.0;
    for (int i = 0; i < host.n_owned; ++i) mass += host.mass(i);
    const auto momentum0 = momentum(host);
    Solver<TypeParam, 2> solver(host, periodic_elastic(side));
    while (solver.steps() < 8000) solver.step();
    const auto p = create_host_copy(solver.particles());
    double speed = 0.0, error = 0.0;
    for (int i = 0; i < p.n_owned; ++i) {
      speed = std::max(speed, std::hypot(p.v(i, 0), p.v(i, 1)));
      const Sym3 s = load_sym<2>(p.stress, i);
      error = std::max(error, std::abs(s.yy - sigma.yy) / std::abs(sigma.yy));
    }
    const auto momentum1 = momentum(p);
    const double drift = std::hypot(momentum1[0] - momentum0[0], momentum1[1] - momentum0[1]) / (mass * noise);
    std::cout << "compressed refined box (ratio " << ratio << ", " << p.n_owned << " particles, sigma_yy "
              << sigma.yy / 1e6 << " MPa), after 8000 steps: largest speed " << speed << " m/s (noise " << noise
              << "), largest sigma_yy error " << error << " of the applied, momentum change " << drift
              << " of (total mass x noise)\n";
    EXPECT_LT(speed, noise) << "ratio " << ratio << ": the noise grew";
    EXPECT_LT(error, 1e-3) << "ratio " << ratio;
    EXPECT_LT(drift, 2e-3) << "ratio " << ratio;  // measured 8e-4 (ratio 2), 4e-4 (ratio 4)
  }
}

// A strip `cells` background cells long (x) and `rows` high (periodic along y), the half
// x > x_zone refined by `ratio` (grading band before it), carrying a right-going P-wave
// pulse of width w centred at x0: v_x = v0 g, sigma_xx = -rho c_l v_x, sigma_yy = sigma_zz =
// lambda / (lambda + 2 mu) sigma_xx. Returns the fraction of the pulse's energy found in
// x < x_zone - 4 w after the pulse has crossed and a reflection would have come back.
template <class ExecSpace>
double reflected_energy_fraction(int ratio, bool offsets, int* particles) {
  const int cells = 120, rows = 8;
  const double x_zone = 60 * dp, width = 3 * dp, x0 = 30 * dp, v0 = 0.1;
  CaseConfig config;
  config.specimen.particle_spacing_m = dp;
  RefinementConfig zone;
  zone.region = RefinementConfig::Region::box;
  zone.spacing_ratio = ratio;
  zone.x_min_m = x_zone;
  zone.x_max_m = 1.0;
  zone.y_min_m = -1.0;
  zone.y_max_m = 1.0;
  config.refinements = {zone};
  RefinementLevels levels(config);
  std::vector<std::array<double, 3>> centres;
  std::vector<int> level_of;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cells; ++i)
      for_each_leaf<2>(levels, {(i + 0.5) * dp, (j + 0.5) * dp, 0.0}, 0, [&](const std::array<double, 3>& c, int l) {
        centres.push_back(c);
        level_of.push_back(l);
      });
  const ElasticModuli m = ElasticModuli::from_young_poisson(young, poisson);
  const double c_l = m.p_wave_speed(rho0), lateral = (m.bulk_Pa - 2.0 * m.shear_Pa / 3.0) / m.p_wave_modulus();
  Particles<Kokkos::HostSpace, 2> host(static_cast<int>(centres.size()));
  std::vector<bool> anchored(host.n_owned);
  for (int k = 0; k < host.n_owned; ++k) {
    const double spacing = std::ldexp(dp, -level_of[k]);
    host.id(k) = k;
    host.kind(k) = kind_solid;
    host.x(k, 0) = centres[k][0];
    host.x(k, 1) = centres[k][1];
    host.rho(k) = rho0;
    host.mass(k) = rho0 * spacing * spacing;
    host.h(k) = 1.3 * spacing;
    const double s = (centres[k][0] - x0) / width, v = v0 * std::exp(-0.5 * s * s);
    host.v(k, 0) = v;
    Sym3 sigma{};
    sigma.xx = -rho0 * c_l * v;
    sigma.yy = sigma.zz = lateral * sigma.xx;
    store_sym<2>(host.stress, k, sigma);
    // The strip's two ends are free surfaces: their sums stay theirs.
    anchored[k] = std::min(centres[k][0], cells * dp - centres[k][0]) < 2.0 * 2.0 * host.h(k);
  }
  *particles = host.n_owned;
  SolverConfig c;
  c.material.elastic = m;
  c.material.density0_kg_m3 = rho0;
  c.skin_m = 0.13 * dp;
  c.numerics.viscosity_alpha = c.numerics.viscosity_beta = 0.0;
  c.periodicity.along(1, 0.0, rows * dp);
  c.numerics.gradient_offsets = offsets;
  if (offsets) {
    Periodicity along_y;
    along_y.along(1, 0.0, rows * dp);
    solve_gradient_offsets<2>(host, anchored, {}, KernelKind::cubic_spline, along_y);
  }
  Solver<ExecSpace, 2> solver(host, c);
  auto energy_left_of = [&](double x_max) {
    const auto p = create_host_copy(solver.particles());
    double e = 0.0;
    for (int k = 0; k < p.n_owned; ++k) {
      if (p.x(k, 0) >= x_max) continue;
      const Sym3 sigma = load_sym<2>(p.stress, k), dev = sigma.deviator();
      e += 0.5 * p.mass(k) * (p.v(k, 0) * p.v(k, 0) + p.v(k, 1) * p.v(k, 1)) +
           p.mass(k) / p.rho(k) * (dev.ddot(dev) / (4.0 * m.shear_Pa) + sigma.trace() * sigma.trace() / (18.0 * m.bulk_Pa));
    }
    return e;
  };
  const double incident = energy_left_of(1.0);
  // Until the pulse's centre is 5 w past the interface (a reflection then is 5 w before it).
  while (solver.time() < (x_zone - x0 + 5.0 * width) / c_l) solver.step();
  return energy_left_of(x_zone - 4.0 * width) / incident;
}

TYPED_TEST(RefinedSolid, PWaveCrossingTwoToOneAndFourToOneInterfacesReflectsLittle) {
  for (int ratio : {2, 4}) {
    int particles = 0;
    const double plain = reflected_energy_fraction<TypeParam>(ratio, false, &particles);
    const double corrected = reflected_energy_fraction<TypeParam>(ratio, true, &particles);
    std::cout << "P-wave into a zone " << ratio << " times finer (" << particles
              << " particles): reflected energy " << plain << " plain, " << corrected << " with the offsets\n";
    EXPECT_LT(corrected, 0.02) << "ratio " << ratio;
  }
}

}  // namespace
}  // namespace sphfrac
