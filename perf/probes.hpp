#pragma once
// The hardware probes measured in the same run as the stages (design.md 4): the STREAM
// triad (memory bandwidth) and the gather-only neighbour loop, which walks the real
// neighbour list and reads every neighbour's position once but does no kernel maths, so it
// is the practical limit of any pair loop over that list.
#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"

namespace sphfrac::bench {

template <class MemorySpace>
struct TriadArrays {
  Kokkos::View<double*, MemorySpace> a, b, c;
};

template <class MemorySpace>
TriadArrays<MemorySpace> make_triad_arrays(int elements) {
  TriadArrays<MemorySpace> t{Kokkos::View<double*, MemorySpace>("bench::triad_a", elements),
                             Kokkos::View<double*, MemorySpace>("bench::triad_b", elements),
                             Kokkos::View<double*, MemorySpace>("bench::triad_c", elements)};
  Kokkos::deep_copy(t.b, 1.0);
  Kokkos::deep_copy(t.c, 2.0);
  return t;
}

// a[i] = b[i] + s c[i]
template <class ExecSpace>
void stream_triad(const ExecSpace& exec, const TriadArrays<typename ExecSpace::memory_space>& t,
                  double scalar) {
  const auto a = t.a;
  const auto b = t.b;
  const auto c = t.c;
  Kokkos::parallel_for(
      "sphfrac::bench::stream_triad",
      Kokkos::RangePolicy<ExecSpace>(exec, 0, static_cast<int>(a.extent(0))),
      KOKKOS_LAMBDA(int i) { a(i) = b(i) + scalar * c(i); });
}

// Sum of the neighbours' coordinates per particle, stored so the loop cannot be dropped.
template <class ExecSpace, int Dim>
void gather_neighbor_positions(const ExecSpace& exec,
                               const Particles<typename ExecSpace::memory_space, Dim>& p,
                               const NeighborList<typename ExecSpace::memory_space>& nl,
                               const Kokkos::View<double*, typename ExecSpace::memory_space>& sink) {
  const auto x = p.x;
  Kokkos::parallel_for(
      "sphfrac::bench::gather_only", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int a) {
        double sum = 0.0;
        for (int k = nl.begin(a); k < nl.end(a); ++k) {
          const int b = nl.neighbor(k);
          for (int d = 0; d < Dim; ++d) sum += x(b, d);
        }
        sink(a) = sum;
      });
}

}  // namespace sphfrac::bench
