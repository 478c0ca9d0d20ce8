#pragma once
// SPH numerical parameters (physics.md 3.1). Plain data, captured by value in kernels.
#include "sph/smoothing_kernels.hpp"

namespace sphfrac {

struct SphNumerics {
  KernelKind kernel = KernelKind::cubic_spline;
  double reference_spacing_m = 0.5e-3;  // initial lattice spacing dp (R42 reference)
  double viscosity_alpha = 1.0;         // alpha_Pi (R43)
  double viscosity_beta = 1.0;          // beta_Pi (R43)
  double viscosity_eta2_factor = 0.01;  // eta^2 = factor * h_ab^2 (R43)
  double art_stress_epsilon = 0.3;      // Gray epsilon (R40); 0 switches it off
  int art_stress_exponent = 4;          // n in f_ab^n (R42)
  double cfl = 0.2;                     // C_cfl (R46)
  // Normalise the velocity gradient with B^-1, B = sum V_b (x_b - x_a) (x) grad W (Randles
  // & Libersky 1996), so linear velocity fields are differentiated exactly, also at free
  // surfaces. Off by default: the plain sum of R17 is the one that is energy-consistent
  // with the momentum equation R44; with the correction alone an undamped elastic block
  // gains energy (measured: x43 over 10^4 steps without viscosity).
  bool gradient_correction = false;
};

}  // namespace sphfrac
