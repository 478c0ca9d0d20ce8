#include "case_config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "core/readable_number.hpp"
#include "material/drucker_prager_match.hpp"
#include "material/elastic_moduli.hpp"

namespace sphfrac {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// Coarser than this the specimen is only a few particles across.
constexpr double kMaxSpacingOverSpecimenSize = 0.1;
// Quasi-static loading: each platen moves at most 1 % of the P-wave speed.
constexpr double kMaxPlatenSpeedOverWaveSpeed = 0.01;
constexpr double kDefaultUcs_Pa = 34.5e6;
// (R47) A crack-band softening modulus must leave the plastic corrector at least a quarter
// of G (A H <= 0.75 G): nearer G the band snaps back.
constexpr double kMaxCrackBandSofteningOverShear = 0.75;
constexpr double kDefaultTensileStrength_Pa = 3.2e6;

const std::array<std::string_view, 7> kSectionNames = {"specimen", "material", "sph",       "loading",
                                                       "run",      "output",   "experiment"};
constexpr std::string_view kFlawsKey = "flaws";
constexpr std::string_view kRefinementKey = "refinement";
// The arrays of tables a case may hold; an override names an entry as key[i].
const std::array<std::string_view, 2> kArrayNames = {kFlawsKey, kRefinementKey};

std::string in_quotes(std::string_view text) { return "'" + std::string(text) + "'"; }

// Allowed values of a float key: an interval, open or closed at either end.
struct Range {
  double low;
  double high;
  bool low_included;
  bool high_included;

  static Range closed(double low, double high) { return {low, high, true, true}; }
  static Range open(double low, double high) { return {low, high, false, false}; }
  static Range open_closed(double low, double high) { return {low, high, false, true}; }
  static Range closed_open(double low, double high) { return {low, high, true, false}; }
  static Range positive() { return open(0.0, kInf); }
  static Range non_negative() { return closed_open(0.0, kInf); }
  static Range any_finite() { return open(-kInf, kInf); }

  bool contains(double x) const {
    const bool above_low = low_included ? x >= low : x > low;
    const bool below_high = high_included ? x <= high : x < high;
    return above_low && below_high;
  }
  std::string text() const {
    return (low_included ? "[" : "(") + format_number(low) + ", " + format_number(high) +
           (high_included ? "]" : ")");
  }
};

// Allowed values of an integer key, both ends included.
struct IntegerRange {
  std::int64_t low;
  std::int64_t high = std::numeric_limits<std::int64_t>::max();
};

template <class Enum>
struct Choice {
  std::string_view name;
  Enum value;
};

using Shape = SpecimenConfig::Shape;
using Plasticity = MaterialConfig::Plasticity;
using DpIntegration = MaterialConfig::DpIntegration;
using Damage = MaterialConfig::Damage;
using DamageExponent = MaterialConfig::DamageExponent;
using GrowthLength = MaterialConfig::GrowthLength;
using Coupling = MaterialConfig::Coupling;
using Kernel = SphConfig::Kernel;
using Contact = LoadingConfig::Contact;

constexpr Choice<Shape> kShapes[] = {
    {"rectangle", Shape::rectangle}, {"disc", Shape::disc}, {"flattened_disc", Shape::flattened_disc}};
using Lattice = SpecimenConfig::Lattice;
constexpr Choice<Lattice> kLattices[] = {
    {"square", Lattice::square}, {"hexagonal", Lattice::hexagonal}, {"jittered", Lattice::jittered}};
constexpr Choice<FlawConfig::Shape> kFlawShapes[] = {{"slot", FlawConfig::Shape::slot},
                                                     {"ellipse", FlawConfig::Shape::ellipse}};
constexpr Choice<FlawConfig::Tip> kFlawTips[] = {{"square", FlawConfig::Tip::square},
                                                 {"rounded", FlawConfig::Tip::rounded}};
constexpr Choice<SphConfig::FlawCut> kFlawCuts[] = {{"reference", SphConfig::FlawCut::reference},
                                                    {"current", SphConfig::FlawCut::current},
                                                    {"none", SphConfig::FlawCut::none}};
constexpr Choice<RefinementConfig::Region> kRefinementRegions[] = {{"flaws", RefinementConfig::Region::flaws},
                                                                  {"box", RefinementConfig::Region::box},
                                                                  {"disc", RefinementConfig::Region::disc}};
constexpr Choice<Plasticity> kPlasticities[] = {{"none", Plasticity::none},
                                                {"drucker_prager", Plasticity::drucker_prager}};
constexpr Choice<DpIntegration> kDpIntegrations[] = {{"implicit", DpIntegration::implicit_return},
                                                     {"bui_explicit", DpIntegration::bui_explicit}};
constexpr Choice<DruckerPragerCone> kDruckerPragerCones[] = {{"plane_strain", DruckerPragerCone::plane_strain},
                                                             {"outer", DruckerPragerCone::outer},
                                                             {"inner", DruckerPragerCone::inner}};
constexpr Choice<Damage> kDamages[] = {{"none", Damage::none}, {"grady_kipp", Damage::grady_kipp}};
constexpr Choice<DamageExponent> kDamageExponents[] = {
    {"cube_root", DamageExponent::cube_root}, {"dimension_root", DamageExponent::dimension_root}};
constexpr Choice<GrowthLength> kGrowthLengths[] = {{"two_h", GrowthLength::two_h},
                                                   {"h", GrowthLength::h}};
constexpr Choice<Coupling> kCouplings[] = {{"spectral_split", Coupling::spectral_split},
                                           {"benz_asphaug", Coupling::benz_asphaug}};
constexpr Choice<Kernel> kKernels[] = {{"cubic_spline", Kernel::cubic_spline},
                                       {"wendland_c2", Kernel::wendland_c2}};
constexpr Choice<Contact> kContacts[] = {{"frictionless", Contact::frictionless},
                                         {"bonded", Contact::bonded}};
constexpr Choice<LoadingConfig::Platens> kPlatens[] = {{"flat", LoadingConfig::Platens::flat},
                                                       {"curved_jaws", LoadingConfig::Platens::curved_jaws}};

// The case-file spelling of an enum value, from the same table that reads it.
template <class Enum, std::size_t N>
std::string_view name_of(Enum value, const Choice<Enum> (&choices)[N]) {
  for (const Choice<Enum>& choice : choices)
    if (choice.value == value) return choice.name;
  return {};
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

// The case's name and which keys came from overrides, for error messages.
class CaseContext {
 public:
  explicit CaseContext(std::string case_name) : case_name_(std::move(case_name)) {}

  void mark_overridden(std::string full_key) { overridden_keys_.insert(std::move(full_key)); }

  [[noreturn]] void fail(const std::string& message) const {
    throw CaseError(case_name_ + ": " + message);
  }
  // Says so when the blamed key's value came from an override rather than the file.
  [[noreturn]] void fail(const std::string& full_key, const std::string& message) const {
    fail(overridden_keys_.count(full_key) ? message + " (value set by override)" : message);
  }

 private:
  std::string case_name_;
  std::set<std::string> overridden_keys_;
};

// Reads one table's keys with type and range checks, remembering which keys it was asked
// for so that finish() can name the unknown ones. Missing required keys are reported by
// finish() after the unknown ones, because a misspelt key usually explains a missing one.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string prefix, const CaseContext& context)
      : table_(table), prefix_(std::move(prefix)), context_(context) {}

  std::string full_key(std::string_view key) const { return prefix_ + "." + std::string(key); }

  std::optional<double> optional_number(std::string_view key, const Range& range) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    double value = 0.0;
    if (const auto* floating = node->as_floating_point()) {
      value = floating->get();
    } else if (const auto* integer = node->as_integer()) {
      value = static_cast<double>(integer->get());
    } else {
      fail_type(key, *node, "a number");
    }
    if (!std::isfinite(value)) fail(key, full_key(key) + " must be a finite number");
    if (!range.contains(value)) {
      fail(key, full_key(key) + " = " + format_number(value) + " is outside the allowed range " +
                    range.text());
    }
    return value;
  }

