// Runs a fixed 100-step case on one backend and writes the final state, or compares
// such states: the same case must give the same state on every backend and thread
// count, to 1e-12 relative (neighbour sums run in a fixed order, no atomics). In an MPI
// build, `--mpi` runs it on every process of mpirun (MpiDomain), and the state gathered
// by particle identity must equal the one-process state bit for bit (`--compare --exact`).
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
#ifdef SPHFRAC_MPI
#include "domain/mpi_domain.hpp"
#endif

namespace {

using namespace sphfrac;

// The full model on a jittered block: random velocities of a few m/s load particles past
// yield and past their weakest flaws, so plasticity and damage are part of what must agree.
Particles<Kokkos::HostSpace, 2> initial_block(SolverConfig& config) {
  const double dp = 1e-3;
  auto host = testing::square_lattice(40, 30, dp, 1.3, 1600.0);
  testing::jitter(host, 0.05 * dp, 17);
  for (int k = 0; k < host.n_owned; ++k) {
    host.v(k, 0) = 12.0 * std::sin(0.37 * k);
    host.v(k, 1) = 9.0 * std::cos(0.11 * k);
  }
  config.skin_m = 0.1 * 1.3 * dp;
  auto& m = config.material;
  m.elastic = ElasticModuli::from_young_poisson(5.96e9, 0.2);
  m.density0_kg_m3 = 1600.0;
  m.plasticity = Plasticity::drucker_prager;
  m.drucker_prager = DruckerPragerParams::plane_strain(0.5236, 10.77e6, 0.0);
  // Softening from a nonlocal onset (R47): its averages reach over ghosts 6 spacings out, twice the
  // neighbour search's.
  m.drucker_prager.softening_Pa = 1e9;
  m.drucker_prager.residual_cohesion_Pa = 0.2 * m.drucker_prager.cohesion_Pa;
  m.drucker_prager.softening_onset = 3e-3;
  m.drucker_prager.onset_averaging_radius_m = 6.0 * dp;
  m.damage = Damage::grady_kipp;
  const std::vector<double> volumes(host.n_owned, dp * dp * 0.0254);
  const auto flaws = assign_flaws(volumes, 9.0, weibull_k_from_strength(3.2e6, 5.96e9, 9.0, host.n_owned * volumes[0]), 7);
  for (int k = 0; k < host.n_owned; ++k) {
    host.flaw_eps_min(k) = flaws.per_particle[k].flaw_eps_min;
    host.flaw_eps_max(k) = flaws.per_particle[k].flaw_eps_max;
    host.flaw_count(k) = flaws.per_particle[k].flaw_count;
  }
  return host;
}

// Rows in particle-identity order, whatever order (or process) the solver kept them in.
std::vector<double> state_by_id(const Particles<Kokkos::HostSpace, 2>& p) {
  constexpr size_t width = 11;
  std::vector<double> state(static_cast<size_t>(p.n_owned) * width, 0.0);
  int damaged = 0, plastic = 0, softening = 0;
  for (int k = 0; k < p.n_owned; ++k) {
    double* row = &state[static_cast<size_t>(p.id(k)) * width];
    row[0] = p.x(k, 0); row[1] = p.x(k, 1); row[2] = p.v(k, 0); row[3] = p.v(k, 1);
    row[4] = p.rho(k); row[5] = p.stress(k, 0); row[6] = p.stress(k, 1); row[7] = p.stress(k, 2);
    row[8] = p.damage_root(k); row[9] = p.plastic_multiplier(k); row[10] = p.softening_onset(k);
    damaged += p.damage_root(k) > 0.0;
    plastic += p.plastic_multiplier(k) > 0.0;
    softening += p.softening_onset(k) > 0.0;
  }
  std::cout << "determinism_probe: " << damaged << " damaged, " << plastic << " plastic and " << softening
            << " softening particles\n";
  return state;
}

std::vector<double> run_case(const std::string& backend) {
  SolverConfig config;
  const auto host = initial_block(config);
  std::vector<double> state;
  with_backend(backend, [&](auto exec) {
    using ExecSpace = decltype(exec);
    Solver<ExecSpace, 2> solver(host, config);
    for (int n = 0; n < 100; ++n) solver.step();
    state = state_by_id(create_host_copy(solver.particles()));
    std::cout << "determinism_probe: " << backend << " with " << exec.concurrency()
              << " threads, " << solver.steps() << " steps, " << solver.neighbors().builds()
              << " neighbour builds\n";
  });
  return state;
}

#ifdef SPHFRAC_MPI
// How the processes start.
enum class MpiStart {
  boxes,      // each with the particles of its RCB box
  scrambled,  // each with every ranks-th particle, so that nearly all migrate at the first build
  lopsided,   // boxes cut from the lower-left quarter of the block only, so that the
              // outer boxes get the rest at the first build and the domain must re-balance
};

// The same case on every process of the communicator; the state on rank 0, empty elsewhere.
// Fails (empty state) if a lopsided start did not re-balance.
std::vector<double> run_case_mpi(const std::string& backend, MpiStart start) {
  SolverConfig config;
  const auto host = initial_block(config);
  std::vector<double> state;
  with_backend(backend, [&](auto exec) {
    using ExecSpace = decltype(exec);
    using Domain = MpiDomain<ExecSpace, 2>;
    Domain domain;
    auto mine = domain.partition_shared(host);
    if (start != MpiStart::boxes) {
      mine = Particles<Kokkos::HostSpace, 2>((host.n_owned - domain.rank() + domain.ranks() - 1) / domain.ranks());
      for (int k = 0; k < mine.n_owned; ++k)
        copy_row_of<0>(mine, host, k, domain.rank() + k * domain.ranks());
    }
    if (start == MpiStart::lopsided) {
      double middle[2] = {0.0, 0.0};
      for (int i = 0; i < host.n_owned; ++i)
        for (int d = 0; d < 2; ++d) middle[d] += host.x(i, d) / host.n_owned;
      Kokkos::View<double* [2], Kokkos::HostSpace> corner("corner", mine.n_owned);
      std::vector<int> ids;
      for (int k = 0; k < mine.n_owned; ++k)
        if (mine.x(k, 0) < middle[0] && mine.x(k, 1) < middle[1]) {
          for (int d = 0; d < 2; ++d) corner(ids.size(), d) = mine.x(k, d);
          ids.push_back(mine.id(k));
        }
      domain.partition_distributed(corner, ids);
      domain.set_rebalance_imbalance(1.1);
    }
    Solver<ExecSpace, 2, Domain> solver(mine, config, domain);
    for (int n = 0; n < 100; ++n) solver.step();
    const auto all = solver.domain().template gather_by_id<field_persistent>(create_host_copy(solver.particles()));
    std::cout << "determinism_probe: rank " << domain.rank() << " of " << domain.ranks() << " owned "
              << solver.particles().n_owned << " particles and " << solver.domain().ghosts() << " ghosts ("
              << solver.domain().arrivals() << " arrived by migration, " << solver.domain().rebalances()
              << " re-balancings) after " << solver.steps() << " steps, " << solver.neighbors().builds()
              << " neighbour builds\n";
    if (domain.rank() == 0) state = state_by_id(all);
    if (start == MpiStart::lopsided && solver.domain().rebalances() == 0) {
      std::cerr << "determinism_probe: the lopsided start did not re-balance\n";
      state.clear();
    }
  });
  return state;
}
#endif

std::vector<double> read_state(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<double> s;
  double v;
  while (in.read(reinterpret_cast<char*>(&v), sizeof v)) s.push_back(v);
  return s;
}

// Largest |a - b| / (|a| + |b| + floor) over corresponding entries; with `exact`, any
// difference at all fails.
int compare(const std::vector<std::string>& paths, bool exact) {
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
    size_t differing = 0;
    for (size_t i = 0; i < reference.size(); ++i) {
      const double scale = std::abs(reference[i]) + std::abs(other[i]) + 1e-300;
      worst = std::max(worst, std::abs(reference[i] - other[i]) / scale);
      differing += reference[i] != other[i];
    }
    std::cout << paths[0] << " vs " << paths[f] << ": largest relative difference " << worst << ", " << differing
              << " of " << reference.size() << " values differ\n";
    if (exact ? differing > 0 : !(worst <= 1e-12)) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

int write_state(const std::vector<double>& state, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(state.data()), static_cast<std::streamsize>(state.size() * sizeof(double)));
  return out ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
#ifdef SPHFRAC_MPI
  if (!args.empty() && args[0] == "--mpi") {
    MPI_Init(&argc, &argv);
    int status = 0;
    {
      Kokkos::ScopeGuard kokkos(argc, argv);
      args.assign(argv + 1, argv + argc);
      const std::string mode = args.size() > 3 ? args[3] : "";
      const MpiStart start = mode == "--scrambled" ? MpiStart::scrambled
                             : mode == "--lopsided" ? MpiStart::lopsided
                                                    : MpiStart::boxes;
      const auto state = run_case_mpi(args.at(1), start);
      int rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      if (rank == 0) status = state.empty() ? 1 : write_state(state, args.at(2));
    }
    MPI_Finalize();
    return status;
  }
#endif
  Kokkos::ScopeGuard kokkos(argc, argv);
  args.assign(argv + 1, argv + argc);
  const bool exact = args.size() >= 2 && args[1] == "--exact";
  if (args.size() >= 3 && args[0] == "--compare") return compare({args.begin() + (exact ? 2 : 1), args.end()}, exact);
  if (args.size() != 2) {
    std::cerr << "usage: determinism_probe BACKEND OUTFILE | --compare [--exact] REF OTHER...";
#ifdef SPHFRAC_MPI
    std::cerr << " | --mpi BACKEND OUTFILE [--scrambled | --lopsided] (under mpirun)";
#endif
    std::cerr << "\n";
    return 2;
  }
  return write_state(run_case(args[0]), args[1]);
}
