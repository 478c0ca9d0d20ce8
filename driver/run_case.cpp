// The time loop of one case: build, step, record, stop. Physics lives in the kernels.
#include "run_case.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/backends.hpp"
#include "checkpoint.hpp"
#include "experiments/experiment.hpp"
#include "hdf5_io.hpp"
#include "model_setup.hpp"
#include "outputs.hpp"
#include "run_summary.hpp"
#include "solver.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

namespace fs = std::filesystem;

// Set by SIGINT/SIGTERM; the loop stops at the next step and writes complete outputs.
volatile std::sig_atomic_t interrupt_signal = 0;
extern "C" void on_interrupt(int signal) { interrupt_signal = signal; }
std::string snapshot_name(long step) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%08ld.h5", step);
  return name;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The progress line at history rows: rewritten in place on a terminal, every 10 s into a log.
class ProgressLine {
 public:
  ProgressLine(std::chrono::steady_clock::time_point start, long first_step, int particles)
      : start_(start), first_step_(first_step), particles_(particles) {}

  void report(const HistoryRow& row) {
    const double wall = seconds_since(start_);
    if (!terminal_ && wall - last_report_s_ <= 10.0) return;
    last_report_s_ = wall;
    std::ostringstream line;
    line << "step " << row.step << "  t = " << row.time_s << " s  strain = " << row.axial_strain
         << "  stress = " << row.axial_stress_Pa / 1e6 << " MPa  "
         << (wall > 0 ? (row.step - first_step_) * double(particles_) / wall : 0.0) << " particle-steps/s";
    if (terminal_) std::cout << "\r" << line.str() << "   " << std::flush;
    else std::cout << line.str() << std::endl;
  }

  // Ends the line a terminal shows.
  void finish() const {
    if (terminal_) std::cout << "\n";
  }

 private:
  const bool terminal_ = isatty(STDOUT_FILENO);
  std::chrono::steady_clock::time_point start_;
  long first_step_;
  int particles_;
  double last_report_s_ = 0.0;
};

