#!/usr/bin/env python3
"""SIGKILL of one process of an MPI run leaves readable files, and SIGTERM stops every
process with complete outputs: wong_flaw_45 at 2 mm on 2 processes, checkpoints every 500
steps. After the first checkpoint one of the two sphfrac processes (the first attempt the
older, the second the younger) is killed at a random moment, and mpirun ends the other.
Every file but the collective writes' unfinished NAME.partial must open (HDF5 read
through, JSON parsed); the newest checkpoint, continued on 2 processes, must remove the
.partial files and end with the outputs of the uninterrupted run (same_outputs.py). Then
a SIGTERM to mpirun (which forwards it to both processes): both stop at the same step
with stop reason "interrupted by SIGTERM" and a checkpoint of that step, from which the
run continues to the uninterrupted run's outputs.
Usage: signals_on_many.py MPIEXEC SPHFRAC CASES_DIR WORK_DIR SAME_OUTPUTS"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

from expectations import expect, finish
from output_files import checkpoints, every_file_opens, wait_for_checkpoint

mpiexec, sphfrac, cases, work, same_outputs = sys.argv[1:6]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
case_settings = ["--set", "specimen.particle_spacing_m=2e-3", "--set", "output.checkpoint_every_steps=500",
                 "--set", "output.snapshot_every_steps=1000"]


def mpirun_command(*args):
    return [mpiexec, "--oversubscribe", "--bind-to", "none", "-np", "2", sphfrac, "run", *args, "--no-plots",
            "--kokkos-threads=1"]


def children_named(parent, name):
    """The pids of the processes called `name` whose parent is `parent`, oldest first."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        comm = stat[stat.index("(") + 1: stat.rindex(")")]
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        if ppid == parent and comm == name:
            found.append(int(entry))
    return sorted(found)


case = os.path.join(cases, "wong_flaw_45.toml")
reference = os.path.join(work, "uninterrupted")
r = subprocess.run(mpirun_command(case, "-o", reference, *case_settings), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
expect(r.returncode == 0, f"uninterrupted run: exit {r.returncode}\n{r.stdout[-2000:]}")

def continue_and_compare(folder, label):
    newest = checkpoints(folder)[-1]
    r = subprocess.run(mpirun_command("--restart", os.path.join(folder, newest), "--set", "run.max_steps=100000"),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    expect(r.returncode == 0, f"{label}: restart from {newest}: exit {r.returncode}\n{r.stdout[-2000:]}")
    expect(not [n for n in os.listdir(folder) if n.endswith(".partial")], f"{label}: .partial files left after the restart")
    print(f"{label}: restarted from {newest}")
    same = subprocess.run([sys.executable, same_outputs, reference, folder], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    print(same.stdout.strip())
    expect(same.returncode == 0, f"{label}: the restarted run's outputs differ from the uninterrupted run's")


rng = random.Random(20261218)
for attempt in range(2):
    folder = os.path.join(work, f"killed_{attempt}")
    label = f"SIGKILL {attempt}"
    run = subprocess.Popen(mpirun_command(case, "-o", folder, *case_settings), stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    if not expect(wait_for_checkpoint(run, folder), f"{label}: the run ended before its first checkpoint"):
        continue
    time.sleep(rng.uniform(0.0, 1.0))
    ranks = children_named(run.pid, "sphfrac")
    if not expect(len(ranks) == 2, f"{label}: found sphfrac processes {ranks} under mpirun {run.pid}"):
        run.kill()
        run.wait()
        continue
    os.kill(ranks[attempt], signal.SIGKILL)
    run.wait(timeout=60)
    expect(run.returncode != 0, f"{label}: mpirun exited 0 after a process was killed")
    every_file_opens(folder, label, unfinished_allowed=True)
    continue_and_compare(folder, f"{label} (pid {ranks[attempt]})")

folder = os.path.join(work, "sigterm")
run = subprocess.Popen(mpirun_command(case, "-o", folder, *case_settings), stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
if expect(wait_for_checkpoint(run, folder), "SIGTERM: the run ended before its first checkpoint"):
    time.sleep(rng.uniform(0.0, 1.0))
    run.send_signal(signal.SIGTERM)
    run.wait(timeout=120)
    with open(os.path.join(folder, "summary.json")) as f:
        stopped = json.load(f)
    expect(stopped["stop_reason"] == "interrupted by SIGTERM", f"SIGTERM: stop reason {stopped['stop_reason']}")
    newest = checkpoints(folder)[-1]
    expect(int(newest[11:19]) == stopped["steps"], f"SIGTERM: newest checkpoint {newest}, stopped at {stopped['steps']}")
    every_file_opens(folder, "SIGTERM", unfinished_allowed=True)
    continue_and_compare(folder, f"SIGTERM at step {stopped['steps']}")

finish("signals_on_many")
