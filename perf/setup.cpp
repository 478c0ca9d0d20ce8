#include "setup.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphfrac::bench {
namespace {

constexpr double axial_strain_rate_per_s = 10.0;
constexpr double overstress_factor = 1.05;
// Flaw thresholds at most this fraction of the strain the returned state keeps.
constexpr double flaw_threshold_margin = 0.5;
// One softening modulus and one local onset at every size: a case's crack band (R47) is
// refused at the coarse spacings of small benchmarks and in 3-D, and costs one multiply per
// particle either way; its nonlocal onset is refused where the spacing reaches the 3 mm radius
// (3-D at 10^4 particles), so the step timed here leaves the onset stage out.
const std::vector<std::string> kOneSofteningRule = {"material.shear_fracture_energy_J_m2=0",
                                                    "material.softening_modulus_Pa=1e9",
                                                    "material.softening_onset_averaging_radius_m=0"};

std::vector<std::string> bench_overrides(std::vector<std::string> overrides) {
  overrides.insert(overrides.end(), kOneSofteningRule.begin(), kOneSofteningRule.end());
  return overrides;
}

}  // namespace

template <int Dim>
BlockSetup<Dim> make_loaded_block(const std::string& case_path, long target_particles) {
  CaseConfig config = load_case(case_path, bench_overrides({"specimen.dimension=" + std::to_string(Dim)}));
  if (config.material.plasticity != MaterialConfig::Plasticity::drucker_prager ||
      config.material.damage != MaterialConfig::Damage::grady_kipp)
    throw std::invalid_argument(case_path + ": the benchmark needs Drucker-Prager and Grady-Kipp");
  const int side =
      std::max(8, static_cast<int>(std::lround(std::pow(static_cast<double>(target_particles), 1.0 / Dim))));
  int n = 1;
  for (int d = 0; d < Dim; ++d) n *= side;
  const double dp = config.specimen.particle_spacing_m;
  const double rho = config.material.density_kg_m3;
  const double centre = 0.5 * (side - 1) * dp;

  BlockSetup<Dim> setup;
  Specimen<Dim>& block = setup.block;
  block.solids = n;
  block.loaded_width_m = block.loaded_height_m = side * dp;
  if constexpr (Dim == 3) block.loaded_depth_m = side * dp;
  block.spacing_m = dp;
  block.particle_measure = std::pow(dp, Dim);
  block.finest_spacing_m = dp;
  block.solid_level.assign(n, 0);  // one spacing: no refinement
  block.particles = Particles<Kokkos::HostSpace, Dim>(n);
  auto& p = block.particles;
  for (int k = 0; k < n; ++k) {
    p.id(k) = k;
    p.kind(k) = kind_solid;
    for (int d = 0, rest = k; d < Dim; ++d, rest /= side) p.x(k, d) = (rest % side) * dp - centre;
    p.v(k, 0) = axial_strain_rate_per_s * p.x(k, 0);
    p.v(k, 1) = -axial_strain_rate_per_s * p.x(k, 1);
    p.rho(k) = rho;
    p.mass(k) = rho * block.particle_measure;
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

template <int Dim>
SpecimenSetup<Dim> make_flawed_specimen(const std::string& case_path, long target_particles) {
  const std::string dimension = "specimen.dimension=" + std::to_string(Dim);
  const CaseConfig base = load_case(case_path, bench_overrides({dimension}));
  const auto& s = base.specimen;
  const double area = is_disc(s.shape) ? M_PI * 0.25 * s.diameter_m * s.diameter_m
                                                             : s.width_m * s.height_m;
  const double measure = Dim == 3 ? area * s.thickness_m : area;
  char spacing[96];
  std::snprintf(spacing, sizeof spacing, "specimen.particle_spacing_m=%.9e",
                std::pow(measure / static_cast<double>(target_particles), 1.0 / Dim));
  const CaseConfig config = load_case(case_path, bench_overrides({dimension, spacing}));
  SpecimenSetup<Dim> setup;
  setup.specimen = build_specimen<Dim>(config);
  assign_weibull_flaws(config, setup.specimen);
  setup.config = make_solver_config(config, setup.specimen);
  setup.platen_speed_m_s = config.loading.platen_speed_m_s;
  return setup;
}

template BlockSetup<2> make_loaded_block<2>(const std::string&, long);
template BlockSetup<3> make_loaded_block<3>(const std::string&, long);
template SpecimenSetup<2> make_flawed_specimen<2>(const std::string&, long);
template SpecimenSetup<3> make_flawed_specimen<3>(const std::string&, long);

}  // namespace sphfrac::bench
