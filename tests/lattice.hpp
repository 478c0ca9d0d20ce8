#pragma once
// Test fixtures: square and cubic lattices of particles on the host, copied to a backend.
#include "core/particles.hpp"

#include <cmath>
#include <map>
#include <random>
#include <vector>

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

// A cubic (Dim = 3) or square lattice of side cells of spacing dp, lowest centre at the
// origin, whose cells with centres within zone of the middle (each axis) are each replaced
// by ratio^Dim particles at dp / ratio: an abrupt jump of the spacing by `ratio` (ids in
// build order, h = 1.3 of each particle's own spacing, mass from its own cell).
template <int Dim>
Particles<Kokkos::HostSpace, Dim> nested_lattice(int side, double dp, int ratio, double zone, double rho0 = 1600.0) {
  struct Site {
    double x[3];
    double spacing;
  };
  std::vector<Site> sites;
  const double middle = 0.5 * (side - 1) * dp;
  const int cells = Dim == 3 ? side * side * side : side * side;
  for (int c = 0; c < cells; ++c) {
    const int index[3] = {c % side, (c / side) % side, Dim == 3 ? c / (side * side) : 0};
    double centre[3] = {0.0, 0.0, 0.0};
    bool inside = true;
    for (int d = 0; d < Dim; ++d) {
      centre[d] = index[d] * dp;
      inside = inside && std::abs(centre[d] - middle) <= zone;
    }
    if (!inside) {
      sites.push_back({{centre[0], centre[1], centre[2]}, dp});
      continue;
    }
    const double fine = dp / ratio;
    const int children = Dim == 3 ? ratio * ratio * ratio : ratio * ratio;
    for (int k = 0; k < children; ++k) {
      const int sub[3] = {k % ratio, (k / ratio) % ratio, Dim == 3 ? k / (ratio * ratio) : 0};
      Site s{{centre[0], centre[1], centre[2]}, fine};
      for (int d = 0; d < Dim; ++d) s.x[d] = centre[d] - 0.5 * dp + (sub[d] + 0.5) * fine;
      sites.push_back(s);
    }
  }
  Particles<Kokkos::HostSpace, Dim> p(static_cast<int>(sites.size()));
  for (int k = 0; k < p.n_owned; ++k) {
    p.id(k) = k;
    p.kind(k) = kind_solid;
    for (int d = 0; d < Dim; ++d) p.x(k, d) = p.x_initial(k, d) = sites[k].x[d];
    p.rho(k) = rho0;
    p.mass(k) = rho0 * std::pow(sites[k].spacing, Dim);
    p.h(k) = 1.3 * sites[k].spacing;
  }
  return p;
}

// Row of each id among the owned rows (a solver reorders its particles).
template <int Dim>
std::map<int, int> rows_by_id(const Particles<Kokkos::HostSpace, Dim>& p) {
  std::map<int, int> row;
  for (int i = 0; i < p.n_owned; ++i) row[p.id(i)] = i;
  return row;
}

}  // namespace sphfrac::testing
