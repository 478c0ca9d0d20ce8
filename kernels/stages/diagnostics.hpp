#pragma once
// Whole-specimen reductions for the history file (run on a cadence, not every step).
#include <initializer_list>

#include "core/particles.hpp"
#include "core/vocabulary.hpp"

namespace sphfrac {

struct Diagnostics {
  double top_platen_force = 0.0;     // loading-axis force on platens moving down, N (per m in 2-D)
  double bottom_platen_force = 0.0;  // same for platens moving up
  double kinetic_energy = 0.0;       // J (per m in 2-D), solid particles
  int solids = 0;
  int cracked = 0;        // tensile cracks: D >= the mark
  int plastic = 0;        // kappa^p > 0
  // Strain gauge: sums for the least-squares slope of loading-axis displacement against
  // initial position, over solid particles within the gauge length about the centre.
  double gauge_n = 0.0, gauge_y = 0.0, gauge_yy = 0.0, gauge_u = 0.0, gauge_yu = 0.0;

  // Axial strain over the gauge (compression positive); 0 without gauge particles.
  KOKKOS_INLINE_FUNCTION double gauge_strain() const {
    const double det = gauge_n * gauge_yy - gauge_y * gauge_y;
    return det > 0.0 ? (gauge_y * gauge_u - gauge_n * gauge_yu) / det : 0.0;
  }
};

template <class ExecSpace, int Dim>
struct DiagnosticsReduction : JoinByMerge<DiagnosticsReduction<ExecSpace, Dim>, Diagnostics> {
  using value_type = Diagnostics;
  Particles<typename ExecSpace::memory_space, Dim> p;
  double gauge_half_length;  // m, along the loading axis about 0

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = Diagnostics{}; }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    dst.top_platen_force += src.top_platen_force;
    dst.bottom_platen_force += src.bottom_platen_force;
    dst.kinetic_energy += src.kinetic_energy;
    dst.solids += src.solids;
    dst.cracked += src.cracked;
    dst.plastic += src.plastic;
    dst.gauge_n += src.gauge_n;
    dst.gauge_y += src.gauge_y;
    dst.gauge_yy += src.gauge_yy;
    dst.gauge_u += src.gauge_u;
    dst.gauge_yu += src.gauge_yu;
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    constexpr int normal = loading_axis<Dim>;
    if (p.kind(i) == kind_boundary) {
      // The solid pushes on the platen: loading-axis force m a (platen-internal pairs cancel).
      const double f = p.mass(i) * p.a(i, normal);
      if (p.v_prescribed(i) < 0.0) v.top_platen_force += f;
      else v.bottom_platen_force += f;
      return;
    }
    double speed2 = 0.0;
    for (int d = 0; d < Dim; ++d) speed2 += p.v(i, d) * p.v(i, d);
    v.kinetic_energy += 0.5 * p.mass(i) * speed2;
    v.solids += 1;
    if (p.tensile_crack_time(i) > 0.0) v.cracked += 1;
    if (p.plastic_multiplier(i) > 0.0) v.plastic += 1;
    const double y0 = p.x_initial(i, normal);
    if (y0 > -gauge_half_length && y0 < gauge_half_length) {
      const double u = p.x(i, normal) - y0;
      v.gauge_n += 1.0;
      v.gauge_y += y0;
      v.gauge_yy += y0 * y0;
      v.gauge_u += u;
      v.gauge_yu += y0 * u;
    }
  }
};

// Over the owned rows of every process (ghosts would count their owners twice).
template <class ExecSpace, int Dim, class Domain>
Diagnostics compute_diagnostics(const ExecSpace& exec,
                                const Particles<typename ExecSpace::memory_space, Dim>& p,
                                const Domain& domain, double gauge_half_length_m) {
  Diagnostics d;
  Kokkos::parallel_reduce("sphfrac::diagnostics", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
                          DiagnosticsReduction<ExecSpace, Dim>{{}, p, gauge_half_length_m}, d);
  for (double* sum : {&d.top_platen_force, &d.bottom_platen_force, &d.kinetic_energy, &d.gauge_n, &d.gauge_y,
                      &d.gauge_yy, &d.gauge_u, &d.gauge_yu})
    *sum = domain.global_sum(*sum);
  for (int* count : {&d.solids, &d.cracked, &d.plastic}) *count = domain.global_sum(*count);
  return d;
}

}  // namespace sphfrac
