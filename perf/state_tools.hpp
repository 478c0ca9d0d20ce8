#pragma once
// Saving and restoring a particle state (so every repeat of a stage starts from the same
// state), memory accounting, and a check that the material paths meant to be timed ran.
#include <type_traits>

#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"

namespace sphfrac::bench {

// Every row, ghosts (MPI, periodic images) and spare capacity included.
template <class MemorySpace, int Dim>
Particles<MemorySpace, Dim> snapshot_of(const Particles<MemorySpace, Dim>& live) {
  Particles<MemorySpace, Dim> saved(live.capacity());
  saved.n_owned = live.n_owned;
  saved.n_total = live.n_total;
  copy_fields(saved, live);
  return saved;
}

// Views are shared handles: writing through a copy of `live` writes the caller's particles.
template <class MemorySpace, int Dim>
void restore(const Particles<MemorySpace, Dim>& live, const Particles<MemorySpace, Dim>& saved) {
  copy_fields(live, saved);
}

template <class View>
double view_bytes(const View& v) {
  return static_cast<double>(v.span()) * sizeof(typename View::value_type);
}

template <class MemorySpace, int Dim>
double particle_bytes(const Particles<MemorySpace, Dim>& p) {
  double bytes = 0.0;
  p.for_each_field([&](const FieldInfo&, auto& v) { bytes += view_bytes(v); });
  return bytes;
}

// Offsets, indices, reverse entries and per-entry pair values (with the builder's
// headroom) plus the positions kept for the skin test and the cell order.
template <class Builder>
double neighbor_list_bytes(const Builder& builder) {
  const auto& nl = builder.list();
  return view_bytes(nl.offsets) + view_bytes(nl.neighbors) + view_bytes(nl.reverse) + view_bytes(nl.pair_values) +
         view_bytes(builder.positions_at_build()) + view_bytes(builder.cell_order());
}

struct PathCoverage {
  double plastic_fraction = 0.0;       // particles with accumulated plastic strain
  double active_flaw_fraction = 0.0;   // particles with at least part of a flaw active
};

template <class ExecSpace, int Dim>
PathCoverage path_coverage(const Particles<typename ExecSpace::memory_space, Dim>& p) {
  const auto kappa = p.plastic_multiplier;
  const auto active = p.flaw_active;
  int plastic = 0, flawed = 0;
  Kokkos::parallel_reduce(
      "sphfrac::bench::count_plastic", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
      KOKKOS_LAMBDA(int i, int& sum) { sum += kappa(i) > 0.0 ? 1 : 0; }, plastic);
  Kokkos::parallel_reduce(
      "sphfrac::bench::count_active_flaws", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
      KOKKOS_LAMBDA(int i, int& sum) { sum += active(i) > 0.0 ? 1 : 0; }, flawed);
  return {static_cast<double>(plastic) / p.n_owned, static_cast<double>(flawed) / p.n_owned};
}

}  // namespace sphfrac::bench
