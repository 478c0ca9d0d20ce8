#!/usr/bin/env python3
"""Pictures of a sphfrac run: the stress-strain curve (or the curve of the two history columns
an experiment names in summary.json's history_plot); damage and plastic-multiplier maps
at peak stress and at the end (current positions); and crack maps on the reference
(initial) positions, coloured by the time each particle cracked and by its crack type (and,
with refinement zones, the crack types around the zones, close up).
Each particle is drawn as a filled cell of its own spacing (refinement zones at their finer
spacing); flaw outlines are drawn. A 3-D run is drawn on its mid-thickness slice: the
particles whose reference cell holds the plane just below z = 0 (one per column of cells).
Usage: plot_results.py OUTDIR (needs h5py, matplotlib)."""
import csv
import glob
import json
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

CRACK_TYPES = ["none", "tensile", "shear", "shear, then tensile"]
CRACK_COLOURS = ["#f2f2f2", "#d62728", "#1f77b4", "#9467bd"]


def history_curve(outdir, summary):
    """The compression tests' stress-strain curve (stress_strain.png), or the two history
    columns another experiment names in summary.json's history_plot (history.png)."""
    columns = summary.get("history_plot")
    x_name, y_name = columns or ("axial_strain", "axial_stress_Pa")
    x, y = [], []
    with open(os.path.join(outdir, "history.csv")) as f:
        for row in csv.DictReader(f):
            x.append(float(row[x_name]))
            y.append(float(row[y_name]))
    fig, ax = plt.subplots(figsize=(5, 4))
    if columns:
        ax.plot(x, y, "k-")
        ax.set_xlabel(x_name)
        ax.set_ylabel(y_name)
        png = "history.png"
    else:
        ax.plot([100.0 * v for v in x], [v / 1e6 for v in y], "k-")
        ax.set_xlabel("axial strain (%)")
        ax.set_ylabel("axial stress (MPa, compression +)")
        png = "stress_strain.png"
    ax.set_title(os.path.basename(os.path.normpath(outdir)))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, png), dpi=120)
    plt.close(fig)


def flaw_outline(f):
    """Closed outline (mm) of one open flaw from summary.json's open_flaws entry."""
    a, w = 0.5 * f["length_m"] * 1e3, 0.5 * f["aperture_m"] * 1e3
    local = []
    if f["shape"] == "ellipse":
        local = [(a * math.cos(t), w * math.sin(t)) for t in (2 * math.pi * k / 64 for k in range(65))]
    elif f["tip"] == "rounded":
        s = a - w
        for sign in (1, -1):
            local += [(sign * (s + w * math.cos(t)), sign * w * math.sin(t))
                      for t in (-math.pi / 2 + math.pi * k / 16 for k in range(17))]
        local.append(local[0])
    else:
        local = [(a, w), (-a, w), (-a, -w), (a, -w), (a, w)]
    c, s = math.cos(math.radians(f["angle_deg"])), math.sin(math.radians(f["angle_deg"]))
    x0, y0 = f["center_x_m"] * 1e3, f["center_y_m"] * 1e3
    return [x0 + c * u - s * v for u, v in local], [y0 + s * u + c * v for u, v in local]


def cell_map(summary, x, y, spacing, values, png, label, cmap, vmin=None, vmax=None, ticks=None, ticklabels=None,
             window=None):
    """Particles as filled square cells of their own spacing (mm), flaw outlines on top;
    window (x0, x1, y0, y1, mm) draws only that part."""
    dp = summary["particle_spacing_m"] * 1e3
    pad = 2 * dp
    x0, x1, y0, y1 = window or (x.min() - pad, x.max() + pad, y.min() - pad, y.max() + pad)
    wide = window is None and x1 - x0 > y1 - y0  # a beam
    fig, ax = plt.subplots(figsize=(5.0, 4.2) if window else ((8.0, 2.0 + 6.0 * (y1 - y0) / (x1 - x0)) if wide
                                                             else (3.8, 6.2)))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    fig.tight_layout()
    fig.canvas.draw()
    # Marker side in points = the particle's spacing in data units (plus a hair, so cells touch).
    bbox = ax.get_window_extent()
    points_per_mm = bbox.width / (ax.get_xlim()[1] - ax.get_xlim()[0]) * 72.0 / fig.dpi
    size = (1.05 * spacing * points_per_mm) ** 2
    sc = ax.scatter(x, y, c=values, s=size, marker="s", linewidths=0, cmap=cmap, vmin=vmin, vmax=vmax)
    for f in summary.get("open_flaws", []):
        ox, oy = flaw_outline(f)
        ax.plot(ox, oy, "-", color="#00a000", lw=0.8)
    bar = fig.colorbar(sc, ax=ax, label=label, shrink=0.7, ticks=ticks)
    if ticklabels:
        bar.ax.set_yticklabels(ticklabels)
    fig.savefig(png, dpi=130, bbox_inches="tight")
    plt.close(fig)


