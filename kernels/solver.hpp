#pragma once
// The time stepper: owns the particles and the neighbour list of one backend and runs
// the stages of one step in order (design.md 1). Physics lives in the stages and the
// material laws; this class only sequences them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/numerical_fault.hpp"
#include "core/readable_number.hpp"
#include "core/reorder.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/boundary.hpp"
#include "stages/measurements.hpp"
#include "stages/integrator.hpp"
#include "stages/pair_kernels.hpp"
#include "stages/pair_pass_momentum.hpp"
#include "stages/pair_pass_rates.hpp"
#include "stages/particle_pass.hpp"
#include "stages/softening_onset.hpp"

namespace sphfrac {

struct SolverConfig {
  SphNumerics numerics;
  MaterialModel material;
  double skin_m = 0.0;          // Verlet skin; 0 rebuilds every time anything moves
  double fixed_dt_s = 0.0;      // > 0: constant time step instead of the CFL bound (R46)
  Contact contact = Contact::frictionless;  // platen contact, if there are boundary particles
  PlatenFace platen_face;                   // flat platens by default
  double platen_ramp_time_s = 0.0;  // platen speed rises linearly from 0 over this time
  CrackMarks crack_marks;
  std::vector<Segment> cuts;    // segments no pair may cross (2-D)
  CutFrame cut_frame = CutFrame::reference;  // positions the cuts are tested against
  Periodicity periodicity;      // axes that wrap (ghost images), none by default
};

// Everything a Solver needs to continue a run exactly (host copy, for checkpoints): the
// owned particles' checkpointed fields in the solver's own order, the positions the
// neighbour list was last built from, and the stepping scalars. No ghosts: the restarted
// solver makes them again from the positions at the last build.
template <int Dim>
struct SolverState {
  Particles<Kokkos::HostSpace, Dim> particles;
  Kokkos::View<double* [Dim], Kokkos::HostSpace> positions_at_build;
  double time_s = 0.0, dt_s = 0.0, initial_dt_s = 0.0;
  long steps = 0;
  int initial_max_neighbors = 0;
  DomainBounds<Dim> bounds{};

  SolverState() = default;
  explicit SolverState(int n) : particles(n), positions_at_build("positions_at_build", n) {}
};

// Domain: SerialDomain (one process, optional periodic axes) or MpiDomain (the particles
// of one process of many, already partitioned: MpiDomain::partition).
template <class ExecSpace, int Dim, class Domain = SerialDomain<ExecSpace, Dim>>
class Solver {
 public:
  using execution_space = ExecSpace;
  using memory_space = typename ExecSpace::memory_space;
  using ParticlesT = Particles<memory_space, Dim>;
  using DomainT = Domain;

  // A new run from the initial particles (any order; this process's share of them).
  Solver(const Particles<Kokkos::HostSpace, Dim>& initial, SolverConfig config, DomainT domain = DomainT())
      : Solver(initial, std::move(config), Unstarted{}) {
    // The reference configuration (crack records, strain gauge, cuts) is the initial one.
    Kokkos::deep_copy(exec_, particles_.x_initial, particles_.x);
    domain_ = std::move(domain);
    domain_.reset(domain_around(initial, domain_), config_.periodicity);
    config_.numerics.uniform_smoothing_length_m = uniform_smoothing_length(initial, domain_);
    // Put particles in cell order once (before there are ghosts), so neighbour loops
    // touch nearby memory.
    builder_.build(particles_, domain_);
    particles_ = reordered<ExecSpace, Dim>(particles_, builder_.cell_order());
    rebuild_neighbors();
    update_stresses(0.0);
    // Pair pass 2 reads what pair pass 1 leaves (the kernel values, the interface sums of
    // RF3); its rates are scratch that the first step computes again.
    with_kernel<Dim>(config_.numerics.kernel, [&](auto kernel) {
      compute_rates<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.numerics, kernel);
    });
    compute_forces();
    initial_max_neighbors_ = domain_.global_max(builder_.list().max_count);
    dt_ = next_dt(global_step_limits(0.0));
    initial_dt_ = dt_;
  }

