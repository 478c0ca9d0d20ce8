#!/usr/bin/python3
"""Check 11 (physics.md section 5) with local refinement (issue 27): the elastic hoop stress
around the Wong-sized ellipse (12.7 x 1.3 mm) at beta = 0, 45 and 90 deg, in the 0.65 mm
background of hole_stress.py, with a [[refinement]] zone around the flaw 4 and 8 times finer:
8 and 16 particles across the 1.3 mm aperture. Set-up, extraction and the two comparisons
(boundary: the closed form at the nearest boundary point; field: the full-field solution at
the particle's own position) are hole_stress.py's, at the finest spacing; today's solver
defaults (artificial stress off, gradient correction off: the refinement interfaces take
RF1-RF3). The tolerance of check 11: the tensile peak within 10 % and within one spacing.

  hole_stress_refined.py [--sphfrac BIN] [--out DIR] [--jobs N] [--reuse] [--json FILE]
"""
import argparse
import concurrent.futures
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import hole_stress as hs  # noqa: E402

BACKGROUND_M = 0.65e-3
RATIOS = (4, 8)
ZONE_DISTANCE_M = 1.3e-3  # around the flaw (its centre line widened by half the aperture)
CASES = ("ellipse_b0", "ellipse_b45", "ellipse_b90")


def refined_case_text(case, ratio):
    """hole_stress.py's case at the background spacing with the zone (its step limit and
    snapshot interval follow the finest particles' time step)."""
    return hs.case_text(case, BACKGROUND_M, False, {"sph": {"artificial_stress_epsilon": 0.0},
                                                     "refinement": {"spacing_ratio": ratio,
                                                                    "distance_m": ZONE_DISTANCE_M}})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sphfrac", default=os.path.join(HERE, "..", "..", "build", "openmp", "bin", "sphfrac"))
    ap.add_argument("--out", default=os.path.join(HERE, "..", "..", "build", "verification", "hole_stress_refined"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--json", default=os.path.join(HERE, "results", "hole_stress_refined.json"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    jobs = [(case, ratio) for ratio in sorted(RATIOS, reverse=True) for case in CASES]

    def work(job):
        case, ratio = job
        text, width = refined_case_text(case, ratio)
        name = f"{case}_bg{BACKGROUND_M * 1e3:g}mm_ratio{ratio}"
        outdir, wall = hs.run_one(args.sphfrac, args.out, name, text, args.reuse)
        finest = BACKGROUND_M / ratio
        res, _ = hs.analyse_run(outdir, case, finest, False, width)
        with open(os.path.join(outdir, "summary.json")) as f:
            summary = json.load(f)
        res.update({"name": name, "background_m": BACKGROUND_M, "spacing_ratio": ratio,
                    "particles": summary["particles"], "steps": summary["steps"], "wall_s": wall})
        print(f"hole_stress_refined: {name}: {summary['particles']} particles, {summary['steps']} steps, "
              f"{'reused' if wall is None else f'{wall:.0f} s'}", flush=True)
        return res

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        runs = list(pool.map(work, jobs))

    rows, checks = [], []
    for r in sorted(runs, key=lambda r: (r["case"], r["spacing_ratio"])):
        t, c = r["tensile"], r["compressive"]
        rows.append(f"| {r['case']} | {r['dp_m'] * 1e3:g} | {r['particles_across_aperture']:g} | "
                    f"{t['sim']:.3f} | {t['boundary']['analytic']:.3f} | {100 * t['boundary']['rel_err']:+.1f} % | "
                    f"{t['boundary']['position_err_dp']:.2f} | {t['field']['analytic']:.3f} | "
                    f"{100 * t['field']['rel_err']:+.1f} % | {t['field']['position_err_dp']:.2f} | "
                    f"{c['sim']:.3f} | {100 * c['boundary']['rel_err']:+.1f} % | {100 * c['field']['rel_err']:+.1f} % | "
                    f"{r['particles']} | {r['steps']} |")
        for cmp_ in ("boundary", "field"):
            checks.append({"name": f"{r['name']}_{cmp_}_tensile_peak_within_10pct",
                           "value": t[cmp_]["rel_err"], "pass": abs(t[cmp_]["rel_err"]) <= 0.10})
            checks.append({"name": f"{r['name']}_{cmp_}_tensile_position_within_1dp",
                           "value": t[cmp_]["position_err_dp"], "pass": t[cmp_]["position_err_dp"] <= 1.0})
    orders = {}
    for case in CASES:
        coarse, fine = (next(r for r in runs if r["case"] == case and r["spacing_ratio"] == k) for k in RATIOS)
        orders[case] = {cmp_: hs.order(abs(coarse["tensile"][cmp_]["rel_err"]), abs(fine["tensile"][cmp_]["rel_err"]),
                                       coarse["dp_m"], fine["dp_m"]) for cmp_ in ("boundary", "field")}
    print("| case | finest dp (mm) | across 2b | tens. sim | tens. exact (bdy) | err bdy | pos bdy (dp) | "
          "tens. exact (field) | err field | pos field (dp) | comp. sim | comp. err bdy | comp. err field | "
          "particles | steps |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print("convergence order of the tensile peak error, 8 -> 16 across:", json.dumps(orders))
    for c in checks:
        print(f"  {'pass' if c['pass'] else 'FAIL'}  {c['name']} ({c['value']:+.3f})")
    with open(args.json, "w") as f:
        json.dump({"check": "physics.md check 11 with [[refinement]] zones (issue 27)",
                   "background_m": BACKGROUND_M, "zone_distance_m": ZONE_DISTANCE_M, "runs": runs,
                   "convergence_order_tensile": orders, "checks": checks}, f, indent=1, default=float)


if __name__ == "__main__":
    main()
