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

// What a field is for, and what the operations over all fields do with it.
enum class FieldGroup {
  state,    // the physical state a step advances; needed to continue a run
  scratch,  // rewritten every step before it is read (rates, packed terms)
  output,   // records kept for the analysis (crack times), carried like state
};
enum FieldFlag : unsigned {
  field_checkpointed = 1u << 0,  // saved in checkpoints, restored on restart
  field_reordered = 1u << 1,     // permuted with its particle (cell-order sorting)
  field_halo = 1u << 2,          // read at neighbours: copied to the ghost rows at every neighbour rebuild
  field_migrated = 1u << 3,      // travels with a particle that moves to another rank (MPI issue)
  field_positive = 1u << 4,      // > 0 for every particle of any state a run can reach
  // The halo fields a stage changes between two rebuilds, refreshed in the ghost rows
  // before the next stage reads them (Solver::step); each carries field_halo too.
  field_halo_drifted = (1u << 5) | field_halo,      // the kicks and the drift: positions, velocities
  field_halo_particle_pass = (1u << 6) | field_halo,  // the particle pass: density, material state, pair terms
  field_halo_platen_pass = (1u << 7) | field_halo,    // the platen pass: platen particles' pair terms, velocities
  // Whatever a run cannot continue without, carried wherever its particle goes.
  field_persistent = field_checkpointed | field_reordered | field_migrated,
};

// How a snapshot writes a field: not at all, one column, a spatial vector (padded to 3
// components for ParaView in 2-D), or its stored columns.
enum class SnapshotForm { none, scalar, spatial_vector, columns };

struct FieldInfo {
  const char* name;           // the View label and the checkpoint dataset name
  FieldGroup group;
  unsigned flags;
  SnapshotForm snapshot;
  const char* snapshot_name;  // with its unit; nullptr when not written
  const char* meaning;
  constexpr bool has(unsigned flag) const { return (flags & flag) == flag; }
};

// Stress snapshot names the stored components in their order (load_sym).
template <int Dim>
inline constexpr const char* stress_snapshot_name = Dim == 2 ? "stress_xx_yy_xy_zz_Pa" : "stress_xx_yy_zz_xy_xz_yz_Pa";

