#!/usr/bin/env python3
"""Regenerates tests/validation/REPORT.md and the pictures it refers to.

  make_report.py --sphfrac BIN WORK_DIR    runs validate.py twice (the CI resolution, 2 mm,
                                           three seeds; and 1 mm, one seed) into WORK_DIR
  make_report.py WORK_DIR                  reuses WORK_DIR/coarse and WORK_DIR/fine"""
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validate  # noqa: E402  (the criteria, so the report judges them the same way)
ROOT = os.path.join(HERE, "..", "..")
PLOT = os.path.join(ROOT, "driver", "plot_results.py")
OBSERVED = {
    0: "tensile cracks from the middle of the flaw faces, growing vertically; shear/tensile cracks near the tips later",
    30: "tensile wing cracks at/near both tips; coplanar/oblique shear cracks from the tips later",
    45: "tensile wing cracks at the tips (the classic case); shear cracks from the tips; coalescence-type failure",
    60: "wing cracks at the tips; shear cracks more prominent",
    90: "little or no tip cracking; failure like the intact specimen",
}


def fmt_mm(v):
    return "–" if v is None else f"{1e3 * v:.2f}"


def fmt_deg(v):
    return "–" if v is None else f"{v:.0f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("work_dir")
    ap.add_argument("--sphfrac")
    args = ap.parse_args()
    args.validation_dir = os.path.join(args.work_dir, "coarse")
    args.fine = os.path.join(args.work_dir, "fine")
    if args.sphfrac:
        validate_cmd = [sys.executable, os.path.join(HERE, "validate.py"), "--sphfrac", args.sphfrac]
        subprocess.run(validate_cmd + ["--out", args.validation_dir], check=True)
        subprocess.run(validate_cmd + ["--out", args.fine, "--spacing", "1e-3", "--seeds", "1"], check=True)
    with open(os.path.join(args.validation_dir, "validation.json")) as f:
        val = json.load(f)
    figures = os.path.join(HERE, "figures")
    os.makedirs(figures, exist_ok=True)

    lines = ["# Validation report: single-flaw gypsum specimens (physics.md §5, checks 2, 9, 10, 11)", "",
             "Regenerate with `tests/validation/make_report.py --sphfrac build/openmp/bin/sphfrac OUT` "
             "(the `validation` ctest label runs the coarse half and asserts the criteria that pass).", "",
             f"Resolution: particle spacing {val['spacing_m'] * 1e3:.1f} mm, platen speed "
             f"{val['platen_speed_m_s']} m/s per platen, Weibull seeds {val['seeds']}; DP φ = 30°, UCS-calibrated "
             "cohesion 10.77 MPa, ψ = 0, Grady–Kipp m = 9, σ_t = 3.2 MPa, spectral-split coupling.", "",
             "## Criteria", "", "| check | expectation | values per seed | result |", "|---|---|---|---|"]
    for c in val["checks"]:
        lines.append(f"| `{c['name']}` | {c['expectation']} | `{json.dumps(c['values'])}` | "
                     f"{'pass' if c['pass'] else '**FAIL**'} |")
    lines += ["", "## Tip cracks per flaw angle, seed and tip", "",
              "Measured on the particles' reference (initial) positions from the per-particle crack records: "
              "initiation = the crack's earliest particle; kink = the line through its particles cracked while "
              "the crack is inside the tip zone max(3 mm, 3 Δp), signed positive toward σ₁, from the flaw "
              "plane's extension beyond the tip. Revised check 10c range: [(90° − β) − 25°, 90°].", ""]
    for label, folder, seeds in (("coarse", args.validation_dir, val["seeds"]),
                                 ("fine", args.fine, [1])):
        if not os.path.exists(os.path.join(folder, "validation.json")):
            continue
        with open(os.path.join(folder, "validation.json")) as f:
            spacing = json.load(f)["spacing_m"]
        lines += [f"Spacing {spacing * 1e3:g} mm:", "",
                  "| β | seed | tip | stress at initiation MPa | at (x, y) mm | tip distance mm | kink ° | face | "
                  "branch | particles fitted | overall from vertical ° | length mm | 10c range ° | 10c |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for beta in (30, 45, 60):
            for seed in seeds:
                with open(os.path.join(folder, f"beta{beta}_seed{seed}", "cracks.json")) as f:
                    cracks = json.load(f)["cracks"]
                tips = validate.first_tip_cracks({"cracks": cracks}, validate.tip_reach(spacing))
                for tip in (1, 0):
                    c = tips.get(tip)
                    name = "upper" if tip == 1 else "lower"
                    if c is None:
                        lines.append(f"| {beta}° | {seed} | {name} | – | – | – | – | – | – | – | – | – | – | no crack |")
                        continue
                    k = c["kink_angle_deg"]
                    low, high = validate.kink_range(beta)
                    ok = validate.kink_passes(tip, c, beta)
                    lines.append(
                        f"| {beta}° | {seed} | {name} | {c['axial_stress_Pa'] / 1e6:.1f} | "
                        f"({1e3 * c['x_m']:.2f}, {1e3 * c['y_m']:.2f}) | {fmt_mm(c['nearest_flaw_tip_distance_m'])} | "
                        f"{fmt_deg(k)} | {c['face']} | {c['branch']} | {c['kink_particles']} | "
                        f"{fmt_deg(c['angle_overall_from_vertical_deg'])} | {fmt_mm(c['length_m'])} | "
                        f"[{low}, {high}] | {'pass' if ok else '**fail**'} |")
        lines.append("")
    lines += ["## Per flaw angle (seed 1)", "",
              "| β | first crack | at (x, y) mm | tip distance mm | kink ° | branch | from vertical ° | "
              "axial stress at initiation MPa | peak MPa | experiment (physics.md §4.4) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for beta in (0, 30, 45, 60, 90):
        d = os.path.join(args.validation_dir, f"beta{beta}_seed1")
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        c = s["first_tensile_crack"]
        kind = "tensile" if c else "none"
        if c is None and s["first_shear_crack"]:
            c, kind = s["first_shear_crack"], s["first_shear_crack"]["type"]
        where = f"({1e3 * c['x_m']:.1f}, {1e3 * c['y_m']:.1f})" if c else "–"
        stress = f"{c['axial_stress_Pa'] / 1e6:.1f}" if c else "–"
        lines.append(f"| {beta}° | {kind} | {where} | {fmt_mm(c and c['nearest_flaw_tip_distance_m'])} | "
                     f"{fmt_deg(c and c['kink_angle_deg'])} | {(c and c['branch']) or '–'} | "
                     f"{fmt_deg(c and c['angle_from_vertical_deg'])} | {stress} | "
                     f"{s['peak_axial_stress_Pa'] / 1e6:.1f} | {OBSERVED[beta]} |")
        subprocess.run(["/usr/bin/python3", PLOT, d], check=True, stdout=subprocess.DEVNULL)
        for pic in ("damage_final.png", "crack_type.png", "crack_time.png", "stress_strain.png"):
            shutil.copy(os.path.join(d, pic), os.path.join(figures, f"beta{beta}_{pic}"))
    lines += ["", "Pictures (seed 1, 2 mm): crack type on reference positions "
              "(red tensile, blue shear, purple shear then tensile): " + ", ".join(
                  f"[β = {b}°](figures/beta{b}_crack_type.png)" for b in (0, 30, 45, 60, 90)) +
              "; damage at the end of the run (current positions): " + ", ".join(
                  f"[β = {b}°](figures/beta{b}_damage_final.png)" for b in (0, 30, 45, 60, 90)) +
              "; crack-time maps and stress–strain curves beside them in `figures/`.", ""]
    hole = os.path.join(ROOT, "tests", "verification", "results", "hole_stress.md")
    if os.path.exists(hole):
        with open(hole) as f:
            text = [line for line in f.read().strip().splitlines()]
        if text and text[0].startswith("# "):
            text = text[1:]
        lines += ["## Check 11: elastic stress around an open flaw", "",
                  "From `tests/verification/hole_stress.py` (results in `tests/verification/results/`, the spacings "
                  "in the table are the ones run; `--quick` is the CI subset). Pictures: "
                  "[circle](../verification/results/hoop_circle.png), "
                  "[β = 90° ellipse](../verification/results/hoop_ellipse_b90.png).", ""] + text + [""]
    if os.path.exists(os.path.join(args.fine, "validation.json")):
        with open(os.path.join(args.fine, "validation.json")) as f:
            fine = json.load(f)
        lines += ["## Convergence", "",
                  f"The same criteria at spacing {fine['spacing_m'] * 1e3:.1f} mm and platen speed "
                  f"{fine['platen_speed_m_s']} m/s:", "", "| check | coarse | fine | fine values |",
                  "|---|---|---|---|"]
        coarse = {c["name"]: c for c in val["checks"]}
        for c in fine["checks"]:
            lines.append(f"| `{c['name']}` | {'pass' if coarse[c['name']]['pass'] else 'FAIL'} | "
                         f"{'pass' if c['pass'] else 'FAIL'} | `{json.dumps(c['values'])}` |")
        lines.append("")
    failing = [c["name"] for c in val["checks"] if not c["pass"]]
    lines += ["## Where model and experiment disagree", "",
              "Failing at the CI resolution: " + (", ".join(f"`{n}`" for n in failing) or "none") + ".", ""]
    if os.path.exists(os.path.join(args.fine, "validation.json")):
        fine_failing = [c["name"] for c in fine["checks"] if not c["pass"]]
        lines += ["Failing at the fine resolution (one seed, so no 2-of-3 allowance): " +
                  (", ".join(f"`{n}`" for n in fine_failing) or "none") + ".", ""]
    notes = os.path.join(HERE, "DISAGREEMENTS.md")
    if os.path.exists(notes):
        with open(notes) as f:
            lines += [f.read().strip(), ""]
    with open(os.path.join(HERE, "REPORT.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("make_report: wrote tests/validation/REPORT.md")


if __name__ == "__main__":
    main()
