#pragma once
// The history's reductions: the sums, minima and maxima of per-particle quantities over a
// selection of particles that an experiment declares (driver/experiments), taken on the
// history cadence, not every step. The sums are fixed-point (core/fixed_point_sum.hpp), so
// the history does not depend on the thread count, the backend, the row order or the rank
// count; minima and maxima are exact anyway.
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/fixed_point_sum.hpp"
#include "core/particles.hpp"
#include "core/vocabulary.hpp"

namespace sphfrac {

// A per-particle quantity, along a coordinate axis where it has one.
enum class Quantity : std::uint8_t {
  one,               // 1: a sum of it counts the selected particles
  force,             // m a: on a rigid particle, the force the solid exerts on it, N (per m in 2-D)
  position,          // x, m
  initial_position,  // X, m
  displacement,      // x - X, m
  kinetic_energy,    // m |v|^2 / 2, J (per m in 2-D)
  tensile_crack,     // 1 once the particle holds a tensile crack (D >= the mark), else 0
  plastic,           // 1 once its plastic multiplier is positive, else 0
};
struct Factor {
  Quantity quantity = Quantity::one;
  int axis = 0;
};

// Which particles a measurement covers: the solids, or the rigid (boundary) particles by
// the sign of their prescribed velocity along the loading axis.
enum class Selection : std::uint8_t { solids, rigid_moving_down, rigid_moving_up, rigid_at_rest };
enum class Reduction : std::uint8_t { sum, min, max };

// One measurement: the product of its factors over the selected particles whose initial
// position lies strictly inside the box (unbounded by default), reduced.
struct Measurement {
  static constexpr int max_factors = 3;
  Selection selection = Selection::solids;
  Reduction reduction = Reduction::sum;
  Factor factors[max_factors] = {};
  int factor_count = 1;
  double box_low[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()};
  double box_high[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
};

// The sum of one factor over the selected particles, anywhere (the common measurement).
inline Measurement sum_of(Factor f, Selection who = Selection::solids) {
  Measurement m;
  m.selection = who;
  m.factors[0] = f;
  return m;
}

// The measurements of a run, a fixed number at most so a kernel captures them by value.
inline constexpr int max_measurements = 24;
struct MeasurementList {
  Measurement entries[max_measurements] = {};
  int count = 0;