  double number(std::string_view key, double fallback, const Range& range) {
    return optional_number(key, range).value_or(fallback);
  }

  double required_number(std::string_view key, const Range& range) {
    const std::optional<double> value = optional_number(key, range);
    if (!value) note_missing(key);
    return value.value_or(0.0);
  }

  std::optional<std::int64_t> optional_integer(std::string_view key, const IntegerRange& range) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    const auto* integer = node->as_integer();
    if (integer == nullptr) fail_type(key, *node, "an integer (no decimal point)");
    const std::int64_t value = integer->get();
    if (value < range.low || value > range.high) {
      std::string allowed = "[" + std::to_string(range.low) + ", ";
      allowed += range.high == std::numeric_limits<std::int64_t>::max()
                     ? "inf)"
                     : std::to_string(range.high) + "]";
      fail(key, full_key(key) + " = " + std::to_string(value) + " is outside the allowed range " +
                    allowed);
    }
    return value;
  }

  std::int64_t integer(std::string_view key, std::int64_t fallback, const IntegerRange& range) {
    return optional_integer(key, range).value_or(fallback);
  }

  bool boolean(std::string_view key, bool fallback) {
    const toml::node* node = find(key);
    if (node == nullptr) return fallback;
    const auto* value = node->as_boolean();
    if (value == nullptr) fail_type(key, *node, "a boolean (true or false)");
    return value->get();
  }

  template <class Enum, std::size_t N>
  std::optional<Enum> optional_choice(std::string_view key, const Choice<Enum> (&choices)[N]) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    std::string allowed;
    for (const Choice<Enum>& choice : choices) {
      allowed += (allowed.empty() ? "\"" : ", \"") + std::string(choice.name) + "\"";
    }
    const auto* text = node->as_string();
    if (text == nullptr) fail_type(key, *node, "a string, one of " + allowed);
    for (const Choice<Enum>& choice : choices) {
      if (choice.name == text->get()) return choice.value;
    }
    fail(key, full_key(key) + " = \"" + text->get() + "\" is not one of " + allowed);
  }

  template <class Enum, std::size_t N>
  Enum choice(std::string_view key, Enum fallback, const Choice<Enum> (&choices)[N]) {
    return optional_choice(key, choices).value_or(fallback);
  }

  template <class Enum, std::size_t N>
  Enum required_choice(std::string_view key, const Choice<Enum> (&choices)[N]) {
    const std::optional<Enum> value = optional_choice(key, choices);
    if (!value) note_missing(key);
    return value.value_or(choices[0].value);
  }

  // A key that is known but must not appear in this context (e.g. diameter_m of a rectangle).
  void forbid(std::string_view key, const std::string& reason) {
    if (find(key) != nullptr) fail(key, full_key(key) + " " + reason);
  }

  void finish() const {
    for (const auto& [key, node] : table_) {
      if (read_keys_.count(key.str()) == 0) {
        fail(key.str(), "unknown key " + in_quotes(full_key(key.str())));
      }
    }
    if (!missing_keys_.empty()) {
      context_.fail("missing required key " + in_quotes(full_key(missing_keys_.front())));
    }
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const {
    context_.fail(full_key(key), message);
  }

 private:
  const toml::node* find(std::string_view key) {
    read_keys_.emplace(key);
    return table_.get(key);
  }
  void note_missing(std::string_view key) { missing_keys_.emplace_back(key); }
  [[noreturn]] void fail_type(std::string_view key, const toml::node& node,
                              const std::string& expected) const {
    fail(key, full_key(key) + " must be " + expected + ", got " + std::string(type_name(node)));
  }

  const toml::table& table_;
  std::string prefix_;
  const CaseContext& context_;
  std::set<std::string, std::less<>> read_keys_;
  std::vector<std::string> missing_keys_;
};

const toml::table& section_table(const toml::table& root, std::string_view section,
                                 const CaseContext& context) {
  static const toml::table empty;
  const toml::node* node = root.get(section);
  if (node == nullptr) return empty;
  if (!node->is_table()) {
    context.fail(std::string(section), "section " + in_quotes(section) + " must be a table ([" +
                                           std::string(section) + "]), got " +
                                           std::string(type_name(*node)));
  }
  return *node->as_table();
}

void reject_unknown_sections(const toml::table& root, const CaseContext& context) {
  for (const auto& [key, node] : root) {
    const bool known = std::find(kArrayNames.begin(), kArrayNames.end(), key.str()) != kArrayNames.end() ||
                       std::find(kSectionNames.begin(), kSectionNames.end(), key.str()) != kSectionNames.end();
    if (!known) {
      context.fail(std::string(key.str()),
                   (node.is_table() ? "unknown section " : "unknown key ") + in_quotes(key.str()));
    }
  }
}

