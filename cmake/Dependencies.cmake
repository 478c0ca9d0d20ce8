# Kokkos: a user's own install first (Kokkos 4.x/5.x from Spack or a module works
# unchanged); otherwise the patched Kokkos 3.4.01 source that cmake/fetch-kokkos.sh
# extracts from Debian's trilinos source package, built in-tree.
find_package(Kokkos 3.4 CONFIG QUIET)
if(Kokkos_FOUND)
  message(STATUS "sphfrac: using installed Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}")
else()
  if(NOT EXISTS "${SPHFRAC_KOKKOS_SOURCE}/CMakeLists.txt")
    message(FATAL_ERROR
      "sphfrac: no installed Kokkos found and no Kokkos source at SPHFRAC_KOKKOS_SOURCE="
      "${SPHFRAC_KOKKOS_SOURCE}. Run cmake/setup-deps.sh (or cmake/fetch-kokkos.sh) first.")
  endif()
  message(STATUS "sphfrac: building Kokkos in-tree from ${SPHFRAC_KOKKOS_SOURCE}")
  # Kokkos' own sources are not held to sphfrac's warning flags.
  add_subdirectory("${SPHFRAC_KOKKOS_SOURCE}" "${CMAKE_BINARY_DIR}/kokkos" EXCLUDE_FROM_ALL)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Eigen serves host code only (the crack analysis and test references, never a kernel):
# its headers as system headers (they trip -Wshadow/-Wextra under some compilers), in
# plain host mode under nvcc, without its __host__ __device__ annotations.
add_library(sphfrac_eigen INTERFACE)
target_link_libraries(sphfrac_eigen INTERFACE Eigen3::Eigen)
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(sphfrac_eigen SYSTEM INTERFACE ${_eigen_inc})
target_compile_definitions(sphfrac_eigen INTERFACE EIGEN_NO_CUDA)
# Debian installs the serial and the OpenMPI HDF5 side by side (libhdf5-dev,
# libhdf5-openmpi-dev), and the second switches the system hdf5.pc to itself: each build
# names the one it needs, parallel for the mpi preset, serial for every other.
set(HDF5_PREFER_PARALLEL ${SPHFRAC_MPI})
find_package(HDF5 REQUIRED COMPONENTS C)
if(SPHFRAC_MPI AND NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "sphfrac: SPHFRAC_MPI needs the parallel HDF5 (libhdf5-openmpi-dev: cmake/setup-deps.sh mpi); "
                      "found the serial one in ${HDF5_INCLUDE_DIRS}")
elseif(NOT SPHFRAC_MPI AND HDF5_IS_PARALLEL)
  message(FATAL_ERROR "sphfrac: a build without MPI needs the serial HDF5 (libhdf5-dev); found the parallel one in "
                      "${HDF5_INCLUDE_DIRS}")
endif()
message(STATUS "sphfrac: HDF5 ${HDF5_VERSION} from ${HDF5_INCLUDE_DIRS} (parallel: ${HDF5_IS_PARALLEL})")
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
if(SPHFRAC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# The mpi preset (SPHFRAC_MPI): OpenMPI and Zoltan from Debian (libopenmpi-dev,
# libtrilinos-zoltan-dev). Zoltan's CMake package lists the development links of the Scotch
# libraries, which Debian does not install with it (and sphfrac does not call Scotch), so
# the header and the library are looked up directly.
if(SPHFRAC_MPI)
  find_package(MPI REQUIRED COMPONENTS C CXX)
  find_path(SPHFRAC_ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
  find_library(SPHFRAC_ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
  add_library(sphfrac_mpi INTERFACE)
  target_include_directories(sphfrac_mpi SYSTEM INTERFACE ${SPHFRAC_ZOLTAN_INCLUDE_DIR})
  target_link_libraries(sphfrac_mpi INTERFACE MPI::MPI_CXX ${SPHFRAC_ZOLTAN_LIBRARY})
  target_compile_definitions(sphfrac_mpi INTERFACE SPHFRAC_MPI)
  # A site whose MPI is CUDA-aware lets MPI read and write the halo and migration buffers
  # in device memory (no copies through the host). Debian's OpenMPI is not: OFF.
  option(SPHFRAC_MPI_DEVICE_BUFFERS "MPI on device buffers (a CUDA-aware MPI); OFF stages through host memory" OFF)
  if(SPHFRAC_MPI_DEVICE_BUFFERS)
    target_compile_definitions(sphfrac_mpi INTERFACE SPHFRAC_MPI_DEVICE_BUFFERS)
  endif()
  message(STATUS "sphfrac: MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE}), Zoltan ${SPHFRAC_ZOLTAN_LIBRARY}")
endif()
