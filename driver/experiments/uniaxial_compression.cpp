#include "uniaxial_compression.hpp"

#include <algorithm>
#include <cmath>

#include "outputs.hpp"

namespace sphfrac {
namespace {

// Apparent modulus: least-squares slope of stress against strain over the rising branch
// between 10% and 50% of the peak (a fit, not a two-point secant, so residual stress-wave
// ringing averages out). NaN with fewer than three rows there.
double apparent_modulus(const RunRecord& record, int strain_column, int platen_strain_column, int stress_column) {
  const History& h = record.history;
  const double peak_stress = record.at_peak(stress_column), strain_at_peak = record.at_peak(platen_strain_column);
  double n = 0, se = 0, ss = 0, see = 0, ses = 0;
  for (size_t r = 0; r < h.rows(); ++r) {
    if (h.value(r, platen_strain_column) > strain_at_peak) break;
    const double stress = h.value(r, stress_column), strain = h.value(r, strain_column);
    if (stress < 0.1 * peak_stress || stress > 0.5 * peak_stress) continue;
    n += 1;
    se += strain;
    ss += stress;
    see += strain * strain;
    ses += strain * stress;
  }
  return n >= 3 && n * see - se * se > 0.0 ? (n * ses - se * ss) / (n * see - se * se) : NAN;
}

}  // namespace

UniaxialCompression::UniaxialCompression(const CaseConfig& config, const SpecimenLayout& specimen)
    : Experiment(config.run.stop_after_peak_fraction),
      loaded_width_m_(specimen.loaded_width_m),
      loaded_height_m_(specimen.loaded_height_m),
      loaded_depth_m_(specimen.loaded_depth_m),
      specimen_totals_per_solver_total_(specimen.specimen_totals_per_solver_total),
      platen_speed_m_s_(config.loading.platen_speed_m_s),
      target_axial_strain_(config.run.target_axial_strain) {
  ExperimentKeys(config).finish();  // it has no keys of its own
  constexpr int y = loading_axis<2>;  // y, in 2-D and 3-D alike
  const Factor force{Quantity::force, y}, y0{Quantity::initial_position, y}, u{Quantity::displacement, y};
  top_force_ = measure(sum_of(force, Selection::rigid_moving_down));
  bottom_force_ = measure(sum_of(force, Selection::rigid_moving_up));
  // Strain gauge: sums for the least-squares slope of loading-axis displacement against
  // initial position, over the solids of the specimen's central third (as strain gauges
  // would measure).
  Measurement gauge = sum_of({Quantity::one});
  gauge.box_low[y] = -loaded_height_m_ / 6.0;
  gauge.box_high[y] = loaded_height_m_ / 6.0;
  auto gauge_of = [&](Factor a, Factor b, int factors) {
    Measurement m = gauge;
    m.factors[0] = a, m.factors[1] = b;
    m.factor_count = factors;
    return measure(m);
  };
  gauge_n_ = gauge_of({Quantity::one}, {}, 1);
  gauge_y_ = gauge_of(y0, {}, 1);
  gauge_yy_ = gauge_of(y0, y0, 2);
  gauge_u_ = gauge_of(u, {}, 1);
  gauge_yu_ = gauge_of(y0, u, 2);

  axial_strain_ = add_column("axial_strain", ColumnFormat::scientific9);
  gauge_axial_strain_ = add_column("gauge_axial_strain", ColumnFormat::scientific9);
  axial_stress_ = add_column("axial_stress_Pa", ColumnFormat::scientific9);
  platen_force_ = add_column("platen_force_N", ColumnFormat::scientific9);
  add_state_columns(specimen_totals_per_solver_total_);
  set_peak_column(axial_stress_);
  add_progress("strain", axial_strain_, 1.0, "");
  add_progress("stress", axial_stress_, 1e-6, "MPa");
}

void UniaxialCompression::observe(const MeasuredValues& values, const SolverClock& clock, double* row) const {
  const double* v = values.value;
  row[0] = clock.time_s;
  // Both platens move, each at the platen speed.
  row[axial_strain_] = 2.0 * platen_speed_m_s_ * clock.platen_travel_per_speed_s / loaded_height_m_;
  // Axial strain over the gauge (compression positive); 0 without gauge particles.
  const double det = v[gauge_n_] * v[gauge_yy_] - v[gauge_y_] * v[gauge_y_];
  row[gauge_axial_strain_] =
      det > 0.0 ? (v[gauge_y_] * v[gauge_u_] - v[gauge_n_] * v[gauge_yu_]) / det : 0.0;
  // Compression positive: the solid pushes the top platen up and the bottom one down.
  row[axial_stress_] = 0.5 * (v[top_force_] - v[bottom_force_]) / (loaded_width_m_ * loaded_depth_m_);
  row[platen_force_] = v[top_force_] * specimen_totals_per_solver_total_;
  observe_state(values, clock, row);
}

StopState UniaxialCompression::stop_state(const RunRecord& record) const {
  StopState state = post_peak_stop(record);
  if (target_axial_strain_) {
    const double strain = record.history.value(record.history.rows() - 1, axial_strain_);
    if (strain >= *target_axial_strain_) return {"target axial strain reached", 1.0};
    state.fraction = std::max(state.fraction, strain / *target_axial_strain_);
  }
  return state;
}

SummaryFields UniaxialCompression::peak_fields(const RunRecord& record) const {
  return {{"peak_axial_stress_Pa", json_number(record.at_peak(axial_stress_))},
          {"strain_at_peak", json_number(record.at_peak(axial_strain_))}};
}

SummaryFields UniaxialCompression::summary_fields(const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  fields.emplace_back("brazilian_tensile_strength_Pa", "null");
  return fields;
}

// The gauge strain is measured as strain gauges would; the platen strain also holds the
// platen-contact compliance.
SummaryFields UniaxialCompression::apparent_modulus_fields(const RunRecord& record) const {
  return {{"apparent_modulus_Pa", json_number(apparent_modulus(record, gauge_axial_strain_, axial_strain_, axial_stress_))},
          {"apparent_modulus_platen_Pa",
           json_number(apparent_modulus(record, axial_strain_, axial_strain_, axial_stress_))}};
}

}  // namespace sphfrac