template <class ExecSpace, int Dim>
int run_on(const CaseConfig& config, const RunOptions& options, Specimen<Dim>& specimen, const Experiment& experiment,
           const std::string& backend, const Checkpoint<Dim>* restart) {
  // The flaws of a restarted run are in its particle state.
  const long flaws = restart ? restart->flaws : assign_weibull_flaws(config, specimen);
  const SolverConfig solver_config = make_solver_config(config, specimen);
  const auto t_start = std::chrono::steady_clock::now();
  Solver<ExecSpace, Dim> solver = restart ? Solver<ExecSpace, Dim>(restart->solver, solver_config)
                                          : Solver<ExecSpace, Dim>(specimen.particles, solver_config);
  const long first_step = solver.steps();
  const MaterialModel& model = solver_config.material;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  if (restart) std::cout << "sphfrac: restarting at step " << first_step << " (t = " << solver.time() << " s)\n";
  std::cout << "sphfrac: case " << config.name << " on " << backend << " (" << ExecSpace().concurrency()
            << " threads): " << specimen.solids << " solid + "
            << specimen.particles.n_owned - specimen.solids << " platen particles, " << flaws
            << " Weibull flaws, dt = " << solver.dt() << " s" << std::endl;

  RunRecord record = restart ? restart->record : RunRecord{};
  auto& history = record.history;
  auto& snapshots = record.snapshots;
  // Host buffers allocated once: no allocation in the loop.
  auto host = create_host_copy(solver.particles());
  SolverState<Dim> checkpoint_state(host.n_owned);
  Particles<Kokkos::HostSpace, Dim> peak_host(host.n_owned);
  // The state at peak stress stays on the device until the end (device-to-device copies).
  Particles<typename ExecSpace::memory_space, Dim> peak_state(host.n_owned);
  if (restart) copy_fields(peak_state, restart->peak_state);
  const std::string& folder = options.output_dir;
  auto copy_state = [&](Particles<Kokkos::HostSpace, Dim>& dst) { copy_fields(dst, solver.particles()); };
  auto snapshot = [&] {
    if (!snapshots.empty() && snapshots.back().step == solver.steps()) return;  // already written
    const std::string name = snapshot_name(solver.steps());
    copy_state(host);
    write_snapshot(folder + "/" + name, host, model, solver.time(), solver.steps());
    snapshots.push_back({name, solver.time(), solver.steps(), host.n_owned});
    write_text_atomically(folder + "/particles.xdmf", xdmf_for<Dim>(snapshots));
  };
  long last_checkpoint_step = restart ? first_step : -1;
  auto checkpoint = [&] {
    if (solver.steps() == last_checkpoint_step) return;
    solver.save_state(checkpoint_state);
    copy_fields(peak_host, peak_state);
    write_checkpoint(folder + "/" + checkpoint_name(solver.steps()), options.source, checkpoint_state, peak_host,
                     record, flaws);
    prune_checkpoints(folder, static_cast<int>(config.output.checkpoints_kept));
    last_checkpoint_step = solver.steps();
  };
  ProgressLine progress(t_start, first_step, specimen.particles.n_owned);

  const auto& run = config.run;
  const long history_every = config.output.history_every_steps;
  const long snapshot_every = config.output.snapshot_every_steps;
  const long checkpoint_every = config.output.checkpoint_every_steps;
  std::string stop_reason;
  int exit_code = 0;
  for (;;) {
    // A restarted run finds the row, snapshot and checkpoint of its first step recorded.
    const bool history_step = solver.steps() % history_every == 0;
    if (history_step && (history.empty() || history.back().step != solver.steps())) {
      const double t = solver.time();
      const SolverClock clock{t, solver.steps(), solver.dt(), solver.platen_travel_per_speed(t)};
      const HistoryRow row = experiment.observe(solver.diagnostics(experiment.gauge_half_length_m()), clock);
      history.push_back(row);
      // peak.h5 and the checkpoints read only checkpointed fields: the scratch stays behind.
      if (experiment.track_peak(row, record)) copy_fields(peak_state, solver.particles(), field_checkpointed);
      progress.report(row);
    }
    if (history_step)  // this step's row is the last one now
      if (const char* reason = experiment.stop_reason(history.back(), record)) stop_reason = reason;
    if (run.end_time_s && solver.time() >= *run.end_time_s) stop_reason = "end time reached";
    if (run.max_steps && solver.steps() >= *run.max_steps) stop_reason = "step limit reached";
    if (!stop_reason.empty()) break;
    if (snapshot_every > 0 && solver.steps() > 0 && solver.steps() % snapshot_every == 0) snapshot();
    if (checkpoint_every > 0 && solver.steps() > 0 && solver.steps() % checkpoint_every == 0) checkpoint();
    if (interrupt_signal != 0) {
      stop_reason = std::string("interrupted by ") + (interrupt_signal == SIGINT ? "SIGINT" : "SIGTERM");
      exit_code = 4;
      break;
    }
    try {
      solver.step();
    } catch (const NumericalFault& fault) {
      std::cerr << "sphfrac: " << fault.what() << "\n";
      copy_state(host);
      write_snapshot(folder + "/blowup.h5", host, model, solver.time(), solver.steps());
      std::cerr << "sphfrac: state at the fault in " << folder << "/blowup.h5; the last checkpoint is before it\n";
      stop_reason = "numerical fault";
      exit_code = 3;
      break;
    }
  }
  progress.finish();
  const double wall_s = seconds_since(t_start);
  copy_fields(peak_host, peak_state);
  write_snapshot(folder + "/peak.h5", peak_host, model, record.peak_time_s, record.peak_step);
  // After a fault, blowup.h5 holds the last state and the last checkpoint stays the one to restart from.
  if (exit_code != 3) {
    snapshot();
    checkpoint();
  }
  write_text_atomically(folder + "/history.csv", history_csv(experiment, history));
  copy_state(host);
  const RunTally tally{backend, ExecSpace().concurrency(), flaws, solver.steps(), first_step, restart != nullptr,
                       wall_s, stop_reason};
  write_run_summary(folder, config, specimen, tally, record, experiment.summary_fields(record), host);
  std::cout << "sphfrac: " << stop_reason << " after " << solver.steps() << " steps, " << wall_s
            << " s; peak axial stress " << record.peak_stress_Pa / 1e6 << " MPa at strain " << record.strain_at_peak
            << "\nsphfrac: outputs in " << folder << std::endl;  // before the plot script prints
  if (!options.plot_script.empty() && exit_code != 3) {
    const std::string cmd = "/usr/bin/python3 '" + options.plot_script + "' '" + folder + "'";
    if (std::system(cmd.c_str()) != 0)
      std::cout << "sphfrac: pictures not made (needs python3-h5py and python3-matplotlib)\n";
  }
  return exit_code;
}

