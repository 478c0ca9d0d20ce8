#pragma once
// SPH smoothing kernels with support radius 2h (kappa = 2, physics.md 2.1), in 1, 2, 3-D.
// W(r, h) and dW/dr; the pair gradient is grad_a W_ab = (x_ab / r) dW/dr.
#include "core/compat.hpp"

namespace sphfrac {

enum class KernelKind { cubic_spline, wendland_c2 };

// (R16) Cubic B-spline (Monaghan & Lattanzio 1985), support q < 2.
template <int Dim>
struct CubicSpline {
  static constexpr double support = 2.0;
  KOKKOS_INLINE_FUNCTION static double norm(double h) {
    constexpr double pi = 3.14159265358979323846;
    if constexpr (Dim == 1) return 2.0 / (3.0 * h);
    else if constexpr (Dim == 2) return 10.0 / (7.0 * pi * h * h);
    else return 1.0 / (pi * h * h * h);
  }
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
};

// Wendland C2 (Dehnen & Aly 2012 normalisations) written on q = r/h with support q < 2.
// 2-D/3-D: W = a (1 - q/2)^4 (1 + 2q); 1-D (C2 in 1-D): W = a (1 - q/2)^3 (1 + 3q/2).
template <int Dim>
struct WendlandC2 {
  static constexpr double support = 2.0;
  KOKKOS_INLINE_FUNCTION static double norm(double h) {
    constexpr double pi = 3.14159265358979323846;
    if constexpr (Dim == 1) return 5.0 / (8.0 * h);
    else if constexpr (Dim == 2) return 7.0 / (4.0 * pi * h * h);
    else return 21.0 / (16.0 * pi * h * h * h);
  }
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
};

// Runs f(kernel) with the kernel type chosen at run time, so pair loops are compiled
// for each kernel rather than branching per pair.
template <int Dim, class F>
void with_kernel(KernelKind kind, F&& f) {
  if (kind == KernelKind::wendland_c2) f(WendlandC2<Dim>{});
  else f(CubicSpline<Dim>{});
}

}  // namespace sphfrac
