# Standalone libFuzzer build of the case-file reader: no Kokkos, clang only.
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build/fuzz
# tests/fuzz/run-fuzz.sh does this and runs the fuzzer.
cmake_minimum_required(VERSION 3.21)
project(sphfrac_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "sphfrac_fuzz: libFuzzer needs clang; configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 (got ${CMAKE_CXX_COMPILER_ID})")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(SPHFRAC_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The main build's warning flags (-Werror included); its sanitizer flags stay off, since
# libFuzzer needs its own -fsanitize=fuzzer set below.
set(SPHFRAC_WERROR ON)
set(SPHFRAC_SANITIZE OFF)
include("${SPHFRAC_ROOT}/cmake/Warnings.cmake")

# Found and linked as in cmake/Dependencies.cmake: Debian's libtomlplusplus.so, the parser
# sphfrac ships with. Not header-only: toml++ 3.3.0's parser compiled into this target
# with the sanitizers stops every run within seconds on its own bugs, which no change to
# sphfrac can fix: failed assertions on "[*" and "x=[}" and unreachable code reached on a
# bare U+0352 (cf. marzer/tomlplusplus#294, #295, #301; corpus/tomlpp330_*). Its inline
# accessors, which case_config.cpp calls, are still instrumented and keep their assertions.
find_package(tomlplusplus REQUIRED)

add_executable(fuzz_case_parser fuzz_case_parser.cpp "${SPHFRAC_ROOT}/driver/case_config.cpp")
# case_config.cpp reads the Kokkos-free kernels/core/vocabulary.hpp and
# kernels/material/drucker_prager_match.hpp.
target_include_directories(fuzz_case_parser PRIVATE "${SPHFRAC_ROOT}/driver" "${SPHFRAC_ROOT}/kernels")
# -O1 -g and no NDEBUG: fast enough to fuzz, readable stacks, assertions kept.
# -fno-sanitize-recover=all makes a UBSan finding a crash that libFuzzer saves.
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_compile_options(fuzz_case_parser PRIVATE ${_fuzz_flags} -O1 -g -fno-omit-frame-pointer)
target_link_options(fuzz_case_parser PRIVATE ${_fuzz_flags})
target_link_libraries(fuzz_case_parser PRIVATE tomlplusplus::tomlplusplus sphfrac_warnings)
