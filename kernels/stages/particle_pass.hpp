#pragma once
// Particle pass: per solid particle, density update, constitutive update of the
// undamaged stress (elasticity, plasticity, damage: R21-R36), its crack records, the
// damaged stress (R37) and Gray's artificial stress (R38-R41), written straight into the
// pair-term row (pair_terms) the momentum pass reads. Boundary particles are the platen pass's (boundary.hpp).
#include <cstdint>

#include "core/particles.hpp"
#include "material/elastic.hpp"
#include "material/material_model.hpp"
#include "stages/crack_records.hpp"
#include "stages/material_state_io.hpp"
#include "stages/pair_terms.hpp"
#include "sph/artificial_terms.hpp"
#include "sph/numerics.hpp"

namespace sphfrac {

// The step that ends at time_s, step number `step`. dt = 0 leaves the state and the crack
// records unchanged and only writes the pair-term row.
struct ParticlePassStep {
  double dt_s;
  double time_s;
  std::int64_t step;
};

template <class ExecSpace, int Dim>
void update_particles(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                      const MaterialModel& model, const SphNumerics& num, const CrackMarks& marks,
                      double p_wave_modulus_Pa, ParticlePassStep at) {
  const double art_epsilon = num.art_stress_epsilon;
  Kokkos::parallel_for(
      "sphfrac::particle_pass", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int i) {
        if (p.kind(i) != kind_solid) return;
        MaterialState state = load_material_state<Dim>(p, i);
        const double dt = at.dt_s;
        if (dt > 0.0) {
          p.rho(i) += dt * p.drho(i);
          double L[3][3] = {};
          for (int al = 0; al < Dim; ++al)
            for (int be = 0; be < Dim; ++be) L[al][be] = p.grad_v(i, al, be);
          update_material(model, state, strain_rate_from_gradient(L), spin_from_gradient(L), dt,
                          p.rho(i), p.h(i));
          store_material_state<Dim>(p, i, state);
        }
        // D once for the crack records and the damaged stress: each evaluation costs a power (R36).
        const double damage = damage_of(model, state);
        if (dt > 0.0) stamp_crack_records<Dim>(p, i, state, damage, marks, at.time_s, at.step);
        const Sym3 damaged = damaged_stress(model, state.stress, damage);
        store_pair_terms<Dim>(p, i, damaged, gray_artificial_stress<Dim>(damaged, p.rho(i), art_epsilon),
                              p_wave_modulus_Pa);
      });
}

}  // namespace sphfrac
