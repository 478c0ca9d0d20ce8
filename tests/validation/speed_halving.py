#!/usr/bin/env python3
"""Issue 25, item 3 (physics.md R49): a case at a list of platen speeds, each run's peak, first
tensile crack and axial strain rate beside the Grady-Kipp transition rate its summary reports,
each halving's change of the peak (|change| < 3 % is quasi-static), and the peak the two
slowest runs extrapolate to at rest if it is linear in the speed. A disc adds check 12's
numbers (validate.disc_numbers), its strength being sigma_t.

  speed_halving.py --sphfrac BIN --out DIR --case CASE --speeds 0.1 0.05 ... [--set KEY=VALUE ...]
                   [--threads N] [--json FILE]

Run folders are DIR/CASE_vSPEED; finished ones are reused. Reports only: it asserts nothing."""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validate  # noqa: E402

DISC_DIAMETERS = {**validate.DISCS, **validate.PLAIN_DISCS}


def run(args, speed):
    outdir = os.path.join(args.out, f"{args.case}_v{speed:g}")
    return validate.run(args.sphfrac, args.case, outdir, [f"loading.platen_speed_m_s={speed}"] + args.overrides,
                        args.threads)


def numbers(case, r):
    s = r["summary"]
    first = s["first_tensile_crack"]
    out = {"peak_axial_stress_Pa": s["peak_axial_stress_Pa"], "axial_strain_rate_per_s": s["axial_strain_rate_per_s"],
           "grady_kipp_transition_strain_rate_per_s": s["grady_kipp_transition_strain_rate_per_s"],
           "first_tensile_crack_axial_stress_Pa": first["axial_stress_Pa"] if first else None,
           "steps": s["steps"], "wall_s": s["wall_s"], "threads": s["threads"]}
    if case in DISC_DIAMETERS:
        out.update(validate.disc_numbers(r, DISC_DIAMETERS[case]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--speeds", type=float, nargs="+", required=True, help="each platen, m/s, fastest first")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json")
    args = ap.parse_args()
    validate.REUSE = True
    speeds = sorted(args.speeds, reverse=True)
    runs = {f"{v:g}": numbers(args.case, run(args, v)) for v in speeds}
    strength = "sigma_t_Pa" if args.case in DISC_DIAMETERS else "peak_axial_stress_Pa"
    previous = None
    for v, n in runs.items():
        n["change_from_twice_the_speed"] = None if previous is None else n[strength] / previous - 1
        previous = n[strength]
        change = "" if n["change_from_twice_the_speed"] is None else f" ({100 * n['change_from_twice_the_speed']:+.1f} %)"
        print(f"{args.case} at {v} m/s: {strength} {n[strength] / 1e6:.2f} MPa{change}, strain rate "
              f"{n['axial_strain_rate_per_s']:.3g} 1/s (Grady-Kipp transition "
              f"{n['grady_kipp_transition_strain_rate_per_s']:.3g} 1/s)")
    # A collapse that takes a fixed time overshoots the quasi-static strength by an amount
    # proportional to the loading rate: then each halving's change halves, and the line
    # through the two slowest runs meets v = 0 at the quasi-static strength.
    at_rest = None
    if len(speeds) >= 2:
        (v1, s1), (v2, s2) = [(v, runs[f"{v:g}"][strength]) for v in speeds[-2:]]
        at_rest = s2 - v2 * (s1 - s2) / (v1 - v2)
        print(f"{args.case}: {strength} linear in v through the two slowest runs meets v = 0 at {at_rest / 1e6:.2f} MPa")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"case": args.case, "overrides": args.overrides, "strength": strength, "runs": runs,
                       "linear_extrapolation_to_rest_Pa": at_rest}, f, indent=1)


if __name__ == "__main__":
    main()
