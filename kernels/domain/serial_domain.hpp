#pragma once
// The domain layer: which particles this process owns, the ghosts it reads, the box its
// particles must stay in, periodic axes, and reductions over all processes. Stages loop
// over the owned rows [0, n_owned); the neighbour search lists owned particles against
// owned + ghost rows (Particles: n_owned <= n_total <= capacity). This is the serial
// domain: one process owns every particle and a global reduction is the local value. Its
// only ghosts are periodic images: along a periodic axis [lo, hi) the particles within
// the neighbour reach of a face are imaged across the other face, shifted by the period
// (edges and corners: every combination of shifts). The MPI domain (Zoltan partition,
// halo and migration of the registry's halo/migrated fields) keeps this interface, and
// both answer the files' questions (id_block.hpp) alike.
#include <stdexcept>
#include <string>
#include <utility>

#include "core/particles.hpp"
#include "core/readable_number.hpp"
#include "domain/id_block.hpp"

namespace sphfrac {

// Box no particle may leave (a particle outside it has been flung out by a blow-up).
template <int Dim>
struct DomainBounds {
  double lo[Dim], hi[Dim];
};

// Which axes wrap, and the period [lo, hi) along each that does (up to 3 axes, so that
// the dimension-free solver configuration can hold it; axes beyond Dim must not wrap).
struct Periodicity {
  bool periodic[3] = {false, false, false};
  double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};

  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  // Makes axis d periodic over [lo, hi).
  Periodicity& along(int d, double lo_m, double hi_m) {
    periodic[d] = true;
    lo[d] = lo_m;
    hi[d] = hi_m;
    return *this;
  }
};

// A ghost's image shift as one code: digit d (base 3) is the shift along axis d in
// periods plus one, so the particle itself is the all-ones code. A global quantity (it
// does not depend on rows or ranks), hence the neighbour order's tie-break between a
// particle and its images, which share its id.
template <int Dim>
inline constexpr int unshifted_image = Dim == 1 ? 1 : (Dim == 2 ? 4 : 13);

template <int Dim>
KOKKOS_INLINE_FUNCTION int image_shift(int code, int d) {
  for (int e = 0; e < d; ++e) code /= 3;
  return code % 3 - 1;
}

// The image code of every row: the ghosts the domain made have theirs, all other rows
// (owned, or ghosts of another process) are unshifted.
template <class MemorySpace, int Dim>
struct ImageCodes {
  Kokkos::View<int*, MemorySpace> code;  // per ghost the domain made
  int first_ghost = 0, ghosts = 0;

  KOKKOS_INLINE_FUNCTION int operator()(int row) const {
    const int g = row - first_ghost;
    return g >= 0 && g < ghosts ? code(g) : unshifted_image<Dim>;
  }
};

// Row `to` of a field becomes a copy of row `from`.
template <class View>
KOKKOS_INLINE_FUNCTION void copy_row(const View& field, int to, int from) {
  for (int k = 0; k < row_components(field); ++k) row_component(field, to, k) = row_component(field, from, k);
}

template <class ExecSpace, int Dim>
class SerialDomain {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using ParticlesT = Particles<memory_space, Dim>;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;

  SerialDomain() = default;
  explicit SerialDomain(const DomainBounds<Dim>& box, const Periodicity& periodicity = {}) : box_(box) {
    for (int d = 0; d < 3; ++d) {
      if (!periodicity.periodic[d]) continue;
      if (d >= Dim)
        throw std::invalid_argument("domain: axis " + std::to_string(d) + " is periodic in a " +
                                    std::to_string(Dim) + "-D run");
      if (!(periodicity.hi[d] > periodicity.lo[d]))
        throw std::invalid_argument("domain: the period along axis " + std::to_string(d) + " is empty");
      wrap_.periodic[d] = true;
      wrap_.lo[d] = periodicity.lo[d];
      wrap_.hi[d] = periodicity.hi[d];
    }
  }

  // The box no particle may leave and the periodic axes (every domain has this setter).
  void reset(const DomainBounds<Dim>& box, const Periodicity& periodicity) { *this = SerialDomain(box, periodicity); }
  const DomainBounds<Dim>& local_box() const { return box_; }
  int rank() const { return 0; }
  int ranks() const { return 1; }
  // This process's share of the particles: all of them (MpiDomain: of the parts every
  // process holds, or of particles every process holds alike).
  template <class HostParticles>
  const HostParticles& partition(const HostParticles& all) const {
    return all;
  }
  template <class HostParticles>
  const HostParticles& partition_shared(const HostParticles& all) const {
    return all;
  }
  // A restart's share: the rows it read, with their columns (MpiDomain: regrouped by the
  // boxes Zoltan cuts at the positions `where`).
  template <unsigned Required, class Positions>
  Regrouped<Dim> partition_at(const HostParticles& part, const Positions&, const HostTable& extra) const {
    return {part, extra};
  }
  // One process has nothing to balance: MpiDomain's settings, accepted and unused.
  void set_rebalance_imbalance(double) {}
  void weigh_by_listed_pairs(double, double) {}

