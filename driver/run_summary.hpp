#pragma once
// The end-of-run reports: cracks.json (the cracks found in the final state) and
// summary.json (the case, how the run went, the peak, the experiment's own fields and the
// crack summary: first tensile and shear crack, counts, first coalescence).
#include <string>
#include <utility>
#include <vector>

#include "case_config.hpp"
#include "experiments/experiment.hpp"
#include "run_record.hpp"
#include "specimen.hpp"

namespace sphfrac {

// How the run went, as summary.json reports it.
struct RunTally {
  std::string backend;
  int threads = 0;
  long weibull_flaws = 0;
  long steps = 0;              // solver steps in all, earlier runs of a restart included
  long first_step = 0;         // this run's: 0, or the step it restarted at
  bool restarted = false;
  double wall_s = 0.0;         // this run's
  double initial_dt_s = 0.0;   // the first step's time step
  std::string stop_reason;
};

// Writes cracks.json and summary.json into folder: the run's fields, the experiment's peak
// fields, the strain rates, the experiment's fields, run_fields (the domain's) and the
// crack summary. cracked: the particles at the end whose crack records the analysis reads
// (host copy; the others may be left out); each crack reports the experiment's peak column
// (the loading stress) at its time.
template <int Dim>
void write_run_summary(const std::string& folder, const CaseConfig& config, const SpecimenLayout& specimen,
                       const RunTally& tally, const RunRecord& record, const Experiment& experiment,
                       const SummaryFields& run_fields, const Particles<Kokkos::HostSpace, Dim>& cracked);

}  // namespace sphfrac
