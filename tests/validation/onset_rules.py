"""Two (or more) softening-onset rules side by side over the spacings: each rule's validate.py
output folders (one per spacing, beta = 45 deg, seed 1), their peaks, first tip cracks and kinks
in OUT.json and their stress-strain curves in OUT.png.

  onset_rules.py OUT --rule "band slip" 1mm=DIR 0.5mm=DIR 0.25mm=DIR --rule "nonlocal" 1mm=DIR ...
"""
import argparse
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUN = "beta45_seed1"


def level_numbers(folder):
    summary = json.load(open(f"{folder}/{RUN}/summary.json"))
    checks = {c["name"]: c for c in json.load(open(f"{folder}/validation.json"))["checks"]}
    first_tip_crack = checks["check10e_beta45_wings_before_shear_and_peak"]["values"][0][0]
    kinks = checks["check10c_beta45_kink_angle"]["values"][0]
    return {"peak_Pa": summary["peak_axial_stress_Pa"], "strain_at_peak": summary["strain_at_peak"],
            "axial_strain_rate_per_s": summary["axial_strain_rate_per_s"],
            "first_tip_crack_Pa": None if first_tip_crack == float("inf") else first_tip_crack,
            "first_tensile_crack_distance_to_tip_m": checks["check10a_beta45_first_tensile_crack_at_a_tip"]["values"][0],
            "kinks_deg": {k[1]: k[0] for k in kinks}, "steps": summary["steps"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--rule", nargs="+", action="append", required=True, metavar="NAME LEVEL=DIR",
                    help="a rule's name, then its levels, coarse to fine")
    args = ap.parse_args()
    out = {"run": RUN, "rules": {}}
    fig, axes = plt.subplots(1, len(args.rule), figsize=(5 * len(args.rule), 4), sharey=True, squeeze=False)
    for ax, (name, *levels) in zip(axes[0], args.rule):
        rows = {}
        for item in levels:
            level, folder = item.split("=", 1)
            rows[level] = level_numbers(folder)
            history = list(csv.DictReader(open(f"{folder}/{RUN}/history.csv")))
            ax.plot([float(r["axial_strain"]) * 100 for r in history], [float(r["axial_stress_Pa"]) / 1e6 for r in history],
                    label=f"{level}: peak {rows[level]['peak_Pa'] / 1e6:.2f} MPa")
        names = list(rows)
        changes = {f"{a} -> {b}": rows[b]["peak_Pa"] / rows[a]["peak_Pa"] - 1 for a, b in zip(names, names[1:])}
        out["rules"][name] = {"levels": rows, "peak_changes": changes}
        print(name, {k: f"{v['peak_Pa'] / 1e6:.2f} MPa" for k, v in rows.items()},
              {k: f"{100 * v:+.1f} %" for k, v in changes.items()})
        ax.set_title(f"{RUN}: {name}")
        ax.set_xlabel("axial strain, %")
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("axial stress, MPa")
    fig.tight_layout()
    fig.savefig(args.out + ".png", dpi=110)
    with open(args.out + ".json", "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
