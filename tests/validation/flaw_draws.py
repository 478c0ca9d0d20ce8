#!/usr/bin/env python3
"""Issue 25, item 2: the two Weibull flaw draws side by side across spacings. Each particle
draws the flaws of its own volume (R32, the default) or of one reference volume V_ref (R48,
material.flaw_reference_volume_m3). For each draw and spacing it runs the intact specimen,
the beta = 45 deg specimen (seed 1) and the flattened 40 mm disc (from 1 mm: coarser, its
flats are no lattice row), and reports the peak, the
first tensile tip crack's axial stress, the disc's sigma_t = k(alpha) 2F/(pi D t) against
sigma_t of its volume, and the per-particle weakest flaw (E eps_min of every solid particle,
from the run's peak state) as quantiles.

  flaw_draws.py --sphfrac BIN --out DIR [--spacings 2e-3 1e-3 5e-4] [--disc-spacings 1e-3 5e-4 2.5e-4]
                [--reference-volume 2.54e-8] [--cylinders full elastic_gk flattened]
                [--cylinder-thickness 0.01] [--platen-speed 0.25] [--jobs 2] [--json FILE] [--markdown FILE]

--cylinders runs the 3-D Brazilian cylinders (validate.py's variants, 1 mm, --cylinder-thickness
long) with each draw instead of the 2-D specimens, and reports check 12's 3-D numbers with the
weakest flaws.

Runs already finished in DIR are reused. Reports only: it asserts nothing."""
import argparse
import concurrent.futures
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convergence  # noqa: E402
import validate  # noqa: E402

QUANTILES = (0.01, 0.1, 0.5, 0.9)


def weakest_flaws(outdir):
    """Quantiles (Pa) of E eps_min over the solid particles, from the checkpoint's peak state."""
    import glob
    import h5py
    import numpy as np
    newest = max(glob.glob(os.path.join(outdir, "checkpoint_*.h5")))
    with h5py.File(newest, "r") as f:
        particles = f["peak/particles"]
        eps_min = np.asarray(particles["flaw_eps_min"])[np.asarray(particles["kind"]) == 0]
    return {f"q{int(100 * q):02d}_Pa": float(validate.YOUNG_MODULUS * np.quantile(eps_min, q)) for q in QUANTILES}


def numbers(case, r):
    summary = r["summary"]
    out = {"peak_Pa": summary["peak_axial_stress_Pa"], "solid_particles": summary["solid_particles"],
           "steps": summary["steps"], "weakest_flaw": weakest_flaws(r["dir"])}
    if case == "wong_flaw_45":
        out["initiation_Pa"] = convergence.case_numbers(r)["initiation"]
    if case == "brazilian_flattened_40":
        out.update(validate.disc_numbers(r, validate.DISCS[case]))
        out["sigma_t_over_sigma_t_of_volume"] = out["sigma_t_Pa"] / out["sigma_t_of_volume_Pa"]
    return out


def cylinders(args, draws):
    """validate.py's 3-D cylinder numbers for each draw, with the weakest flaws of each run."""
    report = {}
    for d, (draw, draw_keys) in enumerate(draws.items()):
        validate.EVERY_RUN_OVERRIDES[:] = draw_keys
        out = os.path.join(args.out, "R48" if d else "R32")
        options = argparse.Namespace(sphfrac=args.sphfrac, out=out, cylinder_thickness=args.cylinder_thickness,
                                     cylinder_variants=args.cylinders)
        report[draw] = validate.cylinder_3d_checks(options, lambda *_: None)
        for variant in args.cylinders:
            suffix = validate.CYLINDER_VARIANTS[variant][1]
            report[draw]["brazilian_cylinder" + suffix]["weakest_flaw"] = weakest_flaws(
                os.path.join(out, "brazilian_cylinder_40_3d" + suffix))
    validate.EVERY_RUN_OVERRIDES.clear()
    return report


def cylinder_markdown(report, draws):
    def number(x, form):
        return "–" if x is None else format(x, form)
    lines = ["| draw | cylinder | σ_BTS MPa (/ σ_t(V)) | first tension-driven record r/R | main crack plane angle / offset "
             "| weakest flaw q01 / q10 / q50 / q90 MPa |", "|---|---|---|---|---|---|"]
    for draw in draws:
        for variant, c in report[draw].items():
            weakest = " / ".join(f"{c['weakest_flaw'][k] / 1e6:.2f}" for k in sorted(c["weakest_flaw"]))
            lines.append(f"| {draw} | {variant} | {c['bts_Pa'] / 1e6:.2f} ({c['bts_Pa'] / c['sigma_t_of_volume_Pa']:.2f}) | "
                         f"{number(c['first_tension_driven_r_over_R'], '.2f')} | "
                         f"{number(c['main_crack_normal_angle_from_x_deg'], '.1f')}° / "
                         f"{number(c['main_crack_offset_over_R'], '.3f')} | {weakest} |")
    return "\n".join(lines) + "\n"


