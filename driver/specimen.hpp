#pragma once
// Builds the particle set of a case: the specimen on a lattice centred on the specimen
// centre (point-symmetric), open flaws (particles removed, centre line as a cut) and the
// rigid loading platens.
#include <vector>

#include "case_config.hpp"
#include "core/particles.hpp"
#include "neighbors/cuts.hpp"

namespace sphfrac {

struct Specimen {
  Particles<Kokkos::HostSpace, 2> particles;  // solids first, then platen particles
  std::vector<Segment> cuts;                  // one per flaw, tip to tip (none if sph.flaw_cut = none)
  int solids = 0;
  double spacing_m = 0.0;          // lattice spacing dp
  double particle_area_m2 = 0.0;   // area each particle stands for (dp^2, or dp^2 sqrt(3)/2 hexagonal)
  double loaded_width_m = 0.0;     // lattice width (or disc diameter) under the platens
  double loaded_height_m = 0.0;    // initial platen gap less one row spacing: the lattice height
  std::vector<int> removed_by_flaw;  // lattice sites each flaw removed
};

// Solids are numbered first, in lattice order; that numbering is the particle identity
// that keys the random flaws.
Specimen build_specimen(const CaseConfig& config);

}  // namespace sphfrac
