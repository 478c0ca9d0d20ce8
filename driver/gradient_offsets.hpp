#pragma once
// Zeroth-order consistency at refinement interfaces (RF1, docs/refinement.md). Where the
// particle spacing changes, sum_b V_b grad_a W_ab is not zero (at a 2:1 interface it is as
// large as at a free surface), so a uniform stress is not an equilibrium of the symmetric
// momentum equation (R44) and the interface acts as a crack. The pair gradient
// grad_a W_ab + (c_a - c_b) W_ab stays antisymmetric (momentum is conserved) and has
// sum_b V_b [grad_a W_ab + (c_a - c_b) W_ab] = 0 at every particle that is not anchored,
// for offsets c solving, component by component, the symmetric positive (semi-)definite
// system sum_b V_a V_b W_ab (c_a - c_b) = -V_a sum_b V_b grad_a W_ab, with c = 0 at the
// anchored particles (those near a free surface, whose sums are the surface's). Solved once,
// in the reference configuration, on the host with Eigen's conjugate gradients: the same
// c on every process and backend.
#include <vector>

#include "core/particles.hpp"
#include "domain/serial_domain.hpp"
#include "neighbors/cuts.hpp"
#include "sph/numerics.hpp"

namespace sphfrac {

struct GradientOffsetReport {
  int unknowns = 0;            // particles whose sums were made consistent
  double largest_before = 0.0;  // max over them of |sum_b V_b grad_a W_ab| h_a (dimensionless)
  double largest_after = 0.0;   // the same with the offsets
  double largest_anchored_change = 0.0;  // max |change| of an anchored particle's sum, h_a units
  int iterations = 0;           // conjugate-gradient iterations (largest of the components)
};

// Sets p.gradient_offset of the owned rows (every particle of the run, no ghosts). cuts:
// the pairs the solver never forms (frame: reference = current here). periodicity: as the
// solver's (images become ghosts of the search).
template <int Dim>
GradientOffsetReport solve_gradient_offsets(Particles<Kokkos::HostSpace, Dim>& p, const std::vector<bool>& anchored,
                                            const std::vector<Segment>& cuts, KernelKind kernel,
                                            const Periodicity& periodicity = {});

}  // namespace sphfrac
