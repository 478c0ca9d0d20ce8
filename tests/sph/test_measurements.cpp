// The history's reductions (stages/measurements.hpp) against sums, minima and maxima taken
// here in long double, and their bits under a permutation of the rows: the fixed-point sums
// must not depend on the order of the terms (thread count, backend, row order, rank count).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "backends.hpp"
#include "core/reorder.hpp"
#include "domain/serial_domain.hpp"
#include "lattice.hpp"
#include "stages/measurements.hpp"

namespace sphfrac {
namespace {

using HostParticles = Particles<Kokkos::HostSpace, 2>;
constexpr double dp = 1e-3, gauge_half = 0.006;

// A jittered block with displaced, moving, cracked and yielded solids, platen rows at top
// (moving down) and bottom (moving up) and a column of rigid particles at rest, with
// accelerations of both signs and many magnitudes, so that every sum has terms whose
// floating-point sum depends on the order.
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
    const bool side = p.x(k, 0) < 0.5 * dp;  // the first column: rigid particles at rest
    p.kind(k) = top || bottom || side ? kind_boundary : kind_solid;
    p.v_prescribed(k) = top ? -0.25 : (bottom ? 0.25 : 0.0);
    for (int d = 0; d < 2; ++d) {
      p.v(k, d) = 0.3 * u(rng) * std::pow(10.0, 3 * u(rng));
      p.a(k, d) = 1e6 * u(rng) * std::pow(10.0, 4 * u(rng));
    }
    p.x(k, 0) += 2e-5 * u(rng);
    p.x(k, 1) += 2e-5 * u(rng);
    p.tensile_crack_time(k) = u(rng) > 0.6 ? 1e-4 : -1.0;
    p.plastic_multiplier(k) = u(rng) > 0.2 ? 1e-3 : 0.0;
  }
  return p;
}

// Every quantity over every selection, in sums of one to three factors, with and without a
// box, and minima and maxima.
MeasurementList every_kind_of_measurement() {
  MeasurementList list;
  const Quantity quantities[] = {Quantity::one,          Quantity::force,          Quantity::position,
                                 Quantity::initial_position, Quantity::displacement, Quantity::kinetic_energy,
                                 Quantity::tensile_crack, Quantity::plastic};
  const Selection selections[] = {Selection::solids, Selection::rigid_moving_down, Selection::rigid_moving_up,
                                  Selection::rigid_at_rest};
  int k = 0;
  for (const Quantity q : quantities) {
    Measurement m;
    m.selection = selections[k % 4];
    m.factors[0] = {q, k % 2};
    list.add(m);
    ++k;
  }
  Measurement gauge;  // the compression test's gauge sum X_y u_y over |X_y| < gauge_half
  gauge.factors[0] = {Quantity::initial_position, 1};
  gauge.factors[1] = {Quantity::displacement, 1};
  gauge.factor_count = 2;
  gauge.box_low[1] = -gauge_half, gauge.box_high[1] = gauge_half;
  list.add(gauge);
  Measurement moment;  // a platen's sum F x^2
  moment.selection = Selection::rigid_moving_down;
  moment.factors[0] = {Quantity::force, 1};
  moment.factors[1] = moment.factors[2] = {Quantity::position, 0};
  moment.factor_count = 3;
  list.add(moment);
  Measurement lowest, highest;  // the extremes of the solids' x displacement, and of nothing
  lowest.reduction = Reduction::min, highest.reduction = Reduction::max;
  lowest.factors[0] = highest.factors[0] = {Quantity::displacement, 0};
  list.add(lowest);
  list.add(highest);
  Measurement none = highest;
  none.box_low[0] = 1.0;  // beyond the block
  list.add(none);
  return list;
}

// The same reductions in long double, and the sum of the terms' magnitudes (the error scale).
struct Reference {
  long double value[max_measurements] = {}, magnitude[max_measurements] = {};
  long terms[max_measurements] = {};
};
Reference reference_values(const HostParticles& p, const MeasurementList& list) {
  Reference r;
  for (int s = 0; s < list.count; ++s) {
    const Measurement& m = list.entries[s];
    if (m.reduction != Reduction::sum) r.value[s] = m.reduction == Reduction::min ? INFINITY : -INFINITY;
    for (int k = 0; k < p.n_owned; ++k) {
      // Selected by hand, not by selects(): the kind, the prescribed speed's sign, the box.
      const bool rigid = p.kind(k) == kind_boundary;
      const double v = p.v_prescribed(k);
      const bool chosen = m.selection == Selection::solids              ? !rigid
                          : m.selection == Selection::rigid_moving_down ? rigid && v < 0.0
                          : m.selection == Selection::rigid_moving_up   ? rigid && v > 0.0
                                                                        : rigid && v == 0.0;
      bool inside = true;
      for (int d = 0; d < 2; ++d) inside = inside && p.x_initial(k, d) > m.box_low[d] && p.x_initial(k, d) < m.box_high[d];
      if (!chosen || !inside) continue;
      long double term = 1.0L;
      for (int f = 0; f < m.factor_count; ++f) term *= quantity_of(p, k, m.factors[f]);
      ++r.terms[s];
      if (m.reduction == Reduction::sum) {
        r.value[s] += term;
        r.magnitude[s] += std::fabs(term);
      } else {
        r.value[s] = m.reduction == Reduction::min ? std::min(r.value[s], term) : std::max(r.value[s], term);
      }
    }
  }
  return r;
}

