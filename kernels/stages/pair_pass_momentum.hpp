#pragma once
// Pair pass 2: momentum equation (R44) with artificial viscosity (R43) and artificial
// stress (R42). Each pair evaluated once, then gathered in list order per particle.
#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"
#include "sph/artificial_terms.hpp"
#include "sph/numerics.hpp"
#include "stages/pair_kernels.hpp"

namespace sphfrac {

// Each pair's momentum term F_ab = [sigma_a/rho_a^2 + sigma_b/rho_b^2 - Pi_ab I + f^n (R_a + R_b)]
// . grad_a W_ab (R44 without the mass) is antisymmetric, F_ba = -F_ab, bit for bit (every
// factor is symmetric in a and b or changes sign exactly). So it is evaluated once per pair,
// at the entry nl.evaluates() picks (in 2-D from the kernel values pair pass 1 left in that
// row of nl.pair_values, stages/pair_kernels.hpp; pass 1 runs before every pass 2), into
// that row, and a second pass adds
// m_b F_ab over each particle's full list in list order: half the kernel maths of a
// full-list loop, no atomics, and sums that do not depend on the thread count or backend.
template <class ExecSpace, int Dim, class Kernel>
void compute_accelerations(const ExecSpace& exec,
                           const Particles<typename ExecSpace::memory_space, Dim>& p,
                           const NeighborList<typename ExecSpace::memory_space>& nl,
                           const SphNumerics& num, Kernel) {
  constexpr int n_sym = inplane_components<Dim>;
  constexpr int col_c = 2 * n_sym, col_rho = 2 * n_sym + 1;
  const double alpha = num.viscosity_alpha, beta = num.viscosity_beta;
  const double eta2 = num.viscosity_eta2_factor, spacing_over_h = num.spacing_over_h;
  const int n_exp = num.art_stress_exponent;
  const bool art = num.art_stress_epsilon != 0.0, offsets = num.gradient_offsets;
  const auto terms = p.pair_terms;
  const auto values = nl.pair_values;
  const PairScaleSource<Kernel> scale_of(num.uniform_smoothing_length_m);
  // f_ab = W(r)/W(dp_ab) (R42, dp_ab = h_ab dp/h, the pair's spacing): once per launch when h is uniform.
  const double inv_w_dp_uniform =
      scale_of.is_uniform() ? 1.0 / Kernel::pair(scale_of.uniform.h * spacing_over_h, scale_of.uniform.inv_h).w : 0.0;
  Kokkos::parallel_for(
      "sphfrac::pair_pass_momentum::pairs", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int a) {
        double own[pair_term_count<Dim>];
        for (int k = 0; k < pair_term_count<Dim>; ++k) own[k] = terms(a, k);
        for (int k = nl.begin(a); k < nl.end(a); ++k) {
          if (!nl.evaluates(a, k)) continue;
          const int b = nl.neighbor(k);
          double xab[Dim];
          double r2 = 0.0, v_dot_x = 0.0;
          for (int d = 0; d < Dim; ++d) {
            xab[d] = p.x(a, d) - p.x(b, d);
            r2 += xab[d] * xab[d];
            v_dot_x += (p.v(a, d) - p.v(b, d)) * xab[d];
          }
          const PairScale scale = scale_of.is_uniform() ? scale_of.uniform : scale_of(p.h(a), p.h(b));
          const bool skipped = kernel_values_once<Dim> ? values(k, pair_kernel_w) == pair_kernel_skipped
                                                       : r2 >= scale.support2 || r2 == 0.0;
          if (skipped) {
            for (int d = 0; d < Dim; ++d) values(k, d) = 0.0;
            continue;
          }
          const KernelPair kp = kernel_values_once<Dim>
                                    ? KernelPair{values(k, pair_kernel_w), values(k, pair_kernel_grad)}
                                    : Kernel::pair(sqrt_(r2), scale.inv_h);  // (R16)
          const double pi_ab =
              monaghan_viscosity(v_dot_x, r2, scale.h, 0.5 * (own[col_c] + terms(b, col_c)),
                                 0.5 * (own[col_rho] + terms(b, col_rho)), alpha, beta, eta2);
          double fn = 0.0;
          if (art) {
            const double inv_w_dp =
                scale_of.is_uniform() ? inv_w_dp_uniform : 1.0 / Kernel::pair(scale.h * spacing_over_h, scale.inv_h).w;
            fn = artificial_stress_factor(kp.w * inv_w_dp, n_exp);
          }
          // (R44) sigma_a/rho_a^2 + sigma_b/rho_b^2 - Pi_ab I + f^n (R_a + R_b), dotted with
          // grad_a W_ab = x_ab (dW/dr)/r.
          double t[n_sym];
          for (int c = 0; c < n_sym; ++c)
            t[c] = own[c] + terms(b, c) + fn * (own[n_sym + c] + terms(b, n_sym + c));
          for (int al = 0; al < Dim; ++al) {
            double t_dot_x = -pi_ab * xab[al];
            for (int be = 0; be < Dim; ++be) t_dot_x += t[inplane_index<Dim>(al, be)] * xab[be];
            values(k, al) = kp.grad_factor * t_dot_x;
          }
          if (offsets) {  // (RF1) the gradient's offset part (c_a - c_b) W_ab, antisymmetric too
            double dc[Dim];
            for (int d = 0; d < Dim; ++d) dc[d] = p.gradient_offset(a, d) - p.gradient_offset(b, d);
            for (int al = 0; al < Dim; ++al) {
              double t_dot_c = -pi_ab * dc[al];
              for (int be = 0; be < Dim; ++be) t_dot_c += t[inplane_index<Dim>(al, be)] * dc[be];
              values(k, al) += kp.w * t_dot_c;
            }
          }
        }
      });
  Kokkos::parallel_for(
      "sphfrac::pair_pass_momentum::gather", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int a) {
        double acc[Dim] = {};
        for (int k = nl.begin(a); k < nl.end(a); ++k) {
          const double m_b = p.mass(nl.neighbor(k));
          const bool here = nl.evaluates(a, k);
          const int row = here ? k : nl.reverse(k);
          for (int d = 0; d < Dim; ++d) acc[d] += m_b * (here ? values(row, d) : -values(row, d));  // (R44)
        }
        // (RF3) At a refinement interface the difference form sum_b m_b (S_b - S_a) . G_ab,
        // S = sigma^D / rho^2 (the row's first terms): the sum above less 2 S_a . sum_b m_b G_ab,
        // so that a uniform stress pushes no interface particle in any configuration and
        // has no geometric stiffness there (docs/refinement.md).
        if (offsets)
          for (int al = 0; al < Dim; ++al)
            for (int be = 0; be < Dim; ++be)
              acc[al] -= 2.0 * terms(a, inplane_index<Dim>(al, be)) * p.interface_gradient_sum(a, be);
        for (int d = 0; d < Dim; ++d) p.a(a, d) = acc[d];
      });
}

}  // namespace sphfrac
