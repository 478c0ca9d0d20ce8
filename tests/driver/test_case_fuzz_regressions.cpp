// Inputs found by the case-file fuzzer (tests/fuzz) that the reader once mishandled; each
// must now end in a CaseError naming the offending key. The same inputs are in
// tests/fuzz/corpus/regression_*.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case_config.hpp"

namespace sphfrac {
namespace {

void expect_case_error(const std::string& text, const std::vector<std::string>& overrides,
                       const std::string& fragment) {
  try {
    parse_case(text, overrides, "fuzz_regression");
    ADD_FAILURE() << "no CaseError; expected one mentioning '" << fragment << "'";
  } catch (const CaseError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
        << "message: " << error.what() << "\nexpected it to mention: " << fragment;
  }
}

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
