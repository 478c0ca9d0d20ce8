#pragma once
// Shared pieces of the material tests: host<->backend copies, seeded random tensors,
// host reference formulas and a single-point plane-strain uniaxial-stress driver.
#include <Kokkos_Core.hpp>

#include <cmath>
#include <vector>

#include "material/material_model.hpp"
#include "material/weibull_flaws.hpp"

namespace sphfrac::testing {

template <class Exec, class T>
Kokkos::View<T*, typename Exec::memory_space> to_backend(const std::vector<T>& host) {
  Kokkos::View<T*, typename Exec::memory_space> view("input", host.size());
  auto mirror = Kokkos::create_mirror_view(view);
  for (std::size_t i = 0; i < host.size(); ++i) mirror(i) = host[i];
  Kokkos::deep_copy(view, mirror);
  return view;
}

template <class View>
std::vector<typename View::value_type> to_host(const View& view) {
  auto mirror = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  return std::vector<typename View::value_type>(mirror.data(), mirror.data() + mirror.extent(0));
}

inline double uniform(Xoshiro256& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// Random deviator with sqrt(J2) = 1; plane = true keeps xz = yz = 0.
inline Sym3 random_unit_deviator(Xoshiro256& rng, bool plane) {
  Sym3 t;
  t.xx = uniform(rng, -1, 1);
  t.yy = uniform(rng, -1, 1);
  t.zz = uniform(rng, -1, 1);
  t.xy = uniform(rng, -1, 1);
  if (!plane) {
    t.xz = uniform(rng, -1, 1);
    t.yz = uniform(rng, -1, 1);
  }
  const Sym3 s = t.deviator();
  return (1.0 / std::sqrt(s.j2())) * s;
}

// Host reference J2 written from components, independent of Sym3::j2().
inline double reference_j2(const Sym3& t) {
  const double a = t.xx - t.yy, b = t.yy - t.zz, c = t.zz - t.xx;
  return (a * a + b * b + c * c) / 6.0 + t.xy * t.xy + t.xz * t.xz + t.yz * t.yz;
}
inline double reference_yield(double alpha_phi, double k_c, const Sym3& t) {
  return std::sqrt(reference_j2(t)) + alpha_phi * (t.xx + t.yy + t.zz) - k_c;
}

inline bool bitwise_equal(const Sym3& a, const Sym3& b) {
  return a.xx == b.xx && a.yy == b.yy && a.zz == b.zz && a.xy == b.xy && a.xz == b.xz &&
         a.yz == b.yz;
}

// The gypsum set of physics.md 3.2/3.3: E = 5.96 GPa, nu = 0.2, rho = 1600, phi = 30 deg,
// c = 10.77 MPa, psi = 0.
constexpr double kPi = 3.14159265358979323846;
constexpr double kYoung = 5.96e9, kPoisson = 0.2, kDensity = 1600.0;
constexpr double kCohesion = 10.77e6;
inline MaterialModel gypsum_model(Plasticity plasticity, DpIntegration integration) {
  MaterialModel model;
  model.elastic = ElasticModuli::from_young_poisson(kYoung, kPoisson);
  model.density0_kg_m3 = kDensity;
  model.plasticity = plasticity;
  model.drucker_prager = DruckerPragerParams::plane_strain(30.0 * kPi / 180.0, kCohesion, 0.0);
  model.drucker_prager.integration = integration;
  return model;
}

KOKKOS_INLINE_FUNCTION MaterialState advance_with_lateral_rate(const MaterialModel& model,
                                                               const MaterialState& before,
                                                               double lateral_rate,
                                                               double axial_rate, double dt,
                                                               double density, double h) {
  MaterialState after = before;
  Sym3 rate;
  rate.xx = lateral_rate;
  rate.yy = axial_rate;
  update_material(model, after, rate, Spin{}, dt, density, h);
  return after;
}

// One step of plane-strain uniaxial stress: eps_dot_yy prescribed, eps_dot_zz = 0, and
// eps_dot_xx found by secant iteration on the update itself so that sigma_xx = 0 after it.
KOKKOS_INLINE_FUNCTION MaterialState uniaxial_stress_step(const MaterialModel& model,
                                                          const MaterialState& before,
                                                          double axial_rate, double dt,
                                                          double density, double h) {
  constexpr double tolerance_Pa = 1e-4;
  const double lame = model.elastic.bulk_Pa - 2.0 * model.elastic.shear_Pa / 3.0;
  const double lateral_modulus = lame + 2.0 * model.elastic.shear_Pa;
  // Elastic guess, then secant steps.
  double x_prev = -(lame * axial_rate + before.stress.xx / dt) / lateral_modulus;
  MaterialState after = advance_with_lateral_rate(model, before, x_prev, axial_rate, dt, density, h);
  double f_prev = after.stress.xx;
  if (fabs_(f_prev) <= tolerance_Pa) return after;
  double x = x_prev - f_prev / (dt * lateral_modulus);
  for (int iteration = 0; iteration < 40; ++iteration) {
    after = advance_with_lateral_rate(model, before, x, axial_rate, dt, density, h);
    const double f = after.stress.xx;
    if (fabs_(f) <= tolerance_Pa || f == f_prev) break;
    const double x_next = x - f * (x - x_prev) / (f - f_prev);
    x_prev = x;
    f_prev = f;
    x = x_next;
  }
  return after;
}

}  // namespace sphfrac::testing
