// The time loop of one case: build, step, record, stop. Physics lives in the kernels.
#include "run_case.hpp"

#include <unistd.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/backends.hpp"
#include "model_setup.hpp"
#include "outputs.hpp"
#include "solver.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

namespace fs = std::filesystem;
constexpr double tensile_crack_damage = 0.9;       // physics.md 2.13
constexpr double shear_crack_plastic_multiplier = 5e-3;  // kappa^p marking a shear-crack particle

struct HistoryRow {
  double time_s, axial_strain, axial_stress_Pa, platen_force_N, kinetic_energy_J;
  double damaged_fraction, plastic_fraction, dt_s;
  long step;
};

struct CrackEvent {
  double time_s, axial_stress_Pa, x_m, y_m, tip_distance_m;
};

double nearest_tip_distance(const Specimen& s, double x, double y) {
  double best = INFINITY;
  for (const auto& t : s.tips) best = std::min(best, std::hypot(x - t.x_m, y - t.y_m));
  return best;
}

// First crack of a kind: centroid of the marked particles when they first appear.
template <class Marked>
std::optional<CrackEvent> locate_first(const Particles<Kokkos::HostSpace, 2>& p,
                                       const Specimen& s, double time, double stress, Marked marked) {
  double sx = 0.0, sy = 0.0;
  int count = 0;
  for (int i = 0; i < p.count; ++i)
    if (p.kind(i) == kind_solid && marked(i)) {
      sx += p.x(i, 0);
      sy += p.x(i, 1);
      ++count;
    }
  if (count == 0) return std::nullopt;
  const double x = sx / count, y = sy / count;
  return CrackEvent{time, stress, x, y, nearest_tip_distance(s, x, y)};
}

// Orientation of marked particles 1-3 mm from where a crack started (principal axis of
// their positions), in degrees from vertical; NaN if fewer than 3 such particles.
template <class Marked>
double orientation_from_vertical_deg(const Particles<Kokkos::HostSpace, 2>& p, const CrackEvent& e,
                                     Marked marked) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < p.count; ++i) {
    if (p.kind(i) != kind_solid || !marked(i)) continue;
    const double r = std::hypot(p.x(i, 0) - e.x_m, p.x(i, 1) - e.y_m);
    if (r >= 1e-3 && r <= 3e-3) pts.emplace_back(p.x(i, 0), p.x(i, 1));
  }
  if (pts.size() < 3) return NAN;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : pts) cov += (q - mean) * (q - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  return std::acos(std::min(1.0, std::abs(axis.y()))) * 180.0 / M_PI;
}

std::string crack_json(const std::optional<CrackEvent>& e, double angle_from_vertical,
                       double flaw_angle_deg) {
  if (!e) return "null";
  // Flaw angle is from horizontal; the crack axis from vertical: fold into [0, 90].
  double from_flaw = std::fabs(90.0 - angle_from_vertical - flaw_angle_deg);
  from_flaw = std::fmod(from_flaw, 180.0);
  if (from_flaw > 90.0) from_flaw = 180.0 - from_flaw;
  return json_object({{"time_s", json_number(e->time_s)},
                      {"axial_stress_Pa", json_number(e->axial_stress_Pa)},
                      {"x_m", json_number(e->x_m)},
                      {"y_m", json_number(e->y_m)},
                      {"nearest_flaw_tip_distance_m", json_number(e->tip_distance_m)},
                      {"angle_from_vertical_deg", json_number(angle_from_vertical)},
                      {"angle_from_flaw_deg", json_number(std::isnan(angle_from_vertical) ? NAN : from_flaw)}});
}

