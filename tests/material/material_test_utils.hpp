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

// Axes of a stress-free-lateral test: the loaded ones all get the prescribed rate, the free
// ones share one rate that keeps their stress 0 (isotropy keeps them equal), the rest are
// held at zero strain rate (plane strain).
struct LoadedAxes {
  bool loaded[3];
  bool free[3];
};
// Plane-strain uniaxial: y loaded, x free, z held (a function: device code may not read a
// namespace-scope host variable).
KOKKOS_INLINE_FUNCTION constexpr LoadedAxes plane_strain_uniaxial() { return {{false, true, false}, {true, false, false}}; }
inline constexpr LoadedAxes triaxial_uniaxial{{false, true, false}, {true, false, true}};  // free x, z
inline constexpr LoadedAxes equal_biaxial{{true, true, false}, {false, false, true}};      // free z

KOKKOS_INLINE_FUNCTION MaterialState advance_with_rates(const MaterialModel& model, const MaterialState& before,
                                                        const LoadedAxes& axes, double free_rate,
                                                        double loaded_rate, double dt, double density, double h) {
  MaterialState after = before;
  double rate[3];
  for (int d = 0; d < 3; ++d) rate[d] = axes.loaded[d] ? loaded_rate : (axes.free[d] ? free_rate : 0.0);
  Sym3 strain_rate;
  strain_rate.xx = rate[0];
  strain_rate.yy = rate[1];
  strain_rate.zz = rate[2];
  update_material(model, after, strain_rate, Spin{}, dt, density, h);
  return after;
}

KOKKOS_INLINE_FUNCTION double free_axis_stress(const MaterialState& state, const LoadedAxes& axes) {
  return axes.free[0] ? state.stress.xx : (axes.free[1] ? state.stress.yy : state.stress.zz);
}

// One step: the loaded axes' rate prescribed, the free axes' rate found by secant iteration
// on the update itself so that their stress is 0 after it.
KOKKOS_INLINE_FUNCTION MaterialState stress_free_step(const MaterialModel& model, const MaterialState& before,
                                                      const LoadedAxes& axes, double loaded_rate, double dt,
                                                      double density, double h) {
  constexpr double tolerance_Pa = 1e-4;
  int n_loaded = 0, n_free = 0;
  for (int d = 0; d < 3; ++d) {
    n_loaded += axes.loaded[d];
    n_free += axes.free[d];
  }
  const double lame = model.elastic.bulk_Pa - 2.0 * model.elastic.shear_Pa / 3.0;
  const double free_modulus = n_free * lame + 2.0 * model.elastic.shear_Pa;
  // Elastic guess, then secant steps.
  double x_prev = -(n_loaded * lame * loaded_rate + free_axis_stress(before, axes) / dt) / free_modulus;
  MaterialState after = advance_with_rates(model, before, axes, x_prev, loaded_rate, dt, density, h);
  double f_prev = free_axis_stress(after, axes);
  if (fabs_(f_prev) <= tolerance_Pa) return after;
  double x = x_prev - f_prev / (dt * free_modulus);
  for (int iteration = 0; iteration < 40; ++iteration) {
    after = advance_with_rates(model, before, axes, x, loaded_rate, dt, density, h);
    const double f = free_axis_stress(after, axes);
    if (fabs_(f) <= tolerance_Pa || f == f_prev) break;
    const double x_next = x - f * (x - x_prev) / (f - f_prev);
    x_prev = x;
    f_prev = f;
    x = x_next;
  }
  return after;
}

// Plane-strain uniaxial stress: eps_dot_yy prescribed, eps_dot_zz = 0, sigma_xx = 0.
KOKKOS_INLINE_FUNCTION MaterialState uniaxial_stress_step(const MaterialModel& model, const MaterialState& before,
                                                          double axial_rate, double dt, double density, double h) {
  return stress_free_step(model, before, plane_strain_uniaxial(), axial_rate, dt, density, h);
}

}  // namespace sphfrac::testing
