#pragma once
// Estimated DRAM traffic of each benchmark (perf/README.md, "Byte model"): every particle
// field a kernel touches is counted once per particle (a neighbour's fields are assumed to
// come from cache, the best case for a cell-ordered list) plus the 4-byte neighbour index
// of every pair. Write-allocate traffic is not counted, as in STREAM. The field sizes come
// from the particle registry's extents, so each model holds in 2-D and 3-D.
#include "core/particles.hpp"
#include "stages/pair_kernels.hpp"

namespace sphfrac::bench {

struct ByteModel {
  double per_particle;
  double per_pair;
  double bytes(double particles, double pairs) const { return per_particle * particles + per_pair * pairs; }
};

// Bytes of one particle's row of a field kind in Dim dimensions.
template <int Dim>
struct FieldBytes {
  static constexpr double scalar = 8.0;                                 // rho, h, mass, volume, ...
  static constexpr double vector = 8.0 * Dim;                           // x, v, a
  static constexpr double tensor = 8.0 * Dim * Dim;                     // grad_v
  static constexpr double stress = 8.0 * stress_components<Dim>;        // stored stress
  static constexpr double momentum_row = 8.0 * pair_term_count<Dim>;    // pair_terms
  static constexpr double pair_force = 8.0 * Dim;                       // F_ab of one pair
};

// a, b, c: three doubles per element.
inline constexpr ByteModel stream_triad_bytes{24.0, 0.0};

template <int Dim>
struct ByteModels {
  using F = FieldBytes<Dim>;
  // Reads x and offsets (4), writes one double.
  static constexpr ByteModel gather_only{F::vector + 4.0 + 8.0, 4.0};
  // h and one bounds reduction per axis (each reads x); binning (x read, cell index, cell
  // order and ids); two candidate passes reading x, h, the cell order and ids and writing
  // counts / offsets; the copy of x at build. Writes each index.
  static constexpr ByteModel neighbor_build{(Dim * F::vector + 8.0) + (F::vector + 20.0) + 2.0 * (F::vector + 20.0) +
                                                2.0 * F::vector,
                                            4.0};
  // Where the kernel values are evaluated once (kernel_values_once): the pair kernel pass
  // reads x, h and offsets and writes W and (dW/dr)/r once per pair (8 per entry), and the
  // pair loop reads each entry's kernel values (16), with index and reverse index per entry
  // in both loops (16). Elsewhere the pair loop reads h and each entry's index only. Always:
  // the volume pass reads mass, rho and writes volume (24); the pair loop reads x, v,
  // volume, rho and offsets and writes grad_v and drho.
  static constexpr bool once = kernel_values_once<Dim>;
  static constexpr ByteModel pair_pass_1{(once ? F::vector + 8.0 + 4.0 : 8.0) + 24.0 +
                                             (2.0 * F::vector + 16.0 + 4.0 + F::tensor + 8.0),
                                         once ? 16.0 + 8.0 + 16.0 : 4.0};
  // Reads the material state (stress + 44), kind, rho, drho, h (28), grad_v and the two
  // crack steps (16); writes the state (stress, kappa, damage root, active flaws), rho and
  // the pair-term row. The same for every material model.
  static constexpr ByteModel particle_pass{(F::stress + 44.0) + 28.0 + F::tensor + 16.0 + (F::stress + 32.0) +
                                               F::momentum_row,
                                           0.0};
  // Pair loop: reads x, v, h, the pair-term row and offsets. Gather: reads mass and offsets
  // (12), writes a. Per entry: index and reverse index in both loops (16), the kernel
  // values read (where once) and the pair force written once per pair, the pair force read
  // by the gather.
  static constexpr ByteModel pair_pass_2{(2.0 * F::vector + 8.0 + F::momentum_row + 4.0) + (12.0 + F::vector),
                                         16.0 + 0.5 * ((once ? 16.0 : 0.0) + F::pair_force) + F::pair_force};
  // Both pair passes, the particle pass, two kicks (kind, a, v read, v written), the drift
  // (x, v read, x written), the step-limit reduction (kind, v, a, x, x at build) and the
  // platen pass's kind test (4). Neighbour rebuilds are left out: they are rare (see the
  // rebuild count) and measured on their own.
  static constexpr ByteModel full_step{pair_pass_1.per_particle + particle_pass.per_particle +
                                           pair_pass_2.per_particle + 2.0 * (4.0 + 3.0 * F::vector) +
                                           3.0 * F::vector + (4.0 + 4.0 * F::vector) + 4.0,
                                       pair_pass_1.per_pair + pair_pass_2.per_pair};
};

// The 2-D totals perf/README.md's table lists.
static_assert(ByteModels<2>::gather_only.per_particle == 28.0 && ByteModels<2>::neighbor_build.per_particle == 180.0 &&
              ByteModels<2>::pair_pass_1.per_particle == 144.0 && ByteModels<2>::pair_pass_1.per_pair == 40.0 &&
              ByteModels<2>::particle_pass.per_particle == 280.0 && ByteModels<2>::pair_pass_2.per_particle == 136.0 &&
              ByteModels<2>::pair_pass_2.per_pair == 48.0 && ByteModels<2>::full_step.per_particle == 784.0 &&
              ByteModels<2>::full_step.per_pair == 88.0);

}  // namespace sphfrac::bench
