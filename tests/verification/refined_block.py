#!/usr/bin/env python3
"""Verification of local refinement under load (issue 27, docs/refinement.md): the intact
gypsum prism, elastic (no plasticity, no damage), compressed by its frictionless platens to a
small strain, whose exact stress field is uniform (sigma_yy = -F/A everywhere). A box zone
4 times finer (grading bands around it) sits at its centre. Reported for the uniform lattice,
the refined one with the plain pair gradient and with the gradient offsets (RF1): over the
solids within `--region` of the centre (the zone, its bands and the background next to
them), the largest and the 99th-percentile |sigma_yy / sigma_ref - 1|, sigma_ref the median
sigma_yy of all solids more than 20 mm from the platens; and sigma_ref against F/A.
Asserted: with the offsets (and the interface particles' corrected velocity gradient, RF2)
the 99th percentile stays within --tolerance (default 2 %) of the uniform lattice's, i.e. the
interfaces add no stress the uniform lattice does not have. --no-plain skips the plain run
(CI: it only shows what the offsets remove).
  refined_block.py --sphfrac BIN --out DIR [--ratio 4] [--strain 4e-4] [--no-plain] [--json FILE]"""
import argparse
import glob
import json
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(HERE, "..", "..", "cases")


def run(binary, out, case_text, overrides):
    os.makedirs(out, exist_ok=True)
    case = os.path.join(out, "case.toml")
    with open(case, "w") as f:
        f.write(case_text)
    cmd = [binary, "run", case, "-o", os.path.join(out, "run"), "--force", "--no-plots"]
    for o in overrides:
        cmd += ["--set", o]
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.exit(f"refined_block: {' '.join(cmd)} failed:\n{result.stdout}")
    with open(os.path.join(out, "run", "summary.json")) as f:
        summary = json.load(f)
    snapshot = sorted(glob.glob(os.path.join(out, "run", "snapshot_*.h5")))[-1]
    with h5py.File(snapshot) as s:
        kind = s["kind"][:]
        x = s["reference_position_m"][:][kind == 0]
        sigma_yy = s["stress_xx_yy_xy_zz_Pa"][:, 1][kind == 0]
        h = s["smoothing_length_m"][:][kind == 0]
    return summary, x, sigma_yy, h, result.stdout


def statistics(summary, x, sigma_yy, region):
    far = np.abs(x[:, 1]) < 0.5 * summary["loaded_height_m"] - 0.02
    reference = float(np.median(sigma_yy[far]))
    near = (np.abs(x[:, 0]) < region) & (np.abs(x[:, 1]) < region)
    error = np.abs(sigma_yy[near] / reference - 1.0)
    return {"sigma_ref_Pa": reference, "largest": float(error.max()), "p99": float(np.percentile(error, 99)),
            "particles_in_region": int(near.sum()), "particles": summary["particles"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ratio", type=int, default=4)
    ap.add_argument("--zone", type=float, default=8e-3, help="the zone's half side, m")
    ap.add_argument("--region", type=float, default=16e-3, help="half side of the region judged, m")
    ap.add_argument("--strain", type=float, default=4e-4)
    ap.add_argument("--tolerance", type=float, default=0.02)
    ap.add_argument("--no-plain", action="store_true")
    ap.add_argument("--json")
    args = ap.parse_args()
    with open(os.path.join(CASES, "gypsum_intact.toml")) as f:
        intact = f.read()
    zone = (f"\n[[refinement]]\nregion = \"box\"\nspacing_ratio = {args.ratio}\n"
            f"x_min_m = {-args.zone}\nx_max_m = {args.zone}\ny_min_m = {-args.zone}\ny_max_m = {args.zone}\n")
    common = ["material.plasticity=\"none\"", "material.damage=\"none\"", f"run.target_axial_strain={args.strain}",
              "output.snapshot_every_steps=0"]
    results = {}
    variants = [("uniform", intact, []), ("refined_plain", intact + zone, ["sph.gradient_offsets=false"]),
                ("refined_offsets", intact + zone, [])]
    for name, text, extra in [v for v in variants if not (args.no_plain and v[0] == "refined_plain")]:
        summary, x, sigma_yy, h, log = run(args.sphfrac, os.path.join(args.out, name), text, common + extra)
        stats = statistics(summary, x, sigma_yy, args.region)
        stats["F_over_A_Pa"] = -summary["peak_axial_stress_Pa"]
        stats["steps"] = summary["steps"]
        stats["wall_s"] = summary["wall_s"]
        results[name] = stats
        print(f"{name}: {stats['particles']} particles, {stats['steps']} steps, {stats['wall_s']:.0f} s; "
              f"sigma_ref {stats['sigma_ref_Pa'] / 1e6:.4f} MPa (F/A at the peak {stats['F_over_A_Pa'] / 1e6:.4f}); "
              f"within {args.region * 1e3:g} mm of the centre |sigma_yy/sigma_ref - 1| largest "
              f"{stats['largest']:.4f}, 99th percentile {stats['p99']:.4f}")
    excess = results["refined_offsets"]["p99"] - results["uniform"]["p99"]
    verdict = excess <= args.tolerance
    print(f"refined_block: with the offsets the 99th percentile exceeds the uniform lattice's by {excess:+.4f} "
          f"(allowed {args.tolerance}): {'pass' if verdict else 'FAIL'}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"ratio": args.ratio, "zone_half_side_m": args.zone, "region_m": args.region,
                       "strain": args.strain, "runs": results, "pass": verdict}, f, indent=1)
    return 0 if verdict else 1


if __name__ == "__main__":
    sys.exit(main())
