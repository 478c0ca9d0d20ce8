#pragma once
// Registry-wide test values: every field of a particle set filled with values no two
// (field, flat index) pairs share, and every field read back flat, in registry order.
#include <type_traits>
#include <vector>

#include "core/particles.hpp"

namespace sphfrac::testing {

template <int Dim>
void fill_every_field(const Particles<Kokkos::HostSpace, Dim>& p) {
  int k = 0;
  p.for_each_field([&](const FieldInfo&, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (size_t flat = 0; flat < v.span(); ++flat) v.data()[flat] = static_cast<T>(1000 * (k + 1) + flat);
    ++k;
  });
}

// Row-major values of every field (host Views are LayoutRight).
template <int Dim>
std::vector<std::vector<double>> flattened(const Particles<Kokkos::HostSpace, Dim>& p) {
  std::vector<std::vector<double>> fields;
  p.for_each_field([&](const FieldInfo&, auto& v) { fields.emplace_back(v.data(), v.data() + v.span()); });
  return fields;
}

}  // namespace sphfrac::testing
