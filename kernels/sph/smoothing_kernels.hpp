#pragma once
// SPH smoothing kernels with support radius 2h (kappa = 2, physics.md 2.1), in 1, 2, 3-D.
// W(r, h) and dW/dr; the pair gradient is grad_a W_ab = (x_ab / r) dW/dr.
#include "core/compat.hpp"
#include "core/vocabulary.hpp"

namespace sphfrac {

// W and (dW/dr)/r of one pair, so the pair gradient is x_ab * grad_factor.
struct KernelPair {
  double w;
  double grad_factor;
};

// (R16) Cubic B-spline (Monaghan & Lattanzio 1985), support q < 2.
template <int Dim>
struct CubicSpline {
  static constexpr double support = kernel_support_over_h(KernelKind::cubic_spline);
  KOKKOS_INLINE_FUNCTION static double norm(double h) { return norm_of_inverse(1.0 / h); }
  KOKKOS_INLINE_FUNCTION static double value(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return norm(h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm(h) * 0.25 * t * t * t;
    }
    return 0.0;
  }
  KOKKOS_INLINE_FUNCTION static double derivative(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return norm(h) / h * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm(h) / h * 0.75 * t * t;
    }
    return 0.0;
  }
  // Both at once with one division (1/h given): the pair loops' hot path.
  KOKKOS_FORCEINLINE_FUNCTION static KernelPair pair(double r, double inv_h) {
    const double q = r * inv_h;
    const double n = norm_of_inverse(inv_h);
    if (q < 1.0)
      return {n * (1.0 - 1.5 * q * q + 0.75 * q * q * q), n * inv_h * inv_h * (-3.0 + 2.25 * q)};
    if (q < 2.0) {
      const double t = 2.0 - q;
      return {n * 0.25 * t * t * t, -n * inv_h * 0.75 * t * t / r};
    }
    return {0.0, 0.0};
  }
  KOKKOS_INLINE_FUNCTION static double norm_of_inverse(double inv_h) {
    constexpr double pi = 3.14159265358979323846;
    if constexpr (Dim == 1) return 2.0 / 3.0 * inv_h;
    else if constexpr (Dim == 2) return 10.0 / (7.0 * pi) * inv_h * inv_h;
    else return 1.0 / pi * inv_h * inv_h * inv_h;
  }
};

// Wendland C2 (Dehnen & Aly 2012 normalisations) written on q = r/h with support q < 2.
// 2-D/3-D: W = a (1 - q/2)^4 (1 + 2q); 1-D (C2 in 1-D): W = a (1 - q/2)^3 (1 + 3q/2).
template <int Dim>
struct WendlandC2 {
  static constexpr double support = kernel_support_over_h(KernelKind::wendland_c2);
  KOKKOS_INLINE_FUNCTION static double norm(double h) { return norm_of_inverse(1.0 / h); }
  KOKKOS_INLINE_FUNCTION static double value(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (Dim == 1) return norm(h) * t * t * t * (1.0 + 1.5 * q);
    else return norm(h) * t * t * t * t * (1.0 + 2.0 * q);
  }
  KOKKOS_INLINE_FUNCTION static double derivative(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (Dim == 1) return norm(h) / h * (-3.0 * q) * t * t;
    else return norm(h) / h * (-5.0 * q) * t * t * t;
  }
  KOKKOS_FORCEINLINE_FUNCTION static KernelPair pair(double r, double inv_h) {
    const double q = r * inv_h;
    if (q >= 2.0) return {0.0, 0.0};
    const double n = norm_of_inverse(inv_h);
    const double t = 1.0 - 0.5 * q;
    // (dW/dr)/r = n / h^2 * (dW/dq)/q, and (dW/dq)/q is a polynomial: no 1/r needed.
    if constexpr (Dim == 1) return {n * t * t * t * (1.0 + 1.5 * q), n * inv_h * inv_h * (-3.0) * t * t};
    else return {n * t * t * t * t * (1.0 + 2.0 * q), n * inv_h * inv_h * (-5.0) * t * t * t};
  }
  KOKKOS_INLINE_FUNCTION static double norm_of_inverse(double inv_h) {
    constexpr double pi = 3.14159265358979323846;
    if constexpr (Dim == 1) return 5.0 / 8.0 * inv_h;
    else if constexpr (Dim == 2) return 7.0 / (4.0 * pi) * inv_h * inv_h;
    else return 21.0 / (16.0 * pi) * inv_h * inv_h * inv_h;
  }
};

// Runs f(kernel) with the kernel type chosen at run time, so pair loops are compiled
// for each kernel rather than branching per pair.
template <int Dim, class F>
void with_kernel(KernelKind kind, F&& f) {
  if (kind == KernelKind::wendland_c2) f(WendlandC2<Dim>{});
  else f(CubicSpline<Dim>{});
}

}  // namespace sphfrac
