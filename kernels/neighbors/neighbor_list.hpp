#pragma once
// Neighbour search on the device: cell bins (counting sort), a CSR full neighbour list
// built with parallel_scan, a Verlet skin, and cuts no pair may cross (physics.md 2.1).
// Pairs are kept if |x_ab| < kappa h_ab + skin with h_ab = (h_a + h_b)/2. The order of a
// particle's neighbours depends on global quantities only, so sums over neighbours do not
// depend on the thread count, the backend, the row order or (later) the rank count: the
// cell grid comes from global reductions through the domain, cells are visited in a fixed
// stencil order, and within a cell particles are ordered by their global id (a periodic
// image shares its particle's id and is told apart by its image shift, also global).
#include <stdexcept>
#include <string>

#include "core/axis_extent.hpp"
#include "core/particles.hpp"
#include "domain/serial_domain.hpp"
#include "neighbors/cuts.hpp"

namespace sphfrac {

template <class MemorySpace>
struct NeighborList {
  Kokkos::View<int*, MemorySpace> offsets;    // size n + 1
  Kokkos::View<int*, MemorySpace> neighbors;  // capacity >= offsets(n)
  // For entry k = (a, b): the entry (b, a) in b's list, or -1 if b does not list a (a cut
  // that one of the two orientations sees as crossed). Same capacity as neighbors.
  Kokkos::View<int*, MemorySpace> reverse;
  // Scratch of one row per entry for values evaluated once per pair: the pair kernel values
  // (stages/pair_kernels.hpp) that both pair passes read, then pair pass 2's F_ab, which it
  // gathers in list order; max(Dim, 2) columns.
  Kokkos::View<double**, MemorySpace> pair_values;
  int total = 0;
  int max_count = 0;  // largest neighbour count of one particle

  KOKKOS_INLINE_FUNCTION int begin(int i) const { return offsets(i); }
  KOKKOS_INLINE_FUNCTION int end(int i) const { return offsets(i + 1); }
  KOKKOS_INLINE_FUNCTION int neighbor(int k) const { return neighbors(k); }
  // Entry k of particle a is where the pair's value is evaluated (the other orientation,
  // if listed, reads it negated): b > a, or b's list lacks a.
  KOKKOS_INLINE_FUNCTION bool evaluates(int a, int k) const { return neighbors(k) > a || reverse(k) < 0; }
};

template <class ExecSpace, int Dim>
class NeighborBuilder {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using ParticlesT = Particles<memory_space, Dim>;

  // support_radius_factor: kappa (2 for both kernels); skin in m; cuts tested in `frame`.
  NeighborBuilder(int n_particles, double support_radius_factor, double skin_m,
                  Kokkos::View<Segment*, memory_space> cuts, CutFrame frame = CutFrame::reference)
      : kappa_(support_radius_factor), skin_(skin_m), cuts_(cuts), cut_frame_(frame) {
    // A cut is a segment in the x-y plane; in 3-D it stands for the plane through it along z
    // (a through-thickness flaw), so the pair's x-y projection is tested. 1-D has no such cut.
    if (Dim < 2 && cuts.extent(0) > 0)
      throw std::invalid_argument("neighbour search: cuts are x-y segments, a 1-D run cannot use them");
    allocate_rows(n_particles);
  }

  const NeighborList<memory_space>& list() const { return list_; }
  double skin() const { return skin_; }
  int builds() const { return builds_; }
  const Kokkos::View<double* [Dim], memory_space>& positions_at_build() const { return x_at_build_; }
  // Row indices (owned and ghost) in cell order after the last build (for locality
  // reordering, done before there are ghosts).
  const Kokkos::View<int*, memory_space>& cell_order() const { return cell_sorted_; }

  // Squared largest displacement allowed before the list must be rebuilt.
  double rebuild_threshold_squared() const { return 0.25 * skin_ * skin_; }

