#pragma once
// Uniaxial compression between rigid platens closing along y: the axial stress from the
// platen forces, the platen and gauge strains, the peak, the stop rules of the case's
// [run] table (post-peak fraction, target strain) and the apparent modulus.
#include <optional>

#include "experiment.hpp"

namespace sphfrac {

class UniaxialCompression : public Experiment {
 public:
  UniaxialCompression(const CaseConfig& config, const SpecimenLayout& specimen);

  double gauge_half_length_m() const override;
  HistoryRow observe(const Diagnostics& d, const SolverClock& clock) const override;
  bool track_peak(const HistoryRow& row, RunRecord& record) const override;
  const char* stop_reason(const HistoryRow& row, const RunRecord& record) const override;
  std::string csv_header() const override;
  std::string csv_row(const HistoryRow& row) const override;
  // The apparent modulus fields; no Brazilian strength.
  std::vector<std::pair<std::string, std::string>> summary_fields(const RunRecord& record) const override;

  // apparent_modulus_Pa (gauge strain) and apparent_modulus_platen_Pa (platen strain).
  std::vector<std::pair<std::string, std::string>> apparent_modulus_fields(const RunRecord& record) const;

 private:
  double loaded_width_m_, loaded_height_m_, loaded_depth_m_, specimen_totals_per_solver_total_, platen_speed_m_s_;
  std::optional<double> target_axial_strain_, stop_after_peak_fraction_;
};

}  // namespace sphfrac
