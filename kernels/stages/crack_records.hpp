#pragma once
// Crack records (Particles: crack records, physics.md 2.13): when a solid particle first
// cracks in tension (D crosses the tensile mark) and when it first localises in shear
// (kappa^p crosses the shear mark while it is not yet a tensile crack), with its position
// and principal undamaged stresses at the first of the two. Stamped by the particle pass
// right after the particle's constitutive update, with the damage D of its new state.
#include <cstdint>

#include "core/particles.hpp"
#include "material/principal.hpp"
#include "stages/material_state_io.hpp"

namespace sphfrac {

struct CrackMarks {
  double tensile_damage = 0.9;             // D at which a particle counts as a tensile crack
  double shear_plastic_multiplier = 5e-3;  // kappa^p at which it counts as a shear crack
};

// A particle that is already a tensile crack gets no shear record, so its type is
// whichever came first; one that localised in shear may still crack in tension.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void stamp_crack_records(const P& p, int i, const MaterialState& state, double damage,
                                                const CrackMarks& marks, double time, std::int64_t step) {
  if (p.tensile_crack_step(i) >= 0) return;
  const bool tensile = damage >= marks.tensile_damage;
  const bool shear = p.shear_crack_step(i) < 0 && state.plastic_multiplier >= marks.shear_plastic_multiplier;
  if (!tensile && !shear) return;
  if (p.shear_crack_step(i) < 0) {  // the first record: where and under what stress
    for (int d = 0; d < Dim; ++d) p.crack_position(i, d) = p.x(i, d);
    const Vec<3> principal = principal_values(state.stress);
    for (int c = 0; c < 3; ++c) p.crack_principal_stress(i, c) = principal[c];
  }
  if (tensile) {
    p.tensile_crack_time(i) = time;
    p.tensile_crack_step(i) = step;
  } else {
    p.shear_crack_time(i) = time;
    p.shear_crack_step(i) = step;
  }
}

}  // namespace sphfrac
