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
    if (!info.has(required)) return;
    int components = 1;
    for (unsigned r = 1; r < std::decay_t<decltype(field)>::rank; ++r) components *= static_cast<int>(field.extent(r));
    width += components;
  });
  return width;
}

// Row `row` of the fields flagged Required into row `slot` of the buffer.
template <unsigned Required, class ParticlesT, class Buffer>
KOKKOS_INLINE_FUNCTION void pack_row(const ParticlesT& p, int row, const Buffer& buffer, int slot) {
  int col = 0;
  p.template for_each_flagged_field<Required>([&](const auto& field) {
    using View = std::decay_t<decltype(field)>;
    if constexpr (View::rank == 1) {
      buffer(slot, col++) = static_cast<double>(field(row));
    } else if constexpr (View::rank == 2) {
      for (int c = 0; c < static_cast<int>(field.extent(1)); ++c) buffer(slot, col++) = static_cast<double>(field(row, c));
    } else {
      for (int c = 0; c < static_cast<int>(field.extent(1)); ++c)
        for (int e = 0; e < static_cast<int>(field.extent(2)); ++e)
          buffer(slot, col++) = static_cast<double>(field(row, c, e));
    }
  });
}

// The inverse: row `slot` of the buffer into row `row` of the fields flagged Required.
template <unsigned Required, class ParticlesT, class Buffer>
KOKKOS_INLINE_FUNCTION void unpack_row(const ParticlesT& p, int row, const Buffer& buffer, int slot) {
  int col = 0;
  p.template for_each_flagged_field<Required>([&](const auto& field) {
    using View = std::decay_t<decltype(field)>;
    using T = typename View::non_const_value_type;
    if constexpr (View::rank == 1) {
      field(row) = static_cast<T>(buffer(slot, col++));
    } else if constexpr (View::rank == 2) {
      for (int c = 0; c < static_cast<int>(field.extent(1)); ++c) field(row, c) = static_cast<T>(buffer(slot, col++));
    } else {
      for (int c = 0; c < static_cast<int>(field.extent(1)); ++c)
        for (int e = 0; e < static_cast<int>(field.extent(2)); ++e)
          field(row, c, e) = static_cast<T>(buffer(slot, col++));
    }
  });
}

}  // namespace sphfrac
