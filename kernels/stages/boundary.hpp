#pragma once
// Rigid loading platens made of boundary particles (physics.md 2.13). Boundary particles
// move with their prescribed velocity (the integrator does not kick them) and carry the
// damaged stress of the nearest solid particle (Bui-style copy), written into their
// momentum row, so the contact transmits load. Run after the particle pass.
// Frictionless contact: the copied shear stress is dropped and the platen particle takes
// the tangential velocity of that solid particle, so the platen exerts no shear.
#include "core/particles.hpp"
#include "core/vocabulary.hpp"
#include "material/material_model.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/material_state_io.hpp"
#include "stages/pair_terms.hpp"

namespace sphfrac {

// Each boundary particle moves along the loading axis at speed_scale * p.v_prescribed
// (speed_scale ramps the loading up from rest).
template <class ExecSpace, int Dim>
void update_platen_particles(const ExecSpace& exec,
                             const Particles<typename ExecSpace::memory_space, Dim>& p,
                             const NeighborList<typename ExecSpace::memory_space>& nl,
                             const MaterialModel& model, double p_wave_modulus_Pa, Contact contact,
                             double speed_scale) {
  constexpr int normal = loading_axis<Dim>;
  const bool frictionless = contact == Contact::frictionless;
  Kokkos::parallel_for(
      "sphfrac::boundary::platens", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int i) {
        if (p.kind(i) != kind_boundary) return;
        int nearest = -1;
        double best = 0.0;
        for (int k = nl.begin(i); k < nl.end(i); ++k) {
          const int b = nl.neighbor(k);
          if (p.kind(b) != kind_solid) continue;
          double r2 = 0.0;
          for (int d = 0; d < Dim; ++d) r2 += (p.x(i, d) - p.x(b, d)) * (p.x(i, d) - p.x(b, d));
          if (nearest < 0 || r2 < best) {
            nearest = b;
            best = r2;
          }
        }
        for (int d = 0; d < Dim; ++d) p.v(i, d) = 0.0;
        p.v(i, normal) = speed_scale * p.v_prescribed(i);
        Sym3 s;  // no solid within reach: a stress-free platen particle
        if (nearest >= 0) {
          s = damaged_stress(model, load_material_state<Dim>(p, nearest));  // (R37), as its particle pass had it
          if (frictionless) {
            // No traction along the platen's face (normal y): sigma_xy = sigma_zy = 0.
            s.xy = s.yz = 0.0;
            for (int d = 0; d < Dim; ++d)
              if (d != normal) p.v(i, d) = p.v(nearest, d);
          }
        }
        store_pair_terms<Dim>(p, i, s, Sym3{}, p_wave_modulus_Pa);
      });
}

}  // namespace sphfrac
