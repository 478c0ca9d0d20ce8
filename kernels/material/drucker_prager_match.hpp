#pragma once
// The Drucker-Prager cone matched to Mohr-Coulomb (R24 and the 3-D cones) and the cohesion
// it gives for a UCS, in plain C++ without Kokkos: the case reader (driver/case_config.cpp,
// built without Kokkos) checks keys against the same numbers the solver uses.
#include <cmath>

#include "core/vocabulary.hpp"

namespace sphfrac {

struct DruckerPragerMatch {
  double alpha_phi;        // friction coefficient of F = sqrt(J2) + alpha_phi I1 - k_c
  double kc_per_cohesion;  // k_c / c
};

// Angle in radians. plane_strain: (R24) alpha = tan phi / sqrt(9 + 12 tan^2 phi), k_c/c =
// 3 / sqrt(9 + 12 tan^2 phi). outer: the cone through Mohr-Coulomb's compression meridian,
// alpha = 2 sin phi / (sqrt3 (3 - sin phi)), k_c/c = 6 cos phi / (sqrt3 (3 - sin phi)).
// inner: through the extension meridian, the same with 3 + sin phi.
inline DruckerPragerMatch drucker_prager_match(DruckerPragerCone cone, double friction_angle_rad) {
  if (cone == DruckerPragerCone::plane_strain) {
    const double tan_phi = std::tan(friction_angle_rad);
    const double root = std::sqrt(9.0 + 12.0 * tan_phi * tan_phi);
    return {tan_phi / root, 3.0 / root};
  }
  const double sin_phi = std::sin(friction_angle_rad), cos_phi = std::cos(friction_angle_rad);
  const double denominator = std::sqrt(3.0) * (cone == DruckerPragerCone::outer ? 3.0 - sin_phi : 3.0 + sin_phi);
  return {2.0 * sin_phi / denominator, 6.0 * cos_phi / denominator};
}

// The uniaxial compressive limit of a perfectly plastic cone with psi = 0 is k_c / d
// (physics.md 3.3): in plane strain (dimension 2) s_zz -> 0 in the flow and d = 1/2 -
// 3/2 alpha; with free lateral faces (dimension 3) d = 1/sqrt3 - alpha. d <= 0: the cone
// is too wide for that state to have a limit.
inline double uniaxial_limit_denominator(const DruckerPragerMatch& match, int dimension) {
  return dimension == 2 ? 0.5 - 1.5 * match.alpha_phi : 1.0 / std::sqrt(3.0) - match.alpha_phi;
}

// Cohesion whose uniaxial limit in the specimen's state equals the UCS (physics.md 3.3,
// psi = 0; needs uniaxial_limit_denominator > 0). phi = 30 deg, UCS = 34.5 MPa and the
// plane-strain cone in 2-D give 10.77 MPa; the outer cone in 3-D gives Mohr-Coulomb's
// c = UCS (1 - sin phi) / (2 cos phi).
inline double cohesion_from_ucs(double ucs_Pa, const DruckerPragerMatch& match, int dimension) {
  return ucs_Pa * uniaxial_limit_denominator(match, dimension) / match.kc_per_cohesion;
}

// (R47) Crack band (Bazant & Oh 1983): linear cohesion softening from c_0 to c_res over a band
// band_width_spacings particle sizes wide dissipates band_width dp A (c_0^2 - c_res^2) / (2 H)
// per unit band area (A = k_c / c of the cone); the softening modulus H that makes it the
// material's shear fracture energy G_II at particle size dp.
inline double crack_band_softening_modulus(const DruckerPragerMatch& match, double cohesion_Pa,
                                           double residual_cohesion_Pa, double fracture_energy_J_m2,
                                           double band_width_spacings, double particle_size_m) {
  const double cohesion_drop_Pa2 = cohesion_Pa * cohesion_Pa - residual_cohesion_Pa * residual_cohesion_Pa;
  return band_width_spacings * particle_size_m * match.kc_per_cohesion * cohesion_drop_Pa2 /
         (2.0 * fracture_energy_J_m2);
}

// (R47) The plateau's onset kappa_0 at which a band band_width_spacings particle sizes wide has
// slipped slip_m: kappa^p times the band's width is its slip.
inline double band_slip_onset(double slip_m, double band_width_spacings, double particle_size_m) {
  return slip_m / (band_width_spacings * particle_size_m);
}

}  // namespace sphfrac
