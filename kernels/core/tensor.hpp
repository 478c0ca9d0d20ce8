#pragma once
// Small fixed-size algebra usable on host and device: Dim-vectors and symmetric 3x3
// tensors. Material laws work on the full 3x3 symmetric tensor so that one law serves
// 2-D plane strain (xz = yz = 0, zz carried) and 3-D.
#include "core/compat.hpp"

namespace sphfrac {

template <int Dim>
struct Vec {
  double c[Dim];
  KOKKOS_INLINE_FUNCTION double& operator[](int i) { return c[i]; }
  KOKKOS_INLINE_FUNCTION double operator[](int i) const { return c[i]; }
};

template <int Dim>
KOKKOS_INLINE_FUNCTION double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0.0;
  for (int i = 0; i < Dim; ++i) s += a[i] * b[i];
  return s;
}

// Symmetric 3x3 tensor; tension positive (physics.md conventions).
struct Sym3 {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;

  KOKKOS_INLINE_FUNCTION static Sym3 identity() {
    Sym3 t;
    t.xx = t.yy = t.zz = 1.0;
    return t;
  }
  KOKKOS_INLINE_FUNCTION double trace() const { return xx + yy + zz; }
  KOKKOS_INLINE_FUNCTION Sym3 deviator() const {
    Sym3 s = *this;
    const double m = trace() / 3.0;
    s.xx -= m;
    s.yy -= m;
    s.zz -= m;
    return s;
  }
  // A : B for symmetric tensors (off-diagonals count twice).
  KOKKOS_INLINE_FUNCTION double ddot(const Sym3& b) const {
    return xx * b.xx + yy * b.yy + zz * b.zz + 2.0 * (xy * b.xy + xz * b.xz + yz * b.yz);
  }
  // J2 = 1/2 s:s of the deviator.
  KOKKOS_INLINE_FUNCTION double j2() const {
    const Sym3 s = deviator();
    return 0.5 * s.ddot(s);
  }
  KOKKOS_INLINE_FUNCTION Sym3& operator+=(const Sym3& b) {
    xx += b.xx; yy += b.yy; zz += b.zz; xy += b.xy; xz += b.xz; yz += b.yz;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Sym3& operator-=(const Sym3& b) {
    xx -= b.xx; yy -= b.yy; zz -= b.zz; xy -= b.xy; xz -= b.xz; yz -= b.yz;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Sym3& operator*=(double a) {
    xx *= a; yy *= a; zz *= a; xy *= a; xz *= a; yz *= a;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION double operator()(int i, int j) const {
    if (i == j) return i == 0 ? xx : (i == 1 ? yy : zz);
    const int k = i + j;  // 1: xy, 2: xz, 3: yz
    return k == 1 ? xy : (k == 2 ? xz : yz);
  }
};

KOKKOS_INLINE_FUNCTION Sym3 operator+(Sym3 a, const Sym3& b) { return a += b; }
KOKKOS_INLINE_FUNCTION Sym3 operator-(Sym3 a, const Sym3& b) { return a -= b; }
KOKKOS_INLINE_FUNCTION Sym3 operator*(double s, Sym3 a) { return a *= s; }
KOKKOS_INLINE_FUNCTION Sym3 operator*(Sym3 a, double s) { return a *= s; }

// Velocity gradient L (3x3, zero rows/columns beyond Dim) split into strain rate
// (R18) and spin (R19). Spin is antisymmetric: w_xy = 1/2 (L_xy - L_yx), etc.
struct Spin {
  double xy = 0.0, xz = 0.0, yz = 0.0;
};

}  // namespace sphfrac
