// The particle field registry (core/particles.hpp): its entries are consistent, and the
// operations that iterate it (copy between memory spaces, reordering) carry every field
// their flag names, on every backend. A field added to the registry is covered here
// without touching this file.
#include <set>
#include <string>
#include <vector>

#include "backends.hpp"
#include "field_values.hpp"
#include "core/reorder.hpp"

namespace sphfrac {
namespace {

using testing::fill_every_field;
using testing::flattened;

using HostParticles = Particles<Kokkos::HostSpace, 2>;

TEST(FieldRegistry, EntriesAreUniqueAndTheirFlagsConsistent) {
  std::set<std::string> names, snapshot_names;
  int visited = 0;
  HostParticles(3).for_each_field([&](const FieldInfo& info, auto& v) {
    ++visited;
    EXPECT_TRUE(names.insert(info.name).second) << "field " << info.name << " declared twice";
    EXPECT_EQ(std::string(v.label()), info.name) << "the View label is the registry name";
    EXPECT_EQ(v.extent(0), 3u) << info.name << ": one row per particle";
    EXPECT_EQ(info.snapshot == SnapshotForm::none, info.snapshot_name == nullptr) << info.name;
    if (info.snapshot_name) {
      EXPECT_TRUE(snapshot_names.insert(info.snapshot_name).second) << info.snapshot_name;
    }
    // Scratch is rewritten every step: saving or moving it would only cost time.
    if (info.group == FieldGroup::scratch)
      EXPECT_FALSE(info.has(field_checkpointed) || info.has(field_reordered) || info.has(field_migrated))
          << info.name;
    else
      EXPECT_TRUE(info.has(field_persistent)) << info.name << ": state and output must survive restart and moves";
  });
  EXPECT_EQ(visited, HostParticles::field_count);
  // What the restart, the crack analysis and the neighbour search cannot do without.
  for (const char* needed : {"x", "v", "a", "stress", "damage_root", "plastic_multiplier", "tensile_crack_step"})
    EXPECT_TRUE(names.count(needed)) << needed;
}

TEST(FieldRegistry, NewParticlesStartFromTheRegisteredInitialValues) {
  const HostParticles p(4);
  for (int i = 0; i < p.n_owned; ++i) {
    EXPECT_EQ(p.tensile_crack_step(i), -1);
    EXPECT_EQ(p.shear_crack_step(i), -1);
    EXPECT_EQ(p.tensile_crack_time(i), 0.0);
    EXPECT_EQ(p.rho(i), 0.0);
  }
}

template <class ExecSpace>
class FieldOperations : public ::testing::Test {};
TYPED_TEST_SUITE(FieldOperations, testing::Backends, testing::BackendName);

// Host -> device -> host copies every field; a flagged copy only those the flag names and
// leaves the others as a new set has them.
TYPED_TEST(FieldOperations, CopiesCarryEveryFieldOrTheFlaggedOnes) {
  using Mem = typename TypeParam::memory_space;
  const HostParticles source(5);
  fill_every_field(source);
  const auto device = create_device_copy<Mem>(source);
  HostParticles checkpointed_only(5);
  copy_fields(checkpointed_only, device, field_checkpointed);
  const auto full = flattened(source), back = flattened(create_host_copy(device));
  const auto selected = flattened(checkpointed_only), fresh = flattened(HostParticles(5));
  for (int k = 0; k < HostParticles::field_count; ++k) {
    const FieldInfo& info = HostParticles::field_info[k];
    EXPECT_EQ(back[k], full[k]) << info.name;
    EXPECT_EQ(selected[k], info.has(field_checkpointed) ? full[k] : fresh[k]) << info.name;
  }
}

// Reordering permutes every reordered field's rows and leaves the rest as a new set has them.
TYPED_TEST(FieldOperations, ReorderingPermutesEveryReorderedField) {
  using Mem = typename TypeParam::memory_space;
  const int n = 7;
  const HostParticles source(n);
  fill_every_field(source);
  Kokkos::View<int*, Kokkos::HostSpace> order_host("order", n);
  for (int i = 0; i < n; ++i) order_host(i) = (3 * i + 2) % n;  // a permutation of 0..6
  auto order = Kokkos::create_mirror_view_and_copy(Mem(), order_host);
  const auto got = flattened(create_host_copy(reordered<TypeParam, 2>(create_device_copy<Mem>(source), order)));
  const auto before = flattened(source), fresh = flattened(HostParticles(n));
  for (int k = 0; k < HostParticles::field_count; ++k) {
    const FieldInfo& info = HostParticles::field_info[k];
    if (!info.has(field_reordered)) {
      EXPECT_EQ(got[k], fresh[k]) << info.name;
      continue;
    }
    const size_t row = before[k].size() / n;
    std::vector<double> expected(before[k].size());
    for (int i = 0; i < n; ++i)
      for (size_t c = 0; c < row; ++c) expected[i * row + c] = before[k][order_host(i) * row + c];
    EXPECT_EQ(got[k], expected) << info.name;
  }
}

}  // namespace
}  // namespace sphfrac
