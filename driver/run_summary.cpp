#include "run_summary.hpp"

#include <cmath>

#include "atomic_file.hpp"
#include "crack_analysis.hpp"
#include "material/grady_kipp.hpp"
#include "model_setup.hpp"
#include "outputs.hpp"

namespace sphfrac {
namespace {

// A history column's value at time t, interpolated.
double value_at_time(const History& history, int column, double t) {
  if (history.empty()) return NAN;
  for (size_t k = 1; k < history.rows(); ++k)
    if (history.time_s(k) >= t) {
      const double ta = history.time_s(k - 1), tb = history.time_s(k);
      const double a = history.value(k - 1, column), b = history.value(k, column);
      const double w = tb > ta ? (t - ta) / (tb - ta) : 1.0;
      return a + w * (b - a);
    }
  return history.value(history.rows() - 1, column);
}

// The open flaws' geometry (for pictures and analysis scripts).
std::string open_flaws_json(const std::vector<FlawConfig>& flaws) {
  std::string out = "[";
  for (size_t k = 0; k < flaws.size(); ++k) {
    const auto& f = flaws[k];
    out += (k ? ", " : "") + json_object({{"center_x_m", json_number(f.center_x_m)},
                                          {"center_y_m", json_number(f.center_y_m)},
                                          {"length_m", json_number(f.length_m)},
                                          {"aperture_m", json_number(f.aperture_m)},
                                          {"angle_deg", json_number(f.angle_deg)},
                                          {"shape", json_string(std::string(flaw_shape_name(f.shape)))},
                                          {"tip", json_string(std::string(flaw_tip_name(f.tip)))}});
  }
  return out + "]";
}

// summary.json's crack fields: the first tensile and shear crack, the counts by type and
// the first coalescence.
std::vector<std::pair<std::string, std::string>> crack_summary_fields(const CrackSet& cracks) {
  const Crack *first_tensile = nullptr, *first_shear = nullptr;
  int tensile = 0, shear = 0, mixed = 0;
  for (const auto& c : cracks.cracks) {
    (c.type == "tensile" ? tensile : c.type == "mixed" ? mixed : shear) += 1;
    const Crack*& first = c.type == "tensile" ? first_tensile : first_shear;
    if (!first) first = &c;
  }
  auto first_json = [](const Crack* c) { return c ? crack_json(*c) : std::string("null"); };
  return {
      {"first_tensile_crack", first_json(first_tensile)},
      {"first_shear_crack", first_json(first_shear)},
      {"cracks", json_object({{"tensile", std::to_string(tensile)},
                              {"shear", std::to_string(shear)},
                              {"mixed", std::to_string(mixed)},
                              {"links", std::to_string(cracks.links.size())}})},
      {"first_coalescence",
       cracks.coalescences.empty() ? "null" : coalescence_json(cracks.coalescences.front())},
  };
}

// The loading's nominal strain rate (the experiment's, or both platens' over the loaded
// height) and the Grady-Kipp transition rate of the specimen (R49: its loaded width, the
// static threshold of its volume), null without damage.
template <int Dim>
std::vector<std::pair<std::string, std::string>> strain_rate_fields(const CaseConfig& config,
                                                                    const SpecimenLayout& specimen,
                                                                    const Experiment& experiment) {
  const auto& m = config.material;
  std::string transition = "null";
  if (m.damage == Damage::grady_kipp) {
    const double volume = solids_volume_m3<Dim>(config, specimen);
    const double static_strain = std::pow(weibull_k_per_m3(config, volume) * volume, -1.0 / m.weibull_m);
    const double crack_speed = m.crack_speed_factor * ElasticModuli::from_young_poisson(m.young_modulus_Pa, m.poisson_ratio)
                                                          .p_wave_speed(m.density_kg_m3);
    transition = json_number(
        grady_kipp_transition_strain_rate(crack_speed, static_strain, specimen.loaded_width_m, m.weibull_m));
  }
  const auto rate = experiment.nominal_strain_rate().value_or(std::pair<std::string, double>{
      "axial_strain_rate_per_s", 2.0 * config.loading.platen_speed_m_s / specimen.loaded_height_m});
  return {{rate.first, json_number(rate.second)}, {"grady_kipp_transition_strain_rate_per_s", transition}};
}

}  // namespace

template <int Dim>
void write_run_summary(const std::string& folder, const CaseConfig& config, const SpecimenLayout& specimen,
                       const RunTally& tally, const RunRecord& record, const Experiment& experiment,
                       const SummaryFields& run_fields, const Particles<Kokkos::HostSpace, Dim>& cracked) {
  const int loading_stress = experiment.peak_column();
  const CrackSet cracks = find_cracks(crack_records(cracked, config.sph.h_over_dp), config.flaws, specimen.spacing_m, Dim,
                                      [&](double t) { return value_at_time(record.history, loading_stress, t); });
  write_text_atomically(folder + "/cracks.json", cracks_json(cracks));
  const long steps_run = tally.steps - tally.first_step;
  std::vector<std::pair<std::string, std::string>> fields = {
      {"case", json_string(config.name)},
      {"dimension", std::to_string(Dim)},
      {"backend", json_string(tally.backend)},
      {"threads", std::to_string(tally.threads)},
      {"particles", std::to_string(specimen.particles_total)},
      {"solid_particles", std::to_string(specimen.solids)},
      {"flaws", std::to_string(tally.weibull_flaws)},
      {"particle_spacing_m", json_number(specimen.spacing_m)},
      {"finest_particle_spacing_m", json_number(specimen.finest_spacing_m)},
      // (RF1) at the refinement interfaces: max |sum_b V_b grad_a W_ab| h_a without and with the offsets.
      {"gradient_offset_particles", std::to_string(specimen.gradient_offsets.unknowns)},
      {"interface_gradient_sum_plain", json_number(specimen.gradient_offsets.largest_before)},
      {"interface_gradient_sum_offset", json_number(specimen.gradient_offsets.largest_after)},
      {"loaded_width_m", json_number(specimen.loaded_width_m)},
      {"loaded_height_m", json_number(specimen.loaded_height_m)},
      {"loaded_depth_m", Dim == 3 ? json_number(specimen.loaded_depth_m) : "null"},
      {"open_flaws", open_flaws_json(config.flaws)},
      {"steps", std::to_string(tally.steps)},
      {"initial_time_step_s", json_number(tally.initial_dt_s)},
      {"wall_s", json_number(tally.wall_s)},
      {"steps_this_run", std::to_string(steps_run)},
      {"restarted_at_step", tally.restarted ? std::to_string(tally.first_step) : "null"},
      {"particle_steps_per_s", json_number(steps_run * double(specimen.particles_total) / tally.wall_s)},
      {"stop_reason", json_string(tally.stop_reason)},
  };
  for (const auto& more : {experiment.peak_fields(record), strain_rate_fields<Dim>(config, specimen, experiment),
                           experiment.summary_fields(record), run_fields})
    fields.insert(fields.end(), more.begin(), more.end());
  const auto crack_fields = crack_summary_fields(cracks);
  fields.insert(fields.end(), crack_fields.begin(), crack_fields.end());
  write_text_atomically(folder + "/summary.json", json_object(fields) + "\n");
}

template void write_run_summary<2>(const std::string&, const CaseConfig&, const SpecimenLayout&, const RunTally&,
                                   const RunRecord&, const Experiment&, const SummaryFields&,
                                   const Particles<Kokkos::HostSpace, 2>&);
template void write_run_summary<3>(const std::string&, const CaseConfig&, const SpecimenLayout&, const RunTally&,
                                   const RunRecord&, const Experiment&, const SummaryFields&,
                                   const Particles<Kokkos::HostSpace, 3>&);

}  // namespace sphfrac
