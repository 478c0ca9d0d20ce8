#pragma once
#include <stdexcept>
#include <string>

namespace sphfrac {

// A numerical blow-up: names the step, the particle and the field that went wrong.
// On many processes every one throws at the same step; `found_here` tells the one(s) whose
// particles went wrong from the others (particle_id -1), which stop with them.
struct NumericalFault : std::runtime_error {
  long step;
  int particle_id;
  bool found_here;
  NumericalFault(const std::string& what, long step_, int id, bool found_here_ = true)
      : std::runtime_error(what), step(step_), particle_id(id), found_here(found_here_) {}
};

}  // namespace sphfrac
