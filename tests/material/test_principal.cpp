// Principal values/directions of Sym3 against Eigen's self-adjoint solver on the host.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <utility>
#include <vector>

#include "backends.hpp"
#include "material/principal.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class Principal : public ::testing::Test {};
TYPED_TEST_SUITE(Principal, Backends, BackendName);

Eigen::Matrix3d to_eigen(const Sym3& t) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = t(i, j);
  return m;
}

Sym3 from_eigen(const Eigen::Matrix3d& m) {
  Sym3 t;
  t.xx = m(0, 0);
  t.yy = m(1, 1);
  t.zz = m(2, 2);
  t.xy = 0.5 * (m(0, 1) + m(1, 0));
  t.xz = 0.5 * (m(0, 2) + m(2, 0));
  t.yz = 0.5 * (m(1, 2) + m(2, 1));
  return t;
}

// R diag(values) R^T with R a random rotation (about z only when plane).
Sym3 rotated_diagonal(Xoshiro256& rng, double a, double b, double c, bool plane) {
  Eigen::Matrix3d rotation;
  if (plane) {
    rotation = Eigen::AngleAxisd(uniform(rng, 0, 2 * kPi), Eigen::Vector3d::UnitZ());
  } else {
    Eigen::Quaterniond q(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                         uniform(rng, -1, 1));
    rotation = q.normalized().toRotationMatrix();
  }
  const Eigen::Vector3d values(a, b, c);
  return from_eigen(rotation * values.asDiagonal() * rotation.transpose());
}

std::vector<Sym3> test_tensors() {
  Xoshiro256 rng(5);
  std::vector<Sym3> out;
  for (int i = 0; i < 400; ++i) {
    Sym3 t;
    t.xx = uniform(rng, -1e7, 1e7);
    t.yy = uniform(rng, -1e7, 1e7);
    t.zz = uniform(rng, -1e7, 1e7);
    t.xy = uniform(rng, -1e7, 1e7);
    if (i % 2) {
      t.xz = uniform(rng, -1e7, 1e7);
      t.yz = uniform(rng, -1e7, 1e7);
    }
    out.push_back(t);
  }
  // Repeated and zero eigenvalues, in and out of plane.
  for (const bool plane : {true, false}) {
    out.push_back(rotated_diagonal(rng, 5e6, 5e6, -2e6, plane));
    out.push_back(rotated_diagonal(rng, -3e6, 1e6, 1e6, plane));
    out.push_back(rotated_diagonal(rng, 4e6, 0.0, 0.0, plane));
    out.push_back(rotated_diagonal(rng, 1e6, 1e6 * (1 + 1e-12), -7e6, plane));
  }
  out.push_back(-7e6 * Sym3::identity());
  out.push_back(Sym3{});
  // Plane, axis-aligned both ways (the major direction at 0 and at +-pi/2, where
  // atan2(2 xy, xx - yy) sits on its cut and the sign of a zero shear picks the side),
  // and nearly diagonal.
  for (const double xy : {0.0, -0.0, 1e-3, -1e-3}) {
    Sym3 t;
    t.xx = 1e6;
    t.yy = 5e6;
    t.zz = -2e6;
    t.xy = xy;
    out.push_back(t);
    std::swap(t.xx, t.yy);
    out.push_back(t);
  }
  return out;
}

struct PrincipalResult {
  Principal3 decomposition;
  Vec<3> values;
  double max_value;
};

template <class Exec>
std::vector<PrincipalResult> run_principal(const std::vector<Sym3>& tensors) {
  auto in = to_backend<Exec>(tensors);
  Kokkos::View<PrincipalResult*, typename Exec::memory_space> out("out", tensors.size());
  Kokkos::parallel_for(
      "test_principal::kernel_1", Kokkos::RangePolicy<Exec>(0, tensors.size()), KOKKOS_LAMBDA(const int i) {
        out(i).decomposition = principal_decomposition(in(i));
        out(i).values = principal_values(in(i));
        out(i).max_value = max_principal(in(i));
      });
  return to_host(out);
}

TYPED_TEST(Principal, MatchesEigenAndReconstructs) {
  const auto tensors = test_tensors();
  const auto results = run_principal<TypeParam>(tensors);
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    SCOPED_TRACE("tensor " + std::to_string(i));
    const Eigen::Matrix3d m = to_eigen(tensors[i]);
    const double tol = 1e-13 * std::max(m.norm(), 1.0);
    const Eigen::Vector3d ref = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    const Principal3& p = results[i].decomposition;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p.values[k], ref(2 - k), tol);  // Eigen sorts ascending
      EXPECT_NEAR(results[i].values[k], ref(2 - k), tol);
    }
    EXPECT_EQ(results[i].max_value, results[i].values[0]);
    Eigen::Matrix3d vectors, rebuilt = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) {
      vectors.col(k) = Eigen::Vector3d(p.vectors[k][0], p.vectors[k][1], p.vectors[k][2]);
      rebuilt += p.values[k] * vectors.col(k) * vectors.col(k).transpose();
    }
    EXPECT_LT((vectors.transpose() * vectors - Eigen::Matrix3d::Identity()).norm(), 1e-13);
    EXPECT_LT((rebuilt - m).norm(), tol * 10);
    const double weights[3] = {p.values[0], p.values[1], p.values[2]};
    EXPECT_LT((to_eigen(spectral_sum(p, weights)) - m).norm(), tol * 10);
  }
}

}  // namespace
}  // namespace sphfrac::testing