// Every particle field, declared once: FIELD(name, View data type, group, flags, snapshot
// form, snapshot name, initial value, meaning). The struct's members, their allocation and
// every operation over all fields (copy, reorder, checkpoint, snapshot, XDMF) come from
// this list, so a field added here is carried everywhere its flags say.
#define SPHFRAC_PARTICLE_FIELDS(FIELD)                                                                                \
  FIELD(id, int*, state, field_persistent | field_halo, scalar, "id", 0,                                              \
        "identity: survives reordering, keys random flaws")                                                           \
  FIELD(kind, int*, state, field_persistent | field_halo, scalar, "kind", 0, "ParticleKind")                          \
  FIELD(x, double* [Dim], state, field_persistent | field_halo_drifted, spatial_vector, "position_m", 0,              \
        "position, m")                                                                                                \
  FIELD(x_initial, double* [Dim], state, field_persistent | field_halo, spatial_vector, "reference_position_m", 0,    \
        "position at the start of the run, m (strain gauge, cuts, crack analysis)")                                   \
  FIELD(v, double* [Dim], state, field_persistent | field_halo_drifted | field_halo_platen_pass, spatial_vector,      \
        "velocity_m_s", 0, "velocity, m/s")                                                                           \
  FIELD(a, double* [Dim], state, field_persistent, none, nullptr, 0,                                                  \
        "acceleration, m/s^2 (kick-drift-kick carries it into the next step)")                                        \
  FIELD(v_prescribed, double*, state, field_persistent, none, nullptr, 0,                                             \
        "boundary particles: normal (loading-axis) velocity, m/s")                                                    \
  FIELD(mass, double*, state, field_persistent | field_halo | field_positive, none, nullptr, 0,                       \
        "kg (per unit thickness in 2-D: kg/m)")                                                                       \
  FIELD(rho, double*, state, field_persistent | field_halo_particle_pass | field_positive, scalar,                    \
        "density_kg_m3", 0, "density, kg/m^3")                                                                        \
  FIELD(drho, double*, scratch, 0, none, nullptr, 0, "density rate (R20), kg/m^3/s")                                  \
  FIELD(volume, double*, scratch, 0, none, nullptr, 0,                                                                \
        "m / rho, m^3 (m^2 in 2-D), of every row, ghosts too: pair pass 1 reads it per neighbour")                    \
  FIELD(h, double*, state, field_persistent | field_halo | field_positive, scalar, "smoothing_length_m", 0,           \
        "smoothing length, m")                                                                                        \
  FIELD(gradient_offset, double* [Dim], state, field_persistent | field_halo, none, nullptr, 0,                       \
        "c of the pair gradient grad_a W_ab + (c_a - c_b) W_ab at refinement interfaces (RF1), 1/m")                  \
  FIELD(interface_gradient_sum, double* [Dim], scratch, 0, none, nullptr, 0,                                          \
        "sum_b m_b G_ab of a particle with a neighbour of another h, else 0 (pair pass 1 for the momentum's "         \
        "difference form there, RF3), kg/m^4")                                                                        \
  FIELD(grad_v, double* [Dim][Dim], scratch, 0, none, nullptr, 0, "velocity gradient L (R17), 1/s")                   \
  FIELD(stress, double* [stress_components<Dim>], state, field_persistent | field_halo_particle_pass, columns,        \
        stress_snapshot_name<Dim>, 0, "undamaged stress, Pa")                                                         \
  FIELD(pair_terms, double* [pair_term_count<Dim>], scratch, field_halo_particle_pass | field_halo_platen_pass,       \
        none, nullptr, 0,                                                                                             \
        "the row the momentum pass reads per neighbour, written by the particle and platen passes: "                  \
        "sigma^D / rho^2 (R37), Gray's R (R40-41), c_l, rho")                                                         \
  FIELD(plastic_multiplier, double*, state, field_persistent | field_halo_particle_pass, scalar,                      \
        "plastic_multiplier", 0, "accumulated kappa^p (R30)")                                                         \
  FIELD(softening_onset, double*, state, field_persistent, scalar, "softening_onset", 0,                              \
        "kappa^p at which a nonlocal onset (R47) began the softening (0 = not yet, or a local onset)")                \
  FIELD(damage_root, double*, state, field_persistent | field_halo_particle_pass, none, nullptr, 0,                   \
        "D^(1/r) (R35)")                                                                                              \
  FIELD(flaw_eps_min, double*, state, field_persistent | field_halo, none, nullptr, 0,                                \
        "weakest flaw activation strain (R32)")                                                                       \
  FIELD(flaw_eps_max, double*, state, field_persistent | field_halo, none, nullptr, 0,                                \
        "strongest flaw activation strain")                                                                           \
  FIELD(flaw_count, int*, state, field_persistent | field_halo, none, nullptr, 0, "n_tot")                            \
  FIELD(flaw_active, double*, state, field_persistent | field_halo_particle_pass, none, nullptr, 0,                   \
        "n_act (R34), non-decreasing; real-valued interpolation")                                                     \
  FIELD(tensile_crack_time, double*, output, field_persistent, scalar, "tensile_crack_time_s", 0,                     \
        "s; when D first crossed the tensile mark (0 = never)")                                                       \
  FIELD(shear_crack_time, double*, output, field_persistent, scalar, "shear_crack_time_s", 0,                         \
        "s; when kappa^p first crossed the shear mark before any tensile crack (0 = never)")                          \
  FIELD(tensile_crack_step, std::int64_t*, output, field_persistent, scalar, "tensile_crack_step", -1,                \
        "step of the tensile crack (-1 = never)")                                                                     \
  FIELD(shear_crack_step, std::int64_t*, output, field_persistent, scalar, "shear_crack_step", -1,                    \
        "step of the shear localisation (-1 = never)")                                                                \
  FIELD(crack_position, double* [Dim], output, field_persistent, spatial_vector, "crack_position_m", 0,               \
        "m, current position at the first crack")                                                                     \
  FIELD(crack_principal_stress, double* [3], output, field_persistent, columns, "crack_principal_stress_Pa", 0,       \
        "Pa, undamaged sigma~_1 >= sigma~_2 >= sigma~_3 at the first crack")

template <class MemorySpace, int Dim>
struct Particles {
  static constexpr int dim = Dim;
  static constexpr int n_stress = stress_components<Dim>;
  using memory_space = MemorySpace;
  template <class T>
  using view = Kokkos::View<T, MemorySpace>;

