# Case parsing (no Kokkos) and the sphfrac executable.
add_library(sphfrac_case STATIC case_config.cpp)
target_include_directories(sphfrac_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# core/vocabulary.hpp (the choices shared with the kernels, in its public header) and
# material/drucker_prager_match.hpp: plain C++, no Kokkos.
target_include_directories(sphfrac_case PUBLIC ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(sphfrac_case PUBLIC tomlplusplus::tomlplusplus PRIVATE sphfrac_warnings)
# No Kokkos in it: under nvcc_wrapper (CUDA builds) compile it with the host compiler
# alone, since nvcc's front end (cudafe++, CUDA 13) mis-parses toml++'s generic lambdas.
if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper$")
  target_compile_options(sphfrac_case PRIVATE --host-only)
endif()

# Specimen building, the experiments (experiments/), crack analysis and output files: the
# driver's parts that tests use too.
# Every experiments/*.cpp is one: adding an experiment needs no line here.
file(GLOB _experiments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp)
add_library(sphfrac_driver_parts STATIC specimen.cpp refinement.cpp gradient_offsets.cpp model_setup.cpp outputs.cpp crack_analysis.cpp
            atomic_file.cpp hdf5_io.cpp checkpoint.cpp run_summary.cpp ${_experiments})
target_include_directories(sphfrac_driver_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphfrac_driver_parts PUBLIC sphfrac_case sphfrac_kernels_headers HDF5::HDF5
                      PRIVATE sphfrac_eigen sphfrac_warnings)
if(SPHFRAC_MPI)  # the collective snapshot writer (and parallel HDF5's header includes mpi.h)
  target_link_libraries(sphfrac_driver_parts PUBLIC sphfrac_mpi)
endif()

add_executable(sphfrac sphfrac.cpp run_case.cpp)
target_link_libraries(sphfrac PRIVATE sphfrac_driver_parts CLI11::CLI11 sphfrac_warnings)
target_compile_definitions(sphfrac PRIVATE
  SPHFRAC_VERSION="${PROJECT_VERSION}"
  SPHFRAC_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_results.py")
