#pragma once
// Damaged stress from the undamaged stress and D, physics.md 2.8.
#include "core/tensor.hpp"
#include "material/principal.hpp"

namespace sphfrac {

// (R37a) spectral split sigma^D = (1 - D) sigma+ + sigma-, sigma+ = sum <sigma_i> n_i (x) n_i.
// Written as sigma - D sigma+ so that an all-compressive stress (sigma+ = 0) comes back
// bit-for-bit and an all-tensile one is scaled by (1 - D) without reconstruction error.
KOKKOS_INLINE_FUNCTION Sym3 spectral_split_damage(const Sym3& stress, double damage) {
  if (damage == 0.0) return stress;
  const Principal3 p = principal_decomposition(stress);
  if (p.values[0] <= 0.0) return stress;
  if (p.values[2] >= 0.0) return (1.0 - damage) * stress;
  const double tensile[3] = {max_(p.values[0], 0.0), max_(p.values[1], 0.0), 0.0};
  return stress - damage * spectral_sum(p, tensile);
}

// (R37b) Benz-Asphaug: p^D = p in compression (p >= 0), (1 - D) p in tension; s^D = (1 - D) s.
KOKKOS_INLINE_FUNCTION Sym3 benz_asphaug_damage(const Sym3& stress, double damage) {
  if (damage == 0.0) return stress;
  const double pressure = -stress.trace() / 3.0;
  const double damaged_pressure = pressure >= 0.0 ? pressure : (1.0 - damage) * pressure;
  return (1.0 - damage) * stress.deviator() - damaged_pressure * Sym3::identity();
}

// Optional cohesion degradation c <- (1 - D) c_0: the factor handed to Drucker-Prager.
KOKKOS_INLINE_FUNCTION double degraded_cohesion_scale(double damage) { return 1.0 - damage; }

}  // namespace sphfrac
