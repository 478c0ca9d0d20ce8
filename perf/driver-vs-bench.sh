#!/usr/bin/env bash
# The driver and the benchmark on the same case, back to back: the driver's
# particle_steps_per_s (summary.json of a STEPS-step run, set-up and history included)
# against sphfrac-bench's full_step_specimen at the case's own particle spacing.
#   CASE=cases/wong_flaw_45.toml STEPS=3000 BACKEND=openmp perf/driver-vs-bench.sh
# Writes perf/results/driver-vs-bench.json and prints the ratio.
set -euo pipefail
perf_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$perf_dir")"
case_file="${CASE:-cases/wong_flaw_45.toml}"
steps="${STEPS:-3000}"
backend="${BACKEND:-openmp}"
python=/usr/bin/python3
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
cd "$root"
cmake --build --preset openmp --target sphfrac sphfrac-bench > /dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

build/openmp/bin/sphfrac run "$case_file" -o "$work/run" --backend "$backend" --no-plots \
  --set "run.max_steps=$steps" > "$work/driver.log"
# The benchmark sizes the specimen by particle count: area / spacing^2 gives the case's spacing.
target="$("$python" - "$case_file" <<'PY'
import sys, tomllib
s = tomllib.load(open(sys.argv[1], "rb"))["specimen"]
area = s["width_m"] * s["height_m"] if s.get("shape", "rectangle") == "rectangle" else 3.141592653589793 * s["diameter_m"] ** 2 / 4
print(round(area / s.get("particle_spacing_m", 1e-3) ** 2))
PY
)"
build/openmp/bin/sphfrac-bench --backend "$backend" --case "$case_file" --sizes "$target" \
  --json "$work/bench.json" > "$work/bench.log"

mkdir -p "$perf_dir/results"
"$python" - "$work/run/summary.json" "$work/bench.json" "$perf_dir/results/driver-vs-bench.json" "$case_file" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
bench = next(r for r in json.load(open(sys.argv[2])) if r["benchmark"] == "full_step_specimen")
ratio = summary["particle_steps_per_s"] / bench["particle_steps_per_s"]
record = {"case": sys.argv[4], "backend": summary["backend"], "threads": summary["threads"],
          "driver_particles": summary["particles"], "bench_particles": bench["particles"],
          "driver_steps": summary["steps"], "driver_particle_steps_per_s": summary["particle_steps_per_s"],
          "bench_particle_steps_per_s": bench["particle_steps_per_s"], "driver_over_bench": ratio}
json.dump(record, open(sys.argv[3], "w"), indent=1)
print(f"driver {summary['particle_steps_per_s'] / 1e6:.3f} M particle-steps/s ({summary['particles']} particles, "
      f"{summary['steps']} steps) vs bench full_step_specimen {bench['particle_steps_per_s'] / 1e6:.3f} M "
      f"({bench['particles']} particles): driver / bench = {ratio:.3f}")
PY