  // Continues the run saved by save_state, with the same config: the same particle order
  // and the ghosts and neighbour list rebuilt from the same positions give the same steps,
  // bit for bit. (The ghost rows' contents are refreshed before anything reads them.)
  Solver(const SolverState<Dim>& state, SolverConfig config, DomainT domain = DomainT())
      : Solver(state.particles, std::move(config), Unstarted{}) {
    const int n = particles_.n_owned;
    Kokkos::View<double* [Dim], memory_space> x_now("x_now", n);
    Kokkos::deep_copy(exec_, x_now, particles_.x);
    copy_view(particles_.x, state.positions_at_build);
    domain_ = std::move(domain);
    domain_.reset(state.bounds, config_.periodicity);
    config_.numerics.uniform_smoothing_length_m = uniform_smoothing_length(state.particles, domain_);
    rebuild_neighbors();  // wraps nothing: the positions were wrapped before that build
    Kokkos::deep_copy(exec_, leading_rows(particles_.x, n), x_now);
    time_ = state.time_s;
    dt_ = state.dt_s;
    initial_dt_ = state.initial_dt_s;
    steps_ = state.steps;
    initial_max_neighbors_ = state.initial_max_neighbors;
  }

  // Copies the state of the owned rows into `state` (allocated once with their count).
  void save_state(SolverState<Dim>& state) const {
    const int n = particles_.n_owned;
    copy_leading_rows(state.particles, particles_, n, field_checkpointed);
    copy_view(state.positions_at_build, leading_rows(builder_.positions_at_build(), n));
    state.time_s = time_;
    state.dt_s = dt_;
    state.initial_dt_s = initial_dt_;
    state.steps = steps_;
    state.initial_max_neighbors = initial_max_neighbors_;
    state.bounds = domain_.local_box();
  }

