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
#include <type_traits>

#include "core/backends.hpp"
#include "core/readable_number.hpp"
#include "checkpoint.hpp"
#include "crack_analysis.hpp"
#include "experiments/experiment.hpp"
#include "hdf5_io.hpp"
#include "model_setup.hpp"
#include "mpi_session.hpp"
#include "outputs.hpp"
#include "run_summary.hpp"
#include "solver.hpp"
#include "specimen.hpp"
#include "domain/process_domain.hpp"

namespace sphfrac {
namespace {

// The processes that write the run's files together.
template <class ExecSpace, int Dim>
FileWriters file_writers(const SerialDomain<ExecSpace, Dim>&) {
  return {};
}
#ifdef SPHFRAC_MPI
template <class ExecSpace, int Dim>
FileWriters file_writers(const MpiDomain<ExecSpace, Dim>& domain) {
  return domain.comm();
}
#endif

// What the crack analysis at the end reads: the particles with a crack record of every
// process on rank 0 (none elsewhere), in id order on any number of processes.
template <class Domain, int Dim>
Particles<Kokkos::HostSpace, Dim> cracked_particles(const Domain& domain, const Particles<Kokkos::HostSpace, Dim>& local) {
  std::vector<int> rows;
  for (int i = 0; i < local.n_owned; ++i)
    if (has_crack_record(local, i)) rows.push_back(i);
  Particles<Kokkos::HostSpace, Dim> cracked(static_cast<int>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) copy_row_of<0>(cracked, local, static_cast<int>(k), rows[k]);
  return domain.template gather_by_id<0>(cracked);
}
// Build positions (n x Dim) as columns that travel with their particles, and back.
template <int Dim>
HostTable as_columns(const Kokkos::View<double* [Dim], Kokkos::HostSpace>& x) {
  return HostTable(x.data(), x.extent(0), Dim);  // the same memory
}
template <int Dim>
Kokkos::View<double* [Dim], Kokkos::HostSpace> positions_of(const HostTable& columns, int n) {
  Kokkos::View<double* [Dim], Kokkos::HostSpace> x("positions_at_build", n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) x(i, d) = columns(i, d);
  return x;
}
// The solver's scalars (time, steps, bounds...) of `from` in `to`.
template <int Dim>
void copy_solver_scalars(SolverState<Dim>& to, const SolverState<Dim>& from) {
  to.time_s = from.time_s, to.dt_s = from.dt_s, to.initial_dt_s = from.initial_dt_s, to.steps = from.steps;
  to.initial_max_neighbors = from.initial_max_neighbors;  // already global
  to.bounds = from.bounds;
}
// This process's share of a saved solver state, from the block of rows of the checkpoint
// it read (every process a different one): on many processes Zoltan cuts the boxes from all
// blocks' positions of the last neighbour build, and each row goes to the owner of that
// position with it, so the rebuild the restarted solver makes from them moves no particle,
// as in the saved run.
template <class Domain, int Dim>
SolverState<Dim> share_of(Domain& domain, const SolverState<Dim>& block) {
  const auto& built = block.positions_at_build;
  auto mine = domain.template partition_at<field_checkpointed>(block.particles, built, as_columns<Dim>(built));
  SolverState<Dim> share;
  share.particles = std::move(mine.rows);
  share.positions_at_build = positions_of<Dim>(mine.extra, share.particles.n_owned);
  copy_solver_scalars(share, block);
  return share;
}
// A snapshot of the whole state from this process's rows: each process writes its block of
// ids, so the file is in id order on any number of processes.
template <class Domain, int Dim>
void write_whole_snapshot(const Domain& domain, const std::string& path, const Particles<Kokkos::HostSpace, Dim>& local,
                          const MaterialModel& model, double time_s, long step) {
  const auto block = domain.template id_block<0>(local);
  write_snapshot_collectively(path, file_writers(domain), block.rows, block.first, block.total, model, time_s, step);
}
// A checkpoint of the whole solver state from this process's share: each process writes
// its block of ids of the checkpointed fields, of the positions of the last build
// (travelling with their particles) and of the peak state, so the file is in id order on
// any number of processes.
template <class Domain, int Dim>
void write_whole_checkpoint(const Domain& domain, const std::string& path, const CaseSource& source,
                            const SolverState<Dim>& local, const Particles<Kokkos::HostSpace, Dim>& peak_local,
                            const RunRecord& record, long flaws) {
  auto particles = domain.template id_block<field_checkpointed>(local.particles, as_columns<Dim>(local.positions_at_build));
  const auto peak = domain.template id_block<field_checkpointed>(peak_local);
  SolverState<Dim> block;
  block.particles = std::move(particles.rows);
  block.positions_at_build = positions_of<Dim>(particles.extra, block.particles.n_owned);
  copy_solver_scalars(block, local);
  write_checkpoint_collectively(path, file_writers(domain), source, block, peak.rows, particles.first, particles.total,
                                record, flaws);
}

#ifdef SPHFRAC_MPI
// What the run's processes and halo exchanges were, for summary.json: the largest per
// process of the ghosts, the bytes sent per step (and per ghost row and step, over all
// processes), the exchange time per step (in all, and its pack, MPI and unpack parts:
// MpiDomain::HaloCost), and each process's owned particles and listed pairs (the particle
// pass's and the pair passes' work) at the last neighbour build; nothing on one process.
template <class ExecSpace, int Dim>
std::vector<std::pair<std::string, std::string>> domain_fields(const MpiDomain<ExecSpace, Dim>& d, long steps,
                                                               long long owned, long long listed_pairs) {
  const auto& cost = d.halo_cost();
  const double per_step = steps > 0 ? 1.0 / steps : 0.0;
  // Over all processes: the bytes sent per ghost row sent, times the exchanges per step.
  const double rows_sent = d.global_sum(static_cast<double>(cost.rows_sent));
  const double bytes_per_ghost_per_step =
      rows_sent > 0 ? d.global_sum(cost.bytes_sent) / rows_sent * cost.exchanges * per_step : 0.0;
  auto list = [&](long long local) {
    std::string text;
    for (const long long v : d.all_gathered(local)) text += (text.empty() ? "[" : ", ") + std::to_string(v);
    return text + "]";
  };
  return {{"processes", std::to_string(d.ranks())},
          {"rebalances", std::to_string(d.rebalances())},
          {"work_weighted_partition", d.work_weight().h_max > 0.0 ? "true" : "false"},
          {"owned_particles_per_process", list(owned)},
          {"listed_pairs_per_process", list(listed_pairs)},
          {"halo", "{\"ghosts_max\": " + std::to_string(d.global_max(d.ghosts())) +
                       ", \"exchanges_per_step\": " + format_number(cost.exchanges * per_step) +
                       ", \"bytes_sent_per_step_max\": " + format_number(d.global_max(cost.bytes_sent) * per_step) +
                       ", \"bytes_per_ghost_per_step\": " + format_number(bytes_per_ghost_per_step) +
                       ", \"seconds_per_step_max\": " + format_number(d.global_max(cost.seconds()) * per_step) +
                       ", \"pack_seconds_per_step_max\": " + format_number(d.global_max(cost.pack_seconds) * per_step) +
                       ", \"mpi_seconds_per_step_max\": " + format_number(d.global_max(cost.mpi_seconds) * per_step) +
                       ", \"unpack_seconds_per_step_max\": " +
                       format_number(d.global_max(cost.unpack_seconds) * per_step) +
                       "}"}};
}
#endif
template <class ExecSpace, int Dim>
std::vector<std::pair<std::string, std::string>> domain_fields(const SerialDomain<ExecSpace, Dim>&, long, long long,
                                                               long long) {
  return {};
}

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
// It shows the experiment's own columns, how far the run is along its stop rules and an
// estimate of the time left from the pace since this run started.
class ProgressLine {
 public:
  ProgressLine(std::chrono::steady_clock::time_point start, long first_step, int particles)
      : start_(start), first_step_(first_step), particles_(particles) {}