  // Rows [0, n_owned) are the particles this process updates; rows [n_owned, n_total) are
  // ghosts (copies of particles another rank owns, or periodic images) that neighbours
  // read and nothing updates; rows up to capacity() are room for more ghosts. Without
  // ghosts n_owned == n_total == capacity().
  int n_owned = 0;
  int n_total = 0;
#define SPHFRAC_DECLARE_FIELD(name, type, group, flags, form, snapshot_name, initial, meaning) view<type> name;
  SPHFRAC_PARTICLE_FIELDS(SPHFRAC_DECLARE_FIELD)
#undef SPHFRAC_DECLARE_FIELD

#define SPHFRAC_FIELD_INFO(name, type, group, flags, form, snapshot_name, initial, meaning) \
  FieldInfo{#name, FieldGroup::group, unsigned(flags), SnapshotForm::form, snapshot_name, meaning},
  static constexpr FieldInfo field_info[] = {SPHFRAC_PARTICLE_FIELDS(SPHFRAC_FIELD_INFO)};
#undef SPHFRAC_FIELD_INFO
  static constexpr int field_count = sizeof(field_info) / sizeof(field_info[0]);
  // Each field's flags under its name, for questions asked at compile time (does a halo
  // set carry the positions?).
  struct flags_of {
#define SPHFRAC_FIELD_FLAGS(name, type, group, flags, form, snapshot_name, initial, meaning) \
  static constexpr unsigned name = unsigned(flags);
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_FIELD_FLAGS)
#undef SPHFRAC_FIELD_FLAGS
  };

  Particles() = default;
  // n owned particles, no ghosts.
  explicit Particles(int n) : n_owned(n), n_total(n) {
#define SPHFRAC_ALLOCATE_FIELD(name, type, group, flags, form, snapshot_name, initial, meaning) \
  name = view<type>(#name, n);                                                                     \
  if constexpr (initial != 0) Kokkos::deep_copy(name, initial);
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_ALLOCATE_FIELD)
#undef SPHFRAC_ALLOCATE_FIELD
  }

  int capacity() const { return static_cast<int>(id.extent(0)); }

  // Calls f(info, view) for every field, in declaration order.
  template <class F>
  void for_each_field(F&& f) const {
    int k = 0;
#define SPHFRAC_VISIT_FIELD(name, type, group, flags, form, snapshot_name, initial, meaning) f(field_info[k++], name);
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_VISIT_FIELD)
#undef SPHFRAC_VISIT_FIELD
  }

  // Calls f(view) for every field whose flags include Required; callable in a kernel, so
  // that one launch copies, packs or unpacks every such field of a row.
  template <unsigned Required, class F>
  KOKKOS_INLINE_FUNCTION void for_each_flagged_field(F&& f) const {
#define SPHFRAC_VISIT_FLAGGED_FIELD(name, type, group, flags, form, snapshot_name, initial, meaning) \
  if constexpr (((flags) & Required) == Required) f(name);
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_VISIT_FLAGGED_FIELD)
#undef SPHFRAC_VISIT_FLAGGED_FIELD
  }
  // Calls f(view, other's view) for every pair of corresponding fields of two particle
  // sets whose flags include Required; callable in a kernel (row copies between sets).
  template <unsigned Required, class Other, class F>
  KOKKOS_INLINE_FUNCTION void for_each_flagged_field_with(const Other& o, F&& f) const {
#define SPHFRAC_VISIT_FLAGGED_FIELD_PAIR(name, type, group, flags, form, snapshot_name, initial, meaning) \
  if constexpr (((flags) & Required) == Required) f(name, o.name);
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_VISIT_FLAGGED_FIELD_PAIR)
#undef SPHFRAC_VISIT_FLAGGED_FIELD_PAIR
  }

  // Calls f(info, view, other's view) for every pair of corresponding fields of two
  // particle sets (copies, permutations, comparisons) whose flags include `required`.
  template <class Other, class F>
  void for_each_field_with(Other& o, F&& f, unsigned required = 0) const {
    int k = 0;
#define SPHFRAC_VISIT_FIELD_PAIR(name, type, group, flags, form, snapshot_name, initial, meaning) \
  if (field_info[k].has(required)) f(field_info[k], name, o.name);                                   \
  ++k;
    SPHFRAC_PARTICLE_FIELDS(SPHFRAC_VISIT_FIELD_PAIR)
#undef SPHFRAC_VISIT_FIELD_PAIR
  }
};

