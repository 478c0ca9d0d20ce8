#!/usr/bin/env python3
"""Verification of the flattened Brazilian disc (physics.md R50, issue 26): an elastic disc
loaded on two flats of angle 2 alpha by rigid frictionless flat platens. At the end of the
loading:
- statics, asserted: the stress field carries the measured platen force P across the
  horizontal mid-plane (sum of sigma_yy over the row through the centre, times dp t, against
  P) and has no net horizontal force across the vertical one (sum of sigma_xx over the column
  through the centre against its tensile part);
- the centre's tensile stress sigma_xx (mean over the particles within 1 mm of the centre) over
  2P/(pi D t), against an independent plane-strain finite-element solution of the same disc
  under the same rigid frictionless platens (disc_fem.py, body-fitted triangles; asserted
  within --fem-tolerance), and, reported, against Hondros' uniform arc pressure
  (sin 2 alpha - alpha) / sin alpha (P the arcs' resultant): a rigid platen presses hardest at
  the flat's edges, which lowers the centre's tension by 2-7 % (the finite elements show it);
- asserted: the summary's k(alpha) (Wang et al. 2004) against Hondros and against the finite
  elements under a uniform pressure on the flats, and the finite elements' arc load against
  Hondros (which checks the reference itself).
  flattened_disc.py --sphfrac BIN --out DIR [--angles 20 30] [--spacing M] [--json FILE]
alpha is the lattice's own (summary.json flat_angle_deg). Exits non-zero if a balance,
k(alpha) or the finite elements' arc load is more than --tolerance (default 3 %) off, or the
centre more than --fem-tolerance off the finite elements. (With Gray's artificial stress on,
the default until 2026-12-23, the centre matched Hondros within 0.2 % at 0.5 mm, but only
because the artificial stress carried part of the load: the constitutive stress then had a net
horizontal force of 11 % of its tensile part across the vertical mid-line.)"""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys

import h5py

import disc_fem

