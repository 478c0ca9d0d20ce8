// Both pair passes against brute-force O(N^2) sums written straight from the equations
// on an irregular cloud: pair pass 1 (R17, R20, with and without the B^-1 correction) and
// pair pass 2 (R42-R44), for uniform and per-pair smoothing lengths, both kernels and
// several artificial-stress exponents. The neighbour list holds skin pairs beyond the
// kernel support, a coincident pair and a particle without neighbours, which must all
// contribute nothing.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "backends.hpp"
#include "lattice.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/pair_pass_momentum.hpp"
#include "stages/pair_pass_rates.hpp"
#include "stages/pair_terms.hpp"

namespace sphfrac {
namespace {

constexpr double dp = 0.5e-3, rho0 = 1600.0, p_wave_modulus = 6.0e9;

// A jittered lattice with random velocities, densities, stresses and artificial
// stresses, two particles on the same spot (r = 0: no interaction) and one far away
// (no neighbours). varying_h: h differs from particle to particle.
struct Cloud {
  Particles<Kokkos::HostSpace, 2> p;
  std::vector<Sym3> damaged, artificial;  // sigma^D and Gray's R (in-plane), packed into pair_terms
};

Cloud random_cloud(bool varying_h) {
  auto lattice = testing::square_lattice(17, 13, dp, 1.3, rho0);
  testing::jitter(lattice, 0.35 * dp, 7);
  const int n = lattice.n_owned + 2;
  Particles<Kokkos::HostSpace, 2> p(n);
  std::vector<Sym3> damaged(n), artificial(n);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const int from = k < lattice.n_owned ? k : 40;  // particle n-2 duplicates particle 40
    p.id(k) = k;
    p.kind(k) = kind_solid;
    for (int d = 0; d < 2; ++d) {
      p.x(k, d) = lattice.x(from, d);
      p.v(k, d) = 0.3 * u(rng);
    }
    p.rho(k) = rho0 * (1.0 + 0.05 * u(rng));
    p.mass(k) = rho0 * dp * dp * (1.0 + 0.1 * u(rng));
    p.h(k) = 1.3 * dp * (varying_h ? 1.0 + 0.2 * u(rng) : 1.0);
    for (double* c : {&damaged[k].xx, &damaged[k].yy, &damaged[k].xy, &damaged[k].zz}) *c = 2.0e7 * u(rng);
    for (double* c : {&artificial[k].xx, &artificial[k].yy, &artificial[k].xy}) *c = 3.0e-3 * u(rng);  // Pa m^6/kg^2
    store_pair_terms<2>(p, k, damaged[k], artificial[k], p_wave_modulus);
  }
  p.x(n - 1, 0) = 1.0;  // isolated
  return {p, damaged, artificial};
}

struct Pair {
  bool interacts;
  double xab[2], r, w, dw_dr, h;
};

template <class Kernel>
Pair pair_of(const Particles<Kokkos::HostSpace, 2>& p, int a, int b) {
  Pair q{};
  q.h = 0.5 * (p.h(a) + p.h(b));
  for (int d = 0; d < 2; ++d) q.xab[d] = p.x(a, d) - p.x(b, d);
  q.r = std::hypot(q.xab[0], q.xab[1]);
  q.interacts = a != b && q.r > 0.0 && q.r < Kernel::support * q.h;
  if (q.interacts) {
    q.w = Kernel::value(q.r, q.h);
    q.dw_dr = Kernel::derivative(q.r, q.h);
  }
  return q;
}

double in_plane(const Sym3& s, int al, int be) { return al != be ? s.xy : (al == 0 ? s.xx : s.yy); }

template <class ExecSpace>
class PairPasses : public ::testing::Test {
 protected:
  using Mem = typename ExecSpace::memory_space;

