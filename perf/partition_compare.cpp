// sphfrac-partition: which Zoltan method should cut a specimen into P parts? For a case's
// particles (specimen and platens, built as a run builds them) and each method and part
// count, Zoltan partitions on this one process (NUM_GLOBAL_PARTS = P), and the tool
// counts what a run on P processes would carry:
//  - imbalance: the most particles in one part over the mean;
//  - ghosts: particles of other parts within the neighbour reach (support + skin, the
//    solver's cell size) of some particle of a part: the rows its halo must receive
//    (exact, from the neighbour pairs; the most over the parts and the sum over N);
//  - peers: the other parts a part exchanges with (the most over the parts);
//  - the partition's wall time.
// The halo is counted the same way for every method (what each part truly needs); the RCB
// boxes of the MPI domain send exactly these rows (a box is convex, its halo its reach).
#include <mpi.h>
#include <zoltan.h>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "case_config.hpp"
#include "model_setup.hpp"
#include "specimen.hpp"

namespace {

using namespace sphfrac;

struct Points {
  int dim = 2;
  std::vector<double> x;  // n x dim
  int n() const { return static_cast<int>(x.size()) / dim; }
};

// Neighbour pairs within `reach`, as compressed rows (each pair in both rows).
struct Neighbours {
  std::vector<int> offset, index;
};

Neighbours neighbours_within(const Points& p, double reach) {
  const int n = p.n(), dim = p.dim;
  double lo[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    lo[d] = p.x[d];
    for (int i = 0; i < n; ++i) lo[d] = std::min(lo[d], p.x[i * dim + d]);
  }
  auto cell_of = [&](int i, int d) { return static_cast<long long>(std::floor((p.x[i * dim + d] - lo[d]) / reach)); };
  auto key = [](long long a, long long b, long long c) { return (a * 1000003 + b) * 1000003 + c; };
  std::unordered_map<long long, std::vector<int>> cells;
  for (int i = 0; i < n; ++i)
    cells[key(cell_of(i, 0), cell_of(i, 1), dim == 3 ? cell_of(i, 2) : 0)].push_back(i);
  Neighbours nb;
  nb.offset.push_back(0);
  const double reach2 = reach * reach;
  for (int i = 0; i < n; ++i) {
    const long long c[3] = {cell_of(i, 0), cell_of(i, 1), dim == 3 ? cell_of(i, 2) : 0};
    const int zspan = dim == 3 ? 1 : 0;
    for (long long a = -1; a <= 1; ++a)
      for (long long b = -1; b <= 1; ++b)
        for (long long e = -zspan; e <= zspan; ++e) {
          const auto found = cells.find(key(c[0] + a, c[1] + b, c[2] + e));
          if (found == cells.end()) continue;
          for (const int j : found->second) {
            if (j == i) continue;
            double r2 = 0.0;
            for (int d = 0; d < dim; ++d) r2 += std::pow(p.x[i * dim + d] - p.x[j * dim + d], 2);
            if (r2 < reach2) nb.index.push_back(j);
          }
        }
    nb.offset.push_back(static_cast<int>(nb.index.size()));
  }
  return nb;
}

// Zoltan's callbacks over all points of this one process.
int count_points(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<Points*>(data)->n();
}
void list_points(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int, float*, int* ierr) {
  const int n = static_cast<Points*>(data)->n();
  for (int i = 0; i < n; ++i) gids[i] = lids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
  *ierr = ZOLTAN_OK;
}
int point_dimension(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<Points*>(data)->dim;
}
void point_coordinates(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dims, double* coords,
                       int* ierr) {
  const auto* p = static_cast<Points*>(data);
  for (int i = 0; i < count; ++i)
    for (int d = 0; d < dims; ++d) coords[i * dims + d] = p->x[lids[i] * p->dim + d];
  *ierr = ZOLTAN_OK;
}

void check(int code, const char* what) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN) throw std::runtime_error(std::string("Zoltan: ") + what + " failed");
}

// The part of every point (method: RCB, RIB or HSFC), and the seconds Zoltan took.
std::vector<int> partition(Points& points, const std::string& method, int parts, double& seconds) {
  std::unique_ptr<Zoltan_Struct, void (*)(Zoltan_Struct*)> zz(Zoltan_Create(MPI_COMM_WORLD),
                                                               [](Zoltan_Struct* z) { Zoltan_Destroy(&z); });
  const std::string part_count = std::to_string(parts);
  const std::pair<const char*, const char*> parameters[] = {
      {"DEBUG_LEVEL", "0"},     {"LB_METHOD", method.c_str()}, {"NUM_GLOBAL_PARTS", part_count.c_str()},
      {"RETURN_LISTS", "PARTS"}, {"NUM_GID_ENTRIES", "1"},      {"NUM_LID_ENTRIES", "1"},
      {"OBJ_WEIGHT_DIM", "0"}};
  for (const auto& [key, value] : parameters) check(Zoltan_Set_Param(zz.get(), key, value), key);
  Zoltan_Set_Num_Obj_Fn(zz.get(), count_points, &points);
  Zoltan_Set_Obj_List_Fn(zz.get(), list_points, &points);
  Zoltan_Set_Num_Geom_Fn(zz.get(), point_dimension, &points);
  Zoltan_Set_Geom_Multi_Fn(zz.get(), point_coordinates, &points);
  int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
  const auto start = std::chrono::steady_clock::now();
  check(Zoltan_LB_Partition(zz.get(), &changes, &gid_entries, &lid_entries, &imports, &import_gids, &import_lids,
                            &import_procs, &import_parts, &exports, &export_gids, &export_lids, &export_procs,
                            &export_parts),
        "Zoltan_LB_Partition");
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<int> part(points.n(), 0);  // RETURN_LISTS = PARTS: every object, with its part
  for (int k = 0; k < exports; ++k) part[export_lids[k]] = export_parts[k];
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  return part;
}

