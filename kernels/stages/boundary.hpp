#pragma once
// Rigid loading platens made of boundary particles (physics.md 2.13). Boundary particles
// move with their prescribed velocity (the integrator does not kick them) and carry the
// damaged stress of the nearest solid particle (Bui-style copy), written into their
// pair-term row (pair_terms), so the contact transmits load. Run after the particle pass.
// Frictionless contact: the copied shear traction on the platen's face is dropped and the
// platen particle takes the tangential velocity of that solid particle, so the platen exerts
// no shear. A face is flat (normal y) or, for the curved jaws of the ISRM Brazilian test, a
// circular cylinder along z whose normal is radial from the jaw's axis.
#include "core/particles.hpp"
#include "core/vocabulary.hpp"
#include "material/material_model.hpp"
#include "neighbors/neighbor_list.hpp"
#include "stages/material_state_io.hpp"
#include "stages/pair_terms.hpp"

namespace sphfrac {

// Where the platens' faces are: flat (jaw_radius_m = 0) or two curved jaws, the top one's
// axis at height jaw_axis_height_m on the loading axis and the bottom one's point-symmetric,
// each jaw's face row a contact_gap_m (one row spacing) from the nearest solid row; a jaw's
// grip on a solid ramps up over the last contact_ramp_m of its approach.
struct PlatenFace {
  double jaw_radius_m = 0.0;
  double jaw_axis_height_m = 0.0;
  double contact_gap_m = 0.0;
  double contact_ramp_m = 0.0;

  KOKKOS_INLINE_FUNCTION bool curved() const { return jaw_radius_m != 0.0; }

  // How firmly the jaw of the platen particle at reference height y0, moved by travel along
  // y, holds a solid particle at (x, y): 1 once the solid's half-spacing reaches the jaw's
  // surface (half a row in front of the face row; a millionth of a row spare for the
  // rounding of the solid on the axis that touches from the start), 0 while it is more
  // than contact_ramp_m short of that, linear between, so that the contact grows without
  // switching a particle on in one step.
  KOKKOS_INLINE_FUNCTION double contact_weight(double y0, double travel, double x, double y) const {
    const double axis = (y0 > 0.0 ? jaw_axis_height_m : -jaw_axis_height_m) + travel;
    const double from_axis = sqrt_(x * x + (y - axis) * (y - axis));
    const double short_of_contact = jaw_radius_m - (1.0 + 1e-6) * contact_gap_m - from_axis;
    if (short_of_contact <= 0.0) return 1.0;
    return short_of_contact >= contact_ramp_m ? 0.0 : 1.0 - short_of_contact / contact_ramp_m;
  }

  // Unit normal (x, y) of the face a platen particle at reference position (x0, y0) belongs to.
  KOKKOS_INLINE_FUNCTION void normal(double x0, double y0, double& nx, double& ny) const {
    if (!curved()) {
      nx = 0.0;
      ny = 1.0;
      return;
    }
    const double dy = y0 - (y0 > 0.0 ? jaw_axis_height_m : -jaw_axis_height_m);
    const double length = sqrt_(x0 * x0 + dy * dy);
    nx = x0 / length;
    ny = dy / length;
  }
};

// Particle i's pair-term row and velocity as grip times its platen's plus (1 - grip) times
// free space to solid j: minus j's stress and artificial-stress terms, j's velocity.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void blend_with_free_space(const P& p, int i, int j, double grip) {
  constexpr int n_sym = inplane_components<Dim>;
  for (int k = 0; k < 2 * n_sym; ++k) p.pair_terms(i, k) = grip * p.pair_terms(i, k) - (1.0 - grip) * p.pair_terms(j, k);
  for (int d = 0; d < Dim; ++d) p.v(i, d) = grip * p.v(i, d) + (1.0 - grip) * p.v(j, d);
}