def markdown(report, draws):
    def mpa(x):
        return "–" if x is None else f"{x / 1e6:.2f}"

    def weakest(row):
        w = row["weakest_flaw"]
        return " / ".join(mpa(w[k]) for k in sorted(w))
    lines = ["| draw | spacing | intact peak | β = 45° peak | β = 45° first tip crack | weakest flaw q01 / q10 / q50 / q90 "
             "(β = 45°) |", "|---|---|---|---|---|---|"]
    for draw in draws:
        for dp, b45 in report[draw]["wong_flaw_45"].items():
            intact = report[draw]["gypsum_intact"][dp]
            lines.append(f"| {draw} | {1e3 * float(dp):g} mm | {mpa(intact['peak_Pa'])} | {mpa(b45['peak_Pa'])} | "
                         f"{mpa(b45.get('initiation_Pa'))} | {weakest(b45)} |")
    lines += ["", "| draw | spacing | flattened disc 2α | σ_t (/ σ_t(V)) | first tension-driven record r/R | main crack angle / offset "
              "| weakest flaw q01 / q10 / q50 / q90 |", "|---|---|---|---|---|---|---|"]
    for draw in draws:
        for dp, disc in report[draw]["brazilian_flattened_40"].items():
            crack = ("–" if disc["main_crack_angle_deg"] is None
                     else f"{disc['main_crack_angle_deg']:.1f}° / {disc['main_crack_offset_over_R']:.2f}")
            r_first = disc["first_tension_driven_r_over_R"]
            first = "–" if r_first is None else f"{r_first:.2f}"
            lines.append(f"| {draw} | {1e3 * float(dp):g} mm | {disc['flat_angle_deg']:.1f}° | {mpa(disc['sigma_t_Pa'])} "
                         f"({disc['sigma_t_over_sigma_t_of_volume']:.2f}) | {first} | {crack} | {weakest(disc)} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacings", type=float, nargs="+", default=[2e-3, 1e-3, 5e-4])
    ap.add_argument("--disc-spacings", type=float, nargs="+", default=[1e-3, 5e-4, 2.5e-4])
    ap.add_argument("--reference-volume", type=float, default=2.54e-8,
                    help="R48's V_ref, m^3 (default: the 1 mm plane particle of the 25.4 mm thick specimen)")
    ap.add_argument("--platen-speed", type=float, default=validate.shipped_platen_speed(),
                    help="uniaxial cases, each platen, m/s (default: the shipped speed)")
    ap.add_argument("--cylinders", nargs="+", choices=list(validate.CYLINDER_VARIANTS),
                    help="run the 3-D Brazilian cylinders of these variants instead of the 2-D specimens")
    ap.add_argument("--cylinder-thickness", type=float, default=10e-3, help="m (default: 10 layers)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json")
    ap.add_argument("--markdown")
    args = ap.parse_args()
    validate.REUSE = True
    draws = {"own volume (R32)": [], "reference volume (R48)": [f"material.flaw_reference_volume_m3={args.reference_volume}"]}
    if args.cylinders:
        report = cylinders(args, draws)
        table = cylinder_markdown(report, list(draws))
        report["reference_volume_m3"] = args.reference_volume
        write(args, report, table)
        return
    cases = {"gypsum_intact": [f"loading.platen_speed_m_s={args.platen_speed}"],
             "wong_flaw_45": [f"loading.platen_speed_m_s={args.platen_speed}", "material.seed=1"],
             "brazilian_flattened_40": []}
    spacings = {case: args.disc_spacings if case == "brazilian_flattened_40" else args.spacings for case in cases}
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for d, (draw, draw_keys) in enumerate(draws.items()):
            for case, keys in cases.items():
                for dp in sorted(spacings[case], reverse=True):
                    outdir = os.path.join(args.out, f"{'R48' if d else 'R32'}_{dp:g}_{case}")
                    overrides = [f"specimen.particle_spacing_m={dp}", "output.history_every_steps=20",
                                 "output.checkpoint_every_steps=100000000"] + keys + draw_keys
                    jobs[(draw, case, dp)] = pool.submit(validate.run, args.sphfrac, case, outdir, overrides, 1)
        report = {draw: {case: {f"{dp:g}": numbers(case, jobs[(draw, case, dp)].result()) for dp in spacings[case]}
                         for case in cases} for draw in draws}
    report["reference_volume_m3"] = args.reference_volume
    report["platen_speed_m_s"] = args.platen_speed
    write(args, report, markdown(report, list(draws)))


def write(args, report, table):
    print(table)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table)


if __name__ == "__main__":
    main()
