#include "specimen.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "core/row_block.hpp"
#include "core/vocabulary.hpp"
#include "experiments/experiment.hpp"
#include "refinement.hpp"

namespace sphfrac {
namespace {

struct Point {
  double x, y;
};

// Position of (x, y) in the flaw frame: along the flaw and across it. Exactly odd in
// (x - centre), so a point-symmetric lattice loses a point-symmetric set of particles.
Point flaw_frame(const FlawConfig& f, double x, double y) {
  const double angle = f.angle_deg * M_PI / 180.0;
  const double dx = x - f.center_x_m, dy = y - f.center_y_m;
  return {dx * std::cos(angle) + dy * std::sin(angle), -dx * std::sin(angle) + dy * std::cos(angle)};
}

bool inside_flaw(const FlawConfig& f, double x, double y, double spacing) {
  const Point q = flaw_frame(f, x, y);
  const double half_length = 0.5 * f.length_m;
  // A flaw narrower than the lattice still removes the particles it passes between.
  const double half_aperture = std::max(0.5 * f.aperture_m, 0.25 * spacing);
  if (f.shape == FlawConfig::Shape::ellipse) {
    const double u = q.x / half_length, w = q.y / half_aperture;
    return u * u + w * w <= 1.0;
  }
  if (std::abs(q.y) > half_aperture || std::abs(q.x) > half_length) return false;
  if (f.tip == FlawConfig::Tip::square) return true;
  // Rounded ends: semicircles of radius aperture/2 inside the length.
  const double straight = half_length - half_aperture;
  const double beyond = std::abs(q.x) - straight;
  return beyond <= 0.0 || beyond * beyond + q.y * q.y <= half_aperture * half_aperture;
}

// Uniform in [-1, 1) from a seed and an index (splitmix64), so the jitter of a lattice
// site does not depend on the order sites are visited in.
double unit_noise(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + index * 0xbf58476d1ce4e5b9ull + 0x94d049bb133111ebull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

struct Site {
  double x, y, z;
};

// A lattice centred on the specimen centre: columns i in [0, nx), rows j in [0, ny) and,
// in 3-D, layers k in [0, nz) (the plane lattice extruded along z at spacing dp). Counts
// and offsets are point-symmetric: site (i, j, k) and (nx-1-i, ny-1-j, nz-1-k) are mirror
// images.
template <int Dim>
struct Lattice {
  SpecimenConfig::Lattice kind;
  double dp, row_spacing;
  int nx, ny, nz = 1;
  double jitter;  // largest jitter offset per axis, m
  std::uint64_t seed;

  Lattice(const SpecimenConfig& s, double width, double height, std::uint64_t seed_)
      : kind(s.lattice), dp(s.particle_spacing_m), seed(seed_) {
    const bool hex = kind == SpecimenConfig::Lattice::hexagonal;
    row_spacing = hex ? 0.5 * std::sqrt(3.0) * dp : dp;
    nx = static_cast<int>(std::lround(width / dp));
    ny = static_cast<int>(std::lround(height / row_spacing));
    // Alternate rows shift by +-dp/4; an even row count keeps the rows point-symmetric.
    if (hex && ny % 2 == 1) ny += (height / row_spacing > ny) ? 1 : -1;
    // The reader guarantees thickness >= dp in 3-D: at least one layer.
    if constexpr (Dim == 3) nz = static_cast<int>(std::lround(s.thickness_m / dp));
    jitter = kind == SpecimenConfig::Lattice::jittered ? s.lattice_jitter_fraction * dp : 0.0;
  }
  // Height of row j before any jitter.
  double row_y(int j) const { return (j - 0.5 * (ny - 1)) * row_spacing; }
  // Depth of layer k (0 in 2-D).
  double layer_z(int k) const { return Dim == 3 ? (k - 0.5 * (nz - 1)) * dp : 0.0; }
  // Site (i, j, k); rows outside [0, ny) are the platens' (never jittered).
  Site site(int i, int j, int k) const {
    double shift = 0.0;
    if (kind == SpecimenConfig::Lattice::hexagonal) shift = (((j % 2) + 2) % 2 == 0 ? 0.25 : -0.25) * dp;
    Site q{(i - 0.5 * (nx - 1)) * dp + shift, row_y(j), layer_z(k)};
    if (jitter > 0.0 && j >= 0 && j < ny) {
      // A site and its mirror image move by opposite offsets: the set stays point-symmetric.
      const long key = (static_cast<long>(k) * ny + j) * nx + i, mirror = static_cast<long>(nx) * ny * nz - 1 - key;
      const double sign = key <= mirror ? 1.0 : -1.0;
      const std::uint64_t index = Dim * static_cast<std::uint64_t>(std::min(key, mirror));
      q.x += sign * jitter * unit_noise(seed, index);
      q.y += sign * jitter * unit_noise(seed, index + 1);
      if constexpr (Dim == 3) q.z += sign * jitter * unit_noise(seed, index + 2);
    }
    return q;
  }
  // What one particle stands for: its cell's area in 2-D, its volume in 3-D.
  double measure_per_particle() const { return Dim == 3 ? dp * row_spacing * dp : dp * row_spacing; }
};

// Prisms and cylinders in 3-D are the plane specimen extruded through specimen.thickness_m
// (nz layers): a disc becomes a cylinder along z, a flaw a through-thickness slot.
template <int Dim>
Specimen<Dim> build_lattice_specimen(const CaseConfig& config, int part, int parts) {
  const auto& s = config.specimen;
  const double dp = s.particle_spacing_m;
  const bool disc = is_disc(s.shape);
  // A flattened disc keeps the rows (by their unjittered height) inside its flats: each flat
  // is one lattice row, its face within half a row of R cos(alpha).
  const bool flattened = s.shape == SpecimenConfig::Shape::flattened_disc;
  const double flat_distance = flattened ? disc_flat_distance_m(s) : 0.0;
  const double width = disc ? s.diameter_m : s.width_m;
  const double height = disc ? s.diameter_m : s.height_m;
  const Lattice<Dim> lattice(s, width, height, config.material.seed);
  const double radius = 0.5 * s.diameter_m;

  // Each lattice site is a square cell that refinement zones may split into 2^Dim children,
  // recursively (refinement.hpp).
  RefinementLevels refinement(config);
  std::vector<Site> solid;
  std::vector<std::uint8_t> solid_level;
  std::vector<int> removed_by_flaw(config.flaws.size(), 0);
  int top_index = -1;  // highest lattice row holding a solid particle
  int top_split = -1, bottom_split = lattice.ny;  // highest and lowest rows with split cells
  for (int k = 0; k < lattice.nz; ++k)
    for (int j = 0; j < lattice.ny; ++j)
      for (int i = 0; i < lattice.nx; ++i) {
        // A flattened disc's rows are kept or dropped whole, by the unsplit row's height.
        if (flattened && std::abs(lattice.row_y(j)) > flat_distance) continue;
        const Site site = lattice.site(i, j, k);
        for_each_leaf<Dim>(refinement, {site.x, site.y, site.z}, 0, [&](const std::array<double, 3>& c, int level) {
          if (level > 0) {
            top_split = std::max(top_split, j);
            bottom_split = std::min(bottom_split, j);
          }
          if (disc && c[0] * c[0] + c[1] * c[1] > radius * radius) return;
          bool in_flaw = false;
          for (size_t f = 0; f < config.flaws.size(); ++f)
            if (inside_flaw(config.flaws[f], c[0], c[1], std::ldexp(dp, -level))) {
              in_flaw = true;
              ++removed_by_flaw[f];
            }
          if (in_flaw) return;
          if (solid.size() >= kMaxParticleCount)
            throw CaseError("[[refinement]] gives more than " + std::to_string(static_cast<long>(kMaxParticleCount)) +
                            " particles: narrow its zones or lower their spacing_ratio");
          solid.push_back({c[0], c[1], c[2]});
          solid_level.push_back(static_cast<std::uint8_t>(level));
          top_index = std::max(top_index, j);
        });
      }
  for (int z : refinement.unused_zones())
    throw CaseError("refinement[" + std::to_string(z) + "] refines no particle: its zone lies outside the specimen");
  // The platens continue the background lattice: the rows they load stay unsplit.
  if (top_split >= top_index || bottom_split <= lattice.ny - 1 - top_index)
    throw CaseError("[[refinement]] reaches the rows the platens load (the highest or lowest lattice row): "
                    "keep its zones at least one spacing_m plus the grading bands from the loaded faces");

  // Platens: rows of boundary particles continuing the lattice one row spacing beyond the
  // highest and lowest solid rows (the same gap at both), a little wider (and in 3-D
  // thicker) than the specimen so lateral expansion stays under them, or the sites the
  // experiment keeps (loading strips of a given width; a beam's pin and supports). Curved jaws: rows on arcs about the jaw's axis, the face one row spacing
  // beyond the highest solid row on the loading axis, particles a spacing apart along each
  // arc (symmetric about the axis), the bottom jaw the top one's point image.
  const int rows = config.loading.platen_rows;
  const int margin = rows;
  const int layer_margin = Dim == 3 ? margin : 0;
  const int bottom_index = lattice.ny - 1 - top_index;
  const bool jaws = config.loading.platens == LoadingConfig::Platens::curved_jaws;
  const double face_height = lattice.row_y(top_index) + lattice.row_spacing;
  const double jaw_radius = config.loading.jaw_radius_m;
  const double jaw_half_chord = 0.5 * config.loading.platen_width_m.value_or(radius);
  std::vector<Site> platen;
  std::vector<double> platen_speed;
  const PlatenSites kept = platen_sites_of(config);  // the experiment's loading
  auto add_platen_site = [&](Site q, int side) {
    platen.push_back(q);
    const double v = config.loading.platen_speed_m_s;
    platen_speed.push_back(side == 0 ? -v : (kept.bottom_at_rest ? 0.0 : v));
  };
  for (int side = 0; side < 2; ++side)
    for (int r = 0; r < rows; ++r)
      for (int k = -layer_margin; k < lattice.nz + layer_margin; ++k) {
        const double z = lattice.layer_z(k);
        if (jaws) {
          const double arc_radius = jaw_radius + r * lattice.row_spacing;
          const int sites = static_cast<int>(std::floor(std::asin(jaw_half_chord / arc_radius) * arc_radius / dp));
          for (int i = -sites; i <= sites; ++i) {
            const double angle = i * dp / arc_radius;
            const Site q{arc_radius * std::sin(angle), face_height - jaw_radius + arc_radius * std::cos(angle), z};
            add_platen_site(side == 0 ? q : Site{-q.x, -q.y, z}, side);
          }
          continue;
        }
        for (int i = -margin; i < lattice.nx + margin; ++i) {
          const int j = side == 0 ? top_index + 1 + r : bottom_index - 1 - r;
          const Site q = lattice.site(i, j, k);
          if (kept.keeps(q.x, side == 0)) add_platen_site(q, side);
        }
      }

  Specimen<Dim> out;
  out.solids = static_cast<int>(solid.size());
  // What the platens load: the lattice's own extent (each particle stands for one cell).
  out.loaded_width_m = disc ? s.diameter_m : lattice.nx * dp;
  out.loaded_height_m = (top_index - bottom_index + 1) * lattice.row_spacing;
  if constexpr (Dim == 3) {
    out.loaded_depth_m = lattice.nz * dp;
    out.specimen_totals_per_solver_total = 1.0;
  } else {
    out.specimen_totals_per_solver_total = s.thickness_m;
  }
  out.spacing_m = dp;
  out.finest_spacing_m = std::ldexp(dp, -refinement.finest());
  out.solid_level = std::move(solid_level);
  out.removed_by_flaw = removed_by_flaw;
  out.particle_measure = lattice.measure_per_particle();
  // A jaw's grip ramps up over the last quarter row of a solid's approach.
  if (jaws) out.platen_face = {jaw_radius, face_height - jaw_radius, lattice.row_spacing, 0.25 * lattice.row_spacing};
  out.particles_total = out.solids + static_cast<int>(platen.size());
  const RowBlock ids = row_block(out.particles_total, part, parts);
  const double rho = config.material.density_kg_m3;
  // Rows of the particles of ids first, first + 1, ...
  auto fill_rows = [&](Particles<Kokkos::HostSpace, Dim>& p, int first) {
    for (int row = 0; row < p.n_owned; ++row) {
      const int id = first + row;
      const bool is_solid = id < out.solids;
      const Site q = is_solid ? solid[id] : platen[id - out.solids];
      p.id(row) = id;
      p.kind(row) = is_solid ? kind_solid : kind_boundary;
      const double position[3] = {q.x, q.y, q.z};
      for (int d = 0; d < Dim; ++d) p.x(row, d) = p.x_initial(row, d) = position[d];
      const int level = is_solid ? out.solid_level[id] : 0;
      p.rho(row) = rho;
      p.mass(row) = rho * std::ldexp(out.particle_measure, -Dim * level);  // 2-D: per unit thickness
      p.h(row) = config.sph.h_over_dp * std::ldexp(dp, -level);
      if (!is_solid) {
        p.v_prescribed(row) = platen_speed[id - out.solids];
        p.v(row, loading_axis<Dim>) = p.v_prescribed(row);
      }
    }
  };
  out.particles = Particles<Kokkos::HostSpace, Dim>(static_cast<int>(ids.count));
  fill_rows(out.particles, static_cast<int>(ids.first));
  // A cut is the flaw's centre line, tip to tip; in 3-D the plane through it along z.
  for (const auto& f : config.flaws) {
    const double angle = f.angle_deg * M_PI / 180.0;
    const double hx = 0.5 * f.length_m * std::cos(angle), hy = 0.5 * f.length_m * std::sin(angle);
    if (config.sph.flaw_cut != SphConfig::FlawCut::none)
      out.cuts.push_back({f.center_x_m - hx, f.center_y_m - hy, f.center_x_m + hx, f.center_y_m + hy});
  }
  if (!config.refinements.empty() && config.sph.gradient_offsets) {
    // (RF1) The offsets of the whole specimen, the same on every part. Anchored: the platens
    // and the solids within one kernel support (kappa h) of a free face or a flaw, whose sums
    // are the surface's own.
    Particles<Kokkos::HostSpace, Dim> all(out.particles_total);
    fill_rows(all, 0);
    const double half_width = 0.5 * out.loaded_width_m, half_height = 0.5 * out.loaded_height_m;
    const double half_depth = 0.5 * out.loaded_depth_m;
    const double support = kernel_support_over_h(config.sph.kernel);
    std::vector<bool> anchored(all.n_owned);
    for (int i = 0; i < all.n_owned; ++i) {
      const double x = all.x(i, 0), y = all.x(i, 1), z = Dim == 3 ? all.x(i, Dim - 1) : 0.0;
      double to_surface = disc ? radius - std::hypot(x, y) : std::min(half_width - std::abs(x), half_height - std::abs(y));
      if (flattened) to_surface = std::min(to_surface, half_height - std::abs(y));
      if (Dim == 3) to_surface = std::min(to_surface, half_depth - std::abs(z));
      for (const auto& f : config.flaws) to_surface = std::min(to_surface, distance_to_flaw_m(f, x, y));
      anchored[i] = all.kind(i) != kind_solid || to_surface < support * all.h(i);
    }
    out.gradient_offsets = solve_gradient_offsets<Dim>(all, anchored, out.cuts, config.sph.kernel);
    auto& p = out.particles;
    for (int row = 0; row < p.n_owned; ++row)
      for (int d = 0; d < Dim; ++d) p.gradient_offset(row, d) = all.gradient_offset(p.id(row), d);
  }
  return out;
}

}  // namespace

template <int Dim>
Specimen<Dim> build_specimen(const CaseConfig& config, int part, int parts) {
  return build_lattice_specimen<Dim>(config, part, parts);
}

template Specimen<2> build_specimen<2>(const CaseConfig&, int, int);
template Specimen<3> build_specimen<3>(const CaseConfig&, int, int);

}  // namespace sphfrac
