#!/usr/bin/env python3
"""Check 16 (physics.md): the notched three-point-bending beam (cases/three_point_bending.toml)
at one or more spacings. Per run, asserted:
  - the first tensile crack starts at the notch tip (within two spacings of it);
  - the tensile crack from the notch runs up the ligament towards the pin: vertical within
    15 degrees overall, its particles reaching at least 3/4 of the way from the notch tip to
    the top face (final snapshot);
  - the test ran to near complete failure (the load fell below run.stop_after_peak_fraction
    of the peak);
  - summary.json's G_F equals the work of fracture recomputed here from history.csv (the
    trapezoid rule over load and load-point displacement) over the ligament area, and its
    K_Ic the ASTM E399 formula (Srawley's geometry factor, written out here) at the peak load.
Reported: G_F, K_Ic, peak load and CMOD per spacing, and the spread of G_F across the
spacings (check 16's bar: +-10 %; asserted only with --assert-convergence).

  three_point_bending.py --sphfrac BIN --out DIR [--spacings 2e-3 1e-3 5e-4] [--jobs N]
                         [--reuse] [--json FILE] [--figure FILE] [--assert-convergence]
Exits 1 naming each criterion that fails."""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "..", "cases", "three_point_bending.toml")
GF_SPREAD = 0.10  # check 16: the same G_F at three spacings to +-10 %


