#pragma once
// Marks a function callable on host and device without including Kokkos, so plain-C++
// headers shared with the Kokkos-free case reader can hold formulas the kernels call
// (what KOKKOS_INLINE_FUNCTION expands to under nvcc, and plain inline elsewhere).
#if defined(__CUDACC__) || defined(__HIPCC__)
#define SPHFRAC_HOST_DEVICE __host__ __device__ inline
#else
#define SPHFRAC_HOST_DEVICE inline
#endif