  // One kick-drift-kick step (R45).
  void step() {
    const double dt = dt_;
    const StepLimits limits = global_step_limits(dt);
    kick<ExecSpace, Dim>(exec_, particles_, 0.5 * dt);
    drift<ExecSpace, Dim>(exec_, particles_, dt);
    if (limits.max_displacement2 > builder_.rebuild_threshold_squared()) {
      rebuild_neighbors();  // sends the ghosts every halo field
      // Particles piling up (tensile instability, a collapsed crack face) before a crash.
      const int most_neighbors = domain_.global_max(builder_.list().max_count);
      if (most_neighbors > 4 * initial_max_neighbors_) {
        if (builder_.list().max_count == most_neighbors)
          fault(-1, "neighbour count " + std::to_string(most_neighbors) + " beyond 4x the initial " +
                        std::to_string(initial_max_neighbors_));
        fault_elsewhere();
      }
    } else {
      domain_.template exchange_halo<field_halo_drifted>(particles_);
    }
    with_kernel<Dim>(config_.numerics.kernel, [&](auto kernel) {
      compute_rates<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.numerics, kernel);
    });
    update_stresses(dt);
    compute_forces();
    kick<ExecSpace, Dim>(exec_, particles_, 0.5 * dt);
    time_ += dt;
    ++steps_;
    dt_ = next_dt(limits);
    if (!(dt_ > 1e-3 * initial_dt_))
      fault(-1, "time step collapsed to " + format_number(dt_) + " s (initially " + format_number(initial_dt_) + " s)");
  }

  // The history's reductions an experiment declares (stages/measurements.hpp; a host sync).
  MeasuredValues measure(const MeasurementList& list) const {
    return sphfrac::measure<ExecSpace, Dim>(exec_, particles_, domain_, list);
  }

  // Platen displacement per unit prescribed speed up to time t (integral of the ramp).
  double platen_travel_per_speed(double t) const {
    const double ramp = config_.platen_ramp_time_s;
    if (ramp <= 0.0) return t;
    return t < ramp ? 0.5 * t * t / ramp : t - 0.5 * ramp;
  }

  const ParticlesT& particles() const { return particles_; }
  const NeighborBuilder<ExecSpace, Dim>& neighbors() const { return builder_; }
  const DomainT& domain() const { return domain_; }
  const SolverConfig& config() const { return config_; }
  double time() const { return time_; }
  double dt() const { return dt_; }
  // The first step's, from the smallest particle's h (R46): what a refined run pays for its finest zone.
  double initial_dt() const { return initial_dt_; }
  long steps() const { return steps_; }

 private:
  // What both public constructors share: particles on the device, an empty neighbour list.
  struct Unstarted {};
  Solver(const Particles<Kokkos::HostSpace, Dim>& particles, SolverConfig config, Unstarted)
      : config_(std::move(config)),
        particles_(create_device_copy<memory_space>(particles)),
        builder_(particles.n_total, kernel_support_over_h(config_.numerics.kernel), config_.skin_m,
                 segments_to_device<memory_space>(config_.cuts),
                 config_.cut_frame),
        onset_bins_(nonlocal_onset() ? particles.n_total : 0, 0.0,
                    config_.material.drucker_prager.onset_averaging_radius_m + config_.skin_m, builder_.bins().cuts,
                    config_.cut_frame) {
    p_wave_modulus_ = config_.material.elastic.p_wave_modulus();
    if (config_.periodicity.any() && !config_.cuts.empty())
      throw std::invalid_argument("solver: cuts are not imaged across periodic faces; a run has cuts or periodic axes");
  }

  // Wraps the owned particles, makes the ghosts (periodic images) and lists neighbours.
  // The onset stage's cells (R + skin) too, with ghosts that far out.
  void rebuild_neighbors() {
    const double reach = builder_.cell_size(particles_, domain_);
    if (nonlocal_onset()) {
      domain_.update_ghosts(particles_, std::max(reach, onset_bins_.cell_size(particles_, domain_)));
      onset_bins_.bin(particles_, domain_);
    } else {
      domain_.update_ghosts(particles_, reach);
    }
    builder_.build(particles_, domain_);
  }
  bool nonlocal_onset() const {
    return config_.material.plasticity == Plasticity::drucker_prager &&
           config_.material.drucker_prager.onset_averaging_radius_m > 0.0;
  }

  // The bounding box of the initial particles of every process, grown by its largest
  // extent on every side.
  static DomainBounds<Dim> domain_around(const Particles<Kokkos::HostSpace, Dim>& p, const DomainT& domain) {
    DomainBounds<Dim> b;
    double extent = 0.0;
    for (int d = 0; d < Dim; ++d) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = 0; i < p.n_owned; ++i) {
        lo = std::min(lo, p.x(i, d));
        hi = std::max(hi, p.x(i, d));
      }
      b.lo[d] = domain.global_min(lo);
      b.hi[d] = domain.global_max(hi);
      if (!(b.lo[d] <= b.hi[d])) b.lo[d] = b.hi[d] = 0.0;  // no particles at all
      extent = std::max(extent, b.hi[d] - b.lo[d]);
    }
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] -= extent;
      b.hi[d] += extent;
    }
    return b;
  }

  // Throws NumericalFault naming the particle (index i, or the fastest one if i < 0) and
  // its first non-finite field, or `reason`. Only reached when the run is lost, so the
  // host copy here costs nothing that matters.
  [[noreturn]] void fault(int i, const std::string& reason) const {
    const auto p = create_host_copy(particles_);
    if (i < 0) {
      i = 0;
      for (int k = 1; k < p.n_owned; ++k) {
        double s = 0.0, best = 0.0;
        for (int d = 0; d < Dim; ++d) {
          s += p.v(k, d) * p.v(k, d);
          best += p.v(i, d) * p.v(i, d);
        }
        if (!(s <= best)) i = k;  // NaN speed wins
      }
    }
    std::string field = reason;
    auto check = [&](const char* name, double value) {
      if (field.empty() && !std::isfinite(value)) field = std::string(name) + " is " + format_number(value);
    };
    for (int d = 0; d < Dim; ++d) check("position", p.x(i, d));
    for (int d = 0; d < Dim; ++d) check("velocity", p.v(i, d));
    check("density", p.rho(i));
    for (int c = 0; c < ParticlesT::n_stress; ++c) check("stress", p.stress(i, c));
    check("damage", p.damage_root(i));
    check("plastic multiplier", p.plastic_multiplier(i));
    if (field.empty()) field = "position left the domain (the initial box grown by its size on every side)";
    std::ostringstream msg;
    msg << "numerical fault at step " << steps_ << " (t = " << time_ << " s): particle id " << p.id(i) << " at (";
    for (int d = 0; d < Dim; ++d) msg << (d ? ", " : "") << p.x(i, d);
    msg << ") m: " << field;
    throw NumericalFault(msg.str(), steps_, p.id(i));
  }
  [[noreturn]] void fault_elsewhere() const {
    throw NumericalFault("numerical fault on another process at step " + std::to_string(steps_), steps_, -1, false);
  }

  // The time step bound and the largest displacement since the last build over every
  // process, so that all take the same step and rebuild their lists at the same step.
  StepLimits global_step_limits(double dt) const {
    StepLimits limits = step_limits<ExecSpace, Dim>(exec_, particles_, builder_.positions_at_build(),
                                                    config_.numerics.cfl, p_wave_modulus_, domain_.local_box(), dt);
    // A fault found here stops every process at this step: a negative bound carries it
    // through the minimum every process takes anyway.
    const bool found_here = limits.first_fault >= 0;
    limits.dt_max = domain_.global_min(found_here ? -1.0 : limits.dt_max);
    if (limits.dt_max < 0.0) {
      if (found_here) fault(limits.first_fault, "");
      fault_elsewhere();
    }
    limits.max_displacement2 = domain_.global_max(limits.max_displacement2);
    return limits;
  }

  // h if every particle of every process has the same smoothing length, else 0.
  static double uniform_smoothing_length(const Particles<Kokkos::HostSpace, Dim>& p, const DomainT& domain) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < p.n_owned; ++i) {
      lo = std::min(lo, p.h(i));
      hi = std::max(hi, p.h(i));
    }
    lo = domain.global_min(lo);
    hi = domain.global_max(hi);
    return lo == hi ? lo : 0.0;
  }
  // The stresses at the end of the step of length dt (0: refresh the pair-term rows only).
  void update_stresses(double dt) {
    // kappa^p of the last step, the ghosts' refreshed after the drift.
    if (dt > 0.0 && nonlocal_onset())
      mark_softening_onsets<ExecSpace, Dim>(exec_, particles_, onset_bins_.bins(), config_.material.drucker_prager);
    update_particles<ExecSpace, Dim>(exec_, particles_, config_.material, config_.numerics, config_.crack_marks,
                                     p_wave_modulus_, {dt, time_ + dt, steps_ + 1});
    // The platen pass reads its nearest solid's new state, which may be a ghost's.
    domain_.template exchange_halo<field_halo_particle_pass>(particles_);
    update_platen_particles<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.material, p_wave_modulus_,
                                            config_.contact, config_.platen_face, platen_speed_scale(time_ + dt),
                                            platen_travel_per_speed(time_ + dt));
  }
  void compute_forces() {
    domain_.template exchange_halo<field_halo_platen_pass>(particles_);  // the platen particles' new rows
    with_kernel<Dim>(config_.numerics.kernel, [&](auto kernel) {
      compute_accelerations<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.numerics, kernel);
    });
  }
  double platen_speed_scale(double t) const {
    const double ramp = config_.platen_ramp_time_s;
    return ramp > 0.0 && t < ramp ? t / ramp : 1.0;
  }
  double next_dt(const StepLimits& limits) const {
    return config_.fixed_dt_s > 0.0 ? config_.fixed_dt_s : limits.dt_max;
  }

  ExecSpace exec_;
  SolverConfig config_;
  ParticlesT particles_;
  NeighborBuilder<ExecSpace, Dim> builder_;
  NeighborBuilder<ExecSpace, Dim> onset_bins_;  // binned only, and only for a nonlocal onset
  double p_wave_modulus_ = 0.0;
  DomainT domain_;
  int initial_max_neighbors_ = 0;
  double initial_dt_ = 0.0;
  double dt_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace sphfrac
