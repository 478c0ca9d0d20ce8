#pragma once
// Host-side particle sets of the suite, in 2-D or 3-D: a uniform block in a loaded DP+GK
// state for the per-stage benchmarks, and the flawed gypsum specimen of a case file (in 3-D
// its prism, the flaw through the thickness), resized to a target particle count.
#include <string>

#include "model_setup.hpp"
#include "specimen.hpp"

namespace sphfrac::bench {

template <int Dim>
struct BlockSetup {
  Specimen<Dim> block;  // square (cubic) lattice, no platens, no cuts
  SolverConfig config;
  double yield_strength_Pa = 0.0;  // k_c of the case's Drucker-Prager cone
};

template <int Dim>
struct SpecimenSetup {
  Specimen<Dim> specimen;
  SolverConfig config;
  double platen_speed_m_s = 0.0;
};

// A block of side^Dim particles (side = round(target^(1/Dim))) at the case's spacing and
// material, in a state that runs every material path: x-y pure shear (axial compression
// along y, equal lateral tension along x) 5 % beyond the yield surface, so each
// Drucker-Prager update returns to the cone, with Weibull flaws weak enough that the
// tension left after the return activates flaws in every particle; velocities give a
// uniform 10/s axial compression.
template <int Dim>
BlockSetup<Dim> make_loaded_block(const std::string& case_path, long target_particles);

// The case's specimen (flaws, platens; specimen.dimension = Dim) with
// specimen.particle_spacing_m set so the specimen holds about target_particles solid
// particles.
template <int Dim>
SpecimenSetup<Dim> make_flawed_specimen(const std::string& case_path, long target_particles);

}  // namespace sphfrac::bench
