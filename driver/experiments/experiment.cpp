#include "experiment.hpp"

#include "brazilian_disc.hpp"
#include "uniaxial_compression.hpp"

namespace sphfrac {

std::unique_ptr<Experiment> make_experiment(const CaseConfig& config, const SpecimenLayout& specimen) {
  if (is_disc(config.specimen.shape)) return std::make_unique<BrazilianDisc>(config, specimen);
  return std::make_unique<UniaxialCompression>(config, specimen);
}

std::string history_csv(const Experiment& experiment, const std::vector<HistoryRow>& history) {
  std::string csv = experiment.csv_header() + "\n";
  for (const auto& row : history) csv += experiment.csv_row(row) + "\n";
  return csv;
}

}  // namespace sphfrac
