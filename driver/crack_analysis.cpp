#include "crack_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <unordered_map>

#include "outputs.hpp"

namespace sphfrac {
namespace {

constexpr double degree = M_PI / 180.0;
// Particles closer than this (in dp) are linked: past the square lattice's diagonal
// (1.41 dp) and the cubic lattice's (1.73 dp), short of the next shell (2 dp).
constexpr double link_over_spacing(int dimension) { return dimension == 3 ? 1.8 : 1.5; }
// A crack particle borders a flaw within this (in dp) of its slot, in the x-y plane.
constexpr double border_over_spacing = 1.5;
// Fewest particles a kink is fitted to: two or three lattice sites resolve a direction only
// to the lattice's 45-degree steps, so a crack that leaves the tip zone sooner adds its
// next particles (in crack order) up to this count.
constexpr int min_kink_particles = 4;
// Branch-kind bounds on the signed kink (degrees).
constexpr double coplanar_kink_deg = 20.0;
constexpr double along_face_kink_deg = 150.0;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// The reference position's x-y trace (flaws are through-thickness) and the 3-D position.
Vec2 reference(const CrackRecord& r) { return {r.x_ref_m, r.y_ref_m}; }
Vec3 reference_3d(const CrackRecord& r) { return {r.x_ref_m, r.y_ref_m, r.z_ref_m}; }

// Mean of points in N dimensions and their scatter matrix, sum of (q - mean)(q - mean)^T.
template <int N>
struct Scatter {
  Eigen::Matrix<double, N, 1> mean;
  Eigen::Matrix<double, N, N> matrix;
};
template <int N>
Scatter<N> scatter_of(const std::vector<Eigen::Matrix<double, N, 1>>& pts) {
  Scatter<N> out{Eigen::Matrix<double, N, 1>::Zero(), Eigen::Matrix<double, N, N>::Zero()};
  for (const auto& q : pts) out.mean += q;
  out.mean /= static_cast<double>(pts.size());
  for (const auto& q : pts) out.matrix += (q - out.mean) * (q - out.mean).transpose();
  return out;
}

struct Axis {
  Vec2 direction{NAN, NAN};
  Vec2 mean{NAN, NAN};  // centroid of the points
  double extent = 0.0;
};

// Principal axis (unit vector) and extent along it; NaN direction for fewer than 2 points.
Axis principal_axis(const std::vector<Vec2>& pts) {
  Axis out;
  if (pts.size() < 2) return out;
  const Scatter<2> scatter = scatter_of(pts);
  out.mean = scatter.mean;
  out.direction = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter.matrix).eigenvectors().col(1);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& q : pts) {
    const double s = out.direction.dot(q - out.mean);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  out.extent = hi - lo;
  return out;
}

// Sign convention of a normal: its first non-zero component positive.
Vec3 oriented(Vec3 n) {
  for (int d = 0; d < 3; ++d)
    if (std::abs(n[d]) > 1e-12) return n[d] > 0.0 ? n : Vec3(-n);
  return n;
}

// The crack plane's unit normal: in 3-D the least principal axis of the points, NaN when
// they lie on a line (the two lesser variances both below 1e-12 of the largest); in 2-D
// the in-plane normal of the overall direction.
Vec3 plane_normal(const std::vector<Vec3>& pts, const Axis& overall, int dimension) {
  const Vec3 undefined(NAN, NAN, NAN);
  if (dimension != 3) {
    if (!overall.direction.allFinite()) return undefined;
    return oriented(Vec3(-overall.direction.y(), overall.direction.x(), 0.0));
  }
  if (pts.size() < 3) return undefined;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter_of(pts).matrix);
  if (!(eigen.eigenvalues()[1] > 1e-12 * eigen.eigenvalues()[2])) return undefined;
  return oriented(eigen.eigenvectors().col(0));
}

// Acute angle (degrees, 0..90) between a line along `direction` and one along `other`.
double acute_angle_deg(const Vec2& direction, const Vec2& other) {
  if (!direction.allFinite()) return NAN;
  return std::acos(std::min(1.0, std::abs(direction.dot(other)))) / degree;
}
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 flaw_direction(const FlawConfig& f) { return {std::cos(f.angle_deg * degree), std::sin(f.angle_deg * degree)}; }

