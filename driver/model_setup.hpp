#pragma once
// Maps a validated case onto the kernels' parameter structs and assigns the Weibull flaws.
#include "case_config.hpp"
#include "solver.hpp"
#include "specimen.hpp"

namespace sphfrac {

SolverConfig make_solver_config(const CaseConfig& config, const SpecimenLayout& specimen);

// (R31-R32) Benz-Asphaug flaws for the solid particles, keyed by seed and particle id
// (the specimen's rows may be one block of its ids: the same flaws as built whole).
// Returns the total flaw count of the whole specimen; does nothing (returns 0) when
// damage is off.
// Weibull k of the case (material.weibull_k_per_m3, or calibrated so that the weakest flaw of
// the specimen's volume total_volume_m3 opens at material.tensile_strength_Pa), per m^3.
double weibull_k_per_m3(const CaseConfig& config, double total_volume_m3);

template <int Dim>
long assign_weibull_flaws(const CaseConfig& config, Specimen<Dim>& specimen);

}  // namespace sphfrac
