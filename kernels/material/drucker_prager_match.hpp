#pragma once
// The plane-strain Mohr-Coulomb match of the Drucker-Prager cone (R24) and the cohesion it
// gives for a UCS, in plain C++ without Kokkos: the case reader (driver/case_config.cpp,
// built without Kokkos) checks keys against the same numbers the solver uses.
#include <cmath>

namespace sphfrac {

struct DruckerPragerMatch {
  double alpha_phi;        // R24 friction coefficient tan phi / sqrt(9 + 12 tan^2 phi)
  double kc_per_cohesion;  // R24 k_c / c = 3 / sqrt(9 + 12 tan^2 phi)
};

// (R24) angle in radians.
inline DruckerPragerMatch plane_strain_match(double friction_angle_rad) {
  const double tan_phi = std::tan(friction_angle_rad);
  const double root = std::sqrt(9.0 + 12.0 * tan_phi * tan_phi);
  return {tan_phi / root, 3.0 / root};
}

// Cohesion whose plane-strain uniaxial limit k_c / (0.5 - 1.5 alpha_phi) equals the UCS
// (physics.md 3.3, psi = 0). phi = 30 deg, UCS = 34.5 MPa gives 10.77 MPa.
inline double cohesion_from_ucs(double ucs_Pa, double friction_angle_rad) {
  const DruckerPragerMatch match = plane_strain_match(friction_angle_rad);
  return ucs_Pa * (0.5 - 1.5 * match.alpha_phi) / match.kc_per_cohesion;
}

}  // namespace sphfrac
