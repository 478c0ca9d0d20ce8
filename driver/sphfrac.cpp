// sphfrac: command-line driver. `sphfrac info` describes the build; `sphfrac run CASE -o
// OUTDIR` runs a case; `sphfrac run --restart OUTDIR/checkpoint_NNNNNNNN.h5` continues one.
// Exit codes: 0 success, 1 I/O error, 2 bad input (nothing written), 3 numerical fault,
// 4 interrupted (SIGINT/SIGTERM; outputs and a final checkpoint complete). In an MPI build
// (mpi preset) `mpirun -np N sphfrac run CASE -o OUTDIR` runs the case on N processes;
// messages come from rank 0 only.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <filesystem>
#include <iostream>

#include "case_config.hpp"
#include "core/backends.hpp"
#include "core/numerical_fault.hpp"
#include "kokkos_startup.hpp"
#include "mpi_session.hpp"
#include "run_case.hpp"

#ifndef SPHFRAC_VERSION
#define SPHFRAC_VERSION "unknown"
#endif
#ifndef SPHFRAC_PLOT_SCRIPT
#define SPHFRAC_PLOT_SCRIPT ""
#endif

namespace {

namespace fs = std::filesystem;

// Standard error of rank 0 (every process finds the same errors: one message).
std::ostream& error_stream(const sphfrac::MpiSession& mpi) {
  static std::ostream silent(nullptr);
  return mpi.rank() == 0 ? std::cerr : silent;
}

void print_info(const sphfrac::MpiSession& mpi) {
  if (mpi.rank() != 0) return;
  std::cout << "sphfrac " << SPHFRAC_VERSION << "\n"
            << "Kokkos " << KOKKOS_VERSION / 10000 << "." << (KOKKOS_VERSION / 100) % 100 << "."
            << KOKKOS_VERSION % 100 << "\n"
            << "backends:";
  for (const auto& b : sphfrac::enabled_backends()) std::cout << " " << b;
  std::cout << " (default " << sphfrac::default_backend() << ")\n";
#ifdef KOKKOS_ENABLE_OPENMP
  std::cout << "openmp threads: " << Kokkos::OpenMP().concurrency() << "\n";
#endif
#ifdef KOKKOS_ENABLE_CUDA
  std::cout << "cuda device concurrency: " << Kokkos::Cuda().concurrency() << "\n";
#endif
#ifdef SPHFRAC_MPI
  std::cout << "mpi processes: " << mpi.ranks() << "\n";
#else
  std::cout << "mpi: not in this build (the mpi preset has it)\n";
#endif
}

bool non_empty_directory(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && !fs::is_empty(path, ec);
}

// A restart continues the same model: only when and how it stops and what it writes may change.
void check_restart_overrides(const std::vector<std::string>& overrides) {
  for (const auto& o : overrides)
    if (o.rfind("run.", 0) != 0 && o.rfind("output.", 0) != 0)
      throw sphfrac::CaseError("--set " + o + ": a restart may change only run.* and output.* keys");
}

}  // namespace

int main(int argc, char** argv) {
  const sphfrac::MpiSession mpi(argc, argv);
  sphfrac::SplitArguments args(argc, argv);  // --kokkos-* for Kokkos, the rest for CLI11
  if (args.kokkos_help()) {
    const Kokkos::ScopeGuard kokkos = args.start_kokkos();  // prints Kokkos' options
    return 0;
  }
  CLI::App app{"sphfrac: SPH fracture of brittle solids (Drucker-Prager + Grady-Kipp)"};
  app.footer(sphfrac::kokkos_options_footer());
  app.require_subcommand(1);
  app.add_subcommand("info", "print version, Kokkos version, backends and threads");
  auto* run = app.add_subcommand("run", "run a case file");
  std::string case_path, output_dir, backend, restart_path;
  std::vector<std::string> overrides;
  bool force = false, no_plots = false;
  run->add_option("case", case_path, "case file (TOML)");
  run->add_option("-o,--output", output_dir, "output folder (with --restart, default: the checkpoint's)");
  run->add_option("--restart", restart_path, "continue the run saved in this checkpoint (it holds the case)");
  run->add_option("--set", overrides, "override a case key: section.key=value (repeatable)");
  run->add_option("--backend", backend, "serial | openmp | cuda (default: the fastest in the build)");
  run->add_flag("--force", force, "write into a non-empty output folder");
  run->add_flag("--no-plots", no_plots, "do not make PNG pictures");
  try {
    app.parse(args.program_argc(), args.program_argv());
  } catch (const CLI::ParseError& e) {  // --help too: answered before Kokkos starts
    return app.exit(e) == 0 ? 0 : 2;
  }
  const Kokkos::ScopeGuard kokkos = args.start_kokkos();
  if (app.got_subcommand("info")) {
    print_info(mpi);
    return 0;
  }
  sphfrac::CaseConfig config;
  sphfrac::RunOptions options;
  try {
    if (case_path.empty() == restart_path.empty())
      throw sphfrac::CaseError("give either a case file or --restart CHECKPOINT");
    if (restart_path.empty()) {
      if (output_dir.empty()) throw sphfrac::CaseError("--output is required");
      config = sphfrac::load_case(case_path, overrides);
      options.source = {fs::path(case_path).stem().string(), sphfrac::read_case_text(case_path), overrides};
    } else {
      check_restart_overrides(overrides);
      options.source = sphfrac::read_checkpoint_case(restart_path);
      options.source.overrides.insert(options.source.overrides.end(), overrides.begin(), overrides.end());
      options.restart_path = restart_path;
      config = sphfrac::parse_case(options.source.text, options.source.overrides, options.source.name);
      const std::string checkpoint_folder = fs::path(restart_path).parent_path().string();
      if (output_dir.empty()) output_dir = checkpoint_folder.empty() ? "." : checkpoint_folder;
      std::error_code ec;
      // Continuing in the checkpoint's own folder is what a restart is for.
      if (fs::equivalent(output_dir, checkpoint_folder.empty() ? "." : checkpoint_folder, ec)) force = true;
    }
    if (!backend.empty()) sphfrac::with_backend(backend, [](auto) {});
  } catch (const std::exception& e) {
    error_stream(mpi) << "sphfrac: " << e.what() << "\n";
    return 2;
  }
  if (non_empty_directory(output_dir) && !force) {
    error_stream(mpi) << "sphfrac: output folder " << output_dir
              << " is not empty; choose another or pass --force\n";
    return 2;
  }
  options.output_dir = output_dir;
  options.backend = backend;
  if (!no_plots && config.output.write_png) options.plot_script = SPHFRAC_PLOT_SCRIPT;
  try {
    return sphfrac::run_case(config, options);
  } catch (const sphfrac::CaseError& e) {  // found only once the specimen is built; nothing written yet
    error_stream(mpi) << "sphfrac: " << e.what() << "\n";
    return 2;
  } catch (const sphfrac::NumericalFault& e) {  // before the first step; every process agrees on it
    error_stream(mpi) << "sphfrac: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    // An I/O error may hit one process only (rank 0 writes): it stops all of them.
    std::cerr << "sphfrac: " << e.what() << "\n";
    mpi.abort_others(1);
    return 1;
  }
}