SpecimenConfig read_specimen(const toml::table& table, const CaseContext& context) {
  TableReader reader(table, "specimen", context);
  SpecimenConfig specimen;
  specimen.shape = reader.required_choice("shape", kShapes);
  if (specimen.shape == Shape::rectangle) {
    specimen.width_m = reader.required_number("width_m", Range::positive());
    specimen.height_m = reader.required_number("height_m", Range::positive());
    reader.forbid("diameter_m", "applies only to shape = \"disc\"");
    reader.forbid("flat_angle_deg", "applies only to shape = \"flattened_disc\"");
  } else {
    specimen.diameter_m = reader.required_number("diameter_m", Range::positive());
    reader.forbid("width_m", "applies only to shape = \"rectangle\"");
    reader.forbid("height_m", "applies only to shape = \"rectangle\"");
    if (specimen.shape == Shape::flattened_disc) {
      // Below 20 deg the flats may not move the first crack to the centre (Wang et al. 2004);
      // past 45 deg the specimen is more a block than a disc.
      specimen.flat_angle_deg = reader.required_number("flat_angle_deg", Range::closed(10.0, 45.0));
    } else {
      reader.forbid("flat_angle_deg", "applies only to shape = \"flattened_disc\"");
    }
  }
  specimen.particle_spacing_m =
      reader.number("particle_spacing_m", specimen.particle_spacing_m, Range::positive());
  specimen.thickness_m = reader.number("thickness_m", specimen.thickness_m, Range::positive());
  specimen.dimension = static_cast<int>(reader.integer("dimension", specimen.dimension, IntegerRange{2, 3}));
  specimen.lattice = reader.choice("lattice", specimen.lattice, kLattices);
  if (specimen.lattice == Lattice::jittered) {
    specimen.lattice_jitter_fraction = reader.number("lattice_jitter_fraction", specimen.lattice_jitter_fraction,
                                                     Range::open_closed(0.0, 0.25));
  } else {
    reader.forbid("lattice_jitter_fraction", "applies only to lattice = \"jittered\"");
  }
  specimen.refinement_band_spacings =
      reader.number("refinement_band_spacings", specimen.refinement_band_spacings, Range::closed(2.0, 16.0));
  reader.finish();

  const bool is_rectangle = specimen.shape == Shape::rectangle;
  const double smallest_size =
      is_rectangle ? std::min(specimen.width_m, specimen.height_m) : specimen.diameter_m;
  const double spacing_limit = kMaxSpacingOverSpecimenSize * smallest_size;
  if (specimen.particle_spacing_m > spacing_limit) {
    reader.fail("particle_spacing_m",
                "specimen.particle_spacing_m = " + format_number(specimen.particle_spacing_m) +
                    " is outside the allowed range (0, " + format_number(spacing_limit) +
                    "] (at most 0.1 x the smallest specimen dimension)");
  }
  // Particles per side first: area / spacing^2 is inf / inf = NaN, which passes the check
  // below, once both overflow (e.g. 1e200 m sides at 1e160 m spacing: 1e80 particles).
  const double across = (is_rectangle ? specimen.width_m : specimen.diameter_m) /
                        specimen.particle_spacing_m;
  const double along = (is_rectangle ? specimen.height_m : specimen.diameter_m) /
                       specimen.particle_spacing_m;
  // A 3-D specimen is the plane one extruded through its thickness, one layer per spacing.
  const double layers = specimen.thickness_m / specimen.particle_spacing_m;
  if (specimen.dimension == 3 && layers < 1.0) {
    reader.fail("thickness_m", "specimen.thickness_m = " + format_number(specimen.thickness_m) +
                                   " is outside the allowed range [" + format_number(specimen.particle_spacing_m) +
                                   ", inf) in 3-D (at least one particle layer of particle_spacing_m)");
  }
  const double particle_count =
      (is_rectangle ? 1.0 : 0.25 * kPi) * across * along * (specimen.dimension == 3 ? layers : 1.0);
  if (particle_count > kMaxParticleCount) {
    reader.fail("particle_spacing_m",
                "specimen.particle_spacing_m = " + format_number(specimen.particle_spacing_m) +
                    " gives about " + format_number(particle_count) +
                    " particles, more than the limit of " + format_number(kMaxParticleCount));
  }
  return specimen;
}

using Point = std::array<double, 2>;

std::array<Point, 4> flaw_corners(const FlawConfig& flaw) {
  const double angle = flaw.angle_deg * kPi / 180.0;
  const Point along = {0.5 * flaw.length_m * std::cos(angle),
                       0.5 * flaw.length_m * std::sin(angle)};
  const Point across = {-0.5 * flaw.aperture_m * std::sin(angle),
                        0.5 * flaw.aperture_m * std::cos(angle)};
  std::array<Point, 4> corners;
  const double signs[4][2] = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  for (int i = 0; i < 4; ++i) {
    corners[i] = {flaw.center_x_m + signs[i][0] * along[0] + signs[i][1] * across[0],
                  flaw.center_y_m + signs[i][0] * along[1] + signs[i][1] * across[1]};
  }
  return corners;
}

bool inside_specimen(const Point& p, const SpecimenConfig& specimen) {
  if (specimen.shape == Shape::rectangle) {
    return std::abs(p[0]) < 0.5 * specimen.width_m && std::abs(p[1]) < 0.5 * specimen.height_m;
  }
  const double radius = 0.5 * specimen.diameter_m;
  const bool below_flats = specimen.shape != Shape::flattened_disc || std::abs(p[1]) < disc_flat_distance_m(specimen);
  return p[0] * p[0] + p[1] * p[1] < radius * radius && below_flats;
}

// Separating-axis test for two rotated rectangles; touching counts as overlapping, since
// the two cuts would merge into one.
bool flaws_overlap(const FlawConfig& a, const FlawConfig& b) {
  const std::array<Point, 4> corners_a = flaw_corners(a);
  const std::array<Point, 4> corners_b = flaw_corners(b);
  for (const FlawConfig* flaw : {&a, &b}) {
    const double angle = flaw->angle_deg * kPi / 180.0;
    const Point axes[2] = {{std::cos(angle), std::sin(angle)}, {-std::sin(angle), std::cos(angle)}};
    for (const Point& axis : axes) {
      auto project = [&axis](const std::array<Point, 4>& corners) {
        double low = kInf, high = -kInf;
        for (const Point& c : corners) {
          const double s = c[0] * axis[0] + c[1] * axis[1];
          low = std::min(low, s);
          high = std::max(high, s);
        }
        return std::pair{low, high};
      };
      const auto [low_a, high_a] = project(corners_a);
      const auto [low_b, high_b] = project(corners_b);
      if (high_a < low_b || high_b < low_a) return false;
    }
  }
  return true;
}

