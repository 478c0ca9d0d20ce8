#!/usr/bin/env python3
"""Runs the same three short cases with two sphfrac binaries and compares every result
exactly: the check that a refactor changed no arithmetic. Cases (about 15 s each binary
on 2 cores): the beta = 45 deg flaw at 2 mm (snapshots, checkpoints, to its post-peak
stop), the 40 mm Brazilian disc (3000 steps) and the 2a-30-30 flaw pair at 2 mm.
Compared: history.csv and cracks.json byte for byte, summary.json key by key (wall time
and speed excepted), every dataset of every snapshot and of peak.h5.
Usage: compare_runs.py REFERENCE_SPHFRAC CANDIDATE_SPHFRAC WORK_DIR
Exit 0 when identical, 1 with the differences listed."""
import glob
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

reference, candidate, work = sys.argv[1:4]
cases_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
runs = {
    "beta45": ("wong_flaw_45.toml", ["specimen.particle_spacing_m=2e-3", "output.snapshot_every_steps=2000",
                                     "output.checkpoint_every_steps=3000"]),
    "disc": ("brazilian_disc_40.toml", ["run.max_steps=3000", "output.snapshot_every_steps=1500"]),
    "twoflaw": ("wong_two_flaw_2a_30_30.toml", ["specimen.particle_spacing_m=2e-3"]),
}
shutil.rmtree(work, ignore_errors=True)
env = dict(os.environ, OMP_PROC_BIND="false")
for label, binary in (("reference", reference), ("candidate", candidate)):
    for name, (case, overrides) in runs.items():
        args = [binary, "run", os.path.join(cases_dir, case), "-o", os.path.join(work, label, name), "--no-plots"]
        for o in overrides:
            args += ["--set", o]
        r = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        if r.returncode != 0:
            sys.exit(f"{label} {name}: exit {r.returncode}: {r.stdout[-800:]}")

differences = []
for name in runs:
    a, b = (os.path.join(work, label, name) for label in ("reference", "candidate"))
    for file in ("history.csv", "cracks.json"):
        with open(os.path.join(a, file)) as fa, open(os.path.join(b, file)) as fb:
            if fa.read() != fb.read():
                differences.append(f"{name}/{file}")
    with open(os.path.join(a, "summary.json")) as fa, open(os.path.join(b, "summary.json")) as fb:
        sa, sb = json.load(fa), json.load(fb)
    for key in sorted(set(sa) | set(sb)):
        if key not in ("wall_s", "particle_steps_per_s") and sa.get(key) != sb.get(key):
            differences.append(f"{name}/summary.json {key}: {sa.get(key)} vs {sb.get(key)}")
    files = sorted(os.path.basename(f) for f in glob.glob(os.path.join(a, "snapshot_*.h5"))) + ["peak.h5"]
    for file in files:
        if not os.path.exists(os.path.join(b, file)):
            differences.append(f"{name}/{file} missing")
            continue
        with h5py.File(os.path.join(a, file)) as ha, h5py.File(os.path.join(b, file)) as hb:
            for key in sorted(set(ha) | set(hb)):
                if key not in ha or key not in hb or not np.array_equal(ha[key][()], hb[key][()]):
                    differences.append(f"{name}/{file}:{key}")
for d in differences:
    print("differs:", d)
print("identical" if not differences else f"{len(differences)} differences")
sys.exit(1 if differences else 0)