template <class ExecSpace>
int run_on(const CaseConfig& config, const RunOptions& options, Specimen& specimen,
           const std::string& backend) {
  const long flaws = assign_weibull_flaws(config, specimen);
  const SolverConfig solver_config = make_solver_config(config, specimen);
  const auto t_start = std::chrono::steady_clock::now();
  Solver<ExecSpace, 2> solver(specimen.particles, solver_config);
  const MaterialModel& model = solver_config.material;
  const double width = specimen.loaded_width_m, height = specimen.loaded_height_m;
  const double thickness = config.specimen.thickness_m, v_p = config.loading.platen_speed_m_s;
  const bool terminal = isatty(STDOUT_FILENO);
  std::cout << "sphfrac: case " << config.name << " on " << backend << " (" << ExecSpace().concurrency()
            << " threads): " << specimen.solids << " solid + "
            << specimen.particles.count - specimen.solids << " platen particles, " << flaws
            << " flaws, dt = " << solver.dt() << " s" << std::endl;

  std::vector<HistoryRow> history;
  std::vector<SnapshotInfo> snapshots;
  auto host = create_host_copy(solver.particles());  // reused host mirror: no allocation in the loop
  auto peak_state = create_host_copy(solver.particles());
  double peak_stress = 0.0, strain_at_peak = 0.0;
  std::optional<CrackEvent> first_tensile, first_shear;
  auto damage_at = [&](const Particles<Kokkos::HostSpace, 2>& p, int i) {
    MaterialState s;
    s.damage_root = p.damage_root(i);
    s.n_active = p.flaw_active(i);
    s.n_flaws = p.flaw_count(i);
    return damage_of(model, s);
  };
  auto copy_state = [&](Particles<Kokkos::HostSpace, 2>& dst) {
    auto device = solver.particles();  // shallow: Views share the solver's data
    dst.for_each_field_with(device, [](auto& d, auto& src) { Kokkos::deep_copy(d, src); });
  };
  auto snapshot = [&](const std::string& name) {
    copy_state(host);
    write_snapshot(options.output_dir + "/" + name, host, model, solver.time(), solver.steps());
    snapshots.push_back({name, solver.time(), solver.steps(), host.count});
    write_text_atomically(options.output_dir + "/particles.xdmf", xdmf_for(snapshots));
  };

  const auto& run = config.run;
  const long history_every = config.output.history_every_steps;
  const long snapshot_every = config.output.snapshot_every_steps;
  std::string stop_reason;
  int exit_code = 0;
  double last_report = 0.0;
  for (;;) {
    if (solver.steps() % history_every == 0) {
      const Diagnostics d = solver.diagnostics();
      if (d.first_nonfinite >= 0) {
        auto p = create_host_copy(solver.particles());
        const int i = d.first_nonfinite;
        std::cerr << "sphfrac: numerical blow-up at step " << solver.steps() << ": particle id "
                  << p.id(i) << " at (" << p.x(i, 0) << ", " << p.x(i, 1)
                  << ") m has a non-finite position, velocity, density or stress\n";
        write_snapshot(options.output_dir + "/blowup.h5", p, model, solver.time(), solver.steps());
        exit_code = 3;
        stop_reason = "numerical blow-up";
        break;
      }
      HistoryRow row;
      row.time_s = solver.time();
      row.step = solver.steps();
      row.axial_strain = 2.0 * v_p * solver.time() / height;
      // Compression positive: the solid pushes the top platen up and the bottom one down.
      row.axial_stress_Pa = 0.5 * (d.top_platen_force - d.bottom_platen_force) / width;
      row.platen_force_N = d.top_platen_force * thickness;
      row.kinetic_energy_J = d.kinetic_energy * thickness;
      row.damaged_fraction = d.solids ? double(d.cracked) / d.solids : 0.0;
      row.plastic_fraction = d.solids ? double(d.plastic) / d.solids : 0.0;
      row.dt_s = solver.dt();
      history.push_back(row);
      const bool new_peak = row.axial_stress_Pa > peak_stress;
      if (new_peak) {
        peak_stress = row.axial_stress_Pa;
        strain_at_peak = row.axial_strain;
      }
      if (new_peak) copy_state(peak_state);
      const bool look_for_tensile = !first_tensile && d.cracked > 0;
      const bool look_for_shear = !first_shear && d.plastic > 0;
      if (look_for_tensile || look_for_shear) {
        copy_state(host);
        const auto& p = host;
        if (look_for_tensile)
          first_tensile = locate_first(p, specimen, row.time_s, row.axial_stress_Pa,
                                       [&](int i) { return damage_at(p, i) >= tensile_crack_damage; });
        if (look_for_shear)
          first_shear = locate_first(p, specimen, row.time_s, row.axial_stress_Pa, [&](int i) {
            return p.plastic_multiplier(i) >= shear_crack_plastic_multiplier &&
                   damage_at(p, i) < tensile_crack_damage;
          });
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (terminal || wall - last_report > 10.0) {
        last_report = wall;
        std::ostringstream line;
        line << "step " << solver.steps() << "  t = " << row.time_s << " s  strain = " << row.axial_strain
             << "  stress = " << row.axial_stress_Pa / 1e6 << " MPa  "
             << (wall > 0 ? solver.steps() * double(specimen.particles.count) / wall : 0.0)
             << " particle-steps/s";
        if (terminal) std::cout << "\r" << line.str() << "   " << std::flush;
        else std::cout << line.str() << std::endl;
      }
      if (run.stop_after_peak_fraction && peak_stress > 0.0 && row.axial_strain > strain_at_peak &&
          row.axial_stress_Pa < *run.stop_after_peak_fraction * peak_stress)
        stop_reason = "stress fell below the post-peak fraction";
      if (run.target_axial_strain && row.axial_strain >= *run.target_axial_strain)
        stop_reason = "target axial strain reached";
    }
    if (run.end_time_s && solver.time() >= *run.end_time_s) stop_reason = "end time reached";
    if (run.max_steps && solver.steps() >= *run.max_steps) stop_reason = "step limit reached";
    if (!stop_reason.empty()) break;
    if (snapshot_every > 0 && solver.steps() > 0 && solver.steps() % snapshot_every == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "snapshot_%08ld.h5", solver.steps());
      snapshot(name);
    }
    solver.step();
  }
  if (terminal) std::cout << "\n";
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (exit_code == 0) {
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%08ld.h5", solver.steps());
    snapshot(name);
  }
  write_snapshot(options.output_dir + "/peak.h5", peak_state, model, 0.0, 0);

  std::ostringstream csv;
  csv << "time_s,step,axial_strain,axial_stress_Pa,platen_force_N,kinetic_energy_J,damaged_fraction,"
         "plastic_fraction,dt_s\n";
  for (const auto& r : history) {
    char line[512];
    std::snprintf(line, sizeof line, "%.9e,%ld,%.9e,%.9e,%.9e,%.9e,%.6f,%.6f,%.6e\n", r.time_s, r.step,
                  r.axial_strain, r.axial_stress_Pa, r.platen_force_N, r.kinetic_energy_J,
                  r.damaged_fraction, r.plastic_fraction, r.dt_s);
    csv << line;
  }
  write_text_atomically(options.output_dir + "/history.csv", csv.str());

  // Secant modulus between 10% and 50% of the peak on the rising branch.
  double modulus = NAN;
  {
    const HistoryRow *lo = nullptr, *hi = nullptr;
    for (const auto& r : history) {
      if (r.axial_strain > strain_at_peak) break;
      if (!lo && r.axial_stress_Pa >= 0.1 * peak_stress) lo = &r;
      if (!hi && r.axial_stress_Pa >= 0.5 * peak_stress) hi = &r;
    }
    if (lo && hi && hi->axial_strain > lo->axial_strain)
      modulus = (hi->axial_stress_Pa - lo->axial_stress_Pa) / (hi->axial_strain - lo->axial_strain);
  }
  // Crack orientations from the final state near where each crack started.
  copy_state(host);
  const auto& final_state = host;
  const double flaw_angle = config.flaws.empty() ? 0.0 : config.flaws.front().angle_deg;
  const double tensile_angle = first_tensile ? orientation_from_vertical_deg(final_state, *first_tensile, [&](int i) {
    return damage_at(final_state, i) >= tensile_crack_damage;
  }) : NAN;
  const double shear_angle = first_shear ? orientation_from_vertical_deg(final_state, *first_shear, [&](int i) {
    return final_state.plastic_multiplier(i) >= shear_crack_plastic_multiplier;
  }) : NAN;
  int tensile = 0, shear = 0, mixed = 0;
  for (int i = 0; i < final_state.count; ++i) {
    if (final_state.kind(i) != kind_solid) continue;
    const bool t = damage_at(final_state, i) >= tensile_crack_damage;
    const bool s = final_state.plastic_multiplier(i) >= shear_crack_plastic_multiplier;
    tensile += t && !s;
    shear += s && !t;
    mixed += t && s;
  }
  const long steps = solver.steps();
  const std::string summary = json_object({
      {"case", json_string(config.name)},
      {"backend", json_string(backend)},
      {"threads", std::to_string(ExecSpace().concurrency())},
      {"particles", std::to_string(specimen.particles.count)},
      {"solid_particles", std::to_string(specimen.solids)},
      {"flaws", std::to_string(flaws)},
      {"steps", std::to_string(steps)},
      {"wall_s", json_number(wall_s)},
      {"particle_steps_per_s", json_number(steps * double(specimen.particles.count) / wall_s)},
      {"stop_reason", json_string(stop_reason)},
      {"peak_axial_stress_Pa", json_number(peak_stress)},
      {"strain_at_peak", json_number(strain_at_peak)},
      {"apparent_modulus_Pa", json_number(modulus)},
      {"first_tensile_crack", crack_json(first_tensile, tensile_angle, flaw_angle)},
      {"first_shear_crack", crack_json(first_shear, shear_angle, flaw_angle)},
      {"cracks_particles", json_object({{"tensile", std::to_string(tensile)},
                                        {"shear", std::to_string(shear)},
                                        {"mixed", std::to_string(mixed)}})},
  });
  write_text_atomically(options.output_dir + "/summary.json", summary + "\n");
  std::cout << "sphfrac: " << stop_reason << " after " << steps << " steps, " << wall_s
            << " s; peak axial stress " << peak_stress / 1e6 << " MPa at strain " << strain_at_peak
            << "\nsphfrac: outputs in " << options.output_dir << "\n";
  if (!options.plot_script.empty() && exit_code == 0) {
    const std::string cmd = "/usr/bin/python3 '" + options.plot_script + "' '" + options.output_dir + "'";
    if (std::system(cmd.c_str()) != 0)
      std::cout << "sphfrac: pictures not made (needs python3-h5py and python3-matplotlib)\n";
  }
  return exit_code;
}

}  // namespace

int run_case(const CaseConfig& config, const RunOptions& options) {
  const std::string backend = options.backend.empty() ? default_backend() : options.backend;
  Specimen specimen = build_specimen(config);
  fs::create_directories(options.output_dir);
  int code = 0;
  with_backend(backend, [&](auto exec) { code = run_on<decltype(exec)>(config, options, specimen, backend); });
  return code;
}

}  // namespace sphfrac