std::vector<FlawConfig> read_flaws(const toml::table& root, const SpecimenConfig& specimen,
                                   const CaseContext& context) {
  std::vector<FlawConfig> flaws;
  const toml::node* node = root.get(kFlawsKey);
  if (node == nullptr) return flaws;
  const toml::array* entries = node->as_array();
  if (entries == nullptr) {
    context.fail("flaws", "flaws must be an array of tables ([[flaws]]), got " +
                              std::string(type_name(*node)));
  }
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const std::string name = "flaws[" + std::to_string(i) + "]";
    const toml::table* table = entries->get(i)->as_table();
    if (table == nullptr) {
      context.fail(name,
                   name + " must be a table, got " + std::string(type_name(*entries->get(i))));
    }
    TableReader reader(*table, name, context);
    FlawConfig flaw;
    flaw.center_x_m = reader.number("center_x_m", flaw.center_x_m, Range::any_finite());
    flaw.center_y_m = reader.number("center_y_m", flaw.center_y_m, Range::any_finite());
    flaw.length_m = reader.required_number("length_m", Range::positive());
    flaw.aperture_m = reader.required_number("aperture_m", Range::non_negative());
    flaw.angle_deg = reader.required_number("angle_deg", Range::closed_open(0.0, 180.0));
    flaw.shape = reader.choice("shape", flaw.shape, kFlawShapes);
    if (flaw.shape == FlawConfig::Shape::slot) {
      flaw.tip = reader.choice("tip", flaw.tip, kFlawTips);
    } else {
      reader.forbid("tip", "applies only to shape = \"slot\"");
    }
    reader.finish();
    if (flaw.shape == FlawConfig::Shape::ellipse && flaw.aperture_m > flaw.length_m) {
      reader.fail("aperture_m", name + ".aperture_m = " + format_number(flaw.aperture_m) +
                                    " is outside the allowed range [0, length_m = " + format_number(flaw.length_m) +
                                    "] (the ellipse's axis along the flaw is its length)");
    }

    for (const Point& corner : flaw_corners(flaw)) {
      if (!inside_specimen(corner, specimen)) {
        context.fail(name, name + " reaches outside the specimen: its corner (" +
                               format_number(corner[0]) + ", " + format_number(corner[1]) +
                               ") m from the specimen centre is not inside it");
      }
    }
    for (std::size_t j = 0; j < flaws.size(); ++j) {
      if (flaws_overlap(flaws[j], flaw)) {
        context.fail(name, name + " overlaps flaws[" + std::to_string(j) + "]");
      }
    }
    flaws.push_back(flaw);
  }
  return flaws;
}

// [[refinement]] entries, after [specimen], [[flaws]] and [sph] (the grading band must cover
// the kernel support, which sph sets).
std::vector<RefinementConfig> read_refinements(const toml::table& root, SpecimenConfig& specimen,
                                               const std::vector<FlawConfig>& flaws, const SphConfig& sph,
                                               const CaseContext& context) {
  std::vector<RefinementConfig> zones;
  const toml::node* node = root.get(kRefinementKey);
  if (node == nullptr) return zones;
  const toml::array* entries = node->as_array();
  if (entries == nullptr) {
    context.fail("refinement", "refinement must be an array of tables ([[refinement]]), got " +
                                   std::string(type_name(*node)));
  }
  if (specimen.lattice != Lattice::square) {
    context.fail("specimen.lattice", "[[refinement]] needs specimen.lattice = \"square\" (the zones split "
                                     "square cells into 2^dimension children)");
  }
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const std::string name = "refinement[" + std::to_string(i) + "]";
    const toml::table* table = entries->get(i)->as_table();
    if (table == nullptr) {
      context.fail(name, name + " must be a table, got " + std::string(type_name(*entries->get(i))));
    }
    TableReader reader(*table, name, context);
    RefinementConfig zone;
    zone.region = reader.required_choice("region", kRefinementRegions);
    const std::int64_t ratio = reader.integer("spacing_ratio", zone.spacing_ratio, IntegerRange{2, 8});
    if (ratio != 2 && ratio != 4 && ratio != 8) {
      reader.fail("spacing_ratio", name + ".spacing_ratio = " + std::to_string(ratio) + " is not one of 2, 4, 8");
    }
    zone.spacing_ratio = static_cast<int>(ratio);
    const bool is_flaws = zone.region == RefinementConfig::Region::flaws;
    const bool is_box = zone.region == RefinementConfig::Region::box;
    const bool is_disc = zone.region == RefinementConfig::Region::disc;
    for (const char* key : {"distance_m"})
      if (!is_flaws) reader.forbid(key, "applies only to region = \"flaws\"");
    for (const char* key : {"x_min_m", "x_max_m", "y_min_m", "y_max_m"})
      if (!is_box) reader.forbid(key, "applies only to region = \"box\"");
    for (const char* key : {"center_x_m", "center_y_m", "radius_m"})
      if (!is_disc) reader.forbid(key, "applies only to region = \"disc\"");
    if (is_flaws) {
      zone.distance_m = reader.required_number("distance_m", Range::non_negative());
      if (flaws.empty()) reader.fail("region", name + ".region = \"flaws\" but the case has no [[flaws]]");
    } else if (is_box) {
      zone.x_min_m = reader.required_number("x_min_m", Range::any_finite());
      zone.x_max_m = reader.required_number("x_max_m", Range::any_finite());
      zone.y_min_m = reader.required_number("y_min_m", Range::any_finite());
      zone.y_max_m = reader.required_number("y_max_m", Range::any_finite());
    } else {
      zone.center_x_m = reader.required_number("center_x_m", Range::any_finite());
      zone.center_y_m = reader.required_number("center_y_m", Range::any_finite());
      zone.radius_m = reader.required_number("radius_m", Range::positive());
    }
    reader.finish();
    if (is_box && !(zone.x_min_m < zone.x_max_m && zone.y_min_m < zone.y_max_m)) {
      reader.fail("x_max_m", name + " is an empty box: needs x_min_m < x_max_m and y_min_m < y_max_m");
    }
    zones.push_back(zone);
  }
  // A pair of particles two levels apart is kept out of each other's support when a band,
  // half its width in the coarser spacing, exceeds the pair reach kappa h_ab + skin of a
  // coarse particle and one two levels finer: (kappa (1 + 1/4)/2 + skin/h) h/dp.
  const double band_needed =
      2.0 * (kernel_support_over_h(sph.kernel) * 0.625 + sph.skin_over_h) * sph.h_over_dp;
  if (specimen.refinement_band_spacings < band_needed) {
    context.fail("specimen.refinement_band_spacings",
                 "specimen.refinement_band_spacings = " + format_number(specimen.refinement_band_spacings) +
                     " is outside the allowed range [" + format_number(band_needed) +
                     ", 16]: narrower, particles two levels apart would be neighbours (2 (kappa 5/8 + "
                     "sph.skin_over_h) sph.h_over_dp)");
  }
  return zones;
}

