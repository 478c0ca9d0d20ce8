#include "crack_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

#include "outputs.hpp"

namespace sphfrac {
namespace {

struct Point {
  double x, y;
};

// Principal axis (unit vector) and extent along it of a point set; NaN axis for fewer
// than 3 points.
struct Axis {
  Eigen::Vector2d direction{NAN, NAN};
  double extent = 0.0;
};

Axis principal_axis(const std::vector<Point>& pts) {
  Axis out;
  if (pts.size() < 3) return out;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : pts) mean += Eigen::Vector2d(q.x, q.y);
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : pts) {
    const Eigen::Vector2d d = Eigen::Vector2d(q.x, q.y) - mean;
    cov += d * d.transpose();
  }
  out.direction = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& q : pts) {
    const double s = out.direction.dot(Eigen::Vector2d(q.x, q.y) - mean);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  out.extent = hi - lo;
  return out;
}

// Acute angle (degrees, 0..90) between a line along `direction` and one at angle_deg
// from the horizontal.
double acute_angle_deg(const Eigen::Vector2d& direction, double angle_deg) {
  if (!direction.allFinite()) return NAN;
  const Eigen::Vector2d other(std::cos(angle_deg * M_PI / 180.0), std::sin(angle_deg * M_PI / 180.0));
  return std::acos(std::min(1.0, std::abs(direction.dot(other)))) * 180.0 / M_PI;
}

// Connected components of the marked particles, linked within `link` (grid hashing).
std::vector<std::vector<int>> clusters(const Particles<Kokkos::HostSpace, 2>& p,
                                       const std::vector<int>& members, double link) {
  auto key = [&](int i) {
    const long cx = static_cast<long>(std::floor(p.x(i, 0) / link));
    const long cy = static_cast<long>(std::floor(p.x(i, 1) / link));
    return std::make_pair(cx, cy);
  };
  // Unsigned: shifting a negative cell index is undefined behaviour (UBSan).
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  auto hash = [](long cx, long cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffu);
  };
  for (int i : members) {
    const auto k = key(i);
    grid[hash(k.first, k.second)].push_back(i);
  }
  std::unordered_map<int, int> label;
  std::vector<std::vector<int>> out;
  for (int seed : members) {
    if (label.count(seed)) continue;
    std::vector<int> stack{seed}, cluster;
    label[seed] = static_cast<int>(out.size());
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      cluster.push_back(i);
      const auto k = key(i);
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          const auto it = grid.find(hash(k.first + dx, k.second + dy));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (label.count(j)) continue;
            if (std::hypot(p.x(i, 0) - p.x(j, 0), p.x(i, 1) - p.x(j, 1)) <= link) {
              label[j] = label[seed];
              stack.push_back(j);
            }
          }
        }
    }
    out.push_back(cluster);
  }
  return out;
}

Crack describe(const Particles<Kokkos::HostSpace, 2>& p, const Specimen& specimen,
               const std::vector<int>& cluster, const std::vector<double>& time, double dp,
               const std::function<double(double)>& stress_at) {
  Crack c;
  c.particles = static_cast<int>(cluster.size());
  int first = cluster.front();
  for (int i : cluster)
    if (time[i] < time[first] || (time[i] == time[first] && p.id(i) < p.id(first))) first = i;
  c.initiation_time_s = time[first];
  c.axial_stress_at_initiation_Pa = stress_at(time[first]);
  c.x_m = p.x(first, 0);
  c.y_m = p.x(first, 1);
  c.tip_distance_m = INFINITY;
  for (size_t t = 0; t < specimen.tips.size(); ++t) {
    const double d = std::hypot(c.x_m - specimen.tips[t].x_m, c.y_m - specimen.tips[t].y_m);
    if (d < c.tip_distance_m) {
      c.tip_distance_m = d;
      c.nearest_tip = static_cast<int>(t);
    }
  }
  // Near initiation: particles 1-3 mm away (at least 1-3 particle spacings on coarse runs).
  const double inner = std::max(1e-3, dp), outer = std::max(3e-3, 3.0 * dp);
  std::vector<Point> all, near;
  for (int i : cluster) {
    const Point q{p.x(i, 0), p.x(i, 1)};
    all.push_back(q);
    const double r = std::hypot(q.x - c.x_m, q.y - c.y_m);
    if (r >= inner && r <= outer) near.push_back(q);
  }
  const Axis near_axis = principal_axis(near), overall = principal_axis(all);
  c.angle_near_initiation_from_vertical_deg = acute_angle_deg(near_axis.direction, 90.0);
  c.angle_overall_from_vertical_deg = acute_angle_deg(overall.direction, 90.0);
  c.angle_near_initiation_from_flaw_deg =
      c.nearest_tip < 0 ? NAN : acute_angle_deg(near_axis.direction, specimen.tips[c.nearest_tip].flaw_angle_deg);
  c.length_m = overall.extent;
  return c;
}

}  // namespace