// The one walk over a row of a particle field (rank 1 to 3) that packing, row copies,
// reordering and snapshots share: its components in row-major order, k = 0 .. count - 1.
template <class View>
KOKKOS_INLINE_FUNCTION int row_components(const View& v) {
  static_assert(View::rank >= 1 && View::rank <= 3, "particle fields have rank 1 to 3");
  if constexpr (View::rank == 1) return 1;
  else if constexpr (View::rank == 2) return static_cast<int>(v.extent(1));
  else return static_cast<int>(v.extent(1) * v.extent(2));
}
template <class View>
KOKKOS_INLINE_FUNCTION typename View::reference_type row_component(const View& v, int row, int k) {
  if constexpr (View::rank == 1) return v(row);
  else if constexpr (View::rank == 2) return v(row, k);
  else return v(row, k / static_cast<int>(v.extent(2)), k % static_cast<int>(v.extent(2)));
}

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

// Deep-copies the fields of src whose flags include `required` (all by default) into dst
// (same row counts, any two memory spaces). Views are shared handles, so dst may be a shallow
// copy of the particles to write.
template <class DstSpace, class SrcSpace, int Dim>
void copy_fields(Particles<DstSpace, Dim> dst, Particles<SrcSpace, Dim> src, unsigned required = 0) {
  dst.for_each_field_with(src, [](const FieldInfo&, auto& to, auto& from) { copy_view(to, from); }, required);
}

// The first n rows of a field (n <= its extent).
template <class View>
auto leading_rows(const View& v, int n) {
  if constexpr (View::rank == 1) return Kokkos::subview(v, Kokkos::make_pair(0, n));
  else if constexpr (View::rank == 2) return Kokkos::subview(v, Kokkos::make_pair(0, n), Kokkos::ALL);
  else return Kokkos::subview(v, Kokkos::make_pair(0, n), Kokkos::ALL, Kokkos::ALL);
}

// Copies rows [0, n) of the fields of src whose flags include `required` into dst (any two
// memory spaces, any capacities >= n).
template <class DstSpace, class SrcSpace, int Dim>
void copy_leading_rows(Particles<DstSpace, Dim> dst, Particles<SrcSpace, Dim> src, int n, unsigned required = 0) {
  dst.for_each_field_with(
      src, [n](const FieldInfo&, auto& to, auto& from) { copy_view(leading_rows(to, n), leading_rows(from, n)); },
      required);
}

// The same particles with room for `capacity` rows (>= p.n_total), every field copied.
template <class MemorySpace, int Dim>
Particles<MemorySpace, Dim> with_capacity(const Particles<MemorySpace, Dim>& p, int capacity) {
  Particles<MemorySpace, Dim> out(capacity);
  out.n_owned = p.n_owned;
  out.n_total = p.n_total;
  copy_leading_rows(out, p, p.n_total);
  return out;
}

template <class MemorySpace, int Dim>
Particles<Kokkos::HostSpace, Dim> create_host_copy(const Particles<MemorySpace, Dim>& p) {
  Particles<Kokkos::HostSpace, Dim> host(p.capacity());
  host.n_owned = p.n_owned;
  host.n_total = p.n_total;
  copy_fields(host, p);
  return host;
}

template <class MemorySpace, int Dim>
Particles<MemorySpace, Dim> create_device_copy(const Particles<Kokkos::HostSpace, Dim>& host) {
  Particles<MemorySpace, Dim> p(host.capacity());
  p.n_owned = host.n_owned;
  p.n_total = host.n_total;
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
// Stored component c of t, in the order load_sym reads.
template <int Dim>
KOKKOS_INLINE_FUNCTION double stored_component(const Sym3& t, int c) {
  if constexpr (Dim == 2) {
    const double parts[4] = {t.xx, t.yy, t.xy, t.zz};
    return parts[c];
  } else {
    const double parts[6] = {t.xx, t.yy, t.zz, t.xy, t.xz, t.yz};
    return parts[c];
  }
}
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION void store_sym(const View& s, int i, const Sym3& t) {
  for (int c = 0; c < stress_components<Dim>; ++c) s(i, c) = stored_component<Dim>(t, c);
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
