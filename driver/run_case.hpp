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
  CaseSource source;        // stored in every checkpoint
};

// Exit codes: 0 done; 3 numerical fault (message names step, particle, field; blowup.h5);
// 4 interrupted by SIGINT/SIGTERM (outputs and a final checkpoint complete). With restart,
// continues that checkpoint's run (config must be the one it was made from).
int run_case(const CaseConfig& config, const RunOptions& options, const Checkpoint* restart = nullptr);

}  // namespace sphfrac
