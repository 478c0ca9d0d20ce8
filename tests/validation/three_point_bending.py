#!/usr/bin/env python3
"""Check 16 (physics.md): the notched three-point-bending beam (cases/three_point_bending.toml)
at one or more spacings. Per run, asserted:
  - the first tensile crack starts at the notch tip (within two spacings of it);
  - the tensile crack from the notch runs up the ligament towards the pin: vertical within
    15 degrees overall, its particles reaching at least 3/4 of the way from the notch tip to
    the top face (final snapshot);
  - the beam softened: by the end (the case's 0.5 mm of pin travel, or its post-peak stop
    at 5 % of the peak) the load is below half its peak;
  - summary.json's G_F equals the work of fracture recomputed here from history.csv (the
    trapezoid rule over load and deflection, as a yoke measures it) over the ligament area, and its
    K_Ic the ASTM E399 formula (Srawley's geometry factor, written out here) at the peak load.
Reported: G_F, K_Ic, peak load and CMOD per spacing, and the spread of G_F across the
spacings (check 16's bar: +-10 %; asserted only with --assert-convergence).
Also, per spacing, the same beam elastic (plasticity and damage off, loaded quasi-statically
at 0.01 m/s for 4 ms) against independent elastic solutions: the compliance of the
deflection against beam theory with shear (Tada, Paris & Irwin, S/W = 4) plus the notch's
compliance by Castigliano from ASTM E399's geometry factor (C = 2 S^2/(B W^2 E') int_0^a/W
f^2), and the crack-mouth opening's against Tada's V1 formula; asserted within ELASTIC_BAR.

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
# The elastic compliances within 20 % of the continuum's (measured 15 % high at 2 mm, 11 % at
# 1 mm: the notch 1-2 spacings wider than a crack, the free surfaces' kernel deficiency).
ELASTIC_BAR = 0.20
ELASTIC = ["material.plasticity=none", "material.damage=none", "loading.platen_speed_m_s=0.01", "run.end_time_s=4e-3",
           "output.history_every_steps=50"]


def run(binary, outdir, spacing, reuse, overrides=()):
    if not (reuse and os.path.exists(os.path.join(outdir, "summary.json"))):
        sets = [a for o in [f"specimen.particle_spacing_m={spacing}", *overrides] for a in ("--set", o)]
        subprocess.run([binary, "run", CASE, "-o", outdir, "--force", "--no-plots", *sets, "--kokkos-threads=1"],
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


def elastic_compliances(summary, history):
    """The run's compliances (least squares over loads above 30 % of the largest) and the
    continuum's, m/N: deflection and crack-mouth opening."""
    load = history["load_N"]
    rising = load > 0.3 * load.max()
    fit = {k: float(np.polyfit(load[rising], history[k][rising], 1)[0]) for k in ("deflection_m", "crack_mouth_opening_m")}
    e, nu = 5.96e9, 0.2  # the case's gypsum
    e_plane = e / (1 - nu * nu)
    depth, notch, span = summary["depth_m"], summary["notch_depth_m"], summary["span_m"]
    b = summary["ligament_area_m2"] / (depth - notch)
    x = notch / depth
    beam = span ** 3 / (4 * e_plane * b * depth ** 3) * (1 + 2.85 * (depth / span) ** 2 - 0.84 * (depth / span) ** 3)
    n = 4000
    integral = sum(srawley((k + 0.5) / n * x) ** 2 for k in range(n)) * x / n
    notch_part = 2 * span ** 2 / (b * depth ** 2 * e_plane) * integral
    v1 = 0.76 - 2.28 * x + 3.87 * x ** 2 - 2.04 * x ** 3 + 0.66 / (1 - x) ** 2
    mouth = 6 * span * notch / (b * depth ** 2 * e_plane) * v1
    return fit, {"deflection_m": beam + notch_part, "crack_mouth_opening_m": mouth}


def judge_elastic(spacing, summary, history, fail):
    fit, exact = elastic_compliances(summary, history)
    row = {"spacing_m": spacing}
    for key in fit:
        ratio = fit[key] / exact[key]
        row[key[:-len("_m")] + "_compliance_over_continuum"] = ratio
        if abs(ratio - 1) > ELASTIC_BAR:
            fail(f"elastic {spacing * 1e3:g} mm: {key} compliance {fit[key]:.4g} m/N is {ratio:.3f} of the "
                 f"continuum's {exact[key]:.4g}")
    return row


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
    if not summary["final_load_over_peak"] <= 0.5:
        fail(f"{label}: the load ended at {summary['final_load_over_peak']:.3f} of the peak, not below 0.5")
    load, delta = history["load_N"], history["deflection_m"]
    work = float(np.sum(0.5 * (load[1:] + load[:-1]) * np.diff(delta)))
    g_f = work / (thickness * (depth - notch))
    if abs(g_f / summary["fracture_energy_J_m2"] - 1) > 1e-6:
        fail(f"{label}: G_F {summary['fracture_energy_J_m2']} in summary.json, {g_f} from history.csv")
    k_ic = summary["peak_load_N"] * span / (thickness * depth ** 1.5) * srawley(notch / depth)
    if abs(k_ic / summary["fracture_toughness_Pa_sqrt_m"] - 1) > 1e-8:  # summary.json prints 9 digits
        fail(f"{label}: K_Ic {summary['fracture_toughness_Pa_sqrt_m']} in summary.json, {k_ic} by ASTM E399")
    return {"spacing_m": dp, "particles": summary["particles"], "steps": summary["steps"], "wall_s": summary["wall_s"],
            "peak_load_N": summary["peak_load_N"],
            "load_point_displacement_at_peak_m": summary["load_point_displacement_at_peak_m"],
            "deflection_at_peak_m": summary["deflection_at_peak_m"],
            "work_of_fracture_load_point_J": summary["work_of_fracture_load_point_J"],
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
        ax.plot(history["deflection_m"] * 1e3, history["load_N"], label=f"{spacing * 1e3:g} mm")
    ax.set_xlabel("mid-span deflection against the supports (mm)")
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
    ap.add_argument("--elastic-spacings", type=float, nargs="*", default=[2e-3])
    args = ap.parse_args()
    failures = []
    with ThreadPoolExecutor(args.jobs) as pool:
        futures = [(dp, pool.submit(run, args.sphfrac, os.path.join(args.out, f"beam_{dp:g}"), dp, args.reuse))
                   for dp in args.spacings]
        elastic_futures = [(dp, pool.submit(run, args.sphfrac, os.path.join(args.out, f"elastic_{dp:g}"), dp, args.reuse,
                                            ELASTIC)) for dp in args.elastic_spacings]
        results = [(dp, f.result()) for dp, f in futures]
        elastic = [judge_elastic(dp, f.result()[0], f.result()[2], failures.append) for dp, f in elastic_futures]
    for row in elastic:
        print(f"elastic {row['spacing_m'] * 1e3:g} mm: compliance over the continuum's: deflection "
              f"{row['deflection_compliance_over_continuum']:.3f}, crack-mouth opening "
              f"{row['crack_mouth_opening_compliance_over_continuum']:.3f}")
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
                               "tests/validation/three_point_bending.py", "runs": rows, "elastic": elastic,
                       "fracture_energy_spread": spread}, f, indent=1)
            f.write("\n")
    if args.figure:
        figure([(dp, r[2]) for dp, r in results], args.figure)
    for message in failures:
        print("FAIL:", message)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
