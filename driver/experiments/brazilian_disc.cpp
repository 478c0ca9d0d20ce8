#include "brazilian_disc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

BrazilianDisc::BrazilianDisc(const CaseConfig& config, const SpecimenLayout& specimen)
    : UniaxialCompression(config, specimen),
      flattened_(config.specimen.shape == SpecimenConfig::Shape::flattened_disc),
      radius_m_(0.5 * config.specimen.diameter_m),
      half_flat_angle_rad_(std::acos(std::min(1.0, specimen.loaded_height_m / config.specimen.diameter_m))) {}

std::string BrazilianDisc::csv_header() const {
  return UniaxialCompression::csv_header() + ",brazilian_stress_Pa,contact_half_width_m";
}

std::string BrazilianDisc::csv_row(const HistoryRow& row) const {
  char columns[64];
  std::snprintf(columns, sizeof columns, ",%.9e,%.6e", brazilian_per_axial * row.axial_stress_Pa,
                row.contact_half_width_m);
  return UniaxialCompression::csv_row(row) + columns;
}

std::vector<std::pair<std::string, std::string>> BrazilianDisc::summary_fields(const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  const double bts = brazilian_per_axial * record.peak_stress_Pa;
  fields.emplace_back("brazilian_tensile_strength_Pa", json_number(bts));
  const auto at_peak = std::find_if(record.history.begin(), record.history.end(),
                                    [&](const HistoryRow& row) { return row.step == record.peak_step; });
  const double half_width = at_peak == record.history.end() ? NAN : at_peak->contact_half_width_m;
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
