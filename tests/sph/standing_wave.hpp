#pragma once
// The frequency of a standing wave v_axis = A sin(k x_axis) in a periodic box, measured from
// the zero crossings of its mode amplitude while the solver steps (2-D and 3-D tests).
#include <vector>

#include "solver.hpp"

namespace sphfrac::testing {

// Mode amplitude q = sum over owned particles of v_axis sin(k x_axis at rest), on the device.
template <class ExecSpace, int Dim>
double mode_amplitude(const Particles<typename ExecSpace::memory_space, Dim>& p, int axis, double k) {
  double q = 0.0;
  Kokkos::parallel_reduce(
      "sphfrac::test::mode_amplitude", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
      KOKKOS_LAMBDA(int i, double& sum) { sum += p.v(i, axis) * sin_(k * p.x_initial(i, axis)); }, q);
  return q;
}

struct StandingWave {
  double omega;   // rad/s, from the mean spacing of the zero crossings (0 with fewer than two)
  int crossings;  // zero crossings of q seen
};

// Steps the solver until end_time_s; q(t) ~ cos(omega t) crosses zero every half period.
template <class ExecSpace, int Dim>
StandingWave measure_standing_wave(Solver<ExecSpace, Dim>& solver, int axis, double k, double end_time_s) {
  auto mode = [&] { return mode_amplitude<ExecSpace, Dim>(solver.particles(), axis, k); };
  std::vector<double> crossings;
  double q_old = mode(), t_old = solver.time();
  while (solver.time() < end_time_s) {
    solver.step();
    const double q = mode();
    if ((q_old > 0.0) != (q > 0.0)) crossings.push_back(t_old + (solver.time() - t_old) * q_old / (q_old - q));
    q_old = q;
    t_old = solver.time();
  }
  const int n = static_cast<int>(crossings.size());
  const double period = n >= 2 ? 2.0 * (crossings.back() - crossings.front()) / (n - 1) : 0.0;
  return {n >= 2 ? 2.0 * M_PI / period : 0.0, n};
}

}  // namespace sphfrac::testing