  // The owned rows sorted by id, with the fields flagged Required (MpiDomain: of every
  // process, on one).
  template <unsigned Required>
  HostParticles gather_by_id(const HostParticles& local) const {
    return sorted_by_id<Required>(local, HostTable()).rows;
  }
  // The block of ids the files' rows hold: all of them, sorted (MpiDomain: this process's).
  template <unsigned Required>
  IdBlock<Dim> id_block(const HostParticles& local, const HostTable& extra = HostTable()) const {
    check_ids_below(local, local.n_owned, "serial domain");
    Regrouped<Dim> sorted = sorted_by_id<Required>(local, extra);
    IdBlock<Dim> block{std::move(sorted.rows), std::move(sorted.extra), 0, local.n_owned};
    check_id_block(block, "the serial domain");
    return block;
  }

  int ghosts() const { return n_ghosts_; }
  // The image code of every row, for the neighbour order (valid until the next update).
  ImageCodes<memory_space, Dim> image_codes() const { return {ghost_image_, first_ghost_, n_ghosts_}; }

  // At a neighbour rebuild: wraps the owned particles that left a period (x and x_initial
  // together, so displacements and the reference frame stay consistent), then makes the
  // ghost rows anew: the images of the owned particles within `reach` (the neighbour
  // search's cell size) of a periodic face, with every halo field copied. Grows the
  // particles' capacity (with headroom) when the ghosts do not fit.
  void update_ghosts(ParticlesT& p, double reach) {
    first_ghost_ = p.n_owned;
    if (!any_periodic()) return;
    for (int d = 0; d < Dim; ++d)
      if (wrap_.periodic[d] && wrap_.hi[d] - wrap_.lo[d] < 2.0 * reach)
        throw std::invalid_argument("domain: the period along axis " + std::to_string(d) +
                                    " is shorter than twice the neighbour reach " + format_number(reach) +
                                    " m, so a particle would meet more than one image of another");
    wrap_owned(p);
    const int ghosts = count_images(p, reach);
    if (p.n_owned + ghosts > p.capacity()) p = with_capacity(p, headroom(p.n_owned + ghosts));
    if (static_cast<int>(ghost_owner_.extent(0)) < ghosts) {
      ghost_owner_ = Kokkos::View<int*, memory_space>("domain::ghost_owner", headroom(ghosts));
      ghost_image_ = Kokkos::View<int*, memory_space>("domain::ghost_image", headroom(ghosts));
    }
    list_images(p.n_owned, reach, p);
    n_ghosts_ = ghosts;
    p.n_total = p.n_owned + ghosts;
    exchange_halo(p);
  }

  // Brings the ghost rows' fields flagged Fields (all halo fields, or the set a stage
  // changed: field_halo_drifted, ...) up to date with their owners before a pair pass
  // reads them; positions (x and x_initial) are shifted by the image's periods.
  template <unsigned Fields = field_halo>
  void exchange_halo(const ParticlesT& p) const {
    if (p.n_total - p.n_owned != n_ghosts_ || (n_ghosts_ > 0 && p.n_owned != first_ghost_))
      throw std::logic_error("the serial domain made " + std::to_string(n_ghosts_) +
                             " ghost rows (periodic images), but the particles have " +
                             std::to_string(p.n_total - p.n_owned) + " after " + std::to_string(p.n_owned) +
                             " owned rows");
    if (n_ghosts_ == 0) return;
    constexpr bool shift_x = (ParticlesT::flags_of::x & Fields) == Fields;
    constexpr bool shift_x_initial = (ParticlesT::flags_of::x_initial & Fields) == Fields;
    const int first = first_ghost_;
    const auto owner = ghost_owner_;
    const auto image = ghost_image_;
    const Wrap wrap = wrap_;
    Kokkos::parallel_for(
        "sphfrac::domain::halo", Kokkos::RangePolicy<ExecSpace>(0, n_ghosts_), KOKKOS_LAMBDA(int g) {
          p.template for_each_flagged_field<Fields>([&](const auto& field) { copy_row(field, first + g, owner(g)); });
          for (int d = 0; d < Dim; ++d) {
            const double shift = image_shift<Dim>(image(g), d) * wrap.period(d);
            if (shift_x) p.x(first + g, d) += shift;
            if (shift_x_initial) p.x_initial(first + g, d) += shift;
          }
        });
  }

