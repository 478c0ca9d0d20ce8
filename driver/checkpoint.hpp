#pragma once
// Checkpoints (HDF5): the case a run came from, the complete solver state (every particle
// field the registry flags checkpointed, flaws, damage and kappa^p included, in id order
// as a run writes them, plus the positions of the last neighbour build), the state at peak
// stress and the driver's record. Random flaws are drawn once at set-up from the seed and
// the particle identity, so the flaw fields are the whole random state. `sphfrac run --restart FILE` continues from one.
#include <string>
#include <vector>

#include "hdf5_io.hpp"
#include "run_record.hpp"
#include "solver.hpp"

namespace sphfrac {

// The case as given: file text, its name and the --set overrides.
struct CaseSource {
  std::string name;
  std::string text;
  std::vector<std::string> overrides;
};

// The solver and peak states hold the part of the file's rows that was read (all of them,
// or one process's block).
template <int Dim>
struct Checkpoint {
  CaseSource source;
  SolverState<Dim> solver;
  Particles<Kokkos::HostSpace, Dim> peak_state;
  RunRecord record;
  long flaws = 0;
  long long particles_in_file = 0;
};

// The format this build writes (driver/checkpoint.cpp lists what each one added; it reads
// every earlier one from 2 on). A change to the checkpointed fields needs a new format:
// test_field_outputs' CheckpointFormat test holds each format's field list and fails until
// the change has its own number.
inline constexpr int kCheckpointFormat = 6;

// The particle fields a Dim-D checkpoint of `version` holds as the reader reads it (a field
// added by a later format keeps its initial value), in registry order, as "name:real64x2 ..."
// (element type and bits, components per particle).
template <int Dim>
std::string checkpointed_fields(int version = kCheckpointFormat);

// checkpoint_00001234.h5 for step 1234.
std::string checkpoint_name(long step);

// Written whole (atomic_file.hpp).
template <int Dim>
void write_checkpoint(const std::string& path, const CaseSource& source, const SolverState<Dim>& solver,
                      const Particles<Kokkos::HostSpace, Dim>& peak_state, const RunRecord& record, long flaws);

// The same file written by every process of `writers` together: each passes its block of
// the ids first .. first + n - 1 of `total`, in order (a domain's id_block), for the solver
// state (build positions included) and the peak state alike; the record and the case are
// rank 0's.
template <int Dim>
void write_checkpoint_collectively(const std::string& path, FileWriters writers, const CaseSource& source,
                                   const SolverState<Dim>& solver, const Particles<Kokkos::HostSpace, Dim>& peak_state,
                                   long long first, long long total, const RunRecord& record, long flaws);

// The case a checkpoint of either dimension was made from (its case decides the Dim to
// read the rest with). Both throw Hdf5Error naming the file and what is missing or malformed.
// read_checkpoint reads the per-particle rows [total part / parts, total (part + 1) / parts)
// of the solver and peak states (all of them by default; on many processes, each reads
// its part, and the parts together hold every particle once).
CaseSource read_checkpoint_case(const std::string& path);
template <int Dim>
Checkpoint<Dim> read_checkpoint(const std::string& path, int part = 0, int parts = 1);

// Deletes all but the newest `keep` checkpoint_*.h5 files in folder (by step) up to
// newest_step, the one just written: a later step's file is another run's (a folder reused
// with --force) and neither counts nor goes, so it cannot push out this run's newest.
void prune_checkpoints(const std::string& folder, int keep, long newest_step);

}  // namespace sphfrac
