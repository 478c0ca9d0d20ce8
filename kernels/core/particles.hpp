#pragma once
// Particle state as a structure of arrays of Kokkos Views in one memory space.
#include "core/tensor.hpp"

#include <cstdint>
#include <string>
#include <type_traits>

namespace sphfrac {

// Stored stress components: 2-D plane strain keeps (xx, yy, xy, zz); 3-D all six.
template <int Dim>
inline constexpr int stress_components = Dim == 2 ? 4 : 6;

// Per-particle factors the momentum pass reads for every neighbour, packed into one row:
// sigma^D / rho^2 (in-plane components), the artificial stress R, c_l and rho.
template <int Dim>
inline constexpr int inplane_components = Dim * (Dim + 1) / 2;
template <int Dim>
inline constexpr int pair_term_count = 2 * inplane_components<Dim> + 2;

// What a particle is: solid material, or a rigid boundary (platen) particle whose
// velocity is prescribed.
enum ParticleKind : int { kind_solid = 0, kind_boundary = 1 };

template <class MemorySpace, int Dim>
struct Particles {
  static constexpr int dim = Dim;
  static constexpr int n_stress = stress_components<Dim>;
  using memory_space = MemorySpace;
  template <class T>
  using view = Kokkos::View<T, MemorySpace>;

  int count = 0;
  view<int*> id;             // identity: survives reordering, keys random flaws
  view<int*> kind;           // ParticleKind
  view<double* [Dim]> x;     // position, m
  view<double* [Dim]> x_initial;  // position at the start of the run, m (strain gauge)
  view<double* [Dim]> v;     // velocity, m/s
  view<double* [Dim]> a;     // acceleration, m/s^2
  view<double*> v_prescribed;  // boundary particles: normal (loading-axis) velocity, m/s
  view<double*> mass;        // kg (per unit thickness in 2-D: kg/m)
  view<double*> rho;         // density, kg/m^3
  view<double*> drho;        // density rate, kg/m^3/s (R20)
  view<double*> h;           // smoothing length, m
  view<double* [Dim][Dim]> grad_v;  // velocity gradient L (R17), 1/s
  view<double* [stress_components<Dim>]> stress;          // undamaged stress, Pa
  view<double* [stress_components<Dim>]> stress_damaged;  // stress used by momentum (R37), Pa
  view<double* [stress_components<Dim>]> art_stress;      // Gray artificial stress R (R40-41), Pa m^6/kg^2
  view<double* [pair_term_count<Dim>]> pair_terms;        // packed momentum factors, see above
  // Fields of the constitutive model (plasticity and damage).
  view<double*> plastic_multiplier;  // accumulated kappa^p (R30)
  view<double*> damage_root;         // D^(1/r) (R35)
  view<double*> flaw_eps_min;        // weakest flaw activation strain (R32)
  view<double*> flaw_eps_max;        // strongest flaw activation strain
  view<int*> flaw_count;             // n_tot
  view<double*> flaw_active;         // n_act (R34), non-decreasing; real-valued interpolation
  // Crack records (stamped by record_cracks, diagnostics.hpp): when a particle first
  // cracks in tension (D crosses the tensile mark) and when it first localises in shear
  // (kappa^p crosses the shear mark while it is not yet a tensile crack), and its position
  // and principal undamaged stresses at the first of the two. Time 0 / step -1 = never.
  view<double*> tensile_crack_time;  // s
  view<double*> shear_crack_time;    // s
  view<std::int64_t*> tensile_crack_step;
  view<std::int64_t*> shear_crack_step;
  view<double* [Dim]> crack_position;            // m, current position when it cracked
  view<double* [3]> crack_principal_stress;      // Pa, sigma~_1 >= sigma~_2 >= sigma~_3 then

  Particles() = default;
  explicit Particles(int n) : count(n) {
    id = view<int*>("id", n);
    kind = view<int*>("kind", n);
    x = view<double* [Dim]>("x", n);
    x_initial = view<double* [Dim]>("x_initial", n);
    v = view<double* [Dim]>("v", n);
    a = view<double* [Dim]>("a", n);
    v_prescribed = view<double*>("v_prescribed", n);
    mass = view<double*>("mass", n);
    rho = view<double*>("rho", n);
    drho = view<double*>("drho", n);
    h = view<double*>("h", n);
    grad_v = view<double* [Dim][Dim]>("grad_v", n);
    stress = view<double* [stress_components<Dim>]>("stress", n);
    stress_damaged = view<double* [stress_components<Dim>]>("stress_damaged", n);
    art_stress = view<double* [stress_components<Dim>]>("art_stress", n);
    pair_terms = view<double* [pair_term_count<Dim>]>("pair_terms", n);
    plastic_multiplier = view<double*>("plastic_multiplier", n);
    damage_root = view<double*>("damage_root", n);
    flaw_eps_min = view<double*>("flaw_eps_min", n);
    flaw_eps_max = view<double*>("flaw_eps_max", n);
    flaw_count = view<int*>("flaw_count", n);
    flaw_active = view<double*>("flaw_active", n);
    tensile_crack_time = view<double*>("tensile_crack_time", n);
    shear_crack_time = view<double*>("shear_crack_time", n);
    tensile_crack_step = view<std::int64_t*>("tensile_crack_step", n);
    shear_crack_step = view<std::int64_t*>("shear_crack_step", n);
    Kokkos::deep_copy(tensile_crack_step, -1);
    Kokkos::deep_copy(shear_crack_step, -1);
    crack_position = view<double* [Dim]>("crack_position", n);
    crack_principal_stress = view<double* [3]>("crack_principal_stress", n);
  }