CrackSet find_cracks(const Particles<Kokkos::HostSpace, 2>& p, const Specimen& specimen, double dp,
                     const std::function<double(double)>& axial_stress_at_time) {
  std::vector<int> tensile, shear_only;
  std::vector<double> tensile_time(p.count), shear_time(p.count);
  for (int i = 0; i < p.count; ++i) {
    tensile_time[i] = p.tensile_crack_time(i);
    shear_time[i] = p.shear_crack_time(i);
    if (p.kind(i) != kind_solid) continue;
    if (tensile_time[i] > 0.0) tensile.push_back(i);
    else if (shear_time[i] > 0.0) shear_only.push_back(i);
  }
  const double link = 1.5 * dp;
  CrackSet out;
  for (const auto& cluster : clusters(p, tensile, link)) {
    Crack c = describe(p, specimen, cluster, tensile_time, dp, axial_stress_at_time);
    int also_shear = 0;
    for (int i : cluster) also_shear += shear_time[i] > 0.0;
    c.type = 2 * also_shear >= c.particles ? "mixed" : "tensile";
    out.tensile.push_back(c);
  }
  for (const auto& cluster : clusters(p, shear_only, link)) {
    Crack c = describe(p, specimen, cluster, shear_time, dp, axial_stress_at_time);
    c.type = "shear";
    out.shear.push_back(c);
  }
  auto by_time = [](const Crack& a, const Crack& b) { return a.initiation_time_s < b.initiation_time_s; };
  std::stable_sort(out.tensile.begin(), out.tensile.end(), by_time);
  std::stable_sort(out.shear.begin(), out.shear.end(), by_time);
  return out;
}

std::string cracks_json(const CrackSet& cracks) {
  std::ostringstream out;
  out << "[\n";
  bool first = true;
  for (const auto* list : {&cracks.tensile, &cracks.shear})
    for (const auto& c : *list) {
      out << (first ? "  " : ",\n  ")
          << json_object({{"type", json_string(c.type)},
                          {"particles", std::to_string(c.particles)},
                          {"initiation_time_s", json_number(c.initiation_time_s)},
                          {"axial_stress_at_initiation_Pa", json_number(c.axial_stress_at_initiation_Pa)},
                          {"x_m", json_number(c.x_m)},
                          {"y_m", json_number(c.y_m)},
                          {"nearest_flaw_tip", c.nearest_tip < 0 ? "null" : std::to_string(c.nearest_tip)},
                          {"nearest_flaw_tip_distance_m", json_number(c.tip_distance_m)},
                          {"angle_near_initiation_from_vertical_deg",
                           json_number(c.angle_near_initiation_from_vertical_deg)},
                          {"angle_near_initiation_from_flaw_deg", json_number(c.angle_near_initiation_from_flaw_deg)},
                          {"angle_overall_from_vertical_deg", json_number(c.angle_overall_from_vertical_deg)},
                          {"length_m", json_number(c.length_m)}});
      first = false;
    }
  out << "\n]\n";
  return out.str();
}

}  // namespace sphfrac
