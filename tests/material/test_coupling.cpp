// Damaged stress (R37a spectral split, R37b Benz-Asphaug) against an Eigen reference.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "backends.hpp"
#include "material/coupling.hpp"
#include "material_test_utils.hpp"

namespace sphfrac::testing {
namespace {

template <class Exec>
class DamageCoupling : public ::testing::Test {};
TYPED_TEST_SUITE(DamageCoupling, Backends, BackendName);

struct CouplingCase {
  Sym3 stress;
  double damage;
};
struct CouplingResult {
  Sym3 spectral, benz_asphaug;
};

template <class Exec>
std::vector<CouplingResult> run_coupling(const std::vector<CouplingCase>& cases) {
  auto in = to_backend<Exec>(cases);
  Kokkos::View<CouplingResult*, typename Exec::memory_space> out("out", cases.size());
  Kokkos::parallel_for(
      "test_coupling::kernel_1", Kokkos::RangePolicy<Exec>(0, cases.size()), KOKKOS_LAMBDA(const int i) {
        out(i).spectral = spectral_split_damage(in(i).stress, in(i).damage);
        out(i).benz_asphaug = benz_asphaug_damage(in(i).stress, in(i).damage);
      });
  return to_host(out);
}

Sym3 from_matrix(const Eigen::Matrix3d& m) {
  Sym3 t;
  t.xx = m(0, 0);
  t.yy = m(1, 1);
  t.zz = m(2, 2);
  t.xy = m(0, 1);
  t.xz = m(0, 2);
  t.yz = m(1, 2);
  return t;
}

// Random tensor whose principal values all have the given sign (0: mixed).
Sym3 random_signed(Xoshiro256& rng, int sign, bool plane) {
  Eigen::Vector3d values;
  for (int k = 0; k < 3; ++k) values(k) = sign == 0 ? uniform(rng, -2e7, 2e7) : sign * uniform(rng, 1e6, 2e7);
  if (sign == 0) {  // force one tensile and one compressive principal value
    values(0) = uniform(rng, 1e6, 2e7);
    values(1) = -uniform(rng, 1e6, 2e7);
  }
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (plane) {
    r = Eigen::AngleAxisd(uniform(rng, 0, 2 * kPi), Eigen::Vector3d::UnitZ());
  } else {
    r = Eigen::Quaterniond(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                           uniform(rng, -1, 1)).normalized().toRotationMatrix();
  }
  const Eigen::Matrix3d m = r * values.asDiagonal() * r.transpose();
  Sym3 t = from_matrix(m);
  if (plane) t.xz = t.yz = 0.0;  // exactly zero, so the plane-strain path is taken
  return t;
}

// sigma - D sum <sigma_i> n_i n_i, from Eigen's decomposition.
Sym3 reference_spectral(const Sym3& t, double damage) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = t(i, j);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  Eigen::Vector3d values = solver.eigenvalues();
  for (int k = 0; k < 3; ++k) values(k) -= damage * std::max(values(k), 0.0);
  const Eigen::Matrix3d d = solver.eigenvectors() * values.asDiagonal() * solver.eigenvectors().transpose();
  return from_matrix(d);
}

double max_abs_diff(const Sym3& a, const Sym3& b) {
  const Sym3 d = a - b;
  return std::max({std::fabs(d.xx), std::fabs(d.yy), std::fabs(d.zz), std::fabs(d.xy),
                   std::fabs(d.xz), std::fabs(d.yz)});
}

TYPED_TEST(DamageCoupling, SpectralSplitAndBenzAsphaug) {
  Xoshiro256 rng(11);
  std::vector<CouplingCase> cases;
  std::vector<int> sign_of_case;
  for (int i = 0; i < 600; ++i) {
    const int sign = i % 3 - 1;  // -1 compressive, 0 mixed, +1 tensile
    const double damage = (i / 3) % 2 ? 1.0 : uniform(rng, 0.0, 1.0);
    cases.push_back({random_signed(rng, sign, i % 2 == 0), damage});
    sign_of_case.push_back(sign);
  }
  const auto results = run_coupling<TypeParam>(cases);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Sym3& s = cases[i].stress;
    const double d = cases[i].damage;
    const double tol = 1e-12 * 2e7;
    if (sign_of_case[i] < 0) {
      EXPECT_TRUE(bitwise_equal(results[i].spectral, s));  // compression survives untouched
    } else if (sign_of_case[i] > 0) {
      EXPECT_TRUE(bitwise_equal(results[i].spectral, (1.0 - d) * s));
      if (d == 1.0) {
        EXPECT_TRUE(bitwise_equal(results[i].spectral, Sym3{}));
      }
    } else {
      EXPECT_LT(max_abs_diff(results[i].spectral, reference_spectral(s, d)), tol);
    }
    // Benz-Asphaug: deviator scaled by (1 - D); pressure kept in compression only.
    const Sym3& ba = results[i].benz_asphaug;
    EXPECT_LT(max_abs_diff(ba.deviator(), (1.0 - d) * s.deviator()), tol);
    const double mean = s.trace() / 3.0;
    EXPECT_NEAR(ba.trace() / 3.0, mean <= 0.0 ? mean : (1.0 - d) * mean, tol);
  }
}

}  // namespace
}  // namespace sphfrac::testing
