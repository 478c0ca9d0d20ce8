#pragma once
// Prescribed motions that drive the rate and particle passes without the momentum equation:
// the affine velocity field v = L x and the linear map x <- M x of the positions. Free
// functions, because nvcc allows no KOKKOS_LAMBDA in a test body (a private member function).
#include "core/particles.hpp"

namespace sphfrac::testing {

// A Dim x Dim matrix, row-major, copied into kernels by value.
template <int Dim>
struct Matrix {
  double m[Dim][Dim];
};

template <class ExecSpace, int Dim>
void set_affine_velocity(const Particles<typename ExecSpace::memory_space, Dim>& p, const Matrix<Dim>& L) {
  Kokkos::parallel_for(
      "test::affine_velocity", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned), KOKKOS_LAMBDA(int i) {
        for (int a = 0; a < Dim; ++a) {
          double v = 0.0;
          for (int b = 0; b < Dim; ++b) v += L.m[a][b] * p.x(i, b);
          p.v(i, a) = v;
        }
      });
}

template <class ExecSpace, int Dim>
void map_positions(const Particles<typename ExecSpace::memory_space, Dim>& p, const Matrix<Dim>& M) {
  Kokkos::parallel_for(
      "test::map_positions", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned), KOKKOS_LAMBDA(int i) {
        double x[Dim];
        for (int a = 0; a < Dim; ++a) x[a] = p.x(i, a);
        for (int a = 0; a < Dim; ++a) {
          double mapped = 0.0;
          for (int b = 0; b < Dim; ++b) mapped += M.m[a][b] * x[b];
          p.x(i, a) = mapped;
        }
      });
}

}  // namespace sphfrac::testing
