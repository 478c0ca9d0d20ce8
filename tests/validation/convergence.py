"""Per-run numbers and pictures of the spacing study (physics check 14) that make_report.py
tabulates: peak stress, the first tensile tip cracks (validate.py's own selection), the wing
length at peak from peak.h5, the relative changes between two spacings against check 14's
tolerances, and the stress-strain and damage overlays of one case over the spacings; also the
crack-type map of one run (the discs and two-flaw cases of checks 12 and 13)."""
import glob
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "driver"))
import validate  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from plot_results import CRACK_COLOURS, CRACK_TYPES, flaw_outline  # noqa: E402

PEAK_TOLERANCE = 0.05        # check 14: the peak moves < 5 %
INITIATION_TOLERANCE = 0.10  # the first tip crack's initiation stress moves < 10 %
KINK_TOLERANCE_DEG = 10.0    # each tip's kink moves < 10 deg
WING_LINK = 1.5              # wing cluster: cracked particles within 1.5 spacings are linked


def spacing(run):
    return run["summary"]["particle_spacing_m"]


def case_numbers(run):
    """Peak (Pa), initiation stress of the first tensile tip crack (Pa, lower of the two tips),
    kink per tip (deg, of check 10c's crack) and wing length at peak per tip (m); None where
    there is none."""
    reach = validate.tip_reach(spacing(run))
    tips, kinked = validate.first_tip_cracks(run, reach), validate.kinked_tip_cracks(run, reach)
    return {"peak": run["summary"]["peak_axial_stress_Pa"],
            "initiation": validate.tip_initiation_stress(tips),
            "kink": {tip: kinked[tip]["kink_angle_deg"] if tip in kinked else None for tip, _ in validate.TIPS},
            "wing": wing_lengths_at_peak(run)}


def flaw_tips(summary):
    """Tip number -> (x, y) m of the run's single open flaw; {} without one."""
    if not summary["open_flaws"]:
        return {}
    f = summary["open_flaws"][0]
    half, angle = 0.5 * f["length_m"], math.radians(f["angle_deg"])
    return {tip: np.array([f["center_x_m"] + sign * half * math.cos(angle),
                           f["center_y_m"] + sign * half * math.sin(angle)])
            for tip, sign in ((1, 1.0), (0, -1.0))}


def wing_lengths_at_peak(run):
    """Tip number -> extent (m) along its principal axis of the cluster of solid particles cracked
    in tension by the peak (reference positions, linked within WING_LINK spacings) grown from the
    one nearest the tip; None where no such particle lies within validate.tip_reach of the tip."""
    tips = flaw_tips(run["summary"])
    path = os.path.join(run["dir"], "peak.h5")
    if not tips or not os.path.exists(path):
        return {}
    with h5py.File(path, "r") as f:
        t_peak = f["time_s"][0]
        cracked_at = f["tensile_crack_time_s"][:]  # 0 = not cracked in tension
        chosen = (f["kind"][:] == 0) & (cracked_at > 0) & (cracked_at <= t_peak)
        xy = f["reference_position_m"][:, :2][chosen]
    dp = spacing(run)
    lengths = {}
    for tip, at in tips.items():
        distance = np.hypot(*(xy - at).T) if len(xy) else np.array([math.inf])
        start = int(np.argmin(distance))
        near = distance[start] <= validate.tip_reach(dp)
        lengths[tip] = principal_extent(xy[cluster(xy, start, WING_LINK * dp)]) if near else None
    return lengths


def cluster(xy, start, link):
    """Indices of the points connected to xy[start] by steps no longer than `link`."""
    keys = [tuple(k) for k in np.floor(xy / link).astype(int)]
    cells = {}
    for i, key in enumerate(keys):
        cells.setdefault(key, []).append(i)
    members, todo = {start}, [start]
    while todo:
        i = todo.pop()
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cells.get((keys[i][0] + dx, keys[i][1] + dy), ()):
                    if j not in members and math.dist(xy[i], xy[j]) <= link:
                        members.add(j)
                        todo.append(j)
    return sorted(members)


def principal_extent(xy):
    """max - min of the points projected on their principal (largest-variance) axis."""
    centred = xy - xy.mean(axis=0)
    axis = np.linalg.eigh(centred.T @ centred)[1][:, -1]
    along = centred @ axis
    return float(along.max() - along.min())


def check14(coarse, fine):
    """Check 14 from `coarse` to `fine` (case_numbers of the same case at two spacings):
    (quantity, change, pass) with change None where a number is missing at either spacing."""
    def relative(a, b):
        return None if a is None or b is None else b / a - 1

    rows = [("peak", relative(coarse["peak"], fine["peak"]), PEAK_TOLERANCE),
            ("initiation", relative(coarse["initiation"], fine["initiation"]), INITIATION_TOLERANCE)]
    for tip, name in validate.TIPS:
        a, b = coarse["kink"][tip], fine["kink"][tip]
        turn = None if a is None or b is None else (b - a + 180) % 360 - 180  # -180 and 180 are one direction
        rows.append((f"kink {name}", turn, KINK_TOLERANCE_DEG))
    return [(q, change, change is not None and abs(change) < tolerance) for q, change, tolerance in rows]


