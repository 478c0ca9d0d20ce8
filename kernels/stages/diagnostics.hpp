#pragma once
// Whole-specimen reductions for the history file (run on a cadence, not every step). The
// sums are fixed-point (core/fixed_point_sum.hpp), so the history does not depend on the
// thread count, the backend, the row order or the rank count.
#include <cstdint>

#include "core/fixed_point_sum.hpp"
#include "core/particles.hpp"
#include "core/vocabulary.hpp"

namespace sphfrac {

struct Diagnostics {
  double top_platen_force = 0.0;     // loading-axis force on platens moving down, N (per m in 2-D)
  double bottom_platen_force = 0.0;  // same for platens moving up
  // Second moments of those forces about the loading axis, sum F x^2 (N m^2, per m in 2-D).
  double top_platen_force_x2 = 0.0, bottom_platen_force_x2 = 0.0;
  double kinetic_energy = 0.0;       // J (per m in 2-D), solid particles
  int solids = 0;
  int cracked = 0;        // tensile cracks: D >= the mark
  int plastic = 0;        // kappa^p > 0
  // Strain gauge: sums for the least-squares slope of loading-axis displacement against
  // initial position, over solid particles within the gauge length about the centre.
  double gauge_n = 0.0, gauge_y = 0.0, gauge_yy = 0.0, gauge_u = 0.0, gauge_yu = 0.0;

  // Half-width of the platens' contact: an elliptical (Hertz) pressure of half-width a has
  // sum F x^2 / sum F = a^2 / 4, so a = 2 (that RMS), the mean over both platens; 0 while a
  // platen's net force is not compressive.
  KOKKOS_INLINE_FUNCTION double contact_half_width() const {
    const double top = top_platen_force > 0.0 ? top_platen_force_x2 / top_platen_force : 0.0;
    const double bottom = bottom_platen_force < 0.0 ? bottom_platen_force_x2 / bottom_platen_force : 0.0;
    return sqrt_(max_(top, 0.0)) + sqrt_(max_(bottom, 0.0));
  }

  // Axial strain over the gauge (compression positive); 0 without gauge particles.
  KOKKOS_INLINE_FUNCTION double gauge_strain() const {
    const double det = gauge_n * gauge_yy - gauge_y * gauge_y;
    return det > 0.0 ? (gauge_y * gauge_u - gauge_n * gauge_yu) / det : 0.0;
  }
};

// The summed diagnostics, in the order of a particle's terms below.
inline constexpr int diagnostics_sums = 10;
using DiagnosticsSum = double Diagnostics::*;  // an alias: nvcc's front end parenthesises the raw declarator
inline constexpr DiagnosticsSum diagnostics_sum_fields[diagnostics_sums] = {
    &Diagnostics::top_platen_force, &Diagnostics::bottom_platen_force, &Diagnostics::kinetic_energy,
    &Diagnostics::gauge_n,          &Diagnostics::gauge_y,             &Diagnostics::gauge_yy,
    &Diagnostics::gauge_u,          &Diagnostics::gauge_yu,            &Diagnostics::top_platen_force_x2,
    &Diagnostics::bottom_platen_force_x2};

// One particle's terms of the sums and its counts.
struct DiagnosticsTerms {
  double sum[diagnostics_sums] = {};
  int solid = 0, cracked = 0, plastic = 0;
};

template <class MemorySpace, int Dim>
KOKKOS_INLINE_FUNCTION DiagnosticsTerms diagnostics_terms(const Particles<MemorySpace, Dim>& p, int i,
                                                          double gauge_half_length) {
  constexpr int normal = loading_axis<Dim>;
  DiagnosticsTerms t;
  if (p.kind(i) == kind_boundary) {
    // The solid pushes on the platen: loading-axis force m a (platen-internal pairs cancel).
    const bool top = p.v_prescribed(i) < 0.0;
    const double force = p.mass(i) * p.a(i, normal);
    t.sum[top ? 0 : 1] = force;
    if constexpr (Dim >= 2) t.sum[top ? 8 : 9] = force * p.x(i, 0) * p.x(i, 0);
    return t;
  }
  double speed2 = 0.0;
  for (int d = 0; d < Dim; ++d) speed2 += p.v(i, d) * p.v(i, d);
  t.sum[2] = 0.5 * p.mass(i) * speed2;
  t.solid = 1;
  t.cracked = p.tensile_crack_time(i) > 0.0 ? 1 : 0;
  t.plastic = p.plastic_multiplier(i) > 0.0 ? 1 : 0;
  const double y0 = p.x_initial(i, normal);
  if (y0 > -gauge_half_length && y0 < gauge_half_length) {
    const double u = p.x(i, normal) - y0;
    t.sum[3] = 1.0;
    t.sum[4] = y0;
    t.sum[5] = y0 * y0;
    t.sum[6] = u;
    t.sum[7] = y0 * u;
  }
  return t;
}

// The larger of two magnitudes; a NaN wins, so that a NaN term makes its sum NaN.
KOKKOS_INLINE_FUNCTION double max_magnitude(double a, double b) { return a != a ? a : (b != b ? b : max_(a, b)); }

// First pass: the largest |term| of each sum (max is exact, so order-independent) and the counts.
struct DiagnosticsMagnitudes {
  double max_abs[diagnostics_sums];
  int solids, cracked, plastic;
};
template <class ExecSpace, int Dim>
struct DiagnosticsMagnitudesReduction : JoinByMerge<DiagnosticsMagnitudesReduction<ExecSpace, Dim>, DiagnosticsMagnitudes> {
  using value_type = DiagnosticsMagnitudes;
  Particles<typename ExecSpace::memory_space, Dim> p;
  double gauge_half_length;

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = value_type{}; }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    for (int s = 0; s < diagnostics_sums; ++s) dst.max_abs[s] = max_magnitude(dst.max_abs[s], src.max_abs[s]);
    dst.solids += src.solids;
    dst.cracked += src.cracked;
    dst.plastic += src.plastic;
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    const DiagnosticsTerms t = diagnostics_terms(p, i, gauge_half_length);
    for (int s = 0; s < diagnostics_sums; ++s) v.max_abs[s] = max_magnitude(v.max_abs[s], fabs_(t.sum[s]));
    v.solids += t.solid;
    v.cracked += t.cracked;
    v.plastic += t.plastic;
  }
};