// Tip t of flaw f: t = 0 at -half_length along the flaw, 1 at +half_length; with the
// outward direction (the flaw plane's extension beyond that tip).
struct Tip {
  Vec2 point, outward;
};
Tip tip_of(const FlawConfig& f, int t) {
  const Vec2 along = flaw_direction(f), centre(f.center_x_m, f.center_y_m);
  const double sign = t == 0 ? -1.0 : 1.0;
  return {centre + sign * 0.5 * f.length_m * along, sign * along};
}

// Signed angle from the tip's outward direction to the branch direction d, positive when
// it turns toward the loading axis (y): toward +y at a tip that points up, -y at one that
// points down; at a horizontal flaw toward whichever half d goes to (both are symmetric);
// at a vertical flaw the outward direction is the loading axis, so any turn is away (< 0).
double signed_kink_deg(const Vec2& outward, const Vec2& d) {
  const double turn = std::atan2(cross(outward, d), outward.dot(d)) / degree;
  const double up = outward.y();
  if (std::abs(outward.x()) < 1e-12) return -std::abs(turn);
  const Vec2 axis(0.0, std::abs(up) < 1e-12 ? (d.y() >= 0.0 ? 1.0 : -1.0) : (up > 0.0 ? 1.0 : -1.0));
  return cross(outward, axis) > 0.0 ? turn : -turn;
}

// The normal of flaw f (its direction turned by +90 degrees).
Vec2 flaw_normal(const FlawConfig& f) {
  const Vec2 along = flaw_direction(f);
  return {-along.y(), along.x()};
}

// Coordinates of q in flaw f's frame: along the flaw and along its normal, from its centre.
Vec2 in_flaw_frame(const FlawConfig& f, const Vec2& q) {
  const Vec2 rel = q - Vec2(f.center_x_m, f.center_y_m);
  return {rel.dot(flaw_direction(f)), rel.dot(flaw_normal(f))};
}

// Which face of flaw f the reference point q leaves from.
std::string face_of(const FlawConfig& f, const Vec2& q) {
  const Vec2 local = in_flaw_frame(f, q), normal = flaw_normal(f);
  if (std::abs(local.x()) > 0.5 * f.length_m) return "tip";
  if (std::abs(normal.y()) > 1e-12) return local.y() * normal.y() > 0.0 ? "upper" : "lower";
  return local.y() * normal.x() > 0.0 ? "right" : "left";
}

// Distance from q to flaw f's slot rectangle (length x aperture, 0 inside): an ellipse or
// rounded tips lie inside it, closer than the 1.5 dp that "borders" allows for.
double distance_to_slot(const FlawConfig& f, const Vec2& q) {
  const Vec2 local = in_flaw_frame(f, q);
  return std::hypot(std::max(0.0, std::abs(local.x()) - 0.5 * f.length_m),
                    std::max(0.0, std::abs(local.y()) - 0.5 * f.aperture_m));
}

// Cracks joined by links, with the flaws each crack borders: union-find to see when a
// joined set first borders two flaws, and the link graph for the chain of cracks between
// them.
class Bridges {
 public:
  struct Touch {
    int flaw;
    const CrackRecord* record;  // the set's first particle bordering that flaw
  };
  void add_crack() {
    parent_.push_back(static_cast<int>(parent_.size()));
    touches_.emplace_back();
    neighbours_.emplace_back();
    borders_.emplace_back();
  }
  int root(int c) {
    while (parent_[c] != c) c = parent_[c] = parent_[parent_[c]];
    return c;
  }
  void join(int a, int b) {
    neighbours_[a].push_back(b);
    neighbours_[b].push_back(a);
    a = root(a), b = root(b);
    if (a == b) return;
    parent_[b] = a;
    for (const Touch& t : touches_[b]) add_touch(a, t);
  }
  void touch(int crack, Touch t) {
    if (std::find(borders_[crack].begin(), borders_[crack].end(), t.flaw) == borders_[crack].end())
      borders_[crack].push_back(t.flaw);
    add_touch(root(crack), t);
  }
  const std::vector<Touch>& touches(int crack) { return touches_[root(crack)]; }
  // Fewest linked cracks from one bordering flaw `from` to one bordering flaw `to`
  // (breadth-first over the links so far), ascending.
  std::vector<int> chain(int from, int to) const {
    std::vector<int> previous(parent_.size(), -2), queue;
    for (size_t c = 0; c < borders_.size(); ++c)
      if (borders(static_cast<int>(c), from)) {
        previous[c] = -1;
        queue.push_back(static_cast<int>(c));
      }
    for (size_t head = 0; head < queue.size(); ++head) {
      const int c = queue[head];
      if (borders(c, to)) {
        std::vector<int> out;
        for (int k = c; k >= 0; k = previous[k]) out.push_back(k);
        std::sort(out.begin(), out.end());
        return out;
      }
      for (int n : neighbours_[c])
        if (previous[n] == -2) {
          previous[n] = c;
          queue.push_back(n);
        }
    }
    return {};
  }

