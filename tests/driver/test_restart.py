#!/usr/bin/env python3
"""Checkpoint and restart end to end, on the flawed gypsum specimen with the full model.

1. A run continued from a periodic checkpoint writes the same history, final snapshot,
   peak state and cracks as the uninterrupted run: bit for bit on Serial, to 1e-12
   relative on OpenMP (the kernels are deterministic, so in practice also bitwise).
   A Serial checkpoint continued on OpenMP gives the Serial result too.
2. SIGTERM writes a final checkpoint from which the run finishes as if never stopped.
3. SIGKILL at random moments leaves a folder whose every file opens, and the newest
   checkpoint in it finishes the run as if never killed.
4. A format-4 checkpoint (the tag rewritten, gradient_offset, which format 5 added, removed
   and the record laid out as before format 6, by h5py) restarts and finishes the run as the
   uninterrupted one.
5. A checkpoint edited to hold a negative density, a zero h, a NaN, an infinite stress, an
   unknown particle kind or a zero time step is refused at load (exit 2, naming it).
Usage: test_restart.py SPHFRAC CASES_DIR WORK_DIR [--steps N] [BACKEND ...]
(--steps: the run's length, 1200 by default, checkpoints every quarter of it; the
sanitiser build passes 400. The platen speed scales as 1/steps^2: a short run lies mostly
in the loading ramp, where the displacement grows as speed x time^2, so both lengths end
at a similar load, with damage.)"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from expectations import expect, finish
from output_files import checkpoints, every_file_opens, wait_for_checkpoint

sphfrac, cases, work = sys.argv[1:4]
options = sys.argv[4:]
STEPS = 1200
if options[:1] == ["--steps"]:
    STEPS, options = int(options[1]), options[2:]
EVERY = STEPS // 4
backends = options or ["serial", "openmp"]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
case = os.path.join(cases, "wong_flaw_45.toml")
settings = ["--no-plots", "--set", "specimen.particle_spacing_m=0.002", "--set", f"loading.platen_speed_m_s={0.5 * (1200 / STEPS) ** 2}",
            "--set", f"output.checkpoint_every_steps={EVERY}", "--set", f"output.snapshot_every_steps={STEPS // 5}",
            "--set", "output.history_every_steps=20"]


def run(*args):
    r = subprocess.run([sphfrac, "run", *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    expect(r.returncode == 0, f"{' '.join(args)}: exit {r.returncode}: {r.stdout[-800:]}")
    return r


def datasets(f):
    found = {}
    f.visititems(lambda name, obj: found.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return found


def largest_relative_difference(a_path, b_path):
    """Over every dataset of two HDF5 files (groups included): max |a - b| / max(|a|, |b|),
    0 where both are 0; text must be equal."""
    worst, where = 0.0, None
    with h5py.File(a_path) as fa, h5py.File(b_path) as fb:
        a, b = datasets(fa), datasets(fb)
    expect(set(a) == set(b), f"{b_path}: datasets {sorted(b)} differ from {sorted(a)}")
    for name in sorted(set(a) & set(b)):
        x, y = np.asarray(a[name]), np.asarray(b[name])
        if x.shape != y.shape:
            return np.inf, name
        if x.dtype.kind not in "fiu":
            if not np.array_equal(x, y):
                return np.inf, name
            continue
        x, y = x.astype(float), y.astype(float)
        scale = np.maximum(np.abs(x), np.abs(y))
        d = np.where(scale > 0, np.abs(x - y) / np.where(scale > 0, scale, 1), 0.0)
        if d.size and d.max() > worst:
            worst, where = float(d.max()), name
    return worst, where


def same_run(reference, folder, label, tolerance):
    """The continued run in folder must reproduce the uninterrupted one in reference."""
    final = f"snapshot_{STEPS:08d}.h5"
    for name in (final, "peak.h5"):
        diff, field = largest_relative_difference(os.path.join(reference, name), os.path.join(folder, name))
        expect(diff <= tolerance, f"{label}: {name} differs by {diff:.3g} (relative) in {field}")
    for name in ("history.csv", "cracks.json"):
        with open(os.path.join(reference, name)) as a, open(os.path.join(folder, name)) as b:
            expect(a.read() == b.read(), f"{label}: {name} differs")
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    expect(summary["steps"] == STEPS, f"{label}: {summary['steps']} steps, expected {STEPS}")


# 1. Uninterrupted runs, and runs continued from their first periodic checkpoint.
reference = {}
for backend in backends:
    reference[backend] = os.path.join(work, f"uninterrupted_{backend}")
    run(case, "-o", reference[backend], "--backend", backend, *settings, "--set", f"run.max_steps={STEPS}")
    kept = checkpoints(reference[backend])
    expect(kept == [f"checkpoint_{s:08d}.h5" for s in (STEPS - EVERY, STEPS)], f"{backend}: kept {kept}")
    first_leg = os.path.join(work, f"first_leg_{backend}")
    run(case, "-o", first_leg, "--backend", backend, *settings, "--set", f"run.max_steps={EVERY + 100}")
    run("--restart", os.path.join(first_leg, f"checkpoint_{EVERY:08d}.h5"), "--backend", backend, "--no-plots",
        "--set", f"run.max_steps={STEPS}")
    same_run(reference[backend], first_leg, f"{backend} restart", 0.0 if backend == "serial" else 1e-12)

if "serial" in backends and "openmp" in backends:
    # The same case on Serial, OpenMP with 1 thread and OpenMP with all threads: the same
    # flaws and, after STEPS steps, the same state (every field of the final checkpoint).
    one_thread = os.path.join(work, "openmp_one_thread")
    run(case, "-o", one_thread, "--backend", "openmp", "--kokkos-threads=1", *settings, "--set", f"run.max_steps={STEPS}")
    final_checkpoint = f"checkpoint_{STEPS:08d}.h5"
    for other in (reference["openmp"], one_thread):
        diff, field = largest_relative_difference(os.path.join(reference["serial"], final_checkpoint),
                                                  os.path.join(other, final_checkpoint))
        expect(diff <= 1e-12, f"{other}: final state differs from Serial by {diff:.3g} in {field}")
    with h5py.File(os.path.join(reference["serial"], final_checkpoint)) as f:
        expect(f["solver/particles/flaw_count"][()].sum() > 0, "the determinism case has no flaws")
        expect((f["solver/particles/damage_root"][()] > 0).any(), "the determinism case has no damage")

    moved = os.path.join(work, "serial_checkpoint_on_openmp")
    run("--restart", os.path.join(reference["serial"], f"checkpoint_{STEPS - EVERY:08d}.h5"), "-o", moved,
        "--backend", "openmp", "--no-plots", "--set", f"run.max_steps={STEPS}")
    same_run(reference["serial"], moved, "serial checkpoint continued on openmp", 1e-12)
    # The source folder holds snapshots from before the checkpoint; the new folder's XDMF
    # must list only the ones written there.
    listed = {item.text.split(":")[0] for item in ET.parse(os.path.join(moved, "particles.xdmf")).iter("DataItem")}
    earlier = {f"snapshot_{s:08d}.h5" for s in range(STEPS // 5, STEPS - EVERY + 1, STEPS // 5)}
    expect(earlier <= set(os.listdir(reference["serial"])), f"the uninterrupted run lacks snapshots {sorted(earlier)}")
    expect(listed and not listed & earlier, f"XDMF in a new folder lists {sorted(listed & earlier)}, written elsewhere")

backend = backends[-1]
command = [sphfrac, "run", case, "--backend", backend, *settings, "--set", f"run.max_steps={STEPS}"]

# 2. SIGTERM after the first checkpoint: exit 4 and a final checkpoint, at the step the run
# stopped, that finishes the run. The signal may land on a periodic checkpoint's step, so the
# check is that the newest checkpoint is the stopping step, not that it is off the period.
folder = os.path.join(work, "sigterm")
p = subprocess.Popen(command + ["-o", folder], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
if expect(wait_for_checkpoint(p, folder), "SIGTERM: the run ended before its first checkpoint"):
    p.send_signal(signal.SIGTERM)
p.wait(timeout=300)
expect(p.returncode == 4, f"SIGTERM: exit {p.returncode}, expected 4")
with open(os.path.join(folder, "summary.json")) as f:
    interrupted = json.load(f)
expect(interrupted["stop_reason"] == "interrupted by SIGTERM", f"SIGTERM: stop reason {interrupted['stop_reason']}")
last = checkpoints(folder)[-1]
expect(int(last[11:19]) == interrupted["steps"] >= EVERY,
       f"SIGTERM: newest checkpoint {last}, but the run stopped at step {interrupted['steps']}")
every_file_opens(folder, "SIGTERM")
run("--restart", os.path.join(folder, last), "--no-plots")
same_run(reference[backend], folder, "SIGTERM restart", 1e-12)

# 3. SIGKILL at random moments after the first checkpoint.
rng = random.Random(20261213)
for attempt in range(3):
    folder = os.path.join(work, f"sigkill_{attempt}")
    p = subprocess.Popen(command + ["-o", folder], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    if not expect(wait_for_checkpoint(p, folder), f"SIGKILL {attempt}: the run ended before its first checkpoint"):
        continue
    time.sleep(rng.uniform(0.0, 0.8))
    p.send_signal(signal.SIGKILL)
    p.wait(timeout=60)
    label = f"SIGKILL {attempt} (exit {p.returncode})"
    every_file_opens(folder, label)
    run("--restart", os.path.join(folder, checkpoints(folder)[-1]), "--no-plots")
    same_run(reference[backend], folder, f"{label} restart", 1e-12)

# 4. Format 4 lacks gradient_offset (format 5: the refinement interfaces, RF1). A run without
# refinement holds 0 in it, the value the reader gives a field its file lacks. (Format 3 also
# lacks softening_onset, which this case's nonlocal onset sets, so it would not finish the same.)
# Before format 6 the history named no columns (the compression experiments' fixed ones, with
# contact_half_width_m) and the peak was its stress, strain, time and step, not a row.
folder = os.path.join(work, "format_4")
os.makedirs(folder)
older = os.path.join(folder, "format_4.h5")
shutil.copy(os.path.join(reference[backend], f"checkpoint_{STEPS - EVERY:08d}.h5"), older)
with h5py.File(older, "r+") as f:
    tag = f["format"][()].decode()
    expect(tag.startswith("sphfrac checkpoint 6 ("), f"the checkpoint's format is {tag!r}, expected 6")
    del f["format"]  # written anew: h5py would null-terminate the file's fixed-length string
    f["format"] = np.bytes_(tag.replace(" 6 (", " 4 ("))
    names = [f[f"history/columns/{k}"][()].decode() for k in range(int(f["history/columns/count"][()]))]
    expect(names[0] == "time_s" and "axial_stress_Pa" in names, f"history columns {names}")
    del f["history/columns"]
    rows = int(f["history/rows"][()])
    f["history/contact_half_width_m"] = np.zeros(rows)
    row = int(f["peak/row"][()])
    expect(0 <= row < rows, f"peak/row {row} of {rows} rows")
    del f["peak/row"]
    for key, column in (("stress_Pa", "axial_stress_Pa"), ("strain", "axial_strain"), ("time_s", "time_s")):
        f[f"peak/{key}"] = np.float64(f[f"history/{column}"][row])
    f["peak/step"] = np.int64(f["history/step"][row])
    offsets = []
    f.visititems(lambda name, obj: offsets.append(name)
                 if isinstance(obj, h5py.Dataset) and name.endswith("/gradient_offset") else None)
    expect(len(offsets) > 0, "the checkpoint holds no gradient_offset")
    for name in offsets:
        expect(not np.asarray(f[name]).any(), f"{name} is not 0 in a run without refinement")
        del f[name]
run("--restart", older, "-o", folder, "--force", "--no-plots")
same_run(reference[backend], folder, "format 4 checkpoint restart", 1e-12)

# 5. A checkpoint holding a state no run can reach is refused at load: exit 2, a message
# naming the dataset, the value and the particle, and no output folder.
source = os.path.join(reference[backend], f"checkpoint_{STEPS - EVERY:08d}.h5")
with h5py.File(source) as f:
    ids = f["solver/particles/id"][()]
row = len(ids) // 3
edits = [("solver/particles/rho", lambda a: -a, "-"), ("solver/particles/h", lambda a: 0.0 * a, "0"),
         ("peak/particles/mass", lambda a: a * np.nan, "nan"), ("solver/particles/stress", lambda a: a + np.inf, "inf"),
         ("solver/particles/kind", lambda a: a * 0 + 7, "7")]
for name, change, shown in edits:
    impossible = os.path.join(work, "impossible.h5")
    shutil.copy(source, impossible)
    with h5py.File(impossible, "r+") as f:
        values = f[name][()]
        values[row] = change(values[row])
        f[name][...] = values
    folder = os.path.join(work, "refused")
    r = subprocess.run([sphfrac, "run", "--restart", impossible, "-o", folder, "--no-plots"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    label = f"{name} edited to {shown}"
    expect(r.returncode == 2, f"{label}: exit {r.returncode}, expected 2: {r.stdout[-800:]}")
    expect(f"{name} holds {shown}" in r.stdout and f"at particle id {ids[row]} (row {row})" in r.stdout,
           f"{label}: the message does not name the dataset, value and particle: {r.stdout[-800:]}")
    expect(not os.path.exists(folder), f"{label}: the refused restart made its output folder")
shutil.copy(source, impossible)
with h5py.File(impossible, "r+") as f:
    f["solver/dt_s"][...] = 0.0
r = subprocess.run([sphfrac, "run", "--restart", impossible, "-o", folder, "--no-plots"], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
expect(r.returncode == 2 and "solver/dt_s = 0, which must be positive" in r.stdout,
       f"a zero time step: exit {r.returncode}: {r.stdout[-800:]}")

finish("test_restart")
