#pragma once
// Softening-onset stage (R47, nonlocal onset): a solid particle whose kappa^p has reached the
// onset kappa_0 starts softening once the average of kappa^p over the solid particles within
// the radius R around it has reached kappa_0 too, from the kappa^p it has then (stored, so the
// softening that follows is the particle's own, with its crack-band modulus). Homogeneous flow
// starts softening at kappa_0 whatever the spacing; a band narrower than R, whose kappa^p the
// average dilutes by about its width over R, at a slip of about kappa_0 R, whatever its width.
#include "core/particles.hpp"
#include "material/material_model.hpp"
#include "neighbors/neighbor_list.hpp"

namespace sphfrac {

// (R47, nonlocal onset) the bell-shaped weight (1 - r^2/R^2)^2 of Bazant & Jirasek (2002) at
// r^2/R^2 < 1: smooth, and a slab of width w << R through the centre holds 16 w / (5 pi R) of it
// in 2-D.
KOKKOS_INLINE_FUNCTION double onset_averaging_weight(double r2_over_R2) {
  const double t = 1.0 - r2_over_R2;
  return t * t;
}

// Cells the stage searches: binned with cell size R + the neighbour list's skin, so every pair
// within R stays in the 3^Dim stencil until the next rebuild.
template <class ExecSpace, int Dim>
void mark_softening_onsets(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                           const typename NeighborBuilder<ExecSpace, Dim>::Bins& bins,
                           const DruckerPragerParams& dp) {
  const double radius = dp.onset_averaging_radius_m, onset = dp.softening_onset;
  const double inv_radius2 = 1.0 / (radius * radius);
  Kokkos::parallel_for(
      "sphfrac::softening_onset", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned), KOKKOS_LAMBDA(int i) {
        if (p.kind(i) != kind_solid || p.softening_onset(i) > 0.0 || !(p.plastic_multiplier(i) >= onset)) return;
        double weight = p.volume(i), weighted = p.volume(i) * p.plastic_multiplier(i);
        NeighborBuilder<ExecSpace, Dim>::for_each_candidate(
            bins.grid, i, p, bins.start, bins.sorted, bins.cuts, bins.cut_frame, 0.0, radius, [&](int j) {
              if (p.kind(j) != kind_solid) return;
              double r2 = 0.0;
              for (int d = 0; d < Dim; ++d) {
                const double dx = p.x(i, d) - p.x(j, d);
                r2 += dx * dx;
              }
              const double w = onset_averaging_weight(r2 * inv_radius2) * p.volume(j);
              weight += w;
              weighted += w * p.plastic_multiplier(j);
            });
        if (weighted >= onset * weight) p.softening_onset(i) = p.plastic_multiplier(i);
      });
}

}  // namespace sphfrac