MaterialConfig read_material(const toml::table& table, const SpecimenConfig& specimen, const CaseContext& context) {
  const int dimension = specimen.dimension;
  TableReader reader(table, "material", context);
  MaterialConfig m;
  m.density_kg_m3 = reader.number("density_kg_m3", m.density_kg_m3, Range::positive());
  m.young_modulus_Pa = reader.number("young_modulus_Pa", m.young_modulus_Pa, Range::positive());
  m.poisson_ratio = reader.number("poisson_ratio", m.poisson_ratio, Range::open(-1.0, 0.5));

  m.plasticity = reader.choice("plasticity", m.plasticity, kPlasticities);
  m.friction_angle_deg =
      reader.number("friction_angle_deg", m.friction_angle_deg, Range::closed_open(0.0, 70.0));
  m.dilatancy_angle_deg =
      reader.number("dilatancy_angle_deg", m.dilatancy_angle_deg, Range::closed_open(0.0, 70.0));
  m.cohesion_Pa = reader.optional_number("cohesion_Pa", Range::positive());
  m.ucs_Pa = reader.optional_number("ucs_Pa", Range::positive());
  m.dp_integration = reader.choice("dp_integration", m.dp_integration, kDpIntegrations);
  m.drucker_prager_cone = reader.choice("drucker_prager_cone", m.drucker_prager_cone, kDruckerPragerCones);
  m.softening_modulus_Pa =
      reader.number("softening_modulus_Pa", m.softening_modulus_Pa, Range::non_negative());
  m.shear_fracture_energy_J_m2 =
      reader.number("shear_fracture_energy_J_m2", m.shear_fracture_energy_J_m2, Range::non_negative());
  m.shear_band_width_spacings =
      reader.number("shear_band_width_spacings", m.shear_band_width_spacings, Range::closed(1.0, 10.0));
  m.softening_onset_plastic_multiplier =
      reader.number("softening_onset_plastic_multiplier", m.softening_onset_plastic_multiplier,
                    Range::closed(0.0, 1.0));
  m.softening_onset_slip_m =
      reader.number("softening_onset_slip_m", m.softening_onset_slip_m, Range::non_negative());
  m.softening_onset_averaging_radius_m = reader.number(
      "softening_onset_averaging_radius_m", m.softening_onset_averaging_radius_m, Range::closed(0.0, 0.1));
  m.residual_cohesion_Pa =
      reader.number("residual_cohesion_Pa", m.residual_cohesion_Pa, Range::non_negative());

  m.damage = reader.choice("damage", m.damage, kDamages);
  m.weibull_m = reader.number("weibull_m", m.weibull_m, Range::closed(1.0, 50.0));
  m.weibull_k_per_m3 = reader.optional_number("weibull_k_per_m3", Range::positive());
  m.tensile_strength_Pa = reader.optional_number("tensile_strength_Pa", Range::positive());
  m.flaw_reference_volume_m3 = reader.optional_number("flaw_reference_volume_m3", Range::positive());
  m.crack_speed_factor =
      reader.number("crack_speed_factor", m.crack_speed_factor, Range::open_closed(0.0, 1.0));
  m.damage_exponent = reader.choice("damage_exponent", m.damage_exponent, kDamageExponents);
  m.growth_length = reader.choice("growth_length", m.growth_length, kGrowthLengths);
  m.coupling = reader.choice("coupling", m.coupling, kCouplings);
  m.degrade_cohesion = reader.boolean("degrade_cohesion", m.degrade_cohesion);
  m.seed = static_cast<std::uint64_t>(
      reader.integer("seed", static_cast<std::int64_t>(m.seed), IntegerRange{0}));
  reader.finish();

  if (m.dilatancy_angle_deg > m.friction_angle_deg) {
    reader.fail("dilatancy_angle_deg",
                "material.dilatancy_angle_deg = " + format_number(m.dilatancy_angle_deg) +
                    " is outside the allowed range [0, material.friction_angle_deg = " +
                    format_number(m.friction_angle_deg) + "]");
  }
  if (m.cohesion_Pa && m.ucs_Pa) {
    reader.fail("cohesion_Pa",
                "material.cohesion_Pa and material.ucs_Pa are both given; give exactly one");
  }
  const bool ucs_given = m.ucs_Pa.has_value();
  if (!m.cohesion_Pa && !m.ucs_Pa) m.ucs_Pa = kDefaultUcs_Pa;
  const DruckerPragerMatch match = drucker_prager_match(m.drucker_prager_cone, m.friction_angle_deg * kPi / 180.0);
  if (!m.cohesion_Pa && !(uniaxial_limit_denominator(match, dimension) > 0.0)) {
    reader.fail("friction_angle_deg",
                "material.friction_angle_deg = " + format_number(m.friction_angle_deg) + " with drucker_prager_cone = " +
                    std::string(name_of(m.drucker_prager_cone, kDruckerPragerCones)) + " in " + std::to_string(dimension) +
                    "-D gives a cone with no uniaxial limit, so no cohesion matches material.ucs_Pa: give "
                    "material.cohesion_Pa, a smaller angle or another cone");
  }
  // Softening follows max(c_res, c_0 - H (kappa - kappa_0)): c_res above the cohesion in effect, given or
  // derived from the UCS as the solver derives it, would make the material stronger.
  const double cohesion_Pa = m.cohesion_Pa ? *m.cohesion_Pa : cohesion_from_ucs(*m.ucs_Pa, match, dimension);
  if (m.residual_cohesion_Pa > cohesion_Pa) {
    const std::string range = std::string("[0, ") + (m.cohesion_Pa ? "material.cohesion_Pa" : "c") +
                              " = " + format_number(cohesion_Pa) + "]";
    const std::string origin =
        m.cohesion_Pa ? ""
                      : std::string(" (c derived from ") + (ucs_given ? "" : "the default ") +
                            "material.ucs_Pa = " + format_number(*m.ucs_Pa) +
                            " and material.friction_angle_deg = " +
                            format_number(m.friction_angle_deg) + ")";
    reader.fail("residual_cohesion_Pa", "material.residual_cohesion_Pa = " +
                                            format_number(m.residual_cohesion_Pa) +
                                            " is outside the allowed range " + range + origin);
  }
  // The softened yield strength k_c(kappa) must fall slower than G, or the plastic
  // corrector's denominator changes sign: H k_c/c < G with the solver's k_c/c of the cone.
  const double shear_modulus_Pa = ElasticModuli::from_young_poisson(m.young_modulus_Pa, m.poisson_ratio).shear_Pa;
  const double softening_limit_Pa = shear_modulus_Pa / match.kc_per_cohesion;
  if (m.softening_modulus_Pa >= softening_limit_Pa) {
    reader.fail("softening_modulus_Pa",
                "material.softening_modulus_Pa = " + format_number(m.softening_modulus_Pa) +
                    " is outside the allowed range [0, " + format_number(softening_limit_Pa) +
                    ") (G c / k_c of material.drucker_prager_cone)");
  }
  if (m.shear_fracture_energy_J_m2 > 0.0 && m.softening_modulus_Pa > 0.0) {
    reader.fail("shear_fracture_energy_J_m2",
                "material.shear_fracture_energy_J_m2 and material.softening_modulus_Pa are both given; "
                "give at most one (the crack band derives the softening modulus per particle size)");
  }
  const double onset_at_spacing =
      band_slip_onset(m.softening_onset_slip_m, m.shear_band_width_spacings, specimen.particle_spacing_m);
  if (onset_at_spacing > 1.0) {
    reader.fail("softening_onset_slip_m",
                "material.softening_onset_slip_m = " + format_number(m.softening_onset_slip_m) +
                    " with material.shear_band_width_spacings = " + format_number(m.shear_band_width_spacings) +
                    " gives the onset multiplier " + format_number(onset_at_spacing) +
                    " at specimen.particle_spacing_m = " + format_number(specimen.particle_spacing_m) +
                    ", outside the allowed range [0, 1]; the finest spacing allowed is " +
                    format_number(m.softening_onset_slip_m / m.shear_band_width_spacings) + " m");
  }
  if (m.softening_onset_averaging_radius_m > 0.0) {
    if (m.softening_onset_slip_m > 0.0)
      reader.fail("softening_onset_averaging_radius_m",
                  "material.softening_onset_averaging_radius_m and material.softening_onset_slip_m are both given; "
                  "give at most one (two rules for the same onset)");
    if (!(m.softening_onset_plastic_multiplier > 0.0))
      reader.fail("softening_onset_averaging_radius_m",
                  "material.softening_onset_averaging_radius_m = " +
                      format_number(m.softening_onset_averaging_radius_m) +
                      " needs material.softening_onset_plastic_multiplier in (0, 1], the onset the average is "
                      "compared with (0: softening from the first yield, nothing to average)");
    // The average must reach past the particle to its nearest neighbours (R <= dp weighs the
    // particle alone: the local onset). A coarse lattice, where the band is wider than R, is
    // allowed: the rule then tends to the local onset, as the continuum does.
    if (!(m.softening_onset_averaging_radius_m > specimen.particle_spacing_m))
      reader.fail("softening_onset_averaging_radius_m",
                  "material.softening_onset_averaging_radius_m = " +
                      format_number(m.softening_onset_averaging_radius_m) + " is outside the allowed range (" +
                      format_number(specimen.particle_spacing_m) +
                      ", 0.1]: it must exceed specimen.particle_spacing_m");
  }
  if (m.shear_fracture_energy_J_m2 > 0.0) {
    const double dp = specimen.particle_spacing_m;
    const double crack_band_Pa = crack_band_softening_modulus(match, cohesion_Pa, m.residual_cohesion_Pa,
                                                              m.shear_fracture_energy_J_m2,
                                                              m.shear_band_width_spacings, dp);
    const double allowed_Pa = kMaxCrackBandSofteningOverShear * shear_modulus_Pa / match.kc_per_cohesion;
    if (crack_band_Pa > allowed_Pa) {
      reader.fail("shear_fracture_energy_J_m2",
                  "material.shear_fracture_energy_J_m2 = " + format_number(m.shear_fracture_energy_J_m2) +
                      " with material.shear_band_width_spacings = " + format_number(m.shear_band_width_spacings) +
                      " gives the crack-band softening modulus H = " + format_number(crack_band_Pa) +
                      " Pa at specimen.particle_spacing_m = " + format_number(dp) +
                      ", outside the allowed range (0, " + format_number(allowed_Pa) +
                      "] (0.75 G c / k_c: nearer G the band snaps back); the coarsest spacing allowed is " +
                      format_number(dp * allowed_Pa / crack_band_Pa) +
                      " m, or raise material.shear_fracture_energy_J_m2 to at least " +
                      format_number(m.shear_fracture_energy_J_m2 * crack_band_Pa / allowed_Pa));
    }
  }
  if (m.weibull_k_per_m3 && m.tensile_strength_Pa) {
    reader.fail("weibull_k_per_m3",
                "material.weibull_k_per_m3 and material.tensile_strength_Pa are both given; "
                "give exactly one");
  }
  if (!m.weibull_k_per_m3 && !m.tensile_strength_Pa) {
    m.tensile_strength_Pa = kDefaultTensileStrength_Pa;
  }
  return m;
}

