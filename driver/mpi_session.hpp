#pragma once
// MPI for a whole program (MPI builds; without MPI a plain start is one process):
// initialised before Kokkos, finalised after it; this process's rank and the count.
#ifdef SPHFRAC_MPI
#include <mpi.h>
#endif

namespace sphfrac {

// This process in MPI_COMM_WORLD (0 of 1 without MPI).
inline int world_rank() {
  int r = 0;
#ifdef SPHFRAC_MPI
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
#endif
  return r;
}
inline int world_ranks() {
  int n = 1;
#ifdef SPHFRAC_MPI
  MPI_Comm_size(MPI_COMM_WORLD, &n);
#endif
  return n;
}

class MpiSession {
 public:
#ifdef SPHFRAC_MPI
  MpiSession(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
  ~MpiSession() { MPI_Finalize(); }
#else
  MpiSession(int&, char**&) {}
#endif
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return world_rank(); }
  int ranks() const { return world_ranks(); }
  // Ends every process with `code` when this one cannot go on (the others would wait on it).
  void abort_others([[maybe_unused]] int code) const {
#ifdef SPHFRAC_MPI
    if (ranks() > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  }
};

}  // namespace sphfrac
