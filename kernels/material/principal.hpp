#pragma once
// Principal values and directions of a symmetric 3x3 tensor (used by R33, R37a and the
// artificial stress). Plane strain (xz = yz = 0) takes an exact closed-form path: the
// in-plane 2x2 block plus zz. Anything else goes through cyclic Jacobi rotations, which
// converge quadratically, stay accurate for repeated eigenvalues and need no branches on
// the discriminant (unlike the trigonometric closed form).
#include "core/tensor.hpp"

namespace sphfrac {

// values[0] >= values[1] >= values[2]; vectors[i] is the unit direction of values[i].
struct Principal3 {
  double values[3];
  double vectors[3][3];
};

namespace detail {

KOKKOS_INLINE_FUNCTION void swap_(double& a, double& b) {
  const double t = a;
  a = b;
  b = t;
}

// Orders (values, vectors) by decreasing value; three elements, so a fixed network.
KOKKOS_INLINE_FUNCTION void sort_descending(Principal3& p) {
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 1}};
  for (const auto& pr : pairs) {
    const int i = pr[0], j = pr[1];
    if (p.values[i] < p.values[j]) {
      swap_(p.values[i], p.values[j]);
      for (int k = 0; k < 3; ++k) swap_(p.vectors[i][k], p.vectors[j][k]);
    }
  }
}

KOKKOS_INLINE_FUNCTION bool is_plane(const Sym3& t) { return t.xz == 0.0 && t.yz == 0.0; }

// In-plane eigenvalues of [[xx, xy], [xy, yy]]: centre +- radius of Mohr's circle.
KOKKOS_INLINE_FUNCTION void plane_values(const Sym3& t, double& major, double& minor) {
  const double centre = 0.5 * (t.xx + t.yy);
  const double half_diff = 0.5 * (t.xx - t.yy);
  const double radius = sqrt_(half_diff * half_diff + t.xy * t.xy);
  major = centre + radius;
  minor = centre - radius;
}

KOKKOS_INLINE_FUNCTION Principal3 plane_decomposition(const Sym3& t) {
  Principal3 p;
  plane_values(t, p.values[0], p.values[1]);
  p.values[2] = t.zz;
  // Major in-plane direction at angle theta = 1/2 atan2(2 xy, xx - yy) from x.
  const double theta = 0.5 * atan2_(2.0 * t.xy, t.xx - t.yy);
  const double c = cos_(theta), s = sin_(theta);
  const double v[3][3] = {{c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) p.vectors[i][k] = v[i][k];
  sort_descending(p);
  return p;
}

// Cyclic Jacobi: rotate away each off-diagonal entry in turn until they are negligible
// against the Frobenius norm. Columns of v accumulate the eigenvectors.
KOKKOS_INLINE_FUNCTION Principal3 jacobi_decomposition(const Sym3& t) {
  double a[3][3], v[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a[i][j] = t(i, j);
      v[i][j] = i == j ? 1.0 : 0.0;
    }
  const double norm2 = t.ddot(t);
  const int pq[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off2 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (!(off2 > 1e-36 * norm2)) break;  // also stops on NaN
    for (const auto& e : pq) {
      const int p = e[0], q = e[1], r = 3 - p - q;
      const double apq = a[p][q];
      if (apq == 0.0) continue;
      // Rotation angle zeroing a_pq (Numerical Recipes form, small root for stability).
      const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
      const double abs_theta = fabs_(theta);
      const double tan_rot = abs_theta > 1e150 ? 0.5 / theta
                                               : (theta >= 0.0 ? 1.0 : -1.0) /
                                                     (abs_theta + sqrt_(theta * theta + 1.0));
      const double c = 1.0 / sqrt_(tan_rot * tan_rot + 1.0);
      const double s = tan_rot * c;
      a[p][p] -= tan_rot * apq;
      a[q][q] += tan_rot * apq;
      a[p][q] = a[q][p] = 0.0;
      const double arp = a[r][p], arq = a[r][q];
      a[r][p] = a[p][r] = c * arp - s * arq;
      a[r][q] = a[q][r] = s * arp + c * arq;
      for (int k = 0; k < 3; ++k) {
        const double vkp = v[k][p], vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
  }
  Principal3 out;
  for (int i = 0; i < 3; ++i) {
    out.values[i] = a[i][i];
    for (int k = 0; k < 3; ++k) out.vectors[i][k] = v[k][i];
  }
  sort_descending(out);
  return out;
}

}  // namespace detail

KOKKOS_INLINE_FUNCTION Principal3 principal_decomposition(const Sym3& t) {
  return detail::is_plane(t) ? detail::plane_decomposition(t) : detail::jacobi_decomposition(t);
}

// Principal values only, in decreasing order (plane strain: no trigonometry needed).
KOKKOS_INLINE_FUNCTION Vec<3> principal_values(const Sym3& t) {
  if (!detail::is_plane(t)) {
    const Principal3 p = detail::jacobi_decomposition(t);
    return Vec<3>{{p.values[0], p.values[1], p.values[2]}};
  }
  double major, minor;
  detail::plane_values(t, major, minor);
  if (t.zz >= major) return Vec<3>{{t.zz, major, minor}};
  if (t.zz >= minor) return Vec<3>{{major, t.zz, minor}};
  return Vec<3>{{major, minor, t.zz}};
}

KOKKOS_INLINE_FUNCTION double max_principal(const Sym3& t) { return principal_values(t)[0]; }

// sum_i w_i n_i (x) n_i over the principal directions of p.
KOKKOS_INLINE_FUNCTION Sym3 spectral_sum(const Principal3& p, const double weights[3]) {
  Sym3 t;
  for (int i = 0; i < 3; ++i) {
    const double w = weights[i];
    const double* n = p.vectors[i];
    t.xx += w * n[0] * n[0];
    t.yy += w * n[1] * n[1];
    t.zz += w * n[2] * n[2];
    t.xy += w * n[0] * n[1];
    t.xz += w * n[0] * n[2];
    t.yz += w * n[1] * n[2];
  }
  return t;
}

}  // namespace sphfrac
