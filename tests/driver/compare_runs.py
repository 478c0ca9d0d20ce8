#!/usr/bin/env python3
"""Runs the same three short cases with two sphfrac binaries and compares every result
exactly: the check that a refactor changed no arithmetic. Cases (about 15 s each binary
on 2 cores): the beta = 45 deg flaw at 2 mm (snapshots, checkpoints, to its post-peak
stop), the 40 mm Brazilian disc (3000 steps) and the 2a-30-30 flaw pair at 2 mm.
Compared: history.csv and cracks.json byte for byte, summary.json key by key (wall time
and speed excepted), every dataset of every snapshot and of peak.h5.
Usage: compare_runs.py [--tolerance REL] REFERENCE_SPHFRAC CANDIDATE_SPHFRAC WORK_DIR
Exit 0 when identical, 1 with the differences listed.
--tolerance REL: for a change that reorders sums (round-off only), compare the physics
instead, per case: the largest relative difference of every history column (relative to
the column's largest magnitude, with the step it occurs at), the peak stress and its step,
the crack counts, each crack's initiation step, point and angles in cracks.json, and the
largest relative difference of every snapshot's and checkpoint's datasets.
Passes when the peak step, the crack counts and the first cracks' initiation points are
unchanged and no history column differs by more than REL."""
import argparse
import csv
import glob
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--tolerance", type=float, help="compare within this relative difference instead of exactly")
parser.add_argument("reference")
parser.add_argument("candidate")
parser.add_argument("work")
options = parser.parse_args()
reference, candidate, work = options.reference, options.candidate, options.work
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



def read_history(folder):
    with open(os.path.join(folder, "history.csv")) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in row] for row in rows[1:]])


def read_json(folder, file):
    with open(os.path.join(folder, file)) as f:
        return json.load(f)


def relative(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def compare_within(name, a, b, tolerance):
    """Prints the per-case numbers; returns the reasons the case fails."""
    failures = []
    columns, ha = read_history(a)
    _, hb = read_history(b)
    rows = min(len(ha), len(hb))
    if len(ha) != len(hb):
        failures.append(f"{name}: history has {len(ha)} vs {len(hb)} rows")
    step_column = columns.index("step")
    print(f"{name}: {rows} history rows compared")
    for c, column in enumerate(columns):
        scale = np.max(np.abs(ha[:rows, c]))
        diff = np.abs(ha[:rows, c] - hb[:rows, c]) / (scale if scale > 0 else 1.0)
        worst = int(np.argmax(diff))
        print(f"  {column:28s} max rel diff {diff[worst]:.3e} (step {int(ha[worst, step_column])})")
        if diff[worst] > tolerance:
            failures.append(f"{name}: history {column} differs by {diff[worst]:.3e} > {tolerance:g}")
    sa, sb = read_json(a, "summary.json"), read_json(b, "summary.json")
    peak_row_a = int(np.argmax(np.abs(ha[:, columns.index("axial_stress_Pa")])))
    peak_row_b = int(np.argmax(np.abs(hb[:, columns.index("axial_stress_Pa")])))
    peak_a, peak_b = int(ha[peak_row_a, step_column]), int(hb[peak_row_b, step_column])
    print(f"  peak {sa['peak_axial_stress_Pa']:.9e} vs {sb['peak_axial_stress_Pa']:.9e} Pa "
          f"(rel {relative(sa['peak_axial_stress_Pa'], sb['peak_axial_stress_Pa']):.3e}), step {peak_a} vs {peak_b}")
    if peak_a != peak_b:
        failures.append(f"{name}: peak at step {peak_a} vs {peak_b}")
    if relative(sa["peak_axial_stress_Pa"], sb["peak_axial_stress_Pa"]) > tolerance:
        failures.append(f"{name}: peak stress differs beyond {tolerance:g}")
    print(f"  cracks {sa['cracks']} vs {sb['cracks']}")
    if sa["cracks"] != sb["cracks"]:
        failures.append(f"{name}: crack counts {sa['cracks']} vs {sb['cracks']}")
    for first in ("first_tensile_crack", "first_shear_crack"):
        fa, fb = sa.get(first), sb.get(first)
        if (fa is None) != (fb is None) or (fa and (fa["x_m"], fa["y_m"]) != (fb["x_m"], fb["y_m"])):
            failures.append(f"{name}: {first} initiates elsewhere")
    ca, cb = read_json(a, "cracks.json")["cracks"], read_json(b, "cracks.json")["cracks"]
    for k, (x, y) in enumerate(zip(ca, cb)):
        angles = ("angle_from_vertical_deg", "angle_from_flaw_deg", "angle_overall_from_vertical_deg")
        moved = "same point" if (x["x_m"], x["y_m"]) == (y["x_m"], y["y_m"]) else \
            f"({x['x_m']}, {x['y_m']}) vs ({y['x_m']}, {y['y_m']})"
        print(f"  crack {k} {x['type']}: step {x['step']} vs {y['step']}, {moved}, "
              + ", ".join(f"{key} {x[key]} vs {y[key]}" for key in angles))
    # Snapshots and checkpoints: each dataset's largest difference relative to its largest magnitude.
    for file in sorted(os.path.basename(f) for f in glob.glob(os.path.join(a, "*.h5"))):
        worst, where = 0.0, "all identical"
        with h5py.File(os.path.join(a, file)) as ha, h5py.File(os.path.join(b, file)) as hb:
            def visit(key, item):
                nonlocal worst, where
                if not isinstance(item, h5py.Dataset) or item.dtype.kind not in "fiu" or item.size == 0:
                    return
                x, y = item[()].astype(float), hb[key][()].astype(float)
                d = np.max(np.abs(x - y)) / max(np.max(np.abs(x)), 1e-300)
                if d > worst:
                    worst, where = d, key
            ha.visititems(visit)
        print(f"  {file:28s} max rel diff {worst:.3e} ({where})")
    return failures


differences = []
if options.tolerance is not None:
    for name in runs:
        differences += compare_within(name, *(os.path.join(work, label, name) for label in ("reference", "candidate")),
                                      options.tolerance)
    for d in differences:
        print("fails:", d)
    print(f"within {options.tolerance:g}" if not differences else f"{len(differences)} failures")
    sys.exit(1 if differences else 0)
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
