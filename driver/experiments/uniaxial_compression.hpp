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

  void observe(const MeasuredValues& values, const SolverClock& clock, double* row) const override;
  StopState stop_state(const RunRecord& record) const override;
  // The peak axial stress and the platen strain at it.
  SummaryFields peak_fields(const RunRecord& record) const override;
  // The apparent modulus fields; no Brazilian strength.
  SummaryFields summary_fields(const RunRecord& record) const override;

 protected:
  // apparent_modulus_Pa (gauge strain) and apparent_modulus_platen_Pa (platen strain).
  SummaryFields apparent_modulus_fields(const RunRecord& record) const;
  int axial_stress_column() const { return axial_stress_; }
  int top_force_, bottom_force_;  // measurements: each platen's loading-axis force

 private:
  double loaded_width_m_, loaded_height_m_, loaded_depth_m_, specimen_totals_per_solver_total_, platen_speed_m_s_;
  std::optional<double> target_axial_strain_;
  // Measurements.
  int gauge_n_, gauge_y_, gauge_yy_, gauge_u_, gauge_yu_;
  // History columns.
  int axial_strain_, gauge_axial_strain_, axial_stress_, platen_force_;
};

}  // namespace sphfrac
