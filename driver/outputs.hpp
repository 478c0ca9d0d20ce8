#pragma once
// Output files, each written whole through write_bytes_atomically (atomic_file.hpp), or
// under a staging name and renamed when complete (parallel HDF5), so a file in the output
// folder is never half-written.
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "hdf5_io.hpp"
#include "core/particles.hpp"
#include "material/material_model.hpp"
#include "stages/material_state_io.hpp"

namespace sphfrac {

struct SnapshotInfo {
  std::string file;  // name relative to the output folder
  double time_s;
  long step;
  int particles;
};

// One HDF5 snapshot of every particle field the registry lists for snapshots, written
// atomically (Dim = 2 or 3).
template <int Dim>
void write_snapshot(const std::string& path, const Particles<Kokkos::HostSpace, Dim>& p,
                    const MaterialModel& model, double time_s, long step);

// The same file written by every process of `writers` together: each passes its block of
// the ids first .. first + block.n_owned - 1 of `total`, in order (what a domain's id_block
// gives, and checks).
template <int Dim>
void write_snapshot_collectively(const std::string& path, FileWriters writers,
                                 const Particles<Kokkos::HostSpace, Dim>& block, long long first, long long total,
                                 const MaterialModel& model, double time_s, long step);

// XDMF time series over the complete snapshots, for ParaView.
template <int Dim>
std::string xdmf_for(const std::vector<SnapshotInfo>& snapshots);

// Minimal JSON building: values are already-formatted JSON text.
std::string json_number(double v);
std::string json_string(const std::string& s);
std::string json_object(const std::vector<std::pair<std::string, std::string>>& fields);

}  // namespace sphfrac