SphConfig read_sph(const toml::table& table, const CaseContext& context) {
  TableReader reader(table, "sph", context);
  SphConfig s;
  s.kernel = reader.choice("kernel", s.kernel, kKernels);
  s.h_over_dp = reader.number("h_over_dp", s.h_over_dp, Range::closed(1.0, 2.0));
  s.viscosity_alpha = reader.number("viscosity_alpha", s.viscosity_alpha, Range::closed(0.0, 5.0));
  s.viscosity_beta = reader.number("viscosity_beta", s.viscosity_beta, Range::closed(0.0, 5.0));
  s.viscosity_eta2_factor =
      reader.number("viscosity_eta2_factor", s.viscosity_eta2_factor, Range::open_closed(0.0, 1.0));
  s.artificial_stress_epsilon = reader.number("artificial_stress_epsilon",
                                              s.artificial_stress_epsilon, Range::closed(0.0, 1.0));
  s.artificial_stress_exponent = static_cast<int>(
      reader.integer("artificial_stress_exponent", s.artificial_stress_exponent, IntegerRange{1, 8}));
  s.cfl = reader.number("cfl", s.cfl, Range::open_closed(0.0, 0.5));
  s.skin_over_h = reader.number("skin_over_h", s.skin_over_h, Range::closed(0.0, 1.0));
  s.gradient_correction = reader.boolean("gradient_correction", s.gradient_correction);
  s.gradient_offsets = reader.boolean("gradient_offsets", s.gradient_offsets);
  s.flaw_cut = reader.choice("flaw_cut", s.flaw_cut, kFlawCuts);
  reader.finish();
  return s;
}

