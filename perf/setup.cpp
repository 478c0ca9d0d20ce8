#include "setup.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sphfrac::bench {
namespace {

constexpr double axial_strain_rate_per_s = 10.0;
constexpr double overstress_factor = 1.05;
// Flaw thresholds at most this fraction of the strain the returned state keeps.
constexpr double flaw_threshold_margin = 0.5;

}  // namespace

BlockSetup make_loaded_block(const std::string& case_path, long target_particles) {
  CaseConfig config = load_case(case_path, {});
  if (config.material.plasticity != MaterialConfig::Plasticity::drucker_prager ||
      config.material.damage != MaterialConfig::Damage::grady_kipp)
    throw std::invalid_argument(case_path + ": the benchmark needs Drucker-Prager and Grady-Kipp");
  const int side = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target_particles)))));
  const int n = side * side;
  const double dp = config.specimen.particle_spacing_m;
  const double rho = config.material.density_kg_m3;
  const double centre = 0.5 * (side - 1) * dp;

  BlockSetup setup;
  Specimen<2>& block = setup.block;
  block.solids = n;
  block.loaded_width_m = block.loaded_height_m = side * dp;
  block.spacing_m = dp;
  block.particle_measure = dp * dp;
  block.particles = Particles<Kokkos::HostSpace, 2>(n);
  auto& p = block.particles;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const int k = j * side + i;
      p.id(k) = k;
      p.kind(k) = kind_solid;
      p.x(k, 0) = i * dp - centre;
      p.x(k, 1) = j * dp - centre;
      p.v(k, 0) = axial_strain_rate_per_s * p.x(k, 0);
      p.v(k, 1) = -axial_strain_rate_per_s * p.x(k, 1);
      p.rho(k) = rho;
      p.mass(k) = rho * dp * dp;
      p.h(k) = config.sph.h_over_dp * dp;
    }

  const DruckerPragerParams dp_params = make_solver_config(config, block).material.drucker_prager;
  setup.yield_strength_Pa = dp_params.kc_per_cohesion * dp_params.cohesion_Pa;
  // After the return, pure shear keeps sigma_1 = k_c. The last particle to receive a flaw
  // gets it near flaw number N ln N, at strain (sigma_t / E) (N ln N)^(1/m) (R32).
  const double m = config.material.weibull_m;
  const double flaws_to_cover = n * std::log(static_cast<double>(n));
  config.material.weibull_k_per_m3.reset();
  config.material.tensile_strength_Pa =
      flaw_threshold_margin * setup.yield_strength_Pa / std::pow(flaws_to_cover, 1.0 / m);
  assign_weibull_flaws(config, block);

  const double shear = overstress_factor * setup.yield_strength_Pa;
  for (int k = 0; k < n; ++k) {
    p.stress(k, 0) = shear;   // xx: lateral tension
    p.stress(k, 1) = -shear;  // yy: axial compression
  }
  setup.config = make_solver_config(config, block);
  return setup;
}

SpecimenSetup make_flawed_specimen(const std::string& case_path, long target_particles) {
  const CaseConfig base = load_case(case_path, {});
  const auto& s = base.specimen;
  const double area = s.shape == SpecimenConfig::Shape::disc ? M_PI * 0.25 * s.diameter_m * s.diameter_m
                                                             : s.width_m * s.height_m;
  char spacing[96];
  std::snprintf(spacing, sizeof spacing, "specimen.particle_spacing_m=%.9e",
                std::sqrt(area / static_cast<double>(target_particles)));
  const CaseConfig config = load_case(case_path, {spacing});
  SpecimenSetup setup;
  setup.specimen = build_specimen<2>(config);
  assign_weibull_flaws(config, setup.specimen);
  setup.config = make_solver_config(config, setup.specimen);
  setup.platen_speed_m_s = config.loading.platen_speed_m_s;
  return setup;
}

}  // namespace sphfrac::bench
