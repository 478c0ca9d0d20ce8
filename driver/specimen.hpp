#pragma once
// Builds the particle set of a case: the specimen on a square lattice, open flaws
// (particles removed, centre line as a cut) and the rigid loading platens.
#include <vector>

#include "case_config.hpp"
#include "core/particles.hpp"
#include "neighbors/cuts.hpp"

namespace sphfrac {

struct FlawTip {
  double x_m, y_m;
  double flaw_angle_deg;  // of the flaw it ends, from the horizontal
};

struct Specimen {
  Particles<Kokkos::HostSpace, 2> particles;  // solids first, then platen particles
  std::vector<Segment> cuts;                  // one per flaw, tip to tip
  std::vector<FlawTip> tips;
  int solids = 0;
  double loaded_width_m = 0.0;   // specimen width (or diameter) under the platens
  double loaded_height_m = 0.0;  // initial platen gap: height (or diameter)
};

// Solids are numbered first, in lattice order; that numbering is the particle identity
// that keys the random flaws.
Specimen build_specimen(const CaseConfig& config);

}  // namespace sphfrac
