#!/usr/bin/env bash
# perf/gpu-check.sh: one prepared check of the CUDA build on a GPU machine (no network).
#
#   perf/gpu-check.sh --bundle   on a machine WITH the Debian packages (libeigen3-dev,
#                                googletest, libtomlplusplus-dev, libcli11-dev,
#                                libhdf5-dev): copies what the build needs into .deps/bundle/
#   perf/gpu-check.sh            on the GPU machine, from the repository root (or anywhere):
#                                deps -> configure -> build -> ctest -> benchmark, with the
#                                time of every phase; results in ${OUT:-./gpu-check-out}
#
# Needs on the GPU machine: CMake >= 3.21, g++, nvcc in /usr/local/cuda, .deps/kokkos-src
# (carried along) and, for whatever of Eigen, GoogleTest, toml++, CLI11, HDF5 the machine
# lacks, .deps/bundle (carried along). Nothing is downloaded.
# Environment: OUT (results folder), JOBS (default: nproc), SPHFRAC_USE_BUNDLE=auto|all|none
# (auto: only for packages CMake cannot find), SPHFRAC_KOKKOS_ARCH (e.g. HOPPER90, if the
# Kokkos source knows it; Kokkos 3.4 does not, so the default AMPERE80 build embeds PTX that
# the driver JIT-compiles on Hopper), SPHFRAC_SKIP_TESTS=1, SPHFRAC_SKIP_BENCH=1.
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
BUNDLE=$ROOT/.deps/bundle
BUILD=$ROOT/build/cuda
SCRATCH=$ROOT/build/gpu-check
OUT=${OUT:-$ROOT/gpu-check-out}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 16)}
USE_BUNDLE=${SPHFRAC_USE_BUNDLE:-auto}
export PATH=/usr/local/cuda/bin:$PATH

# ----------------------------------------------------------------------------- bundle mode
version_file() {  # dir package version
  sed "s/@VERSION@/$3/" > "$1/$2ConfigVersion.cmake" <<'EOF'
set(PACKAGE_VERSION "@VERSION@")
if(PACKAGE_FIND_VERSION AND PACKAGE_VERSION VERSION_LESS PACKAGE_FIND_VERSION)
  set(PACKAGE_VERSION_COMPATIBLE FALSE)
else()
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
  if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
    set(PACKAGE_VERSION_EXACT TRUE)
  endif()
endif()
EOF
}