  // Applies f(view_a, view_b) to every pair of corresponding fields of two particle
  // sets (copies, permutations, comparisons).
  template <class Other, class F>
  void for_each_field_with(Other& o, F&& f) {
    f(id, o.id); f(kind, o.kind); f(x, o.x); f(x_initial, o.x_initial); f(v, o.v); f(a, o.a); f(v_prescribed, o.v_prescribed);
    f(mass, o.mass);
    f(rho, o.rho); f(drho, o.drho); f(h, o.h); f(grad_v, o.grad_v); f(stress, o.stress);
    f(stress_damaged, o.stress_damaged); f(art_stress, o.art_stress); f(pair_terms, o.pair_terms);
    f(plastic_multiplier, o.plastic_multiplier); f(damage_root, o.damage_root);
    f(flaw_eps_min, o.flaw_eps_min); f(flaw_eps_max, o.flaw_eps_max);
    f(flaw_count, o.flaw_count); f(flaw_active, o.flaw_active);
    f(tensile_crack_time, o.tensile_crack_time); f(shear_crack_time, o.shear_crack_time);
    f(tensile_crack_step, o.tensile_crack_step); f(shear_crack_step, o.shear_crack_step);
    f(crack_position, o.crack_position); f(crack_principal_stress, o.crack_principal_stress);
  }
};

// deep_copy for views of equal extents in any two memory spaces. Host views are
// LayoutRight and CUDA views LayoutLeft, and Kokkos copies between spaces only bytewise,
// so a multi-column field is first reordered into the destination's layout where it lies.
template <class To, class From>
void copy_view(const To& to, const From& from) {
  if constexpr (std::is_same_v<typename To::array_layout, typename From::array_layout> || To::rank == 1) {
    Kokkos::deep_copy(to, from);
  } else {
    auto staged = Kokkos::create_mirror(typename From::memory_space(), to);
    Kokkos::deep_copy(staged, from);
    Kokkos::deep_copy(to, staged);
  }
}

// Deep-copies every field of src into dst (same count, any two memory spaces). Views are
// shared handles, so dst may be a shallow copy of the particles to write.
template <class DstSpace, class SrcSpace, int Dim>
void copy_fields(Particles<DstSpace, Dim> dst, Particles<SrcSpace, Dim> src) {
  dst.for_each_field_with(src, [](auto& to, auto& from) { copy_view(to, from); });
}

template <class MemorySpace, int Dim>
Particles<Kokkos::HostSpace, Dim> create_host_copy(const Particles<MemorySpace, Dim>& p) {
  Particles<Kokkos::HostSpace, Dim> host(p.count);
  copy_fields(host, p);
  return host;
}

template <class MemorySpace, int Dim>
Particles<MemorySpace, Dim> create_device_copy(const Particles<Kokkos::HostSpace, Dim>& host) {
  Particles<MemorySpace, Dim> p(host.count);
  copy_fields(p, host);
  return p;
}

// Stored stress components <-> Sym3 (plane strain: xz = yz = 0).
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION Sym3 load_sym(const View& s, int i) {
  Sym3 t;
  t.xx = s(i, 0);
  t.yy = s(i, 1);
  if constexpr (Dim == 2) {
    t.xy = s(i, 2);
    t.zz = s(i, 3);
  } else {
    t.zz = s(i, 2);
    t.xy = s(i, 3);
    t.xz = s(i, 4);
    t.yz = s(i, 5);
  }
  return t;
}
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION void store_sym(const View& s, int i, const Sym3& t) {
  s(i, 0) = t.xx;
  s(i, 1) = t.yy;
  if constexpr (Dim == 2) {
    s(i, 2) = t.xy;
    s(i, 3) = t.zz;
  } else {
    s(i, 2) = t.zz;
    s(i, 3) = t.xy;
    s(i, 4) = t.xz;
    s(i, 5) = t.yz;
  }
}
// Column of in-plane component (alpha, beta) in a stored stress (and in pair_terms):
// diagonal first, then xy (2-D) or xy, xz, yz (3-D).
template <int Dim>
KOKKOS_INLINE_FUNCTION constexpr int inplane_index(int alpha, int beta) {
  if (alpha == beta) return alpha;
  if constexpr (Dim == 2) return 2;
  else return 2 + alpha + beta;  // xy -> 3, xz -> 4, yz -> 5
}

}  // namespace sphfrac
