#!/usr/bin/env python3
"""Why a criterion flips with the spacing (issue 12): one flaw angle at one spacing, run once
per modelling variant (tip shape, lattice, kernel, flaw cut, platen speed), judged by
validate.py's own check-10 functions. Writes results/variants_<beta>_<spacing>.json and .md.

  variants.py --sphfrac BIN --out DIR --beta 30 --spacing 1e-3 [--reuse]"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validate  # noqa: E402

VARIANTS = {  # name: overrides on top of validate.py's base ones
    "default": [],
    "rounded_tips": ['flaws[0].tip="rounded"'],
    "hexagonal_lattice": ['specimen.lattice="hexagonal"'],
    "jittered_lattice": ['specimen.lattice="jittered"'],
    "wendland_kernel": ['sph.kernel="wendland_c2"'],
    "no_flaw_cut": ['sph.flaw_cut="none"'],
    "half_platen_speed": ["loading.platen_speed_m_s=0.25"],
}


def judge(r, beta, spacing):
    reach = validate.tip_reach(spacing)
    first = validate.first_tip_cracks(r, reach)
    kinked = validate.kinked_tip_cracks(r, reach)
    initiation = validate.tip_initiation_stress(first)
    return {"peak_MPa": r["summary"]["peak_axial_stress_Pa"] / 1e6,
            "initiation_MPa": None if initiation is None else initiation / 1e6,
            "kinks": {name: (kinked[tip]["kink_angle_deg"], kinked[tip]["face"], kinked[tip]["particles"])
                      if tip in kinked else None for tip, name in validate.TIPS},
            "check10c": validate.kinks_pass(kinked, beta)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--beta", type=int, required=True)
    ap.add_argument("--spacing", type=float, required=True)
    ap.add_argument("--reuse", action="store_true")
    args = ap.parse_args()
    validate.REUSE = args.reuse
    base = [f"specimen.particle_spacing_m={args.spacing}", "output.history_every_steps=20",
            "loading.platen_speed_m_s=0.5", "material.seed=1"]
    results = {}
    for name, extra in VARIANTS.items():
        # later overrides win: the half-speed variant replaces the base speed
        r = validate.run(args.sphfrac, f"wong_flaw_{args.beta}", os.path.join(args.out, name), base + extra)
        results[name] = judge(r, args.beta, args.spacing)
        results[name]["overrides"] = extra
    tag = f"variants_beta{args.beta}_{args.spacing * 1e3:g}mm"
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    with open(os.path.join(HERE, "results", tag + ".json"), "w") as f:
        json.dump(results, f, indent=1)
    low, high = validate.kink_range(args.beta)
    lines = [f"β = {args.beta}°, spacing {args.spacing * 1e3:g} mm, seed 1 (`tests/validation/variants.py`); "
             f"kink of each tip's check-10c crack (deg, face, particles), range [{low}, {high}]:", "",
             "| variant | overrides | peak MPa | first tip crack MPa | upper tip | lower tip | 10c |",
             "|---|---|---|---|---|---|---|"]
    fmt = lambda k: "none" if k is None else f"{k[0]:.0f}, {k[1]}, {k[2]}"  # noqa: E731
    for name, v in results.items():
        init = "–" if v["initiation_MPa"] is None else f"{v['initiation_MPa']:.1f}"
        lines.append(f"| {name} | {', '.join(f'`{o}`' for o in v['overrides']) or '–'} | {v['peak_MPa']:.1f} | "
                     f"{init} | {fmt(v['kinks']['upper'])} | {fmt(v['kinks']['lower'])} | "
                     f"{'pass' if v['check10c'] else '**fail**'} |")
    with open(os.path.join(HERE, "results", tag + ".md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
