#include "specimen.hpp"

#include <cmath>

namespace sphfrac {
namespace {

struct Point {
  double x, y;
};

// Position of p in the flaw frame: along the flaw and across it.
Point flaw_frame(const FlawConfig& f, double x, double y) {
  const double angle = f.angle_deg * M_PI / 180.0;
  const double dx = x - f.center_x_m, dy = y - f.center_y_m;
  return {dx * std::cos(angle) + dy * std::sin(angle), -dx * std::sin(angle) + dy * std::cos(angle)};
}

bool inside_flaw(const FlawConfig& f, double x, double y, double spacing) {
  const Point q = flaw_frame(f, x, y);
  // A flaw narrower than the lattice still removes the particles it passes between.
  const double half_aperture = std::max(0.5 * f.aperture_m, 0.25 * spacing);
  return std::abs(q.x) <= 0.5 * f.length_m && std::abs(q.y) <= half_aperture;
}

}  // namespace

Specimen build_specimen(const CaseConfig& config) {
  const auto& s = config.specimen;
  const double dp = s.particle_spacing_m;
  const bool disc = s.shape == SpecimenConfig::Shape::disc;
  const double width = disc ? s.diameter_m : s.width_m;
  const double height = disc ? s.diameter_m : s.height_m;
  const int nx = static_cast<int>(std::lround(width / dp));
  const int ny = static_cast<int>(std::lround(height / dp));

  std::vector<Point> solid;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = -0.5 * width + (i + 0.5) * dp, y = -0.5 * height + (j + 0.5) * dp;
      if (disc && x * x + y * y > 0.25 * s.diameter_m * s.diameter_m) continue;
      bool in_flaw = false;
      for (const auto& f : config.flaws) in_flaw = in_flaw || inside_flaw(f, x, y, dp);
      if (!in_flaw) solid.push_back({x, y});
    }

  // Platens: rows of boundary particles beyond the top and bottom, a little wider than
  // the specimen so lateral expansion stays under them.
  const int rows = config.loading.platen_rows;
  const int margin = rows;
  std::vector<Point> platen;
  std::vector<double> platen_speed;
  for (int side = 0; side < 2; ++side)
    for (int r = 0; r < rows; ++r)
      for (int i = -margin; i < nx + margin; ++i) {
        const double x = -0.5 * width + (i + 0.5) * dp;
        const double offset = 0.5 * height + (r + 0.5) * dp;
        platen.push_back({x, side == 0 ? offset : -offset});
        platen_speed.push_back(side == 0 ? -config.loading.platen_speed_m_s
                                         : config.loading.platen_speed_m_s);
      }

  Specimen out;
  out.solids = static_cast<int>(solid.size());
  out.loaded_width_m = width;
  out.loaded_height_m = height;
  const int n = out.solids + static_cast<int>(platen.size());
  out.particles = Particles<Kokkos::HostSpace, 2>(n);
  auto& p = out.particles;
  const double rho = config.material.density_kg_m3;
  for (int k = 0; k < n; ++k) {
    const bool is_solid = k < out.solids;
    const Point q = is_solid ? solid[k] : platen[k - out.solids];
    p.id(k) = k;
    p.kind(k) = is_solid ? kind_solid : kind_boundary;
    p.x(k, 0) = q.x;
    p.x(k, 1) = q.y;
    p.rho(k) = rho;
    p.mass(k) = rho * dp * dp;  // per unit thickness
    p.h(k) = config.sph.h_over_dp * dp;
    if (!is_solid) {
      p.v_prescribed(k) = platen_speed[k - out.solids];
      p.v(k, 1) = p.v_prescribed(k);
    }
  }
  for (const auto& f : config.flaws) {
    const double angle = f.angle_deg * M_PI / 180.0;
    const double hx = 0.5 * f.length_m * std::cos(angle), hy = 0.5 * f.length_m * std::sin(angle);
    out.cuts.push_back({f.center_x_m - hx, f.center_y_m - hy, f.center_x_m + hx, f.center_y_m + hy});
    out.tips.push_back({f.center_x_m - hx, f.center_y_m - hy, f.angle_deg});
    out.tips.push_back({f.center_x_m + hx, f.center_y_m + hy, f.angle_deg});
  }
  return out;
}

}  // namespace sphfrac
