#!/bin/bash
# Crack-record cost: sphfrac-bench of 2668395 (old-bench, before the records) and of the
# commit with them (new-bench), interleaved rounds, Serial, N = 1e5, one thread.
cp /work/main/build/openmp/bin/sphfrac-bench /tmp/bench/new-bench
cp /work/wt-old/build/openmp/bin/sphfrac-bench /tmp/bench/old-bench
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
for round in 1 2 3; do
  for v in old new; do
    /tmp/bench/$v-bench --sizes 100000 --backend serial --json /tmp/bench/$v-$round.json > /tmp/bench/$v-$round.log 2>&1
  done
done

