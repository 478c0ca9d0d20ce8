#!/usr/bin/env bash
# Runs sphfrac-bench on every backend this machine offers (Serial, OpenMP with 1 thread and
# with all cores, CUDA when build/cuda exists and nvidia-smi sees a GPU) and writes
# perf/RESULTS.md with side-by-side tables plus PNG plots in perf/plots/.
#   SIZES=10000,100000,1000000   particle counts of the 2-D block and specimen (the default)
#   SIZES_3D=10000,100000        particle counts of the 3-D block and prism (the default; empty: none)
#   BENCH_ARGS="--repeats 7"      extra sphfrac-bench arguments for every run
#   ROUNDS=3                      rounds of all runs, interleaved; the report keeps each
#                                 benchmark's fastest round (a shared machine drifts by tens of %)
# Raw JSON and logs go to perf/results/backends/. See perf/README.md.
set -euo pipefail

perf_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$perf_dir")"
sizes="${SIZES:-10000,100000,1000000}"
sizes_3d="${SIZES_3D-10000,100000}"
cores="$(nproc)"
results="$perf_dir/results/backends"
rounds="${ROUNDS:-3}"
python=/usr/bin/python3  # the system interpreter has matplotlib; a pyenv python3 may not
# On a shared machine pinned threads cannot move away from other work; override to pin.
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
read -r -a extra_args <<< "${BENCH_ARGS:-}"

cd "$root"
build_preset() {
  local preset="$1"
  [[ -f "build/$preset/CMakeCache.txt" ]] || cmake --preset "$preset"
  cmake --build --preset "$preset" --target sphfrac-bench
}
build_preset openmp
has_cuda=false
if [[ -d build/cuda ]] && command -v nvidia-smi > /dev/null && nvidia-smi -L > /dev/null 2>&1; then
  build_preset cuda
  has_cuda=true
fi

rm -rf "$results"
mkdir -p "$results"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
run_bench() {  # label binary backend [kokkos arguments]; uses $round
  local label="$1" binary="$2" backend="$3" name
  shift 3
  name="$label-round$round"
  echo "== $name"
  "$binary" --backend "$backend" --dimensions 2 --sizes "$sizes" --json "$results/$name.json" \
    "${extra_args[@]}" "$@" | tee "$results/$name.log"
  if [[ -n "$sizes_3d" ]]; then
    echo "== $name-3d"
    "$binary" --backend "$backend" --dimensions 3 --sizes "$sizes_3d" --json "$results/$name-3d.json" \
      "${extra_args[@]}" "$@" | tee "$results/$name-3d.log"
  fi
}
for ((round = 1; round <= rounds; ++round)); do
  run_bench serial build/openmp/bin/sphfrac-bench serial
  run_bench openmp-1 build/openmp/bin/sphfrac-bench openmp --kokkos-threads=1
  if (( cores > 1 )); then
    run_bench "openmp-$cores" build/openmp/bin/sphfrac-bench openmp --kokkos-threads="$cores"
  fi
  if $has_cuda; then
    run_bench cuda build/cuda/bin/sphfrac-bench cuda
  fi
done
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"

cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -1)"
gpu="none"
$has_cuda && gpu="$(nvidia-smi -L | head -1)"
busy_note="Machine load stayed below the core count"
if awk -v load="${load_after%% *}" -v cores="$cores" 'BEGIN { exit !(load > cores) }'; then
  busy_note="WARNING: load average above $cores cores: other work shared the CPUs, so multi-thread runs wait at every barrier and their numbers (and ratios) understate the hardware"
fi
"$python" "$perf_dir/plot_bench.py" --markdown "$perf_dir/RESULTS.md" --plots "$perf_dir/plots" \
  --note "Date: $(date -u '+%Y-%m-%d %H:%M UTC'); git $(git rev-parse --short HEAD 2>/dev/null || echo unknown) (plus uncommitted changes, if any)" \
  --note "CPU: $cpu, $cores cores; GPU: $gpu; OMP_PROC_BIND=$OMP_PROC_BIND" \
  --note "Sizes: $sizes (2-D), ${sizes_3d:-none} (3-D); $rounds rounds; load average (1, 5, 15 min) before: $load_before, after: $load_after" \
  --note "$busy_note" \
  --note "Raw data: perf/results/backends/*-round*.json and .log (also the rebuild counts and memory per particle)" \
  "$results"/*.json
echo "wrote $perf_dir/RESULTS.md and $perf_dir/plots/"
