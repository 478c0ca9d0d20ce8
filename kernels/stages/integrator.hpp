#pragma once
// Leapfrog kick-drift-kick (R45) and the per-step control reduction, run on the state a
// step starts from: health check, CFL time step (R46) and the largest displacement since
// the neighbour list was built, as it will be after the step's drift (Verlet skin).
#include "core/particles.hpp"
#include "domain/serial_domain.hpp"

namespace sphfrac {

// Half kick v += (dt/2) a for solid particles; boundary particles keep their prescribed
// velocity.
template <class ExecSpace, int Dim>
void kick(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
          double half_dt) {
  Kokkos::parallel_for(
      "sphfrac::integrator::kick", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int i) {
        if (p.kind(i) != kind_solid) return;
        for (int d = 0; d < Dim; ++d) p.v(i, d) += half_dt * p.a(i, d);
      });
}

// Drift x += dt v (all particles; platens move with their prescribed velocity). The
// density update rho += dt drho sits in the particle pass, after the rates.
template <class ExecSpace, int Dim>
void drift(const ExecSpace& exec, const Particles<typename ExecSpace::memory_space, Dim>& p,
           double dt) {
  Kokkos::parallel_for(
      "sphfrac::integrator::drift", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) p.x(i, d) += dt * p.v(i, d);
      });
}

struct StepLimits {
  double dt_max = 0.0;              // s, CFL bound over solid particles (R46)
  double max_displacement2 = 0.0;   // m^2, since the last neighbour build
  int first_fault = -1;             // lowest index with a non-finite field or out of the domain
};

// One reduction per step gives both the next time step and the rebuild decision.
template <class ExecSpace, int Dim>
struct StepLimitsReduction : JoinByMerge<StepLimitsReduction<ExecSpace, Dim>, StepLimits> {
  using value_type = StepLimits;
  using memory_space = typename ExecSpace::memory_space;
  Particles<memory_space, Dim> p;
  Kokkos::View<double* [Dim], memory_space> x_at_build;
  double cfl;
  double p_wave_modulus_Pa;
  DomainBounds<Dim> bounds;
  double dt;  // of the coming step: displacements are those after its kick and drift

  KOKKOS_INLINE_FUNCTION void init(value_type& v) const {
    v.dt_max = Kokkos::reduction_identity<double>::min();
    v.max_displacement2 = 0.0;
    v.first_fault = -1;
  }
  KOKKOS_INLINE_FUNCTION static void merge(value_type& dst, const value_type& src) {
    dst.dt_max = src.dt_max < dst.dt_max ? src.dt_max : dst.dt_max;
    dst.max_displacement2 =
        src.max_displacement2 > dst.max_displacement2 ? src.max_displacement2 : dst.max_displacement2;
    if (src.first_fault >= 0 && (dst.first_fault < 0 || src.first_fault < dst.first_fault))
      dst.first_fault = src.first_fault;
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, value_type& v) const {
    double moved2 = 0.0, speed2 = 0.0;
    bool healthy = true;
    const bool solid = p.kind(i) == kind_solid;
    for (int d = 0; d < Dim; ++d) {
      // Same arithmetic as kick() then drift(), so the rebuild decision sees the exact
      // positions the coming step moves to.
      const double v_half = solid ? p.v(i, d) + 0.5 * dt * p.a(i, d) : p.v(i, d);
      const double dx = (p.x(i, d) + dt * v_half) - x_at_build(i, d);
      moved2 += dx * dx;
      speed2 += p.v(i, d) * p.v(i, d);
      // Written so that NaN fails the test.
      healthy = healthy && p.x(i, d) >= bounds.lo[d] && p.x(i, d) <= bounds.hi[d] && isfinite_(p.v(i, d));
    }
    healthy = healthy && isfinite_(p.rho(i));
    for (int c = 0; c < static_cast<int>(p.stress.extent(1)); ++c) healthy = healthy && isfinite_(p.stress(i, c));
    if (!healthy && (v.first_fault < 0 || i < v.first_fault)) v.first_fault = i;
    if (moved2 > v.max_displacement2) v.max_displacement2 = moved2;
    if (p.kind(i) != kind_solid) return;
    // (R46) dt = C_cfl h / (c_l + |v|)
    const double dt_cfl = cfl * p.h(i) / (sqrt_(p_wave_modulus_Pa / p.rho(i)) + sqrt_(speed2));
    if (dt_cfl < v.dt_max) v.dt_max = dt_cfl;
  }
};

template <class ExecSpace, int Dim>
StepLimits step_limits(const ExecSpace& exec,
                       const Particles<typename ExecSpace::memory_space, Dim>& p,
                       const Kokkos::View<double* [Dim], typename ExecSpace::memory_space>& x_at_build,
                       double cfl, double p_wave_modulus_Pa, const DomainBounds<Dim>& bounds, double dt) {
  StepLimits result;
  Kokkos::parallel_reduce("sphfrac::integrator::step_limits",
                          Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
                          StepLimitsReduction<ExecSpace, Dim>{{}, p, x_at_build, cfl, p_wave_modulus_Pa, bounds, dt},
                          result);
  return result;
}

}  // namespace sphfrac
