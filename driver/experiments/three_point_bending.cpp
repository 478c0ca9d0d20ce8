#include "three_point_bending.hpp"

#include <cmath>
#include <limits>

#include "outputs.hpp"

namespace sphfrac {
namespace {

struct BeamKeys {
  double span_m, support_width_m, pin_width_m;
};

// The keys, checked against the beam: supports within its length, widths of at least a
// particle spacing.
BeamKeys beam_keys(const CaseConfig& config) {
  ExperimentKeys keys(config);
  const auto& s = config.specimen;
  const double dp = s.particle_spacing_m, length = s.width_m;
  BeamKeys b;
  b.support_width_m = keys.number("support_width_m", 2e-3, dp, 0.25 * length);
  b.pin_width_m = keys.number("pin_width_m", 2e-3, dp, 0.25 * length);
  b.span_m = keys.number("span_m", std::nullopt, 2.0 * s.height_m, length - b.support_width_m);
  keys.finish();
  return b;
}

// A sum of q (along axis) over the solids in a box of x and y.
Measurement in_box(Quantity q, int axis, double x_low, double x_high, double y_low, double y_high) {
  Measurement m = sum_of({q, axis});
  m.box_low[0] = x_low, m.box_high[0] = x_high;
  m.box_low[1] = y_low, m.box_high[1] = y_high;
  return m;
}

}  // namespace

double bending_geometry_factor(double x) {
  return 3.0 * std::sqrt(x) * (1.99 - x * (1.0 - x) * (2.15 - 3.93 * x + 2.7 * x * x)) /
         (2.0 * (1.0 + 2.0 * x) * std::pow(1.0 - x, 1.5));
}

// The sites within half a width of the pin's and each support's centre (to a millionth of a
// spacing: lattice sites at exactly that distance count).
PlatenSites ThreePointBending::platen_sites(const CaseConfig& config) {
  const BeamKeys b = beam_keys(config);
  const double slack = 1e-6 * config.specimen.particle_spacing_m;
  return {[b, slack](double x, bool top) {
            return top ? std::abs(x) <= 0.5 * b.pin_width_m + slack
                       : std::abs(std::abs(x) - 0.5 * b.span_m) <= 0.5 * b.support_width_m + slack;
          },
          true};
}

ThreePointBending::ThreePointBending(const CaseConfig& config, const SpecimenLayout& specimen)
    : Experiment(config.run.stop_after_peak_fraction),
      span_m_(beam_keys(config).span_m),
      depth_m_(config.specimen.height_m),
      thickness_m_(config.specimen.dimension == 3 ? specimen.loaded_depth_m : config.specimen.thickness_m),
      specimen_totals_per_solver_total_(specimen.specimen_totals_per_solver_total),
      pin_speed_m_s_(config.loading.platen_speed_m_s) {
  // The notch: the case's one flaw, vertical, centred, open to the lower face.
  const double dp = config.specimen.particle_spacing_m, bottom = -0.5 * depth_m_;
  const bool one_vertical = config.flaws.size() == 1 && config.flaws[0].angle_deg == 90.0 &&
                            std::abs(config.flaws[0].center_x_m) < 0.5 * dp;
  if (!one_vertical)
    throw CaseError(config.name + ": experiment.kind = \"three_point_bending\" needs its notch as the one [[flaws]] "
                    "entry, angle_deg = 90 and center_x_m = 0");
  const FlawConfig& notch = config.flaws[0];
  if (notch.center_y_m - 0.5 * notch.length_m > bottom + dp)
    throw CaseError(config.name + ": the notch (flaws[0]) must reach to within specimen.particle_spacing_m of the "
                    "beam's lower face (center_y_m - length_m / 2 <= -height_m / 2 + the spacing)");
  notch_depth_m_ = notch.center_y_m + 0.5 * notch.length_m - bottom;
  constexpr int y = loading_axis<2>;
  pin_force_ = measure(sum_of({Quantity::force, y}, Selection::rigid_moving_down));
  support_force_ = measure(sum_of({Quantity::force, y}, Selection::rigid_at_rest));
  // The crack mouth: the lowest row's solids within two spacings of either notch face.
  const double face = 0.5 * std::max(notch.aperture_m, 0.5 * dp), mouth_top = bottom + dp;
  constexpr double below = -std::numeric_limits<double>::infinity();
  mouth_left_u_ = measure(in_box(Quantity::displacement, 0, -face - 2.0 * dp, -face, below, mouth_top));
  mouth_left_n_ = measure(in_box(Quantity::one, 0, -face - 2.0 * dp, -face, below, mouth_top));
  mouth_right_u_ = measure(in_box(Quantity::displacement, 0, face, face + 2.0 * dp, below, mouth_top));
  mouth_right_n_ = measure(in_box(Quantity::one, 0, face, face + 2.0 * dp, below, mouth_top));
  // The yoke: the rows within 0.75 spacings of a quarter depth below the top face, at
  // mid-span and over each support (above the notch, and clear of the contacts).
  const double yoke_y = 0.25 * depth_m_, reach = 0.75 * dp;
  const double yoke_x[3] = {0.0, -0.5 * span_m_, 0.5 * span_m_};
  for (int k = 0; k < 3; ++k) {
    const double x0 = yoke_x[k] - reach, x1 = yoke_x[k] + reach, y0 = yoke_y - reach, y1 = yoke_y + reach;
    yoke_u_[k] = measure(in_box(Quantity::displacement, y, x0, x1, y0, y1));
    yoke_n_[k] = measure(in_box(Quantity::one, y, x0, x1, y0, y1));
  }

  displacement_ = add_column("load_point_displacement_m", ColumnFormat::scientific9);
  deflection_ = add_column("deflection_m", ColumnFormat::scientific9);
  load_ = add_column("load_N", ColumnFormat::scientific9);
  flexural_stress_ = add_column("flexural_stress_Pa", ColumnFormat::scientific9);
  mouth_opening_ = add_column("crack_mouth_opening_m", ColumnFormat::scientific9);
  add_state_columns(specimen_totals_per_solver_total_);
  // The flexural stress is the load's multiple: its peak is the peak load, and the crack
  // analysis reports it at each crack.
  set_peak_column(flexural_stress_);
  add_progress("deflection", deflection_, 1e3, "mm");
  add_progress("load", load_, 1.0, "N");
  add_progress("CMOD", mouth_opening_, 1e3, "mm");
}

void ThreePointBending::observe(const MeasuredValues& values, const SolverClock& clock, double* row) const {
  const double* v = values.value;
  row[0] = clock.time_s;
  row[displacement_] = pin_speed_m_s_ * clock.platen_travel_per_speed_s;  // the supports stay put
  auto mean_u = [&](int k) { return v[yoke_n_[k]] > 0.0 ? v[yoke_u_[k]] / v[yoke_n_[k]] : NAN; };
  row[deflection_] = 0.5 * (mean_u(1) + mean_u(2)) - mean_u(0);  // downward positive
  // The solid pushes the pin up and the supports down: the mean of the two reactions.
  const double load = 0.5 * (v[pin_force_] - v[support_force_]) * specimen_totals_per_solver_total_;
  row[load_] = load;
  // Beam theory's largest bending stress of the unnotched section, 3 P S / (2 B W^2).
  row[flexural_stress_] = 1.5 * load * span_m_ / (thickness_m_ * depth_m_ * depth_m_);
  const bool both_sides = v[mouth_left_n_] > 0.0 && v[mouth_right_n_] > 0.0;
  row[mouth_opening_] = both_sides ? v[mouth_right_u_] / v[mouth_right_n_] - v[mouth_left_u_] / v[mouth_left_n_] : NAN;
  observe_state(values, clock, row);
}

SummaryFields ThreePointBending::peak_fields(const RunRecord&) const {
  return {{"peak_axial_stress_Pa", "null"}, {"strain_at_peak", "null"}};
}

SummaryFields ThreePointBending::summary_fields(const RunRecord& record) const {
  const History& h = record.history;
  // (RILEM 50-FMC) The work of fracture: the area under the load-deflection curve to the end
  // of the test, over the ligament's area (no self-weight here); also under the load-point
  // displacement, which adds what the contacts' indentation dissipates.
  auto work_along = [&](int displacement) {
    double work = 0.0;
    for (size_t r = 1; r < h.rows(); ++r)
      work += 0.5 * (h.value(r, load_) + h.value(r - 1, load_)) * (h.value(r, displacement) - h.value(r - 1, displacement));
    return work;
  };
  const double work = work_along(deflection_), work_load_point = work_along(displacement_);
  const double ligament_area = (depth_m_ - notch_depth_m_) * thickness_m_;
  const double peak_load = record.at_peak(load_);
  const double last_load = h.empty() ? NAN : h.value(h.rows() - 1, load_);
  const double k_ic =
      peak_load * span_m_ / (thickness_m_ * std::pow(depth_m_, 1.5)) * bending_geometry_factor(notch_depth_m_ / depth_m_);
  return {{"peak_load_N", json_number(peak_load)},
          {"load_point_displacement_at_peak_m", json_number(record.at_peak(displacement_))},
          {"deflection_at_peak_m", json_number(record.at_peak(deflection_))},
          {"flexural_stress_at_peak_Pa", json_number(record.at_peak(flexural_stress_))},
          {"crack_mouth_opening_at_peak_m", json_number(record.at_peak(mouth_opening_))},
          {"final_load_over_peak", json_number(peak_load > 0.0 ? last_load / peak_load : NAN)},
          {"work_of_fracture_J", json_number(work)},
          {"work_of_fracture_load_point_J", json_number(work_load_point)},
          {"ligament_area_m2", json_number(ligament_area)},
          {"fracture_energy_J_m2", json_number(work / ligament_area)},
          {"fracture_toughness_Pa_sqrt_m", json_number(k_ic)},
          {"span_m", json_number(span_m_)},
          {"depth_m", json_number(depth_m_)},
          {"notch_depth_m", json_number(notch_depth_m_)},
          {"history_plot", "[\"deflection_m\", \"load_N\"]"}};
}

}  // namespace sphfrac
