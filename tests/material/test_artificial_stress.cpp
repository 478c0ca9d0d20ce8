// Gray artificial stress (R38-R41) against host references from Eigen's eigensolvers:
// R = sum over the principal stresses sigma_i > 0 of -epsilon sigma_i / rho^2 n_i n_i^T,
// in-plane (2x2) for plane strain and over the full 3x3 tensor in 3-D.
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

// Gray's stress of every tensor on the backend, in Dim dimensions (2: plane strain).
template <class Exec, int Dim = 2>
std::vector<Sym3> run_gray(const std::vector<Sym3>& in_host, double epsilon) {
  auto in = to_backend<Exec>(in_host);
  Kokkos::View<Sym3*, typename Exec::memory_space> out("out", in_host.size());
  Kokkos::parallel_for(
      "test_artificial_stress::gray", Kokkos::RangePolicy<Exec>(0, in_host.size()),
      KOKKOS_LAMBDA(const int i) { out(i) = gray_artificial_stress<Dim>(in(i), kDensity, epsilon); });
  return to_host(out);
}

// Full 3-D tensors (shear in every plane), and plane tensors whose zz is tensile: the
// 3-D rule must act on zz too, where the plane-strain one ignores it.
TYPED_TEST(ArtificialStress, Gray3dMatchesEigenReference) {
  Xoshiro256 rng(23);
  std::vector<Sym3> in;
  for (int i = 0; i < 300; ++i) {
    Sym3 t = plane(uniform(rng, -2e7, 2e7), uniform(rng, -2e7, 2e7), uniform(rng, -2e7, 2e7), uniform(rng, -2e7, 2e7));
    if (i % 3 != 0) {
      t.xz = uniform(rng, -2e7, 2e7);
      t.yz = uniform(rng, -2e7, 2e7);
    }
    in.push_back(t);
  }
  in.push_back(plane(-3e6, -2e6, 0.0, 4e6));  // only zz in tension
  const auto out = run_gray<TypeParam, 3>(in, kEpsilon);
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE("stress " + std::to_string(i));
    const Sym3& s = in[i];
    Eigen::Matrix3d m;
    m << s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
    Eigen::Matrix3d ref = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double sigma = eig.eigenvalues()(k);
      if (sigma > 0.0)
        ref += (-kEpsilon * sigma / (kDensity * kDensity)) * eig.eigenvectors().col(k) *
               eig.eigenvectors().col(k).transpose();
    }
    const double scale = kEpsilon * std::max(m.cwiseAbs().sum(), 1.0) / (kDensity * kDensity);
    const double got[6] = {out[i].xx, out[i].yy, out[i].zz, out[i].xy, out[i].xz, out[i].yz};
    const double want[6] = {ref(0, 0), ref(1, 1), ref(2, 2), ref(0, 1), ref(0, 2), ref(1, 2)};
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(got[c], want[c], 1e-12 * scale) << "component " << c;
  }
  EXPECT_LT(out.back().zz, 0.0) << "a tensile zz must give an artificial stress in 3-D";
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
