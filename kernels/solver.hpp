#pragma once
// The time stepper: owns the particles and the neighbour list of one backend and runs
// the stages of one step in order (design.md 1). Physics lives in the stages and the
// material laws; this class only sequences them.
#include <vector>

#include "core/reorder.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/boundary.hpp"
#include "stages/diagnostics.hpp"
#include "stages/integrator.hpp"
#include "stages/pair_pass_momentum.hpp"
#include "stages/pair_pass_rates.hpp"
#include "stages/particle_pass.hpp"

namespace sphfrac {

struct SolverConfig {
  SphNumerics numerics;
  MaterialModel material;
  double skin_m = 0.0;          // Verlet skin; 0 rebuilds every time anything moves
  double fixed_dt_s = 0.0;      // > 0: constant time step instead of the CFL bound (R46)
  Contact contact = Contact::frictionless;  // platen contact, if there are boundary particles
  double platen_ramp_time_s = 0.0;  // platen speed rises linearly from 0 over this time
  CrackMarks crack_marks;
  std::vector<Segment> cuts;    // segments no pair may cross (2-D)
};

template <class ExecSpace, int Dim>
class Solver {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using ParticlesT = Particles<memory_space, Dim>;

  Solver(const Particles<Kokkos::HostSpace, Dim>& initial, SolverConfig config)
      : config_(std::move(config)),
        particles_(create_device_copy<memory_space>(initial)),
        builder_(initial.count, 2.0, config_.skin_m, cuts_to_device(config_.cuts)) {
    const auto& e = config_.material.elastic;
    p_wave_modulus_ = e.bulk_Pa + 4.0 * e.shear_Pa / 3.0;
    // Put particles in cell order once, so neighbour loops touch nearby memory.
    builder_.build(particles_);
    particles_ = reordered<ExecSpace, Dim>(particles_, builder_.cell_order());
    builder_.build(particles_);
    Kokkos::deep_copy(exec_, particles_.x_initial, particles_.x);
    update_stresses(0.0);
    compute_forces();
    dt_ = next_dt(step_limits<ExecSpace, Dim>(exec_, particles_, builder_.positions_at_build(),
                                              config_.numerics.cfl, p_wave_modulus_));
  }

  // One kick-drift-kick step (R45).
  void step() {
    const double dt = dt_;
    kick<ExecSpace, Dim>(exec_, particles_, 0.5 * dt);
    drift<ExecSpace, Dim>(exec_, particles_, dt);
    const StepLimits limits = step_limits<ExecSpace, Dim>(
        exec_, particles_, builder_.positions_at_build(), config_.numerics.cfl, p_wave_modulus_);
    if (limits.max_displacement2 > builder_.rebuild_threshold_squared()) builder_.build(particles_);
    with_kernel<Dim>(config_.numerics.kernel, [&](auto kernel) {
      compute_rates<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.numerics, kernel);
    });
    update_stresses(dt);
    record_crack_times<ExecSpace, Dim>(exec_, particles_, config_.material, config_.crack_marks, time_ + dt);
    compute_forces();
    kick<ExecSpace, Dim>(exec_, particles_, 0.5 * dt);
    time_ += dt;
    ++steps_;
    dt_ = next_dt(limits);
  }

  // Reductions for the history: platen forces, energy, crack fractions, strain gauge over
  // |initial position along the loading axis| < gauge_half_length_m (a host sync).
  Diagnostics diagnostics(double gauge_half_length_m = 0.0) const {
    return compute_diagnostics<ExecSpace, Dim>(exec_, particles_, gauge_half_length_m);
  }

  // Platen displacement per unit prescribed speed up to time t (integral of the ramp).
  double platen_travel_per_speed(double t) const {
    const double ramp = config_.platen_ramp_time_s;
    if (ramp <= 0.0) return t;
    return t < ramp ? 0.5 * t * t / ramp : t - 0.5 * ramp;
  }

  const ParticlesT& particles() const { return particles_; }
  const NeighborBuilder<ExecSpace, Dim>& neighbors() const { return builder_; }
  const SolverConfig& config() const { return config_; }
  double time() const { return time_; }
  double dt() const { return dt_; }
  long steps() const { return steps_; }

 private:
  static Kokkos::View<Segment*, memory_space> cuts_to_device(const std::vector<Segment>& cuts) {
    Kokkos::View<Segment*, memory_space> d("solver::cuts", cuts.size());
    auto h = Kokkos::create_mirror_view(d);
    for (size_t k = 0; k < cuts.size(); ++k) h(k) = cuts[k];
    Kokkos::deep_copy(d, h);
    return d;
  }
  void update_stresses(double dt) {
    update_particles<ExecSpace, Dim>(exec_, particles_, config_.material, config_.numerics, dt);
    update_platen_particles<ExecSpace, Dim>(exec_, particles_, builder_.list(), config_.contact,
                                            platen_speed_scale(time_ + dt));
  }
  void compute_forces() {
    prepare_pair_terms<ExecSpace, Dim>(exec_, particles_, p_wave_modulus_);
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
  double p_wave_modulus_ = 0.0;
  double dt_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace sphfrac
