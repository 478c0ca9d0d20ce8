#!/usr/bin/env python3
"""The snapshots read by a third-party XDMF reader: runs of the beta = 45 deg flaw, in 2-D
at 2 mm and in 3-D (the prism, 4 layers thick), long enough to crack (platens 8x and 4x
faster than the case's, to keep them short) write several snapshots; meshio's XDMF time-series reader (Debian's python3-meshio, which parses the XML itself and opens the HDF5 files with h5py) must find
every snapshot in order, its time, a Polyvertex topology of one vertex per particle, and
every field equal to the HDF5 dataset it names; the XDMF must list every per-particle
dataset a snapshot holds, including the ones a user colours by.
Usage: test_xdmf_readers.py SPHFRAC CASES_DIR WORK_DIR [2d|3d|both]"""
import glob
import os
import shutil
import subprocess
import sys

import h5py
import meshio
import numpy as np

from expectations import expect, finish

sphfrac, cases, work = sys.argv[1:4]
which = sys.argv[4] if len(sys.argv) > 4 else "both"
shutil.rmtree(work, ignore_errors=True)


def check_run(label, case, overrides, stress, every):
    """Runs case with overrides for 4 x every steps and reads its 4 snapshots back through meshio."""
    out = os.path.join(work, label)
    command = [sphfrac, "run", os.path.join(cases, case + ".toml"), "-o", out, "--no-plots"]
    for o in overrides + [f"run.max_steps={4 * every}", f"output.snapshot_every_steps={every}"]:
        command += ["--set", o]
    r = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit(f"{label}: run failed with exit {r.returncode}: {r.stdout[-1000:]}")

    snapshot_files = sorted(glob.glob(os.path.join(out, "snapshot_*.h5")))
    expect(len(snapshot_files) == 4, f"{label}: {len(snapshot_files)} snapshot files, expected 4")

    # Datasets per snapshot that are not per-particle fields.
    not_fields = {"time_s", "step", "vertex_index"}
    must_colour_by = {"damage", "density_kg_m3", "id", "kind", "crack_type", "tensile_crack_time_s",
                      "shear_crack_time_s", "tensile_crack_step", "shear_crack_step", "plastic_multiplier",
                      stress, "velocity_m_s", "reference_position_m", "crack_position_m"}

    with meshio.xdmf.TimeSeriesReader(os.path.join(out, "particles.xdmf")) as reader:
        expect(reader.num_steps == len(snapshot_files),
               f"meshio finds {reader.num_steps} time steps, the folder holds {len(snapshot_files)} snapshots")
        points, cells = reader.read_points_cells()
        with h5py.File(snapshot_files[0], "r") as first:
            n = first["position_m"].shape[0]
            expect(np.array_equal(points[:, :first["position_m"].shape[1]], first["position_m"][()]),
               f"{label}: meshio's geometry is not the first snapshot's positions")
        expect(len(cells) == 1 and cells[0].type == "vertex" and cells[0].data.shape == (n, 1)
               and np.array_equal(cells[0].data[:, 0], np.arange(n)),
               f"topology: {[(c.type, c.data.shape) for c in cells]}, expected one vertex per particle ({n})")

        previous_time = -1.0
        for k, path in enumerate(snapshot_files[:reader.num_steps]):
            t, point_data, _ = reader.read_data(k)
            with h5py.File(path, "r") as h5:
                name = label + "/" + os.path.basename(path)
                expect(t == h5["time_s"][0], f"{name}: meshio time {t}, HDF5 time_s {h5['time_s'][0]}")
                expect(t > previous_time, f"{name}: time {t} does not follow {previous_time}")
                previous_time = t
                fields = set(h5.keys()) - not_fields
                expect(set(point_data) == fields,
                       f"{name}: the XDMF lists {sorted(point_data)}, the snapshot holds {sorted(fields)}")
                expect(must_colour_by <= set(point_data), f"{name}: missing from the XDMF: {sorted(must_colour_by - set(point_data))}")
                for field in sorted(fields & set(point_data)):
                    expect(np.array_equal(point_data[field], h5[field][()]),
                           f"{name}: {field} read through the XDMF differs from the HDF5 dataset")
                expect(point_data[stress].shape == (n, 6 if label == "3d" else 4),
                       f"{name}: {stress} {point_data[stress].shape}")

        # The last snapshot has cracks, so the crack fields were compared on real values.
        _, last, _ = reader.read_data(reader.num_steps - 1)
        cracked = np.count_nonzero(last["crack_type"] > 0)
        expect(cracked > 0, f"{label}: the last snapshot has no cracked particle: the crack fields were compared "
               "on blanks only")
        expect(len(np.unique(last["id"])) == n, f"{label}: the ids are not one per particle")
    print(f"{label}: {len(snapshot_files)} snapshots of {n} particles read through the XDMF; {cracked} cracked "
          "particles at the last")


if which in ("2d", "both"):
    check_run("2d", "wong_flaw_45", ["specimen.particle_spacing_m=0.002", "loading.platen_speed_m_s=2.0"], "stress_xx_yy_xy_zz_Pa", 250)
if which in ("3d", "both"):
    check_run("3d", "wong_flaw_45_3d", ["specimen.thickness_m=0.006", "loading.platen_speed_m_s=1.0"], "stress_xx_yy_zz_xy_xz_yz_Pa", 300)
finish("test_xdmf_readers")
