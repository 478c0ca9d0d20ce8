// The files that iterate the particle field registry: a checkpoint restores every field
// flagged checkpointed (and only those), a snapshot holds every field with a snapshot
// form under its snapshot name, and the XDMF lists every dataset a snapshot holds. A
// field added to the registry is covered here without touching this file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "field_values.hpp"
#include "hdf5_io.hpp"
#include "outputs.hpp"

namespace sphfrac {
namespace {

using testing::fill_every_field;
using testing::flattened;

using HostParticles = Particles<Kokkos::HostSpace, 2>;
constexpr int n = 6;

std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sphfrac_" + std::to_string(getpid()) + "_" + name)).string();
}

TEST(FieldOutputs, CheckpointRestoresExactlyTheCheckpointedFields) {
  SolverState<2> state(n);
  fill_every_field(state.particles);
  for (int i = 0; i < n; ++i) state.positions_at_build(i, 0) = state.positions_at_build(i, 1) = 0.5 * i;
  HostParticles peak(n);
  fill_every_field(peak);
  const std::string path = scratch_path("checkpoint.h5");
  write_checkpoint(path, CaseSource{"registry", "text", {}}, state, peak, RunRecord{}, 0);
  const Checkpoint back = read_checkpoint(path);
  std::filesystem::remove(path);
  const auto written = flattened(state.particles), fresh = flattened(HostParticles(n));
  const auto read = flattened(back.solver.particles), read_peak = flattened(back.peak_state);
  for (int k = 0; k < HostParticles::field_count; ++k) {
    const FieldInfo& info = HostParticles::field_info[k];
    EXPECT_EQ(read[k], info.has(field_checkpointed) ? written[k] : fresh[k]) << info.name;
    EXPECT_EQ(read_peak[k], info.has(field_checkpointed) ? written[k] : fresh[k]) << "peak " << info.name;
  }
}

TEST(FieldOutputs, SnapshotHoldsEverySnapshotFieldAndTheXdmfListsEachDataset) {
  const HostParticles p(n);
  fill_every_field(p);
  const std::string path = scratch_path("snapshot.h5");
  write_snapshot(path, p, MaterialModel{}, 1.5e-4, 42);
  const Hdf5Reader in(path);
  const std::string xdmf = xdmf_for({{"snapshot.h5", 1.5e-4, 42, n}});
  int written = 0;
  p.for_each_field([&](const FieldInfo& info, auto& v) {
    if (info.snapshot == SnapshotForm::none) {
      EXPECT_FALSE(in.has(info.name)) << info.name;
      return;
    }
    ++written;
    ASSERT_TRUE(in.has(info.snapshot_name)) << info.name << " missing as " << info.snapshot_name;
    EXPECT_NE(xdmf.find(std::string("snapshot.h5:/") + info.snapshot_name + "<"), std::string::npos)
        << "the XDMF does not list " << info.snapshot_name;
    const auto dims = dataset_dims(in, info.snapshot_name);
    const size_t row = v.span() / n, columns = dims.size() > 1 ? dims[1] : 1;
    if (info.snapshot == SnapshotForm::spatial_vector) EXPECT_EQ(columns, 3u) << info.name << ": padded to 3";
    else EXPECT_EQ(columns, row) << info.name;
    std::vector<double> values(n * columns);
    read_array(in, info.snapshot_name, values.data(), dims);
    for (int i = 0; i < n; ++i)
      for (size_t c = 0; c < columns; ++c)
        EXPECT_EQ(values[i * columns + c], c < row ? double(v.data()[i * row + c]) : 0.0)
            << info.snapshot_name << " particle " << i << " column " << c;
  });
  EXPECT_GE(written, 10);
  for (const char* derived : {"damage", "crack_type", "vertex_index", "time_s", "step"})
    EXPECT_TRUE(in.has(derived)) << derived;
  for (const char* derived : {"damage", "crack_type"})
    EXPECT_NE(xdmf.find(std::string("snapshot.h5:/") + derived + "<"), std::string::npos) << derived;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sphfrac
