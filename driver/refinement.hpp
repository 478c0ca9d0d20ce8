#pragma once
// Local refinement ([[refinement]] zones): which square cells of the background lattice are
// split into 2^Dim children, recursively, so that a zone's particles are spacing_ratio times
// finer and the spacing halves from level to level in bands of
// specimen.refinement_band_spacings (of the coarser level's spacing). Distances are taken in
// the x-y plane (through the thickness in 3-D) and are exactly even in the position about
// the specimen centre, so a point-symmetric case stays point-symmetric.
#include <vector>

#include "case_config.hpp"

namespace sphfrac {

class RefinementLevels {
 public:
  RefinementLevels(const CaseConfig& config);

  // The finest level any zone asks for: 0 (no zone) to 3 (spacing / 8).
  int finest() const { return finest_; }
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

}  // namespace sphfrac
