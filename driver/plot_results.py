#!/usr/bin/env python3
"""Pictures of a sphfrac run: stress-strain curve and damage / plastic-multiplier maps
at peak stress and at the end. Usage: plot_results.py OUTDIR (needs h5py, matplotlib)."""
import csv
import glob
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def stress_strain(outdir):
    strain, stress = [], []
    with open(os.path.join(outdir, "history.csv")) as f:
        for row in csv.DictReader(f):
            strain.append(100.0 * float(row["axial_strain"]))
            stress.append(float(row["axial_stress_Pa"]) / 1e6)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(strain, stress, "k-")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa, compression +)")
    ax.set_title(os.path.basename(os.path.normpath(outdir)))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "stress_strain.png"), dpi=120)
    plt.close(fig)


def field_map(snapshot, field, label, png, vmax=None):
    with h5py.File(snapshot, "r") as f:
        x = f["position_m"][:, 0] * 1e3
        y = f["position_m"][:, 1] * 1e3
        solid = f["kind"][:] == 0
        values = f[field][:]
    fig, ax = plt.subplots(figsize=(3.6, 6.2))
    marker = max(0.5, 2.0e4 / max(1, solid.sum()))
    s = ax.scatter(x[solid], y[solid], c=values[solid], s=marker, cmap="inferno_r", vmin=0.0,
                   vmax=vmax, marker="s", linewidths=0)
    ax.scatter(x[~solid], y[~solid], c="0.6", s=marker, marker="s", linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    fig.colorbar(s, ax=ax, label=label, shrink=0.7)
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    plt.close(fig)


def main(outdir):
    stress_strain(outdir)
    snapshots = sorted(glob.glob(os.path.join(outdir, "snapshot_*.h5")))
    for name, path in (("peak", os.path.join(outdir, "peak.h5")),
                       ("final", snapshots[-1] if snapshots else None)):
        if path and os.path.exists(path):
            field_map(path, "damage", "damage D", os.path.join(outdir, f"damage_{name}.png"), 1.0)
            field_map(path, "plastic_multiplier", "plastic multiplier",
                      os.path.join(outdir, f"plastic_{name}.png"))
    print(f"plot_results: pictures in {outdir}")


if __name__ == "__main__":
    main(sys.argv[1])