  // Lists every owned particle against owned and ghost particles (rows of the list are
  // the owned particles; ghosts are binned and listed as neighbours, but have no row).
  // The domain supplies the global reductions the cell grid is computed with.
  template <class Domain>
  void build(const ParticlesT& p, const Domain& domain) {
    bin(p, domain);
    count_and_fill(p);
    Kokkos::deep_copy(ExecSpace(), x_at_build_, p.x);
    ++builds_;
  }
  // Sorts the particles into cells of cell_size() and lists nothing: for a search of its own
  // (for_each_candidate over bins()) until the rows change.
  template <class Domain>
  void bin(const ParticlesT& p, const Domain& domain) {
    fit_capacity(p);
    compute_grid(p, domain);
    bin_particles(p, domain.image_codes());
  }
  // One process, no periodic images.
  void build(const ParticlesT& p) { build(p, SerialDomain<ExecSpace, Dim>()); }

  // The cell size kappa h_max + skin: the farthest two particles can be and still be
  // listed, hence also how far from a periodic face particles need images. Ghosts copy
  // their owners' h, so the owned rows of every process give h_max.
  template <class Domain>
  double cell_size(const ParticlesT& p, const Domain& domain) const {
    const auto h = p.h;
    double h_max = 0.0;
    Kokkos::parallel_reduce(
        "sphfrac::neighbors::max_h", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
        KOKKOS_LAMBDA(int i, double& m) { m = h(i) > m ? h(i) : m; }, Kokkos::Max<double>(h_max));
    return kappa_ * domain.global_max(h_max) + skin_;
  }

  // The steps of build() below are public only because nvcc rejects extended
  // (KOKKOS_LAMBDA) lambdas in private or protected member functions; not an interface.
  struct Grid {
    double origin[Dim];
    double cell_size;
    int dims[Dim];
    int cells;
  };
  // The cells of the last build or bin: each cell's rows, cell by cell, in a fixed order.
  struct Bins {
    Grid grid;
    Kokkos::View<int*, memory_space> start;   // cell c holds sorted(start(c)) .. sorted(start(c + 1) - 1)
    Kokkos::View<int*, memory_space> sorted;
    Kokkos::View<Segment*, memory_space> cuts;
    CutFrame cut_frame;
  };
  Bins bins() const { return {grid_, cell_start_, cell_sorted_, cuts_, cut_frame_}; }

  // The per-particle scratch follows the particles' capacity (it grows at rebuilds only).
  void fit_capacity(const ParticlesT& p) {
    if (static_cast<int>(x_at_build_.extent(0)) != p.capacity()) allocate_rows(p.capacity());
  }
  void allocate_rows(int rows) {
    list_.offsets = Kokkos::View<int*, memory_space>("neighbors::offsets", rows + 1);
    x_at_build_ = Kokkos::View<double* [Dim], memory_space>("neighbors::x_at_build", rows);
    cell_of_ = Kokkos::View<int*, memory_space>("neighbors::cell_of", rows);
    cell_sorted_ = Kokkos::View<int*, memory_space>("neighbors::cell_sorted", rows);
    counts_ = Kokkos::View<int*, memory_space>("neighbors::counts", rows);
  }

  // Cell size kappa h_max + skin and origin half a cell below the lowest particle, both
  // from global reductions: every rank computes the same cells.
  template <class Domain>
  void compute_grid(const ParticlesT& p, const Domain& domain) {
    const auto x = p.x;
    grid_.cell_size = cell_size(p, domain);
    grid_.cells = 1;
    for (int d = 0; d < Dim; ++d) {
      const auto bounds = axis_extent("sphfrac::neighbors::bounds", ExecSpace(), x, d, p.n_total);
      const double lo = domain.global_min(bounds.lo), hi = domain.global_max(bounds.hi);
      grid_.origin[d] = lo - 0.5 * grid_.cell_size;
      grid_.dims[d] = static_cast<int>((hi - grid_.origin[d]) / grid_.cell_size) + 2;
      grid_.cells *= grid_.dims[d];
    }
    if (static_cast<int>(cell_start_.extent(0)) < grid_.cells + 1) {
      cell_start_ = Kokkos::View<int*, memory_space>("neighbors::cell_start", grid_.cells + 1);
      cell_cursor_ = Kokkos::View<int*, memory_space>("neighbors::cell_cursor", grid_.cells + 1);
    }
  }

