// Grady-Kipp damage (R33-R36): no damage without tension, growth rate and cap
// (physics.md checks 6 and 7).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backends.hpp"
#include "material/grady_kipp.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class GradyKipp : public ::testing::Test {};
TYPED_TEST_SUITE(GradyKipp, Backends, BackendName);

constexpr double kSmoothingLength = 0.65e-3;

MaterialModel damage_model(Plasticity plasticity) {
  MaterialModel model = gypsum_model(plasticity, DpIntegration::implicit_return);
  model.damage = Damage::grady_kipp;
  model.gk.weibull_m = 9.0;
  return model;
}

// Loading paths for the compression check, and a tension path as the positive control.
enum class Path { hydrostatic_compression, uniaxial_strain_compression, uniaxial_stress_compression, uniaxial_stress_tension };

struct PathRecord {
  int compressive_steps = 0;         // steps that ended with sigma~_1 <= 0
  int damaged_compressive_steps = 0; // of those, steps with any trace of damage
  double final_damage = 0.0;
};

constexpr int kPathSteps = 400;

template <class Exec>
std::vector<PathRecord> run_paths(const MaterialModel& model, const std::vector<Path>& paths) {
  auto d_paths = to_backend<Exec>(paths);
  Kokkos::View<PathRecord*, typename Exec::memory_space> out("out", paths.size());
  Kokkos::parallel_for(
      "test_grady_kipp::kernel_1", Kokkos::RangePolicy<Exec>(0, paths.size()), KOKKOS_LAMBDA(const int i) {
        // Flaws so weak that any real tension would activate them at once.
        MaterialState state;
        state.flaw_eps_min = 1e-10;
        state.flaw_eps_max = 1e-9;
        state.flaw_count = 5;
        PathRecord record;
        const double dt = 1e-6;
        for (int step = 0; step < kPathSteps; ++step) {
          if (d_paths(i) == Path::hydrostatic_compression) {
            update_material(model, state, -10.0 * Sym3::identity(), Spin{}, dt, kDensity, kSmoothingLength);
          } else if (d_paths(i) == Path::uniaxial_strain_compression) {
            Sym3 rate;
            rate.yy = -10.0;
            update_material(model, state, rate, Spin{}, dt, kDensity, kSmoothingLength);
          } else {
            const double axial = d_paths(i) == Path::uniaxial_stress_tension ? 1.0 : -10.0;
            state = uniaxial_stress_step(model, state, axial, dt, kDensity, kSmoothingLength);
          }
          if (max_principal(state.stress) <= 0.0) {
            ++record.compressive_steps;
            const Sym3 damaged = damaged_stress(model, state);
            const bool untouched = damaged.xx == state.stress.xx && damaged.yy == state.stress.yy &&
                                   damaged.zz == state.stress.zz && damaged.xy == state.stress.xy;
            if (state.damage_root != 0.0 || damage_of(model, state) != 0.0 ||
                state.flaw_active != 0.0 || !untouched)
              ++record.damaged_compressive_steps;
          }
        }
        record.final_damage = damage_of(model, state);
        out(i) = record;
      });
  return to_host(out);
}

TYPED_TEST(GradyKipp, DamageIsExactlyZeroWithoutTension) {
  const std::vector<Path> paths = {Path::hydrostatic_compression, Path::uniaxial_strain_compression,
                                   Path::uniaxial_stress_compression, Path::uniaxial_stress_tension};
  for (const Plasticity plasticity : {Plasticity::none, Plasticity::drucker_prager}) {
    const auto records = run_paths<TypeParam>(damage_model(plasticity), paths);
    for (std::size_t p = 0; p < 3; ++p) {
      SCOPED_TRACE("compression path " + std::to_string(p));
      EXPECT_EQ(records[p].damaged_compressive_steps, 0);
      EXPECT_EQ(records[p].final_damage, 0.0);
    }
    // Pure compression paths are compressive at every step; sigma_xx = 0 in uniaxial stress
    // may sit a round-off above zero, so that path is only required to stay undamaged.
    EXPECT_EQ(records[0].compressive_steps, kPathSteps);
    EXPECT_EQ(records[1].compressive_steps, kPathSteps);
    // Positive control: the same flaws under tension do damage the particle.
    EXPECT_GT(records[3].final_damage, 0.0);
  }
}

struct HeldCase {
  MaterialModel model;
  MaterialState state;  // stress held constant (elastic, zero strain rate)
};
struct DamageSample {
  double root, damage, flaw_active;
};

constexpr int kHeldSteps = 4000;  // 4 us: full damage (1.6 us) before the unloading at 2 us
constexpr double kHeldDt = 1e-9;

template <class Exec>
std::vector<DamageSample> run_held(const std::vector<HeldCase>& cases) {
  auto d_cases = to_backend<Exec>(cases);
  Kokkos::View<DamageSample**, Kokkos::LayoutRight, typename Exec::memory_space> history(
      "history", cases.size(), kHeldSteps);
  Kokkos::parallel_for(
      "test_grady_kipp::kernel_2", Kokkos::RangePolicy<Exec>(0, cases.size()), KOKKOS_LAMBDA(const int i) {
        const MaterialModel& model = d_cases(i).model;
        MaterialState state = d_cases(i).state;
        const Sym3 held = state.stress;
        for (int step = 0; step < kHeldSteps; ++step) {
          // The second half unloads to compression: active flaws must stay active.
          if (step == kHeldSteps / 2) state.stress = -1.0 * held;
          update_material(model, state, Sym3{}, Spin{}, kHeldDt, kDensity, kSmoothingLength);
          history(i, step) = DamageSample{state.damage_root, damage_of(model, state), state.flaw_active};
        }
      });
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), history);
  return std::vector<DamageSample>(host.data(), host.data() + host.size());
}

