// Gray artificial stress (R38-R41) against a host reference from Eigen's 2x2 eigensolver:
// R = sum over the in-plane principal stresses sigma_i > 0 of -epsilon sigma_i / rho^2 n_i n_i^T.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "backends.hpp"
#include "material_test_utils.hpp"
#include "sph/artificial_terms.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class ArtificialStress : public ::testing::Test {};
TYPED_TEST_SUITE(ArtificialStress, Backends, BackendName);

constexpr double kEpsilon = 0.3, kDensity = 1500.0;

Sym3 plane(double xx, double yy, double xy, double zz) {
  Sym3 t;
  t.xx = xx;
  t.yy = yy;
  t.xy = xy;
  t.zz = zz;
  return t;
}

std::vector<Sym3> stresses() {
  Xoshiro256 rng(11);
  std::vector<Sym3> out;
  for (int i = 0; i < 300; ++i)
    out.push_back(plane(uniform(rng, -2e7, 2e7), uniform(rng, -2e7, 2e7), uniform(rng, -2e7, 2e7),
                        uniform(rng, -2e7, 2e7)));
  // Axis-aligned both ways (theta = 0 and +-pi/2, on the cut of atan2, where the sign of
  // a zero shear picks the side), nearly diagonal, isotropic tension and compression, zero.
  out.push_back(plane(5e6, 1e6, 0.0, 0.0));
  out.push_back(plane(1e6, 5e6, 0.0, 0.0));
  out.push_back(plane(1e6, 5e6, -0.0, 0.0));
  out.push_back(plane(-3e6, 4e6, 1e-3, 0.0));
  out.push_back(plane(4e6, -3e6, -1e-3, 0.0));
  out.push_back(plane(2e6, 2e6 * (1 + 1e-13), 1e-7, 0.0));
  out.push_back(plane(3e6, 3e6, 0.0, 0.0));
  out.push_back(plane(-3e6, -3e6, 0.0, -1e6));
  out.push_back(Sym3{});
  return out;
}

Eigen::Matrix2d reference(const Sym3& s) {
  Eigen::Matrix2d m;
  m << s.xx, s.xy, s.xy, s.yy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m);
  Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 2; ++i) {
    const double sigma = eig.eigenvalues()(i);
    if (sigma > 0.0)
      r += (-kEpsilon * sigma / (kDensity * kDensity)) * eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose();
  }
  return r;
}

template <class Exec>
std::vector<Sym3> run_gray(const std::vector<Sym3>& in_host, double epsilon) {
  auto in = to_backend<Exec>(in_host);
  Kokkos::View<Sym3*, typename Exec::memory_space> out("out", in_host.size());
  Kokkos::parallel_for(
      "test_artificial_stress::gray", Kokkos::RangePolicy<Exec>(0, in_host.size()),
      KOKKOS_LAMBDA(const int i) { out(i) = gray_artificial_stress(in(i), kDensity, epsilon); });
  return to_host(out);
}

TYPED_TEST(ArtificialStress, GrayMatchesEigenReference) {
  const auto in = stresses();
  const auto out = run_gray<TypeParam>(in, kEpsilon);
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE("stress " + std::to_string(i));
    const Eigen::Matrix2d ref = reference(in[i]);
    const double scale = kEpsilon * std::max(std::abs(in[i].xx) + std::abs(in[i].yy) + std::abs(in[i].xy), 1.0) /
                         (kDensity * kDensity);
    EXPECT_NEAR(out[i].xx, ref(0, 0), 1e-14 * scale);
    EXPECT_NEAR(out[i].yy, ref(1, 1), 1e-14 * scale);
    EXPECT_NEAR(out[i].xy, ref(0, 1), 1e-14 * scale);
    EXPECT_EQ(out[i].zz, 0.0);  // only in-plane components (R40)
    EXPECT_EQ(out[i].xz, 0.0);
    EXPECT_EQ(out[i].yz, 0.0);
  }
}

TYPED_TEST(ArtificialStress, ZeroEpsilonGivesZero) {
  for (const Sym3& r : run_gray<TypeParam>(stresses(), 0.0))
    EXPECT_TRUE(r.xx == 0.0 && r.yy == 0.0 && r.xy == 0.0 && r.zz == 0.0);
}

}  // namespace
}  // namespace sphfrac::testing
