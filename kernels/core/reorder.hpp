#pragma once
// Reorders the particle fields flagged `reordered` by a permutation (new i <- old
// order(i)), used once at set-up to put particles in cell order so neighbour loops touch
// nearby memory. Scratch fields come back zero: the step rewrites them before reading.
#include "core/particles.hpp"

namespace sphfrac {

template <class ExecSpace, class View, class Order>
void gather_rows(const View& dst, const View& src, const Order& order) {
  const int n = static_cast<int>(src.extent(0));
  Kokkos::parallel_for(
      "sphfrac::reorder::rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int k = 0; k < row_components(src); ++k) row_component(dst, i, k) = row_component(src, order(i), k);
      });
}

template <class ExecSpace, int Dim>
Particles<typename ExecSpace::memory_space, Dim> reordered(
    const Particles<typename ExecSpace::memory_space, Dim>& p,
    const Kokkos::View<int*, typename ExecSpace::memory_space>& order) {
  Particles<typename ExecSpace::memory_space, Dim> out(p.n_total);
  out.n_owned = p.n_owned;
  out.for_each_field_with(
      p, [&](const FieldInfo&, auto& dst, auto& src) { gather_rows<ExecSpace>(dst, src, order); }, field_reordered);
  return out;
}

}  // namespace sphfrac