  void report(const Experiment& experiment, const History& history, double stop_fraction) {
    const double wall = seconds_since(start_);
    if (!first_fraction_) first_fraction_ = stop_fraction;
    if (!terminal_ && wall - last_report_s_ <= 10.0) return;
    last_report_s_ = wall;
    const size_t row = history.rows() - 1;
    const long step = history.step(row);
    std::ostringstream line;
    line << "step " << step << "  t = " << history.time_s(row) << " s  " << experiment.progress_text(history, row)
         << "  " << (wall > 0 ? (step - first_step_) * double(particles_) / wall : 0.0) << " particle-steps/s";
    if (stop_fraction > 0.0) {
      line << "  " << static_cast<int>(100.0 * stop_fraction) << " % of the stop rule";
      const double done = stop_fraction - *first_fraction_;
      if (done > 0.0 && wall > 0.0) line << ", about " << format_number(wall * (1.0 - stop_fraction) / done) << " s left";
    }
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
  std::optional<double> first_fraction_;  // at this run's first row
};

// How far a run is along the case's step and time limits, 0 to 1 (the experiment's own
// rules are in its StopState).
double limit_fraction(const RunConfig& run, long steps, double time_s) {
  double fraction = 0.0;
  if (run.max_steps && *run.max_steps > 0) fraction = std::max(fraction, double(steps) / double(*run.max_steps));
  if (run.end_time_s && *run.end_time_s > 0.0) fraction = std::max(fraction, time_s / *run.end_time_s);
  return std::min(fraction, 1.0);
}

// The files a run writes as it goes: snapshots (and the XDMF list of them), checkpoints,
// the state at the peak (kept on the device, written as peak.h5 at the end) and the state
// at a fault. Every process calls each at the same step and writes its block of ids.
template <class SolverT, int Dim>
class RunFiles {
 public:
  using DeviceParticles = Particles<typename SolverT::memory_space, Dim>;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;

