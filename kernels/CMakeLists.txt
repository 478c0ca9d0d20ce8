# The Kokkos library: header templates on the execution space (one stage per file),
# plus the explicit instantiations for every backend this build contains.
add_library(sphfrac_kernels_headers INTERFACE)
target_include_directories(sphfrac_kernels_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphfrac_kernels_headers INTERFACE Kokkos::kokkos Eigen3::Eigen)
# Eigen's own headers trip -Wshadow/-Wextra under some compilers: treat them as system headers.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(sphfrac_kernels_headers SYSTEM INTERFACE ${_eigen_inc})
# Eigen serves host code only (driver set-up, test references): keep it in plain host
# mode under nvcc, without its __host__ __device__ annotations and CUDA code paths.
target_compile_definitions(sphfrac_kernels_headers INTERFACE EIGEN_NO_CUDA)
