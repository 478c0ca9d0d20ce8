#pragma once
// Drucker-Prager plasticity with non-associated flow (Bui et al. 2008), physics.md 2.5.
//
// Default integration: the implicit elastic-predictor / plastic-corrector (R28). It lands
// exactly on the yield surface in one closed-form step (F = 0 to round-off, no drift to
// correct), needs no "on the surface" tolerance to decide when to flow, returns along the
// flow direction also for psi != 0 (Bui's R29 scaling does not) and counts every plastic
// correction in kappa^p. Bui's explicit rate form (R26-R27 + R29) is kept selectable; the
// two agree as dt -> 0.
#include "core/tensor.hpp"
#include "core/vocabulary.hpp"
#include "material/drucker_prager_match.hpp"
#include "material/elastic.hpp"

#include <cmath>

namespace sphfrac {

// kappa^p of a break that never comes (no softening).
constexpr double kDpNoBreak = 1e300;

struct DruckerPragerParams {
  double alpha_phi = 0.0;        // R24 friction coefficient; must be > 0 (apex at k_c/alpha_phi)
  double kc_per_cohesion = 0.0;  // R24 k_c / c = 3 / sqrt(9 + 12 tan^2 phi)
  double cohesion_Pa = 0.0;      // intact cohesion c_0
  double sin_psi = 0.0;          // R25 dilatancy
  // Optional linear softening after an onset: c(kappa^p) = c_0 up to kappa_0, then
  // max(c_res, c_0 - H (kappa^p - kappa_0)); H = 0 is perfect plasticity (the default).
  // H kc_per_cohesion must stay below G.
  double softening_Pa = 0.0;
  double softening_onset = 0.0;  // kappa_0 (dimensionless)
  double residual_cohesion_Pa = 0.0;
  // (R47) crack band: when > 0, each particle softens with H = this x its smoothing length
  // h = (h/dp) dp, i.e. in proportion to its own size, and softening_Pa is not used.
  double softening_Pa_per_h_m = 0.0;
  // (R47) the plateau too: when > 0, kappa_0 = max(softening_onset, this / h), so a band reaches
  // the onset at the same slip whatever its particles' size, and never before softening_onset.
  double softening_onset_h_m = 0.0;
  // (R47, nonlocal onset) when > 0, a particle softens once the average of kappa^p over this radius
  // around it reaches softening_onset (stages/softening_onset.hpp), from the kappa^p it then has.
  double onset_averaging_radius_m = 0.0;
  DpIntegration integration = DpIntegration::implicit_return;

  // The parameters of a particle of smoothing length h: its crack-band H and onset (R47) if set.
  KOKKOS_INLINE_FUNCTION DruckerPragerParams at_smoothing_length(double h) const {
    DruckerPragerParams own = *this;
    if (softening_Pa_per_h_m > 0.0) own.softening_Pa = softening_Pa_per_h_m * h;
    if (softening_onset_h_m > 0.0) own.softening_onset = max_(softening_onset, softening_onset_h_m / h);
    return own;
  }
  // The parameters of a particle whose softening the onset stage marked at kappa^p = marked_onset
  // (0: not yet, a plateau without end), when the onset is nonlocal; else unchanged.
  KOKKOS_INLINE_FUNCTION DruckerPragerParams with_marked_onset(double marked_onset) const {
    DruckerPragerParams own = *this;
    if (onset_averaging_radius_m > 0.0) own.softening_onset = marked_onset > 0.0 ? marked_onset : kDpNoBreak;
    return own;
  }

  // kappa^p at which the cohesion reaches c_res (infinite without softening).
  KOKKOS_INLINE_FUNCTION double residual_kappa() const {
    return softening_Pa > 0.0 ? softening_onset + (cohesion_Pa - residual_cohesion_Pa) / softening_Pa
                              : kDpNoBreak;
  }