  RunFiles(const CaseConfig& config, const RunOptions& options, const SolverT& solver, RunRecord& record,
           const Checkpoint<Dim>* restart, long flaws, int particles_total)
      : config_(config), options_(options), solver_(solver), record_(record), flaws_(flaws),
        particles_total_(particles_total), folder_(options.output_dir),
        root_(solver.domain().rank() == 0),
        host_(create_host_copy(solver.particles())),
        last_checkpoint_step_(restart ? solver.steps() : -1) {
    // A restart's peak state (the block of rows this process read) stays until a new peak;
    // until a first peak (a history row with positive stress) peak.h5 is the initial state.
    if (restart) peak_state_ = create_device_copy<typename SolverT::memory_space>(restart->peak_state);
    else keep_peak_state();
  }

  // This process's rows on the host (the buffer is allocated once, and again only when the
  // rows outgrow it; each file written sorts or regroups them by id, at its cadence only).
  const HostParticles& local_rows() {
    const auto& p = solver_.particles();
    if (host_.capacity() != p.capacity()) host_ = HostParticles(p.capacity());
    host_.n_owned = p.n_owned;
    host_.n_total = p.n_total;
    copy_fields(host_, p);
    return host_;
  }
  void snapshot() {
    auto& snapshots = record_.snapshots;
    if (!snapshots.empty() && snapshots.back().step == solver_.steps()) return;  // already written
    const std::string name = snapshot_name(solver_.steps());
    write_whole_snapshot(solver_.domain(), folder_ + "/" + name, local_rows(), model(), solver_.time(), solver_.steps());
    // Every process keeps the same record (the already-written test above must agree).
    snapshots.push_back({name, solver_.time(), solver_.steps(), particles_total_});
    if (root_) write_text_atomically(folder_ + "/particles.xdmf", xdmf_for<Dim>(snapshots));
  }
  void checkpoint() {
    if (solver_.steps() == last_checkpoint_step_) return;
    SolverState<Dim> local(solver_.particles().n_owned);
    solver_.save_state(local);
    write_whole_checkpoint(solver_.domain(), folder_ + "/" + checkpoint_name(solver_.steps()), options_.source, local,
                           create_host_copy(peak_state_), record_, flaws_);
    if (root_) prune_checkpoints(folder_, static_cast<int>(config_.output.checkpoints_kept), solver_.steps());
    last_checkpoint_step_ = solver_.steps();
  }
  // The peak state of this process's owned rows (their number changes with migration);
  // only checkpointed fields: peak.h5 and the checkpoints read no scratch.
  void keep_peak_state() {
    const auto& p = solver_.particles();
    if (peak_state_.capacity() < p.n_owned) peak_state_ = DeviceParticles(p.capacity());
    peak_state_.n_owned = peak_state_.n_total = p.n_owned;
    copy_leading_rows(peak_state_, p, p.n_owned, field_checkpointed);
  }
  void peak() {
    write_whole_snapshot(solver_.domain(), folder_ + "/peak.h5", create_host_copy(peak_state_), model(),
                         record_.peak_time_s(), record_.peak_step());
  }
  // The state at a fault; the last checkpoint stays the one to restart from.
  void blowup() {
    write_whole_snapshot(solver_.domain(), folder_ + "/blowup.h5", local_rows(), model(), solver_.time(),
                         solver_.steps());
  }