 private:
  bool borders(int crack, int flaw) const {
    return std::find(borders_[crack].begin(), borders_[crack].end(), flaw) != borders_[crack].end();
  }
  void add_touch(int root, Touch t) {
    for (Touch& old : touches_[root])
      if (old.flaw == t.flaw) {
        if (t.record->time_s < old.record->time_s) old = t;
        return;
      }
    touches_[root].push_back(t);
  }
  std::vector<int> parent_;
  std::vector<std::vector<Touch>> touches_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::vector<int>> borders_;
};

// Spatial hash of reference positions for the link search.
class Grid {
 public:
  explicit Grid(double cell) : cell_(cell) {}
  void insert(const Vec2& q, int index) { cells_[key(cell_of(q.x()), cell_of(q.y()))].push_back(index); }
  template <class F>
  void for_each_near(const Vec2& q, F&& f) const {
    const long cx = cell_of(q.x()), cy = cell_of(q.y());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it != cells_.end())
          for (int j : it->second) f(j);
      }
  }

 private:
  long cell_of(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  // Unsigned: shifting a negative cell index is undefined behaviour (UBSan).
  static std::uint64_t key(long cx, long cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffu);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

void describe_near_tip(Crack& c, const std::vector<const CrackRecord*>& members, const std::vector<FlawConfig>& flaws,
                       double zone) {
  c.kink_angle_deg = c.initial_angle_from_vertical_deg = c.initial_angle_from_flaw_deg = NAN;
  if (c.nearest_tip < 0 || c.tip_distance_m > zone) return;
  const FlawConfig& f = flaws[c.nearest_tip / 2];
  const Tip tip = tip_of(f, c.nearest_tip % 2);
  // The particles cracked while the crack is still inside the tip zone, in crack order
  // (at least min_kink_particles of them).
  std::vector<Vec2> early;
  for (const CrackRecord* r : members) {
    if ((reference(*r) - tip.point).norm() > zone && early.size() >= min_kink_particles) break;
    early.push_back(reference(*r));
  }
  c.kink_particles = static_cast<int>(early.size());
  c.face = face_of(f, reference(c.first));
  const Axis axis = principal_axis(early);
  if (!axis.direction.allFinite()) return;
  // Point it away from the tip, along the way the crack grew.
  const Vec2 d = axis.direction.dot(axis.mean - tip.point) >= 0.0 ? axis.direction : Vec2(-axis.direction);
  c.kink_angle_deg = signed_kink_deg(tip.outward, d);
  c.branch = branch_name(c.kink_angle_deg);
  c.initial_angle_from_vertical_deg = acute_angle_deg(d, Vec2(0.0, 1.0));
  c.initial_angle_from_flaw_deg = acute_angle_deg(d, flaw_direction(f));
}

}  // namespace

const char* branch_name(double kink_deg) {
  if (std::abs(kink_deg) <= coplanar_kink_deg) return "coplanar";
  if (std::abs(kink_deg) >= along_face_kink_deg) return "along_face";
  return kink_deg > 0.0 ? "wing" : "anti_wing";
}

double tip_zone_radius(double spacing_m) { return std::max(3e-3, 3.0 * spacing_m); }