  template <class Kernel>
  static void check(bool varying_h, const SphNumerics& base, Kernel kernel) {
    const Cloud cloud = random_cloud(varying_h);
    const auto& host = cloud.p;
    SphNumerics num = base;
    num.uniform_smoothing_length_m = varying_h ? 0.0 : host.h(0);
    auto p = create_device_copy<Mem>(host);
    NeighborBuilder<ExecSpace, 2> builder(p.n_owned, Kernel::support, 0.3 * dp, Kokkos::View<Segment*, Mem>());
    builder.build(p);
    ASSERT_GT(builder.list().max_count, 12);
    int beyond_support = 0;  // listed pairs (skin) that the kernel must ignore
    {
      auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().offsets);
      auto indices = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), builder.list().neighbors);
      for (int a = 0; a < host.n_owned; ++a)
        for (int k = offsets(a); k < offsets(a + 1); ++k) {
          const Pair q = pair_of<Kernel>(host, a, indices(k));
          beyond_support += q.r > 0.0 && !q.interacts;
        }
    }
    ASSERT_GT(beyond_support, 0);

    compute_rates(ExecSpace(), p, builder.list(), num, kernel);
    compute_accelerations(ExecSpace(), p, builder.list(), num, kernel);
    auto L = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.grad_v);
    auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.drho);
    auto acc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.a);

    double worst_L = 0.0, worst_drho = 0.0, worst_a = 0.0, scale_L = 0.0, scale_drho = 0.0, scale_a = 0.0;
    for (int a = 0; a < host.n_owned; ++a) {
      double G[2][2] = {}, B[2][2] = {}, expected_a[2] = {};
      for (int b = 0; b < host.n_owned; ++b) {
        const Pair q = pair_of<Kernel>(host, a, b);
        if (!q.interacts) continue;
        const double grad[2] = {q.xab[0] / q.r * q.dw_dr, q.xab[1] / q.r * q.dw_dr};
        const double volume_b = host.mass(b) / host.rho(b);
        for (int al = 0; al < 2; ++al)
          for (int be = 0; be < 2; ++be) {
            G[al][be] += volume_b * (host.v(b, al) - host.v(a, al)) * grad[be];  // (R17)
            B[al][be] -= volume_b * q.xab[al] * grad[be];
          }
        // (R43) Monaghan viscosity, approaching pairs only.
        const double v_dot_x = (host.v(a, 0) - host.v(b, 0)) * q.xab[0] + (host.v(a, 1) - host.v(b, 1)) * q.xab[1];
        double viscosity = 0.0;
        if (v_dot_x < 0.0) {
          const double mu = q.h * v_dot_x / (q.r * q.r + num.viscosity_eta2_factor * q.h * q.h);
          const double c_ab = 0.5 * (std::sqrt(p_wave_modulus / host.rho(a)) + std::sqrt(p_wave_modulus / host.rho(b)));
          const double rho_ab = 0.5 * (host.rho(a) + host.rho(b));
          viscosity = (-num.viscosity_alpha * c_ab * mu + num.viscosity_beta * mu * mu) / rho_ab;
        }
        // (R42) f^n with f = W(r) / W(dp_ab), the pair's spacing dp_ab = h_ab / 1.3 (dp when h
        // is uniform); (R44) the momentum sum.
        const double fn = std::pow(q.w / Kernel::value(q.h / 1.3, q.h), num.art_stress_exponent);
        for (int al = 0; al < 2; ++al)
          for (int be = 0; be < 2; ++be) {
            const double t = in_plane(cloud.damaged[a], al, be) / (host.rho(a) * host.rho(a)) +
                             in_plane(cloud.damaged[b], al, be) / (host.rho(b) * host.rho(b)) +
                             fn * (in_plane(cloud.artificial[a], al, be) + in_plane(cloud.artificial[b], al, be)) -
                             (al == be ? viscosity : 0.0);
            expected_a[al] += host.mass(b) * t * grad[be];
          }
      }
      double expected_L[2][2];
      const double det = B[0][0] * B[1][1] - B[0][1] * B[1][0];
      const bool corrected = num.gradient_correction && std::abs(det) >= 1e-3;
      const double Binv[2][2] = {{B[1][1] / det, -B[0][1] / det}, {-B[1][0] / det, B[0][0] / det}};
      for (int al = 0; al < 2; ++al)
        for (int be = 0; be < 2; ++be)
          expected_L[al][be] = corrected ? G[al][0] * Binv[0][be] + G[al][1] * Binv[1][be] : G[al][be];
      const double expected_drho = -host.rho(a) * (expected_L[0][0] + expected_L[1][1]);  // (R20)
      for (int al = 0; al < 2; ++al) {
        for (int be = 0; be < 2; ++be) {
          worst_L = std::max(worst_L, std::abs(L(a, al, be) - expected_L[al][be]));
          scale_L = std::max(scale_L, std::abs(expected_L[al][be]));
        }
        worst_a = std::max(worst_a, std::abs(acc(a, al) - expected_a[al]));
        scale_a = std::max(scale_a, std::abs(expected_a[al]));
      }
      worst_drho = std::max(worst_drho, std::abs(drho(a) - expected_drho));
      scale_drho = std::max(scale_drho, std::abs(expected_drho));
    }
    EXPECT_GT(scale_L, 0.0);
    EXPECT_GT(scale_a, 0.0);
    EXPECT_LE(worst_L, 1e-12 * scale_L);
    EXPECT_LE(worst_drho, 1e-12 * scale_drho);
    EXPECT_LE(worst_a, 1e-12 * scale_a);
    const int isolated = host.n_owned - 1;
    EXPECT_EQ(acc(isolated, 0), 0.0);
    EXPECT_EQ(drho(isolated), 0.0);
  }

  template <class Kernel>
  static void check_all(Kernel kernel) {
    for (bool varying_h : {false, true})
      for (bool correction : {false, true})
        for (int exponent : {1, 4, 8}) {
          SCOPED_TRACE(::testing::Message() << "varying h " << varying_h << ", B^-1 correction " << correction
                                            << ", artificial stress exponent " << exponent);
          SphNumerics num;
          num.gradient_correction = correction;
          num.art_stress_exponent = exponent;
          num.art_stress_epsilon = 0.3;  // on (off by default): the pass then adds the rows' R
          check(varying_h, num, kernel);
        }
  }
};
TYPED_TEST_SUITE(PairPasses, testing::Backends, testing::BackendName);

TYPED_TEST(PairPasses, CubicSplineSumsMatchBruteForce) { TestFixture::check_all(CubicSpline<2>{}); }

TYPED_TEST(PairPasses, WendlandSumsMatchBruteForce) { TestFixture::check_all(WendlandC2<2>{}); }

}  // namespace
}  // namespace sphfrac
