#pragma once
// Linear (hypo)elasticity: Hooke rate and Jaumann objective correction.
#include "core/tensor.hpp"
#include "material/elastic_moduli.hpp"

namespace sphfrac {

// (R18) strain rate and (R19) spin from the velocity gradient L (3x3; zero beyond Dim).
KOKKOS_INLINE_FUNCTION Sym3 strain_rate_from_gradient(const double L[3][3]) {
  Sym3 d;
  d.xx = L[0][0];
  d.yy = L[1][1];
  d.zz = L[2][2];
  d.xy = 0.5 * (L[0][1] + L[1][0]);
  d.xz = 0.5 * (L[0][2] + L[2][0]);
  d.yz = 0.5 * (L[1][2] + L[2][1]);
  return d;
}
KOKKOS_INLINE_FUNCTION Spin spin_from_gradient(const double L[3][3]) {
  Spin w;
  w.xy = 0.5 * (L[0][1] - L[1][0]);
  w.xz = 0.5 * (L[0][2] - L[2][0]);
  w.yz = 0.5 * (L[1][2] - L[2][1]);
  return w;
}

// (R21) Hooke rate 2G e_dot + K tr(eps_dot) I (volumetric term with the factor-3 fix
// of paper Eq. 6). In plane strain eps_dot_zz = 0 gives sigma_dot_zz = lambda tr(eps_dot).
KOKKOS_INLINE_FUNCTION Sym3 hooke_rate(const ElasticModuli& m, const Sym3& strain_rate) {
  const double tr = strain_rate.trace();
  Sym3 rate = 2.0 * m.shear_Pa * strain_rate.deviator();
  rate.xx += m.bulk_Pa * tr;
  rate.yy += m.bulk_Pa * tr;
  rate.zz += m.bulk_Pa * tr;
  return rate;
}

// (R22) Jaumann terms sigma^{ag} w^{bg} + sigma^{gb} w^{ag}, i.e. w.sigma - sigma.w with
// w^{ab} = 1/2 (dv^a/dx^b - dv^b/dx^a). In 2-D: d(xx) += 2 s_xy w, d(yy) -= 2 s_xy w,
// d(xy) += w (s_yy - s_xx).
KOKKOS_INLINE_FUNCTION Sym3 jaumann_rotation_rate(const Sym3& s, const Spin& w) {
  // Full antisymmetric W (row a, column b): W_ab = w^{ab}.
  const double W[3][3] = {{0.0, w.xy, w.xz}, {-w.xy, 0.0, w.yz}, {-w.xz, -w.yz, 0.0}};
  Sym3 r;
  double out[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      double v = 0.0;
      for (int g = 0; g < 3; ++g) v += s(a, g) * W[b][g] + s(g, b) * W[a][g];
      out[a][b] = v;
    }
  r.xx = out[0][0];
  r.yy = out[1][1];
  r.zz = out[2][2];
  r.xy = out[0][1];
  r.xz = out[0][2];
  r.yz = out[1][2];
  return r;
}

}  // namespace sphfrac
