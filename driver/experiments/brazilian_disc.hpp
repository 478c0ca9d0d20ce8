#pragma once
// The Brazilian test: a disc compressed across a diameter between platens. It is loaded,
// measured and stopped as the uniaxial test is (its axial stress F / (D t)); it adds the
// indirect tensile stress 2F / (pi D t) and the platens' contact half-width to the history,
// and the Brazilian tensile strength and the contact arc, both at peak load, to the summary.
// A flattened disc is loaded on its flats, a plain one by flat platens or curved jaws.
// history.csv: the uniaxial columns, brazilian_stress_Pa and contact_half_width_m.
#include "uniaxial_compression.hpp"

namespace sphfrac {

// (R50) Wang et al. 2004: a disc loaded on flats of half-angle alpha (radians) fails in
// tension at its centre at sigma_t = k(alpha) 2P / (pi D t).
double flattened_disc_strength_factor(double half_flat_angle_rad);

// Half-width of the platens' contact from each platen's loading-axis force F and its second
// moment sum F x^2 about the axis: an elliptical (Hertz) pressure of half-width a has
// sum F x^2 / sum F = a^2 / 4, so a = 2 (that RMS), the mean over both platens; 0 while a
// platen's net force is not compressive (the top platen pushed up, the bottom one down).
double contact_half_width(double top_force, double top_force_x2, double bottom_force, double bottom_force_x2);

class BrazilianDisc final : public UniaxialCompression {
 public:
  BrazilianDisc(const CaseConfig& config, const SpecimenLayout& specimen);

  // The uniaxial columns and contact_half_width_m.
  void observe(const MeasuredValues& values, const SolverClock& clock, double* row) const override;
  // The uniaxial test's apparent modulus fields, brazilian_tensile_strength_Pa and the
  // contact at the peak (half-width, and the arc it subtends at the centre); for a flattened
  // disc also its flats' angle on the lattice, k(alpha) and k(alpha) 2F/(pi D t).
  SummaryFields summary_fields(const RunRecord& record) const override;

 private:
  bool flattened_;
  double radius_m_;
  double half_flat_angle_rad_;  // of the lattice's flats: cos(alpha) = loaded height / D
  int top_force_x2_, bottom_force_x2_;  // measurements
  int contact_half_width_;              // history column
};

}  // namespace sphfrac
