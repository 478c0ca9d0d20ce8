#pragma once
// Pair kernel values (R16): W_ab and (dW/dr)/r of every listed pair at the current
// positions, evaluated once per pair, at the entry nl.evaluates() picks, into columns 0 and
// 1 of nl.pair_values. Pair pass 1 reads them at both entries of a pair and pair pass 2 at
// the evaluating one, which then overwrites that row with its F_ab: one square root and one
// kernel per pair and step instead of three, the same values bit for bit (r_ab^2 is the
// same sum of squares in both orientations). Only where it pays (kernel_values_once).
#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"
#include "sph/numerics.hpp"

namespace sphfrac {

// Columns of nl.pair_values while they hold kernel values (enumerators: device code may
// bind View indices by reference), and the W that marks a pair the passes skip (outside
// the support, or coincident particles): no kernel value is negative.
enum PairKernelColumn : int { pair_kernel_w = 0, pair_kernel_grad = 1 };
inline constexpr double pair_kernel_skipped = -1.0;

// Whether the pair passes read the kernel values of this pass or evaluate the kernel
// themselves. Measured (perf/README.md): once per pair makes the 2-D block step 7-12 %
// faster (about 20 neighbours, a pair's two entries near in memory) and the 3-D one 18 %
// slower (about 70 neighbours: the buffer's traffic and the distant reverse entries cost
// more than the square roots saved).
template <int Dim>
inline constexpr bool kernel_values_once = Dim < 3;

// The row of nl.pair_values that holds the kernel values of entry k of particle a.
template <class List>
KOKKOS_INLINE_FUNCTION int pair_kernel_row(const List& nl, int a, int k) {
  return nl.evaluates(a, k) ? k : nl.reverse(k);
}

// Fills the kernel values the pair passes read (nothing where they evaluate their own).
template <class ExecSpace, int Dim, class Kernel>
void evaluate_pair_kernels(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                           const NeighborList<typename ExecSpace::memory_space>& nl, const SphNumerics& num,
                           Kernel) {
  if constexpr (kernel_values_once<Dim>) {
    const PairScaleSource<Kernel> scale_of(num.uniform_smoothing_length_m);
    const auto values = nl.pair_values;
    Kokkos::parallel_for(
        "sphfrac::pair_kernels", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned), KOKKOS_LAMBDA(int a) {
          for (int k = nl.begin(a); k < nl.end(a); ++k) {
            if (!nl.evaluates(a, k)) continue;
            const int b = nl.neighbor(k);
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
              const double dx = p.x(a, d) - p.x(b, d);
              r2 += dx * dx;
            }
            const PairScale scale = scale_of.is_uniform() ? scale_of.uniform : scale_of(p.h(a), p.h(b));
            // (R16); a NaN distance is evaluated, as the pair passes did, so the fault shows.
            KernelPair kp{pair_kernel_skipped, 0.0};
            if (!(r2 >= scale.support2 || r2 == 0.0)) kp = Kernel::pair(sqrt_(r2), scale.inv_h);
            values(k, pair_kernel_w) = kp.w;
            values(k, pair_kernel_grad) = kp.grad_factor;
          }
        });
  }
}

}  // namespace sphfrac
