#include "experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "brazilian_disc.hpp"
#include "core/readable_number.hpp"
#include "three_point_bending.hpp"
#include "uniaxial_compression.hpp"

namespace sphfrac {

Experiment::Experiment(std::optional<double> stop_after_peak_fraction)
    : stop_after_peak_fraction_(stop_after_peak_fraction) {
  add_column("time_s", ColumnFormat::scientific9, false);  // history.csv prints it first, with the step
}

int Experiment::add_column(const std::string& name, ColumnFormat format, bool in_csv) {
  const int column = static_cast<int>(column_names_.size());
  column_names_.push_back(name);
  if (in_csv) csv_columns_.push_back({name, format, column, 1.0});
  return column;
}

void Experiment::add_csv_multiple(const std::string& name, ColumnFormat format, int column, double factor) {
  csv_columns_.push_back({name, format, column, factor});
}

void Experiment::add_progress(const std::string& label, int column, double scale, const std::string& unit) {
  progress_.push_back({label, column, scale, unit});
}

bool Experiment::track_peak(RunRecord& record) const {
  const long last = static_cast<long>(record.history.rows()) - 1;
  const double peak = record.at_peak(peak_column_);
  if (!(record.history.value(last, peak_column_) > peak)) return false;
  record.peak_row = last;
  return true;
}

StopState Experiment::post_peak_stop(const RunRecord& record) const {
  StopState state;
  const double peak = record.at_peak(peak_column_);
  if (!stop_after_peak_fraction_ || !(peak > 0.0)) return state;
  const size_t last = record.history.rows() - 1;
  if (static_cast<long>(last) <= record.peak_row) return state;
  const double value = record.history.value(last, peak_column_), floor = *stop_after_peak_fraction_ * peak;
  state.fraction = std::clamp((peak - value) / (peak - floor), 0.0, 1.0);
  if (value < floor) state.reason = "stress fell below the post-peak fraction";
  return state;
}

StopState Experiment::stop_state(const RunRecord& record) const { return post_peak_stop(record); }

void Experiment::add_state_columns(double totals_per_solver_total) {
  StateColumns c;
  c.kinetic_energy = measure(sum_of({Quantity::kinetic_energy}));
  c.solids = measure(sum_of({Quantity::one}));
  c.cracked = measure(sum_of({Quantity::tensile_crack}));
  c.plastic = measure(sum_of({Quantity::plastic}));
  c.kinetic_energy_column = add_column("kinetic_energy_J", ColumnFormat::scientific9);
  c.damaged_fraction = add_column("damaged_fraction", ColumnFormat::fixed6);
  c.plastic_fraction = add_column("plastic_fraction", ColumnFormat::fixed6);
  c.dt = add_column("dt_s", ColumnFormat::scientific6);
  c.totals_per_solver_total = totals_per_solver_total;
  state_ = c;
}

void Experiment::observe_state(const MeasuredValues& values, const SolverClock& clock, double* row) const {
  const StateColumns& c = *state_;
  const double* v = values.value;
  row[c.kinetic_energy_column] = v[c.kinetic_energy] * c.totals_per_solver_total;
  const double solids = v[c.solids];
  row[c.damaged_fraction] = solids > 0.0 ? v[c.cracked] / solids : 0.0;
  row[c.plastic_fraction] = solids > 0.0 ? v[c.plastic] / solids : 0.0;
  row[c.dt] = clock.dt_s;
}

namespace {

void append_value(std::string& line, double v, ColumnFormat format) {
  static constexpr const char* formats[] = {",%.9e", ",%.6f", ",%.6e"};
  char text[40];
  std::snprintf(text, sizeof text, formats[static_cast<int>(format)], v);
  line += text;
}

}  // namespace

std::string Experiment::history_csv(const History& history) const {
  std::string csv = "time_s,step";
  for (const auto& c : csv_columns_) csv += "," + c.name;
  csv += "\n";
  for (size_t r = 0; r < history.rows(); ++r) {
    char first[48];
    std::snprintf(first, sizeof first, "%.9e,%ld", history.time_s(r), history.step(r));
    std::string line = first;
    for (const auto& c : csv_columns_)
      append_value(line, c.factor * history.value(r, c.column), c.format);  // x * 1 is x, bit for bit
    csv += line + "\n";
  }
  return csv;
}

std::string Experiment::progress_text(const History& history, size_t row) const {
  std::ostringstream text;
  for (size_t k = 0; k < progress_.size(); ++k) {
    const auto& p = progress_[k];
    text << (k ? "  " : "") << p.label << " = " << history.value(row, p.column) * p.scale
         << (p.unit.empty() ? "" : " ") << p.unit;
  }
  return text.str();
}

History Experiment::adopt(const History& from) const {
  std::vector<int> source;
  for (const auto& name : column_names_) {
    const int c = from.column(name);
    if (c < 0) throw CaseError("the checkpoint's history has no column " + name + ", which this experiment records");
    source.push_back(c);
  }
  History adopted(column_names_);
  std::vector<double> row(column_names_.size());
  for (size_t r = 0; r < from.rows(); ++r) {
    for (size_t c = 0; c < source.size(); ++c) row[c] = from.value(r, source[c]);
    adopted.append(from.step(r), row.data());
  }
  return adopted;
}

double ExperimentKeys::number(const std::string& key, std::optional<double> fallback, double low, double high) {
  read_.push_back(key);
  const auto found = config_.experiment.numbers.find(key);
  if (found == config_.experiment.numbers.end()) {
    if (!fallback) fail(key, "is required by experiment.kind = \"" + config_.experiment.kind + "\"");
    return *fallback;
  }
  if (!(found->second >= low && found->second <= high))
    fail(key, "= " + format_number(found->second) + " is outside the allowed range [" + format_number(low) + ", " +
                  format_number(high) + "]");
  return found->second;
}

void ExperimentKeys::finish() const {
  for (const auto& [key, value] : config_.experiment.numbers)
    if (std::find(read_.begin(), read_.end(), key) == read_.end())
      fail(key, "is not a key of experiment.kind = \"" +
                    (config_.experiment.kind.empty() ? std::string("(by the specimen's shape)") : config_.experiment.kind) +
                    "\"");
}

void ExperimentKeys::fail(const std::string& key, const std::string& why) const {
  throw CaseError(config_.name + ": experiment." + key + " " + why);
}

namespace {

// The experiments by name: whether the specimen's shape suits each, how to make it and,
// for one that loads the specimen its own way, where its platen sites go.
struct ExperimentKind {
  const char* name;
  bool (*suits)(SpecimenConfig::Shape);
  std::unique_ptr<Experiment> (*make)(const CaseConfig&, const SpecimenLayout&);
  PlatenSites (*platen_sites)(const CaseConfig&);  // nullptr: the compression platens
};
template <class E>
std::unique_ptr<Experiment> make_one(const CaseConfig& config, const SpecimenLayout& specimen) {
  return std::make_unique<E>(config, specimen);
}
bool rectangle(SpecimenConfig::Shape shape) { return shape == SpecimenConfig::Shape::rectangle; }
const ExperimentKind kinds[] = {
    {"uniaxial_compression", rectangle, make_one<UniaxialCompression>, nullptr},
    {"brazilian_disc", is_disc, make_one<BrazilianDisc>, nullptr},
    {"three_point_bending", rectangle, make_one<ThreePointBending>, ThreePointBending::platen_sites},
};

}  // namespace

std::unique_ptr<Experiment> make_experiment(const CaseConfig& config, const SpecimenLayout& specimen) {
  const std::string& kind = config.experiment.kind;
  if (kind.empty()) return is_disc(config.specimen.shape) ? make_one<BrazilianDisc>(config, specimen)
                                                          : make_one<UniaxialCompression>(config, specimen);
  std::string known;
  for (const auto& k : kinds) {
    if (kind == k.name) {
      if (!k.suits(config.specimen.shape))
        throw CaseError(config.name + ": experiment.kind = \"" + kind + "\" does not suit this specimen.shape");
      return k.make(config, specimen);
    }
    known += (known.empty() ? "\"" : ", \"") + std::string(k.name) + "\"";
  }
  throw CaseError(config.name + ": experiment.kind = \"" + kind + "\" is not one of " + known);
}

PlatenSites platen_sites_of(const CaseConfig& config) {
  for (const auto& k : kinds)
    if (config.experiment.kind == k.name && k.platen_sites) return k.platen_sites(config);
  const std::optional<double> width = config.loading.platen_width_m;
  return {[width](double x, bool) { return !width || std::abs(x) <= 0.5 * *width; }, false};
}

}  // namespace sphfrac
