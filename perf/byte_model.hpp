#pragma once
// Estimated DRAM traffic of each benchmark (perf/README.md, "Byte model"): every particle
// field a kernel touches is counted once per particle (a neighbour's fields are assumed to
// come from cache, the best case for a cell-ordered list) plus the 4-byte neighbour index
// of every pair. Write-allocate traffic is not counted, as in STREAM.
namespace sphfrac::bench {

struct ByteModel {
  double per_particle;
  double per_pair;
  double bytes(double particles, double pairs) const { return per_particle * particles + per_pair * pairs; }
};

// a, b, c: three doubles per element.
inline constexpr ByteModel stream_triad_bytes{24.0, 0.0};
// Reads x (16) and offsets (4), writes one double (8).
inline constexpr ByteModel gather_only_bytes{28.0, 4.0};
// Bounds and h reductions (40), binning (36), two candidate passes reading x, h, the cell
// order and writing counts / offsets (72), the copy of x at build (32); writes each index.
inline constexpr ByteModel neighbor_build_bytes{180.0, 4.0};
// The volume pass reads mass, rho and writes volume (24); the pair loop reads x, v, h,
// volume, rho (56) and offsets (4) and writes grad_v and drho (40).
inline constexpr ByteModel pair_pass_1_bytes{124.0, 4.0};
// Reads the material state, kind, rho, drho, h, grad_v (136) and the two crack steps (16);
// writes the state, rho (64) and the momentum pass's packed row (64). The same for every
// material model.
inline constexpr ByteModel particle_pass_bytes{280.0, 0.0};
// Pair loop: reads x, v, h, the packed row (104) and offsets (4). Gather: reads mass and
// offsets (12), writes a (16). Per entry: index and reverse index in both loops (16), the
// pair value written once per pair (8 per entry) and read by the gather (16).
inline constexpr ByteModel pair_pass_2_bytes{108.0 + 28.0, 40.0};
// Both pair passes, the particle pass, two kicks (104), drift (48), the step-limit
// reduction (68) and the platen pass's kind test (4). Neighbour rebuilds are left out:
// they are rare (see the rebuild count) and measured on their own.
inline constexpr ByteModel full_step_bytes{124.0 + 280.0 + 136.0 + 104.0 + 48.0 + 68.0 + 4.0, 44.0};

}  // namespace sphfrac::bench
