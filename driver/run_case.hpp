#pragma once
#include <string>
#include <vector>

#include "case_config.hpp"

namespace sphfrac {

struct RunOptions {
  std::string output_dir;
  std::string backend;  // empty: the fastest in the build
  std::string plot_script;  // path of plot_results.py; empty: no pictures
};

// Exit codes: 0 done; 3 numerical fault (message names step, particle, field; blowup.h5);
// 4 interrupted by SIGINT/SIGTERM (outputs complete up to the last step).
int run_case(const CaseConfig& config, const RunOptions& options);

}  // namespace sphfrac
