// Kernel normalisation (integral of W = 1) and gradient antisymmetry, on every backend.
#include "backends.hpp"
#include "sph/smoothing_kernels.hpp"

namespace sphfrac {
namespace {

template <class ExecSpace>
class SmoothingKernels : public ::testing::Test {};
TYPED_TEST_SUITE(SmoothingKernels, testing::Backends, testing::BackendName);

// Midpoint-rule integral of W over [-2h, 2h]^Dim on a fine grid, evaluated on the backend.
template <class ExecSpace, int Dim, class Kernel>
double integral_of_kernel(double h, int cells_per_axis) {
  const double span = 4.0 * h, step = span / cells_per_axis;
  int total = 1;
  for (int d = 0; d < Dim; ++d) total *= cells_per_axis;
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "test::kernel_integral", Kokkos::RangePolicy<ExecSpace>(0, total),
      KOKKOS_LAMBDA(int cell, double& s) {
        double r2 = 0.0;
        int rest = cell;
        for (int d = 0; d < Dim; ++d) {
          const double xd = -2.0 * h + (rest % cells_per_axis + 0.5) * step;
          rest /= cells_per_axis;
          r2 += xd * xd;
        }
        s += Kernel::value(sqrt_(r2), h);
      },
      sum);
  double volume = 1.0;
  for (int d = 0; d < Dim; ++d) volume *= step;
  return sum * volume;
}

TYPED_TEST(SmoothingKernels, IntegrateToOne) {
  using E = TypeParam;
  const double h = 1.3e-3;
  EXPECT_NEAR((integral_of_kernel<E, 1, CubicSpline<1>>(h, 200000)), 1.0, 1e-6);
  EXPECT_NEAR((integral_of_kernel<E, 2, CubicSpline<2>>(h, 4000)), 1.0, 1e-6);
  EXPECT_NEAR((integral_of_kernel<E, 3, CubicSpline<3>>(h, 400)), 1.0, 1e-4);
  EXPECT_NEAR((integral_of_kernel<E, 1, WendlandC2<1>>(h, 200000)), 1.0, 1e-6);
  EXPECT_NEAR((integral_of_kernel<E, 2, WendlandC2<2>>(h, 4000)), 1.0, 1e-6);
  EXPECT_NEAR((integral_of_kernel<E, 3, WendlandC2<3>>(h, 400)), 1.0, 1e-4);
}

// dW/dr against a central difference of W, and grad_a W_ab = -grad_b W_ba.
template <class Kernel>
void check_derivative_and_antisymmetry() {
  const double h = 0.7;
  for (double r = 0.01; r < 2.0 * h; r += 0.0137) {
    const double step = 1e-6;
    const double numeric = (Kernel::value(r + step, h) - Kernel::value(r - step, h)) / (2 * step);
    EXPECT_NEAR(Kernel::derivative(r, h), numeric, 1e-6 * Kernel::norm(h) / h) << "r = " << r;
    // Pair a at (0.3, 0.1), b at a - r e with e at 37 degrees.
    const double e[2] = {0.7986355100472928, 0.6018150231520483};
    const double xa[2] = {0.3, 0.1}, xb[2] = {xa[0] - r * e[0], xa[1] - r * e[1]};
    for (int d = 0; d < 2; ++d) {
      const double grad_a = (xa[d] - xb[d]) / r * Kernel::derivative(r, h);
      const double grad_b = (xb[d] - xa[d]) / r * Kernel::derivative(r, h);
      EXPECT_EQ(grad_a, -grad_b);
      EXPECT_LE(grad_a * e[d], 0.0);  // W decreases outward: grad_a points from a toward b
    }
  }
  for (double r = 0.013; r < 2.2 * h; r += 0.0371) {
    const KernelPair both = Kernel::pair(r, 1.0 / h);
    EXPECT_NEAR(both.w, Kernel::value(r, h), 1e-13 * Kernel::norm(h));
    EXPECT_NEAR(both.grad_factor, Kernel::derivative(r, h) / r, 1e-12 * Kernel::norm(h) / (h * h));
  }
  EXPECT_EQ(Kernel::value(2.0 * h, h), 0.0);
  EXPECT_EQ(Kernel::derivative(2.0 * h, h), 0.0);
}

TEST(SmoothingKernelsHost, DerivativeMatchesFiniteDifferenceAndIsAntisymmetric) {
  check_derivative_and_antisymmetry<CubicSpline<2>>();
  check_derivative_and_antisymmetry<WendlandC2<2>>();
  check_derivative_and_antisymmetry<CubicSpline<3>>();
  check_derivative_and_antisymmetry<WendlandC2<3>>();
}

}  // namespace
}  // namespace sphfrac
