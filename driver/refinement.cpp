#include "refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sphfrac {
namespace {

int level_of_ratio(int spacing_ratio) { return spacing_ratio == 8 ? 3 : (spacing_ratio == 4 ? 2 : 1); }

}  // namespace

double distance_to_flaw_m(const FlawConfig& f, double x, double y) {
  const double angle = f.angle_deg * M_PI / 180.0;
  const double dx = x - f.center_x_m, dy = y - f.center_y_m;
  const double along = dx * std::cos(angle) + dy * std::sin(angle), across = -dx * std::sin(angle) + dy * std::cos(angle);
  const double beyond = std::max(std::abs(along) - 0.5 * f.length_m, 0.0);
  return std::sqrt(beyond * beyond + across * across) - 0.5 * f.aperture_m;
}

RefinementLevels::RefinementLevels(const CaseConfig& config)
    : zones_(config.refinements), flaws_(config.flaws), spacing_m_(config.specimen.particle_spacing_m) {
  const double band = config.specimen.refinement_band_spacings;
  for (const RefinementConfig& zone : zones_) {
    const int level = level_of_ratio(zone.spacing_ratio);
    zone_level_.push_back(level);
    finest_ = std::max(finest_, level);
    // Level l's band lies beyond level l + 1's reach and is band spacings of level l wide.
    std::vector<double> reach(level + 1, 0.0);
    for (int l = level - 1; l >= 1; --l) reach[l] = reach[l + 1] + band * std::ldexp(spacing_m_, -l);
    reach_.push_back(reach);
  }
  used_.assign(zones_.size(), false);
}

double RefinementLevels::distance_to_zone(int z, double x, double y) const {
  const RefinementConfig& zone = zones_[z];
  switch (zone.region) {
    case RefinementConfig::Region::flaws: {
      double nearest = std::numeric_limits<double>::infinity();
      for (const FlawConfig& f : flaws_) nearest = std::min(nearest, distance_to_flaw_m(f, x, y));
      return nearest - zone.distance_m;
    }
    case RefinementConfig::Region::box: {
      const double dx = std::max({zone.x_min_m - x, 0.0, x - zone.x_max_m});
      const double dy = std::max({zone.y_min_m - y, 0.0, y - zone.y_max_m});
      return std::sqrt(dx * dx + dy * dy);
    }
    case RefinementConfig::Region::disc:
      return std::hypot(x - zone.center_x_m, y - zone.center_y_m) - zone.radius_m;
  }
  return std::numeric_limits<double>::infinity();
}

bool RefinementLevels::splits(double x, double y, int level) {
  // The cell's half diagonal in the x-y plane.
  const double half_diagonal = std::ldexp(spacing_m_, -level) * M_SQRT1_2;
  bool split = false;
  for (int z = 0; z < static_cast<int>(zones_.size()); ++z) {
    if (level >= zone_level_[z]) continue;
    if (distance_to_zone(z, x, y) - half_diagonal <= reach_[z][level + 1]) {
      used_[z] = true;
      split = true;
    }
  }
  return split;
}

std::vector<int> RefinementLevels::unused_zones() const {
  std::vector<int> unused;
  for (int z = 0; z < static_cast<int>(used_.size()); ++z)
    if (!used_[z]) unused.push_back(z);
  return unused;
}

}  // namespace sphfrac
