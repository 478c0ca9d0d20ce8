#pragma once
// The domain layer: which particles this process owns, the ghosts it reads, the box its
// particles must stay in, and reductions over all processes. Stages loop over the owned
// rows [0, n_owned); the neighbour search lists owned particles against owned + ghost
// rows (Particles: n_owned <= n_total). This is the serial domain: one process owns every
// particle, there are no ghosts, so the halo exchange has nothing to copy and a global
// reduction is the local value. The MPI domain (Zoltan partition, halo and migration of
// the registry's halo/migrated fields) keeps this interface.
#include <stdexcept>

#include "core/particles.hpp"

namespace sphfrac {

// Box no particle may leave (a particle outside it has been flung out by a blow-up).
template <int Dim>
struct DomainBounds {
  double lo[Dim], hi[Dim];
};

template <int Dim>
class SerialDomain {
 public:
  SerialDomain() = default;
  explicit SerialDomain(const DomainBounds<Dim>& box) : box_(box) {}

  const DomainBounds<Dim>& local_box() const { return box_; }
  int rank() const { return 0; }
  int ranks() const { return 1; }

  // Brings the ghost rows' field_halo fields up to date with their owners before a pair
  // pass reads them. One process has no ghosts; ghost rows here mean a caller built them
  // for a domain that can refresh them.
  template <class P>
  void exchange_halo(const P& p) const {
    if (p.n_total != p.n_owned)
      throw std::logic_error("the serial domain holds no ghosts, but the particles have " +
                             std::to_string(p.n_total - p.n_owned) + " ghost rows");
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

 private:
  DomainBounds<Dim> box_{};
};

}  // namespace sphfrac
