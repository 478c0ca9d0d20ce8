// The SPH velocity gradient (R17, with the B^-1 normalisation) of a linear field is
// exact; so is the density rate (R20) of a uniform expansion.
#include "backends.hpp"
#include "lattice.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/pair_pass_rates.hpp"

namespace sphfrac {
namespace {

template <class ExecSpace>
class VelocityGradient : public ::testing::Test {};
TYPED_TEST_SUITE(VelocityGradient, testing::Backends, testing::BackendName);

TYPED_TEST(VelocityGradient, LinearFieldIsExactForCorrectedGradient) {
  using Mem = typename TypeParam::memory_space;
  const double A[2][2] = {{0.3, -1.7}, {2.1, 0.45}};  // 1/s
  const double dp = 0.5e-3;
  auto host = testing::square_lattice(30, 30, dp, 1.3, 1600.0);
  testing::jitter(host, 0.2 * dp, 19);  // irregular spacing: no lattice symmetry to help
  for (int k = 0; k < host.n_owned; ++k)
    for (int al = 0; al < 2; ++al)
      host.v(k, al) = A[al][0] * host.x(k, 0) + A[al][1] * host.x(k, 1) + 0.01 * (al + 1);
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<TypeParam, 2> builder(p.n_owned, 2.0, 0.1 * dp, Kokkos::View<Segment*, Mem>());
  builder.build(p);
  SphNumerics num;
  num.gradient_correction = true;
  for (KernelKind kind : {KernelKind::cubic_spline, KernelKind::wendland_c2}) {
    num.kernel = kind;
    with_kernel<2>(kind, [&](auto kernel) { compute_rates(TypeParam(), p, builder.list(), num, kernel); });
    auto L = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.grad_v);
    double worst = 0.0;
    for (int k = 0; k < p.n_owned; ++k)
      for (int al = 0; al < 2; ++al)
        for (int be = 0; be < 2; ++be) worst = std::max(worst, std::abs(L(k, al, be) - A[al][be]));
    EXPECT_LT(worst, 1e-10 * 2.1);  // relative to the largest entry of A
  }
  // Without the correction the plain sum is only approximate on an irregular set.
  num.gradient_correction = false;
  num.kernel = KernelKind::cubic_spline;
  compute_rates(TypeParam(), p, builder.list(), num, CubicSpline<2>{});
  auto L = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.grad_v);
  const int centre = 15 * 30 + 15;
  EXPECT_GT(std::abs(L(centre, 0, 1) - A[0][1]), 1e-6);
}

TYPED_TEST(VelocityGradient, DensityRateOfUniformExpansionInTheInterior) {
  using Mem = typename TypeParam::memory_space;
  const double rate = 3.0, dp = 0.5e-3, rho0 = 1600.0;  // v = rate * x: div v = 2 rate
  auto host = testing::square_lattice(31, 31, dp, 1.3, rho0);
  for (int k = 0; k < host.n_owned; ++k)
    for (int d = 0; d < 2; ++d) host.v(k, d) = rate * host.x(k, d);
  auto p = create_device_copy<Mem>(host);
  NeighborBuilder<TypeParam, 2> builder(p.n_owned, 2.0, 0.0, Kokkos::View<Segment*, Mem>());
  builder.build(p);
  const int centre = 15 * 31 + 15;
  SphNumerics num;
  num.gradient_correction = true;
  compute_rates(TypeParam(), p, builder.list(), num, CubicSpline<2>{});
  auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.drho);
  EXPECT_NEAR(drho(centre), -rho0 * 2.0 * rate, 1e-10 * rho0 * 2.0 * rate);
  EXPECT_NEAR(drho(0), -rho0 * 2.0 * rate, 1e-10 * rho0 * 2.0 * rate);  // a corner
  // The plain sum (R20) carries the lattice-sum error of the cubic spline at h = 1.3 dp,
  // about 1% in the interior.
  num.gradient_correction = false;
  compute_rates(TypeParam(), p, builder.list(), num, CubicSpline<2>{});
  Kokkos::deep_copy(drho, p.drho);
  EXPECT_NEAR(drho(centre), -rho0 * 2.0 * rate, 0.02 * rho0 * 2.0 * rate);
}

}  // namespace
}  // namespace sphfrac