def own_spacing(f, summary):
    """Each particle's own lattice spacing, m: h scales with it (h = h_over_dp x spacing), and
    the largest h is the background's (the platens keep the background lattice)."""
    h = f["smoothing_length_m"][:]
    return summary["particle_spacing_m"] * h / h.max()


def drawn(f, summary, spacing):
    """The solid particles drawn: all in 2-D; in 3-D those whose reference cell (its own
    spacing high) holds the plane z = -1e-6 x the background spacing, just below the
    mid-plane, so one particle of each column of cells and, of two layers equally near
    z = 0, the one below."""
    solid = f["kind"][:] == 0
    if summary.get("dimension", 2) == 3:
        plane = -1e-6 * summary["particle_spacing_m"]
        z = f["reference_position_m"][:, 2]
        solid &= (z - 0.5 * spacing <= plane) & (plane < z + 0.5 * spacing)
    return solid


def snapshot_maps(summary, snapshot, outdir, name):
    with h5py.File(snapshot, "r") as f:
        spacing = own_spacing(f, summary)
        solid = drawn(f, summary, spacing)
        x, y = f["position_m"][solid, 0] * 1e3, f["position_m"][solid, 1] * 1e3
        damage = f["damage"][solid]
        kappa = f["plastic_multiplier"][solid]
    mm = spacing[solid] * 1e3
    cell_map(summary, x, y, mm, damage, os.path.join(outdir, f"damage_{name}.png"), "damage D", "inferno_r", 0.0, 1.0)
    cell_map(summary, x, y, mm, kappa, os.path.join(outdir, f"plastic_{name}.png"), "plastic multiplier κᵖ",
             "inferno_r", 0.0)


def crack_maps(summary, snapshot, outdir):
    """On reference positions: crack time (ms, first record) and crack type."""
    with h5py.File(snapshot, "r") as f:
        spacing = own_spacing(f, summary)
        solid = drawn(f, summary, spacing)
        x, y = f["reference_position_m"][solid, 0] * 1e3, f["reference_position_m"][solid, 1] * 1e3
        kind = f["crack_type"][solid]
        tensile, shear = f["tensile_crack_time_s"][solid], f["shear_crack_time_s"][solid]
    mm = spacing[solid] * 1e3
    first = [1e3 * (s if s > 0 else t) if k > 0 else float("nan") for k, t, s in zip(kind, tensile, shear)]
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("#f2f2f2")
    cell_map(summary, x, y, mm, first, os.path.join(outdir, "crack_time.png"), "crack time (ms)", cmap)
    types = dict(label="crack type", cmap=ListedColormap(CRACK_COLOURS), vmin=-0.5, vmax=3.5, ticks=[0, 1, 2, 3],
                 ticklabels=CRACK_TYPES)
    cell_map(summary, x, y, mm, kind, os.path.join(outdir, "crack_type.png"), **types)
    dp = summary["particle_spacing_m"] * 1e3
    refined = mm < (1 - 1e-9) * dp
    if refined.any():  # the refinement zones close up: their cells are too small to see whole
        pad = 2 * dp
        window = (x[refined].min() - pad, x[refined].max() + pad, y[refined].min() - pad, y[refined].max() + pad)
        cell_map(summary, x, y, mm, kind, os.path.join(outdir, "crack_type_refined.png"), window=window, **types)


def main(outdir):
    with open(os.path.join(outdir, "summary.json")) as f:
        summary = json.load(f)
    history_curve(outdir, summary)
    snapshots = sorted(glob.glob(os.path.join(outdir, "snapshot_*.h5")))
    for name, path in (("peak", os.path.join(outdir, "peak.h5")),
                       ("final", snapshots[-1] if snapshots else None)):
        if path and os.path.exists(path):
            snapshot_maps(summary, path, outdir, name)
    if snapshots:
        crack_maps(summary, snapshots[-1], outdir)
    print(f"plot_results: pictures in {outdir}")


if __name__ == "__main__":
    main(sys.argv[1])
