#include "brazilian_disc.hpp"

#include <algorithm>
#include <cmath>

#include "outputs.hpp"

namespace sphfrac {
namespace {

// sigma_BTS = 2 F / (pi D t) from the axial stress F / (D t).
constexpr double brazilian_per_axial = 2.0 / M_PI;

}  // namespace

double flattened_disc_strength_factor(double half_flat_angle_rad) {
  const double a = half_flat_angle_rad, c = std::cos(a), sinc = std::sin(a) / a;
  const double root = 2.0 * c * c * c + c + sinc;
  return root * root / (8.0 * (c + sinc)) / sinc;
}

double contact_half_width(double top_force, double top_force_x2, double bottom_force, double bottom_force_x2) {
  const double top = top_force > 0.0 ? top_force_x2 / top_force : 0.0;
  const double bottom = bottom_force < 0.0 ? bottom_force_x2 / bottom_force : 0.0;
  return std::sqrt(std::max(top, 0.0)) + std::sqrt(std::max(bottom, 0.0));
}

BrazilianDisc::BrazilianDisc(const CaseConfig& config, const SpecimenLayout& specimen)
    : UniaxialCompression(config, specimen),
      flattened_(config.specimen.shape == SpecimenConfig::Shape::flattened_disc),
      radius_m_(0.5 * config.specimen.diameter_m),
      half_flat_angle_rad_(std::acos(std::min(1.0, specimen.loaded_height_m / config.specimen.diameter_m))) {
  constexpr int y = loading_axis<2>;
  // Each platen's sum F x^2 about the loading axis (its sum F is the uniaxial test's).
  auto second_moment = [&](Selection platen) {
    Measurement m;
    m.selection = platen;
    m.factors[0] = {Quantity::force, y};
    m.factors[1] = m.factors[2] = {Quantity::position, 0};
    m.factor_count = 3;
    return measure(m);
  };
  top_force_x2_ = second_moment(Selection::rigid_moving_down);
  bottom_force_x2_ = second_moment(Selection::rigid_moving_up);
  add_csv_multiple("brazilian_stress_Pa", ColumnFormat::scientific9, axial_stress_column(), brazilian_per_axial);
  contact_half_width_ = add_column("contact_half_width_m", ColumnFormat::scientific6);
}

void BrazilianDisc::observe(const MeasuredValues& values, const SolverClock& clock, double* row) const {
  UniaxialCompression::observe(values, clock, row);
  const double* v = values.value;
  row[contact_half_width_] = contact_half_width(v[top_force_], v[top_force_x2_], v[bottom_force_], v[bottom_force_x2_]);
}

SummaryFields BrazilianDisc::summary_fields(const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  const double bts = brazilian_per_axial * record.at_peak(axial_stress_column());
  fields.emplace_back("brazilian_tensile_strength_Pa", json_number(bts));
  const double half_width = record.at_peak(contact_half_width_);
  fields.emplace_back("contact_half_width_at_peak_m", json_number(half_width));
  fields.emplace_back("contact_arc_at_peak_deg",
                      json_number(2.0 * std::asin(std::min(1.0, half_width / radius_m_)) * 180.0 / M_PI));
  if (flattened_) {
    const double k = flattened_disc_strength_factor(half_flat_angle_rad_);
    fields.emplace_back("flat_angle_deg", json_number(2.0 * half_flat_angle_rad_ * 180.0 / M_PI));
    fields.emplace_back("flattened_disc_strength_factor", json_number(k));
    fields.emplace_back("flattened_disc_tensile_strength_Pa", json_number(k * bts));
  }
  return fields;
}

}  // namespace sphfrac
