#pragma once
// Small compatibility layer so the same C++17 source builds against Kokkos 3.4 (the
// copy from Debian's trilinos source) and Kokkos 4.x/5.x (a user's own install).
#include <Kokkos_Core.hpp>

#include <cmath>

namespace sphfrac {

#if KOKKOS_VERSION >= 30700
namespace kmath = Kokkos;
#else
namespace kmath = Kokkos::Experimental;
#endif

KOKKOS_INLINE_FUNCTION double sqrt_(double x) { return kmath::sqrt(x); }
KOKKOS_INLINE_FUNCTION double fabs_(double x) { return kmath::fabs(x); }
KOKKOS_INLINE_FUNCTION double pow_(double x, double y) { return kmath::pow(x, y); }
KOKKOS_INLINE_FUNCTION double atan2_(double y, double x) { return kmath::atan2(y, x); }
KOKKOS_INLINE_FUNCTION double cos_(double x) { return kmath::cos(x); }
KOKKOS_INLINE_FUNCTION double sin_(double x) { return kmath::sin(x); }
KOKKOS_INLINE_FUNCTION bool isfinite_(double x) { return kmath::isfinite(x); }
KOKKOS_INLINE_FUNCTION double min_(double a, double b) { return a < b ? a : b; }
KOKKOS_INLINE_FUNCTION double max_(double a, double b) { return a > b ? a : b; }

// Reduction functors define a static merge(dst, src); this supplies the join Kokkos
// calls: the plain one (Kokkos 4+) and the volatile one Kokkos 3.4 still requires.
template <class Derived, class Value>
struct JoinByMerge {
  KOKKOS_INLINE_FUNCTION void join(Value& dst, const Value& src) const { Derived::merge(dst, src); }
#if KOKKOS_VERSION < 40000
  KOKKOS_INLINE_FUNCTION void join(volatile Value& dst, const volatile Value& src) const {
    Value d = const_cast<const Value&>(dst);
    Derived::merge(d, const_cast<const Value&>(src));
    const_cast<Value&>(dst) = d;
  }
#endif
};

}  // namespace sphfrac
