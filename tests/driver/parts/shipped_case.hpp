#pragma once
// A case of cases/ (SPHFRAC_CASES_DIR) read with overrides, as `sphfrac run` reads it, with
// `appended` TOML (array entries such as [[refinement]], which overrides cannot add).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case_config.hpp"

namespace sphfrac::testing {

inline CaseConfig shipped_case(const std::string& name, const std::vector<std::string>& overrides,
                               const std::string& appended = "") {
  std::ifstream in(std::string(SPHFRAC_CASES_DIR) + "/" + name + ".toml");
  std::stringstream text;
  text << in.rdbuf() << "\n" << appended;
  return parse_case(text.str(), overrides, name);
}

}  // namespace sphfrac::testing
