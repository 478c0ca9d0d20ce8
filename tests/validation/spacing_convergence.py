#!/usr/bin/env python3
"""Check 14 between two spacings of validate.py runs: for the intact specimen and each flaw
angle's seed-1 run found in both folders, the peak, the first tensile tip crack's axial
stress and each tip's kink (convergence.case_numbers), their changes from the coarse to the
fine spacing, and pass/fail against tolerances.

  spacing_convergence.py COARSE_DIR FINE_DIR [--peak 0.05] [--initiation 0.10] [--kink 15]
                         [--assert [CASE:]peak|initiation|kink ...] [--json FILE]

Exits non-zero if an asserted quantity fails (for CASE only, or for every case; a number
missing at either spacing fails too); the others are reported."""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convergence  # noqa: E402
import validate  # noqa: E402

CASES = ["intact", "beta30_seed1", "beta45_seed1", "beta60_seed1"]


def changes(coarse, fine, tolerance):
    """[(quantity, kind, change, pass)] with this script's tolerances; kind: peak, initiation, kink."""
    rows = convergence.check14(coarse, fine)
    kinds = ["peak", "initiation"] + ["kink"] * (len(rows) - 2)
    return [(q, kind, c, c is not None and abs(c) < tolerance[kind]) for (q, c, _), kind in zip(rows, kinds)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("coarse")
    ap.add_argument("fine")
    ap.add_argument("--peak", type=float, default=0.05)
    ap.add_argument("--initiation", type=float, default=0.10)
    ap.add_argument("--kink", type=float, default=15.0, help="deg")
    ap.add_argument("--assert", dest="asserted", action="append", default=[],
                    help="peak, initiation or kink, for every case or as CASE:QUANTITY")
    ap.add_argument("--json")
    args = ap.parse_args()
    tolerance = {"peak": args.peak, "initiation": args.initiation, "kink": args.kink}
    report, failed = {}, []
    for case in CASES:
        a, b = os.path.join(args.coarse, case), os.path.join(args.fine, case)
        if not (os.path.exists(os.path.join(a, "summary.json")) and os.path.exists(os.path.join(b, "summary.json"))):
            continue
        coarse, fine = convergence.case_numbers(validate.load(a)), convergence.case_numbers(validate.load(b))
        rows = changes(coarse, fine, tolerance)
        if case == "intact":
            rows = rows[:1]  # no flaw: no tip crack, no kink
        report[case] = {"coarse": {"peak_Pa": coarse["peak"], "initiation_Pa": coarse["initiation"],
                                   "kink_deg": coarse["kink"]},
                        "fine": {"peak_Pa": fine["peak"], "initiation_Pa": fine["initiation"], "kink_deg": fine["kink"]},
                        "changes": [{"quantity": q, "change": c, "pass": ok} for q, _, c, ok in rows]}
        for q, kind, c, ok in rows:
            value = "missing" if c is None else (f"{100 * c:+.1f} %" if kind != "kink" else f"{c:+.1f} deg")
            marked = kind in args.asserted or f"{case}:{kind}" in args.asserted
            print(f"{'PASS' if ok else 'FAIL'}  {case} {q}: {value}{' (asserted)' if marked else ''}")
            if marked and not ok:
                failed.append(f"{case} {q}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"coarse": args.coarse, "fine": args.fine, "tolerance": tolerance, "cases": report}, f, indent=1)
    if not report:
        sys.exit("spacing_convergence: no case finished in both folders")
    if failed:
        sys.exit("spacing_convergence: asserted criteria failed: " + ", ".join(failed))


if __name__ == "__main__":
    main()
