#pragma once
// The per-particle constitutive update: one plain, trivially copyable model description
// with runtime switches, applied by the SPH particle pass to each particle's state.
#include "core/vocabulary.hpp"
#include "material/coupling.hpp"
#include "material/drucker_prager.hpp"
#include "material/elastic.hpp"
#include "material/grady_kipp.hpp"

namespace sphfrac {

struct MaterialModel {
  ElasticModuli elastic;
  double density0_kg_m3 = 0.0;  // reference density (set-up); the update takes the current one
  Plasticity plasticity = Plasticity::none;
  DruckerPragerParams drucker_prager;
  Damage damage = Damage::none;
  GradyKippParams gk;
  Coupling coupling = Coupling::spectral_split;
  bool degrade_cohesion = false;  // c <- (1 - D) c_0 in the yield strength
};

// One particle's constitutive state; each member is the particle field of its name
// (stages/material_state_io.hpp loads and stores them).
struct MaterialState {
  Sym3 stress;                      // undamaged (effective) stress sigma~
  double plastic_multiplier = 0.0;  // kappa^p (R30)
  double damage_root = 0.0;         // D^{1/r}, r = gk.root_exponent
  double flaw_eps_min = 0.0, flaw_eps_max = 0.0;  // compact flaw triple (R32)
  int flaw_count = 0;                             // n_tot
  double flaw_active = 0.0;                       // non-decreasing n_act (R34; real-valued, see there)
  double softening_onset = 0.0;  // kappa^p where a nonlocal onset began this particle's softening (0: not yet)
};

KOKKOS_INLINE_FUNCTION double damage_of(const MaterialModel& model, const MaterialState& state) {
  if (model.damage == Damage::none) return 0.0;
  return damage_from_root(state.damage_root, state.flaw_active, state.flaw_count,
                          model.gk.root_exponent);
}

// Elastic trial (R21 + R22) -> Drucker-Prager (R23-R30, if enabled) -> Grady-Kipp
// (R33-R36 on the new undamaged stress, if enabled). smoothing_length sets R_s and the
// crack-band softening modulus (R47).
KOKKOS_INLINE_FUNCTION void update_material(const MaterialModel& model, MaterialState& state,
                                            const Sym3& strain_rate, const Spin& spin, double dt,
                                            double density, double smoothing_length) {
  if (model.plasticity == Plasticity::drucker_prager) {
    const double cohesion_scale =
        model.degrade_cohesion ? degraded_cohesion_scale(damage_of(model, state)) : 1.0;
    const DruckerPragerParams own =
        model.drucker_prager.at_smoothing_length(smoothing_length).with_marked_onset(state.softening_onset);
    const PlasticStep step = dp_step(own, model.elastic, state.stress, strain_rate, spin, dt, state.plastic_multiplier,
                                     cohesion_scale);
    state.stress = step.stress;
    state.plastic_multiplier += step.plastic_increment;
  } else {
    state.stress = elastic_trial_stress(model.elastic, state.stress, strain_rate, spin, dt);
  }

  if (model.damage == Damage::grady_kipp) {
    const double strain = local_tensile_strain(state.stress, model.elastic.young_Pa);
    const double n_now = active_flaws(strain, state.flaw_eps_min, state.flaw_eps_max, state.flaw_count,
                                      model.gk.weibull_m);
    if (n_now > state.flaw_active) state.flaw_active = n_now;
    const double crack_speed = model.gk.crack_speed_factor * model.elastic.p_wave_speed(density);
    state.damage_root = grow_damage_root(state.damage_root, state.flaw_active, state.flaw_count,
                                         model.gk.root_exponent, crack_speed,
                                         model.gk.growth_length_factor * smoothing_length, dt);
  }
}

// (R37) stress seen by the momentum equation, with the chosen coupling, from the undamaged
// stress and the damage D = damage_of(model, state) (the particle pass has it already).
KOKKOS_INLINE_FUNCTION Sym3 damaged_stress(const MaterialModel& model, const Sym3& undamaged_stress, double damage) {
  return model.coupling == Coupling::benz_asphaug ? benz_asphaug_damage(undamaged_stress, damage)
                                                  : spectral_split_damage(undamaged_stress, damage);
}
KOKKOS_INLINE_FUNCTION Sym3 damaged_stress(const MaterialModel& model, const MaterialState& state) {
  return damaged_stress(model, state.stress, damage_of(model, state));
}

}  // namespace sphfrac
