#pragma once
// Pair pass 1: density rate (R20) and velocity gradient (R17), full neighbour list, one
// thread per particle (no atomics: sums are in neighbour order, hence deterministic).
#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"
#include "sph/numerics.hpp"
#include "stages/pair_kernels.hpp"

namespace sphfrac {

// Inverse of a small matrix; returns false if it is (nearly) singular, e.g. for a
// particle that has lost most of its neighbours to cracks.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool invert_small(const double m[Dim][Dim], double inv[Dim][Dim]) {
  if constexpr (Dim == 1) {
    if (fabs_(m[0][0]) < 1e-3) return false;
    inv[0][0] = 1.0 / m[0][0];
    return true;
  } else if constexpr (Dim == 2) {
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if (fabs_(det) < 1e-3) return false;  // B ~ identity in the bulk
    inv[0][0] = m[1][1] / det;
    inv[0][1] = -m[0][1] / det;
    inv[1][0] = -m[1][0] / det;
    inv[1][1] = m[0][0] / det;
    return true;
  } else {
    const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (fabs_(det) < 1e-3) return false;
    inv[0][0] = c00 / det;
    inv[1][0] = c01 / det;
    inv[2][0] = c02 / det;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return true;
  }
}

template <class ExecSpace, int Dim, class Kernel>
void compute_rates(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
                   const NeighborList<typename ExecSpace::memory_space>& nl,
                   const SphNumerics& num, Kernel) {
  const bool correct = num.gradient_correction, offsets = num.gradient_offsets;
  // In 2-D the kernel values of this step's positions, which pair pass 2 reads too.
  evaluate_pair_kernels<ExecSpace, Dim>(exec, p, nl, num, Kernel{});
  const auto values = nl.pair_values;
  const PairScaleSource<Kernel> scale_of(num.uniform_smoothing_length_m);
  // V_b = m_b / rho_b once per row instead of once per list entry: the pair loop below is
  // bound by its divisions and square roots (perf/README.md), and the value is the same.
  Kokkos::parallel_for(
      "sphfrac::pair_pass_rates::volumes", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_total),
      KOKKOS_LAMBDA(int i) { p.volume(i) = p.mass(i) / p.rho(i); });
  Kokkos::parallel_for(
      "sphfrac::pair_pass_rates", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int a) {
        double G[Dim][Dim] = {};  // sum V_b (v_b - v_a) (x) grad_a W_ab
        double B[Dim][Dim] = {};  // sum V_b (x_b - x_a) (x) grad_a W_ab (correction only)
        bool mixed = false;       // a neighbour of another smoothing length (refinement interface)
        double gradient_sum[Dim] = {};  // sum m_b G_ab (RF3, offsets only)
        for (int k = nl.begin(a); k < nl.end(a); ++k) {
          const int b = nl.neighbor(k);
          double xab[Dim];
          double r2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            xab[d] = p.x(a, d) - p.x(b, d);
            r2 += xab[d] * xab[d];
          }
          KernelPair kp;
          // A plain if (the condition is a constant): CUDA's extended lambdas cannot first
          // capture a variable inside if constexpr.
          if (kernel_values_once<Dim>) {
            const int row = pair_kernel_row(nl, a, k);
            if (values(row, pair_kernel_w) == pair_kernel_skipped) continue;
            kp = KernelPair{values(row, pair_kernel_w), values(row, pair_kernel_grad)};
          } else {
            const PairScale scale = scale_of.is_uniform() ? scale_of.uniform : scale_of(p.h(a), p.h(b));
            if (r2 >= scale.support2 || r2 == 0.0) continue;
            kp = Kernel::pair(sqrt_(r2), scale.inv_h);  // (R16)
          }
          const double volume_b = p.volume(b);
          double grad[Dim];
          for (int d = 0; d < Dim; ++d) grad[d] = xab[d] * kp.grad_factor;
          if (offsets)  // (RF1)
            for (int d = 0; d < Dim; ++d) grad[d] += kp.w * (p.gradient_offset(a, d) - p.gradient_offset(b, d));
          for (int al = 0; al < Dim; ++al) {
            const double dv = volume_b * (p.v(b, al) - p.v(a, al));
            for (int be = 0; be < Dim; ++be) G[al][be] += dv * grad[be];
          }
          if (offsets) {
            mixed = mixed || p.h(b) != p.h(a);
            for (int d = 0; d < Dim; ++d) gradient_sum[d] += p.mass(b) * grad[d];
          }
          if (correct || offsets)
            for (int al = 0; al < Dim; ++al)
              for (int be = 0; be < Dim; ++be) B[al][be] -= volume_b * xab[al] * grad[be];
        }
        // (RF2) At a refinement interface the offsets make the sums vanish but not
        // sum V_b x_ba (x) G_ab = I: there the velocity gradient is corrected (docs/refinement.md).
        double Binv[Dim][Dim];
        const bool use_correction = (correct || (offsets && mixed)) && invert_small<Dim>(B, Binv);
        double trace = 0.0;
        for (int al = 0; al < Dim; ++al)
          for (int be = 0; be < Dim; ++be) {
            // (R17) L = G, or its corrected form G B^-1.
            double value = G[al][be];
            if (use_correction) {
              value = 0.0;
              for (int g = 0; g < Dim; ++g) value += G[al][g] * Binv[g][be];
            }
            p.grad_v(a, al, be) = value;
            if (al == be) trace += value;
          }
        // (R20) continuity: D rho / Dt = rho_a sum V_b (v_a - v_b) . grad W = -rho tr L
        // (tr G without the correction; with it, the corrected trace keeps density and
        // strain rate consistent).
        p.drho(a) = -p.rho(a) * trace;
        if (offsets)
          for (int d = 0; d < Dim; ++d) p.interface_gradient_sum(a, d) = mixed ? gradient_sum[d] : 0.0;
      });
}

}  // namespace sphfrac
