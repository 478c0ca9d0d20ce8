// sphfrac-bench: the performance suite of issue 5. Probes (STREAM triad, gather-only
// neighbour loop) and every stage of a step, alone and together, per backend and size,
// measured in one run so the ratios between them are meaningful. perf/README.md explains
// every number. In an MPI build under `mpirun -np P`, every process measures its share
// (the MPI domain's partition of the same particles) at the same time; a record holds
// the particles and pairs of all processes and the slowest process's time, so its rate is
// the total and rate / P the rate per process.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#include "byte_model.hpp"
#include "core/backends.hpp"
#include "kokkos_startup.hpp"
#include "mpi_session.hpp"
#include "probes.hpp"
#include "report.hpp"
#include "setup.hpp"
#include "solver.hpp"
#include "state_tools.hpp"
#include "domain/process_domain.hpp"

#ifndef SPHFRAC_BENCH_DEFAULT_CASE
#define SPHFRAC_BENCH_DEFAULT_CASE "cases/wong_flaw_45.toml"
#endif

namespace sphfrac::bench {


struct TimingPlan {
  int warmup = 2;
  int min_repeats = 5;
  int max_repeats = 50;
  double min_seconds = 0.3;  // keep repeating small cases until this much time is measured
};

struct Options {
  std::vector<long> sizes;
  std::vector<int> dimensions;
  std::vector<std::string> backends;
  std::string case_path;
  std::string json_path;
  long stream_elements = 0;
  TimingPlan plan;
};

// Median over repeats of one call of body, each preceded by an untimed prepare.
template <class Prepare, class Body>
double median_seconds(const TimingPlan& plan, Prepare&& prepare, Body&& body) {
  for (int w = 0; w < plan.warmup; ++w) {
    prepare();
    body();
  }
  std::vector<double> times;
  double total = 0.0;
  while (static_cast<int>(times.size()) < plan.min_repeats ||
         (total < plan.min_seconds && static_cast<int>(times.size()) < plan.max_repeats)) {
    prepare();
    Kokkos::fence();
    const auto start = std::chrono::steady_clock::now();
    body();
    Kokkos::fence();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    total += times.back();
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

const auto nothing_to_prepare = [] {};

// Fills the fields every record of a particle set shares: the particles and pairs of all
// processes; a record's time is the slowest process's.
template <class Domain>
struct RecordContext {
  std::string backend;
  int threads;
  int dimension;
  long particles;
  double pairs;
  const Domain& processes;

  RecordContext(std::string backend_name, int thread_count, int dim, long local_particles, double local_pairs,
                const Domain& domain)
      : backend(std::move(backend_name)),
        threads(thread_count),
        dimension(dim),
        particles(domain.global_sum(local_particles)),
        pairs(domain.global_sum(local_pairs)),
        processes(domain) {}

  Measurement record(const std::string& benchmark, double local_seconds, const ByteModel& bytes,
                     bool pair_loop) const {
    const double seconds = processes.global_max(local_seconds);
    Measurement m;
    m.benchmark = benchmark;
    m.backend = backend;
    m.threads = threads;
    m.ranks = processes.ranks();
    m.dimension = dimension;
    m.particles = particles;
    m.mean_neighbors = pairs / particles;
    m.seconds = seconds;
    if (pair_loop) m.pair_interactions_per_s = pairs / seconds;
    m.gb_per_s = bytes.bytes(particles, pairs) / seconds * 1e-9;
    return m;
  }
};

// Every process runs the triad on its own arrays: the elements of all, the slowest time.
template <class ExecSpace>
Measurement measure_stream_triad(const ExecSpace& exec, const std::string& backend,
                                 const Options& options) {
  const auto arrays = make_triad_arrays<typename ExecSpace::memory_space>(static_cast<int>(options.stream_elements));
  const double seconds = median_seconds(options.plan, nothing_to_prepare,
                                        [&] { stream_triad(exec, arrays, 3.0); });
  const ProcessDomain<ExecSpace, 2> processes;
  Measurement m;
  m.benchmark = "stream_triad";
  m.backend = backend;
  m.threads = exec.concurrency();
  m.ranks = processes.ranks();
  m.particles = options.stream_elements * m.ranks;
  m.seconds = processes.global_max(seconds);
  m.gb_per_s = stream_triad_bytes.bytes(m.particles, 0.0) / m.seconds * 1e-9;
  return m;
}

// Probes and stages on the loaded block; the full step last, each repeat from the same state.
template <class ExecSpace, int Dim>
std::vector<Measurement> measure_block(const ExecSpace& exec, const std::string& backend,
                                       const BlockSetup<Dim>& setup, const TimingPlan& plan, std::ostream& log) {
  using memory_space = typename ExecSpace::memory_space;
  using Domain = ProcessDomain<ExecSpace, Dim>;
  Domain domain;
  const auto& share = domain.partition_shared(setup.block.particles);  // before the solver copies the domain
  Solver<ExecSpace, Dim, Domain> solver(share, setup.config, domain);
  // The solver's own (cell-ordered) particles: a step from the restored state rebuilds no
  // neighbour list, so no particle migrates and these rows stay the solver's.
  const auto p = solver.particles();
  const auto nl = solver.neighbors().list();
  const auto saved = snapshot_of(p);
  const auto restore_state = [&] { restore(p, saved); };
  const RecordContext<Domain> context(backend, exec.concurrency(), Dim, p.n_owned, static_cast<double>(nl.total),
                                      solver.domain());
  const std::string rank0 = domain.ranks() > 1 ? ", rank 0" : "";
  const SphNumerics& numerics = setup.config.numerics;
  std::vector<Measurement> out;

  Kokkos::View<double*, memory_space> sink("bench::gather_sink", p.n_owned);
  const double gather_s = median_seconds(plan, nothing_to_prepare,
                                         [&] { gather_neighbor_positions(exec, p, nl, sink); });
  out.push_back(context.record("gather_only", gather_s, ByteModels<Dim>::gather_only, true));
  const double gather_pairs_per_s = *out.back().pair_interactions_per_s;

  NeighborBuilder<ExecSpace, Dim> builder(p.n_owned, kernel_support_over_h(numerics.kernel), setup.config.skin_m,
                                        Kokkos::View<Segment*, memory_space>("bench::no_cuts", 0));
  const double build_s = median_seconds(plan, nothing_to_prepare, [&] { builder.build(p); });
  out.push_back(context.record("neighbor_build", build_s, ByteModels<Dim>::neighbor_build, false));

  with_kernel<Dim>(numerics.kernel, [&](auto kernel) {
    const double s = median_seconds(plan, nothing_to_prepare, [&] {
      compute_rates<ExecSpace, Dim>(exec, p, nl, numerics, kernel);
    });
    out.push_back(context.record("pair_pass_1", s, ByteModels<Dim>::pair_pass_1, true));
  });

  MaterialModel elastic = setup.config.material;
  elastic.plasticity = Plasticity::none;
  elastic.damage = Damage::none;
  MaterialModel drucker_prager = setup.config.material;
  drucker_prager.damage = Damage::none;
  const MaterialModel& dp_gk = setup.config.material;
  const double p_wave_modulus = setup.config.material.elastic.p_wave_modulus();
  const ParticlePassStep next_step{solver.dt(), solver.time() + solver.dt(), solver.steps() + 1};
  const std::pair<const char*, MaterialModel> particle_passes[] = {
      {"particle_pass_elastic", elastic}, {"particle_pass_dp", drucker_prager},
      {"particle_pass_dp_gk", dp_gk}};
  for (const auto& [name, model] : particle_passes) {
    const double s = median_seconds(plan, restore_state, [&, &model = model] {
      update_particles<ExecSpace, Dim>(exec, p, model, numerics, setup.config.crack_marks, p_wave_modulus, next_step);
    });
    out.push_back(context.record(name, s, ByteModels<Dim>::particle_pass, false));
  }
  const PathCoverage coverage = path_coverage<ExecSpace, Dim>(p);
  log << "  [" << backend << ", " << Dim << "-D, N=" << p.n_owned << rank0 << "] after particle_pass_dp_gk: plastic in "
            << 100.0 * coverage.plastic_fraction << " %, active flaws in "
            << 100.0 * coverage.active_flaw_fraction << " % of the particles\n";

  restore_state();
  with_kernel<Dim>(numerics.kernel, [&](auto kernel) {
    // Each call consumes the kernel values pair pass 1 leaves (it overwrites them).
    const auto kernel_values = [&] { evaluate_pair_kernels<ExecSpace, Dim>(exec, p, nl, numerics, kernel); };
    const double s = median_seconds(plan, kernel_values, [&] {
      compute_accelerations<ExecSpace, Dim>(exec, p, nl, numerics, kernel);
    });
    out.push_back(context.record("pair_pass_2", s, ByteModels<Dim>::pair_pass_2, true));
  });

  const double step_s = median_seconds(plan, restore_state, [&] { solver.step(); });
  out.push_back(context.record("full_step_block_dp_gk", step_s, ByteModels<Dim>::full_step, false));

  for (auto& m : out) {
    m.share_of_step = m.seconds / step_s;
    if (m.pair_interactions_per_s) m.ratio_to_gather_only = *m.pair_interactions_per_s / gather_pairs_per_s;
  }
  log << "  [" << backend << ", " << Dim << "-D, N=" << p.n_owned << rank0 << "] memory per particle: "
            << particle_bytes(p) / p.n_owned << " B particle Views + "
            << neighbor_list_bytes(solver.neighbors()) / p.n_owned << " B neighbour list = "
            << (particle_bytes(p) + neighbor_list_bytes(solver.neighbors())) / p.n_owned << " B\n";
  return out;
}

// A loading run of the flawed specimen: consecutive steps, platens moving, no resets.
template <class ExecSpace, int Dim>
Measurement measure_specimen(const ExecSpace& exec, const std::string& backend,
                             const SpecimenSetup<Dim>& setup, const TimingPlan& plan, std::ostream& log) {
  using Domain = ProcessDomain<ExecSpace, Dim>;
  Domain domain;
  const auto& share = domain.partition_shared(setup.specimen.particles);  // before the solver copies the domain
  Solver<ExecSpace, Dim, Domain> solver(share, setup.config, domain);
  const int builds_before = solver.neighbors().builds();
  const long steps_before = solver.steps();
  const double seconds = median_seconds(plan, nothing_to_prepare, [&] { solver.step(); });
  const RecordContext<Domain> context(backend, exec.concurrency(), Dim, solver.particles().n_owned,
                                      static_cast<double>(solver.neighbors().list().total), solver.domain());
  // The platens move at least as far as any particle early in the run, so they bound the
  // rebuild rate from below: one rebuild per (skin / 2) of platen travel.
  const double platen_bound =
      1000.0 * setup.platen_speed_m_s * solver.dt() / (0.5 * setup.config.skin_m);
  log << "  [" << backend << ", " << Dim << "-D, N=" << context.particles << "] specimen loading run: "
            << solver.neighbors().builds() - builds_before << " neighbour rebuilds in "
            << solver.steps() - steps_before
            << " steps; from the platen speed and skin: " << platen_bound
            << " rebuilds per 1000 steps\n";
  return context.record("full_step_specimen", seconds, ByteModels<Dim>::full_step, false);
}

// Every process measures; rank 0 prints and writes the JSON.
int run(const Options& options) {
  std::ostream silent(nullptr);
  std::ostream& out = world_rank() == 0 ? std::cout : silent;
  out << "sphfrac-bench: Kokkos " << KOKKOS_VERSION << ", case " << options.case_path;
  if (world_ranks() > 1) out << ", " << world_ranks() << " MPI processes (rates: all of them; per process: / ranks)";
  out << "\n";
  std::vector<Measurement> all;
  print_table_header(out);
  for (const auto& backend : options.backends) {
    with_backend(backend, [&](auto exec) {
      all.push_back(measure_stream_triad(exec, backend, options));
      print_table_row(out, all.back());
    });
  }
  const auto measure_size = [&](auto dimension, long size) {
    constexpr int Dim = decltype(dimension)::value;
    const BlockSetup<Dim> block = make_loaded_block<Dim>(options.case_path, size);
    const SpecimenSetup<Dim> specimen = make_flawed_specimen<Dim>(options.case_path, size);
    for (const auto& backend : options.backends) {
      with_backend(backend, [&](auto exec) {
        auto group = measure_block(exec, backend, block, options.plan, out);
        group.push_back(measure_specimen(exec, backend, specimen, options.plan, out));
        for (const auto& m : group) print_table_row(out, m);
        all.insert(all.end(), group.begin(), group.end());
      });
    }
  };
  for (const int dimension : options.dimensions)
    for (const long size : options.sizes) {
      if (dimension == 3) measure_size(std::integral_constant<int, 3>{}, size);
      else measure_size(std::integral_constant<int, 2>{}, size);
    }
  if (!options.json_path.empty() && world_rank() == 0) {
    write_json(options.json_path, all);
    out << "wrote " << all.size() << " records to " << options.json_path << "\n";
  }
  return 0;
}

}  // namespace sphfrac::bench

int main(int argc, char** argv) {
  const sphfrac::MpiSession mpi(argc, argv);
  sphfrac::SplitArguments args(argc, argv);  // --kokkos-threads=N and the other --kokkos-* for Kokkos
  if (args.kokkos_help()) {
    const Kokkos::ScopeGuard kokkos = args.start_kokkos();  // prints Kokkos' options
    return 0;
  }
  CLI::App app{"sphfrac-bench: SPH stage and probe benchmarks (perf/README.md)"};
  app.footer(sphfrac::kokkos_options_footer());
  sphfrac::bench::Options options;
  std::vector<double> sizes{1e4, 1e5, 1e6, 4e6};
  options.backends = sphfrac::enabled_backends();
  options.dimensions = {2, 3};
  options.case_path = SPHFRAC_BENCH_DEFAULT_CASE;
  options.stream_elements = 1L << 23;
  bool quick = false;
  app.add_option("--sizes", sizes, "particle counts, e.g. 10000,100000")->delimiter(',');
  app.add_option("--backend", options.backends, "backends, e.g. serial,openmp (default: all in the build)")
      ->delimiter(',');
  app.add_option("--dimensions", options.dimensions, "2, 3 or 2,3 (default): the block and the case's specimen in each")
      ->delimiter(',')
      ->check(CLI::Range(2, 3));
  app.add_option("--json", options.json_path, "write the records to this JSON file");
  app.add_option("--case", options.case_path, "case file with the specimen and material");
  app.add_option("--repeats", options.plan.min_repeats, "timed repeats at least (after warm-up)")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-time", options.plan.min_seconds, "repeat until this many seconds are measured");
  app.add_option("--stream-elements", options.stream_elements, "STREAM triad array length")
      ->check(CLI::PositiveNumber);
  app.add_flag("--quick", quick, "smoke test: small sizes, few repeats (< 30 s on 2 cores)");
  CLI11_PARSE(app, args.program_argc(), args.program_argv());  // --help before Kokkos starts
  const Kokkos::ScopeGuard kokkos = args.start_kokkos();

  const bool sizes_given = app.count("--sizes") > 0;
  if (quick) {
    if (!sizes_given) sizes = {1e4, 2e4};
    options.plan = {1, 3, 3, 0.0};
    if (app.count("--stream-elements") == 0) options.stream_elements = 1L << 21;
  }
  for (const double s : sizes) {
    if (!(s >= 64 && s <= 5e7)) {
      std::cerr << "sphfrac-bench: size " << s << " is outside [64, 5e7]\n";
      return 2;
    }
    options.sizes.push_back(std::lround(s));
  }
  try {
    for (const auto& b : options.backends) sphfrac::with_backend(b, [](auto) {});
    return sphfrac::bench::run(options);
  } catch (const std::exception& e) {
    std::cerr << "sphfrac-bench: " << e.what() << "\n";
    return 2;
  }
}