def run(binary, outdir, spacing, reuse):
    if not (reuse and os.path.exists(os.path.join(outdir, "summary.json"))):
        subprocess.run([binary, "run", CASE, "-o", outdir, "--force", "--no-plots",
                        "--set", f"specimen.particle_spacing_m={spacing}", "--kokkos-threads=1"],
                       check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(outdir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(outdir, "cracks.json")) as f:
        cracks = json.load(f)
    with open(os.path.join(outdir, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    history = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    final = sorted(glob.glob(os.path.join(outdir, "snapshot_*.h5")))[-1]
    with h5py.File(final) as f:
        cracked = np.asarray(f["tensile_crack_time_s"]) > 0.0
        reference = np.asarray(f["reference_position_m"])[cracked]
    return summary, cracks, history, reference


def srawley(x):
    """ASTM E399's geometry factor of a single-edge-notched beam, span 4 x depth."""
    return 3 * math.sqrt(x) * (1.99 - x * (1 - x) * (2.15 - 3.93 * x + 2.7 * x * x)) / (
        2 * (1 + 2 * x) * (1 - x) ** 1.5)


def judge(spacing, summary, cracks, history, reference, fail):
    dp = spacing
    depth, notch, span = summary["depth_m"], summary["notch_depth_m"], summary["span_m"]
    thickness = summary["ligament_area_m2"] / (depth - notch)
    notch_tip_y = -0.5 * depth + notch
    label = f"{dp * 1e3:g} mm"
    tensile = [c for c in cracks["cracks"] if c["type"] == "tensile"]
    first = summary["first_tensile_crack"]
    if first is None or first["nearest_flaw_tip_distance_m"] > 2 * dp:
        fail(f"{label}: the first tensile crack is not at the notch tip: {first and first['nearest_flaw_tip_distance_m']}")
    from_tip = [c for c in tensile if c["nearest_flaw_tip_distance_m"] <= 2 * dp]
    if not from_tip or min(c["angle_overall_from_vertical_deg"] for c in from_tip) > 15.0:
        fail(f"{label}: no tensile crack runs vertically from the notch tip")
    near_axis = reference[np.abs(reference[:, 0]) < 0.25 * depth]
    reach = (near_axis[:, 1].max() - notch_tip_y) / (depth - notch) if len(near_axis) else 0.0
    if reach < 0.75:
        fail(f"{label}: the crack reaches {reach:.2f} of the ligament (at least 0.75)")
    stop = 0.05
    if not summary["final_load_over_peak"] <= stop:
        fail(f"{label}: the load ended at {summary['final_load_over_peak']:.3f} of the peak, not below {stop}")
    load, delta = history["load_N"], history["load_point_displacement_m"]
    work = float(np.sum(0.5 * (load[1:] + load[:-1]) * np.diff(delta)))
    g_f = work / (thickness * (depth - notch))
    if abs(g_f / summary["fracture_energy_J_m2"] - 1) > 1e-6:
        fail(f"{label}: G_F {summary['fracture_energy_J_m2']} in summary.json, {g_f} from history.csv")
    k_ic = summary["peak_load_N"] * span / (thickness * depth ** 1.5) * srawley(notch / depth)
    if abs(k_ic / summary["fracture_toughness_Pa_sqrt_m"] - 1) > 1e-9:
        fail(f"{label}: K_Ic {summary['fracture_toughness_Pa_sqrt_m']} in summary.json, {k_ic} by ASTM E399")
    return {"spacing_m": dp, "particles": summary["particles"], "steps": summary["steps"], "wall_s": summary["wall_s"],
            "peak_load_N": summary["peak_load_N"],
            "load_point_displacement_at_peak_m": summary["load_point_displacement_at_peak_m"],
            "crack_mouth_opening_at_peak_m": summary["crack_mouth_opening_at_peak_m"],
            "first_tensile_crack_load_stress_Pa": first["axial_stress_Pa"] if first else None,
            "fracture_energy_J_m2": g_f, "fracture_toughness_Pa_sqrt_m": k_ic,
            "crack_reach_of_ligament": reach, "final_load_over_peak": summary["final_load_over_peak"]}


def figure(runs_with_history, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for spacing, history in runs_with_history:
        ax.plot(history["load_point_displacement_m"] * 1e3, history["load_N"], label=f"{spacing * 1e3:g} mm")
    ax.set_xlabel("load-point displacement (mm)")
    ax.set_ylabel("load (N)")
    ax.set_title("notched beam, span 160 mm, depth 40 mm, a/W = 0.5")
    ax.legend(title="spacing")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacings", type=float, nargs="+", default=[2e-3])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--reuse", action="store_true", help="read runs already finished in --out")
    ap.add_argument("--json")
    ap.add_argument("--figure")
    ap.add_argument("--assert-convergence", action="store_true")
    args = ap.parse_args()
    failures = []
    with ThreadPoolExecutor(args.jobs) as pool:
        futures = [(dp, pool.submit(run, args.sphfrac, os.path.join(args.out, f"beam_{dp:g}"), dp, args.reuse))
                   for dp in args.spacings]
        results = [(dp, f.result()) for dp, f in futures]
    rows = [judge(dp, *r, failures.append) for dp, r in results]
    for row in rows:
        print(f"{row['spacing_m'] * 1e3:g} mm: peak {row['peak_load_N']:.1f} N, G_F {row['fracture_energy_J_m2']:.1f} J/m2, "
              f"K_Ic {row['fracture_toughness_Pa_sqrt_m'] / 1e6:.3f} MPa m^0.5, crack reach {row['crack_reach_of_ligament']:.2f}")
    g = [r["fracture_energy_J_m2"] for r in rows]
    spread = max(g) / min(g) - 1 if len(g) > 1 else 0.0
    print(f"G_F spread across spacings: {100 * spread:.1f} % (check 16: {100 * GF_SPREAD:.0f} %)")
    if args.assert_convergence and spread > GF_SPREAD:
        failures.append(f"G_F spreads {100 * spread:.1f} % across {args.spacings}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"what": "check 16: cases/three_point_bending.toml at each spacing, one thread each, seed 1; "
                               "tests/validation/three_point_bending.py", "runs": rows,
                       "fracture_energy_spread": spread}, f, indent=1)
            f.write("\n")
    if args.figure:
        figure([(dp, r[2]) for dp, r in results], args.figure)
    for message in failures:
        print("FAIL:", message)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
