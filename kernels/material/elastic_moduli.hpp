#pragma once
// Isotropic elastic moduli derived once from E and nu, in plain C++ (no Kokkos): the case
// reader checks its keys against the same G and c_l the solver uses.
#include <cmath>

#include "core/host_device.hpp"

namespace sphfrac {

struct ElasticModuli {
  double bulk_Pa = 0.0;   // K = E / (3 (1 - 2 nu))
  double shear_Pa = 0.0;  // G = E / (2 (1 + nu))
  double young_Pa = 0.0;
  double poisson = 0.0;

  static ElasticModuli from_young_poisson(double young_Pa, double poisson_ratio) {
    ElasticModuli m;
    m.young_Pa = young_Pa;
    m.poisson = poisson_ratio;
    m.bulk_Pa = young_Pa / (3.0 * (1.0 - 2.0 * poisson_ratio));
    m.shear_Pa = young_Pa / (2.0 * (1.0 + poisson_ratio));
    return m;
  }
  // P-wave modulus M = K + 4G/3 and the longitudinal speed c_l = sqrt(M / rho), used by
  // R35, R43, R46 and the reader's quasi-static platen-speed bound.
  SPHFRAC_HOST_DEVICE double p_wave_modulus() const { return bulk_Pa + 4.0 * shear_Pa / 3.0; }
  SPHFRAC_HOST_DEVICE double p_wave_speed(double density) const { return std::sqrt(p_wave_modulus() / density); }
};

}  // namespace sphfrac
