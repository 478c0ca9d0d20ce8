#pragma once
// What a run measures and reports, by kind of test. An experiment declares, once, in its
// constructor: the measurements the solver reduces on the history cadence
// (stages/measurements.hpp), its history columns (stored by name, checkpointed), the
// history.csv columns (stored ones, or multiples of them), the peak column, the progress
// line's columns, its stop rule and its summary fields. run_on steps the solver and keeps the
// cadences; the experiment turns the measured values into history rows. The case's
// [experiment] table picks it (make_experiment).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "case_config.hpp"
#include "run_record.hpp"
#include "specimen.hpp"
#include "stages/measurements.hpp"

namespace sphfrac {

// The solver's state at a history row besides its measured values.
struct SolverClock {
  double time_s = 0.0;
  long step = 0;
  double dt_s = 0.0;
  double platen_travel_per_speed_s = 0.0;  // Solver::platen_travel_per_speed(time_s)
};

enum class ColumnFormat { scientific9, fixed6, scientific6 };  // %.9e, %.6f, %.6e

// Why the test is over (nullptr: it goes on) and how far along its stop rule it is, 0 to 1
// (for the progress line's estimate of the time left).
struct StopState {
  const char* reason = nullptr;
  double fraction = 0.0;
};

using SummaryFields = std::vector<std::pair<std::string, std::string>>;  // JSON text by key

class Experiment {
 public:
  virtual ~Experiment() = default;

  const MeasurementList& measurements() const { return measurements_; }
  // An empty history with this experiment's columns (time_s first).
  History empty_history() const { return History(column_names_); }
  // The history row (columns in order) of the state the values were measured in.
  virtual void observe(const MeasuredValues& values, const SolverClock& clock, double* row) const = 0;
  // The column whose largest positive value is the peak; its value at a time is the stress
  // the crack analysis reports for a crack record then.
  int peak_column() const { return peak_column_; }
  // Moves record's peak to the last history row if that is a new peak; true then (the driver
  // keeps that state).
  bool track_peak(RunRecord& record) const;
  // The stop rule at the last history row (the case's run.stop_after_peak_fraction, and
  // whatever the experiment adds).
  virtual StopState stop_state(const RunRecord& record) const;

  // history.csv, whole: time_s, step, then the experiment's columns.
  std::string history_csv(const History& history) const;
  // The progress line's measured part at a history row ("strain = ...  stress = ... MPa").
  std::string progress_text(const History& history, size_t row) const;
  // A checkpoint's history in this experiment's columns (a checkpoint names its columns);
  // a CaseError naming the column if it lacks one.
  History adopt(const History& from_checkpoint) const;

  // summary.json's peak fields (after the run's own) and the experiment's fields (after the
  // strain rates). Every experiment writes peak_axial_stress_Pa and strain_at_peak (null
  // where it measures no compression), so scripts read any run's peak alike; the rest are
  // its own (the compression tests share theirs, the beam has its fracture fields).
  virtual SummaryFields peak_fields(const RunRecord& record) const = 0;
  virtual SummaryFields summary_fields(const RunRecord& record) const = 0;
  // The loading's nominal strain rate, its summary key and value, where it is not the
  // compression tests' axial one (both platens over the loaded height, 2 v / H).
  virtual std::optional<std::pair<std::string, double>> nominal_strain_rate() const { return std::nullopt; }

 protected:
  explicit Experiment(std::optional<double> stop_after_peak_fraction);
  // Declarations, in the constructor; each returns the index it gets.
  int measure(const Measurement& m) { return measurements_.add(m); }
  int add_column(const std::string& name, ColumnFormat format, bool in_csv = true);
  // A history.csv column that is a multiple of a history column (not stored itself).
  void add_csv_multiple(const std::string& name, ColumnFormat format, int column, double factor);
  void set_peak_column(int column) { peak_column_ = column; }
  void add_progress(const std::string& label, int column, double scale, const std::string& unit);
  // The post-peak stop of the case's run.stop_after_peak_fraction on the peak column.
  StopState post_peak_stop(const RunRecord& record) const;
  // The specimen's state, after the experiment's own columns: kinetic_energy_J of the solids
  // (the solver's times totals_per_solver_total: the thickness in 2-D), damaged_fraction,
  // plastic_fraction (of the solids with a tensile crack, with kappa^p > 0) and dt_s.
  void add_state_columns(double totals_per_solver_total);
  void observe_state(const MeasuredValues& values, const SolverClock& clock, double* row) const;

 private:
  struct CsvColumn {
    std::string name;
    ColumnFormat format;
    int column;
    double factor;
  };
  struct ProgressColumn {
    std::string label;
    int column;
    double scale;
    std::string unit;
  };
  MeasurementList measurements_;
  std::vector<std::string> column_names_;
  std::vector<CsvColumn> csv_columns_;
  std::vector<ProgressColumn> progress_;
  int peak_column_ = -1;
  std::optional<double> stop_after_peak_fraction_;
  struct StateColumns {
    int kinetic_energy, solids, cracked, plastic;                         // measurements
    int kinetic_energy_column, damaged_fraction, plastic_fraction, dt;  // history columns
    double totals_per_solver_total;
  };
  std::optional<StateColumns> state_;
};

// The experiment of the case: [experiment] kind, or by default the specimen's (a disc gets
// the Brazilian test, a rectangle the uniaxial compression test). CaseError for a kind it
// does not know, or one the specimen's shape does not suit.
std::unique_ptr<Experiment> make_experiment(const CaseConfig& config, const SpecimenLayout& specimen);

// Which sites of the two platens' rows the specimen builder keeps (x: a site's position
// across the loading axis; top: the upper platen's), and whether the lower platen stays at
// rest rather than moving up at the platen speed. By default: the loading strips of
// loading.platen_width_m, or the whole rows, both platens moving; an experiment may load
// the specimen otherwise (a beam on two supports under a pin).
struct PlatenSites {
  std::function<bool(double x, bool top)> keeps;
  bool bottom_at_rest = false;
};
PlatenSites platen_sites_of(const CaseConfig& config);

// An experiment's own [experiment] keys: each read once and checked against its range;
// finish() refuses keys nobody read. Errors (CaseError) name the key and the range.
class ExperimentKeys {
 public:
  explicit ExperimentKeys(const CaseConfig& config) : config_(config) {}
  // The key's value in [low, high], or the fallback; without a fallback the key is required.
  double number(const std::string& key, std::optional<double> fallback, double low, double high);
  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  const CaseConfig& config_;
  std::vector<std::string> read_;
};

}  // namespace sphfrac
