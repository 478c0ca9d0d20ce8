#pragma once
// One particle's constitutive state read from and written to the particle Views (any
// memory space): the one place that maps MaterialState onto the registry's fields.
#include "core/particles.hpp"
#include "material/material_model.hpp"

namespace sphfrac {

// MaterialState's scalar members, each the particle field of its name, and whether the
// particle pass writes it back (the flaws are drawn once at set-up; the onset is marked by
// its own stage, softening_onset.hpp). The stress is the symmetric tensor beside them.
#define SPHFRAC_MATERIAL_STATE_SCALARS(FIELD) \
  FIELD(plastic_multiplier, true)             \
  FIELD(damage_root, true)                    \
  FIELD(flaw_eps_min, false)                  \
  FIELD(flaw_eps_max, false)                  \
  FIELD(flaw_count, false)                    \
  FIELD(flaw_active, true)                    \
  FIELD(softening_onset, false)

template <int Dim, class P>
KOKKOS_INLINE_FUNCTION MaterialState load_material_state(const P& p, int i) {
  MaterialState s;
  s.stress = load_sym<Dim>(p.stress, i);
#define SPHFRAC_LOAD_STATE_FIELD(name, stored) s.name = p.name(i);
  SPHFRAC_MATERIAL_STATE_SCALARS(SPHFRAC_LOAD_STATE_FIELD)
#undef SPHFRAC_LOAD_STATE_FIELD
  return s;
}

// What a constitutive update changed: the stress and the members marked stored.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void store_material_state(const P& p, int i, const MaterialState& s) {
  store_sym<Dim>(p.stress, i, s.stress);
#define SPHFRAC_STORE_STATE_FIELD(name, stored) \
  if constexpr (stored) p.name(i) = s.name;
  SPHFRAC_MATERIAL_STATE_SCALARS(SPHFRAC_STORE_STATE_FIELD)
#undef SPHFRAC_STORE_STATE_FIELD
}

// Damage D of particle i (from its stored root variable and flaw counts).
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION double damage_at(const MaterialModel& model, const P& p, int i) {
  return damage_of(model, load_material_state<Dim>(p, i));
}

}  // namespace sphfrac
