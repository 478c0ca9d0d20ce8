#pragma once
// A case file (TOML) plus "section.key=value" overrides, read into a plain, validated struct.
// Every key, its unit, default and allowed range is documented in cases/README.md; the
// defaults below are the single source of those defaults. No Kokkos here: the driver maps
// these fields onto the kernels' parameter structs.
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/vocabulary.hpp"

namespace sphfrac {

// More particles than this would not fit one node; it is almost always a unit slip.
inline constexpr double kMaxParticleCount = 5.0e7;

// Any problem with a case: the message names the offending key and what was allowed.
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SpecimenConfig {
  // A disc, or a flattened disc (Wang et al. 2004, physics.md R50): the disc less the caps
  // beyond two flats, each subtending flat_angle_deg (2 alpha) at the centre, that the
  // platens load.
  enum class Shape { rectangle, disc, flattened_disc };
  // Particle arrangement: square rows, hexagonal (rows sqrt(3)/2 dp apart, alternate rows
  // shifted by dp/2), or the square lattice jittered by a seeded random offset.
  enum class Lattice { square, hexagonal, jittered };
  Shape shape = Shape::rectangle;
  Lattice lattice = Lattice::square;
  double lattice_jitter_fraction = 0.1;  // jittered: largest offset per axis / dp
  double width_m = 0.0;     // rectangle only (x extent)
  double height_m = 0.0;    // rectangle only (y extent, the loading axis)
  double diameter_m = 0.0;  // discs only
  double flat_angle_deg = 0.0;  // flattened_disc only: 2 alpha
  double particle_spacing_m = 1.0e-3;
  double thickness_m = 0.0254;  // out-of-plane: force units and the Weibull volume
  int dimension = 2;  // 2: plane strain; 3: a solid (picks the build's Dim = 2 or 3 code)
  // Local refinement ([[refinement]]): each grading band between two levels is this many of
  // the coarser level's spacings wide, so no neighbour pair's spacings differ by more than 2.
  double refinement_band_spacings = 4.0;
};

inline bool is_disc(SpecimenConfig::Shape shape) { return shape != SpecimenConfig::Shape::rectangle; }

// A flattened disc's flats lie this far from its centre: R cos(alpha).
inline double disc_flat_distance_m(const SpecimenConfig& s) {
  return 0.5 * s.diameter_m * std::cos(0.5 * s.flat_angle_deg * M_PI / 180.0);
}

// An open flaw rotated by angle_deg from the horizontal: a slot (length x aperture, with
// square ends as sawn, or ends rounded with radius aperture/2 within the length) or an
// ellipse with axes length and aperture.
struct FlawConfig {
  enum class Shape { slot, ellipse };
  enum class Tip { square, rounded };
  Shape shape = Shape::slot;
  Tip tip = Tip::square;
  double center_x_m = 0.0;  // relative to the specimen centre
  double center_y_m = 0.0;
  double length_m = 0.0;
  double aperture_m = 0.0;
  double angle_deg = 0.0;
};

// A region of the x-y plane (through the thickness in 3-D) whose particles are spacing_ratio
// (2, 4 or 8) times finer than particle_spacing_m: within distance_m of every flaw (its centre
// line widened by half its aperture), a box, or a disc; coordinates from the specimen centre.
// Between levels the spacing halves in bands of SpecimenConfig::refinement_band_spacings.
struct RefinementConfig {
  enum class Region { flaws, box, disc };
  Region region = Region::flaws;
  int spacing_ratio = 2;
  double distance_m = 0.0;  // flaws
  double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;  // box
  double center_x_m = 0.0, center_y_m = 0.0, radius_m = 0.0;         // disc
};

struct MaterialConfig {
  using Plasticity = sphfrac::Plasticity;  // the kernels' names (core/vocabulary.hpp)
  using DpIntegration = sphfrac::DpIntegration;
  using DruckerPragerCone = sphfrac::DruckerPragerCone;
  using Damage = sphfrac::Damage;
  using Coupling = sphfrac::Coupling;
  // Choices the set-up turns into numbers (the root exponent r, the growth length factor).
  enum class DamageExponent { cube_root, dimension_root };
  enum class GrowthLength { two_h, h };

  double density_kg_m3 = 1600.0;
  double young_modulus_Pa = 5.96e9;
  double poisson_ratio = 0.2;

  // Drucker-Prager keys are read and validated even when plasticity = none, so an
  // override can switch the model on or off without editing the file.
  Plasticity plasticity = Plasticity::none;
  double friction_angle_deg = 30.0;
  double dilatancy_angle_deg = 0.0;
  std::optional<double> cohesion_Pa;  // exactly one of cohesion_Pa and ucs_Pa holds a value
  std::optional<double> ucs_Pa;
  DpIntegration dp_integration = DpIntegration::implicit_return;
  DruckerPragerCone drucker_prager_cone = DruckerPragerCone::plane_strain;
  // Cohesion softening: a modulus H (the same for every particle; 0 = perfect plasticity),
  // or the crack band (R47), H from a shear fracture energy G_II per particle size.
  double softening_modulus_Pa = 0.0;
  double shear_fracture_energy_J_m2 = 0.0;  // G_II; 0 = no crack band
  double shear_band_width_spacings = 3.0;  // R47's beta, band width / particle spacing
  double softening_onset_plastic_multiplier = 0.0;  // kappa^p where softening starts
  // R47's plateau: the band slip beta dp kappa_0 where softening starts, with the multiplier above
  // as a floor (0 = the multiplier alone)
  double softening_onset_slip_m = 0.0;
  // R47's plateau by a nonlocal onset: a particle softens once kappa^p averaged over this radius
  // reaches the multiplier above (0 = off; exclusive with the slip)
  double softening_onset_averaging_radius_m = 0.0;
  double residual_cohesion_Pa = 0.0;