LoadingConfig read_loading(const toml::table& table, const SpecimenConfig& specimen,
                           const MaterialConfig& material, const SphConfig& sph, const CaseContext& context) {
  TableReader reader(table, "loading", context);
  LoadingConfig l;
  l.platen_speed_m_s = reader.number("platen_speed_m_s", l.platen_speed_m_s, Range::positive());
  l.contact = reader.choice("contact", l.contact, kContacts);
  l.platen_rows =
      static_cast<int>(reader.integer("platen_rows", l.platen_rows, IntegerRange{3, 100}));
  l.ramp_time_s = reader.number("ramp_time_s", l.ramp_time_s, Range::closed(0.0, 1.0));
  l.platen_width_m = reader.optional_number("platen_width_m", Range::positive());
  l.platens = reader.choice("platens", l.platens, kPlatens);
  if (l.platens == LoadingConfig::Platens::curved_jaws) {
    if (specimen.shape != SpecimenConfig::Shape::disc)
      reader.fail("platens", "loading.platens = \"curved_jaws\" applies only to specimen.shape = \"disc\"");
    // ISRM (1978): jaws of 1.5 R; a jaw of the disc's own radius or less would not touch it on
    // the axis alone, and past 10 R it is a flat platen for the disc.
    const double radius = 0.5 * specimen.diameter_m;
    l.jaw_radius_m = reader.number("jaw_radius_m", 1.5 * radius, Range::open_closed(radius, 10.0 * radius));
    if (l.platen_width_m && *l.platen_width_m > specimen.diameter_m)
      reader.fail("platen_width_m", "loading.platen_width_m = " + format_number(*l.platen_width_m) +
                                        " is outside the allowed range (0, " + format_number(specimen.diameter_m) +
                                        "] for curved jaws (the jaw's chord, at most the disc's diameter)");
  } else {
    reader.forbid("jaw_radius_m", "applies only to platens = \"curved_jaws\"");
  }
  reader.finish();

  const double wave_speed_m_s = ElasticModuli::from_young_poisson(material.young_modulus_Pa, material.poisson_ratio)
                                    .p_wave_speed(material.density_kg_m3);
  const double speed_limit_m_s = kMaxPlatenSpeedOverWaveSpeed * wave_speed_m_s;
  if (l.platen_speed_m_s > speed_limit_m_s) {
    reader.fail("platen_speed_m_s",
                "loading.platen_speed_m_s = " + format_number(l.platen_speed_m_s) +
                    " is outside the allowed range (0, " + format_number(speed_limit_m_s) +
                    "]: above 0.01 x c_l (c_l = sqrt((K + 4G/3)/rho) = " +
                    format_number(wave_speed_m_s) + " m/s) the loading is not quasi-static");
  }
  // Rows at 1..n spacings behind the surface must cover the kernel support kappa h.
  const double support_over_h = kernel_support_over_h(sph.kernel);
  const int rows_needed = static_cast<int>(std::ceil(support_over_h * sph.h_over_dp));
  if (l.platen_rows < rows_needed) {
    reader.fail("platen_rows", "loading.platen_rows = " + std::to_string(l.platen_rows) +
                                   " is too few: the kernel support needs at least ceil(" +
                                   format_number(support_over_h) + " x sph.h_over_dp) = " +
                                   std::to_string(rows_needed));
  }
  return l;
}

RunConfig read_run(const toml::table& table, const CaseContext& context) {
  TableReader reader(table, "run", context);
  RunConfig r;
  r.end_time_s = reader.optional_number("end_time_s", Range::positive());
  r.max_steps = reader.optional_integer("max_steps", IntegerRange{1});
  r.target_axial_strain = reader.optional_number("target_axial_strain", Range::open(0.0, 1.0));
  r.stop_after_peak_fraction =
      reader.optional_number("stop_after_peak_fraction", Range::open(0.0, 1.0));
  r.rebalance_imbalance = reader.number("rebalance_imbalance", r.rebalance_imbalance, Range::closed_open(1.0, kInf));
  r.work_weighted_partition = reader.boolean("work_weighted_partition", r.work_weighted_partition);
  reader.finish();
  if (!r.end_time_s && !r.max_steps && !r.target_axial_strain && !r.stop_after_peak_fraction) {
    context.fail(
        "missing stop criterion: give at least one of run.end_time_s, run.max_steps, "
        "run.target_axial_strain, run.stop_after_peak_fraction");
  }
  return r;
}

OutputConfig read_output(const toml::table& table, const CaseContext& context) {
  TableReader reader(table, "output", context);
  OutputConfig o;
  o.history_every_steps =
      reader.integer("history_every_steps", o.history_every_steps, IntegerRange{1});
  o.snapshot_every_steps =
      reader.integer("snapshot_every_steps", o.snapshot_every_steps, IntegerRange{0});
  o.checkpoint_every_steps =
      reader.integer("checkpoint_every_steps", o.checkpoint_every_steps, IntegerRange{0});
  o.checkpoints_kept = reader.integer("checkpoints_kept", o.checkpoints_kept, IntegerRange{1, 1000});
  o.write_png = reader.boolean("write_png", o.write_png);
  reader.finish();
  return o;
}

