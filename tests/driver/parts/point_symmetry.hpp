#pragma once
// Point symmetry of a built specimen: the largest distance from any particle's point image
// (-x, -y[, -z]) to the nearest particle of the same kind and smoothing length (a hash of
// x-y cells a quarter of the finest spacing wide, so refined specimens are searched too).
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "specimen.hpp"

namespace sphfrac::testing {

template <int Dim>
double point_symmetry_error(const Specimen<Dim>& s) {
  const auto& p = s.particles;
  const double cell = 0.25 * (s.finest_spacing_m > 0.0 ? s.finest_spacing_m : s.spacing_m);
  std::map<std::pair<long, long>, std::vector<int>> grid;
  auto key = [&](double x, double y) { return std::make_pair(std::lround(x / cell), std::lround(y / cell)); };
  for (int i = 0; i < p.n_owned; ++i) grid[key(p.x(i, 0), p.x(i, 1))].push_back(i);
  double worst = 0.0;
  for (int i = 0; i < p.n_owned; ++i) {
    const auto k = key(-p.x(i, 0), -p.x(i, 1));
    double best = INFINITY;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find({k.first + dx, k.second + dy});
        if (it == grid.end()) continue;
        for (int j : it->second) {
          if (p.kind(j) != p.kind(i) || p.h(j) != p.h(i)) continue;
          double d2 = 0.0;
          for (int d = 0; d < Dim; ++d) d2 += (p.x(j, d) + p.x(i, d)) * (p.x(j, d) + p.x(i, d));
          best = std::min(best, std::sqrt(d2));
        }
      }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace sphfrac::testing
