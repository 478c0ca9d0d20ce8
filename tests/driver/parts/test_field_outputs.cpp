// The files that iterate the particle field registry: a checkpoint restores every field
// flagged checkpointed (and only those), a snapshot holds every field with a snapshot
// form under its snapshot name, and the XDMF lists every dataset a snapshot holds. A
// field added to the registry is covered here without touching this file, except that a
// checkpointed one needs a checkpoint format of its own (CheckpointFormat). Each test runs in
// 2-D and 3-D: the writers are the same code for both.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "checkpoint.hpp"
#include "field_values.hpp"
#include "hdf5_io.hpp"
#include "outputs.hpp"

namespace sphfrac {
namespace {

using testing::fill_every_field;
using testing::flattened;

constexpr int n = 6;

template <class DimConstant>
class FieldOutputs : public ::testing::Test {
 public:
  static constexpr int dimension = DimConstant::value;
};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(FieldOutputs, Dimensions);

std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sphfrac_" + std::to_string(getpid()) + "_" + name)).string();
}

// Distinct values in every field but the kind, which a checkpoint must hold as a
// ParticleKind: solid and boundary particles alternate.
template <int Dim>
void fill_loadable(const Particles<Kokkos::HostSpace, Dim>& p) {
  fill_every_field(p);
  for (int i = 0; i < p.n_owned; ++i) p.kind(i) = i % 2 == 0 ? kind_solid : kind_boundary;
}

// A solver state with a distinct value in every field, build positions and bounds.
template <int Dim>
SolverState<Dim> filled_state() {
  SolverState<Dim> state(n);
  fill_loadable(state.particles);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) state.positions_at_build(i, d) = 0.5 * i + 0.125 * d;
  for (int d = 0; d < Dim; ++d) {
    state.bounds.lo[d] = -1.0 - d;
    state.bounds.hi[d] = 2.0 + d;
  }
  state.time_s = 3e-6;
  state.dt_s = state.initial_dt_s = 1e-8;
  return state;
}

TYPED_TEST(FieldOutputs, CheckpointRestoresExactlyTheCheckpointedFields) {
  constexpr int Dim = TestFixture::dimension;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;
  const SolverState<Dim> state = filled_state<Dim>();
  HostParticles peak(n);
  fill_loadable(peak);
  const std::string path = scratch_path("checkpoint.h5");
  write_checkpoint(path, CaseSource{"registry", "text", {}}, state, peak, RunRecord{}, 0);
  const Checkpoint<Dim> back = read_checkpoint<Dim>(path);
  // The other dimension's reader refuses it, naming the file.
  EXPECT_THROW(read_checkpoint<5 - Dim>(path), Hdf5Error);
  EXPECT_EQ(read_checkpoint_case(path).name, "registry");
  std::filesystem::remove(path);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) EXPECT_EQ(back.solver.positions_at_build(i, d), 0.5 * i + 0.125 * d);
  for (int d = 0; d < Dim; ++d) {
    EXPECT_EQ(back.solver.bounds.lo[d], -1.0 - d);
    EXPECT_EQ(back.solver.bounds.hi[d], 2.0 + d);
  }
  const auto written = flattened(state.particles), fresh = flattened(HostParticles(n));
  const auto read = flattened(back.solver.particles), read_peak = flattened(back.peak_state);
  for (int k = 0; k < HostParticles::field_count; ++k) {
    const FieldInfo& info = HostParticles::field_info[k];
    EXPECT_EQ(read[k], info.has(field_checkpointed) ? written[k] : fresh[k]) << info.name;
    EXPECT_EQ(read_peak[k], info.has(field_checkpointed) ? written[k] : fresh[k]) << "peak " << info.name;
  }
}

