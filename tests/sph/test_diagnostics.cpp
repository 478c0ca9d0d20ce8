// The history's reductions (stages/diagnostics.hpp) against sums taken here in long double,
// and their bits under a permutation of the rows: the fixed-point sums must not depend on
// the order of the terms (thread count, backend, row order, and later the rank count).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "backends.hpp"
#include "core/reorder.hpp"
#include "domain/serial_domain.hpp"
#include "lattice.hpp"
#include "stages/diagnostics.hpp"

namespace sphfrac {
namespace {

using HostParticles = Particles<Kokkos::HostSpace, 2>;
constexpr double dp = 1e-3, gauge_half = 0.006;

// A jittered block with displaced, moving, cracked and yielded solids and platen rows at
// top (moving down) and bottom (moving up) with accelerations of both signs and many
// magnitudes, so that every sum has terms whose floating-point sum depends on the order.
HostParticles random_block() {
  auto p = testing::square_lattice(30, 20, dp, 1.3, 1600.0);
  testing::jitter(p, 0.3 * dp, 11);
  for (int k = 0; k < p.n_owned; ++k) p.x_initial(k, 0) = p.x(k, 0), p.x_initial(k, 1) = p.x(k, 1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double y_min = p.x(0, 1), y_max = y_min;
  for (int k = 0; k < p.n_owned; ++k) y_min = std::min(y_min, p.x(k, 1)), y_max = std::max(y_max, p.x(k, 1));
  for (int k = 0; k < p.n_owned; ++k) {
    const bool top = p.x(k, 1) > y_max - 1.5 * dp, bottom = p.x(k, 1) < y_min + 1.5 * dp;
    p.kind(k) = top || bottom ? kind_boundary : kind_solid;
    p.v_prescribed(k) = top ? -0.25 : (bottom ? 0.25 : 0.0);
    for (int d = 0; d < 2; ++d) {
      p.v(k, d) = 0.3 * u(rng) * std::pow(10.0, 3 * u(rng));
      p.a(k, d) = 1e6 * u(rng) * std::pow(10.0, 4 * u(rng));
    }
    p.x(k, 1) += 2e-5 * u(rng);
    p.tensile_crack_time(k) = u(rng) > 0.6 ? 1e-4 : -1.0;
    p.plastic_multiplier(k) = u(rng) > 0.2 ? 1e-3 : 0.0;
  }
  return p;
}

// The same sums in long double, and the sum of the terms' magnitudes (the error scale).
struct Reference {
  long double sum[diagnostics_sums] = {}, magnitude[diagnostics_sums] = {};
  int solids = 0, cracked = 0, plastic = 0;
};
Reference reference_sums(const HostParticles& p) {
  Reference r;
  for (int k = 0; k < p.n_owned; ++k) {
    const DiagnosticsTerms t = diagnostics_terms(p, k, gauge_half);
    for (int s = 0; s < diagnostics_sums; ++s) {
      r.sum[s] += t.sum[s];
      r.magnitude[s] += std::fabs(t.sum[s]);
    }
    r.solids += t.solid, r.cracked += t.cracked, r.plastic += t.plastic;
  }
  return r;
}

template <class ExecSpace>
Diagnostics diagnostics_of(const HostParticles& host, const std::vector<int>& order) {
  using memory_space = typename ExecSpace::memory_space;
  const auto device = create_device_copy<memory_space>(host);
  Kokkos::View<int*, memory_space> order_view("order", order.size());
  const auto order_host = Kokkos::create_mirror_view(order_view);
  for (size_t i = 0; i < order.size(); ++i) order_host(i) = order[i];
  Kokkos::deep_copy(order_view, order_host);
  const auto permuted = reordered<ExecSpace, 2>(device, order_view);
  return compute_diagnostics<ExecSpace, 2>(ExecSpace(), permuted, SerialDomain<ExecSpace, 2>(), gauge_half);
}

template <class ExecSpace>
class DiagnosticsSums : public ::testing::Test {};
TYPED_TEST_SUITE(DiagnosticsSums, testing::Backends, testing::BackendName);

TYPED_TEST(DiagnosticsSums, MatchLongDoubleSumsAndKeepTheirBitsUnderAnyRowOrder) {
  const HostParticles p = random_block();
  const Reference ref = reference_sums(p);
  ASSERT_GT(ref.cracked, 0);
  ASSERT_GT(ref.plastic, 0);
  ASSERT_LT(ref.solids, p.n_owned);
  std::vector<int> identity(p.n_owned);
  std::iota(identity.begin(), identity.end(), 0);
  const Diagnostics d = diagnostics_of<TypeParam>(p, identity);
  for (int s = 0; s < diagnostics_sums; ++s) {
    ASSERT_GT(ref.magnitude[s], 0.0L) << "sum " << s << " has no terms";
    EXPECT_NEAR(static_cast<double>((d.*diagnostics_sum_fields[s] - ref.sum[s]) / ref.magnitude[s]), 0.0, 1e-14)
        << "sum " << s;
  }
  EXPECT_EQ(d.solids, ref.solids);
  EXPECT_EQ(d.cracked, ref.cracked);
  EXPECT_EQ(d.plastic, ref.plastic);

  // The plain double sum of the terms in these orders differs in its last bits (checked
  // below, so the permutations do test something); the fixed-point sum must not.
  std::mt19937 rng(7);
  int orders_where_double_sums_differ = 0;
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<int> order = identity;
    std::shuffle(order.begin(), order.end(), rng);
    const Diagnostics q = diagnostics_of<TypeParam>(p, order);
    for (int s = 0; s < diagnostics_sums; ++s)
      EXPECT_EQ(q.*diagnostics_sum_fields[s], d.*diagnostics_sum_fields[s]) << "sum " << s << ", order " << trial;
    EXPECT_EQ(q.solids, d.solids);
    double forward = 0.0, shuffled = 0.0;
    for (int k = 0; k < p.n_owned; ++k) {
      forward += diagnostics_terms(p, k, gauge_half).sum[0];
      shuffled += diagnostics_terms(p, order[k], gauge_half).sum[0];
    }
    if (forward != shuffled) ++orders_where_double_sums_differ;
  }
  EXPECT_GT(orders_where_double_sums_differ, 0);
}

// The contact half-width from the platens' reactions: an elliptical (Hertz) pressure of
// half-width a on each platen gives back a (to the discretisation's 0.5 %), a uniform one
// of half-width w gives 2 w / sqrt(3), and a platen pulled rather than pushed counts as no
// contact.
TYPED_TEST(DiagnosticsSums, ContactHalfWidthOfAHertzPressureIsItsHalfWidth) {
  const double a = 3e-3, w = 2e-3, step = 0.05e-3, p0 = 5e7;
  auto platen_rows = [&](auto pressure) {
    const int per_row = static_cast<int>(std::lround(2 * a / step));  // midpoints of 2a / step strips
    HostParticles p(2 * per_row);
    for (int k = 0; k < p.n_owned; ++k) {
      const bool top = k < per_row;
      const double x = -a + (k % per_row + 0.5) * step;
      p.id(k) = k;
      p.kind(k) = kind_boundary;
      p.x(k, 0) = p.x_initial(k, 0) = x;
      p.x(k, 1) = p.x_initial(k, 1) = top ? 0.02 : -0.02;
      p.v_prescribed(k) = top ? -0.1 : 0.1;
      p.mass(k) = 1.0;
      p.a(k, 1) = (top ? 1.0 : -1.0) * pressure(x) * step;  // the solid pushes each platen outwards
    }
    std::vector<int> identity(p.n_owned);
    std::iota(identity.begin(), identity.end(), 0);
    return diagnostics_of<TypeParam>(p, identity);
  };
  const Diagnostics hertz = platen_rows([&](double x) { return p0 * std::sqrt(std::max(0.0, 1.0 - x * x / (a * a))); });
  EXPECT_NEAR(hertz.contact_half_width(), a, 0.005 * a);
  const Diagnostics uniform = platen_rows([&](double x) { return std::abs(x) <= w ? p0 : 0.0; });
  EXPECT_NEAR(uniform.contact_half_width(), 2.0 * w / std::sqrt(3.0), 0.001 * w);
  const Diagnostics pulled = platen_rows([&](double x) { return -p0 * (1.0 + x / a); });
  EXPECT_EQ(pulled.contact_half_width(), 0.0);
}

TEST(FixedPointSum, NonFiniteTermsGiveANonFiniteSumAndZeroTermsZero) {
  EXPECT_EQ(fixed_point_scale(0.0, 10), 0.0);
  EXPECT_EQ(fixed_point_total(0, 0.0, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(fixed_point_total(0, fixed_point_scale(NAN, 10), NAN)));
  EXPECT_TRUE(std::isinf(fixed_point_total(0, fixed_point_scale(INFINITY, 10), INFINITY)));
  EXPECT_EQ(max_magnitude(1.0, NAN) != max_magnitude(1.0, NAN), true);
  EXPECT_EQ(max_magnitude(NAN, 1.0) != max_magnitude(NAN, 1.0), true);
  // n terms of the largest magnitude (either sign) fit: the scale leaves no overflow.
  const double big = 3.7e300, scale = fixed_point_scale(big, 1000);
  std::int64_t total = 0;
  for (int k = 0; k < 1000; ++k) total += to_fixed_point(-big, scale);
  EXPECT_DOUBLE_EQ(fixed_point_total(total, scale, big), -1000 * big);
}

}  // namespace
}  // namespace sphfrac
