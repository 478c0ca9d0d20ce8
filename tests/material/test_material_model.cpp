// The composed per-particle update: plain-struct requirements, the elastic path against an
// Eigen reference, option dispatch (coupling choice, cohesion degradation).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <type_traits>
#include <vector>

#include "backends.hpp"
#include "material/material_model.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

static_assert(std::is_trivially_copyable_v<MaterialModel>, "captured by value in kernels");
static_assert(std::is_trivially_copyable_v<MaterialState>, "stored in Views");

template <class Exec>
class MaterialUpdate : public ::testing::Test {};
TYPED_TEST_SUITE(MaterialUpdate, Backends, BackendName);

struct ElasticCase {
  Sym3 stress;
  double gradient[3][3];
};

template <class Exec>
std::vector<Sym3> run_elastic(const MaterialModel& model, const std::vector<ElasticCase>& cases,
                              double dt) {
  auto in = to_backend<Exec>(cases);
  Kokkos::View<Sym3*, typename Exec::memory_space> out("out", cases.size());
  Kokkos::parallel_for(
      "test_material_model::kernel_1", Kokkos::RangePolicy<Exec>(0, cases.size()), KOKKOS_LAMBDA(const int i) {
        MaterialState state;
        state.stress = in(i).stress;
        update_material(model, state, strain_rate_from_gradient(in(i).gradient),
                        spin_from_gradient(in(i).gradient), dt, kDensity, 1e-3);
        out(i) = state.stress;
      });
  return to_host(out);
}

TYPED_TEST(MaterialUpdate, ElasticPathIsHookePlusJaumann) {
  const MaterialModel model = gypsum_model(Plasticity::none, DpIntegration::implicit_return);
  Xoshiro256 rng(3);
  std::vector<ElasticCase> cases(200);
  for (auto& c : cases) {
    c.stress = 1e7 * random_unit_deviator(rng, false) + uniform(rng, -1e7, 1e7) * Sym3::identity();
    for (auto& row : c.gradient)
      for (auto& entry : row) entry = uniform(rng, -10.0, 10.0);
  }
  const double dt = 1e-6;
  const auto out = run_elastic<TypeParam>(model, cases, dt);
  const double lame = model.elastic.bulk_Pa - 2.0 * model.elastic.shear_Pa / 3.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    // sigma + dt (lambda tr(D) I + 2 G D + W sigma - sigma W), D = sym L, W = skew L.
    Eigen::Matrix3d L, sigma;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        L(a, b) = cases[i].gradient[a][b];
        sigma(a, b) = cases[i].stress(a, b);
      }
    const Eigen::Matrix3d D = 0.5 * (L + L.transpose()), W = 0.5 * (L - L.transpose());
    const Eigen::Matrix3d expected =
        sigma + dt * (lame * D.trace() * Eigen::Matrix3d::Identity() +
                      2.0 * model.elastic.shear_Pa * D + W * sigma - sigma * W);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(out[i](a, b), expected(a, b), 1e-6) << i;
  }
}

struct DispatchResult {
  double damage_plain, damage_model;
  Sym3 damaged_plain, damaged_spectral, damaged_benz_asphaug, spectral_direct, benz_asphaug_direct;
  MaterialState degraded, intact;
};

template <class Exec>
DispatchResult run_dispatch(const MaterialModel& damaging, const MaterialState& state) {
  Kokkos::View<DispatchResult*, typename Exec::memory_space> out("out", 1);
  Kokkos::parallel_for(
      "test_material_model::kernel_2", Kokkos::RangePolicy<Exec>(0, 1), KOKKOS_LAMBDA(const int) {
        DispatchResult r;
        MaterialModel plain = damaging;
        plain.damage = Damage::none;
        r.damage_plain = damage_of(plain, state);
        r.damaged_plain = damaged_stress(plain, state);
        r.damage_model = damage_of(damaging, state);
        MaterialModel benz = damaging;
        benz.coupling = Coupling::benz_asphaug;
        r.damaged_spectral = damaged_stress(damaging, state);
        r.damaged_benz_asphaug = damaged_stress(benz, state);
        r.spectral_direct = spectral_split_damage(state.stress, r.damage_model);
        r.benz_asphaug_direct = benz_asphaug_damage(state.stress, r.damage_model);
        // Zero strain rate: only the return mapping acts; degraded cohesion must bite.
        r.degraded = state;
        update_material(damaging, r.degraded, Sym3{}, Spin{}, 1e-9, kDensity, 1e-3);
        MaterialModel intact_cohesion = damaging;
        intact_cohesion.degrade_cohesion = false;
        r.intact = state;
        update_material(intact_cohesion, r.intact, Sym3{}, Spin{}, 1e-9, kDensity, 1e-3);
        out(0) = r;
      });
  return to_host(out)[0];
}

TYPED_TEST(MaterialUpdate, OptionsDispatch) {
  MaterialModel model = gypsum_model(Plasticity::drucker_prager, DpIntegration::implicit_return);
  model.damage = Damage::grady_kipp;
  model.degrade_cohesion = true;
  const double k_c = model.drucker_prager.kc_per_cohesion * model.drucker_prager.cohesion_Pa;
  // Half damaged (one of two flaws active, root at its cap), stress just inside the intact
  // surface under mild compression.
  MaterialState state;
  state.flaw_count = 2;
  state.flaw_active = 1.0;
  state.flaw_eps_min = 1e-4;
  state.flaw_eps_max = 2e-4;
  state.damage_root = damage_root_cap(1, 2, model.gk.root_exponent);
  Xoshiro256 rng(17);
  const double mean = -5e6;
  state.stress = (1.0 - 1e-6) * (k_c - 3.0 * model.drucker_prager.alpha_phi * mean) *
                     random_unit_deviator(rng, true) +
                 mean * Sym3::identity();
  const auto r = run_dispatch<TypeParam>(model, state);

  EXPECT_EQ(r.damage_plain, 0.0);
  EXPECT_TRUE(bitwise_equal(r.damaged_plain, state.stress));
  EXPECT_EQ(r.damage_model, 0.5);
  EXPECT_TRUE(bitwise_equal(r.damaged_spectral, r.spectral_direct));
  EXPECT_TRUE(bitwise_equal(r.damaged_benz_asphaug, r.benz_asphaug_direct));
  EXPECT_FALSE(bitwise_equal(r.damaged_spectral, r.damaged_benz_asphaug));
  // With c <- (1 - D) c_0 the state is returned onto the halved surface; without, it stays.
  EXPECT_NEAR(reference_yield(model.drucker_prager.alpha_phi, 0.5 * k_c, r.degraded.stress), 0.0, 1e-8 * k_c);
  EXPECT_GT(r.degraded.plastic_multiplier, 0.0);
  EXPECT_EQ(r.intact.plastic_multiplier, 0.0);
  EXPECT_EQ(r.degraded.damage_root, state.damage_root);  // at the cap: no further growth
}

}  // namespace
}  // namespace sphfrac::testing
