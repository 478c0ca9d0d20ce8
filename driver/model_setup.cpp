#include "model_setup.hpp"

#include <cmath>

#include "material/weibull_flaws.hpp"

namespace sphfrac {
namespace {

constexpr double degree = M_PI / 180.0;

MaterialModel make_material(const CaseConfig& config) {
  const auto& m = config.material;
  MaterialModel model;
  model.elastic = ElasticModuli::from_young_poisson(m.young_modulus_Pa, m.poisson_ratio);
  model.density0_kg_m3 = m.density_kg_m3;
  model.plasticity = m.plasticity;
  if (m.plasticity == Plasticity::drucker_prager) {
    const double phi = m.friction_angle_deg * degree;
    const int dimension = config.specimen.dimension;
    const DruckerPragerMatch match = drucker_prager_match(m.drucker_prager_cone, phi);
    const double cohesion = m.cohesion_Pa ? *m.cohesion_Pa : cohesion_from_ucs(*m.ucs_Pa, match, dimension);
    model.drucker_prager =
        DruckerPragerParams::matched(m.drucker_prager_cone, phi, cohesion, m.dilatancy_angle_deg * degree);
    model.drucker_prager.softening_Pa = m.softening_modulus_Pa;
    if (m.shear_fracture_energy_J_m2 > 0.0) {  // (R47) H per unit particle size, handed over per unit h
      const double per_spacing_Pa_m = crack_band_softening_modulus(
          match, cohesion, m.residual_cohesion_Pa, m.shear_fracture_energy_J_m2, m.shear_band_width_spacings, 1.0);
      model.drucker_prager.softening_Pa_per_h_m = per_spacing_Pa_m / config.sph.h_over_dp;
    }
    model.drucker_prager.softening_onset = m.softening_onset_plastic_multiplier;
    if (m.softening_onset_slip_m > 0.0) {  // (R47) kappa_0 = slip / (beta dp), handed over per unit h
      // (slip h/dp) / beta, rounded as before: kappa_0 = 0.01 exactly at 1 mm, the floor's value.
      model.drucker_prager.softening_onset_h_m =
          band_slip_onset(m.softening_onset_slip_m * config.sph.h_over_dp, m.shear_band_width_spacings, 1.0);
    }
    model.drucker_prager.onset_averaging_radius_m = m.softening_onset_averaging_radius_m;
    model.drucker_prager.residual_cohesion_Pa = m.residual_cohesion_Pa;
    model.drucker_prager.integration = m.dp_integration;
  }
  model.damage = m.damage;
  if (m.damage == Damage::grady_kipp) {
    model.gk.weibull_m = m.weibull_m;
    model.gk.crack_speed_factor = m.crack_speed_factor;
    model.gk.growth_length_factor = m.growth_length == MaterialConfig::GrowthLength::h ? 1.0 : 2.0;
    model.gk.root_exponent =
        m.damage_exponent == MaterialConfig::DamageExponent::dimension_root ? config.specimen.dimension : 3;
  }
  model.coupling = m.coupling;
  model.degrade_cohesion = m.degrade_cohesion;
  return model;
}

}  // namespace

SolverConfig make_solver_config(const CaseConfig& config, const SpecimenLayout& specimen) {
  SolverConfig c;
  const auto& s = config.sph;
  const double spacing_m = config.specimen.particle_spacing_m;
  c.numerics.kernel = s.kernel;
  c.numerics.spacing_over_h = 1.0 / s.h_over_dp;
  c.numerics.viscosity_alpha = s.viscosity_alpha;
  c.numerics.viscosity_beta = s.viscosity_beta;
  c.numerics.viscosity_eta2_factor = s.viscosity_eta2_factor;
  c.numerics.art_stress_epsilon = s.artificial_stress_epsilon;
  c.numerics.art_stress_exponent = s.artificial_stress_exponent;
  c.numerics.cfl = s.cfl;
  c.numerics.gradient_correction = s.gradient_correction;
  c.numerics.gradient_offsets = !config.refinements.empty() && s.gradient_offsets;  // (RF1), solved with the specimen
  c.material = make_material(config);
  c.skin_m = s.skin_over_h * s.h_over_dp * spacing_m;
  c.contact = config.loading.contact;
  c.platen_face = specimen.platen_face;
  c.cuts = specimen.cuts;
  c.cut_frame = s.flaw_cut == SphConfig::FlawCut::current ? CutFrame::current : CutFrame::reference;
  c.platen_ramp_time_s = config.loading.ramp_time_s;
  return c;
}

double weibull_k_per_m3(const CaseConfig& config, double total_volume_m3) {
  const auto& m = config.material;
  return m.weibull_k_per_m3 ? *m.weibull_k_per_m3
                            : weibull_k_from_strength(*m.tensile_strength_Pa, m.young_modulus_Pa, m.weibull_m,
                                                      total_volume_m3);
}

template <int Dim>
long assign_weibull_flaws(const CaseConfig& config, Specimen<Dim>& specimen) {
  const auto& m = config.material;
  if (m.damage != Damage::grady_kipp) return 0;
  // Volumes in m^3, so k is per m^3 as in physics.md 3.3; k is the specimen's (calibrated on
  // its volume), the draw gives each particle its own volume (R32, its level's) or V_ref (R48).
  auto& p = specimen.particles;
  const double k = weibull_k_per_m3(config, solids_volume_m3<Dim>(config, specimen));
  std::vector<double> volume_by_id(specimen.solids);
  for (int id = 0; id < specimen.solids; ++id)
    volume_by_id[id] =
        m.flaw_reference_volume_m3.value_or(particle_volume_m3<Dim>(config, specimen, specimen.solid_level[id]));
  const FlawAssignment flaws = assign_flaws(volume_by_id, m.weibull_m, k, m.seed);
  for (int i = 0; i < p.n_owned; ++i) {  // the solids among the rows built here (ids below solids)
    if (p.id(i) >= specimen.solids) continue;
    const FlawTriple& t = flaws.per_particle[p.id(i)];
    p.flaw_eps_min(i) = t.flaw_eps_min;
    p.flaw_eps_max(i) = t.flaw_eps_max;
    p.flaw_count(i) = t.flaw_count;
  }
  return static_cast<long>(flaws.total_flaws);
}

template long assign_weibull_flaws<2>(const CaseConfig&, Specimen<2>&);
template long assign_weibull_flaws<3>(const CaseConfig&, Specimen<3>&);

}  // namespace sphfrac
