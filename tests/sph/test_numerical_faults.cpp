// A blow-up stops the run with a message naming the step, the particle and the field.
#include <limits>

#include "backends.hpp"
#include "lattice.hpp"
#include "solver.hpp"

namespace sphfrac {
namespace {

template <class ExecSpace>
class NumericalFaults : public ::testing::Test {};
TYPED_TEST_SUITE(NumericalFaults, testing::Backends, testing::BackendName);

SolverConfig elastic(double dp) {
  SolverConfig c;
  c.material.elastic = ElasticModuli::from_young_poisson(5.96e9, 0.2);
  c.material.density0_kg_m3 = 1600.0;
  c.skin_m = 0.13 * dp;
  return c;
}

TYPED_TEST(NumericalFaults, NonFiniteVelocityNamesParticleAndField) {
  const double dp = 1e-3;
  auto host = testing::square_lattice(12, 12, dp, 1.3, 1600.0);
  host.v(77, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    // The first time step is computed at construction, which already finds the NaN.
    Solver<TypeParam, 2> solver(host, elastic(dp));
    solver.step();
    FAIL() << "a NaN velocity did not stop the run";
  } catch (const NumericalFault& fault) {
    const std::string what = fault.what();
    EXPECT_EQ(fault.step, 0);
    EXPECT_EQ(fault.particle_id, 77) << what;
    EXPECT_NE(what.find("particle id 77"), std::string::npos) << what;
    EXPECT_NE(what.find("velocity"), std::string::npos) << what;
  }
}

// A time step 50x the CFL bound makes the explicit scheme explode; the run must stop
// with a fault instead of carrying NaN through.
TYPED_TEST(NumericalFaults, UnstableTimeStepStopsWithAFault) {
  const double dp = 1e-3;
  auto host = testing::square_lattice(12, 12, dp, 1.3, 1600.0);
  for (int k = 0; k < host.n_owned; ++k) host.v(k, 0) = 0.1 * std::sin(0.7 * k);
  SolverConfig config = elastic(dp);
  config.fixed_dt_s = 50.0 * 0.2 * 1.3 * dp / 2034.0;
  Solver<TypeParam, 2> solver(host, config);
  bool faulted = false;
  try {
    for (int n = 0; n < 2000; ++n) solver.step();
  } catch (const NumericalFault& fault) {
    faulted = true;
    EXPECT_NE(std::string(fault.what()).find("numerical fault at step"), std::string::npos);
  }
  EXPECT_TRUE(faulted);
}

}  // namespace
}  // namespace sphfrac
