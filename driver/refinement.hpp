#pragma once
// Local refinement ([[refinement]] zones): which square cells of the background lattice are
// split into 2^Dim children, recursively, so that a zone's particles are spacing_ratio times
// finer and the spacing halves from level to level in bands of
// specimen.refinement_band_spacings (of the coarser level's spacing). Distances are taken in
// the x-y plane (through the thickness in 3-D) and are exactly even in the position about
// the specimen centre, so a point-symmetric case stays point-symmetric.
#include <array>
#include <cmath>
#include <vector>

#include "case_config.hpp"

namespace sphfrac {

// Distance from (x, y) to flaw f's centre line less half its aperture, m: <= 0 inside the
// slot or ellipse (slightly outside an ellipse's tips). Exactly even about the flaw centre.
double distance_to_flaw_m(const FlawConfig& f, double x, double y);

class RefinementLevels {
 public:
  RefinementLevels(const CaseConfig& config);

  // The finest level any zone asks for: 0 (no zone) to 3 (spacing / 8).
  int finest() const { return finest_; }
  double background_spacing_m() const { return spacing_m_; }
  // Whether a cell of `level` centred at (x, y) is split: some zone asks for a finer level
  // somewhere in the cell (the cell's half diagonal is added to the zone's reach). Marks the
  // zones that split a cell.
  bool splits(double x, double y, int level);
  // The zones that have split no cell (they lie outside the specimen's particles).
  std::vector<int> unused_zones() const;

 private:
  // Signed distance from (x, y) to zone z's core region (<= 0 inside), m.
  double distance_to_zone(int z, double x, double y) const;

  std::vector<RefinementConfig> zones_;
  std::vector<FlawConfig> flaws_;
  std::vector<int> zone_level_;
  // reach_(z)[l]: how far beyond zone z's core particles of level >= l reach, m (0 at its own level).
  std::vector<std::vector<double>> reach_;
  std::vector<bool> used_;
  double spacing_m_;
  int finest_ = 0;
};

// Visits the leaves of the cell of `level` centred at `centre`: leaf(centre, level) for each.
// A split cell's 2^Dim children sit at +-1/4 of its size, x fastest, then y, then z; each
// is the mirror image of its mirror cell's child, so the leaves of a point-symmetric case
// are point-symmetric.
template <int Dim, class Leaf>
void for_each_leaf(RefinementLevels& levels, const std::array<double, 3>& centre, int level, Leaf&& leaf) {
  if (level >= levels.finest() || !levels.splits(centre[0], centre[1], level)) {
    leaf(centre, level);
    return;
  }
  const double offset = std::ldexp(levels.background_spacing_m(), -level - 2);
  for (int c = 0; c < (1 << Dim); ++c) {
    std::array<double, 3> child = centre;
    for (int d = 0; d < Dim; ++d) child[d] += ((c >> d) & 1) ? offset : -offset;
    for_each_leaf<Dim>(levels, child, level + 1, leaf);
  }
}

}  // namespace sphfrac