struct Measure {
  std::string method;
  int parts = 0;
  double imbalance = 0.0, ghosts_max = 0.0, ghosts_per_particle = 0.0, peers_max = 0.0, seconds = 0.0;
};

Measure measure(const Neighbours& nb, const std::vector<int>& part, int parts) {
  const int n = static_cast<int>(part.size());
  std::vector<long long> owned(parts, 0), ghosts(parts, 0);
  std::vector<std::vector<char>> peer(parts, std::vector<char>(parts, 0));
  std::vector<int> needed_by;  // the other parts particle i is a ghost of
  for (int i = 0; i < n; ++i) {
    ++owned[part[i]];
    needed_by.clear();
    for (int k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      const int b = part[nb.index[k]];
      if (b != part[i] && std::find(needed_by.begin(), needed_by.end(), b) == needed_by.end()) needed_by.push_back(b);
    }
    for (const int b : needed_by) ++ghosts[b], peer[b][part[i]] = 1;
  }
  Measure m;
  m.parts = parts;
  m.imbalance = static_cast<double>(*std::max_element(owned.begin(), owned.end())) * parts / n;
  long long total = 0;
  for (int b = 0; b < parts; ++b) {
    total += ghosts[b];
    m.ghosts_max = std::max(m.ghosts_max, static_cast<double>(ghosts[b]));
    m.peers_max = std::max(m.peers_max, static_cast<double>(std::count(peer[b].begin(), peer[b].end(), 1)));
  }
  m.ghosts_per_particle = static_cast<double>(total) / n;
  return m;
}

template <int Dim>
Points specimen_points(const CaseConfig& config, double& reach) {
  const Specimen<Dim> specimen = build_specimen<Dim>(config);
  const SolverConfig solver = make_solver_config(config, specimen);
  // The solver's cell size: the kernel support at the largest h, plus the skin.
  double h_max = 0.0;
  for (int i = 0; i < specimen.particles.n_owned; ++i) h_max = std::max(h_max, specimen.particles.h(i));
  reach = kernel_support_over_h(solver.numerics.kernel) * h_max + solver.skin_m;
  Points p;
  p.dim = Dim;
  for (int i = 0; i < specimen.particles.n_owned; ++i)
    for (int d = 0; d < Dim; ++d) p.x.push_back(specimen.particles.x(i, d));
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    CLI::App app{"sphfrac-partition: Zoltan's RCB, RIB and HSFC on a case's particles (perf/RESULTS_MPI.md)"};
    std::string case_path, json_path;
    std::vector<std::string> overrides, methods{"RCB", "RIB", "HSFC"};
    std::vector<int> part_counts{2, 4, 8, 16, 32, 64};
    app.add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
    app.add_option("--set", overrides, "section.key=value override, as for sphfrac run");
    app.add_option("--methods", methods, "Zoltan LB_METHODs")->delimiter(',');
    app.add_option("--parts", part_counts, "part counts")->delimiter(',')->check(CLI::PositiveNumber);
    app.add_option("--json", json_path, "also write the table as JSON here");
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      status = app.exit(e);
    }
    if (status == 0) {
      try {
        float version = 0.0f;
        check(Zoltan_Initialize(argc, argv, &version), "Zoltan_Initialize");
        const CaseConfig config = load_case(case_path, overrides);
        double reach = 0.0;
        Points points = config.specimen.dimension == 3 ? specimen_points<3>(config, reach)
                                                       : specimen_points<2>(config, reach);
        const Neighbours nb = neighbours_within(points, reach);
        std::printf("%s: %d particles (%d-D), reach %.4g m, %.1f neighbours within it on average\n",
                    config.name.c_str(), points.n(), points.dim, reach,
                    static_cast<double>(nb.index.size()) / points.n());
        std::printf("| method | parts | imbalance | ghosts (most per part) | ghosts / N | peers (most) | partition s |\n"
                    "|---|---|---|---|---|---|---|\n");
        std::vector<Measure> rows;
        for (const int parts : part_counts)
          for (const auto& method : methods) {
            double seconds = 0.0;
            const std::vector<int> part = partition(points, method, parts, seconds);
            Measure m = measure(nb, part, parts);
            m.method = method;
            m.seconds = seconds;
            rows.push_back(m);
            std::printf("| %s | %d | %.4f | %.0f | %.4f | %.0f | %.4f |\n", method.c_str(), parts, m.imbalance,
                        m.ghosts_max, m.ghosts_per_particle, m.peers_max, m.seconds);
          }
        if (!json_path.empty()) {
          std::ofstream out(json_path);
          out << "{\"case\": \"" << config.name << "\", \"particles\": " << points.n() << ", \"dimension\": "
              << points.dim << ", \"reach_m\": " << reach << ", \"rows\": [";
          for (size_t k = 0; k < rows.size(); ++k)
            out << (k ? ", " : "") << "{\"method\": \"" << rows[k].method << "\", \"parts\": " << rows[k].parts
                << ", \"imbalance\": " << rows[k].imbalance << ", \"ghosts_max\": " << rows[k].ghosts_max
                << ", \"ghosts_per_particle\": " << rows[k].ghosts_per_particle
                << ", \"peers_max\": " << rows[k].peers_max << ", \"partition_s\": " << rows[k].seconds << "}";
          out << "]}\n";
          if (!out) throw std::runtime_error("cannot write " + json_path);
        }
      } catch (const std::exception& e) {
        std::cerr << "sphfrac-partition: " << e.what() << "\n";
        status = 1;
      }
    }
  }
  MPI_Finalize();
  return status;
}
