#!/usr/bin/env python3
"""Checks that runs wrote the same outputs bit for bit: history.csv and cracks.json byte for
byte, summary.json key for key (except the wall time, the throughput, the backend, and the
thread, process, re-balancing and halo counts, and the partition's weighting and balance), and every dataset of every snapshot, of
peak.h5 and of blowup.h5 (if the reference has one), and the solver and peak states and the
history of the newest checkpoint exactly. Used for the same case on different backends,
thread counts and numbers of MPI processes.

  same_outputs.py REFERENCE_DIR OTHER_DIR...

Exits 1 and names what differs if anything does."""
import glob
import json
import os
import sys

import h5py
import numpy as np

# What depends on the machine or the number of processes, not on the physics.
RUN_SPECIFIC = {"wall_s", "particle_steps_per_s", "processes", "rebalances", "halo", "steps_this_run", "restarted_at_step",
                "backend", "threads", "work_weighted_partition", "owned_particles_per_process", "listed_pairs_per_process"}


def differences(reference, other):
    found = []
    for name in ("history.csv", "cracks.json"):
        with open(os.path.join(reference, name), "rb") as a, open(os.path.join(other, name), "rb") as b:
            if a.read() != b.read():
                found.append(name)
    with open(os.path.join(reference, "summary.json")) as a, open(os.path.join(other, "summary.json")) as b:
        ref, oth = json.load(a), json.load(b)
    found += [f"summary.json:{k}" for k in sorted(set(ref) | set(oth)) if k not in RUN_SPECIFIC and ref.get(k) != oth.get(k)]
    files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(reference, "snapshot_*.h5")))
    if os.path.exists(os.path.join(reference, "blowup.h5")):  # a run stopped by a numerical fault
        files.append("blowup.h5")
    if not files:
        found.append("no snapshot in " + reference)
    for name in files + ["peak.h5"]:
        path = os.path.join(other, name)
        if not os.path.exists(path):
            found.append(name + " missing")
            continue
        with h5py.File(os.path.join(reference, name), "r") as a, h5py.File(path, "r") as b:
            if set(a.keys()) != set(b.keys()):
                found.append(name + ": datasets differ")
            found += [f"{name}:{k}" for k in a.keys() if k in b and not np.array_equal(a[k][()], b[k][()])]
    # The newest checkpoint: the solver and peak states and the history (the case's overrides
    # and the snapshot list differ for a restarted run by design).
    checkpoints = sorted(glob.glob(os.path.join(reference, "checkpoint_*.h5")))
    if checkpoints:
        name = os.path.basename(checkpoints[-1])
        path = os.path.join(other, name)
        if not os.path.exists(path):
            found.append(name + " missing")
        else:
            a, b = datasets(checkpoints[-1]), datasets(path)
            compared = [k for k in a if k.split("/")[0] in ("solver", "peak", "history")]
            found += [f"{name}:{k}" for k in compared if k not in b or not np.array_equal(a[k], b[k])]
    return found


def datasets(path):
    """Every dataset of an HDF5 file by its path, groups included."""
    found = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: found.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return found


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    failed = False
    for other in sys.argv[2:]:
        found = differences(sys.argv[1], other)
        print(f"{sys.argv[1]} vs {other}: " + ("identical" if not found else "differ in " + ", ".join(found)))
        failed |= bool(found)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