CASE = """[specimen]
shape = "flattened_disc"
diameter_m = {diameter}
flat_angle_deg = {angle}
particle_spacing_m = {spacing}
thickness_m = {thickness}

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
THICKNESS = 0.0254  # m, the case's thickness_m
FEM_SIZES = (4e-4, 2e-4)  # m, the finite-element meshes: the finer is the reference, the change its error (< 0.4 %)


def finite_elements(diameter, flat_angle_deg):
    """The centre factor of each loading on the finest mesh, and its change from the one before."""
    out = {}
    for loading in ("rigid_flats", "uniform_flats", "hondros_arcs"):
        values = [disc_fem.centre_factor(loading, diameter, flat_angle_deg, size)[0] for size in FEM_SIZES]
        out[loading] = {"value": values[-1], "mesh_change": values[-1] - values[-2]}
    return out


def run(binary, out, angle, spacing, diameter):
    os.makedirs(out, exist_ok=True)
    case = os.path.join(out, f"flattened_{angle:g}.toml")
    with open(case, "w") as f:
        f.write(CASE.format(diameter=diameter, angle=angle, spacing=spacing, thickness=THICKNESS))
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
    solid = [i for i in range(len(kind)) if kind[i] == 0]
    centre = [stress[i][0] for i in solid if math.hypot(x0[i][0], x0[i][1]) <= CENTRE_RADIUS]
    alpha = 0.5 * math.radians(summary["flat_angle_deg"])
    nominal = float(last["brazilian_stress_Pa"])  # 2P / (pi D t)
    force = float(last["platen_force_N"])
    # The lattice row and column through the centre (the lattice is centred: its nearest
    # row and column lie within dp / 2 of the axes), each particle standing for dp of it.
    y_row = min((x0[i][1] for i in solid), key=abs)
    x_column = min((x0[i][0] for i in solid), key=abs)
    row = [stress[i][1] for i in solid if abs(x0[i][1] - y_row) < 0.25 * spacing]
    column = [stress[i][0] for i in solid if abs(x0[i][0] - x_column) < 0.25 * spacing]
    carried = -sum(row) * spacing * THICKNESS
    net_horizontal = sum(column) * spacing * THICKNESS
    tension = sum(c for c in column if c > 0.0) * spacing * THICKNESS
    return {"requested_flat_angle_deg": angle, "flat_angle_deg": summary["flat_angle_deg"],
            "nominal_stress_Pa": nominal, "centre_sigma_xx_Pa": sum(centre) / len(centre),
            "centre_particles": len(centre), "centre_over_nominal": sum(centre) / len(centre) / nominal,
            "hondros_factor": disc_fem.hondros_factor(alpha), "wang_k": summary["flattened_disc_strength_factor"],
            "platen_force_N": force, "mid_plane_force_over_platen_force": carried / force,
            "net_horizontal_force_over_tension": net_horizontal / tension}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--angles", type=float, nargs="+", default=[20.0, 30.0])
    ap.add_argument("--spacing", type=float, default=0.5e-3)
    ap.add_argument("--diameter", type=float, default=0.04)
    ap.add_argument("--tolerance", type=float, default=0.03)
    ap.add_argument("--fem-tolerance", type=float, default=0.08,
                    help="the centre against the finite elements (measured -4.2 to -6.5 %% at 0.5 mm, -2.4 to -3.4 %% at 0.25 mm)")
    ap.add_argument("--json")
    args = ap.parse_args()
    results, failed = [], False
    for angle in args.angles:
        r = run(args.sphfrac, args.out, angle, args.spacing, args.diameter)
        fem = finite_elements(args.diameter, r["flat_angle_deg"])
        r["finite_elements"] = {"sizes_m": list(FEM_SIZES), **fem}
        r["centre_vs_finite_elements"] = r["centre_over_nominal"] / fem["rigid_flats"]["value"] - 1.0
        r["centre_vs_hondros"] = r["centre_over_nominal"] / r["hondros_factor"] - 1.0
        r["wang_vs_hondros"] = r["wang_k"] / r["hondros_factor"] - 1.0
        r["wang_vs_uniform_flats"] = r["wang_k"] / fem["uniform_flats"]["value"] - 1.0
        r["arcs_vs_hondros"] = fem["hondros_arcs"]["value"] / r["hondros_factor"] - 1.0
        results.append(r)
        print(f"2 alpha = {r['flat_angle_deg']:.2f} deg (asked {angle:g}): mid-plane force / platen force "
              f"{r['mid_plane_force_over_platen_force']:.4f}, net horizontal force / tensile part "
              f"{r['net_horizontal_force_over_tension']:+.4f}; centre sigma_xx / (2P/(pi D t)) = "
              f"{r['centre_over_nominal']:.4f} over {r['centre_particles']} particles, finite elements "
              f"{fem['rigid_flats']['value']:.4f} ({100 * r['centre_vs_finite_elements']:+.2f} %), Hondros "
              f"{r['hondros_factor']:.4f} ({100 * r['centre_vs_hondros']:+.2f} %, reported); Wang k {r['wang_k']:.4f} "
              f"({100 * r['wang_vs_hondros']:+.2f} % against Hondros, {100 * r['wang_vs_uniform_flats']:+.2f} % against "
              f"the finite elements' uniform pressure on the flats {fem['uniform_flats']['value']:.4f}); the finite "
              f"elements' arc load {fem['hondros_arcs']['value']:.4f} ({100 * r['arcs_vs_hondros']:+.2f} % against "
              f"Hondros)")
        failed |= (abs(r["mid_plane_force_over_platen_force"] - 1.0) > args.tolerance
                   or abs(r["net_horizontal_force_over_tension"]) > args.tolerance
                   or abs(r["wang_vs_hondros"]) > args.tolerance
                   or abs(r["wang_vs_uniform_flats"]) > args.tolerance
                   or abs(r["arcs_vs_hondros"]) > args.tolerance
                   or abs(r["centre_vs_finite_elements"]) > args.fem_tolerance)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"spacing_m": args.spacing, "diameter_m": args.diameter, "results": results}, f, indent=1)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
