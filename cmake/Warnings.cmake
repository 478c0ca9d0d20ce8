# Warning flags for sphfrac's own targets (not for Kokkos or other dependencies).
add_library(sphfrac_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sphfrac_warnings INTERFACE -Wall -Wextra -Wshadow)
  if(SPHFRAC_WERROR)
    target_compile_options(sphfrac_warnings INTERFACE -Werror)
  endif()
endif()
if(SPHFRAC_SANITIZE)
  # float-cast-overflow (an out-of-range double to integer conversion) is undefined
  # behaviour that GCC's "undefined" group leaves out. -fno-sanitize-recover=all: a UBSan
  # finding aborts the program, so it fails the test instead of only printing a line that
  # ctest would not notice.
  set(_sphfrac_sanitize_flags -fsanitize=address,undefined,float-cast-overflow
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(sphfrac_warnings INTERFACE ${_sphfrac_sanitize_flags})
  target_link_options(sphfrac_warnings INTERFACE -fsanitize=address,undefined)
  # The compiled part of an in-tree Kokkos (initialisation, allocation records, the OpenMP
  # thread pool) is instrumented too, like the Kokkos code sphfrac instantiates from its
  # headers; it costs about 3 s of a Debug build. An installed Kokkos is used as it is.
  foreach(_kokkos_library kokkoscore kokkoscontainers)
    if(TARGET ${_kokkos_library})
      target_compile_options(${_kokkos_library} PRIVATE ${_sphfrac_sanitize_flags})
    endif()
  endforeach()
endif()