  // Grady-Kipp keys, likewise always validated.
  Damage damage = Damage::none;
  double weibull_m = 9.0;
  std::optional<double> weibull_k_per_m3;  // exactly one of these two holds a value
  std::optional<double> tensile_strength_Pa;
  // (R48) each particle draws its flaws as if it held this volume (unset: its own, R32).
  std::optional<double> flaw_reference_volume_m3;
  double crack_speed_factor = 0.4;
  DamageExponent damage_exponent = DamageExponent::cube_root;
  GrowthLength growth_length = GrowthLength::two_h;
  Coupling coupling = Coupling::spectral_split;
  bool degrade_cohesion = false;
  std::uint64_t seed = 1;
};

struct SphConfig {
  using Kernel = KernelKind;
  Kernel kernel = Kernel::cubic_spline;
  double h_over_dp = 1.3;
  double viscosity_alpha = 1.0;
  double viscosity_beta = 1.0;
  double viscosity_eta2_factor = 0.01;  // eta^2 = factor * h^2
  double artificial_stress_epsilon = 0.0;  // off: why in kernels/sph/numerics.hpp
  int artificial_stress_exponent = 4;  // integer in [1, 8]
  double cfl = 0.2;
  double skin_over_h = 0.1;
  bool gradient_correction = false;  // see kernels/sph/numerics.hpp
  // With [[refinement]]: the interfaces' pair-gradient offsets, corrected velocity gradient and
  // momentum difference form (RF1-RF3, docs/refinement.md);
  // false keeps the plain gradient (for comparison: the interfaces then push like a surface).
  bool gradient_offsets = true;
  // No pair interacts across a flaw's centre line, tested on reference or current
  // positions, or no cut at all (a flaw several particles across separates its faces).
  enum class FlawCut { reference, current, none };
  FlawCut flaw_cut = FlawCut::reference;
};

struct LoadingConfig {
  using Contact = sphfrac::Contact;
  double platen_speed_m_s = 0.05;  // each platen, towards the specimen
  Contact contact = Contact::frictionless;
  int platen_rows = 3;
  double ramp_time_s = 1.5e-4;  // platen speed rises linearly from 0 over this time
  // Flat rigid platens, or the curved jaws of the ISRM Brazilian test (a plain disc only):
  // faces that are arcs of jaw_radius_m, each touching the disc on the loading axis.
  enum class Platens { flat, curved_jaws };
  Platens platens = Platens::flat;
  double jaw_radius_m = 0.0;  // curved_jaws only (default 1.5 R)
  // Width of the loading strips centred on the loading axis (for curved jaws the jaw's
  // chord, default R); unset: flat platens wider than the specimen.
  std::optional<double> platen_width_m;
};

// At least one stop criterion holds a value; the run stops at the first one met.
struct RunConfig {
  std::optional<double> end_time_s;
  std::optional<std::int64_t> max_steps;
  std::optional<double> target_axial_strain;
  std::optional<double> stop_after_peak_fraction;  // stop once stress < fraction * peak, after it
  // Many processes: cut new boxes at a neighbour rebuild once (most work on one process) /
  // (mean per process) passes this (results do not depend on it).
  double rebalance_imbalance = 1.1;
  // Many processes, particles of several h: weigh each by its share of a step's work
  // (MpiDomain::WorkWeight) when cutting the boxes; false: by count.
  bool work_weighted_partition = true;
};

struct OutputConfig {
  std::int64_t history_every_steps = 100;
  std::int64_t snapshot_every_steps = 0;  // 0 = final snapshot only
  std::int64_t checkpoint_every_steps = 10000;  // 0 = only the final checkpoint
  std::int64_t checkpoints_kept = 2;            // older checkpoints are deleted
  bool write_png = true;
};

// [experiment]: which test the run is (kind; empty: the specimen's shape decides) and that
// experiment's own keys, numbers in SI units, which the experiment reads and checks itself
// (driver/experiments: make_experiment names the kinds).
struct ExperimentConfig {
  std::string kind;
  std::map<std::string, double> numbers;
};

struct CaseConfig {
  SpecimenConfig specimen;
  ExperimentConfig experiment;
  std::vector<FlawConfig> flaws;
  std::vector<RefinementConfig> refinements;
  MaterialConfig material;
  SphConfig sph;
  LoadingConfig loading;
  RunConfig run;
  OutputConfig output;
  std::string name;  // the case file's stem, or what parse_case was given
};

// How a case file spells a flaw's shape and tip ("slot", "ellipse"; "square", "rounded").
std::string_view flaw_shape_name(FlawConfig::Shape shape);
std::string_view flaw_tip_name(FlawConfig::Tip tip);

// The text of the case file at path. Throws CaseError.
std::string read_case_text(const std::string& path);

// Reads the file at path; name becomes the file's stem. Throws CaseError.
CaseConfig load_case(const std::string& path, const std::vector<std::string>& overrides);

// Each override is "section.key=value", "flaws[i].key=value" or "refinement[i].key=value"; the value is a TOML value
// (number, boolean, quoted string) or else taken as a bare string. Throws CaseError.
CaseConfig parse_case(std::string_view toml_text, const std::vector<std::string>& overrides,
                      std::string name);

}  // namespace sphfrac
