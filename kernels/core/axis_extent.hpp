#pragma once
// The smallest and largest coordinate along one axis of rows [0, n) of a position View
// (a reduction; n = 0 gives min > max).
#include <Kokkos_Core.hpp>

namespace sphfrac {

struct AxisExtent {
  double lo, hi;
};

template <class ExecSpace, class Positions>
AxisExtent axis_extent(const char* label, const ExecSpace& exec, const Positions& x, int axis, int n) {
  Kokkos::MinMaxScalar<double> extent;
  Kokkos::parallel_reduce(
      label, Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
      KOKKOS_LAMBDA(int i, Kokkos::MinMaxScalar<double>& m) {
        m.min_val = x(i, axis) < m.min_val ? x(i, axis) : m.min_val;
        m.max_val = x(i, axis) > m.max_val ? x(i, axis) : m.max_val;
      },
      Kokkos::MinMax<double>(extent));
  return {extent.min_val, extent.max_val};
}

}  // namespace sphfrac