CrackSet find_cracks(std::vector<CrackRecord> records, const std::vector<FlawConfig>& flaws, double spacing_m,
                     int dimension, const std::function<double(double)>& axial_stress_at_time) {
  std::sort(records.begin(), records.end(), [](const CrackRecord& a, const CrackRecord& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.id < b.id);
  });
  // Links and borders at each record's own spacing (a link between two: the coarser's); the
  // grid's cells and the tip zones at the background's.
  auto own_spacing = [&](const CrackRecord& r) { return r.spacing_m > 0.0 ? r.spacing_m : spacing_m; };
  double coarsest = spacing_m;
  for (const CrackRecord& r : records) coarsest = std::max(coarsest, own_spacing(r));
  Grid grid(link_over_spacing(dimension) * coarsest);
  std::vector<int> crack_of(records.size(), -1);
  std::vector<std::vector<const CrackRecord*>> members;
  std::map<std::pair<int, int>, CrackLink> links;
  const double zone = tip_zone_radius(spacing_m);
  Bridges bridges;
  std::map<std::pair<int, int>, Coalescence> coalescences;
  // Where a bridge meets a flaw: the tip whose zone holds the bordering particle, or a face.
  const auto meets = [&](const Bridges::Touch& t, int& tip, std::string& face) {
    tip = -1;
    for (int end = 0; end < 2; ++end)
      if ((reference(*t.record) - tip_of(flaws[t.flaw], end).point).norm() <= zone) tip = 2 * t.flaw + end;
    face = face_of(flaws[t.flaw], reference(*t.record));
  };
  for (size_t k = 0; k < records.size(); ++k) {
    const CrackRecord& r = records[k];
    const Vec2 q = reference(r);
    int own = -1;
    std::vector<int> touched;
    grid.for_each_near(q, [&](int j) {
      const double link = link_over_spacing(dimension) * std::max(own_spacing(records[j]), own_spacing(r));
      if ((reference_3d(records[j]) - reference_3d(r)).norm() > link) return;
      touched.push_back(crack_of[j]);
      // Earlier records have lower indices: the first same-kind one is the earliest.
      if (records[j].kind == r.kind && (own < 0 || j < own)) own = j;
    });
    int crack = own >= 0 ? crack_of[own] : static_cast<int>(members.size());
    if (own < 0) {
      members.emplace_back();
      bridges.add_crack();
    }
    crack_of[k] = crack;
    members[crack].push_back(&r);
    for (int other : touched)
      if (other != crack) {
        const auto key = std::minmax(other, crack);
        if (!links.count(key))
          links[key] = {key.first, key.second, r.time_s, axial_stress_at_time(r.time_s), r.x_ref_m, r.y_ref_m};
        bridges.join(other, crack);
      }
    for (size_t f = 0; f < flaws.size(); ++f)
      if (distance_to_slot(flaws[f], q) <= border_over_spacing * own_spacing(r))
        bridges.touch(crack, {static_cast<int>(f), &r});
    const auto& touches = bridges.touches(crack);
    for (size_t i = 0; i < touches.size(); ++i)
      for (size_t j = i + 1; j < touches.size(); ++j) {
        const auto [a, b] = std::minmax(touches[i], touches[j], [](const auto& x, const auto& y) { return x.flaw < y.flaw; });
        const auto key = std::make_pair(a.flaw, b.flaw);
        if (coalescences.count(key)) continue;
        Coalescence c;
        c.flaw_a = a.flaw, c.flaw_b = b.flaw;
        c.time_s = r.time_s;
        c.axial_stress_Pa = axial_stress_at_time(r.time_s);
        c.x_ref_m = r.x_ref_m, c.y_ref_m = r.y_ref_m;
        meets(a, c.tip_a, c.face_a);
        meets(b, c.tip_b, c.face_b);
        c.cracks = bridges.chain(a.flaw, b.flaw);
        coalescences[key] = c;
      }
    grid.insert(q, static_cast<int>(k));
  }

  CrackSet out;
  for (const auto& m : members) {
    Crack c;
    c.particles = static_cast<int>(m.size());
    c.first = *m.front();
    c.axial_stress_at_initiation_Pa = axial_stress_at_time(c.first.time_s);
    if (c.first.kind == CrackKind::tensile) {
      c.type = "tensile";
    } else {
      int tensile_later = 0;
      for (const CrackRecord* r : m) tensile_later += r->later_tensile_time_s > 0.0;
      c.type = 2 * tensile_later >= c.particles ? "mixed" : "shear";
    }
    c.tip_distance_m = INFINITY;
    for (size_t f = 0; f < flaws.size(); ++f)
      for (int t = 0; t < 2; ++t) {
        const double d = (reference(c.first) - tip_of(flaws[f], t).point).norm();
        if (d < c.tip_distance_m) {
          c.tip_distance_m = d;
          c.nearest_tip = static_cast<int>(2 * f + t);
        }
      }
    describe_near_tip(c, m, flaws, zone);
    std::vector<Vec2> all;
    std::vector<Vec3> all_3d;
    for (const CrackRecord* r : m) {
      all.push_back(reference(*r));
      all_3d.push_back(reference_3d(*r));
    }
    const Axis overall = principal_axis(all);
    c.overall_angle_from_vertical_deg = acute_angle_deg(overall.direction, Vec2(0.0, 1.0));
    c.length_m = overall.extent;
    const Vec3 normal = plane_normal(all_3d, overall, dimension);
    for (int d = 0; d < 3; ++d) c.plane_normal[d] = normal[d];
    out.cracks.push_back(c);
  }
  for (const auto& [key, l] : links) out.links.push_back(l);
  std::sort(out.links.begin(), out.links.end(), [](const CrackLink& a, const CrackLink& b) { return a.time_s < b.time_s; });
  for (auto& [key, c] : coalescences) {
    const std::string& first_type = out.cracks[c.cracks.front()].type;
    const bool one_type = std::all_of(c.cracks.begin(), c.cracks.end(),
                                      [&](int k) { return out.cracks[k].type == first_type; });
    c.mechanism = one_type && first_type != "mixed" ? first_type : "mixed";
    out.coalescences.push_back(c);
  }
  std::sort(out.coalescences.begin(), out.coalescences.end(),
            [](const Coalescence& a, const Coalescence& b) { return a.time_s < b.time_s; });
  return out;
}

