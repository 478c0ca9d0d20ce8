#pragma once
// Builds the particle set of a case: the specimen on a lattice centred on the specimen
// centre (point-symmetric), open flaws (particles removed, centre line as a cut) and the
// rigid loading platens. 2-D (plane strain) or 3-D: the plane specimen extruded through
// specimen.thickness_m (prisms; a disc becomes a cylinder along z; flaws through-thickness
// slots whose cuts are planes along z).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "case_config.hpp"
#include "gradient_offsets.hpp"
#include "core/particles.hpp"
#include "neighbors/cuts.hpp"
#include "stages/boundary.hpp"

namespace sphfrac {

// What experiments, reports and the model set-up need of a specimen, in any dimension.
struct SpecimenLayout {
  std::vector<Segment> cuts;       // one per flaw, tip to tip (none if sph.flaw_cut = none)
  int solids = 0;
  int particles_total = 0;         // solids and platen particles, ids 0 .. particles_total - 1
  double spacing_m = 0.0;          // lattice spacing dp (the background's, with refinement)
  double finest_spacing_m = 0.0;   // dp / 2^(finest refinement level); dp without refinement
  // What each background particle stands for, m^Dim: its area in 2-D (dp^2, or dp^2
  // sqrt(3)/2 hexagonal; masses are then per unit thickness, as the plane-strain forces
  // are), its volume in 3-D. A particle of refinement level l stands for 2^(-Dim l) of it.
  double particle_measure = 0.0;
  std::vector<std::uint8_t> solid_level;  // each solid's refinement level, by id (0: dp)
  double loaded_width_m = 0.0;     // lattice width (or disc diameter) under the platens
  double loaded_height_m = 0.0;    // initial platen gap less one row spacing: the lattice height
  // The lattice thickness under the platens in 3-D; 1 m in 2-D, whose forces are per metre
  // of thickness. Axial stress = platen force / (loaded_width_m loaded_depth_m).
  double loaded_depth_m = 1.0;
  // Multiplies the solver's forces and energies into the specimen's: specimen.thickness_m
  // in 2-D, 1 in 3-D (the solver's sums are then the whole specimen's).
  double specimen_totals_per_solver_total = 1.0;
  std::vector<int> removed_by_flaw;  // lattice sites each flaw removed
  PlatenFace platen_face;            // flat platens, or the curved jaws' geometry
  // With [[refinement]]: the interfaces' gradient offsets (RF1) solved for the whole specimen.
  GradientOffsetReport gradient_offsets;
};

template <int Dim>
struct Specimen : SpecimenLayout {
  // The particles built (all, or one process's block of ids), in id order: solids first,
  // then platen particles.
  Particles<Kokkos::HostSpace, Dim> particles;
};

// Solids are numbered first, in lattice order; that numbering is the particle identity
// that keys the random flaws (in 3-D layer by layer, from the back face z < 0). Builds the
// particles of ids row_block(particles_total, part, parts) only (every one by default),
// so that each of many processes holds no more than its share; the layout is the whole
// specimen's on every part.
template <int Dim>
Specimen<Dim> build_specimen(const CaseConfig& config, int part = 0, int parts = 1);

// The volume one particle of refinement level `level` stands for, m^3 (the Weibull flaw
// volume, physics.md 3.3): in 2-D its area times specimen.thickness_m.
template <int Dim>
double particle_volume_m3(const CaseConfig& config, const SpecimenLayout& layout, int level = 0) {
  static_assert(Dim == 2 || Dim == 3, "specimens are 2-D or 3-D");
  const double measure = std::ldexp(layout.particle_measure, -Dim * level);
  return Dim == 2 ? measure * config.specimen.thickness_m : measure;
}

// The solids' volume, m^3: each level's particle count times its particles' volume.
template <int Dim>
double solids_volume_m3(const CaseConfig& config, const SpecimenLayout& layout) {
  if (static_cast<int>(layout.solid_level.size()) != layout.solids)
    throw std::logic_error("specimen: solid_level must hold one level per solid");
  constexpr int levels = 4;  // refinement levels 0 .. 3
  long count[levels] = {};
  for (std::uint8_t level : layout.solid_level) ++count[level];
  double volume = 0.0;
  for (int l = 0; l < levels; ++l)
    if (count[l] > 0) volume += count[l] * particle_volume_m3<Dim>(config, layout, l);
  return volume;
}

}  // namespace sphfrac
