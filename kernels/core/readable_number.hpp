#pragma once
// Numbers in messages: six significant digits with an exponent where it reads better
// (a time step of 1.2e-08 s, not std::to_string's 0.000000).
#include <sstream>
#include <string>

namespace sphfrac {

inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace sphfrac
