#pragma once
// The model choices a case makes, named once for the kernels and for the case reader
// (which has no Kokkos, so this header includes nothing).
namespace sphfrac {

enum class Plasticity { none, drucker_prager };
enum class DpIntegration { implicit_return, bui_explicit };  // implicit cone return or Bui's explicit form
enum class DruckerPragerCone { plane_strain, outer, inner };  // which Mohr-Coulomb match (R24 or a 3-D cone)
enum class Damage { none, grady_kipp };
enum class Coupling { spectral_split, benz_asphaug };        // how damage degrades the stress (R37)
enum class KernelKind { cubic_spline, wendland_c2 };
enum class Contact { frictionless, bonded };                // platen contact

// kappa: the support radius in units of h (physics.md 2.1); both kernels reach 2h. The
// kernels' `support` constants and the reader's platen-depth check take it from here.
constexpr double kernel_support_over_h(KernelKind kind) {
  switch (kind) {
    case KernelKind::cubic_spline: return 2.0;
    case KernelKind::wendland_c2: return 2.0;
  }
  return 0.0;
}

// The loading (platen) axis: y in 2-D and in 3-D, where the specimen's face is the x-y
// plane and its thickness runs along z (flaws are through-thickness along z); x in 1-D.
template <int Dim>
inline constexpr int loading_axis = Dim == 1 ? 0 : 1;

}  // namespace sphfrac
