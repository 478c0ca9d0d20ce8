#pragma once
// Particle pass: per solid particle, density update, constitutive update of the
// undamaged stress (elasticity, plasticity, damage: R21-R36), damaged stress (R37) and
// Gray artificial stress (R38-R41). Boundary particles keep their stress.
#include "core/particles.hpp"
#include "material/elastic.hpp"
#include "material/material_model.hpp"
#include "stages/material_state_io.hpp"
#include "sph/artificial_terms.hpp"
#include "sph/numerics.hpp"

namespace sphfrac {

template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void store_material_state(const P& p, int i, const MaterialState& s) {
  store_sym<Dim>(p.stress, i, s.stress);
  p.plastic_multiplier(i) = s.plastic_multiplier;
  p.damage_root(i) = s.damage_root;
  p.flaw_active(i) = s.n_active;
}

// dt = 0 leaves the state unchanged and only refreshes the damaged and artificial stress.
template <class ExecSpace, int Dim>
void update_particles(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                      const MaterialModel& model, const SphNumerics& num, double dt) {
  const double art_epsilon = num.art_stress_epsilon;
  Kokkos::parallel_for(
      "sphfrac::particle_pass", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.count),
      KOKKOS_LAMBDA(int i) {
        MaterialState state = load_material_state<Dim>(p, i);
        if (p.kind(i) == kind_solid && dt > 0.0) {
          p.rho(i) += dt * p.drho(i);
          double L[3][3] = {};
          for (int al = 0; al < Dim; ++al)
            for (int be = 0; be < Dim; ++be) L[al][be] = p.grad_v(i, al, be);
          update_material(model, state, strain_rate_from_gradient(L), spin_from_gradient(L), dt,
                          p.rho(i), p.h(i));
          store_material_state<Dim>(p, i, state);
        }
        const Sym3 damaged = damaged_stress(model, state);
        store_sym<Dim>(p.stress_damaged, i, damaged);
        store_sym<Dim>(p.art_stress, i, gray_artificial_stress(damaged, p.rho(i), art_epsilon));
      });
}

}  // namespace sphfrac
