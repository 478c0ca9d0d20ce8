#pragma once
#include <string>
#include <vector>

#include "case_config.hpp"
#include "checkpoint.hpp"

namespace sphfrac {

struct RunOptions {
  std::string output_dir;
  std::string backend;  // empty: the fastest in the build
  std::string plot_script;  // path of plot_results.py; empty: no pictures
  CaseSource source;        // stored in every checkpoint (a restart's: the checkpoint's, plus its --set)
  std::string restart_path;  // a checkpoint to continue (made from this case), or empty
};

// Exit codes: 0 done; 3 numerical fault (message names step, particle, field; blowup.h5);
// 4 interrupted by SIGINT/SIGTERM (outputs and a final checkpoint complete). With
// options.restart_path, continues that checkpoint's run (config must be the one it was
// made from). Throws CaseError for bad input found before any step (nothing written).
int run_case(const CaseConfig& config, const RunOptions& options);

}  // namespace sphfrac
