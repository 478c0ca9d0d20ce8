#pragma once
// The Brazilian test: a disc compressed across a diameter between platens. It is loaded,
// measured and stopped as the uniaxial test is (its axial stress F / (D t)); it adds the
// indirect tensile stress 2F / (pi D t) to the history and the Brazilian tensile strength,
// the one at peak load, to the summary.
#include "uniaxial_compression.hpp"

namespace sphfrac {

class BrazilianDisc final : public UniaxialCompression {
 public:
  using UniaxialCompression::UniaxialCompression;

  // The uniaxial columns and brazilian_stress_Pa.
  std::string csv_header() const override;
  std::string csv_row(const HistoryRow& row) const override;
  // The uniaxial test's apparent modulus fields and brazilian_tensile_strength_Pa.
  std::vector<std::pair<std::string, std::string>> summary_fields(const RunRecord& record) const override;
};

}  // namespace sphfrac
