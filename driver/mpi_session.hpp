#pragma once
// MPI for a whole program (MPI builds; without MPI a plain start is one process):
// initialised before Kokkos, finalised after it; this process's rank and the count.
#ifdef SPHFRAC_MPI
#include <mpi.h>
#endif
#include <string>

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

// On every process, the message of the lowest-ranked process that has one ("" if none):
// an error only some processes meet (a bad row in their block of a file) stops all alike.
inline std::string first_error_of_all(const std::string& local) {
#ifdef SPHFRAC_MPI
  const int ranks = world_ranks();
  if (ranks == 1) return local;
  const int mine = local.empty() ? ranks : world_rank();
  int first = ranks;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == ranks) return "";
  std::string message = local;
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  message.resize(static_cast<size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  return message;
#else
  return local;
#endif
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
