#pragma once
// Groups crack particles into connected cracks (host, once at the end of a run) and
// measures where and when each started, its orientation and length.
#include <functional>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "specimen.hpp"

namespace sphfrac {

struct Crack {
  std::string type;  // "tensile", "shear" or "mixed"
  int particles = 0;
  double initiation_time_s = 0.0;
  double axial_stress_at_initiation_Pa = 0.0;
  double x_m = 0.0, y_m = 0.0;       // where it started (its earliest particle)
  int nearest_tip = -1;              // index into Specimen::tips, -1 without flaws
  double tip_distance_m = 0.0;
  double angle_near_initiation_from_vertical_deg = 0.0;  // NaN if too few particles
  double angle_near_initiation_from_flaw_deg = 0.0;      // acute angle to its flaw's line
  double angle_overall_from_vertical_deg = 0.0;
  double length_m = 0.0;             // extent along its principal axis
};

struct CrackSet {
  std::vector<Crack> tensile;  // clusters of tensile-crack particles (type tensile or mixed)
  std::vector<Crack> shear;    // clusters of shear-only crack particles
};

// Particles are linked if closer than 1.5 dp. A tensile cluster is "mixed" when at least
// half of its particles also carry the shear mark. Both lists are sorted by initiation.
CrackSet find_cracks(const Particles<Kokkos::HostSpace, 2>& p, const Specimen& specimen, double dp,
                     const std::function<double(double)>& axial_stress_at_time);

std::string cracks_json(const CrackSet& cracks);

}  // namespace sphfrac
