#pragma once
// Grady-Kipp / Benz-Asphaug tensile damage, physics.md 2.7. Each particle carries the
// compact flaw triple (eps_min, eps_max, n_tot) from weibull_flaws.hpp, its (expected,
// real-valued) active-flaw count n_act and the damage root D^{1/r}.
#include "core/tensor.hpp"
#include "material/principal.hpp"

namespace sphfrac {

struct GradyKippParams {
  double weibull_m = 9.0;             // R31 exponent m (the one used to assign the flaws)
  double crack_speed_factor = 0.4;    // R35 c_g / c_l
  double growth_length_factor = 2.0;  // R35 R_s / h: 2 (kappa h, OpenSPH) or 1 (h)
  int root_exponent = 3;              // r of the stored D^{1/r}: 3 (B&A) or Dim (miluphcuda)
};

// (R33) local tensile strain sigma~_1 / E from the largest principal undamaged stress
// (sigma_zz included); <= 0 means no flaw can activate.
KOKKOS_INLINE_FUNCTION double local_tensile_strain(const Sym3& undamaged_stress, double young_Pa) {
  return max_principal(undamaged_stress) / young_Pa;
}

// (R34) flaws of the particle with threshold <= strain, from the compact triple (R32). The
// first flaw sits at eps_min and the last at eps_max; the n_tot - 2 between them are
// uniform in eps^m (flaw index j is proportional to eps_j^m), so the expected count is
//   n_act = 1 + (n_tot - 2)(eps^m - eps_min^m)/(eps_max^m - eps_min^m)  for eps_min <= eps < eps_max,
// n_tot from eps_max on. physics.md's (n_tot - 1) form over-counts by that fraction per
// particle (+11% at eps_(N_f/2) for N = 2e4) and rounding to an integer under-counts
// (-24% at eps_(N)); this form matches k V eps^m to < 1% (test_weibull_flaws). The count is
// therefore real-valued. Powers are of ratios to eps_max so eps^m cannot underflow.
KOKKOS_INLINE_FUNCTION double active_flaws(double strain, double eps_min, double eps_max,
                                           int flaw_count, double weibull_m) {
  if (flaw_count <= 0 || !(strain > 0.0) || strain < eps_min) return 0.0;
  if (strain >= eps_max) return flaw_count;
  const double low = pow_(eps_min / eps_max, weibull_m);
  const double fraction = (pow_(strain / eps_max, weibull_m) - low) / (1.0 - low);
  return 1.0 + (flaw_count - 2) * fraction;
}

// x^r for the small integer root exponent (exact for r = 1, and no pow round-off).
KOKKOS_INLINE_FUNCTION double int_power(double x, int r) {
  double p = 1.0;
  for (int i = 0; i < r; ++i) p *= x;
  return p;
}

// (R36) D <= min(1, n_act / n_tot), expressed on the root variable.
KOKKOS_INLINE_FUNCTION double damage_cap(double flaw_active, int flaw_count) {
  return flaw_count > 0 ? min_(1.0, flaw_active / flaw_count) : 0.0;
}
KOKKOS_INLINE_FUNCTION double damage_root_cap(double flaw_active, int flaw_count, int root_exponent) {
  const double cap = damage_cap(flaw_active, flaw_count);
  return cap >= 1.0 ? 1.0 : pow_(cap, 1.0 / root_exponent);
}

// (R35) d(D^{1/r})/dt = n_act^{1/r} c_g / R_s, forward Euler, then the R36 cap.
KOKKOS_INLINE_FUNCTION double grow_damage_root(double damage_root, double flaw_active, int flaw_count,
                                               int root_exponent, double crack_speed,
                                               double growth_length, double dt) {
  if (!(flaw_active > 0.0)) return damage_root;
  const double rate = pow_(flaw_active, 1.0 / root_exponent) * crack_speed / growth_length;
  return min_(damage_root + dt * rate, damage_root_cap(flaw_active, flaw_count, root_exponent));
}

// D from the root. A root held at its cap maps to the cap itself, so a saturated D is
// exactly n_act / n_tot (e.g. 0.5) rather than (0.5^{1/3})^3.
KOKKOS_INLINE_FUNCTION double damage_from_root(double damage_root, double flaw_active, int flaw_count,
                                               int root_exponent) {
  if (damage_root >= damage_root_cap(flaw_active, flaw_count, root_exponent))
    return damage_cap(flaw_active, flaw_count);
  return int_power(damage_root, root_exponent);
}

// (R49) Grady & Kipp 1980: under a constant strain rate above this one, the cracks growing at
// crack_speed cannot relieve a body of size `size` whose weakest flaw opens at static_strain
// before more flaws open, and the strength rises as rate^(3/(m+3)): the rate below which
// loading is quasi-static for the damage model.
inline double grady_kipp_transition_strain_rate(double crack_speed_m_s, double static_strain, double size_m,
                                                double weibull_m) {
  const double m = weibull_m;
  return crack_speed_m_s * static_strain / size_m * std::cbrt(8.0 * M_PI / ((m + 1.0) * (m + 2.0) * (m + 3.0)));
}

}  // namespace sphfrac
