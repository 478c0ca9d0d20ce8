cmake_minimum_required(VERSION 3.21)
project(sphfrac VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SPHFRAC_WERROR "Treat warnings in sphfrac's own code as errors" ON)
option(SPHFRAC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SPHFRAC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPHFRAC_MPI "Build the MPI domain (OpenMPI + Zoltan) and its rank-count tests" OFF)
set(SPHFRAC_KOKKOS_SOURCE "${PROJECT_SOURCE_DIR}/.deps/kokkos-src" CACHE PATH
    "Kokkos source tree used when no installed Kokkos is found (cmake/fetch-kokkos.sh fills it)")

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(kernels)
add_subdirectory(driver)
add_subdirectory(perf)
if(SPHFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
