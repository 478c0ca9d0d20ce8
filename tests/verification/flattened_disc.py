#!/usr/bin/env python3
"""Verification of the flattened Brazilian disc (physics.md R50, issue 26): an elastic disc
loaded on two flats of angle 2 alpha. At the end of the loading the centre's tensile stress
sigma_xx (mean over the particles within 1 mm of the centre) is compared with the Hondros
arc-load value (2P / (pi D t)) (sin 2 alpha - alpha) / alpha, P the platen force, and the
summary's k(alpha) (Wang et al. 2004) with the same Hondros factor.

  flattened_disc.py --sphfrac BIN --out DIR [--angles 20 30] [--spacing M] [--json FILE]

alpha is the lattice's own (summary.json flat_angle_deg). Exits non-zero if a centre stress
or k(alpha) is more than --tolerance (default 3 %) off the Hondros value."""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys

import h5py

CASE = """[specimen]
shape = "flattened_disc"
diameter_m = {diameter}
flat_angle_deg = {angle}
particle_spacing_m = {spacing}
thickness_m = 0.0254

[material]
density_kg_m3 = 1600.0
young_modulus_Pa = 5.96e9
poisson_ratio = 0.2

[loading]
platen_speed_m_s = 0.1
contact = "frictionless"

[run]
target_axial_strain = 0.001
"""
CENTRE_RADIUS = 1e-3  # m


def hondros_factor(alpha):
    """Centre tension of a disc under radial pressure on two arcs of half-angle alpha, over 2P/(pi D t)."""
    return (math.sin(2.0 * alpha) - alpha) / alpha


def run(binary, out, angle, spacing, diameter):
    os.makedirs(out, exist_ok=True)
    case = os.path.join(out, f"flattened_{angle:g}.toml")
    with open(case, "w") as f:
        f.write(CASE.format(diameter=diameter, angle=angle, spacing=spacing))
    folder = os.path.join(out, f"flattened_{angle:g}")
    subprocess.run([binary, "run", case, "-o", folder, "--force", "--no-plots"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "history.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    snapshot = max(glob.glob(os.path.join(folder, "snapshot_*.h5")))
    with h5py.File(snapshot) as h:
        if int(h["step"][0]) != int(last["step"]):
            sys.exit(f"flattened_disc: the last snapshot ({snapshot}) is not at the history's last step")
        x0, stress, kind = h["reference_position_m"][:], h["stress_xx_yy_xy_zz_Pa"][:], h["kind"][:]
    centre = [stress[i][0] for i in range(len(kind))
              if kind[i] == 0 and math.hypot(x0[i][0], x0[i][1]) <= CENTRE_RADIUS]
    alpha = 0.5 * math.radians(summary["flat_angle_deg"])
    nominal = float(last["brazilian_stress_Pa"])  # 2P / (pi D t)
    return {"requested_flat_angle_deg": angle, "flat_angle_deg": summary["flat_angle_deg"],
            "nominal_stress_Pa": nominal, "centre_sigma_xx_Pa": sum(centre) / len(centre),
            "centre_particles": len(centre), "centre_over_nominal": sum(centre) / len(centre) / nominal,
            "hondros_factor": hondros_factor(alpha), "wang_k": summary["flattened_disc_strength_factor"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--angles", type=float, nargs="+", default=[20.0, 30.0])
    ap.add_argument("--spacing", type=float, default=0.5e-3)
    ap.add_argument("--diameter", type=float, default=0.04)
    ap.add_argument("--tolerance", type=float, default=0.03)
    ap.add_argument("--json")
    args = ap.parse_args()
    results, failed = [], False
    for angle in args.angles:
        r = run(args.sphfrac, args.out, angle, args.spacing, args.diameter)
        r["centre_vs_hondros"] = r["centre_over_nominal"] / r["hondros_factor"] - 1.0
        r["wang_vs_hondros"] = r["wang_k"] / r["hondros_factor"] - 1.0
        results.append(r)
        print(f"2 alpha = {r['flat_angle_deg']:.2f} deg (asked {angle:g}): centre sigma_xx / (2P/(pi D t)) = "
              f"{r['centre_over_nominal']:.4f} over {r['centre_particles']} particles; Hondros {r['hondros_factor']:.4f} "
              f"({100 * r['centre_vs_hondros']:+.2f} %); Wang k {r['wang_k']:.4f} ({100 * r['wang_vs_hondros']:+.2f} %)")
        failed |= abs(r["centre_vs_hondros"]) > args.tolerance or abs(r["wang_vs_hondros"]) > args.tolerance
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"spacing_m": args.spacing, "diameter_m": args.diameter, "results": results}, f, indent=1)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