 private:
  const MaterialModel& model() const { return solver_.config().material; }

  const CaseConfig& config_;
  const RunOptions& options_;
  const SolverT& solver_;
  RunRecord& record_;
  const long flaws_;
  const int particles_total_;
  const std::string folder_;
  const bool root_;
  HostParticles host_;
  DeviceParticles peak_state_;
  long last_checkpoint_step_;
};

// The solver on this process's share of the specimen or of a restart's state; a fault in
// the first time step's bound (a particle outside the domain) names the lowest process's.
template <class SolverT, class Domain, int Dim>
void start_solver(std::optional<SolverT>& solver, Domain& domain, const Specimen<Dim>& specimen,
                  const Checkpoint<Dim>* restart, const SolverConfig& solver_config) {
  try {
    if (restart) solver.emplace(share_of(domain, restart->solver), solver_config, domain);
    else solver.emplace(domain.partition(specimen.particles), solver_config, domain);
  } catch (const NumericalFault& fault) {
    throw NumericalFault(domain.first_message(fault.found_here, fault.what()), fault.step, fault.particle_id);
  }
}

// What the run is, on rank 0's standard output.
template <class SolverT, int Dim>
void announce(const CaseConfig& config, const Specimen<Dim>& specimen, const SolverT& solver, const std::string& backend,
              long flaws, bool restarted) {
  const auto& domain = solver.domain();
  if (domain.rank() != 0) return;
  if (restarted) std::cout << "sphfrac: restarting at step " << solver.steps() << " (t = " << solver.time() << " s)\n";
  std::cout << "sphfrac: case " << config.name << " on " << backend << " ("
            << typename SolverT::execution_space().concurrency() << " threads"
            << (domain.ranks() > 1 ? " on each of " + std::to_string(domain.ranks()) + " processes" : std::string())
            << "): " << specimen.solids << " solid + " << specimen.particles_total - specimen.solids
            << " platen particles, " << flaws << " Weibull flaws, dt = " << solver.dt() << " s" << std::endl;
  if (const auto& g = specimen.gradient_offsets; g.unknowns > 0)
    std::cout << "sphfrac: refinement: finest spacing " << specimen.finest_spacing_m
              << " m; interface gradient offsets at " << g.unknowns << " particles: largest |sum V grad W| h "
              << g.largest_before << " -> " << g.largest_after << " (" << g.iterations
              << " CG iterations), anchored particles' sums changed by at most " << g.largest_anchored_change
              << std::endl;
}

template <class ExecSpace, int Dim>
int run_on(const CaseConfig& config, const RunOptions& options, Specimen<Dim>& specimen, const Experiment& experiment,
           const std::string& backend, const Checkpoint<Dim>* restart) {
  // The flaws of a restarted run are in its particle state.
  const long flaws = restart ? restart->flaws : assign_weibull_flaws(config, specimen);
  const SolverConfig solver_config = make_solver_config(config, specimen);
  const auto t_start = std::chrono::steady_clock::now();
  using DomainT = ProcessDomain<ExecSpace, Dim>;
  using SolverT = Solver<ExecSpace, Dim, DomainT>;
  // Set before the domain is copied into the solver: each process built a block of the
  // specimen's ids, or read a block of a checkpoint's rows (of any number of processes).
  DomainT domain;
  domain.set_rebalance_imbalance(config.run.rebalance_imbalance);
  if (config.run.work_weighted_partition)
    domain.weigh_by_listed_pairs(kernel_support_over_h(solver_config.numerics.kernel), solver_config.skin_m);
  std::optional<SolverT> started;
  start_solver(started, domain, specimen, restart, solver_config);
  SolverT& solver = *started;
  const bool root = domain.rank() == 0;
  const long first_step = solver.steps();
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  announce(config, specimen, solver, backend, flaws, restart != nullptr);

  RunRecord record = restart ? restart->record : RunRecord{};
  record.history = restart ? experiment.adopt(restart->record.history) : experiment.empty_history();
  History& history = record.history;
  RunFiles<SolverT, Dim> files(config, options, solver, record, restart, flaws, specimen.particles_total);
  ProgressLine progress(t_start, first_step, specimen.particles_total);
  std::vector<double> row(history.columns().size());  // the next history row

  const auto& run = config.run;
  const long history_every = config.output.history_every_steps;
  const long snapshot_every = config.output.snapshot_every_steps;
  const long checkpoint_every = config.output.checkpoint_every_steps;
  std::string stop_reason;
  int exit_code = 0;
  for (;;) {
    // A restarted run finds the row, snapshot and checkpoint of its first step recorded.
    const bool history_step = solver.steps() % history_every == 0;
    const bool new_row = history_step && (history.empty() || history.step(history.rows() - 1) != solver.steps());
    if (new_row) {
      const double t = solver.time();
      const SolverClock clock{t, solver.steps(), solver.dt(), solver.platen_travel_per_speed(t)};
      experiment.observe(solver.measure(experiment.measurements()), clock, row.data());
      history.append(solver.steps(), row.data());
      if (experiment.track_peak(record)) files.keep_peak_state();
    }
    if (history_step) {  // this step's row is the last one now
      const StopState stop = experiment.stop_state(record);
      if (stop.reason) stop_reason = stop.reason;
      if (new_row && root)
        progress.report(experiment, history,
                        std::max(stop.fraction, limit_fraction(run, solver.steps(), solver.time())));
    }
    if (run.end_time_s && solver.time() >= *run.end_time_s) stop_reason = "end time reached";
    if (run.max_steps && solver.steps() >= *run.max_steps) stop_reason = "step limit reached";
    if (!stop_reason.empty()) break;
    if (snapshot_every > 0 && solver.steps() > 0 && solver.steps() % snapshot_every == 0) files.snapshot();
    if (checkpoint_every > 0 && solver.steps() > 0 && solver.steps() % checkpoint_every == 0) files.checkpoint();
    // Every process stops at the same step, whichever received the signal first.
    if (const int signal = solver.domain().global_max(static_cast<int>(interrupt_signal)); signal != 0) {
      stop_reason = std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM");
      exit_code = 4;
      break;
    }
    try {
      solver.step();
    } catch (const NumericalFault& fault) {
      // Every process stops here at the same step (the solver agrees on faults); the
      // message is that of the lowest process that found one.
      const std::string message = solver.domain().first_message(fault.found_here, fault.what());
      if (root) std::cerr << "sphfrac: " << message << "\n";
      files.blowup();
      if (root)
        std::cerr << "sphfrac: state at the fault in " << options.output_dir
                  << "/blowup.h5; the last checkpoint is before it\n";
      stop_reason = "numerical fault";
      exit_code = 3;
      break;
    }
  }
  if (root) progress.finish();
  const double wall_s = seconds_since(t_start);
  files.peak();
  if (exit_code != 3) {  // after a fault the last checkpoint stays the one to restart from
    files.snapshot();
    files.checkpoint();
  }
  const auto cracked = cracked_particles(solver.domain(), files.local_rows());
  const SummaryFields run_fields = domain_fields(solver.domain(), solver.steps() - first_step,
                                                solver.particles().n_owned, solver.neighbors().list().total);
  if (!root) return exit_code;
  const std::string& folder = options.output_dir;
  write_text_atomically(folder + "/history.csv", experiment.history_csv(history));
  const RunTally tally{backend, ExecSpace().concurrency(), flaws, solver.steps(), first_step, restart != nullptr,
                       wall_s, solver.initial_dt(), stop_reason};
  write_run_summary(folder, config, specimen, tally, record, experiment, run_fields, cracked);
  std::cout << "sphfrac: " << stop_reason << " after " << solver.steps() << " steps, " << wall_s << " s; peak at "
            << experiment.progress_text(record.history, std::max(record.peak_row, 0L))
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
  std::string error;
  try {
    // Each process reads one block of rows.
    restart = read_checkpoint<Dim>(options.restart_path, world_rank(), world_ranks());
  } catch (const Hdf5Error& e) {
    error = e.what();
  }
#ifdef SPHFRAC_MPI
  // Each process reads its own block, so an impossible row may stop only some of them.
  error = lowest_ranked_message(MPI_COMM_WORLD, !error.empty(), error);
#endif
  if (!error.empty()) throw CaseError(error);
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
  // Each process builds its block of the particle ids only (the layout is the whole's).
  Specimen<Dim> specimen = build_specimen<Dim>(config, world_rank(), world_ranks());
  for (size_t f = 0; f < specimen.removed_by_flaw.size(); ++f)
    if (specimen.removed_by_flaw[f] == 0 && config.flaws[f].aperture_m > 0.0) {
      std::ostringstream spacing;
      spacing << specimen.spacing_m;
      throw CaseError("flaws[" + std::to_string(f) + "] removes no particle at specimen.particle_spacing_m = " +
                      spacing.str() + ": it lies between lattice sites; refine the spacing or widen its aperture_m");
    }
  const std::optional<Checkpoint<Dim>> restart = restart_checkpoint<Dim>(options);
  if (restart && restart->particles_in_file != specimen.particles_total)
    throw CaseError("the checkpoint holds " + std::to_string(restart->particles_in_file) +
                    " particles but its case (specimen.*, flaws) builds " + std::to_string(specimen.particles_total));
  const std::unique_ptr<Experiment> experiment = make_experiment(config, specimen);  // checks its keys
  std::error_code ec;  // under a regular file, read-only, ...: bad input, before any step
  fs::create_directories(options.output_dir, ec);
  if (ec) throw CaseError("cannot create output folder " + options.output_dir + ": " + ec.message());
  if (world_rank() == 0)
    if (const int removed = remove_stale_staging_files(options.output_dir))
      std::cout << "sphfrac: removed " << removed << " unfinished file(s) left by an earlier run\n";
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