HeldCase held_uniaxial_tension(double strain, double eps_min, double eps_max, int flaw_count) {
  HeldCase c{damage_model(Plasticity::none), MaterialState{}};
  c.state.stress.xx = strain * kYoung;
  c.state.flaw_eps_min = eps_min;
  c.state.flaw_eps_max = eps_max;
  c.state.flaw_count = flaw_count;
  return c;
}

TYPED_TEST(GradyKipp, SingleFlawGrowthRateAndFullDamageTime) {
  const double eps_min = 1e-4;
  HeldCase cube_root = held_uniaxial_tension(2.0 * eps_min, eps_min, eps_min, 1);
  HeldCase square_root = cube_root;  // the 2-D variant: D^{1/2}, R_s = h
  square_root.model.gk.root_exponent = 2;
  square_root.model.gk.growth_length_factor = 1.0;
  const auto history = run_held<TypeParam>({cube_root, square_root});

  const ElasticModuli moduli = ElasticModuli::from_young_poisson(kYoung, kPoisson);
  const double crack_speed = 0.4 * std::sqrt((moduli.bulk_Pa + 4.0 * moduli.shear_Pa / 3.0) / kDensity);
  EXPECT_NEAR(crack_speed, 814.0, 1.0);  // physics.md 3.2
  const double lengths[2] = {2.0 * kSmoothingLength, kSmoothingLength};
  const double expected_full_time[2] = {1.60e-6, 0.80e-6};  // physics.md 3.3
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(c == 0 ? "D^(1/3), R_s = 2h" : "D^(1/2), R_s = h");
    const DamageSample* run = history.data() + c * kHeldSteps;
    const double full_time = lengths[c] / crack_speed;
    EXPECT_NEAR(full_time, expected_full_time[c], 0.01 * expected_full_time[c]);
    int full_step = -1;
    for (int n = 0; n < kHeldSteps && full_step < 0; ++n) {
      const double t = (n + 1) * kHeldDt;
      ASSERT_EQ(run[n].flaw_active, 1.0);
      if (run[n].damage == 1.0) {
        full_step = n;
      } else {
        ASSERT_NEAR(run[n].root, crack_speed * t / lengths[c], 1e-10) << "step " << n;
      }
    }
    ASSERT_GE(full_step, 0);
    const double t_full = (full_step + 1) * kHeldDt;
    EXPECT_GE(t_full, full_time);
    EXPECT_LE(t_full, full_time + kHeldDt);
    EXPECT_EQ(run[kHeldSteps - 1].damage, 1.0);  // stays fully damaged after unloading
  }
}

TYPED_TEST(GradyKipp, DamageCappedAtActiveFraction) {
  // Four flaws, two already active; held at eps_min, where the strain alone would give one.
  HeldCase c = held_uniaxial_tension(1e-4, 1e-4, 3e-4, 4);
  c.state.flaw_active = 2.0;
  const auto history = run_held<TypeParam>({c});
  double previous = 0.0;
  for (int n = 0; n < kHeldSteps; ++n) {
    ASSERT_EQ(history[n].flaw_active, 2.0) << "step " << n;
    ASSERT_LE(history[n].damage, 0.5);
    ASSERT_GE(history[n].damage, previous);
    previous = history[n].damage;
  }
  EXPECT_EQ(history[kHeldSteps / 2 - 1].damage, 0.5);
  EXPECT_EQ(history[kHeldSteps - 1].damage, 0.5);
}

TEST(GradyKippFlawCount, CompactInterpolation) {
  const double m = 6.0, lo = 1e-4, hi = 2e-4;
  EXPECT_EQ(active_flaws(0.0, lo, hi, 7, m), 0.0);
  EXPECT_EQ(active_flaws(-1.0, lo, hi, 7, m), 0.0);
  EXPECT_EQ(active_flaws(0.999 * lo, lo, hi, 7, m), 0.0);
  EXPECT_EQ(active_flaws(lo, lo, hi, 7, m), 1.0);
  EXPECT_EQ(active_flaws(hi, lo, hi, 7, m), 7.0);
  EXPECT_EQ(active_flaws(10 * hi, lo, hi, 7, m), 7.0);
  // Half-way in eps^m: the first flaw plus half of the five interior ones.
  const double mid = std::pow(0.5 * (std::pow(lo, m) + std::pow(hi, m)), 1.0 / m);
  EXPECT_NEAR(active_flaws(mid, lo, hi, 7, m), 3.5, 1e-12);
  EXPECT_EQ(active_flaws(0.5 * (lo + hi), lo, hi, 2, m), 1.0);  // no interior flaws
  EXPECT_EQ(active_flaws(lo, lo, lo, 1, m), 1.0);
}

}  // namespace
}  // namespace sphfrac::testing
