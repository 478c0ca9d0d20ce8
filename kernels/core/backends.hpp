#pragma once
// Run-time choice among the execution spaces this build contains.
#include <stdexcept>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

namespace sphfrac {

inline std::vector<std::string> enabled_backends() {
  std::vector<std::string> names;
#ifdef KOKKOS_ENABLE_SERIAL
  names.push_back("serial");
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  names.push_back("openmp");
#endif
#ifdef KOKKOS_ENABLE_CUDA
  names.push_back("cuda");
#endif
  return names;
}

// The fastest backend in the build: CUDA, then OpenMP, then Serial.
inline std::string default_backend() { return enabled_backends().back(); }

// Calls f(ExecSpace{}) for the backend called `name`; throws for one not in the build.
template <class F>
void with_backend(const std::string& name, F&& f) {
#ifdef KOKKOS_ENABLE_SERIAL
  if (name == "serial") return f(Kokkos::Serial());
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  if (name == "openmp") return f(Kokkos::OpenMP());
#endif
#ifdef KOKKOS_ENABLE_CUDA
  if (name == "cuda") return f(Kokkos::Cuda());
#endif
  std::string known;
  for (const auto& b : enabled_backends()) known += (known.empty() ? "" : ", ") + b;
  throw std::invalid_argument("unknown or disabled backend '" + name + "' (this build has: " + known + ")");
}

}  // namespace sphfrac
