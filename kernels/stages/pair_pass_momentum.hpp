#pragma once
// Pair pass 2: momentum equation (R44) with artificial viscosity (R43) and artificial
// stress (R42). Full list, one thread per particle, deterministic neighbour order.
#include "core/particles.hpp"
#include "neighbors/neighbor_list.hpp"
#include "sph/artificial_terms.hpp"
#include "sph/numerics.hpp"

namespace sphfrac {

// p_wave_modulus_Pa: K + 4G/3, so c_l = sqrt(M / rho) per particle (R43 uses c_l).
template <class ExecSpace, int Dim, class Kernel>
void compute_accelerations(const ExecSpace& exec,
                           const Particles<typename ExecSpace::memory_space, Dim>& p,
                           const NeighborList<typename ExecSpace::memory_space>& nl,
                           const SphNumerics& num, double p_wave_modulus_Pa, Kernel) {
  const double alpha = num.viscosity_alpha, beta = num.viscosity_beta;
  const double eta2 = num.viscosity_eta2_factor, dp = num.reference_spacing_m;
  const int n_exp = num.art_stress_exponent;
  const bool art = num.art_stress_epsilon != 0.0;
  Kokkos::parallel_for(
      "sphfrac::pair_pass_momentum", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.count),
      KOKKOS_LAMBDA(int a) {
        const double rho_a = p.rho(a);
        const double c_a = sqrt_(p_wave_modulus_Pa / rho_a);
        double sa[Dim][Dim], ra[Dim][Dim];
        for (int al = 0; al < Dim; ++al)
          for (int be = 0; be < Dim; ++be) {
            sa[al][be] = sym_component<Dim>(p.stress_damaged, a, al, be) / (rho_a * rho_a);
            ra[al][be] = sym_component<Dim>(p.art_stress, a, al, be);
          }
        double acc[Dim] = {};
        for (int k = nl.begin(a); k < nl.end(a); ++k) {
          const int b = nl.neighbor(k);
          double xab[Dim], vab[Dim];
          double r2 = 0.0, v_dot_x = 0.0;
          for (int d = 0; d < Dim; ++d) {
            xab[d] = p.x(a, d) - p.x(b, d);
            vab[d] = p.v(a, d) - p.v(b, d);
            r2 += xab[d] * xab[d];
            v_dot_x += vab[d] * xab[d];
          }
          const double h_ab = 0.5 * (p.h(a) + p.h(b));
          if (r2 >= Kernel::support * Kernel::support * h_ab * h_ab || r2 == 0.0) continue;
          const double r = sqrt_(r2);
          const double dwdr = Kernel::derivative(r, h_ab);
          const double rho_b = p.rho(b);
          const double c_b = sqrt_(p_wave_modulus_Pa / rho_b);
          const double pi_ab = monaghan_viscosity(v_dot_x, r2, h_ab, 0.5 * (c_a + c_b),
                                                  0.5 * (rho_a + rho_b), alpha, beta, eta2);
          const double fn = art ? artificial_stress_factor(Kernel::value(r, h_ab),
                                                           Kernel::value(dp, h_ab), n_exp)
                                : 0.0;
          const double inv_rho_b2 = 1.0 / (rho_b * rho_b);
          const double mb = p.mass(b);
          for (int al = 0; al < Dim; ++al) {
            double t_dot_grad = 0.0;
            for (int be = 0; be < Dim; ++be) {
              // (R44) sigma_a/rho_a^2 + sigma_b/rho_b^2 - Pi_ab I + f^n (R_a + R_b)
              double t = sa[al][be] + sym_component<Dim>(p.stress_damaged, b, al, be) * inv_rho_b2;
              if (al == be) t -= pi_ab;
              if (art) t += fn * (ra[al][be] + sym_component<Dim>(p.art_stress, b, al, be));
              t_dot_grad += t * xab[be];
            }
            acc[al] += mb * t_dot_grad * dwdr / r;
          }
        }
        for (int d = 0; d < Dim; ++d) p.a(a, d) = acc[d];
      });
}

}  // namespace sphfrac
