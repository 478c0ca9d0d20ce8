// libFuzzer target for the case-file reader (driver/case_config.cpp). Every input must either
// give a config within the limits cases/README.md documents or throw CaseError; any other
// exception, a crash, a sanitizer report, a leak or a hang is a bug.
//
// Input layout, as on a command line: the bytes up to the first NUL are the case file, and
// every further NUL-separated piece is one "--set section.key=value" override. An argv entry
// cannot hold a NUL, so no override a user could type is out of reach.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "case_config.hpp"

namespace {

// cases/README.md: area / particle_spacing_m^2 <= 5e7. The driver allocates that many
// particles, so an accepted case above the limit (or with no finite count) is a hole in the
// validation even though parse_case itself returned normally.
constexpr double kMaxParticleCount = 5.0e7;
// Slack for rounding, should the reader compute the count in another order.
constexpr double kCountTolerance = 1.0 + 1.0e-9;
constexpr double kPi = 3.14159265358979323846;

double particle_count(const sphfrac::SpecimenConfig& s) {
  const double dp = s.particle_spacing_m;
  if (sphfrac::is_disc(s.shape)) {
    return 0.25 * kPi * (s.diameter_m / dp) * (s.diameter_m / dp);
  }
  return (s.width_m / dp) * (s.height_m / dp);
}

std::vector<std::string> split_overrides(std::string_view after_file) {
  std::vector<std::string> overrides;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = after_file.find('\0', start);
    if (end == std::string_view::npos) {
      overrides.emplace_back(after_file.substr(start));
      return overrides;
    }
    overrides.emplace_back(after_file.substr(start, end - start));
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t file_end = input.find('\0');
  const std::string_view file = input.substr(0, file_end);
  const std::vector<std::string> overrides =
      file_end == std::string_view::npos ? std::vector<std::string>{}
                                         : split_overrides(input.substr(file_end + 1));
  try {
    const sphfrac::CaseConfig config = sphfrac::parse_case(file, overrides, "fuzz");
    const double count = particle_count(config.specimen);
    // Written so that a NaN count fails too.
    if (!(count <= kMaxParticleCount * kCountTolerance)) {
      std::fprintf(stderr, "fuzz_case_parser: accepted a case with about %g particles\n", count);
      std::abort();
    }
  } catch (const sphfrac::CaseError&) {
    // The expected answer to bad input.
  }
  return 0;
}
