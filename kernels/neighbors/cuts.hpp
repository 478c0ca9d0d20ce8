#pragma once
// Cuts: line segments across which no particle pair may interact (open flaws whose
// aperture is smaller than the kernel support, physics.md 2.13). In 3-D a segment stands
// for the plane through it along z: a flaw through the whole thickness.
#include <vector>

#include "core/tensor.hpp"

namespace sphfrac {

struct Segment {
  double x0, y0, x1, y1;  // m
};

// Which positions a pair's line is tested against a cut with. Reference (initial)
// positions keep a particle on its side of the flaw however far it moves; current
// positions let a particle that crosses the flaw line interact with the far face.
enum class CutFrame { reference, current };

// Twice the signed area of the triangle (a, b, c): > 0 if counter-clockwise.
KOKKOS_INLINE_FUNCTION double orientation(double ax, double ay, double bx, double by, double cx,
                                          double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// True if the open segment a-b crosses the cut c (touching endpoints counts as crossing,
// so a pair whose line passes exactly through a flaw tip is also excluded).
KOKKOS_INLINE_FUNCTION bool segment_crosses(double ax, double ay, double bx, double by,
                                            const Segment& c) {
  const double d1 = orientation(c.x0, c.y0, c.x1, c.y1, ax, ay);
  const double d2 = orientation(c.x0, c.y0, c.x1, c.y1, bx, by);
  const double d3 = orientation(ax, ay, bx, by, c.x0, c.y0);
  const double d4 = orientation(ax, ay, bx, by, c.x1, c.y1);
  return d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && !(d1 == 0.0 && d2 == 0.0);
}

// Host list of cuts -> View in a backend's memory.
template <class MemorySpace>
Kokkos::View<Segment*, MemorySpace> segments_to_device(const std::vector<Segment>& cuts) {
  Kokkos::View<Segment*, MemorySpace> d("cuts", cuts.size());
  auto h = Kokkos::create_mirror_view(d);
  for (size_t k = 0; k < cuts.size(); ++k) h(k) = cuts[k];
  Kokkos::deep_copy(d, h);
  return d;
}

}  // namespace sphfrac
