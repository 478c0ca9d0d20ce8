#pragma once
// The notched three-point-bending beam (physics.md check 16; RILEM 50-FMC, ASTM E399): a
// rectangular beam with a notch up from the middle of its lower face (the case's one flaw,
// vertical), resting on two supports at +-span/2 (platen sites at rest under the beam) and
// loaded at mid-span by a pin (platen sites above it moving down at the platen speed). It
// records the load, the load-point displacement, the beam's deflection (mid-span against
// the supports at a quarter depth from the top, as a yoke measures it: without the contacts'
// indentation) and the crack-mouth opening (the notch's faces at the lower face), and
// reports the work of fracture over the ligament (G_F) and K_Ic from the peak load. Its keys ([experiment], SI units):
//   kind = "three_point_bending"
//   span_m           distance between the supports (required; 4 x depth for ASTM E399's K_Ic)
//   support_width_m  width of each support (default 2 mm)
//   pin_width_m      width of the loading pin (default 2 mm)
// It stops by run.stop_after_peak_fraction (of the load) like any experiment: a small
// fraction (e.g. 0.05) runs the test to near complete failure, as G_F needs.
#include "experiment.hpp"

namespace sphfrac {

// (ASTM E399) K_I of a single-edge-notched beam of span/depth 4 under mid-span load P:
// K = P S / (B W^1.5) f(a/W), f the Srawley (1976) geometry factor.
double bending_geometry_factor(double notch_over_depth);

class ThreePointBending final : public Experiment {
 public:
  ThreePointBending(const CaseConfig& config, const SpecimenLayout& specimen);

  // The pin's and the supports' sites (the specimen builder calls it before any experiment
  // exists); checks the keys.
  static PlatenSites platen_sites(const CaseConfig& config);

  void observe(const MeasuredValues& values, const SolverClock& clock, double* row) const override;
  // peak_axial_stress_Pa and strain_at_peak null (no compression), so every summary has them.
  SummaryFields peak_fields(const RunRecord& record) const override;
  // The peak load and displacement, the work of fracture, G_F, K_Ic, the geometry, and the
  // columns a load-displacement plot reads.
  SummaryFields summary_fields(const RunRecord& record) const override;
  // The outer fibre's at mid-span, 6 W v / S^2 (ASTM D790's rate of straining).
  std::optional<std::pair<std::string, double>> nominal_strain_rate() const override {
    return std::pair<std::string, double>{"flexural_strain_rate_per_s",
                                          6.0 * depth_m_ * pin_speed_m_s_ / (span_m_ * span_m_)};
  }

 private:
  double span_m_, depth_m_, notch_depth_m_, thickness_m_, specimen_totals_per_solver_total_, pin_speed_m_s_;
  // Measurements.
  int pin_force_, support_force_, mouth_left_u_, mouth_left_n_, mouth_right_u_, mouth_right_n_;
  int yoke_u_[3], yoke_n_[3];  // sums of u_y and counts at mid-span and over each support
  // History columns.
  int displacement_, deflection_, load_, flexural_stress_, mouth_opening_;
};

}  // namespace sphfrac
