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

TYPED_TEST(Restart, ContinuedRunMatchesTheUninterruptedOneBitwise) {
  SolverConfig config = full_model();
  config.platen_ramp_time_s = 8e-5;  // the restart falls inside the ramp
  const auto initial = bar_between_platens(1.0);
  const int first_leg = 400, second_leg = 400;

  Solver<TypeParam, 2> uninterrupted(initial, config);
  for (int n = 0; n < first_leg + second_leg; ++n) uninterrupted.step();

  Solver<TypeParam, 2> first(initial, config);
  for (int n = 0; n < first_leg; ++n) first.step();
  SolverState<2> saved(first.particles().n_owned);
  first.save_state(saved);
  Solver<TypeParam, 2> continued(saved, config);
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
}

}  // namespace
}  // namespace sphfrac
