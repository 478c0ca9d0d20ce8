#pragma once
// What the driver records of a run besides the solver state: the history rows, the
// snapshots written so far and the peak. Checkpoints carry it, so a restarted run writes
// the same history, XDMF and summary as an uninterrupted one.
#include <string>
#include <vector>

#include "outputs.hpp"

namespace sphfrac {

// The history: one row per history step, real-valued columns by name (the experiment's;
// the first is always time_s) and each row's step.
class History {
 public:
  History() = default;
  explicit History(std::vector<std::string> columns) : columns_(std::move(columns)) {}

  const std::vector<std::string>& columns() const { return columns_; }
  // The column's index; -1 if the history has none of that name.
  int column(const std::string& name) const {
    for (size_t c = 0; c < columns_.size(); ++c)
      if (columns_[c] == name) return static_cast<int>(c);
    return -1;
  }
  size_t rows() const { return steps_.size(); }
  bool empty() const { return steps_.empty(); }
  long step(size_t row) const { return steps_[row]; }
  double value(size_t row, int column) const { return values_[row * columns_.size() + column]; }
  double time_s(size_t row) const { return value(row, 0); }
  // A row's values in column order.
  const double* row(size_t row) const { return values_.data() + row * columns_.size(); }

  // Appends a row of columns().size() values.
  void append(long step, const double* values) {
    steps_.push_back(step);
    values_.insert(values_.end(), values, values + columns_.size());
  }

 private:
  std::vector<std::string> columns_;
  std::vector<long> steps_;
  std::vector<double> values_;  // row by row
};

struct RunRecord {
  History history;
  std::vector<SnapshotInfo> snapshots;
  long peak_row = -1;  // the history row of the experiment's peak; -1 before a positive one

  // The peak row's time and step; 0 before a peak (peak.h5 is then the initial state).
  double peak_time_s() const { return peak_row < 0 ? 0.0 : history.time_s(peak_row); }
  long peak_step() const { return peak_row < 0 ? 0 : history.step(peak_row); }
  // The peak row's value of a column; 0 before a peak.
  double at_peak(int column) const { return peak_row < 0 ? 0.0 : history.value(peak_row, column); }
};

}  // namespace sphfrac
