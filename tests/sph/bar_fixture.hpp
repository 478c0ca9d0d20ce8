#pragma once
// A bar of solids between two bonded platen blocks with the full model (DP + Grady-Kipp +
// spectral split) and Weibull flaws: the fracture and restart tests load it.
#include "lattice.hpp"
#include "material/weibull_flaws.hpp"
#include "solver.hpp"

namespace sphfrac::testing::bar {

inline constexpr double dp = 1e-3, young = 5.96e9, rho0 = 1600.0, thickness = 0.0254;
inline constexpr int nx = 10, ny = 40, platen_rows = 3;

// A bar of nx x ny solids with platen rows above and below moving at +-speed along y.
inline Particles<Kokkos::HostSpace, 2> bar_between_platens(double separation_speed) {
  auto solid = square_lattice(nx, ny, dp, 1.3, rho0);
  const int n_platen = 2 * platen_rows * nx;
  Particles<Kokkos::HostSpace, 2> p(solid.n_owned + n_platen);
  for (int k = 0; k < solid.n_owned; ++k) {
    p.id(k) = k;
    p.x(k, 0) = solid.x(k, 0);
    p.x(k, 1) = solid.x(k, 1);
  }
  int k = solid.n_owned;
  for (int side = 0; side < 2; ++side)
    for (int r = 0; r < platen_rows; ++r)
      for (int i = 0; i < nx; ++i, ++k) {
        p.id(k) = k;
        p.kind(k) = kind_boundary;
        p.x(k, 0) = i * dp;
        p.x(k, 1) = side == 0 ? (ny + r) * dp : -(r + 1) * dp;
        p.v_prescribed(k) = side == 0 ? separation_speed : -separation_speed;
        p.v(k, 1) = p.v_prescribed(k);
      }
  for (int q = 0; q < p.n_owned; ++q) {
    p.rho(q) = rho0;
    p.mass(q) = rho0 * dp * dp;
    p.h(q) = 1.3 * dp;
  }
  std::vector<double> volumes(solid.n_owned, dp * dp * thickness);
  const double k_weibull = weibull_k_from_strength(3.2e6, young, 9.0, solid.n_owned * dp * dp * thickness);
  const FlawAssignment flaws = assign_flaws(volumes, 9.0, k_weibull, 2024);
  for (int q = 0; q < solid.n_owned; ++q) {
    p.flaw_eps_min(q) = flaws.per_particle[q].flaw_eps_min;
    p.flaw_eps_max(q) = flaws.per_particle[q].flaw_eps_max;
    p.flaw_count(q) = flaws.per_particle[q].flaw_count;
  }
  return p;
}

inline SolverConfig full_model() {
  SolverConfig c;
  c.skin_m = 0.13 * dp;
  c.contact = Contact::bonded;
  auto& m = c.material;
  m.elastic = ElasticModuli::from_young_poisson(young, 0.2);
  m.density0_kg_m3 = rho0;
  m.plasticity = Plasticity::drucker_prager;
  const double phi = 30.0 * M_PI / 180.0;
  m.drucker_prager = DruckerPragerParams::plane_strain(
      phi, cohesion_from_ucs(34.5e6, drucker_prager_match(DruckerPragerCone::plane_strain, phi), 2), 0.0);
  m.damage = Damage::grady_kipp;
  m.gk.weibull_m = 9.0;
  return c;
}

}  // namespace sphfrac::testing::bar