template <int Dim>
std::vector<CrackRecord> crack_records(const Particles<Kokkos::HostSpace, Dim>& p, double h_over_dp) {
  std::vector<CrackRecord> out;
  for (int i = 0; i < p.n_owned; ++i) {
    if (p.kind(i) != kind_solid || !has_crack_record(p, i)) continue;
    const bool tensile = p.tensile_crack_step(i) >= 0, shear = p.shear_crack_step(i) >= 0;
    CrackRecord r;
    r.id = p.id(i);
    r.kind = shear ? CrackKind::shear : CrackKind::tensile;  // a tensile crack never gets a shear record
    r.time_s = shear ? p.shear_crack_time(i) : p.tensile_crack_time(i);
    r.step = shear ? p.shear_crack_step(i) : p.tensile_crack_step(i);
    r.later_tensile_time_s = shear && tensile ? p.tensile_crack_time(i) : 0.0;
    r.x_ref_m = p.x_initial(i, 0);
    r.y_ref_m = p.x_initial(i, 1);
    r.x_m = p.crack_position(i, 0);
    r.y_m = p.crack_position(i, 1);
    if constexpr (Dim == 3) {
      r.z_ref_m = p.x_initial(i, 2);
      r.z_m = p.crack_position(i, 2);
    }
    for (int c = 0; c < 3; ++c) r.principal_stress_Pa[c] = p.crack_principal_stress(i, c);
    r.spacing_m = p.h(i) / h_over_dp;
    out.push_back(r);
  }
  return out;
}

template std::vector<CrackRecord> crack_records<2>(const Particles<Kokkos::HostSpace, 2>&, double);
template std::vector<CrackRecord> crack_records<3>(const Particles<Kokkos::HostSpace, 3>&, double);