  // Reductions over all processes.
  template <class T>
  T global_min(T local) const {
    return local;
  }
  template <class T>
  T global_max(T local) const {
    return local;
  }
  template <class T>
  T global_sum(T local) const {
    return local;
  }
  // The message of the lowest process that has one (here: this one's).
  std::string first_message(bool, const std::string& message) const { return message; }

  // The steps of update_ghosts() below are public only because nvcc rejects extended
  // (KOKKOS_LAMBDA) lambdas in private or protected member functions; not an interface.
  struct Wrap {
    bool periodic[Dim] = {};
    double lo[Dim] = {}, hi[Dim] = {};
    KOKKOS_INLINE_FUNCTION double period(int d) const { return periodic[d] ? hi[d] - lo[d] : 0.0; }
    // Bit d set: x lies within reach of a face along periodic axis d (the period is at
    // least twice the reach, so of one face only: image_across tells which).
    KOKKOS_INLINE_FUNCTION unsigned near_faces(const double* x, double reach) const {
      unsigned near = 0;
      for (int d = 0; d < Dim; ++d)
        if (periodic[d] && (x[d] < lo[d] + reach || x[d] >= hi[d] - reach)) near |= 1u << d;
      return near;
    }
    // The code of the image of x across the faces in `faces` (a subset of near_faces): one
    // period up across a low face, down across a high one.
    KOKKOS_INLINE_FUNCTION int image_across(const double* x, unsigned faces, double reach) const {
      int code = 0, digit = 1;
      for (int d = 0; d < Dim; ++d, digit *= 3) {
        const int shift = (faces >> d & 1u) == 0 ? 0 : (x[d] < lo[d] + reach ? 1 : -1);
        code += (shift + 1) * digit;
      }
      return code;
    }
  };

  bool any_periodic() const {
    for (int d = 0; d < Dim; ++d)
      if (wrap_.periodic[d]) return true;
    return false;
  }

  // Particles move less than half the skin between rebuilds, so one period brings an
  // owned particle back into [lo, hi) (up to the round-off of x +- period).
  void wrap_owned(const ParticlesT& p) const {
    const Wrap wrap = wrap_;
    Kokkos::parallel_for(
        "sphfrac::domain::wrap", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned), KOKKOS_LAMBDA(int i) {
          for (int d = 0; d < Dim; ++d) {
            if (!wrap.periodic[d]) continue;
            const double shift = p.x(i, d) < wrap.lo[d] ? wrap.period(d) : (p.x(i, d) >= wrap.hi[d] ? -wrap.period(d) : 0.0);
            if (shift == 0.0) continue;
            p.x(i, d) += shift;
            p.x_initial(i, d) += shift;
          }
        });
  }

  // Images per owned particle (2^(faces it is near) - 1), scanned into image_start_; the total.
  int count_images(const ParticlesT& p, double reach) {
    if (static_cast<int>(image_start_.extent(0)) < p.n_owned + 1)
      image_start_ = Kokkos::View<int*, memory_space>("domain::image_start", p.n_owned + 1);
    const Wrap wrap = wrap_;
    const auto start = image_start_;
    const int n = p.n_owned;
    int total = 0;
    Kokkos::parallel_scan(
        "sphfrac::domain::count_images", Kokkos::RangePolicy<ExecSpace>(0, n + 1),
        KOKKOS_LAMBDA(int i, int& partial, bool final) {
          if (final) start(i) = partial;
          if (i == n) return;
          double x[Dim];
          for (int d = 0; d < Dim; ++d) x[d] = p.x(i, d);
          const unsigned near = wrap.near_faces(x, reach);
          int images = 1;
          for (int d = 0; d < Dim; ++d) images *= (near >> d & 1u) ? 2 : 1;
          partial += images - 1;
        },
        total);
    return total;
  }

  // Ghost rows in owner order, each owner's images in increasing subsets of its near faces.
  void list_images(int n, double reach, const ParticlesT& p) const {
    const Wrap wrap = wrap_;
    const auto start = image_start_;
    const auto owner = ghost_owner_;
    const auto image = ghost_image_;
    Kokkos::parallel_for(
        "sphfrac::domain::list_images", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
          double x[Dim];
          for (int d = 0; d < Dim; ++d) x[d] = p.x(i, d);
          const unsigned near = wrap.near_faces(x, reach);
          int g = start(i);
          for (unsigned faces = 1; faces < (1u << Dim); ++faces) {
            if ((faces & near) != faces) continue;
            owner(g) = i;
            image(g) = wrap.image_across(x, faces, reach);
            ++g;
          }
        });
  }

 private:
  static int headroom(int rows) { return rows + rows / 5 + 16; }

  DomainBounds<Dim> box_{};
  Wrap wrap_{};
  Kokkos::View<int*, memory_space> image_start_, ghost_owner_, ghost_image_;
  int first_ghost_ = 0, n_ghosts_ = 0;
};

}  // namespace sphfrac
