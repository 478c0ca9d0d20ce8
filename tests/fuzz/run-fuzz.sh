#!/usr/bin/env bash
# Builds the case-file fuzzer (tests/fuzz/CMakeLists.txt) into build/fuzz and runs it for
# the given number of seconds (default 60). Exits non-zero if libFuzzer found a crash, a
# sanitizer report, a leak, a timeout or an out-of-memory input, and prints where it is.
# Usage: tests/fuzz/run-fuzz.sh [seconds]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-60}
build=$root/build/fuzz

# clang-14 with its own runtime package (libFuzzer and the sanitizer runtimes), so the two
# versions always match; cmake, make and toml++ for a run without cmake/setup-deps.sh.
packages=(clang-14 libclang-rt-14-dev cmake make libtomlplusplus-dev)
"$root/cmake/install-packages.sh" run-fuzz "${packages[@]}"

cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j 2

# libFuzzer adds what it finds to its first corpus folder: fuzz a copy in build/fuzz, so
# tests/fuzz/corpus grows only by inputs chosen by hand. The shipped cases are seeds too.
corpus=$build/corpus
artifacts=$build/artifacts
mkdir -p "$corpus"
rm -rf "$artifacts"
mkdir -p "$artifacts"
cp "$root"/tests/fuzz/corpus/* "$root"/cases/*.toml "$corpus"/

# -timeout: seconds per input; a valid case parses in well under a millisecond, so an input
# near this is a hang. -rss_limit_mb also caps single allocations (malloc_limit_mb defaults
# to it): an input that makes the reader allocate gigabytes is a bug too.
status=0
"$build/fuzz_case_parser" "$corpus" \
  -dict="$root/tests/fuzz/toml.dict" \
  -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
  -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$artifacts/" || status=$?

if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts")" ]; then
  echo "run-fuzz: FAILED (libFuzzer exit status $status). Crashing input(s):"
  ls -l "$artifacts"
  echo "run-fuzz: reproduce with $build/fuzz_case_parser <file>"
  exit 1
fi
echo "run-fuzz: no crash in ${seconds} s; corpus $corpus has $(ls "$corpus" | wc -l) inputs"
