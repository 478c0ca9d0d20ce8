#!/usr/bin/env bash
# 1 process x 2 threads against 2 processes x 1 thread, sphfrac-bench (2-D, OpenMP), in
# interleaved rounds (this VM's speed drifts by 30-40 % over minutes). Writes
# np1x2-roundK.json and np2x1-roundK.json beside this script.
set -euo pipefail
cd "$(dirname "$0")/../../.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMP_PROC_BIND=false
out=perf/results/mpi
for round in 1 2 3; do
  for layout in "1 2" "2 1"; do
    read -r np threads <<< "$layout"
    mpirun --bind-to none -np "$np" build/mpi/bin/sphfrac-bench --backend openmp --dimensions 2 \
      --sizes 100000,1000000 --kokkos-threads="$threads" --json "$out/np${np}x${threads}-round${round}.json" \
      > "$out/np${np}x${threads}-round${round}.txt" 2>&1
  done
done
