#pragma once
// One particle's constitutive state read from the particle Views (any memory space).
#include "core/particles.hpp"
#include "material/material_model.hpp"

namespace sphfrac {

template <int Dim, class P>
KOKKOS_INLINE_FUNCTION MaterialState load_material_state(const P& p, int i) {
  MaterialState s;
  s.stress = load_sym<Dim>(p.stress, i);
  s.plastic_multiplier = p.plastic_multiplier(i);
  s.damage_root = p.damage_root(i);
  s.eps_min = p.flaw_eps_min(i);
  s.eps_max = p.flaw_eps_max(i);
  s.n_flaws = p.flaw_count(i);
  s.n_active = p.flaw_active(i);
  s.softening_onset = p.softening_onset(i);
  return s;
}

// Damage D of particle i (from its stored root variable and flaw counts).
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION double damage_at(const MaterialModel& model, const P& p, int i) {
  return damage_of(model, load_material_state<Dim>(p, i));
}

}  // namespace sphfrac
