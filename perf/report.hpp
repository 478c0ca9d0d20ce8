#pragma once
// One record per measurement, the terminal table and the JSON file (perf/README.md).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace sphfrac::bench {

struct Measurement {
  std::string benchmark;  // stream_triad, gather_only, ..., full_step_specimen
  std::string backend;
  int threads = 1;        // per process
  int ranks = 1;          // MPI processes that measured it together
  int dimension = 2;      // of the particle set (stream_triad: 2, unused)
  long particles = 0;     // of all processes (array elements for stream_triad)
  std::optional<double> mean_neighbors;
  double seconds = 0.0;   // median of the repeats, one call each (the slowest process's)
  std::optional<double> pair_interactions_per_s;
  std::optional<double> gb_per_s;
  std::optional<double> share_of_step;  // seconds / full_step_block_dp_gk seconds (terminal only)
  std::optional<double> ratio_to_gather_only;

  double particle_steps_per_s() const { return particles / seconds; }
  double particle_steps_per_s_per_rank() const { return particle_steps_per_s() / ranks; }
};

void print_table_header(std::ostream& out);
void print_table_row(std::ostream& out, const Measurement& m);
void write_json(const std::string& path, const std::vector<Measurement>& measurements);

}  // namespace sphfrac::bench
