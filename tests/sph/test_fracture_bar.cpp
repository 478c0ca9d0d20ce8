// The full model (DP + Grady-Kipp + spectral split) on a bar between two platens: pulled
// apart it breaks across a section, pushed together the same material takes no damage.
#include <map>

#include "backends.hpp"
#include "sph/bar_fixture.hpp"

namespace sphfrac {
namespace {

using namespace testing::bar;

template <class ExecSpace>
std::vector<double> damage_after_loading(double separation_speed, int steps) {
  const SolverConfig config = full_model();
  Solver<ExecSpace, 2> solver(bar_between_platens(separation_speed), config);
  for (int n = 0; n < steps; ++n) solver.step();
  auto p = create_host_copy(solver.particles());
  std::vector<double> damage_by_id(nx * ny, -1.0);
  for (int i = 0; i < p.n_owned; ++i) {
    if (p.kind(i) != kind_solid) continue;
    damage_by_id[p.id(i)] = damage_at<2>(config.material, p, i);
  }
  return damage_by_id;
}

template <class ExecSpace>
class FractureBar : public ::testing::Test {};
TYPED_TEST_SUITE(FractureBar, testing::Backends, testing::BackendName);

TYPED_TEST(FractureBar, TensionBreaksASectionCompressionLeavesNoDamage) {
  // 0.5 m/s per end: the mean strain reaches sigma_t/E = 5.4e-4 after about 22 us.
  const int steps = 700;
  const auto pulled = damage_after_loading<TypeParam>(0.5, steps);
  int broken_rows = 0;
  for (int j = 0; j < ny; ++j) {
    int cracked = 0;
    for (int i = 0; i < nx; ++i) cracked += pulled[j * nx + i] >= 0.9;
    broken_rows += cracked == nx;
  }
  EXPECT_GE(broken_rows, 1) << "no lattice row is cracked all the way across";

  const auto pushed = damage_after_loading<TypeParam>(-0.5, steps);
  for (int id = 0; id < nx * ny; ++id) EXPECT_EQ(pushed[id], 0.0) << "particle " << id;
}

}  // namespace
}  // namespace sphfrac
