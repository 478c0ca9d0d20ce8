#pragma once
// Sums of doubles whose bits do not depend on the order of the terms, so that a reduction
// gives the same result on every thread count, backend, row order and rank count: each
// term is rounded to a multiple of 2^-s, with s fixed by the largest |term| and the number
// of terms over all processes, and the multiples are added as 64-bit integers, which is
// exact and therefore associative. A term is off by at most 2^-s / 2 <= 2^-62 n max|term|,
// so n terms together by at most 2^-63 n^2 max|term| (1e-7 of the largest term at n = 10^6,
// far below the 10 significant digits the history prints of sums of 10^6 comparable terms).
#include <cmath>
#include <cstdint>

#include "core/compat.hpp"

namespace sphfrac {

// 2^s with n * max_abs * 2^s <= 2^62, so no partial sum of n rounded terms overflows;
// 0 when there is nothing to add (every term zero) or when max_abs is not finite (the
// sum is then max_abs itself: fixed_point_total).
inline double fixed_point_scale(double max_abs, long long terms) {
  if (!(max_abs > 0.0) || !std::isfinite(max_abs) || terms <= 0) return 0.0;
  int magnitude = 0;
  std::frexp(max_abs, &magnitude);  // max_abs < 2^magnitude
  int count_bits = 0;
  while ((1LL << count_bits) < terms) ++count_bits;  // terms <= 2^count_bits
  return std::ldexp(1.0, 62 - magnitude - count_bits);
}

// One term in units of 2^-s, rounded half away from zero (scaling by a power of two is exact).
KOKKOS_INLINE_FUNCTION std::int64_t to_fixed_point(double term, double scale) {
  const double scaled = term * scale;
  if (!(fabs_(scaled) < 4.6e18)) return 0;  // scale 0, or a term the scale was not made for
  return static_cast<std::int64_t>(scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5);
}

// The sum from the integer total and the scale it was taken with (max_abs as it came).
inline double fixed_point_total(std::int64_t total, double scale, double max_abs) {
  if (!std::isfinite(max_abs)) return max_abs;
  return scale > 0.0 ? static_cast<double>(total) / scale : 0.0;
}

}  // namespace sphfrac
