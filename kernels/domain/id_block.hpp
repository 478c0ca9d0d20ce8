#pragma once
// What the files of a run are made of, on one process and on many alike: each process
// writes one block of the particle ids 0 .. total - 1, its rows sorted by id (so a file is
// in id order whatever the number of processes and however the rows were reordered), and
// per-particle columns may travel beside the rows (the positions of the last neighbour
// build in a checkpoint). SerialDomain and MpiDomain answer the same questions with these.
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace sphfrac {

// Per-particle columns on the host that travel beside a particle's fields (row i with row i).
using HostTable = Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace>;

// Row `from` of src into row `to` of dst, the fields whose flags include Required.
template <unsigned Required, class Dst, class Src>
KOKKOS_INLINE_FUNCTION void copy_row_of(const Dst& dst, const Src& src, int to, int from) {
  dst.template for_each_flagged_field_with<Required>(src, [&](const auto& out, const auto& in) {
    for (int k = 0; k < row_components(out); ++k) row_component(out, to, k) = row_component(in, from, k);
  });
}

// Rows with the columns that travel beside them (none if `extra` has no rows).
template <int Dim>
struct Regrouped {
  Particles<Kokkos::HostSpace, Dim> rows;
  HostTable extra;
};

// The rows of `in` sorted by id, with the fields flagged Required (the others keep their
// initial values) and their rows of `extra` (per-row columns of in from column
// extra_first_column on, or none).
template <unsigned Required, int Dim>
Regrouped<Dim> sorted_by_id(const Particles<Kokkos::HostSpace, Dim>& in, const HostTable& extra, int extra_first_column = 0) {
  const int n = in.n_owned;
  const int columns = extra.extent(0) > 0 ? static_cast<int>(extra.extent(1)) - extra_first_column : 0;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return in.id(a) < in.id(b); });
  Regrouped<Dim> out{Particles<Kokkos::HostSpace, Dim>(n), HostTable("domain::sorted_extra", columns > 0 ? n : 0, columns)};
  for (int i = 0; i < n; ++i) {
    copy_row_of<Required>(out.rows, in, i, order[i]);
    for (int c = 0; c < columns; ++c) out.extra(i, c) = extra(order[i], extra_first_column + c);
  }
  return out;
}

// This process's block of the ids 0 .. total - 1 of every process's owned rows, for the
// files: ids [first, first + rows.n_owned), sorted; `extra` travels beside the rows.
template <int Dim>
struct IdBlock {
  Particles<Kokkos::HostSpace, Dim> rows;
  HostTable extra;
  long long first = 0, total = 0;
};

// Throws unless the block's rows hold exactly the ids first, first + 1, ... (each id once
// over all processes); `where` names the process for the message.
template <int Dim>
void check_id_block(const IdBlock<Dim>& block, const std::string& where) {
  for (int i = 0; i < block.rows.n_owned; ++i)
    if (block.rows.id(i) != block.first + i)
      throw std::logic_error(where + " got ids that are not " + std::to_string(block.first) + " .. " +
                             std::to_string(block.first + block.rows.n_owned - 1) +
                             ": an id occurs twice or not at all");
}

// Throws unless every id of `rows` lies in 0 .. total - 1.
template <int Dim>
void check_ids_below(const Particles<Kokkos::HostSpace, Dim>& rows, long long total, const std::string& where) {
  for (int i = 0; i < rows.n_owned; ++i)
    if (rows.id(i) < 0 || rows.id(i) >= total)
      throw std::logic_error(where + ": particle id " + std::to_string(rows.id(i)) + " outside 0 .. " +
                             std::to_string(total - 1) + ": the ids are not one per particle");
}

}  // namespace sphfrac
