#!/usr/bin/env python3
"""The sphfrac command line end to end: bad input exits 2 and writes nothing, a non-empty
output folder is refused, one that cannot be created exits 2, SIGTERM stops a run with exit
code 4, complete outputs and a final checkpoint, and a short run writes every output file;
--help is the program's own, and an unset OMP_PROC_BIND draws no Kokkos warning (sphfrac and
sphfrac-bench).
Usage: test_cli.py SPHFRAC CASES_DIR WORK_DIR SPHFRAC_BENCH"""
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

from expectations import expect, finish

sphfrac, cases, work, bench = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(*args, **kw):
    return subprocess.run([sphfrac, *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def run_program(program, *args, unset=()):
    env = {k: v for k, v in os.environ.items() if k not in unset}
    return subprocess.run([program, *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)


# --help: the program's own help first (Kokkos 3.4 would answer with its own); --kokkos-help
# lists Kokkos' options; Kokkos still gets its --kokkos-* arguments.
for program, description, mentions in ((sphfrac, "sphfrac: SPH fracture", ("run", "info", "--kokkos-help")),
                                       (bench, "sphfrac-bench: SPH stage", ("--sizes", "--kokkos-help"))):
    name = os.path.basename(program)
    r = run_program(program, "--help")
    expect(r.returncode == 0, f"{name} --help: exit {r.returncode}")
    expect(r.stdout.startswith(description), f"{name} --help does not start with its description: {r.stdout[:200]!r}")
    for word in mentions:
        expect(word in r.stdout, f"{name} --help does not mention {word}: {r.stdout!r}")
    expect("Kokkos command line arguments" not in r.stdout, f"{name} --help prints Kokkos' help: {r.stdout!r}")
    r = run_program(program, "--kokkos-help")
    expect(r.returncode == 0 and "--kokkos-threads" in r.stdout, f"{name} --kokkos-help: exit {r.returncode}: {r.stdout!r}")
r = run("run", "--help")
expect(r.returncode == 0 and r.stdout.startswith("run a case file") and "--output" in r.stdout,
       f"run --help: exit {r.returncode}: {r.stdout[:200]!r}")
r = run("info")
if "openmp threads:" in r.stdout:
    r = run("--kokkos-threads=1", "info")
    expect(r.returncode == 0 and "openmp threads: 1\n" in r.stdout, f"--kokkos-threads=1 info: {r.stdout!r}")

# Neither OMP_PROC_BIND nor OMP_PLACES set: no Kokkos warning about it.
for program, args in ((sphfrac, ("info",)),
                      (bench, ("--quick", "--sizes", "2000", "--backend", "serial", "--stream-elements", "64"))):
    name = os.path.basename(program)
    r = run_program(program, *args, unset=("OMP_PROC_BIND", "OMP_PLACES"))
    expect(r.returncode == 0, f"{name} without OMP_PROC_BIND: exit {r.returncode}: {r.stdout[-500:]!r}")
    expect(not [line for line in r.stdout.splitlines() if "OMP_PROC_BIND" in line],
           f"{name} without OMP_PROC_BIND warns: {r.stdout[:500]!r}")

# An output folder that cannot be created: exit 2, one line, before any step.
blocker = os.path.join(work, "a_regular_file")
with open(blocker, "w") as f:
    f.write("not a folder\n")
unwritable = [blocker, os.path.join(blocker, "out")]
if os.geteuid() != 0:  # root writes into read-only folders
    read_only = os.path.join(work, "read_only")
    os.makedirs(read_only)
    os.chmod(read_only, 0o555)
    unwritable.append(os.path.join(read_only, "out"))
for target in unwritable:
    r = run("run", os.path.join(cases, "elastic_block.toml"), "-o", target, "--no-plots")
    lines = r.stdout.strip().splitlines()
    expect(r.returncode == 2, f"-o {target}: exit {r.returncode}, expected 2: {r.stdout!r}")
    expect(len(lines) == 1 and lines[0].startswith(f"sphfrac: cannot create output folder {target}: "),
           f"-o {target}: not one 'cannot create output folder' line: {r.stdout!r}")
with open(blocker) as f:
    expect(f.read() == "not a folder\n", "-o into a regular file changed it")

# Bad input: exit 2, one message naming the key, no output folder.
for override, key in (("material.young_modulus_Pa=-1", "material.young_modulus_Pa"),
                      ("material.poisson_ratio=0.5", "material.poisson_ratio"),
                      ("sph.kernal=1", "sph.kernal"),
                      ("flaws[0].center_x_m=0.05", "flaws[0]")):
    out = os.path.join(work, "bad")
    r = run("run", os.path.join(cases, "wong_flaw_45.toml"), "-o", out, "--set", override)
    expect(r.returncode == 2, f"{override}: exit {r.returncode}, expected 2")
    expect(key in r.stdout, f"{override}: message does not name {key}: {r.stdout!r}")
    expect(not os.path.exists(out), f"{override}: output folder was created")

# An open flaw that lies between lattice sites (beta = 0 at 2 mm: rows at +-1 mm, faces at
# +-0.65 mm) would be a cut without a hole: exit 2 naming it, nothing written.
out = os.path.join(work, "unresolved_flaw")
r = run("run", os.path.join(cases, "wong_flaw_0.toml"), "-o", out, "--set", "specimen.particle_spacing_m=2e-3")
expect(r.returncode == 2 and "flaws[0] removes no particle" in r.stdout,
       f"unresolved flaw: exit {r.returncode}: {r.stdout!r}")
expect(not os.path.exists(out), "unresolved flaw: output folder was created")

# A 3-D specimen thinner than one particle layer: exit 2 naming the key, nothing written.
out = os.path.join(work, "three_d_thin")
r = run("run", os.path.join(cases, "wong_flaw_45_3d.toml"), "-o", out, "--set", "specimen.thickness_m=1e-3")
expect(r.returncode == 2 and "specimen.thickness_m = 0.001 is outside the allowed range" in r.stdout,
       f"3-D specimen thinner than a layer: exit {r.returncode}: {r.stdout!r}")
expect(not os.path.exists(out), "3-D specimen thinner than a layer: output folder was created")

# A short complete run writes every output.
out = os.path.join(work, "short")
r = run("run", os.path.join(cases, "elastic_block.toml"), "-o", out, "--set", "run.max_steps=200",
        "--set", "output.history_every_steps=50", "--no-plots")
expect(r.returncode == 0, f"short run: exit {r.returncode}: {r.stdout[-500:]}")
for name in ("history.csv", "summary.json", "cracks.json", "particles.xdmf", "peak.h5", "checkpoint_00000200.h5"):
    expect(os.path.exists(os.path.join(out, name)), f"short run: {name} missing")
expect(not [f for f in os.listdir(out) if f.endswith((".partial", ".staged"))], "short run: staging files left")
with open(os.path.join(out, "summary.json")) as f:
    summary = json.load(f)
expect(summary["steps"] == 200, f"summary steps {summary['steps']}")

expect(summary["brazilian_tensile_strength_Pa"] is None, "a rectangle reports a Brazilian strength")
with open(os.path.join(out, "particles.xdmf")) as f:
    xdmf = f.read()
for field in ("damage", "density_kg_m3", "id", "crack_type", "tensile_crack_time_s", "reference_position_m"):
    expect(f":/{field}<" in xdmf, f"short run: the XDMF does not list {field}")

# A disc: the Brazilian tensile strength 2 F / (pi D t), in the history and at the peak.
out = os.path.join(work, "disc")
r = run("run", os.path.join(cases, "brazilian_disc_40.toml"), "-o", out, "--set", "run.max_steps=400",
        "--set", "output.history_every_steps=50", "--no-plots")
expect(r.returncode == 0, f"disc run: exit {r.returncode}: {r.stdout[-500:]}")
with open(os.path.join(out, "summary.json")) as f:
    disc = json.load(f)
with open(os.path.join(out, "history.csv")) as f:
    rows = list(csv.DictReader(f))
# F is the mean of the two platens' forces, F = axial_stress D t, so 2 F/(pi D t) = 2 axial_stress / pi.
for row in rows:
    expected = 2 * float(row["axial_stress_Pa"]) / math.pi
    expect(abs(float(row["brazilian_stress_Pa"]) - expected) <= 1e-8 * max(1.0, abs(expected)),
           f"disc: brazilian_stress_Pa {row['brazilian_stress_Pa']} != 2F/(pi D t) = {expected}")
expect(disc["peak_axial_stress_Pa"] > 0, "disc: no load reached the platens")
expect(abs(disc["brazilian_tensile_strength_Pa"] - 2 * disc["peak_axial_stress_Pa"] / math.pi)
       <= 1e-8 * disc["brazilian_tensile_strength_Pa"],
       f"disc: brazilian_tensile_strength_Pa {disc['brazilian_tensile_strength_Pa']} is not 2 F_peak / (pi D t)")

# The same folder again: refused without --force, exit 2.
r = run("run", os.path.join(cases, "elastic_block.toml"), "-o", out, "--set", "run.max_steps=10")
expect(r.returncode == 2 and "--force" in r.stdout, f"non-empty folder: exit {r.returncode}: {r.stdout!r}")

# SIGTERM mid-run: exit 4, closed outputs whose snapshot opens.
out = os.path.join(work, "interrupted")
p = subprocess.Popen([sphfrac, "run", os.path.join(cases, "gypsum_intact.toml"), "-o", out, "--no-plots",
                      "--set", "output.history_every_steps=20"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
p.stdout.readline()  # the start line: the solver is built and stepping
time.sleep(1.0)
p.send_signal(signal.SIGTERM)
p.wait(timeout=120)
expect(p.returncode == 4, f"SIGTERM: exit {p.returncode}, expected 4")
with open(os.path.join(out, "summary.json")) as f:
    expect("SIGTERM" in json.load(f)["stop_reason"], "SIGTERM: stop_reason")
snapshots = [f for f in os.listdir(out) if f.startswith("snapshot_") and f.endswith(".h5")]
expect(len(snapshots) == 1, f"SIGTERM: snapshots {snapshots}")
for s in snapshots:
    with h5py.File(os.path.join(out, s)) as f:
        expect(f["position_m"].shape[0] > 0, "SIGTERM: empty snapshot")
checkpoints = [f for f in os.listdir(out) if f.startswith("checkpoint_")]
expect(checkpoints == [s.replace("snapshot_", "checkpoint_") for s in snapshots],
       f"SIGTERM: final checkpoint {checkpoints} does not match the final snapshot {snapshots}")

# Restart needs a checkpoint, and changes only run.* and output.* keys.
r = run("run", "--restart", os.path.join(work, "no_such_checkpoint.h5"))
expect(r.returncode == 2 and "no_such_checkpoint.h5" in r.stdout, f"missing checkpoint: exit {r.returncode}: {r.stdout!r}")
r = run("run", "--restart", os.path.join(out, "summary.json"))
expect(r.returncode == 2 and "HDF5" in r.stdout, f"not a checkpoint: exit {r.returncode}: {r.stdout!r}")
if checkpoints:
    r = run("run", "--restart", os.path.join(out, checkpoints[0]), "--set", "material.young_modulus_Pa=1e9")
    expect(r.returncode == 2 and "material.young_modulus_Pa" in r.stdout,
           f"restart changing the material: exit {r.returncode}: {r.stdout!r}")
    # A checkpoint whose stored case builds another particle count (hand-edited spacing).
    mismatched = os.path.join(work, "mismatched_checkpoint.h5")
    shutil.copy(os.path.join(out, checkpoints[0]), mismatched)
    with h5py.File(mismatched, "r+") as f:
        text = f["case/text"][()].decode()
        expect("particle_spacing_m = 1.0e-3" in text, "gypsum_intact.toml no longer sets particle_spacing_m = 1.0e-3")
        del f["case/text"]
        f["case/text"] = np.bytes_(text.replace("particle_spacing_m = 1.0e-3", "particle_spacing_m = 2.0e-3"))
    elsewhere = os.path.join(work, "mismatched_restart")
    r = run("run", "--restart", mismatched, "-o", elsewhere)
    expect(r.returncode == 2 and "particles but its case" in r.stdout,
           f"checkpoint of another particle count: exit {r.returncode}: {r.stdout!r}")
    expect(not os.path.exists(elsewhere), "checkpoint of another particle count: output folder was created")
r = run("run", os.path.join(cases, "elastic_block.toml"), "--restart", os.path.join(out, "x.h5"), "-o", out)
expect(r.returncode == 2, f"case and --restart together: exit {r.returncode}")

finish("test_cli")