  // The cone matched to Mohr-Coulomb as `cone` says (drucker_prager_match.hpp); angles in
  // radians.
  static DruckerPragerParams matched(DruckerPragerCone cone, double friction_angle_rad, double cohesion,
                                     double dilatancy_angle_rad) {
    const DruckerPragerMatch match = drucker_prager_match(cone, friction_angle_rad);
    DruckerPragerParams p;
    p.alpha_phi = match.alpha_phi;
    p.kc_per_cohesion = match.kc_per_cohesion;
    p.cohesion_Pa = cohesion;
    p.sin_psi = std::sin(dilatancy_angle_rad);
    return p;
  }
  // (R24) the plane-strain match, the default.
  static DruckerPragerParams plane_strain(double friction_angle_rad, double cohesion, double dilatancy_angle_rad) {
    return matched(DruckerPragerCone::plane_strain, friction_angle_rad, cohesion, dilatancy_angle_rad);
  }
};

// (R23) F = sqrt(J2) + alpha_phi I1 - k_c; F < 0 is elastic.
KOKKOS_INLINE_FUNCTION double dp_yield_function(double alpha_phi, double k_c, const Sym3& stress) {
  return sqrt_(stress.j2()) + alpha_phi * stress.trace() - k_c;
}

// Current k_c: softened cohesion (optional) times cohesion_scale (1 - D when the damage
// coupling degrades cohesion, else 1).
KOKKOS_INLINE_FUNCTION double dp_yield_strength(const DruckerPragerParams& dp, double kappa,
                                                double cohesion_scale) {
  const double softened_by = kappa > dp.softening_onset ? kappa - dp.softening_onset : 0.0;
  const double c = dp.softening_Pa > 0.0
                       ? max_(dp.residual_cohesion_Pa, dp.cohesion_Pa - dp.softening_Pa * softened_by)
                       : dp.cohesion_Pa;
  return cohesion_scale * dp.kc_per_cohesion * c;
}

// -dk_c/dkappa just above kappa (0 before the onset and once c_res is reached).
KOKKOS_INLINE_FUNCTION double dp_softening_slope(const DruckerPragerParams& dp, double kappa,
                                                 double cohesion_scale) {
  const bool softening = kappa >= dp.softening_onset && kappa < dp.residual_kappa();
  return softening ? cohesion_scale * dp.kc_per_cohesion * dp.softening_Pa : 0.0;
}

// Delta lambda with F(trial) - stiffness Delta lambda - (k_c(kappa + Delta lambda) - k_c(kappa))
// = 0: k_c(kappa) is piecewise linear (flat, softening, flat at c_res), so walk its pieces
// from kappa until the root falls inside one.
KOKKOS_INLINE_FUNCTION double dp_plastic_increment(const DruckerPragerParams& dp, double stiffness,
                                                   double f_trial, double kappa,
                                                   double cohesion_scale) {
  const double piece_ends[3] = {dp.softening_onset, dp.residual_kappa(), kDpNoBreak};
  double dlambda = 0.0;
  double f = f_trial;  // F after dlambda
  for (const double piece_end : piece_ends) {
    if (kappa + dlambda >= piece_end) continue;  // kappa already past this break
    const double slope = dp_softening_slope(dp, kappa + dlambda, cohesion_scale);
    const double step = f / (stiffness - slope);
    if (kappa + dlambda + step <= piece_end) return dlambda + step;
    const double to_end = piece_end - (kappa + dlambda);
    f -= (stiffness - slope) * to_end;
    dlambda += to_end;
  }
  return dlambda;
}

// The cone's apex: s = 0, I1 = k_c / alpha_phi.
KOKKOS_INLINE_FUNCTION Sym3 dp_apex(double alpha_phi, double k_c) {
  return (k_c / (3.0 * alpha_phi)) * Sym3::identity();
}

// (R21) + (R22) elastic trial sigma^n + dt (Hooke rate + Jaumann terms at sigma^n).
KOKKOS_INLINE_FUNCTION Sym3 elastic_trial_stress(const ElasticModuli& m, const Sym3& stress,
                                                 const Sym3& strain_rate, const Spin& spin,
                                                 double dt) {
  return stress + dt * (hooke_rate(m, strain_rate) + jaumann_rotation_rate(stress, spin));
}

struct PlasticStep {
  Sym3 stress;
  double plastic_increment;  // (R30) increment of kappa^p: lambda_dot dt, or Delta lambda
};

// (R29) Bui's return: (a) tension cracking, shift the normal stresses so I1 = k_c/alpha_phi;
// (b) scale s by r = (k_c - alpha_phi I1)/sqrt(J2) at fixed I1. After (a), (b) has r = 0,
// so (a)+(b) is the apex itself. A state on or inside the surface is returned untouched.
KOKKOS_INLINE_FUNCTION Sym3 bui_return_mapping(const Sym3& stress, double alpha_phi, double k_c) {
  const double i1 = stress.trace();
  const double room = k_c - alpha_phi * i1;  // largest admissible sqrt(J2) at this I1
  if (room < 0.0) return dp_apex(alpha_phi, k_c);
  const Sym3 s = stress.deviator();
  const double sqrt_j2 = sqrt_(0.5 * s.ddot(s));
  if (sqrt_j2 <= room) return stress;
  return (room / sqrt_j2) * s + (i1 / 3.0) * Sym3::identity();
}

// (R28) plastic corrector for a trial stress: closed-form Delta lambda on the smooth cone
// (with piecewise-linear softening of k_c through kappa^p + Delta lambda), apex return when the
// deviator would reverse. The apex increment is sqrt(J2_trial)/G, the deviatoric plastic
// strain actually removed. A trial with F <= 0 is returned untouched.
KOKKOS_INLINE_FUNCTION PlasticStep dp_implicit_return(const DruckerPragerParams& dp,
                                                      const ElasticModuli& m, const Sym3& trial,
                                                      double kappa, double cohesion_scale) {
  const double alpha = dp.alpha_phi;
  const double alpha_psi = 3.0 * dp.sin_psi;
  const double f_trial = dp_yield_function(alpha, dp_yield_strength(dp, kappa, cohesion_scale), trial);
  if (f_trial <= 0.0) return PlasticStep{trial, 0.0};

  const double stiffness = m.shear_Pa + 9.0 * m.bulk_Pa * alpha * alpha_psi;
  const double dlambda = dp_plastic_increment(dp, stiffness, f_trial, kappa, cohesion_scale);

  const Sym3 s_trial = trial.deviator();
  const double sqrt_j2 = sqrt_(0.5 * s_trial.ddot(s_trial));
  const double deviator_factor = sqrt_j2 > 0.0 ? 1.0 - m.shear_Pa * dlambda / sqrt_j2 : 0.0;
  if (deviator_factor <= 0.0) {
    const double dlambda_apex = sqrt_j2 / m.shear_Pa;
    return PlasticStep{dp_apex(alpha, dp_yield_strength(dp, kappa + dlambda_apex, cohesion_scale)),
                       dlambda_apex};
  }
  const double i1 = trial.trace() - 9.0 * m.bulk_Pa * alpha_psi * dlambda;
  return PlasticStep{deviator_factor * s_trial + (i1 / 3.0) * Sym3::identity(), dlambda};
}

// A state with F >= -tol k_c counts as "on the surface" for R27 (R29 leaves F at round-off).
constexpr double kDpOnSurfaceTolerance = 1e-10;

// (R27) plastic multiplier rate at stress sigma^n; 0 unless on/over the surface and loading.
KOKKOS_INLINE_FUNCTION double bui_plastic_multiplier_rate(const DruckerPragerParams& dp,
                                                          const ElasticModuli& m,
                                                          const Sym3& stress,
                                                          const Sym3& strain_rate, double k_c,
                                                          double softening_slope) {
  const Sym3 s = stress.deviator();
  const double sqrt_j2 = sqrt_(0.5 * s.ddot(s));
  const double f = sqrt_j2 + dp.alpha_phi * stress.trace() - k_c;
  if (f < -kDpOnSurfaceTolerance * k_c || !(sqrt_j2 > 0.0)) return 0.0;
  const double loading = 3.0 * dp.alpha_phi * m.bulk_Pa * strain_rate.trace() +
                         (m.shear_Pa / sqrt_j2) * s.ddot(strain_rate);
  if (!(loading > 0.0)) return 0.0;
  return loading /
         (27.0 * dp.alpha_phi * m.bulk_Pa * dp.sin_psi + m.shear_Pa - softening_slope);
}

// Bui's explicit step: (R26) elastoplastic rate + (R22) Jaumann terms, forward Euler, then
// the (R29) return.
KOKKOS_INLINE_FUNCTION PlasticStep dp_bui_explicit_step(const DruckerPragerParams& dp,
                                                        const ElasticModuli& m,
                                                        const Sym3& stress,
                                                        const Sym3& strain_rate, const Spin& spin,
                                                        double dt, double kappa,
                                                        double cohesion_scale) {
  const double k_c = dp_yield_strength(dp, kappa, cohesion_scale);
  const double lambda_dot = bui_plastic_multiplier_rate(
      dp, m, stress, strain_rate, k_c, dp_softening_slope(dp, kappa, cohesion_scale));
  Sym3 rate = hooke_rate(m, strain_rate) + jaumann_rotation_rate(stress, spin);
  if (lambda_dot > 0.0) {
    const Sym3 s = stress.deviator();
    rate -= lambda_dot * ((m.shear_Pa / sqrt_(0.5 * s.ddot(s))) * s +
                          (9.0 * m.bulk_Pa * dp.sin_psi) * Sym3::identity());
  }
  const double dlambda = lambda_dot * dt;
  const double k_new = dp_yield_strength(dp, kappa + dlambda, cohesion_scale);
  return PlasticStep{bui_return_mapping(stress + dt * rate, dp.alpha_phi, k_new), dlambda};
}

// One Drucker-Prager stress update with the integration chosen in dp.
KOKKOS_INLINE_FUNCTION PlasticStep dp_step(const DruckerPragerParams& dp, const ElasticModuli& m,
                                           const Sym3& stress, const Sym3& strain_rate,
                                           const Spin& spin, double dt, double kappa,
                                           double cohesion_scale) {
  if (dp.integration == DpIntegration::bui_explicit)
    return dp_bui_explicit_step(dp, m, stress, strain_rate, spin, dt, kappa, cohesion_scale);
  return dp_implicit_return(dp, m, elastic_trial_stress(m, stress, strain_rate, spin, dt), kappa,
                            cohesion_scale);
}

}  // namespace sphfrac
