#include "brazilian_disc.hpp"

#include <cmath>
#include <cstdio>

#include "outputs.hpp"

namespace sphfrac {
namespace {

// sigma_BTS = 2 F / (pi D t) from the axial stress F / (D t).
constexpr double brazilian_per_axial = 2.0 / M_PI;

}  // namespace

std::string BrazilianDisc::csv_header() const { return UniaxialCompression::csv_header() + ",brazilian_stress_Pa"; }

std::string BrazilianDisc::csv_row(const HistoryRow& row) const {
  char column[64];
  std::snprintf(column, sizeof column, ",%.9e", brazilian_per_axial * row.axial_stress_Pa);
  return UniaxialCompression::csv_row(row) + column;
}

std::vector<std::pair<std::string, std::string>> BrazilianDisc::summary_fields(const RunRecord& record) const {
  auto fields = apparent_modulus_fields(record);
  fields.emplace_back("brazilian_tensile_strength_Pa", json_number(brazilian_per_axial * record.peak_stress_Pa));
  return fields;
}

}  // namespace sphfrac
