#pragma once
// SPH numerical parameters (physics.md 3.1). Plain data, captured by value in kernels.
#include "sph/smoothing_kernels.hpp"

namespace sphfrac {

struct SphNumerics {
  KernelKind kernel = KernelKind::cubic_spline;
  // dp / h of every particle (h = 1.3 dp of its own spacing): R42's reference spacing of a
  // pair is h_ab times this, the lattice spacing when h is uniform.
  double spacing_over_h = 1.0 / 1.3;
  double viscosity_alpha = 1.0;         // alpha_Pi (R43)
  double viscosity_beta = 1.0;          // beta_Pi (R43)
  double viscosity_eta2_factor = 0.01;  // eta^2 = factor * h_ab^2 (R43)
  // Gray epsilon (R40); 0 switches it off, the default: R is not derived from a potential
  // and, where stresses oscillate through zero, its tensile-only term pumps energy into
  // the lattice's short waves (an undamped block gains x15 in 2000 steps at 0.3,
  // tests/sph/test_elastic_solid.cpp). The viscosity then has to remove it, and the noise
  // left breaks the specimens earlier the slower they are loaded (0.3 was PySPH's value).
  double art_stress_epsilon = 0.0;
  int art_stress_exponent = 4;          // n in f_ab^n (R42)
  double cfl = 0.2;                     // C_cfl (R46)
  // Normalise the velocity gradient with B^-1, B = sum V_b (x_b - x_a) (x) grad W (Randles
  // & Libersky 1996), so linear velocity fields are differentiated exactly, also at free
  // surfaces. Off by default: the plain sum of R17 is the one that is energy-consistent
  // with the momentum equation R44; with the correction alone an undamped elastic block
  // gains energy (measured: x43 over 10^4 steps without viscosity).
  bool gradient_correction = false;
  // The pair gradient carries the offsets of the refinement interfaces, grad_a W_ab +
  // (c_a - c_b) W_ab (RF1, docs/refinement.md; the set-up solves c), and a particle with a
  // neighbour of another h takes the corrected velocity gradient (RF2) and the momentum's
  // difference form (RF3). Off: the plain gradient.
  bool gradient_offsets = false;
  // > 0: every particle has this smoothing length (the solver detects it), so pair loops
  // skip h_ab = (h_a + h_b)/2 and its divisions. 0: per-pair h_ab.
  double uniform_smoothing_length_m = 0.0;
};

// The smoothing length of a pair and what the pair loops derive from it.
struct PairScale {
  double h, inv_h, support2;  // h_ab, 1/h_ab, (support h_ab)^2
};

// Precomputed once per kernel launch when h is uniform; per pair otherwise.
template <class Kernel>
struct PairScaleSource {
  PairScale uniform{0.0, 0.0, 0.0};
  explicit PairScaleSource(double uniform_h) {
    if (uniform_h > 0.0)
      uniform = {uniform_h, 1.0 / uniform_h, Kernel::support * Kernel::support * uniform_h * uniform_h};
  }
  // Per-pair scale from the two smoothing lengths (callers use `uniform` when it is set,
  // which also spares reading h).
  KOKKOS_INLINE_FUNCTION PairScale operator()(double h_a_of_pair, double h_b_of_pair) const {
    const double h = 0.5 * (h_a_of_pair + h_b_of_pair);
    return {h, 1.0 / h, Kernel::support * Kernel::support * h * h};
  }
  KOKKOS_INLINE_FUNCTION bool is_uniform() const { return uniform.h > 0.0; }
};

}  // namespace sphfrac