// What each of many processes reads at a restart: its block of rows, the blocks together
// every row once, equal to the same rows of the whole read.
TYPED_TEST(FieldOutputs, CheckpointReadInPartsGivesEachRowOnce) {
  constexpr int Dim = TestFixture::dimension;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;
  const SolverState<Dim> state = filled_state<Dim>();
  HostParticles peak(n);
  fill_loadable(peak);
  for (int i = 0; i < n; ++i) peak.rho(i) = 1.0 + i;  // differs from the solver state
  const std::string path = scratch_path("checkpoint_parts.h5");
  write_checkpoint(path, CaseSource{"parts", "text", {}}, state, peak, RunRecord{}, 0);
  const Checkpoint<Dim> whole = read_checkpoint<Dim>(path);
  constexpr int parts = 4;  // 6 rows: 1, 2, 1, 2
  int next_row = 0;
  for (int part = 0; part < parts; ++part) {
    const Checkpoint<Dim> block = read_checkpoint<Dim>(path, part, parts);
    EXPECT_EQ(block.particles_in_file, n);
    const int rows = block.solver.particles.n_owned;
    EXPECT_EQ(rows, n * (part + 1) / parts - n * part / parts);
    ASSERT_EQ(block.peak_state.n_owned, rows);
    for (int k = 0; k < rows; ++k) {
      const int i = next_row + k;
      EXPECT_EQ(block.solver.particles.id(k), whole.solver.particles.id(i));
      EXPECT_EQ(block.peak_state.rho(k), 1.0 + i);
      for (int d = 0; d < Dim; ++d) {
        EXPECT_EQ(block.solver.particles.x(k, d), whole.solver.particles.x(i, d));
        EXPECT_EQ(block.solver.positions_at_build(k, d), 0.5 * i + 0.125 * d);
      }
      for (int c = 0; c < stress_components<Dim>; ++c)
        EXPECT_EQ(block.solver.particles.stress(k, c), whole.solver.particles.stress(i, c));
    }
    next_row += rows;
  }
  EXPECT_EQ(next_row, n);
  EXPECT_THROW(read_checkpoint<Dim>(path, parts, parts), std::logic_error);
  std::filesystem::remove(path);
}

// A checkpoint holding what no run reaches is refused at load, naming the dataset and the
// row: a NaN in any checkpointed real field of either state, a value <= 0 in any field
// flagged positive, an unknown kind.
TYPED_TEST(FieldOutputs, CheckpointWithAnImpossibleValueIsRefusedNamingDatasetAndRow) {
  constexpr int Dim = TestFixture::dimension;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;
  const std::string path = scratch_path("impossible.h5");
  constexpr int row = 4;
  auto refusal = [&](const std::string& group, auto&& spoil) {
    SolverState<Dim> state = filled_state<Dim>();
    HostParticles peak(n);
    fill_loadable(peak);
    spoil(group == "solver" ? state.particles : peak);
    write_checkpoint(path, CaseSource{"impossible", "text", {}}, state, peak, RunRecord{}, 0);
    std::string message;
    try {
      read_checkpoint<Dim>(path);
    } catch (const Hdf5Error& e) {
      message = e.what();
    }
    std::filesystem::remove(path);
    return message;
  };
  int spoiled = 0;
  for (const std::string group : {"solver", "peak"}) {
    for (int k = 0; k < HostParticles::field_count; ++k) {
      const FieldInfo& info = HostParticles::field_info[k];
      if (!info.has(field_checkpointed)) continue;
      for (const double bad : {std::nan(""), 0.0, -2.5}) {
        if (!std::isnan(bad) && !info.has(field_positive)) continue;
        bool real = false;
        const std::string message = refusal(group, [&](const HostParticles& p) {
          int field = 0;
          p.for_each_field([&](const FieldInfo&, auto& v) {
            using T = typename std::decay_t<decltype(v)>::value_type;
            if constexpr (std::is_floating_point_v<T>)
              if (field == k) {
                real = true;
                v.data()[row * (v.span() / n) + v.span() / n - 1] = bad;  // the row's last component
              }
            ++field;
          });
        });
        if (!real) continue;
        ++spoiled;
        EXPECT_NE(message.find(group + "/particles/" + info.name + " holds "), std::string::npos)
            << info.name << " = " << bad << ": " << message;
        EXPECT_NE(message.find("(row " + std::to_string(row) + ")"), std::string::npos) << message;
      }
    }
    const std::string message = refusal(group, [&](const HostParticles& p) { p.kind(row) = 2; });
    EXPECT_NE(message.find(group + "/particles/kind holds 2 at particle id"), std::string::npos) << message;
    EXPECT_NE(message.find("(row " + std::to_string(row) + "), not a particle kind"), std::string::npos) << message;
  }
  EXPECT_GE(spoiled, 2 * 20);  // every real checkpointed field of both states, mass, rho and h thrice
}

