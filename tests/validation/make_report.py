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
        validate = [sys.executable, os.path.join(HERE, "validate.py"), "--sphfrac", args.sphfrac]
        subprocess.run(validate + ["--out", args.validation_dir], check=True)
        subprocess.run(validate + ["--out", args.fine, "--spacing", "1e-3", "--seeds", "1"], check=True)
    with open(os.path.join(args.validation_dir, "validation.json")) as f:
        val = json.load(f)
    figures = os.path.join(HERE, "figures")
    os.makedirs(figures, exist_ok=True)

    lines = ["# Validation report: single-flaw gypsum specimens (physics.md §5, checks 2, 9, 10)", "",
             "Regenerate with `tests/validation/make_report.py --sphfrac build/openmp/bin/sphfrac OUT` "
             "(the `validation` ctest label runs the coarse half and asserts the criteria that pass).", "",
             f"Resolution: particle spacing {val['spacing_m'] * 1e3:.1f} mm, platen speed "
             f"{val['platen_speed_m_s']} m/s per platen, Weibull seeds {val['seeds']}; DP φ = 30°, UCS-calibrated "
             "cohesion 10.77 MPa, ψ = 0, Grady–Kipp m = 9, σ_t = 3.2 MPa, spectral-split coupling.", "",
             "## Criteria", "", "| check | expectation | values per seed | result |", "|---|---|---|---|"]
    for c in val["checks"]:
        lines.append(f"| `{c['name']}` | {c['expectation']} | `{json.dumps(c['values'])}` | "
                     f"{'pass' if c['pass'] else '**FAIL**'} |")
    lines += ["", "## Per flaw angle (seed 1)", "",
              "| β | first crack | at (x, y) mm | tip distance mm | angle from flaw ° | from vertical ° | "
              "axial stress at initiation MPa | peak MPa | experiment (physics.md §4.4) |",
              "|---|---|---|---|---|---|---|---|---|"]
    for beta in (0, 30, 45, 60, 90):
        d = os.path.join(args.validation_dir, f"beta{beta}_seed1")
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        c = s["first_tensile_crack"]
        kind = "tensile" if c else "none"
        if c is None and s["first_shear_crack"]:
            c, kind = s["first_shear_crack"], "shear"
        where = f"({1e3 * c['x_m']:.1f}, {1e3 * c['y_m']:.1f})" if c else "–"
        stress = f"{c['axial_stress_Pa'] / 1e6:.1f}" if c else "–"
        lines.append(f"| {beta}° | {kind} | {where} | {fmt_mm(c and c['nearest_flaw_tip_distance_m'])} | "
                     f"{fmt_deg(c and c['angle_from_flaw_deg'])} | {fmt_deg(c and c['angle_from_vertical_deg'])} | "
                     f"{stress} | "
                     f"{s['peak_axial_stress_Pa'] / 1e6:.1f} | {OBSERVED[beta]} |")
        subprocess.run(["/usr/bin/python3", PLOT, d], check=True, stdout=subprocess.DEVNULL)
        for pic in ("damage_final.png", "plastic_final.png", "stress_strain.png"):
            shutil.copy(os.path.join(d, pic), os.path.join(figures, f"beta{beta}_{pic}"))
    lines += ["", "Pictures (seed 1, end of run): " + ", ".join(
        f"[β = {b}° damage](figures/beta{b}_damage_final.png)" for b in (0, 30, 45, 60, 90)) + "; "
        "κᵖ maps and stress–strain curves beside them in `figures/`.", ""]
    if os.path.exists(os.path.join(args.fine, "validation.json")):
        with open(os.path.join(args.fine, "validation.json")) as f:
            fine = json.load(f)
        lines += ["## Convergence", "",
                  f"The same criteria at spacing {fine['spacing_m'] * 1e3:.1f} mm and platen speed "
                  f"{fine['platen_speed_m_s']} m/s:", "", "| check | coarse | fine |", "|---|---|---|"]
        coarse = {c["name"]: c for c in val["checks"]}
        for c in fine["checks"]:
            lines.append(f"| `{c['name']}` | {'pass' if coarse[c['name']]['pass'] else 'FAIL'} | "
                         f"{'pass' if c['pass'] else 'FAIL'} |")
        lines.append("")
    failing = [c["name"] for c in val["checks"] if not c["pass"]]
    lines += ["## Where model and experiment disagree", "",
              "Failing at the CI resolution: " + (", ".join(f"`{n}`" for n in failing) or "none") + ".", ""]
    if os.path.exists(os.path.join(args.fine, "validation.json")):
        fine_failing = [c["name"] for c in fine["checks"] if not c["pass"]]
        lines += ["Failing at the fine resolution (one seed, so no 2-of-3 allowance): " +
                  (", ".join(f"`{n}`" for n in fine_failing) or "none") + ". At 1 mm the β = 0° first crack "
                  "sits just outside the central third, β = 90° grows small tensile cracks at the tips before 90 % "
                  "of the peak, and the β = 60° wings stop short of 12.7 mm by the 0.8 % safety strain.", ""]
    lines += [
              "- The initial kink angle at β = 45° and 60° comes out near the flaw plane (10–30°) instead of "
              "the 70 ± 25° of a sliding flaw: the line fit 1–3 spacings from the first cracked particle picks up "
              "damage that runs along the flaw face before the wing turns; the wings themselves turn vertical "
              "(check 10d) as the experiments show. The open 1.3 mm aperture also lowers the kink of real open "
              "flaws (physics.md 10c note).",
              "- The intact specimen and β = 90° have no softening: Drucker–Prager is perfectly plastic "
              "(physics.md default), so their peak is the yield plateau at the safety strain, ≈ 30.5 MPa, between "
              "the yield onset 26.6 MPa and the limit 34.5 MPa; the measured gypsum UCS is 34.5 MPa. "
              "Flawed specimens do fail past a peak (≈ 25–27 MPa) as wings and shear zones link to the platens.",
              "- The experimental numbers of physics.md §4 are recalled, not verified (physics.md §7.6).", ""]
    with open(os.path.join(HERE, "REPORT.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("make_report: wrote tests/validation/REPORT.md")


if __name__ == "__main__":
    main()
