#pragma once
// Artificial viscosity (Monaghan 1992) and artificial stress (Gray, Monaghan & Swift 2001).
#include "core/tensor.hpp"
#include "material/principal.hpp"

namespace sphfrac {

// (R43) Pi_ab = (-alpha c_ab mu_ab + beta mu_ab^2) / rho_ab for approaching pairs,
// mu_ab = h_ab v_ab.x_ab / (r_ab^2 + eta^2), eta^2 = eta2_factor h_ab^2.
KOKKOS_INLINE_FUNCTION double monaghan_viscosity(double v_dot_x, double r2, double h_ab,
                                                 double c_ab, double rho_ab, double alpha,
                                                 double beta, double eta2_factor) {
  if (v_dot_x >= 0.0) return 0.0;
  const double mu = h_ab * v_dot_x / (r2 + eta2_factor * h_ab * h_ab);
  return (-alpha * c_ab * mu + beta * mu * mu) / rho_ab;
}

// (R38-R41) Gray artificial stress of one particle from its (damaged) in-plane stress:
// rotate to the principal frame (R38, R39), R'_ii = -epsilon sigma'_ii / rho^2 where
// sigma'_ii > 0 (R40), rotate back (R41). Only in-plane components are non-zero: in plane
// strain the momentum equation never reads zz.
KOKKOS_INLINE_FUNCTION Sym3 gray_artificial_stress_plane(const Sym3& s, double rho, double epsilon) {
  Sym3 R;
  if (epsilon == 0.0) return R;
  const double theta = 0.5 * atan2_(2.0 * s.xy, s.xx - s.yy);  // (R38)
  const double c = cos_(theta), sn = sin_(theta);
  const double c2 = c * c, s2 = sn * sn, sc = sn * c;
  const double p_xx = c2 * s.xx + 2.0 * sc * s.xy + s2 * s.yy;  // (R39)
  const double p_yy = s2 * s.xx - 2.0 * sc * s.xy + c2 * s.yy;
  const double inv_rho2 = 1.0 / (rho * rho);
  const double r_xx = p_xx > 0.0 ? -epsilon * p_xx * inv_rho2 : 0.0;  // (R40)
  const double r_yy = p_yy > 0.0 ? -epsilon * p_yy * inv_rho2 : 0.0;
  R.xx = c2 * r_xx + s2 * r_yy;  // (R41)
  R.yy = s2 * r_xx + c2 * r_yy;
  R.xy = sc * (r_xx - r_yy);
  return R;
}

// (R38-R41) in 3-D: the same rule on all three principal stresses of the full tensor,
// R = sum over sigma_i > 0 of -epsilon sigma_i / rho^2 n_i (x) n_i.
KOKKOS_INLINE_FUNCTION Sym3 gray_artificial_stress_3d(const Sym3& s, double rho, double epsilon) {
  if (epsilon == 0.0) return Sym3{};
  const Principal3 p = principal_decomposition(s);
  const double inv_rho2 = 1.0 / (rho * rho);
  double weights[3];
  for (int i = 0; i < 3; ++i) weights[i] = p.values[i] > 0.0 ? -epsilon * p.values[i] * inv_rho2 : 0.0;  // (R40)
  return spectral_sum(p, weights);  // (R41)
}

// The artificial stress the momentum equation of a Dim-dimensional run needs (1-D and
// 2-D read only in-plane components).
template <int Dim>
KOKKOS_INLINE_FUNCTION Sym3 gray_artificial_stress(const Sym3& s, double rho, double epsilon) {
  if constexpr (Dim == 3) return gray_artificial_stress_3d(s, rho, epsilon);
  else return gray_artificial_stress_plane(s, rho, epsilon);
}

// (R42) f_ab^n given f_ab = W(r_ab, h) / W(dp, h).
KOKKOS_INLINE_FUNCTION double artificial_stress_factor(double f, int n) {
  double fn = 1.0;
  for (int k = 0; k < n; ++k) fn *= f;
  return fn;
}

}  // namespace sphfrac