// Pruning keeps the newest checkpoints up to the one just written; a later step's file (another
// run's, in a folder reused with --force) neither counts nor goes, so this run's newest stays.
TEST(CheckpointFiles, PruningKeepsTheNewestUpToTheStepJustWritten) {
  namespace fs = std::filesystem;
  const fs::path folder = scratch_path("prune");
  fs::remove_all(folder);
  fs::create_directories(folder);
  for (const long step : {1000L, 2000L, 3000L, 20000L, 20300L}) std::ofstream(folder / checkpoint_name(step)) << "x";
  std::ofstream(folder / "checkpoint_notes.h5") << "x";  // not a checkpoint's name
  prune_checkpoints(folder.string(), 2, 3000);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(folder)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"checkpoint_00002000.h5", "checkpoint_00003000.h5", "checkpoint_00020000.h5",
                                            "checkpoint_00020300.h5", "checkpoint_notes.h5"}));
  fs::remove_all(folder);
}

// The fields of each checkpoint format from 3 on, 2-D and 3-D, as the reader reads it: the
// current one must be what the registry checkpoints. A checkpointed field added, removed or
// reshaped fails here until it has a format of its own: kCheckpointFormat one higher, its
// entry added below (the older ones kept, every entry different), and format_adding in
// checkpoint.cpp told which format added a field, so that older files still load.
TEST(CheckpointFormat, EachFormatHasItsOwnFieldsAndTheCurrentOneIsTheRegistrys) {
  const std::string common = "id:integer32x1 kind:integer32x1 x:real64xD x_initial:real64xD v:real64xD a:real64xD "
                             "v_prescribed:real64x1 mass:real64x1 rho:real64x1 h:real64x1 ";
  const std::string records = "damage_root:real64x1 flaw_eps_min:real64x1 flaw_eps_max:real64x1 "
                              "flaw_count:integer32x1 flaw_active:real64x1 tensile_crack_time:real64x1 "
                              "shear_crack_time:real64x1 tensile_crack_step:integer64x1 shear_crack_step:integer64x1 "
                              "crack_position:real64xD crack_principal_stress:real64x3";
  // 4 added softening_onset (R47), 5 gradient_offset (RF1); 6 changed the record only (the
  // history's columns named, the peak a history row), which test_restart.py reads back.
  const std::string fields_since_5 =
      common + "gradient_offset:real64xD stress:real64xS plastic_multiplier:real64x1 softening_onset:real64x1 " + records;
  struct Format {
    std::string fields, record;
  };
  const std::map<int, Format> formats = {
      {3, {common + "stress:real64xS plastic_multiplier:real64x1 " + records, "fixed history columns"}},
      {4, {common + "stress:real64xS plastic_multiplier:real64x1 softening_onset:real64x1 " + records,
           "fixed history columns"}},
      {5, {fields_since_5, "fixed history columns"}},
      {6, {fields_since_5, "named history columns, peak row"}},
  };
  ASSERT_EQ(formats.rbegin()->first, kCheckpointFormat) << "the current format's fields are not listed here";
  for (auto a = formats.begin(); a != formats.end(); ++a)
    for (auto b = std::next(a); b != formats.end(); ++b)
      EXPECT_NE(a->second.fields + a->second.record, b->second.fields + b->second.record)
          << "formats " << a->first << " and " << b->first << " hold the same";
  auto in_dimension = [](std::string fields, int dim) {
    for (const auto& [symbol, count] : {std::pair{"xD", dim}, std::pair{"xS", dim == 2 ? 4 : 6}})
      for (size_t at = fields.find(symbol); at != std::string::npos; at = fields.find(symbol, at))
        fields.replace(at, 2, "x" + std::to_string(count));
    return fields;
  };
  for (const auto& [version, format] : formats) {
    EXPECT_EQ(checkpointed_fields<2>(version), in_dimension(format.fields, 2)) << "format " << version;
    EXPECT_EQ(checkpointed_fields<3>(version), in_dimension(format.fields, 3)) << "format " << version;
  }
}

TYPED_TEST(FieldOutputs, SnapshotHoldsEverySnapshotFieldAndTheXdmfListsEachDataset) {
  constexpr int Dim = TestFixture::dimension;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;
  const HostParticles p(n);
  fill_every_field(p);
  const std::string path = scratch_path("snapshot.h5");
  write_snapshot(path, p, MaterialModel{}, 1.5e-4, 42);
  const Hdf5Reader in(path);
  const std::string xdmf = xdmf_for<Dim>({{"snapshot.h5", 1.5e-4, 42, n}});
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
    if (info.snapshot == SnapshotForm::spatial_vector) EXPECT_EQ(columns, 3u) << info.name << ": 3 columns";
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
