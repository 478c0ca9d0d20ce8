// Runs a fixed 100-step case on one backend and writes the final state, or compares
// such states: the same case must give the same state on every backend and thread
// count, to 1e-12 relative (neighbour sums run in a fixed order, no atomics).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "core/backends.hpp"
#include "lattice.hpp"
#include "material/weibull_flaws.hpp"
#include "solver.hpp"

namespace {

using namespace sphfrac;

std::vector<double> run_case(const std::string& backend) {
  const double dp = 1e-3;
  auto host = testing::square_lattice(40, 30, dp, 1.3, 1600.0);
  testing::jitter(host, 0.05 * dp, 17);
  for (int k = 0; k < host.n_owned; ++k) {
    host.v(k, 0) = 12.0 * std::sin(0.37 * k);
    host.v(k, 1) = 9.0 * std::cos(0.11 * k);
  }
  // The full model: random velocities of a few m/s load particles past yield and past
  // their weakest flaws, so plasticity and damage are part of what must agree.
  SolverConfig config;
  config.numerics.reference_spacing_m = dp;
  config.skin_m = 0.1 * 1.3 * dp;
  auto& m = config.material;
  m.elastic = ElasticModuli::from_young_poisson(5.96e9, 0.2);
  m.density0_kg_m3 = 1600.0;
  m.plasticity = Plasticity::drucker_prager;
  m.drucker_prager = DruckerPragerParams::plane_strain(0.5236, 10.77e6, 0.0);
  m.damage = Damage::grady_kipp;
  const std::vector<double> volumes(host.n_owned, dp * dp * 0.0254);
  const auto flaws = assign_flaws(volumes, 9.0, weibull_k_from_strength(3.2e6, 5.96e9, 9.0, host.n_owned * volumes[0]), 7);
  for (int k = 0; k < host.n_owned; ++k) {
    host.flaw_eps_min(k) = flaws.per_particle[k].eps_min;
    host.flaw_eps_max(k) = flaws.per_particle[k].eps_max;
    host.flaw_count(k) = flaws.per_particle[k].n_flaws;
  }
  std::vector<double> state;
  with_backend(backend, [&](auto exec) {
    using ExecSpace = decltype(exec);
    Solver<ExecSpace, 2> solver(host, config);
    for (int n = 0; n < 100; ++n) solver.step();
    auto p = create_host_copy(solver.particles());
    // Rows in particle-identity order, whatever order the solver keeps them in.
    constexpr size_t width = 10;
    state.assign(static_cast<size_t>(p.n_owned) * width, 0.0);
    int damaged = 0, plastic = 0;
    for (int k = 0; k < p.n_owned; ++k) {
      double* row = &state[static_cast<size_t>(p.id(k)) * width];
      row[0] = p.x(k, 0); row[1] = p.x(k, 1); row[2] = p.v(k, 0); row[3] = p.v(k, 1);
      row[4] = p.rho(k); row[5] = p.stress(k, 0); row[6] = p.stress(k, 1); row[7] = p.stress(k, 2);
      row[8] = p.damage_root(k); row[9] = p.plastic_multiplier(k);
      damaged += p.damage_root(k) > 0.0;
      plastic += p.plastic_multiplier(k) > 0.0;
    }
    std::cout << "determinism_probe: " << damaged << " damaged and " << plastic << " plastic particles\n";
    std::cout << "determinism_probe: " << backend << " with " << exec.concurrency()
              << " threads, " << solver.steps() << " steps, " << solver.neighbors().builds()
              << " neighbour builds\n";
  });
  return state;
}

std::vector<double> read_state(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<double> s;
  double v;
  while (in.read(reinterpret_cast<char*>(&v), sizeof v)) s.push_back(v);
  return s;
}

// Largest |a - b| / (|a| + |b| + floor) over corresponding entries, per quantity.
int compare(const std::vector<std::string>& paths) {
  const auto reference = read_state(paths[0]);
  if (reference.empty()) {
    std::cerr << "empty state " << paths[0] << "\n";
    return 1;
  }
  int failures = 0;
  for (size_t f = 1; f < paths.size(); ++f) {
    const auto other = read_state(paths[f]);
    if (other.size() != reference.size()) {
      std::cerr << paths[f] << ": size differs\n";
      return 1;
    }
    double worst = 0.0;
    for (size_t i = 0; i < reference.size(); ++i) {
      const double scale = std::abs(reference[i]) + std::abs(other[i]) + 1e-300;
      worst = std::max(worst, std::abs(reference[i] - other[i]) / scale);
    }
    std::cout << paths[0] << " vs " << paths[f] << ": largest relative difference " << worst << "\n";
    if (!(worst <= 1e-12)) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() >= 3 && args[0] == "--compare") return compare({args.begin() + 1, args.end()});
  if (args.size() != 2) {
    std::cerr << "usage: determinism_probe BACKEND OUTFILE | --compare REF OTHER...\n";
    return 2;
  }
  const auto state = run_case(args[0]);
  std::ofstream out(args[1], std::ios::binary);
  out.write(reinterpret_cast<const char*>(state.data()),
            static_cast<std::streamsize>(state.size() * sizeof(double)));
  return out ? 0 : 1;
}