// Second pass: every term in fixed point with its sum's scale, added as integers.
struct DiagnosticsFixedSums {
  std::int64_t total[diagnostics_sums];
};
template <class ExecSpace, int Dim>
struct DiagnosticsFixedSumsReduction : JoinByMerge<DiagnosticsFixedSumsReduction<ExecSpace, Dim>, DiagnosticsFixedSums> {
  using value_type = DiagnosticsFixedSums;
  Particles<typename ExecSpace::memory_space, Dim> p;
  double gauge_half_length;
  DiagnosticsMagnitudes scales;  // max_abs holds the scale of each sum

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = value_type{}; }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    for (int s = 0; s < diagnostics_sums; ++s) dst.total[s] += src.total[s];
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    const DiagnosticsTerms t = diagnostics_terms(p, i, gauge_half_length);
    for (int s = 0; s < diagnostics_sums; ++s) v.total[s] += to_fixed_point(t.sum[s], scales.max_abs[s]);
  }
};

// Over the owned rows of every process (ghosts would count their owners twice): two
// reductions and the domain's global max and sums between them.
template <class ExecSpace, int Dim, class Domain>
Diagnostics compute_diagnostics(const ExecSpace& exec,
                                const Particles<typename ExecSpace::memory_space, Dim>& p,
                                const Domain& domain, double gauge_half_length_m) {
  const Kokkos::RangePolicy<ExecSpace> owned(exec, 0, p.n_owned);
  DiagnosticsMagnitudes m{};
  Kokkos::parallel_reduce("sphfrac::diagnostics::magnitudes", owned,
                          DiagnosticsMagnitudesReduction<ExecSpace, Dim>{{}, p, gauge_half_length_m}, m);
  const long long terms = domain.global_sum(static_cast<long long>(p.n_owned));
  DiagnosticsMagnitudes scales = m;
  for (int s = 0; s < diagnostics_sums; ++s) {
    m.max_abs[s] = domain.global_max(m.max_abs[s]);
    scales.max_abs[s] = fixed_point_scale(m.max_abs[s], terms);
  }
  DiagnosticsFixedSums fixed{};
  Kokkos::parallel_reduce("sphfrac::diagnostics::fixed_point_sums", owned,
                          DiagnosticsFixedSumsReduction<ExecSpace, Dim>{{}, p, gauge_half_length_m, scales}, fixed);
  Diagnostics d;
  for (int s = 0; s < diagnostics_sums; ++s)
    d.*diagnostics_sum_fields[s] =
        fixed_point_total(domain.global_sum(fixed.total[s]), scales.max_abs[s], m.max_abs[s]);
  d.solids = domain.global_sum(m.solids);
  d.cracked = domain.global_sum(m.cracked);
  d.plastic = domain.global_sum(m.plastic);
  return d;
}

}  // namespace sphfrac
