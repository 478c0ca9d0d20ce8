#pragma once
// Test fixtures: square and cubic lattices of particles on the host, copied to a backend.
#include "core/particles.hpp"

#include <map>
#include <random>

namespace sphfrac::testing {

// nx x ny particles at spacing dp, lower-left particle at (x0, y0), density rho0.
inline Particles<Kokkos::HostSpace, 2> square_lattice(int nx, int ny, double dp, double h_over_dp,
                                                      double rho0, double x0 = 0.0,
                                                      double y0 = 0.0) {
  Particles<Kokkos::HostSpace, 2> p(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      p.id(k) = k;
      p.kind(k) = kind_solid;
      p.x(k, 0) = x0 + i * dp;
      p.x(k, 1) = y0 + j * dp;
      p.rho(k) = rho0;
      p.mass(k) = rho0 * dp * dp;
      p.h(k) = h_over_dp * dp;
    }
  return p;
}

// nx x ny x nz particles at spacing dp, lowest corner at (x0, y0, z0), density rho0. Layer
// by layer along z: the id of particle (i, j, l) is l nx ny + (its square_lattice id).
inline Particles<Kokkos::HostSpace, 3> cubic_lattice(int nx, int ny, int nz, double dp, double h_over_dp, double rho0,
                                                     double x0 = 0.0, double y0 = 0.0, double z0 = 0.0) {
  Particles<Kokkos::HostSpace, 3> p(nx * ny * nz);
  for (int l = 0; l < nz; ++l)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int k = (l * ny + j) * nx + i;
        p.id(k) = k;
        p.kind(k) = kind_solid;
        p.x(k, 0) = x0 + i * dp;
        p.x(k, 1) = y0 + j * dp;
        p.x(k, 2) = z0 + l * dp;
        p.rho(k) = rho0;
        p.mass(k) = rho0 * dp * dp * dp;
        p.h(k) = h_over_dp * dp;
      }
  return p;
}

// Shifts every particle by a uniform random offset in [-amplitude, amplitude]^2.
inline void jitter(Particles<Kokkos::HostSpace, 2>& p, double amplitude, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (int k = 0; k < p.n_owned; ++k)
    for (int d = 0; d < 2; ++d) p.x(k, d) += u(rng);
}

// Row of each id among the owned rows (a solver reorders its particles).
template <int Dim>
std::map<int, int> rows_by_id(const Particles<Kokkos::HostSpace, Dim>& p) {
  std::map<int, int> row;
  for (int i = 0; i < p.n_owned; ++i) row[p.id(i)] = i;
  return row;
}

}  // namespace sphfrac::testing
