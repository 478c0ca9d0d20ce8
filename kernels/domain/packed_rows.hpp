#pragma once
// Particle rows packed into rows of doubles, for messages between processes: every field
// whose flags include a given set (halo fields for ghosts, migrated fields for particles
// that change owner), in registry order, one double per component. The integer fields
// (identities, kinds, flaw counts, crack steps) are far below 2^53, so they survive the
// round trip through a double exactly.
#include <type_traits>

#include "core/particles.hpp"

namespace sphfrac {

// Doubles per packed row of the fields whose flags include `required`.
template <class MemorySpace, int Dim>
int packed_row_width(const Particles<MemorySpace, Dim>& p, unsigned required) {
  int width = 0;
  p.for_each_field([&](const FieldInfo& info, const auto& field) {
    if (info.has(required)) width += row_components(field);
  });
  return width;
}

// Row `row` of the fields flagged Required into row `slot` of the buffer.
template <unsigned Required, class ParticlesT, class Buffer>
KOKKOS_INLINE_FUNCTION void pack_row(const ParticlesT& p, int row, const Buffer& buffer, int slot) {
  int col = 0;
  p.template for_each_flagged_field<Required>([&](const auto& field) {
    for (int k = 0; k < row_components(field); ++k)
      buffer(slot, col++) = static_cast<double>(row_component(field, row, k));
  });
}

// The inverse: row `slot` of the buffer into row `row` of the fields flagged Required.
template <unsigned Required, class ParticlesT, class Buffer>
KOKKOS_INLINE_FUNCTION void unpack_row(const ParticlesT& p, int row, const Buffer& buffer, int slot) {
  int col = 0;
  p.template for_each_flagged_field<Required>([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::non_const_value_type;
    for (int k = 0; k < row_components(field); ++k) row_component(field, row, k) = static_cast<T>(buffer(slot, col++));
  });
}

}  // namespace sphfrac