# Header-only package config: <Name>Config.cmake defining target TARGET on include/ (+ defs).
interface_config() {  # dir package target include_subdir compile_definitions
  cat > "$1/$2Config.cmake" <<EOF
# Written by perf/gpu-check.sh --bundle: header-only $2 from .deps/bundle.
get_filename_component(_bundle_prefix "\${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TARGET $3)
  add_library($3 INTERFACE IMPORTED)
  set_target_properties($3 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "\${_bundle_prefix}/include$4"
    INTERFACE_COMPILE_DEFINITIONS "$5")
endif()
set($2_FOUND TRUE)
EOF
}

make_bundle() {
  local t0=$SECONDS
  for need in /usr/include/eigen3/Eigen/Dense /usr/src/googletest/CMakeLists.txt \
              /usr/include/toml++/toml.h /usr/include/CLI/CLI.hpp /usr/include/hdf5/serial/hdf5.h \
              /usr/lib/x86_64-linux-gnu/hdf5/serial/libhdf5.so; do
    [ -e "$need" ] || { echo "gpu-check --bundle: $need missing on this machine" >&2; exit 2; }
  done
  rm -rf "$BUNDLE" "$ROOT/.deps/bundle-build/selftest"
  mkdir -p "$BUNDLE"

  # Eigen (headers; its own CMake config replaced by a minimal one, same target name).
  local v_eigen
  v_eigen=$(awk '/#define EIGEN_WORLD_VERSION/{w=$3} /#define EIGEN_MAJOR_VERSION/{a=$3}
                 /#define EIGEN_MINOR_VERSION/{i=$3} END{print w"."a"."i}' \
            /usr/include/eigen3/Eigen/src/Core/util/Macros.h)
  mkdir -p "$BUNDLE/eigen3/include/eigen3" "$BUNDLE/eigen3/lib/cmake/Eigen3"
  cp -r /usr/include/eigen3/Eigen /usr/include/eigen3/signature_of_eigen3_matrix_library \
        "$BUNDLE/eigen3/include/eigen3/"
  interface_config "$BUNDLE/eigen3/lib/cmake/Eigen3" Eigen3 Eigen3::Eigen /eigen3 ""
  version_file "$BUNDLE/eigen3/lib/cmake/Eigen3" Eigen3 "$v_eigen"

  # toml++: header-only mode (Debian's config links its shared library instead).
  local v_toml
  v_toml=$(awk '/#define TOML_LIB_MAJOR/{a=$3} /#define TOML_LIB_MINOR/{b=$3}
                /#define TOML_LIB_PATCH/{c=$3} END{print a"."b"."c}' /usr/include/toml++/impl/version.h)
  mkdir -p "$BUNDLE/tomlplusplus/include" "$BUNDLE/tomlplusplus/lib/cmake/tomlplusplus"
  cp -r /usr/include/toml++ "$BUNDLE/tomlplusplus/include/"
  interface_config "$BUNDLE/tomlplusplus/lib/cmake/tomlplusplus" tomlplusplus \
    tomlplusplus::tomlplusplus "" "TOML_HEADER_ONLY=1"
  version_file "$BUNDLE/tomlplusplus/lib/cmake/tomlplusplus" tomlplusplus "$v_toml"

  # CLI11 (header-only).
  local v_cli
  v_cli=$(sed -n 's/^#define CLI11_VERSION "\(.*\)"/\1/p' /usr/include/CLI/Version.hpp)
  mkdir -p "$BUNDLE/cli11/include" "$BUNDLE/cli11/lib/cmake/CLI11"
  cp -r /usr/include/CLI "$BUNDLE/cli11/include/"
  interface_config "$BUNDLE/cli11/lib/cmake/CLI11" CLI11 CLI11::CLI11 "" ""
  version_file "$BUNDLE/cli11/lib/cmake/CLI11" CLI11 "${v_cli:-2.0.0}"

  # GoogleTest as source (built on the target with its own compiler: no ABI surprises).
  mkdir -p "$BUNDLE/googletest-src"
  (cd /usr/src/googletest && tar cf - --exclude=test --exclude=samples --exclude=docs .) |
    (cd "$BUNDLE/googletest-src" && tar xf -)

  # HDF5 (C): headers, the shared library under its SONAME, and every library it pulls in
  # outside glibc (also under their SONAMEs). The .so link name is made on the target.
  local h5=/usr/lib/x86_64-linux-gnu/hdf5/serial/libhdf5.so soname
  mkdir -p "$BUNDLE/hdf5/include" "$BUNDLE/hdf5/lib"
  cp /usr/include/hdf5/serial/*.h "$BUNDLE/hdf5/include/"
  soname=$(objdump -p "$h5" | awk '/SONAME/{print $2}')
  cp -L "$h5" "$BUNDLE/hdf5/lib/$soname"
  echo "$soname" > "$BUNDLE/hdf5/SONAME"
  ldd "$h5" | awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' |
    grep -vE '^(libc|libm|libdl|libpthread|librt|libresolv|ld-linux[^ ]*)\.so' |
    while read -r name path; do cp -L "$path" "$BUNDLE/hdf5/lib/$name"; done
  sed -n 's/^#define H5_VERSION "\(.*\)"/\1/p' /usr/include/hdf5/serial/H5pubconf.h > "$BUNDLE/hdf5/VERSION"

  {
    echo "sphfrac dependency bundle made $(date -u +%Y-%m-%dT%H:%MZ) on $(. /etc/os-release; echo "$PRETTY_NAME")"
    echo "eigen3 $v_eigen; tomlplusplus $v_toml (header-only); cli11 ${v_cli:-?};" \
         "googletest $(sed -n 's/.*GOOGLETEST_VERSION \([0-9.]*\).*/\1/p' "$BUNDLE/googletest-src/CMakeLists.txt") (source);" \
         "hdf5 $(cat "$BUNDLE/hdf5/VERSION") (x86_64 shared, glibc $(ldd --version | head -1 | awk '{print $NF}'))"
    echo "libraries: $(ls "$BUNDLE/hdf5/lib" | tr '\n' ' ')"
  } > "$BUNDLE/MANIFEST.txt"
  cat "$BUNDLE/MANIFEST.txt"
  du -sh "$BUNDLE"/*
  echo "bundle size: $(du -sh "$BUNDLE" | cut -f1)"
  echo "bundle made in $((SECONDS - t0)) s: carry .deps/kokkos-src and .deps/bundle to the GPU machine"
  bundle_selftest
}

# Configures and builds a tiny program against the bundle alone (system prefixes ignored).
bundle_selftest() {
  local d=$ROOT/.deps/bundle-build/selftest
  rm -rf "$d"; mkdir -p "$d/src"
  cat > "$d/src/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.21)
project(bundle_selftest LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
message(STATUS "selftest: Eigen3 ${Eigen3_DIR}; toml++ ${tomlplusplus_DIR}; CLI11 ${CLI11_DIR}; GTest ${GTest_DIR}; HDF5 ${HDF5_C_LIBRARIES}")
add_executable(selftest main.cpp)
target_link_libraries(selftest PRIVATE Eigen3::Eigen HDF5::HDF5 tomlplusplus::tomlplusplus CLI11::CLI11 GTest::gtest)
EOF
  cat > "$d/src/main.cpp" <<'EOF'
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <toml++/toml.h>
#include <iostream>
int main() {
  unsigned maj, min, rel;
  H5get_libversion(&maj, &min, &rel);
  auto t = toml::parse("a = 2");
  Eigen::Matrix2d m = Eigen::Matrix2d::Identity() * t["a"].value_or(0.0);
  CLI::App app{"selftest"};
  std::cout << "selftest: HDF5 " << maj << "." << min << "." << rel << ", trace " << m.trace() << "\n";
  return m.trace() == 4.0 ? 0 : 1;
}
EOF
  build_gtest || return 1
  local saved=$USE_BUNDLE
  USE_BUNDLE=all
  dependency_args
  USE_BUNDLE=$saved
  # Hide the system's packages so that only the bundle can satisfy find_package (HDF5_ROOT
  # already restricts FindHDF5 to the bundle).
  if cmake -S "$d/src" -B "$d/build" -DCMAKE_BUILD_TYPE=Release "${DEP_ARGS[@]}" \
       "-DCMAKE_IGNORE_PREFIX_PATH=/usr;/usr/local" \
       > "$d/configure.log" 2>&1 &&
     cmake --build "$d/build" -j "$JOBS" > "$d/build.log" 2>&1 &&
     env -u LD_LIBRARY_PATH "$d/build/selftest"; then
    grep "selftest:" "$d/configure.log"
    echo "bundle selftest: OK (ldd: $(ldd "$d/build/selftest" | grep -c "$BUNDLE") libraries from the bundle)"
  else
    echo "bundle selftest: FAILED, see $d/configure.log and $d/build.log" >&2
    tail -n 20 "$d/configure.log" "$d/build.log" >&2
    return 1
  fi
}

# ------------------------------------------------------------------- dependency discovery
GTEST_PREFIX=$ROOT/.deps/bundle-build/gtest-prefix
build_gtest() {
  [ -f "$GTEST_PREFIX/lib/cmake/GTest/GTestConfig.cmake" ] && return 0
  [ -f "$BUNDLE/googletest-src/CMakeLists.txt" ] || { echo "no $BUNDLE/googletest-src" >&2; return 1; }
  local b=$ROOT/.deps/bundle-build/googletest
  cmake -S "$BUNDLE/googletest-src" -B "$b" -DCMAKE_BUILD_TYPE=Release -DBUILD_GMOCK=OFF \
        -DINSTALL_GTEST=ON -DCMAKE_INSTALL_PREFIX="$GTEST_PREFIX" -DCMAKE_INSTALL_LIBDIR=lib \
        -DCMAKE_POSITION_INDEPENDENT_CODE=ON > "$b.log" 2>&1 &&
    cmake --build "$b" -j "$JOBS" >> "$b.log" 2>&1 &&
    cmake --install "$b" >> "$b.log" 2>&1 ||
    { echo "building the bundled GoogleTest failed:" >&2; tail -20 "$b.log" >&2; return 1; }
}

# Which packages CMake finds without help (one quick configure of a probe project).
probe_system() {
  local d=$SCRATCH/probe
  rm -rf "$d"; mkdir -p "$d/src"
  cat > "$d/src/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.21)
project(probe LANGUAGES C CXX)
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(HDF5 QUIET COMPONENTS C)
find_package(tomlplusplus QUIET)
find_package(CLI11 QUIET)
find_package(GTest QUIET)
foreach(p Eigen3 HDF5 tomlplusplus CLI11 GTest)
  if(${p}_FOUND)
    message(STATUS "PROBE ${p} 1")
  else()
    message(STATUS "PROBE ${p} 0")
  endif()
endforeach()
EOF
  cmake -S "$d/src" -B "$d/build" > "$d/probe.log" 2>&1 || { cat "$d/probe.log"; return 1; }
  PROBE=$(sed -n 's/^-- PROBE //p' "$d/probe.log")
}

# Fills DEP_ARGS (CMake arguments) with bundle prefixes for the packages to take from it.
dependency_args() {
  DEP_ARGS=()
  local prefixes=() missing=() p found
  for p in Eigen3 HDF5 tomlplusplus CLI11 GTest; do
    found=0
    if [ "$USE_BUNDLE" = auto ]; then found=$(echo "$PROBE" | awk -v p="$p" '$1 == p {print $2}'); fi
    [ "$USE_BUNDLE" = none ] && found=1
    [ "$found" = 1 ] && continue
    missing+=("$p")
    case $p in
      Eigen3) prefixes+=("$BUNDLE/eigen3") ;;
      tomlplusplus) prefixes+=("$BUNDLE/tomlplusplus") ;;
      CLI11) prefixes+=("$BUNDLE/cli11") ;;
      GTest) build_gtest || return 1; prefixes+=("$GTEST_PREFIX") ;;
      HDF5)
        local lib=$BUNDLE/hdf5/lib
        [ -e "$lib/libhdf5.so" ] || ln -sf "$(cat "$BUNDLE/hdf5/SONAME")" "$lib/libhdf5.so"
        prefixes+=("$BUNDLE/hdf5")
        # Its own dependencies sit next to it: resolve them there at link and at run time.
        DEP_ARGS+=("-DHDF5_ROOT=$BUNDLE/hdf5" "-DHDF5_NO_FIND_PACKAGE_CONFIG_FILE=ON"
                   "-DCMAKE_EXE_LINKER_FLAGS=-Wl,-rpath-link,$lib -Wl,-rpath,$lib -Wl,--disable-new-dtags")
        ;;
    esac
  done
  for p in "${prefixes[@]}"; do [ -d "$p" ] || { echo "bundle piece $p missing (run perf/gpu-check.sh --bundle where the packages are installed)" >&2; return 1; }; done
  if [ ${#prefixes[@]} -gt 0 ]; then
    DEP_ARGS+=("-DCMAKE_PREFIX_PATH=$(IFS=';'; echo "${prefixes[*]}")")
  fi
  BUNDLED="${missing[*]:-}"
}

if [ "${1:-}" = "--bundle" ]; then
  make_bundle
  exit $?
fi
if [ $# -gt 0 ]; then
  sed -n '2,17p' "$0"; exit 2
fi

# ------------------------------------------------------------------------------ check mode
mkdir -p "$OUT" "$SCRATCH"
TIMINGS=$OUT/timings.txt
: > "$TIMINGS"
STATUS=0
T_ALL=$(date +%s.%N)
phase() {  # name rc start
  local dt
  dt=$(awk -v now="$(date +%s.%N)" -v t0="$3" 'BEGIN {print now - t0}')
  printf '%-22s %7.1f s  %s\n' "$1" "$dt" "$([ "$2" = 0 ] && echo ok || echo "FAILED (rc $2)")" | tee -a "$TIMINGS"
  if [ "$2" != 0 ] && [ "$STATUS" = 0 ]; then STATUS=$2; fi
}
finish() {
  phase total 0 "$T_ALL" > /dev/null
  echo "----- gpu-check summary (also in $OUT/timings.txt)"
  cat "$TIMINGS"
  exit "$STATUS"
}
echo "gpu-check: root $ROOT, results in $OUT, $JOBS jobs, bundle mode $USE_BUNDLE"

# Phase: machine.
t=$(date +%s.%N)
{ uname -a; nproc; free -g 2>/dev/null | head -2; cmake --version | head -1; g++ --version | head -1
  nvcc --version | tail -2; } > "$OUT/machine.txt" 2>&1
HAVE_GPU=0
if timeout 30 nvidia-smi -L > "$OUT/nvidia-smi.txt" 2>&1 && grep -q "^GPU " "$OUT/nvidia-smi.txt"; then
  HAVE_GPU=1
  timeout 30 nvidia-smi >> "$OUT/nvidia-smi.txt" 2>&1
fi
cat "$OUT/machine.txt"; echo "GPU: $([ $HAVE_GPU = 1 ] && head -1 "$OUT/nvidia-smi.txt" || echo "NONE FOUND (nvidia-smi: $(head -1 "$OUT/nvidia-smi.txt"))")"
[ -f .deps/kokkos-src/CMakeLists.txt ] && [ -x .deps/kokkos-src/bin/nvcc_wrapper ] && command -v nvcc > /dev/null
rc=$?
# A Kokkos source fetched before cmake/patches/kokkos-3.4.01-ptx-jit.patch existed would
# abort on Hopper (sm_80 PTX on a 9.0 device): apply the patch here if it is missing.
inst=.deps/kokkos-src/core/src/Cuda/Kokkos_Cuda_Instance.cpp
if [ $rc = 0 ] && [ -f cmake/patches/kokkos-3.4.01-ptx-jit.patch ] && ! grep -q "older compute capability" "$inst"; then
  echo "applying cmake/patches/kokkos-3.4.01-ptx-jit.patch to .deps/kokkos-src"
  patch -d .deps/kokkos-src -p1 --forward < cmake/patches/kokkos-3.4.01-ptx-jit.patch || rc=1
fi
phase machine $rc "$t"
[ "$STATUS" = 0 ] || { echo "need .deps/kokkos-src (with bin/nvcc_wrapper) and nvcc in /usr/local/cuda/bin"; finish; }

# Phase: dependencies (probe, bundled GoogleTest build if needed).
t=$(date +%s.%N)
PROBE=""
[ "$USE_BUNDLE" = auto ] && { probe_system || true; }
dependency_args
rc=$?
echo "dependencies: system has [$(echo "$PROBE" | awk '$2 == 1 {printf "%s ", $1}')]; from .deps/bundle: [${BUNDLED:-none}]"
phase deps $rc "$t"
[ $rc = 0 ] || finish

# Phase: configure. A build folder configured from another checkout path is thrown away.
t=$(date +%s.%N)
if [ -f "$BUILD/CMakeCache.txt" ] && ! grep -qx "CMAKE_HOME_DIRECTORY:INTERNAL=$ROOT" "$BUILD/CMakeCache.txt"; then
  echo "removing $BUILD (configured for another source folder)"; rm -rf "$BUILD"
fi
ARCH_ARGS=()
if [ -n "${SPHFRAC_KOKKOS_ARCH:-}" ] && [ "${SPHFRAC_KOKKOS_ARCH}" != AMPERE80 ]; then
  if grep -q "KOKKOS_ARCH_OPTION(${SPHFRAC_KOKKOS_ARCH} " .deps/kokkos-src/cmake/kokkos_arch.cmake; then
    ARCH_ARGS=(-DKokkos_ARCH_AMPERE80=OFF "-DKokkos_ARCH_${SPHFRAC_KOKKOS_ARCH}=ON")
  else
    echo "warning: this Kokkos has no ARCH ${SPHFRAC_KOKKOS_ARCH}; keeping AMPERE80 (sm_80 + PTX, JIT on newer GPUs)"
  fi
fi
timeout 240 cmake --preset cuda "${DEP_ARGS[@]}" "${ARCH_ARGS[@]}" > "$OUT/configure.log" 2>&1
rc=$?
grep -E "Kokkos Devices|Architectures|^--  [A-Z]|Found HDF5|Found GTest|sphfrac:" "$OUT/configure.log"
[ $rc = 0 ] || tail -30 "$OUT/configure.log"
phase configure $rc "$t"
[ $rc = 0 ] || finish

# Phase: build (Kokkos first, alone on all cores, then sphfrac's targets).
t=$(date +%s.%N)
timeout 420 cmake --build --preset cuda -j "$JOBS" > "$OUT/build.log" 2>&1
rc=$?
grep -nE "error|warning" "$OUT/build.log" | grep -v "^.*Kokkos_.*warning" | head -40
[ $rc = 0 ] || tail -40 "$OUT/build.log"
[ $rc = 124 ] && echo "build: timed out after 420 s"
phase build $rc "$t"
[ $rc = 0 ] || finish
echo "binaries: $(ls "$BUILD/bin" | tr '\n' ' ')"

export CUDA_CACHE_MAXSIZE=4294967296   # keep the JIT'd PTX of every test binary cached
export OMP_PROC_BIND=false
if [ $HAVE_GPU = 0 ]; then
  echo "NO CUDA DEVICE: the build is complete, but every test program and the benchmark"
  echo "initialise Kokkos::Cuda and must fail here; one probe shows the error, the rest is skipped."
  t=$(date +%s.%N)
  timeout 60 "$BUILD/bin/sphfrac" info > "$OUT/sphfrac-info.txt" 2>&1
  rc=$?
  head -20 "$OUT/sphfrac-info.txt"
  phase "probe (no GPU)" $((rc == 0 ? 0 : 3)) "$t"
  finish
fi

# Phase: tests.
if [ -z "${SPHFRAC_SKIP_TESTS:-}" ]; then
  t=$(date +%s.%N)
  OMP_NUM_THREADS=2 timeout 300 ctest --preset cuda -j 8 --timeout 150 --output-log "$OUT/ctest.log" \
    > "$OUT/ctest-console.log" 2>&1
  rc=$?
  [ $rc = 124 ] && echo "ctest: timed out after 300 s"
  grep -E "tests passed|tests failed|\*\*\*|Failed|Timeout" "$OUT/ctest-console.log" | head -40
  cp "$BUILD/Testing/Temporary/LastTest.log" "$OUT/LastTest.log" 2>/dev/null
  phase ctest $rc "$t"
fi

# Phase: benchmark, CUDA against OpenMP on all cores.
if [ -z "${SPHFRAC_SKIP_BENCH:-}" ]; then
  timeout 60 "$BUILD/bin/sphfrac" info > "$OUT/sphfrac-info.txt" 2>&1
  cat "$OUT/sphfrac-info.txt"
  for backend in cuda openmp; do
    t=$(date +%s.%N)
    if [ -x "$BUILD/bin/sphfrac-bench" ]; then
      OMP_NUM_THREADS=$(nproc) OMP_PROC_BIND=spread OMP_PLACES=threads timeout 150 \
        "$BUILD/bin/sphfrac-bench" --quick --backend "$backend" --json "$OUT/bench-$backend.json" \
        > "$OUT/bench-$backend.log" 2>&1
      rc=$?
      tail -5 "$OUT/bench-$backend.log"
    else
      run=$SCRATCH/wong45-$backend
      rm -rf "$run"
      OMP_NUM_THREADS=$(nproc) OMP_PROC_BIND=spread OMP_PLACES=threads timeout 150 \
        "$BUILD/bin/sphfrac" run cases/wong_flaw_45.toml -o "$run" --backend "$backend" \
        --set run.max_steps=2000 --no-plots > "$OUT/wong45-$backend.log" 2>&1
      rc=$?
      mkdir -p "$OUT/wong45-$backend"
      cp "$run"/*.json "$run"/*.csv "$OUT/wong45-$backend/" 2>/dev/null
      tail -3 "$OUT/wong45-$backend.log"
      [ -f "$run/summary.json" ] && echo "$backend: $(grep -oE '"(wall_s|particle_steps_per_s|steps)": [^,}]*' "$run/summary.json" | tr '\n' ' ')"
    fi
    [ $rc = 124 ] && echo "$backend benchmark: timed out after 150 s"
    phase "bench $backend" $rc "$t"
  done
fi
finish
