// Inputs found by the case-file fuzzer (tests/fuzz) that the reader once mishandled; each
// must now end in a CaseError naming the offending key. The same inputs are in
// tests/fuzz/corpus/regression_*.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case_config.hpp"
#include "driver/expect_case_error.hpp"

namespace sphfrac {
namespace {

using testing::expect_case_error;

// 1e200 m sides at a 1e160 m spacing are 1e80 particles, but the count was computed as
// area / spacing^2 = inf / inf = NaN, which passed the "more than 5e7" check.
TEST(CaseFuzzRegressions, ParticleCountIsCheckedWhenAreaAndSpacingSquaredOverflow) {
  const std::string text = R"(
[specimen]
shape = "rectangle"
width_m = 1e200
height_m = 1e200
particle_spacing_m = 1e160
[run]
max_steps = 1
)";
  expect_case_error(text, {}, "specimen.particle_spacing_m = 1e+160 gives about 1e+80 particles");
}

TEST(CaseFuzzRegressions, DiscParticleCountIsCheckedWhenOverflowingValuesComeFromOverrides) {
  const std::string text = R"(
[specimen]
shape = "disc"
diameter_m = 0.05
[run]
max_steps = 1
)";
  expect_case_error(text, {"specimen.diameter_m=1e200", "specimen.particle_spacing_m=1e160"},
                    "particles, more than the limit of 5e+07 (value set by override)");
}

}  // namespace
}  // namespace sphfrac
