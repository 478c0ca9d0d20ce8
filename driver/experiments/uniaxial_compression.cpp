#include "uniaxial_compression.hpp"

#include <cmath>
#include <cstdio>

#include "outputs.hpp"

namespace sphfrac {
namespace {

// Apparent modulus: least-squares slope of stress against strain over the rising branch
// between 10% and 50% of the peak (a fit, not a two-point secant, so residual stress-wave
// ringing averages out). NaN with fewer than three rows there.
double apparent_modulus(const RunRecord& record, double HistoryRow::*strain) {
  const double peak_stress = record.peak_stress_Pa;
  double n = 0, se = 0, ss = 0, see = 0, ses = 0;
  for (const auto& r : record.history) {
    if (r.axial_strain > record.strain_at_peak) break;
    if (r.axial_stress_Pa < 0.1 * peak_stress || r.axial_stress_Pa > 0.5 * peak_stress) continue;
    n += 1;
    se += r.*strain;
    ss += r.axial_stress_Pa;
    see += r.*strain * r.*strain;
    ses += r.*strain * r.axial_stress_Pa;
  }
  return n >= 3 && n * see - se * se > 0.0 ? (n * ses - se * ss) / (n * see - se * se) : NAN;
}

}  // namespace

UniaxialCompression::UniaxialCompression(const CaseConfig& config, const SpecimenLayout& specimen)
    : loaded_width_m_(specimen.loaded_width_m),
      loaded_height_m_(specimen.loaded_height_m),
      loaded_depth_m_(specimen.loaded_depth_m),
      specimen_totals_per_solver_total_(specimen.specimen_totals_per_solver_total),
      platen_speed_m_s_(config.loading.platen_speed_m_s),
      target_axial_strain_(config.run.target_axial_strain),
      stop_after_peak_fraction_(config.run.stop_after_peak_fraction) {}

// The specimen's central third, as strain gauges would measure.
double UniaxialCompression::gauge_half_length_m() const { return loaded_height_m_ / 6.0; }

HistoryRow UniaxialCompression::observe(const Diagnostics& d, const SolverClock& clock) const {
  HistoryRow row;
  row.time_s = clock.time_s;
  row.step = clock.step;
  // Both platens move, each at the platen speed.
  row.axial_strain = 2.0 * platen_speed_m_s_ * clock.platen_travel_per_speed_s / loaded_height_m_;
  row.gauge_axial_strain = d.gauge_strain();
  // Compression positive: the solid pushes the top platen up and the bottom one down.
  row.axial_stress_Pa = 0.5 * (d.top_platen_force - d.bottom_platen_force) / (loaded_width_m_ * loaded_depth_m_);
  row.platen_force_N = d.top_platen_force * specimen_totals_per_solver_total_;
  row.kinetic_energy_J = d.kinetic_energy * specimen_totals_per_solver_total_;
  row.damaged_fraction = d.solids ? double(d.cracked) / d.solids : 0.0;
  row.plastic_fraction = d.solids ? double(d.plastic) / d.solids : 0.0;
  row.dt_s = clock.dt_s;
  row.contact_half_width_m = d.contact_half_width();
  return row;
}

bool UniaxialCompression::track_peak(const HistoryRow& row, RunRecord& record) const {
  const bool new_peak = row.axial_stress_Pa > record.peak_stress_Pa;
  if (new_peak) {
    record.peak_stress_Pa = row.axial_stress_Pa;
    record.strain_at_peak = row.axial_strain;
    record.peak_time_s = row.time_s;
    record.peak_step = row.step;
  }
  return new_peak;
}

const char* UniaxialCompression::stop_reason(const HistoryRow& row, const RunRecord& record) const {
  if (target_axial_strain_ && row.axial_strain >= *target_axial_strain_) return "target axial strain reached";
  const double peak_stress = record.peak_stress_Pa;
  if (stop_after_peak_fraction_ && peak_stress > 0.0 && row.axial_strain > record.strain_at_peak &&
      row.axial_stress_Pa < *stop_after_peak_fraction_ * peak_stress)
    return "stress fell below the post-peak fraction";
  return nullptr;
}

std::string UniaxialCompression::csv_header() const {
  return "time_s,step,axial_strain,gauge_axial_strain,axial_stress_Pa,platen_force_N,kinetic_energy_J,"
         "damaged_fraction,plastic_fraction,dt_s";
}

std::string UniaxialCompression::csv_row(const HistoryRow& r) const {
  char line[512];
  std::snprintf(line, sizeof line, "%.9e,%ld,%.9e,%.9e,%.9e,%.9e,%.9e,%.6f,%.6f,%.6e", r.time_s, r.step,
                r.axial_strain, r.gauge_axial_strain, r.axial_stress_Pa, r.platen_force_N, r.kinetic_energy_J,
                r.damaged_fraction, r.plastic_fraction, r.dt_s);
  return line;
}

std::vector<std::pair<std::string, std::string>> UniaxialCompression::summary_fields(
    const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  fields.emplace_back("brazilian_tensile_strength_Pa", "null");
  return fields;
}

// The gauge strain is measured as strain gauges would; the platen strain also holds the
// platen-contact compliance.
std::vector<std::pair<std::string, std::string>> UniaxialCompression::apparent_modulus_fields(
    const RunRecord& record) const {
  return {{"apparent_modulus_Pa", json_number(apparent_modulus(record, &HistoryRow::gauge_axial_strain))},
          {"apparent_modulus_platen_Pa", json_number(apparent_modulus(record, &HistoryRow::axial_strain))}};
}

}  // namespace sphfrac