template <class ExecSpace>
MeasuredValues measured(const HostParticles& host, const std::vector<int>& order, const MeasurementList& list) {
  using memory_space = typename ExecSpace::memory_space;
  const auto device = create_device_copy<memory_space>(host);
  Kokkos::View<int*, memory_space> order_view("order", order.size());
  const auto order_host = Kokkos::create_mirror_view(order_view);
  for (size_t i = 0; i < order.size(); ++i) order_host(i) = order[i];
  Kokkos::deep_copy(order_view, order_host);
  const auto permuted = reordered<ExecSpace, 2>(device, order_view);
  return measure<ExecSpace, 2>(ExecSpace(), permuted, SerialDomain<ExecSpace, 2>(), list);
}

template <class ExecSpace>
class Measurements : public ::testing::Test {};
TYPED_TEST_SUITE(Measurements, testing::Backends, testing::BackendName);

TYPED_TEST(Measurements, MatchLongDoubleReductionsAndKeepTheirBitsUnderAnyRowOrder) {
  const HostParticles p = random_block();
  const MeasurementList list = every_kind_of_measurement();
  const Reference ref = reference_values(p, list);
  std::vector<int> identity(p.n_owned);
  std::iota(identity.begin(), identity.end(), 0);
  const MeasuredValues v = measured<TypeParam>(p, identity, list);
  for (int s = 0; s < list.count; ++s) {
    const Measurement& m = list.entries[s];
    if (m.reduction == Reduction::sum) {
      ASSERT_GT(ref.magnitude[s], 0.0L) << "sum " << s << " has no terms";
      EXPECT_NEAR(static_cast<double>((v.value[s] - ref.value[s]) / ref.magnitude[s]), 0.0, 1e-14) << "sum " << s;
    } else {
      EXPECT_EQ(v.value[s], static_cast<double>(ref.value[s])) << "extreme " << s;
    }
  }
  // The counts are exact, the extremes of an empty selection infinite.
  EXPECT_EQ(v.value[0], static_cast<double>(ref.terms[0]));
  EXPECT_GT(ref.terms[3], 0);  // rigid particles at rest (entry 3 sums their initial x)
  EXPECT_EQ(v.value[list.count - 1], -INFINITY);

  // The plain double sum of the terms in these orders differs in its last bits (checked
  // below, so the permutations do test something); the fixed-point sum must not.
  std::mt19937 rng(7);
  int orders_where_double_sums_differ = 0;
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<int> order = identity;
    std::shuffle(order.begin(), order.end(), rng);
    const MeasuredValues q = measured<TypeParam>(p, order, list);
    for (int s = 0; s < list.count; ++s) EXPECT_EQ(q.value[s], v.value[s]) << "measurement " << s << ", order " << trial;
    double forward = 0.0, shuffled = 0.0, term = 0.0;
    for (int k = 0; k < p.n_owned; ++k) {
      if (term_of(p, k, list.entries[1], term)) forward += term;
      if (term_of(p, order[k], list.entries[1], term)) shuffled += term;
    }
    if (forward != shuffled) ++orders_where_double_sums_differ;
  }
  EXPECT_GT(orders_where_double_sums_differ, 0);
}

// A NaN in any particle's term makes its sum, minimum and maximum NaN (a blown-up history
// must not look finite).
TYPED_TEST(Measurements, ANanTermMakesItsReductionNan) {
  HostParticles p = random_block();
  int solid = 0;
  while (p.kind(solid) != kind_solid) ++solid;
  p.x(solid, 0) = NAN;
  MeasurementList list;
  Measurement m;
  m.factors[0] = {Quantity::displacement, 0};
  for (const Reduction r : {Reduction::sum, Reduction::min, Reduction::max}) {
    m.reduction = r;
    list.add(m);
  }
  std::vector<int> identity(p.n_owned);
  std::iota(identity.begin(), identity.end(), 0);
  const MeasuredValues v = measured<TypeParam>(p, identity, list);
  for (int s = 0; s < 3; ++s) EXPECT_TRUE(std::isnan(v.value[s])) << "reduction " << s;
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