std::string crack_json(const Crack& c) {
  const auto& r = c.first;
  return json_object({{"type", json_string(c.type)},
                      {"particles", std::to_string(c.particles)},
                      {"time_s", json_number(r.time_s)},
                      {"step", std::to_string(r.step)},
                      {"axial_stress_Pa", json_number(c.axial_stress_at_initiation_Pa)},
                      {"x_m", json_number(r.x_ref_m)},
                      {"y_m", json_number(r.y_ref_m)},
                      {"z_m", json_number(r.z_ref_m)},
                      {"x_at_crack_m", json_number(r.x_m)},
                      {"y_at_crack_m", json_number(r.y_m)},
                      {"z_at_crack_m", json_number(r.z_m)},
                      {"principal_stress_Pa", "[" + json_number(r.principal_stress_Pa[0]) + ", " +
                                                  json_number(r.principal_stress_Pa[1]) + ", " +
                                                  json_number(r.principal_stress_Pa[2]) + "]"},
                      {"nearest_flaw_tip", c.nearest_tip < 0 ? "null" : std::to_string(c.nearest_tip)},
                      {"nearest_flaw_tip_distance_m", json_number(c.tip_distance_m)},
                      {"kink_angle_deg", json_number(c.kink_angle_deg)},
                      {"face", c.face.empty() ? "null" : json_string(c.face)},
                      {"branch", c.branch.empty() ? "null" : json_string(c.branch)},
                      {"kink_particles", std::to_string(c.kink_particles)},
                      {"angle_from_vertical_deg", json_number(c.initial_angle_from_vertical_deg)},
                      {"angle_from_flaw_deg", json_number(c.initial_angle_from_flaw_deg)},
                      {"angle_overall_from_vertical_deg", json_number(c.overall_angle_from_vertical_deg)},
                      {"length_m", json_number(c.length_m)},
                      {"plane_normal", "[" + json_number(c.plane_normal[0]) + ", " + json_number(c.plane_normal[1]) +
                                           ", " + json_number(c.plane_normal[2]) + "]"}});
}

std::string coalescence_json(const Coalescence& c) {
  const auto tip = [](int t) { return t < 0 ? std::string("null") : std::to_string(t); };
  std::string ids;
  for (int k : c.cracks) ids += (ids.empty() ? "" : ", ") + std::to_string(k);
  return json_object({{"flaws", "[" + std::to_string(c.flaw_a) + ", " + std::to_string(c.flaw_b) + "]"},
                      {"time_s", json_number(c.time_s)},
                      {"axial_stress_Pa", json_number(c.axial_stress_Pa)},
                      {"x_m", json_number(c.x_ref_m)},
                      {"y_m", json_number(c.y_ref_m)},
                      {"tips", "[" + tip(c.tip_a) + ", " + tip(c.tip_b) + "]"},
                      {"faces", "[" + json_string(c.face_a) + ", " + json_string(c.face_b) + "]"},
                      {"mechanism", json_string(c.mechanism)},
                      {"cracks", "[" + ids + "]"}});
}

std::string cracks_json(const CrackSet& cracks) {
  std::ostringstream out;
  out << "{\"cracks\": [";
  for (size_t k = 0; k < cracks.cracks.size(); ++k) out << (k ? ",\n  " : "\n  ") << crack_json(cracks.cracks[k]);
  out << "\n],\n\"links\": [";
  for (size_t k = 0; k < cracks.links.size(); ++k) {
    const auto& l = cracks.links[k];
    out << (k ? ",\n  " : "\n  ")
        << json_object({{"cracks", "[" + std::to_string(l.crack_a) + ", " + std::to_string(l.crack_b) + "]"},
                        {"time_s", json_number(l.time_s)},
                        {"axial_stress_Pa", json_number(l.axial_stress_Pa)},
                        {"x_m", json_number(l.x_ref_m)},
                        {"y_m", json_number(l.y_ref_m)}});
  }
  out << "\n],\n\"coalescences\": [";
  for (size_t k = 0; k < cracks.coalescences.size(); ++k)
    out << (k ? ",\n  " : "\n  ") << coalescence_json(cracks.coalescences[k]);
  out << "\n]}\n";
  return out.str();
}

}  // namespace sphfrac
