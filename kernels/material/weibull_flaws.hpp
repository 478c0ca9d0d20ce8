#pragma once
// Benz-Asphaug explicit flaw assignment (physics.md 2.6, R31-R32); host code run once at
// set-up. The result depends only on the 64-bit seed and the particle volumes indexed by
// particle id: the random numbers come from a hand-written xoshiro256** (seeded through
// splitmix64) and integer-to-double conversion, never from std:: distributions whose
// output differs between standard libraries.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace sphfrac {

// splitmix64 (Steele, Lea & Flood 2014): expands one 64-bit seed into generator state.
inline std::uint64_t splitmix64_next(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman & Vigna 2018).
class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed) {
    for (auto& word : state_) word = splitmix64_next(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

// Per-particle compact flaw record (R32): smallest and largest activation strain, count.
struct FlawTriple {
  double flaw_eps_min = 0.0;
  double flaw_eps_max = 0.0;
  int flaw_count = 0;
};

struct FlawAssignment {
  std::vector<FlawTriple> per_particle;  // indexed by particle id
  std::int64_t total_flaws = 0;          // N_f, about N ln N
  double total_volume = 0.0;             // V_tot in eps_j (sum in particle-id order)
};

// Weibull k such that the weakest flaw of V_ref fails at sigma_t: k V_ref (sigma_t/E)^m = 1
// (physics.md 3.3). k is per unit volume of whatever measure V_ref uses (m^3, or m^2 in 2-D).
inline double weibull_k_from_strength(double tensile_strength_Pa, double young_Pa,
                                      double weibull_m, double reference_volume) {
  return 1.0 / (reference_volume * std::pow(tensile_strength_Pa / young_Pa, weibull_m));
}

// (R32) activation strain of flaw j = 1, 2, ...: eps_j = (j / (k V_tot))^{1/m}, which makes
// the count of thresholds <= eps equal k V_tot eps^m (R31).
inline double flaw_activation_strain(std::int64_t j, double weibull_k, double total_volume,
                                     double weibull_m) {
  return std::pow(static_cast<double>(j) / (weibull_k * total_volume), 1.0 / weibull_m);
}

// (R32) Flaws j = 1, 2, ... go to particles drawn with probability V_a / V_tot (cumulative
// sum + binary search) until every particle owns one. If owner_of_flaw is given it receives
// the owning particle id of flaw j at index j - 1 (for diagnostics and tests).
inline FlawAssignment assign_flaws(const std::vector<double>& volume_by_id, double weibull_m,
                                   double weibull_k, std::uint64_t seed,
                                   std::vector<std::int32_t>* owner_of_flaw = nullptr) {
  if (volume_by_id.empty()) return {};
  std::vector<double> cumulative(volume_by_id.size());
  double running = 0.0;
  for (std::size_t a = 0; a < volume_by_id.size(); ++a) {
    if (!(volume_by_id[a] > 0.0))
      throw std::invalid_argument("assign_flaws: every particle volume must be positive");
    running += volume_by_id[a];
    cumulative[a] = running;
  }
  const double total_volume = running;
  const std::size_t last = cumulative.size() - 1;

  FlawAssignment out;
  out.per_particle.resize(volume_by_id.size());
  out.total_volume = total_volume;
  if (owner_of_flaw) owner_of_flaw->clear();
  Xoshiro256 rng(seed);
  std::size_t uncovered = volume_by_id.size();
  for (std::int64_t j = 1; uncovered > 0; ++j) {
    const double target = rng.uniform() * total_volume;
    const std::size_t a = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin(),
        last);
    const double eps = flaw_activation_strain(j, weibull_k, total_volume, weibull_m);
    FlawTriple& t = out.per_particle[a];
    if (t.flaw_count == 0) {
      t.flaw_eps_min = eps;
      --uncovered;
    }
    t.flaw_eps_max = eps;  // flaws arrive in increasing eps
    ++t.flaw_count;
    out.total_flaws = j;
    if (owner_of_flaw) owner_of_flaw->push_back(static_cast<std::int32_t>(a));
  }
  return out;
}

}  // namespace sphfrac