// The checkpoint to restart from, read with the dimension its case gives; malformed
// contents are bad input. Run elsewhere than in the checkpoint's folder, the earlier
// snapshots are absent and the XDMF lists only the files present.
template <int Dim>
std::optional<Checkpoint<Dim>> restart_checkpoint(const RunOptions& options) {
  if (options.restart_path.empty()) return std::nullopt;
  std::optional<Checkpoint<Dim>> restart;
  try {
    restart = read_checkpoint<Dim>(options.restart_path);
  } catch (const Hdf5Error& e) {
    throw CaseError(e.what());
  }
  const fs::path checkpoint_folder = fs::path(options.restart_path).parent_path();
  std::error_code ec;
  if (!fs::equivalent(options.output_dir, checkpoint_folder.empty() ? "." : checkpoint_folder, ec)) {
    auto& shots = restart->record.snapshots;
    shots.erase(std::remove_if(shots.begin(), shots.end(),
                               [&](const auto& s) { return !fs::exists(fs::path(options.output_dir) / s.file, ec); }),
                shots.end());
  }
  return restart;
}

template <int Dim>
int run_in_dimension(const CaseConfig& config, const RunOptions& options) {
  const std::string backend = options.backend.empty() ? default_backend() : options.backend;
  Specimen<Dim> specimen = build_specimen<Dim>(config);
  for (size_t f = 0; f < specimen.removed_by_flaw.size(); ++f)
    if (specimen.removed_by_flaw[f] == 0 && config.flaws[f].aperture_m > 0.0) {
      std::ostringstream spacing;
      spacing << specimen.spacing_m;
      throw CaseError("flaws[" + std::to_string(f) + "] removes no particle at specimen.particle_spacing_m = " +
                      spacing.str() + ": it lies between lattice sites; refine the spacing or widen its aperture_m");
    }
  const std::optional<Checkpoint<Dim>> restart = restart_checkpoint<Dim>(options);
  if (restart && restart->solver.particles.n_owned != specimen.particles.n_owned)
    throw CaseError("the checkpoint holds " + std::to_string(restart->solver.particles.n_owned) +
                    " particles but its case (specimen.*, flaws) builds " + std::to_string(specimen.particles.n_owned));
  std::error_code ec;  // under a regular file, read-only, ...: bad input, before any step
  fs::create_directories(options.output_dir, ec);
  if (ec) throw CaseError("cannot create output folder " + options.output_dir + ": " + ec.message());
  if (const int removed = remove_stale_staging_files(options.output_dir))
    std::cout << "sphfrac: removed " << removed << " unfinished file(s) left by an earlier run\n";
  const std::unique_ptr<Experiment> experiment = make_experiment(config, specimen);
  int code = 0;
  with_backend(backend, [&](auto exec) {
    code = run_on<decltype(exec), Dim>(config, options, specimen, *experiment, backend, restart ? &*restart : nullptr);
  });
  return code;
}

}  // namespace

int run_case(const CaseConfig& config, const RunOptions& options) {
  // One binary runs both: the case's specimen.dimension picks the compiled Dim.
  return config.specimen.dimension == 3 ? run_in_dimension<3>(config, options) : run_in_dimension<2>(config, options);
}

}  // namespace sphfrac
