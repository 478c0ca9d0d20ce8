#pragma once
// What a run measures and reports, by kind of test. run_on steps the solver and keeps the
// cadences; its experiment turns the solver's diagnostics into history rows, tracks the
// peak, says when the test is over and formats its history columns and summary fields.
// The case's specimen shape picks the experiment (make_experiment).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "case_config.hpp"
#include "run_record.hpp"
#include "specimen.hpp"
#include "stages/diagnostics.hpp"

namespace sphfrac {

// The solver's state at a history row besides its Diagnostics.
struct SolverClock {
  double time_s = 0.0;
  long step = 0;
  double dt_s = 0.0;
  double platen_travel_per_speed_s = 0.0;  // Solver::platen_travel_per_speed(time_s)
};

class Experiment {
 public:
  virtual ~Experiment() = default;

  // Half the strain gauge's length about the specimen centre, for Solver::diagnostics.
  virtual double gauge_half_length_m() const = 0;
  // The history row of the state the diagnostics were taken of.
  virtual HistoryRow observe(const Diagnostics& d, const SolverClock& clock) const = 0;
  // Moves record's peak to row if it is a new peak; true then (the driver keeps that state).
  virtual bool track_peak(const HistoryRow& row, RunRecord& record) const = 0;
  // Why the test is over at row (the last of record.history); nullptr: it goes on.
  virtual const char* stop_reason(const HistoryRow& row, const RunRecord& record) const = 0;

  // history.csv: the header and one row, without the line end.
  virtual std::string csv_header() const = 0;
  virtual std::string csv_row(const HistoryRow& row) const = 0;
  // Its summary.json fields (JSON text by key). Every summary has the same keys, null where
  // an experiment does not measure one, so scripts read any run's summary alike.
  virtual std::vector<std::pair<std::string, std::string>> summary_fields(const RunRecord& record) const = 0;
};

// A disc gets the Brazilian test, a rectangle the uniaxial compression test.
std::unique_ptr<Experiment> make_experiment(const CaseConfig& config, const SpecimenLayout& specimen);

// The whole history.csv.
std::string history_csv(const Experiment& experiment, const std::vector<HistoryRow>& history);

}  // namespace sphfrac
