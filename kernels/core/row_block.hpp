#pragma once
// How many processes split a table of rows (particles in id order, a checkpoint's rows):
// part p of P takes rows [total p / P, total (p + 1) / P), in order, as evenly as integers
// allow. Plain C++ (the specimen builder and the checkpoint reader use it too).
#include <stdexcept>
#include <string>

namespace sphfrac {

struct RowBlock {
  long long first = 0, count = 0;
};

inline RowBlock row_block(long long total, int part, int parts) {
  if (parts < 1 || part < 0 || part >= parts || total < 0)
    throw std::logic_error("row block " + std::to_string(part) + " of " + std::to_string(parts) + " of " +
                           std::to_string(total) + " rows");
  const long long first = total * part / parts;
  return {first, total * (part + 1) / parts - first};
}

// The part whose block holds row `row` (0 <= row < total).
inline int part_holding(long long row, long long total, int parts) {
  return static_cast<int>(((row + 1) * parts - 1) / total);
}

}  // namespace sphfrac