def stress_strain_overlay(title, runs, png):
    """runs: [(label, run)] drawn as axial strain (%) against axial stress (MPa)."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for label, run in runs:
        ax.plot([100 * row["axial_strain"] for row in run["history"]],
                [row["axial_stress_Pa"] / 1e6 for row in run["history"]], label=label)
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa, compression +)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def last_state(run):
    """The run's last snapshot, else its peak state."""
    snapshots = sorted(glob.glob(os.path.join(run["dir"], "snapshot_*.h5")))
    return snapshots[-1] if snapshots else os.path.join(run["dir"], "peak.h5")


def cell_area(ax, spacing_m):
    """Marker area (points^2) of a square one spacing wide (and a hair, so cells touch) on ax, whose
    size must be final (canvas drawn)."""
    points_per_mm = ax.get_window_extent().width / np.ptp(ax.get_xlim()) * 72.0 / ax.figure.dpi
    return (1.05e3 * spacing_m * points_per_mm) ** 2


def damage_panels(title, runs, png):
    """One panel per (label, run): damage of the last state on reference positions, each particle
    a square cell of its spacing, flaw outlines on top; one colour bar."""
    fig, axes = plt.subplots(1, len(runs), figsize=(3.2 * len(runs), 5.6), squeeze=False)
    axes, states = axes[0], []
    for ax, (label, run) in zip(axes, runs):
        with h5py.File(last_state(run), "r") as f:
            solid = f["kind"][:] == 0
            xy = 1e3 * f["reference_position_m"][:, :2][solid]
            states.append((xy, f["damage"][:][solid]))
        pad = 2e3 * spacing(run)
        ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
        ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
        ax.set_aspect("equal")
        ax.set_title(label)
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("y (mm)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.canvas.draw()  # the panels' final size, so a marker can span one spacing
    for ax, (_, run), (xy, damage) in zip(axes, runs, states):
        cells = ax.scatter(xy[:, 0], xy[:, 1], c=damage, s=cell_area(ax, spacing(run)),
                           marker="s", linewidths=0, cmap="inferno_r", vmin=0.0, vmax=1.0)
        for flaw in run["summary"]["open_flaws"]:
            ax.plot(*flaw_outline(flaw), "-", color="#00a000", lw=0.8)
    box = axes[-1].get_position()
    fig.colorbar(cells, cax=fig.add_axes([box.x1 + 0.02, box.y0, 0.015, box.height]), label="damage D")
    fig.savefig(png, dpi=130, bbox_inches="tight")  # crops the canvas only: the cells keep their size
    plt.close(fig)


def crack_type_map(title, run, png, outline=None, mark=None):
    """Crack type of the run's last state on reference positions, each solid particle a square cell of
    its spacing, its open flaws on top; outline: a further closed line (x, y lists in mm); mark:
    (label, x, y) of a point (mm) drawn as a star."""
    with h5py.File(last_state(run), "r") as f:
        solid = f["kind"][:] == 0
        xy = 1e3 * f["reference_position_m"][:, :2][solid]
        crack_type = f["crack_type"][:][solid]
    pad = 2e3 * spacing(run)
    fig, ax = plt.subplots(figsize=(1.2 + 4.5 * np.ptp(xy[:, 0]) / np.ptp(xy[:, 1]), 5.2))
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.canvas.draw()  # the axes' final size, so a marker can span one spacing
    cells = ax.scatter(xy[:, 0], xy[:, 1], c=crack_type, s=cell_area(ax, spacing(run)), marker="s", linewidths=0,
                       cmap=ListedColormap(CRACK_COLOURS), vmin=-0.5, vmax=3.5)
    for flaw in run["summary"]["open_flaws"]:
        ax.plot(*flaw_outline(flaw), "-", color="#00a000", lw=1.0)
    if outline:
        ax.plot(*outline, "k-", lw=0.6)
    if mark:
        ax.plot(mark[1], mark[2], "*", ms=12, mfc="gold", mec="k", label=mark[0])
        ax.legend(loc="upper right", fontsize=8)
    box = ax.get_position()
    bar = fig.colorbar(cells, cax=fig.add_axes([box.x1 + 0.02, box.y0, 0.03, box.height]), ticks=range(4))
    bar.ax.set_yticklabels(CRACK_TYPES)
    fig.savefig(png, dpi=130, bbox_inches="tight")  # crops the canvas only: the cells keep their size
    plt.close(fig)
