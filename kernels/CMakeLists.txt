# The Kokkos library: header templates on the execution space (one stage per file),
# instantiated by whatever includes them for the backends of the build.
add_library(sphfrac_kernels_headers INTERFACE)
target_include_directories(sphfrac_kernels_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphfrac_kernels_headers INTERFACE Kokkos::kokkos)