  // Adds a measurement; its index in the results.
  int add(const Measurement& m) {
    if (count == max_measurements) throw std::logic_error("an experiment declares more than 24 measurements");
    if (m.factor_count < 1 || m.factor_count > Measurement::max_factors)
      throw std::logic_error("a measurement has 1 to 3 factors");
    entries[count] = m;
    return count++;
  }
};
struct MeasuredValues {
  double value[max_measurements] = {};
};

template <class MemorySpace, int Dim>
KOKKOS_INLINE_FUNCTION double quantity_of(const Particles<MemorySpace, Dim>& p, int i, const Factor& f) {
  switch (f.quantity) {
    case Quantity::one: return 1.0;
    case Quantity::force: return p.mass(i) * p.a(i, f.axis);
    case Quantity::position: return p.x(i, f.axis);
    case Quantity::initial_position: return p.x_initial(i, f.axis);
    case Quantity::displacement: return p.x(i, f.axis) - p.x_initial(i, f.axis);
    case Quantity::kinetic_energy: {
      double speed2 = 0.0;
      for (int d = 0; d < Dim; ++d) speed2 += p.v(i, d) * p.v(i, d);
      return 0.5 * p.mass(i) * speed2;
    }
    case Quantity::tensile_crack: return p.tensile_crack_time(i) > 0.0 ? 1.0 : 0.0;
    case Quantity::plastic: return p.plastic_multiplier(i) > 0.0 ? 1.0 : 0.0;
  }
  return 0.0;
}

template <class MemorySpace, int Dim>
KOKKOS_INLINE_FUNCTION bool selects(const Particles<MemorySpace, Dim>& p, int i, const Measurement& m) {
  bool chosen = false;
  if (p.kind(i) == kind_boundary) {
    const double v = p.v_prescribed(i);
    chosen = m.selection == Selection::rigid_moving_down ? v < 0.0
             : m.selection == Selection::rigid_moving_up ? v > 0.0
                                                         : m.selection == Selection::rigid_at_rest && v == 0.0;
  } else {
    chosen = m.selection == Selection::solids;
  }
  for (int d = 0; d < Dim && chosen; ++d) chosen = p.x_initial(i, d) > m.box_low[d] && p.x_initial(i, d) < m.box_high[d];
  return chosen;
}

// The particle's term of m (the product of the factors, left to right); false if m does not
// select the particle.
template <class MemorySpace, int Dim>
KOKKOS_INLINE_FUNCTION bool term_of(const Particles<MemorySpace, Dim>& p, int i, const Measurement& m, double& term) {
  if (!selects(p, i, m)) return false;
  term = quantity_of(p, i, m.factors[0]);
  for (int f = 1; f < m.factor_count; ++f) term *= quantity_of(p, i, m.factors[f]);
  return true;
}

// The larger of two magnitudes (or values); a NaN wins, so that a NaN term makes its sum,
// minimum or maximum NaN.
KOKKOS_INLINE_FUNCTION double max_magnitude(double a, double b) { return a != a ? a : (b != b ? b : max_(a, b)); }

// First pass: per sum the largest |term| (max is exact, so order-independent); per minimum
// or maximum the extreme itself (a minimum kept negated, so that both merge by max).
struct MeasurementExtremes {
  double value[max_measurements];
};
template <class ExecSpace, int Dim>
struct MeasurementExtremesReduction : JoinByMerge<MeasurementExtremesReduction<ExecSpace, Dim>, MeasurementExtremes> {
  using value_type = MeasurementExtremes;
  Particles<typename ExecSpace::memory_space, Dim> p;
  MeasurementList list;
  double lowest = -std::numeric_limits<double>::infinity();  // a maximum over no term

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const {
    for (int s = 0; s < max_measurements; ++s) v.value[s] = list.entries[s].reduction == Reduction::sum ? 0.0 : lowest;
  }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    for (int s = 0; s < max_measurements; ++s) dst.value[s] = max_magnitude(dst.value[s], src.value[s]);
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    for (int s = 0; s < list.count; ++s) {
      const Measurement& m = list.entries[s];
      double term = 0.0;
      if (!term_of(p, i, m, term)) continue;
      const double kept = m.reduction == Reduction::sum ? fabs_(term) : (m.reduction == Reduction::max ? term : -term);
      v.value[s] = max_magnitude(v.value[s], kept);
    }
  }
};

// Second pass: every term of a sum in fixed point with its sum's scale, added as integers.
struct MeasurementFixedSums {
  std::int64_t total[max_measurements];
};
template <class ExecSpace, int Dim>
struct MeasurementFixedSumsReduction
    : JoinByMerge<MeasurementFixedSumsReduction<ExecSpace, Dim>, MeasurementFixedSums> {
  using value_type = MeasurementFixedSums;
  Particles<typename ExecSpace::memory_space, Dim> p;
  MeasurementList list;
  MeasurementExtremes scales;  // of the sums

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = value_type{}; }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    for (int s = 0; s < max_measurements; ++s) dst.total[s] += src.total[s];
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    for (int s = 0; s < list.count; ++s) {
      double term = 0.0;
      if (list.entries[s].reduction == Reduction::sum && term_of(p, i, list.entries[s], term))
        v.total[s] += to_fixed_point(term, scales.value[s]);
    }
  }
};

// Over the owned rows of every process (ghosts would count their owners twice): two
// reductions and the domain's global maxima and sums between them. A minimum or maximum
// over no particle is +inf or -inf.
template <class ExecSpace, int Dim, class Domain>
MeasuredValues measure(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                       const Domain& domain, const MeasurementList& list) {
  const Kokkos::RangePolicy<ExecSpace> owned(exec, 0, p.n_owned);
  MeasurementExtremes extremes{};
  Kokkos::parallel_reduce("sphfrac::measurements::extremes", owned,
                          MeasurementExtremesReduction<ExecSpace, Dim>{{}, p, list}, extremes);
  const long long terms = domain.global_sum(static_cast<long long>(p.n_owned));
  MeasurementExtremes scales{};
  for (int s = 0; s < list.count; ++s) {
    extremes.value[s] = domain.global_max(extremes.value[s]);
    if (list.entries[s].reduction == Reduction::sum) scales.value[s] = fixed_point_scale(extremes.value[s], terms);
  }
  MeasurementFixedSums fixed{};
  Kokkos::parallel_reduce("sphfrac::measurements::fixed_point_sums", owned,
                          MeasurementFixedSumsReduction<ExecSpace, Dim>{{}, p, list, scales}, fixed);
  MeasuredValues out;
  for (int s = 0; s < list.count; ++s) {
    switch (list.entries[s].reduction) {
      case Reduction::sum:
        out.value[s] = fixed_point_total(domain.global_sum(fixed.total[s]), scales.value[s], extremes.value[s]);
        break;
      case Reduction::max: out.value[s] = extremes.value[s]; break;
      case Reduction::min: out.value[s] = -extremes.value[s]; break;
    }
  }
  return out;
}

}  // namespace sphfrac
