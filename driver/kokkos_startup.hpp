#pragma once
// Start-up shared by sphfrac and sphfrac-bench. The program parses its own command line
// before Kokkos starts, so --help shows the program's help (Kokkos 3.4 answers --help with
// its own and starts its backends first); Kokkos gets only the --kokkos-* arguments, and
// --kokkos-help prints Kokkos' list of them.
#include <Kokkos_Core.hpp>

#include <cstdlib>
#include <string>
#include <vector>

namespace sphfrac {

// Footer of the programs' --help.
inline const char* kokkos_options_footer() {
  return "Kokkos options (--kokkos-threads=N, ...) go to Kokkos; --kokkos-help lists them.";
}

// Kokkos 3.4's OpenMP backend warns at every start when OMP_PROC_BIND is unset
// (core/src/OpenMP/Kokkos_OpenMP_Exec.cpp looks at OMP_PROC_BIND only). Unless the user chose
// a binding (OMP_PROC_BIND or OMP_PLACES), say "false": what the tests and perf scripts set,
// and what libgomp does anyway with neither set (it read the environment when it was loaded).
inline void default_omp_proc_bind() {
  if (std::getenv("OMP_PROC_BIND") == nullptr && std::getenv("OMP_PLACES") == nullptr)
    ::setenv("OMP_PROC_BIND", "false", 0);
}

// argv split in two: the --kokkos-* arguments for Kokkos, the rest for the program's own
// parser (argv[0] in both).
class SplitArguments {
 public:
  SplitArguments(int argc, char** argv) {
    for (int i = 0; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool for_kokkos = i > 0 && arg.rfind("--kokkos-", 0) == 0;
      if (i == 0 || !for_kokkos) program_.push_back(arg);
      if (i == 0 || for_kokkos) kokkos_.push_back(arg);
      if (arg == "--kokkos-help") kokkos_help_ = true;
    }
    for (auto& a : program_) program_argv_.push_back(a.data());
    for (auto& a : kokkos_) kokkos_argv_.push_back(a.data());
    program_argv_.push_back(nullptr);
    kokkos_argv_.push_back(nullptr);
    kokkos_argc_ = static_cast<int>(kokkos_.size());
  }
  SplitArguments(const SplitArguments&) = delete;  // the argv arrays point into the strings
  SplitArguments& operator=(const SplitArguments&) = delete;

  int program_argc() const { return static_cast<int>(program_.size()); }
  const char* const* program_argv() const { return program_argv_.data(); }
  bool kokkos_help() const { return kokkos_help_; }

  // Starts Kokkos with the --kokkos-* arguments (OMP_PROC_BIND defaulted first).
  Kokkos::ScopeGuard start_kokkos() {
    default_omp_proc_bind();
    return Kokkos::ScopeGuard(kokkos_argc_, kokkos_argv_.data());
  }

 private:
  std::vector<std::string> program_, kokkos_;
  std::vector<char*> program_argv_, kokkos_argv_;
  int kokkos_argc_ = 0;
  bool kokkos_help_ = false;
};

}  // namespace sphfrac
