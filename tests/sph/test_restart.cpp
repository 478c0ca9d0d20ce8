// A run saved part-way and continued in a new Solver is the uninterrupted run, bit for
// bit: the saved state holds the checkpointed fields (no scratch) and the positions of the
// last neighbour build.
#include "backends.hpp"
#include "sph/bar_fixture.hpp"

namespace sphfrac {
namespace {

using namespace testing::bar;

template <class ExecSpace>
class Restart : public ::testing::Test {};
TYPED_TEST_SUITE(Restart, testing::Backends, testing::BackendName);

// Saved after first_leg steps, continued for second_leg: every field equal to the run's without
// a break. Returns the uninterrupted run's particles.
template <class ExecSpace>
Particles<Kokkos::HostSpace, 2> expect_restart_is_bitwise(const SolverConfig& config) {
  const auto initial = bar_between_platens(1.0);
  const int first_leg = 400, second_leg = 400;

  Solver<ExecSpace, 2> uninterrupted(initial, config);
  for (int n = 0; n < first_leg + second_leg; ++n) uninterrupted.step();

  Solver<ExecSpace, 2> first(initial, config);
  for (int n = 0; n < first_leg; ++n) first.step();
  SolverState<2> saved(first.particles().n_owned);
  first.save_state(saved);
  Solver<ExecSpace, 2> continued(saved, config);
  for (int n = 0; n < second_leg; ++n) continued.step();

  EXPECT_EQ(continued.steps(), uninterrupted.steps());
  EXPECT_EQ(continued.time(), uninterrupted.time());
  EXPECT_EQ(continued.dt(), uninterrupted.dt());
  // The second leg must rebuild the list and break the bar, or it tests little.
  EXPECT_GE(continued.neighbors().builds(), 2) << "no neighbour rebuild after the restart";
  auto a = create_host_copy(uninterrupted.particles());
  auto b = create_host_copy(continued.particles());
  int damaged_at_save = 0, damaged_at_end = 0;
  for (int i = 0; i < a.n_owned; ++i) {
    damaged_at_save += saved.particles.damage_root(i) > 0.5;
    damaged_at_end += a.damage_root(i) > 0.5;
  }
  EXPECT_GT(damaged_at_end, damaged_at_save + nx) << "the bar did not crack in the second leg";

  int mismatched_fields = 0;
  a.for_each_field_with(b, [&](const FieldInfo& field, auto& va, auto& vb) {
    const size_t n = va.span();
    for (size_t k = 0; k < n; ++k)
      if (va.data()[k] != vb.data()[k]) {
        ADD_FAILURE() << "field " << field.name << " differs at flat index " << k << ": " << va.data()[k]
                      << " vs " << vb.data()[k];
        ++mismatched_fields;
        return;
      }
  });
  EXPECT_EQ(mismatched_fields, 0);
  return a;
}

TYPED_TEST(Restart, ContinuedRunMatchesTheUninterruptedOneBitwise) {
  SolverConfig config = full_model();
  config.platen_ramp_time_s = 8e-5;  // the restart falls inside the ramp
  expect_restart_is_bitwise<TypeParam>(config);
}

// The onsets a nonlocal onset (R47) marked travel with the checkpoint, and the restarted
// solver's averages see the same ghosts and cells.
TYPED_TEST(Restart, ContinuedRunWithANonlocalOnsetMatchesBitwise) {
  SolverConfig config = full_model();
  config.platen_ramp_time_s = 8e-5;
  auto& plastic = config.material.drucker_prager;
  plastic.softening_Pa = 1e9;
  plastic.residual_cohesion_Pa = 0.2 * plastic.cohesion_Pa;
  plastic.softening_onset = 1e-5;
  plastic.onset_averaging_radius_m = 3.0 * dp;
  const auto end = expect_restart_is_bitwise<TypeParam>(config);
  int softening = 0;
  for (int i = 0; i < end.n_owned; ++i) softening += end.softening_onset(i) > 0.0;
  EXPECT_GT(softening, 0) << "no particle reached its onset: the test shows nothing about the onsets";
}

}  // namespace
}  // namespace sphfrac
