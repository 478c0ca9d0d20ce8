#pragma once
// The execution spaces every typed test runs on: all backends this build contains.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

namespace sphfrac::testing {

#if defined(KOKKOS_ENABLE_CUDA) && defined(KOKKOS_ENABLE_OPENMP) && defined(KOKKOS_ENABLE_SERIAL)
using Backends = ::testing::Types<Kokkos::Serial, Kokkos::OpenMP, Kokkos::Cuda>;
#elif defined(KOKKOS_ENABLE_CUDA) && defined(KOKKOS_ENABLE_SERIAL)
using Backends = ::testing::Types<Kokkos::Serial, Kokkos::Cuda>;
#elif defined(KOKKOS_ENABLE_OPENMP) && defined(KOKKOS_ENABLE_SERIAL)
using Backends = ::testing::Types<Kokkos::Serial, Kokkos::OpenMP>;
#elif defined(KOKKOS_ENABLE_SERIAL)
using Backends = ::testing::Types<Kokkos::Serial>;
#else
using Backends = ::testing::Types<Kokkos::DefaultExecutionSpace>;
#endif

// Names the backend in the test name, e.g. "DruckerPrager/OpenMP.ReturnMapping".
struct BackendName {
  template <class T>
  static std::string GetName(int) {
    return T::name();
  }
};

}  // namespace sphfrac::testing
