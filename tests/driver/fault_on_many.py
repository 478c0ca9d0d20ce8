#!/usr/bin/env python3
"""A numerical fault found by one process of many stops them all at the same step with one
message and a blowup.h5 of the whole state, the same as on one process.

A 2-process run of wong_flaw_45 at 2 mm writes a checkpoint at step 200; in a copy, the
solid particle with the largest x just above mid-height is given 10 km/s along x: it leaves
the specimen's grown box within a few hundred steps, on the process that owns the upper
right part, which finds the fault (RCB numbers its parts from the low side, so on many
processes that is not rank 0, which prints the message). The copy is continued on 1 and on 2 processes (and on 4 when given): each must
exit 3, print the fault (step, particle id) exactly once, and leave a blowup.h5 holding
every particle; the folders must be identical (same_outputs.py). A checkpoint whose last
row holds a negative density is refused at load on each process count (exit 2).
Usage: fault_on_many.py MPIEXEC SPHFRAC CASES_DIR WORK_DIR SAME_OUTPUTS RANKS..."""
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

from expectations import expect, finish

mpiexec, sphfrac, cases, work, same_outputs = sys.argv[1:6]
rank_counts = [int(r) for r in sys.argv[6:]] or [1, 2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def mpirun(ranks, *args):
    command = [mpiexec, "--oversubscribe", "--bind-to", "none", "-np", str(ranks), sphfrac, "run", *args,
               "--no-plots", "--kokkos-threads=1"]
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


first = os.path.join(work, "first_leg")
r = mpirun(2, os.path.join(cases, "wong_flaw_45.toml"), "-o", first, "--set", "specimen.particle_spacing_m=2e-3",
           "--set", "run.max_steps=200", "--set", "output.checkpoint_every_steps=200")
if r.returncode != 0:
    sys.exit(f"first leg: exit {r.returncode}: {r.stdout[-1500:]}")

corrupted = os.path.join(work, "checkpoint_with_a_runaway_particle.h5")
shutil.copy(os.path.join(first, "checkpoint_00000200.h5"), corrupted)
with h5py.File(corrupted, "r+") as f:
    particles = f["solver/particles"]
    x, kind, ids = particles["x"][()], particles["kind"][()], particles["id"][()]
    # Just above mid-height (away from the platens), on the right: in Zoltan's RCB the
    # upper, right part, away from rank 0, which must learn of the fault from its owner.
    solids = np.flatnonzero((kind == 0) & (x[:, 1] > 0.0) & (x[:, 1] < 0.01))
    runaway = int(solids[np.argmax(x[solids, 0])])
    v = particles["v"][()]
    v[runaway, 0] = 1.0e4
    particles["v"][...] = v
    runaway_id, count = int(ids[runaway]), len(ids)
print(f"particle id {runaway_id} at x = {x[runaway]} m given 10 km/s")

folders = []
for ranks in rank_counts:
    folder = os.path.join(work, f"np{ranks}")
    r = mpirun(ranks, "--restart", corrupted, "-o", folder, "--set", "run.max_steps=2000")
    label = f"{ranks} process(es)"
    expect(r.returncode == 3, f"{label}: exit {r.returncode}, expected 3: {r.stdout[-1500:]}")
    faults = re.findall(r"numerical fault at step (\d+) .*particle id (\d+)", r.stdout)
    expect(len(faults) == 1, f"{label}: {len(faults)} fault messages, expected one: {r.stdout[-1500:]}")
    expect("another process" not in r.stdout, f"{label}: a process that found nothing reported the fault")
    if faults:
        expect(int(faults[0][1]) == runaway_id, f"{label}: the fault names particle {faults[0][1]}, not {runaway_id}")
    blowup = os.path.join(folder, "blowup.h5")
    if expect(os.path.exists(blowup), f"{label}: no blowup.h5"):
        with h5py.File(blowup) as f:
            expect(np.array_equal(f["id"][()], np.arange(count)), f"{label}: blowup.h5 does not hold every particle")
            if faults:
                expect(int(f["step"][()].ravel()[0]) == int(faults[0][0]),
                       f"{label}: blowup.h5 at step {f['step'][()]}, the fault at {faults[0][0]}")
    with open(os.path.join(folder, "summary.json")) as f:
        expect(json.load(f)["stop_reason"] == "numerical fault", f"{label}: stop reason")
    folders.append(folder)
    print(f"{label}: exit {r.returncode}, {faults}")

# A negative density in the file's last row, which on many processes only the last one
# reads: every process count refuses the checkpoint at load alike (exit 2, one message
# naming the dataset and the particle, no output folder).
impossible = os.path.join(work, "checkpoint_with_a_negative_density.h5")
shutil.copy(os.path.join(first, "checkpoint_00000200.h5"), impossible)
with h5py.File(impossible, "r+") as f:
    rho = f["solver/particles/rho"][()]
    rho[-1] = -rho[-1]
    f["solver/particles/rho"][...] = rho
    last_id = int(f["solver/particles/id"][-1])
for ranks in rank_counts:
    folder = os.path.join(work, f"refused_np{ranks}")
    r = mpirun(ranks, "--restart", impossible, "-o", folder)
    label = f"negative density, {ranks} process(es)"
    expect(r.returncode == 2, f"{label}: exit {r.returncode}, expected 2: {r.stdout[-1500:]}")
    said = re.findall(r"solver/particles/rho holds -[0-9.e+]+ at particle id (\d+) \(row (\d+)\), "
                      r"which must be positive", r.stdout)
    expect(said == [(str(last_id), str(count - 1))], f"{label}: {said}, expected one message naming particle "
           f"{last_id} (row {count - 1}): {r.stdout[-1500:]}")
    expect(not os.path.exists(folder), f"{label}: the refused restart made its output folder")

r = subprocess.run([sys.executable, same_outputs, *folders], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   text=True)
print(r.stdout)
expect(r.returncode == 0, "the fault's outputs differ between process counts")
finish("fault_on_many")
