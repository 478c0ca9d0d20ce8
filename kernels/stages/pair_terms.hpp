#pragma once
// The row of per-particle factors the momentum pass reads for every neighbour
// (Particles::pair_terms), written where the stresses become final.
#include "core/compat.hpp"
#include "core/particles.hpp"

namespace sphfrac {

// Packs what the momentum pass reads of particle i for every neighbour into its row (see
// pair_terms): sigma^D / rho^2, Gray's R, c_l = sqrt(M / rho) and rho. The particle pass
// (solids) and the platen pass (boundary particles) call it once their stresses are final.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void store_pair_terms(const P& p, int i, const Sym3& damaged_stress,
                                             const Sym3& artificial_stress, double p_wave_modulus_Pa) {
  constexpr int n_sym = inplane_components<Dim>;
  const double rho = p.rho(i);
  const double inv_rho2 = 1.0 / (rho * rho);
  for (int k = 0; k < n_sym; ++k) {
    p.pair_terms(i, k) = stored_component<Dim>(damaged_stress, k) * inv_rho2;
    p.pair_terms(i, n_sym + k) = stored_component<Dim>(artificial_stress, k);
  }
  p.pair_terms(i, 2 * n_sym) = sqrt_(p_wave_modulus_Pa / rho);
  p.pair_terms(i, 2 * n_sym + 1) = rho;
}

}  // namespace sphfrac
