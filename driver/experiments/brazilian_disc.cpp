#include "brazilian_disc.hpp"

#include <cmath>
#include <cstdio>

#include "outputs.hpp"

namespace sphfrac {
namespace {

// sigma_BTS = 2 F / (pi D t) from the axial stress F / (D t).
constexpr double brazilian_per_axial = 2.0 / M_PI;

}  // namespace

BrazilianDisc::BrazilianDisc(const CaseConfig& config, const Specimen& specimen)
    : diametral_compression_(config, specimen) {}

double BrazilianDisc::gauge_half_length_m() const { return diametral_compression_.gauge_half_length_m(); }

HistoryRow BrazilianDisc::observe(const Diagnostics& d, const SolverClock& clock) const {
  return diametral_compression_.observe(d, clock);
}

bool BrazilianDisc::track_peak(const HistoryRow& row, RunRecord& record) const {
  return diametral_compression_.track_peak(row, record);
}

const char* BrazilianDisc::stop_reason(const HistoryRow& row, const RunRecord& record) const {
  return diametral_compression_.stop_reason(row, record);
}

std::string BrazilianDisc::csv_header() const { return diametral_compression_.csv_header() + ",brazilian_stress_Pa"; }

std::string BrazilianDisc::csv_row(const HistoryRow& row) const {
  char column[64];
  std::snprintf(column, sizeof column, ",%.9e", brazilian_per_axial * row.axial_stress_Pa);
  return diametral_compression_.csv_row(row) + column;
}

std::vector<std::pair<std::string, std::string>> BrazilianDisc::summary_fields(const RunRecord& record) const {
  auto fields = diametral_compression_.apparent_modulus_fields(record);
  fields.emplace_back("brazilian_tensile_strength_Pa", json_number(brazilian_per_axial * record.peak_stress_Pa));
  return fields;
}

}  // namespace sphfrac
