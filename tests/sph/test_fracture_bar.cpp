// The full model (DP + Grady-Kipp + spectral split) on a bar between two platens: pulled
// apart it breaks across a section, pushed together the same material takes no damage.
#include <map>

#include "backends.hpp"
#include "lattice.hpp"
#include "material/weibull_flaws.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

constexpr double dp = 1e-3, young = 5.96e9, rho0 = 1600.0, thickness = 0.0254;
constexpr int nx = 10, ny = 40, platen_rows = 3;

// A bar of nx x ny solids with platen rows above and below moving at +-speed along y.
Particles<Kokkos::HostSpace, 2> bar_between_platens(double separation_speed) {
  auto solid = testing::square_lattice(nx, ny, dp, 1.3, rho0);
  const int n_platen = 2 * platen_rows * nx;
  Particles<Kokkos::HostSpace, 2> p(solid.count + n_platen);
  for (int k = 0; k < solid.count; ++k) {
    p.id(k) = k;
    p.x(k, 0) = solid.x(k, 0);
    p.x(k, 1) = solid.x(k, 1);
  }
  int k = solid.count;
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
  for (int q = 0; q < p.count; ++q) {
    p.rho(q) = rho0;
    p.mass(q) = rho0 * dp * dp;
    p.h(q) = 1.3 * dp;
  }
  std::vector<double> volumes(solid.count, dp * dp * thickness);
  const double k_weibull = weibull_k_from_strength(3.2e6, young, 9.0, solid.count * dp * dp * thickness);
  const FlawAssignment flaws = assign_flaws(volumes, 9.0, k_weibull, 2024);
  for (int q = 0; q < solid.count; ++q) {
    p.flaw_eps_min(q) = flaws.per_particle[q].eps_min;
    p.flaw_eps_max(q) = flaws.per_particle[q].eps_max;
    p.flaw_count(q) = flaws.per_particle[q].n_flaws;
  }
  return p;
}

SolverConfig full_model() {
  SolverConfig c;
  c.numerics.reference_spacing_m = dp;
  c.skin_m = 0.13 * dp;
  c.contact = Contact::bonded;
  auto& m = c.material;
  m.elastic = ElasticModuli::from_young_poisson(young, 0.2);
  m.density0_kg_m3 = rho0;
  m.plasticity = Plasticity::drucker_prager;
  m.dp = DruckerPragerParams::plane_strain(30.0 * M_PI / 180.0, cohesion_from_ucs(34.5e6, 30.0 * M_PI / 180.0), 0.0);
  m.damage = Damage::grady_kipp;
  m.gk.weibull_m = 9.0;
  return c;
}

template <class ExecSpace>
std::vector<double> damage_after_loading(double separation_speed, int steps) {
  const SolverConfig config = full_model();
  Solver<ExecSpace, 2> solver(bar_between_platens(separation_speed), config);
  for (int n = 0; n < steps; ++n) solver.step();
  auto p = create_host_copy(solver.particles());
  std::vector<double> damage_by_id(nx * ny, -1.0);
  for (int i = 0; i < p.count; ++i) {
    if (p.kind(i) != kind_solid) continue;
    damage_by_id[p.id(i)] = damage_at<2>(config.material, p, i);
  }
  return damage_by_id;
}

template <class ExecSpace>
class FractureBar : public ::testing::Test {};
TYPED_TEST_SUITE(FractureBar, testing::Backends, testing::BackendName);

TYPED_TEST(FractureBar, TensionBreaksASectionCompressionLeavesNoDamage) {
  // 0.5 m/s per end: the mean strain reaches sigma_t/E = 5.4e-4 after about 22 us.
  const int steps = 700;
  const auto pulled = damage_after_loading<TypeParam>(0.5, steps);
  int broken_rows = 0;
  for (int j = 0; j < ny; ++j) {
    int cracked = 0;
    for (int i = 0; i < nx; ++i) cracked += pulled[j * nx + i] >= 0.9;
    broken_rows += cracked == nx;
  }
  EXPECT_GE(broken_rows, 1) << "no lattice row is cracked all the way across";

  const auto pushed = damage_after_loading<TypeParam>(-0.5, steps);
  for (int id = 0; id < nx * ny; ++id) EXPECT_EQ(pushed[id], 0.0) << "particle " << id;
}

}  // namespace
}  // namespace sphfrac
