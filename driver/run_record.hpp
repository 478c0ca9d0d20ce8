#pragma once
// What the driver records of a run besides the solver state: the history rows, the
// snapshots written so far and the peak. Checkpoints carry it, so a restarted run writes
// the same history, XDMF and summary as an uninterrupted one.
#include <utility>
#include <vector>

#include "outputs.hpp"

namespace sphfrac {

struct HistoryRow {
  double time_s = 0, axial_strain = 0, gauge_axial_strain = 0, axial_stress_Pa = 0, platen_force_N = 0;
  double kinetic_energy_J = 0, damaged_fraction = 0, plastic_fraction = 0, dt_s = 0;
  double contact_half_width_m = 0;  // the platens' contact, Diagnostics::contact_half_width
  long step = 0;
};

// The real-valued history columns, by name (checkpoints store one dataset per column).
inline const std::vector<std::pair<const char*, double HistoryRow::*>>& history_columns() {
  static const std::vector<std::pair<const char*, double HistoryRow::*>> columns = {
      {"time_s", &HistoryRow::time_s},
      {"axial_strain", &HistoryRow::axial_strain},
      {"gauge_axial_strain", &HistoryRow::gauge_axial_strain},
      {"axial_stress_Pa", &HistoryRow::axial_stress_Pa},
      {"platen_force_N", &HistoryRow::platen_force_N},
      {"kinetic_energy_J", &HistoryRow::kinetic_energy_J},
      {"damaged_fraction", &HistoryRow::damaged_fraction},
      {"plastic_fraction", &HistoryRow::plastic_fraction},
      {"dt_s", &HistoryRow::dt_s},
      {"contact_half_width_m", &HistoryRow::contact_half_width_m}};
  return columns;
}

struct RunRecord {
  std::vector<HistoryRow> history;
  std::vector<SnapshotInfo> snapshots;
  double peak_stress_Pa = 0.0, strain_at_peak = 0.0, peak_time_s = 0.0;
  long peak_step = 0;
};

}  // namespace sphfrac
