#pragma once
// Host-side particle sets of the suite: a uniform 2-D block in a loaded DP+GK state for
// the per-stage benchmarks, and the flawed gypsum specimen of a case file, resized to a
// target particle count.
#include <string>

#include "model_setup.hpp"
#include "specimen.hpp"

namespace sphfrac::bench {

struct BlockSetup {
  Specimen<2> block;  // square lattice, no platens, no cuts
  SolverConfig config;
  double yield_strength_Pa = 0.0;  // k_c of the case's Drucker-Prager cone
};

struct SpecimenSetup {
  Specimen<2> specimen;
  SolverConfig config;
  double platen_speed_m_s = 0.0;
};

// A side x side block (side = round(sqrt(target))) at the case's spacing and material, in
// a state that runs every material path: in-plane pure shear (axial compression, equal
// lateral tension) 5 % beyond the yield surface, so each Drucker-Prager update returns to
// the cone, with Weibull flaws weak enough that the tension left after the return
// activates flaws in every particle; velocities give a uniform 10/s axial compression.
BlockSetup make_loaded_block(const std::string& case_path, long target_particles);

// The case's specimen (flaws, platens) with specimen.particle_spacing_m set so the
// specimen holds about target_particles solid particles.
SpecimenSetup make_flawed_specimen(const std::string& case_path, long target_particles);

}  // namespace sphfrac::bench