  KOKKOS_INLINE_FUNCTION static int cell_coordinate(const Grid& g, double xi, int d) {
    int c = static_cast<int>((xi - g.origin[d]) / g.cell_size);
    return c < 0 ? 0 : (c >= g.dims[d] ? g.dims[d] - 1 : c);
  }

  template <class Images>
  void bin_particles(const ParticlesT& p, const Images& image) {
    const Grid g = grid_;
    const auto x = p.x;
    const auto cell_of = cell_of_;
    const auto start = cell_start_;
    const auto cursor = cell_cursor_;
    const auto sorted = cell_sorted_;
    const auto id = p.id;
    const int n = p.n_total;
    Kokkos::deep_copy(ExecSpace(), Kokkos::subview(start, Kokkos::make_pair(0, g.cells + 1)), 0);
    Kokkos::parallel_for(
        "sphfrac::neighbors::count_per_cell", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(int i) {
          int c = 0;
          for (int d = Dim - 1; d >= 0; --d) c = c * g.dims[d] + cell_coordinate(g, x(i, d), d);
          cell_of(i) = c;
          Kokkos::atomic_increment(&start(c + 1));
        });
    Kokkos::parallel_scan(
        "sphfrac::neighbors::cell_offsets", Kokkos::RangePolicy<ExecSpace>(0, g.cells + 1),
        KOKKOS_LAMBDA(int c, int& partial, bool final) {
          partial += start(c);
          if (final) {
            start(c) = partial;
            cursor(c) = partial;
          }
        });
    Kokkos::parallel_for(
        "sphfrac::neighbors::fill_cells", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(int i) { sorted(Kokkos::atomic_fetch_add(&cursor(cell_of(i)), 1)) = i; });
    // Atomic fills leave an arbitrary order inside a cell; sort it by global id, then image
    // shift (the row index only breaks ties a valid particle set does not have).
    Kokkos::parallel_for(
        "sphfrac::neighbors::sort_within_cells", Kokkos::RangePolicy<ExecSpace>(0, g.cells),
        KOKKOS_LAMBDA(int c) {
          auto before = [&](int a, int b) {
            if (id(a) != id(b)) return id(a) < id(b);
            return image(a) != image(b) ? image(a) < image(b) : a < b;
          };
          for (int k = start(c) + 1; k < start(c + 1); ++k) {
            const int value = sorted(k);
            int j = k - 1;
            while (j >= start(c) && before(value, sorted(j))) {
              sorted(j + 1) = sorted(j);
              --j;
            }
            sorted(j + 1) = value;
          }
        });
  }

  // Visits every candidate b of particle i that lies within range and no cut separates.
  template <class Visit>
  KOKKOS_INLINE_FUNCTION static void for_each_candidate(const Grid& g, int i, const ParticlesT& p,
                                                        const Kokkos::View<int*, memory_space>& start,
                                                        const Kokkos::View<int*, memory_space>& sorted,
                                                        const Kokkos::View<Segment*, memory_space>& cuts,
                                                        CutFrame frame, double kappa, double skin,
                                                        Visit&& visit) {
    int home[Dim];
    for (int d = 0; d < Dim; ++d) home[d] = cell_coordinate(g, p.x(i, d), d);
    constexpr int stencil = Dim == 1 ? 3 : (Dim == 2 ? 9 : 27);
    const int n_cuts = static_cast<int>(cuts.extent(0));
    for (int s = 0; s < stencil; ++s) {
      int c = 0;
      bool inside = true;
      int rest = s;
      int cell_index[Dim];
      for (int d = 0; d < Dim; ++d) {
        cell_index[d] = home[d] + rest % 3 - 1;
        rest /= 3;
        inside = inside && cell_index[d] >= 0 && cell_index[d] < g.dims[d];
      }
      if (!inside) continue;
      for (int d = Dim - 1; d >= 0; --d) c = c * g.dims[d] + cell_index[d];
      for (int k = start(c); k < start(c + 1); ++k) {
        const int j = sorted(k);
        if (j == i) continue;
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = p.x(i, d) - p.x(j, d);
          r2 += dx * dx;
        }
        const double reach = kappa * 0.5 * (p.h(i) + p.h(j)) + skin;
        if (r2 >= reach * reach) continue;
        bool blocked = false;
        if constexpr (Dim >= 2) {
          const auto& x = frame == CutFrame::reference ? p.x_initial : p.x;
          for (int q = 0; q < n_cuts && !blocked; ++q)
            blocked = segment_crosses(x(i, 0), x(i, 1), x(j, 0), x(j, 1), cuts(q));
        }
        if (!blocked) visit(j);
      }
    }
  }