// Frictionless contact of platen particle i with its nearest solid j: s keeps the normal
// traction on i's face and drops the shear (with t = s n and tau = t - (n.t) n, s - (tau n^T
// + n tau^T); for n = y: s_xy = s_zy = 0), and i's velocity becomes the face's along n and
// j's along the face: v = (v_platen . n) n + v_j - (v_j . n) n. A 1-D platen has no face to
// slide along.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void drop_face_traction(const P& p, int i, int j, const PlatenFace& face, Sym3& s) {
  if constexpr (Dim >= 2) {
    constexpr int normal = loading_axis<Dim>;
    double n[3] = {0.0, 0.0, 0.0};
    face.normal(p.x_initial(i, 0), p.x_initial(i, 1), n[0], n[1]);
    const double t[3] = {s.xx * n[0] + s.xy * n[1], s.xy * n[0] + s.yy * n[1], s.xz * n[0] + s.yz * n[1]};
    const double t_normal = t[0] * n[0] + t[1] * n[1];
    const double tau[3] = {t[0] - t_normal * n[0], t[1] - t_normal * n[1], t[2]};
    s.xx -= 2.0 * tau[0] * n[0];
    s.yy -= 2.0 * tau[1] * n[1];
    s.xy -= tau[0] * n[1] + n[0] * tau[1];
    s.xz -= tau[2] * n[0];
    s.yz -= tau[2] * n[1];
    const double v_platen = p.v(i, normal);
    double v_solid_normal = 0.0;
    for (int d = 0; d < 2; ++d) v_solid_normal += p.v(j, d) * n[d];
    for (int d = 0; d < Dim; ++d) p.v(i, d) = v_platen * n[normal] * n[d] + (p.v(j, d) - v_solid_normal * n[d]);
  }
}

// A curved jaw's platen particle i (its platen moved by travel) holds its nearest solid j
// by PlatenFace::contact_weight: below 1, its row and velocity blend with free space to j.
// Flat platens and 1-D hold every solid fully.
template <int Dim, class P>
KOKKOS_INLINE_FUNCTION void grip_curved_contact(const P& p, int i, int j, const PlatenFace& face, double travel) {
  if constexpr (Dim >= 2) {
    if (j < 0 || !face.curved()) return;
    const double grip = face.contact_weight(p.x_initial(i, 1), travel, p.x(j, 0), p.x(j, 1));
    if (grip < 1.0) blend_with_free_space<Dim>(p, i, j, grip);
  }
}

// Each boundary particle moves along the loading axis at speed_scale * p.v_prescribed
// (speed_scale ramps the loading up from rest; its platen has moved by travel_per_speed *
// p.v_prescribed). Flat platens act through the kernel's reach, as bonded ghosts do. A
// curved jaw acts where it touches: a jaw particle whose nearest solid does not touch its
// jaw carries minus that solid's pair-term row and moves with it, so that the pair they make
// exerts no force and no strain rate (the solid sees free space there), and the contact arc
// grows as the disc flattens against the jaw; over the contact ramp its row and velocity
// blend the two by PlatenFace::contact_weight.
template <class ExecSpace, int Dim>
void update_platen_particles(const ExecSpace& exec,
                             const Particles<typename ExecSpace::memory_space, Dim>& p,
                             const NeighborList<typename ExecSpace::memory_space>& nl,
                             const MaterialModel& model, double p_wave_modulus_Pa, Contact contact,
                             const PlatenFace& face, double speed_scale, double travel_per_speed) {
  constexpr int normal = loading_axis<Dim>;
  const bool frictionless = contact == Contact::frictionless;
  Kokkos::parallel_for(
      "sphfrac::boundary::platens", Kokkos::RangePolicy<ExecSpace>(exec, 0, p.n_owned),
      KOKKOS_LAMBDA(int i) {
        if (p.kind(i) != kind_boundary) return;
        int nearest = -1;
        double best = 0.0;
        for (int k = nl.begin(i); k < nl.end(i); ++k) {
          const int b = nl.neighbor(k);
          if (p.kind(b) != kind_solid) continue;
          double r2 = 0.0;
          for (int d = 0; d < Dim; ++d) r2 += (p.x(i, d) - p.x(b, d)) * (p.x(i, d) - p.x(b, d));
          if (nearest < 0 || r2 < best) {
            nearest = b;
            best = r2;
          }
        }
        for (int d = 0; d < Dim; ++d) p.v(i, d) = 0.0;
        p.v(i, normal) = speed_scale * p.v_prescribed(i);
        Sym3 s;  // no solid within reach: a stress-free platen particle
        if (nearest >= 0) {
          s = damaged_stress(model, load_material_state<Dim>(p, nearest));  // (R37), as its particle pass had it
          if (frictionless) drop_face_traction<Dim>(p, i, nearest, face, s);
        }
        store_pair_terms<Dim>(p, i, s, Sym3{}, p_wave_modulus_Pa);
        grip_curved_contact<Dim>(p, i, nearest, face, travel_per_speed * p.v_prescribed(i));
      });
}

}  // namespace sphfrac
