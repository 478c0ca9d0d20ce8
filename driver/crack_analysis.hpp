#pragma once
// Cracks from the per-particle crack records (host, at the end of a run), measured in the
// reference (initial) configuration so that the deformation does not enter the angles.
// In 3-D the particles link in 3-D (a crack is a connected set in the solid); flaws are
// through-thickness slots, so tips, faces, kinks and angles are of the crack's trace in
// the x-y plane (its projection), and the crack plane's normal is measured in 3-D.
//
// - A crack is a connected set of crack particles of one kind (tensile first, or shear
//   first), grown in crack-time order: a particle joins the crack of its earliest-cracked
//   neighbour of the same kind within 1.5 dp (1.8 dp in 3-D, past the cube's diagonal
//   1.73 dp), or starts a new crack. Two cracks that touch
//   stay two cracks; their first contact is a link (coalescence).
// - Initiation is the crack's earliest particle.
// - A crack that starts within the tip zone of a flaw tip (max(3 mm, 3 dp)) gets a kink:
//   a line fitted to its particles in crack-time order up to the first one outside the
//   tip zone (at least 4 particles), pointing away from the tip, measured from the flaw plane's extension beyond
//   the tip. Positive = turned toward the loading axis (sigma_1 of uniaxial compression).
// - The overall direction and length come from all of the crack's particles, and so does
//   the plane normal: in 3-D the least principal axis of their positions; in 2-D (a crack
//   through the thickness) the x-y normal of the overall direction, with n_z = 0.
// No Kokkos in here: the records are plain host data, so the analysis can be tested on
// synthetic cracks with known answers.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "specimen.hpp"

namespace sphfrac {

enum class CrackKind { tensile, shear };

// One particle's crack record, in SI units; positions in the specimen frame (centre 0).
struct CrackRecord {
  int id = 0;
  CrackKind kind = CrackKind::tensile;  // which record came first
  double time_s = 0.0;                  // of the first record
  std::int64_t step = 0;
  double x_ref_m = 0.0, y_ref_m = 0.0, z_ref_m = 0.0;  // reference (initial) position (z = 0 in 2-D)
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;              // position when it cracked
  double principal_stress_Pa[3] = {0.0, 0.0, 0.0};  // undamaged sigma_1 >= sigma_2 >= sigma_3 then
  double later_tensile_time_s = 0.0;    // shear-first particle: when it cracked in tension, 0 = never
  double spacing_m = 0.0;  // the particle's own spacing, h / sph.h_over_dp (0: the background's)
};

// Branch kinds of a tip crack, by its signed kink angle k: coplanar |k| <= 20 deg (beyond
// the tip, along the flaw plane), along_face |k| >= 150 deg (back along the flaw face),
// wing k > 20 deg (toward sigma_1), anti_wing k < -20 deg.
const char* branch_name(double kink_deg);

struct Crack {
  std::string type;  // "tensile"; "shear"; "mixed" = shear first, then at least half cracked in tension
  int particles = 0;
  // Initiation: the earliest particle.
  CrackRecord first;
  double axial_stress_at_initiation_Pa = 0.0;
  int nearest_tip = -1;  // 2 * flaw + (0: the tip at -half_length, 1: at +half_length); -1 without flaws
  double tip_distance_m = 0.0;  // reference distance from the initiation point to that tip
  // Near the tip (NaN / empty when the crack does not start in a tip zone).
  double kink_angle_deg = 0.0;  // signed, see above
  std::string face;             // "upper"/"lower" ("left"/"right" for a vertical flaw), or "tip" (beyond its end)
  std::string branch;           // branch_name(kink)
  int kink_particles = 0;       // particles the kink was fitted to
  double initial_angle_from_vertical_deg = 0.0;  // acute, of the fitted initial branch
  double initial_angle_from_flaw_deg = 0.0;      // acute, of the fitted initial branch
  // The whole crack.
  double overall_angle_from_vertical_deg = 0.0;  // acute, principal axis of all its particles
  double length_m = 0.0;                         // extent along that axis
  // Unit normal of the crack plane, sign chosen so that its first non-zero component is
  // positive; NaN when the particles do not span a plane (fewer than 3, or on one line in 3-D).
  double plane_normal[3] = {NAN, NAN, NAN};
};

// Two cracks that touch: the first particle of either one linked to the other.
struct CrackLink {
  int crack_a = 0, crack_b = 0;  // indices into CrackSet::cracks, a < b
  double time_s = 0.0;
  double axial_stress_Pa = 0.0;
  double x_ref_m = 0.0, y_ref_m = 0.0;  // the linking particle
};

// Two flaws bridged by cracked particles (physics.md check 13): the first moment a set of
// cracks joined by links borders both flaws (a crack particle within 1.5 dp of a flaw's
// slot rectangle, on reference positions, borders it).
struct Coalescence {
  int flaw_a = 0, flaw_b = 0;  // a < b
  double time_s = 0.0;
  double axial_stress_Pa = 0.0;
  double x_ref_m = 0.0, y_ref_m = 0.0;  // the particle that completed the bridge
  // Where the bridge meets each flaw: the tip (2 * flaw + t) whose tip zone holds the first
  // bordering particle, or -1 on a face; and that face ("upper", "lower", ..., "tip").
  int tip_a = -1, tip_b = -1;
  std::string face_a, face_b;
  std::vector<int> cracks;  // the fewest linked cracks from one flaw to the other, ascending
  std::string mechanism;    // of those cracks: "tensile", "shear" (all of one type) or "mixed"
};

struct CrackSet {
  std::vector<Crack> cracks;  // by initiation time
  std::vector<CrackLink> links;
  std::vector<Coalescence> coalescences;  // by time, one per bridged flaw pair
};

// Tip zone radius: a crack starting within it of a tip is a tip crack.
double tip_zone_radius(double spacing_m);

// dimension: the run's (2 or 3), for the link distance and the plane normal.
CrackSet find_cracks(std::vector<CrackRecord> records, const std::vector<FlawConfig>& flaws, double spacing_m,
                     int dimension, const std::function<double(double)>& axial_stress_at_time);

// Whether particle i has a crack record (a tensile or a shear crack step).
template <int Dim>
bool has_crack_record(const Particles<Kokkos::HostSpace, Dim>& p, int i) {
  return p.tensile_crack_step(i) >= 0 || p.shear_crack_step(i) >= 0;
}

// The crack records of the solid particles that have one (each with its own spacing, h / h_over_dp).
template <int Dim>
std::vector<CrackRecord> crack_records(const Particles<Kokkos::HostSpace, Dim>& p, double h_over_dp);

// cracks.json: {"cracks": [...], "links": [...], "coalescences": [...]}; crack_json and
// coalescence_json are one entry's object.
std::string crack_json(const Crack& c);
std::string coalescence_json(const Coalescence& c);
std::string cracks_json(const CrackSet& cracks);

}  // namespace sphfrac