  void count_and_fill(const ParticlesT& p) {
    const int n = p.n_owned, n_binned = p.n_total;
    const Grid g = grid_;
    const auto start = cell_start_;
    const auto sorted = cell_sorted_;
    const auto cuts = cuts_;
    const CutFrame frame = cut_frame_;
    const double kappa = kappa_, skin = skin_;
    const auto counts = counts_;
    const auto offsets = list_.offsets;
    // Visiting particles in cell order keeps neighbouring threads on nearby memory.
    Kokkos::parallel_for(
        "sphfrac::neighbors::count", Kokkos::RangePolicy<ExecSpace>(0, n_binned), KOKKOS_LAMBDA(int k) {
          const int i = sorted(k);
          if (i >= n) return;  // a ghost: no row
          int c = 0;
          for_each_candidate(g, i, p, start, sorted, cuts, frame, kappa, skin, [&](int) { ++c; });
          counts(i) = c;
        });
    int total = 0;
    Kokkos::parallel_scan(
        "sphfrac::neighbors::offsets", Kokkos::RangePolicy<ExecSpace>(0, n + 1),
        KOKKOS_LAMBDA(int i, int& partial, bool final) {
          if (final) offsets(i) = partial;
          if (i < n) partial += counts(i);
        },
        total);
    list_.total = total;
    int max_count = 0;
    Kokkos::parallel_reduce(
        "sphfrac::neighbors::max_count", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(int i, int& m) { m = counts(i) > m ? counts(i) : m; }, Kokkos::Max<int>(max_count));
    list_.max_count = max_count;
    if (static_cast<int>(list_.neighbors.extent(0)) < total) {
      // Headroom so a slowly growing neighbour count does not reallocate at every rebuild.
      const size_t capacity = static_cast<size_t>(total * 1.2) + 16;
      list_.neighbors = Kokkos::View<int*, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbors::indices"), capacity);
      list_.reverse = Kokkos::View<int*, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbors::reverse"), capacity);
      list_.pair_values = Kokkos::View<double**, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbors::pair_values"), capacity, Dim < 2 ? 2 : Dim);
    }
    const auto neighbors = list_.neighbors;
    Kokkos::parallel_for(
        "sphfrac::neighbors::fill", Kokkos::RangePolicy<ExecSpace>(0, n_binned), KOKKOS_LAMBDA(int k) {
          const int i = sorted(k);
          if (i >= n) return;
          int slot = offsets(i);
          for_each_candidate(g, i, p, start, sorted, cuts, frame, kappa, skin,
                             [&](int j) { neighbors(slot++) = j; });
        });
    const auto reverse = list_.reverse;
    Kokkos::parallel_for(
        "sphfrac::neighbors::reverse", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int a) {
          for (int k = offsets(a); k < offsets(a + 1); ++k) {
            const int b = neighbors(k);
            int found = -1;  // a ghost b has no list: the pair is evaluated at a
            if (b < n)
              for (int m = offsets(b); m < offsets(b + 1) && found < 0; ++m)
                if (neighbors(m) == a) found = m;
            reverse(k) = found;
          }
        });
  }

 private:
  double kappa_;
  double skin_;
  Kokkos::View<Segment*, memory_space> cuts_;
  CutFrame cut_frame_;
  NeighborList<memory_space> list_;
  Kokkos::View<double* [Dim], memory_space> x_at_build_;
  Kokkos::View<int*, memory_space> cell_of_, cell_sorted_, counts_, cell_start_, cell_cursor_;
  Grid grid_{};
  int builds_ = 0;
};

}  // namespace sphfrac