// The experiment's kind and its numbers, as they stand: the experiment checks them.
ExperimentConfig read_experiment(const toml::table& table, const CaseContext& context) {
  ExperimentConfig e;
  for (const auto& [key, node] : table) {
    const std::string name = "experiment." + std::string(key.str());
    if (key.str() == "kind") {
      const auto* text = node.as_string();
      if (text == nullptr) context.fail(name, name + " must be a string, got " + std::string(type_name(node)));
      e.kind = text->get();
      continue;
    }
    const double value = node.is_integer()          ? static_cast<double>(node.as_integer()->get())
                         : node.is_floating_point() ? node.as_floating_point()->get()
                                                    : NAN;
    if (!std::isfinite(value)) context.fail(name, name + " must be a finite number, got " + std::string(type_name(node)));
    e.numbers[std::string(key.str())] = value;
  }
  return e;
}

toml::table parse_toml(std::string_view text, const std::string& source_name,
                       const CaseContext& context) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    const toml::source_position& where = error.source().begin;
    context.fail("syntax error at line " + std::to_string(where.line) + ", column " +
                 std::to_string(where.column) + ": " + std::string(error.description()));
  }
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// The override's value as a TOML node; text that is not one TOML value is a bare string,
// so that "specimen.shape=disc" needs no quotes on a command line.
toml::table parse_override_value(std::string_view value_text) {
  try {
    toml::table parsed = toml::parse("value = " + std::string(value_text));
    if (parsed.size() == 1 && parsed.contains("value")) return parsed;
  } catch (const toml::parse_error&) {
  }
  toml::table bare;
  bare.insert("value", std::string(value_text));
  return bare;
}

// Writes "section.key=value" or "array[i].key=value" (flaws, refinement) into the document, so the value is
// validated exactly like one from the file.
void apply_override(toml::table& root, const std::string& assignment, CaseContext& context) {
  const std::string usage = "override " + in_quotes(assignment) +
                            " is not of the form section.key=value, flaws[i].key=value or refinement[i].key=value";
  const auto equals = assignment.find('=');
  if (equals == std::string::npos) context.fail(usage);
  const std::string_view whole_key = trim(std::string_view(assignment).substr(0, equals));
  const auto dot = whole_key.find('.');
  if (dot == std::string_view::npos) context.fail(usage);
  const std::string_view section = trim(whole_key.substr(0, dot));
  const std::string_view key = trim(whole_key.substr(dot + 1));
  if (section.empty() || key.empty() || key.find('.') != std::string_view::npos)
    context.fail(usage);

  toml::table* target = nullptr;
  std::string section_name(section);
  const auto bracket = section.find('[');
  const std::string_view array_name = section.substr(0, bracket);
  const bool names_array = std::find(kArrayNames.begin(), kArrayNames.end(), array_name) != kArrayNames.end();
  if (names_array && bracket != std::string_view::npos && section.back() == ']') {
    const std::string_view digits = section.substr(bracket + 1, section.size() - bracket - 2);
    toml::array* entries = root[array_name].as_array();
    const std::size_t entry_count = entries ? entries->size() : 0;
    const bool is_index = !digits.empty() && digits.size() < 10 &&
                          digits.find_first_not_of("0123456789") == std::string_view::npos;
    const std::size_t index = is_index ? std::stoul(std::string(digits)) : entry_count;
    if (index >= entry_count) {
      context.fail("override " + in_quotes(assignment) + ": unknown key " + in_quotes(whole_key) +
                   ", the case has " + std::to_string(entry_count) + " " + std::string(array_name) + " entr" +
                   (entry_count == 1 ? "y" : "ies"));
    }
    target = entries->get(index)->as_table();
    section_name = std::string(array_name) + "[" + std::to_string(index) + "]";
  } else {
    if (std::find(kSectionNames.begin(), kSectionNames.end(), section) == kSectionNames.end()) {
      const std::string hint = names_array ? " (an entry's key is " + std::string(array_name) + "[i].key)"
                                           : " (unknown section " + in_quotes(section) + ")";
      context.fail("override " + in_quotes(assignment) + ": unknown key " + in_quotes(whole_key) +
                   hint);
    }
    if (!root.contains(section)) root.insert(section, toml::table{});
    target = root[section].as_table();
  }
  if (target == nullptr) {
    context.fail("override " + in_quotes(assignment) + ": " + section_name + " is not a table");
  }
  toml::table value = parse_override_value(trim(std::string_view(assignment).substr(equals + 1)));
  target->insert_or_assign(key, std::move(*value.get("value")));
  context.mark_overridden(section_name + "." + std::string(key));
}

// source_label prefixes every message: the file's path, or the case name.
CaseConfig read_case(std::string_view toml_text, const std::vector<std::string>& overrides,
                     std::string name, const std::string& source_label) {
  CaseContext context(source_label);
  toml::table root = parse_toml(toml_text, source_label, context);
  for (const std::string& assignment : overrides) apply_override(root, assignment, context);

  reject_unknown_sections(root, context);
  CaseConfig config;
  config.specimen = read_specimen(section_table(root, "specimen", context), context);
  config.experiment = read_experiment(section_table(root, "experiment", context), context);
  config.flaws = read_flaws(root, config.specimen, context);
  config.material = read_material(section_table(root, "material", context), config.specimen, context);
  config.sph = read_sph(section_table(root, "sph", context), context);
  config.refinements = read_refinements(root, config.specimen, config.flaws, config.sph, context);
  config.loading =
      read_loading(section_table(root, "loading", context), config.specimen, config.material, config.sph, context);
  config.run = read_run(section_table(root, "run", context), context);
  config.output = read_output(section_table(root, "output", context), context);
  config.name = std::move(name);
  return config;
}

}  // namespace

std::string_view flaw_shape_name(FlawConfig::Shape shape) { return name_of(shape, kFlawShapes); }
std::string_view flaw_tip_name(FlawConfig::Tip tip) { return name_of(tip, kFlawTips); }

CaseConfig parse_case(std::string_view toml_text, const std::vector<std::string>& overrides,
                      std::string name) {
  const std::string source_label = name;
  return read_case(toml_text, overrides, std::move(name), source_label);
}

std::string read_case_text(const std::string& path) {
  std::error_code error;
  std::ifstream file;
  if (std::filesystem::is_regular_file(path, error)) file.open(path, std::ios::binary);
  if (!file.is_open()) throw CaseError(path + ": cannot open the case file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

CaseConfig load_case(const std::string& path, const std::vector<std::string>& overrides) {
  return read_case(read_case_text(path), overrides, std::filesystem::path(path).stem().string(), path);
}

}  // namespace sphfrac
