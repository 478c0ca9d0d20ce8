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
      half_flat_angle_rad_(std::acos(std::min(1.0, specimen.loaded_height_m / config.specimen.diameter_m))) {}

std::string BrazilianDisc::csv_header() const { return UniaxialCompression::csv_header() + ",brazilian_stress_Pa"; }

std::string BrazilianDisc::csv_row(const HistoryRow& row) const {
  char column[64];
  std::snprintf(column, sizeof column, ",%.9e", brazilian_per_axial * row.axial_stress_Pa);
  return UniaxialCompression::csv_row(row) + column;
}

std::vector<std::pair<std::string, std::string>> BrazilianDisc::summary_fields(const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  const double bts = brazilian_per_axial * record.peak_stress_Pa;
  fields.emplace_back("brazilian_tensile_strength_Pa", json_number(bts));
  if (flattened_) {
    const double k = flattened_disc_strength_factor(half_flat_angle_rad_);
    fields.emplace_back("flat_angle_deg", json_number(2.0 * half_flat_angle_rad_ * 180.0 / M_PI));
    fields.emplace_back("flattened_disc_strength_factor", json_number(k));
    fields.emplace_back("flattened_disc_tensile_strength_Pa", json_number(k * bts));
  }
  return fields;
}

}  // namespace sphfrac
