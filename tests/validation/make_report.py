#!/usr/bin/env python3
"""Regenerates tests/validation/REPORT.md and the pictures it refers to, over the particle
spacings of the convergence study (physics check 14).

  make_report.py WORK_DIR                                 reuses WORK_DIR/dp_<level>
  make_report.py --sphfrac BIN WORK_DIR [--levels L ...]  first runs validate.py --reuse for
                                                          each level (default: 2mm 1mm)

Levels: 2mm (three seeds, every flaw angle, the discs, the two-flaw cases), 1mm (seed 1, with
the two-flaw cases), 0.5mm (seed 1, beta 30 45 60), 0.25mm (seed 1, beta 45, no intact run);
the two finest are production runs of hours. A level without its
validation.json is reported as not run."""
import argparse
import glob
import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convergence  # noqa: E402
import validate  # noqa: E402  (the criteria, so the report judges them the same way)

ROOT = os.path.join(HERE, "..", "..")
PLOT = os.path.join(ROOT, "driver", "plot_results.py")
FIGURES = os.path.join(HERE, "figures")
BIN = "build/openmp/bin/sphfrac"
LEVELS = {  # name: (spacing as validate.py gets it, its other arguments)
    "2mm": ("2e-3", ["--seeds", "3", "--groups", "uniaxial", "brazilian", "two_flaw"]),
    "1mm": ("1e-3", ["--seeds", "1", "--groups", "uniaxial", "two_flaw"]),
    "0.5mm": ("5e-4", ["--seeds", "1", "--betas", "30", "45", "60"]),
    "0.25mm": ("2.5e-4", ["--seeds", "1", "--betas", "45", "--no-intact"]),
}
CI_LEVELS = ["2mm", "1mm"]
KNOWN_KEYS = {"spacing_m", "platen_speed_m_s", "seeds", "betas", "checks", "strength_ratios", "runs",
              "unresolved_flaws", "brazilian", "coalescence"}
CRACK_TYPE_COLOURS = "red tensile, blue shear, purple shear then tensile"
OBSERVED = {
    0: "tensile cracks from the middle of the flaw faces, growing vertically; shear/tensile cracks near the tips later",
    30: "tensile wing cracks at/near both tips; coplanar/oblique shear cracks from the tips later",
    45: "tensile wing cracks at the tips (the classic case); shear cracks from the tips; coalescence-type failure",
    60: "wing cracks at the tips; shear cracks more prominent",
    90: "little or no tip cracking; failure like the intact specimen",
}


def beta_of(folder):
    """45 from a run folder named beta45_seed1."""
    return int(folder[len("beta"):].split("_")[0])


class Level:
    """One spacing: its validation.json (None if validate.py has not finished there) and every
    run folder in it that has finished (summary.json written), loaded by validate.load."""

    def __init__(self, work_dir, name):
        self.name = name
        self.spacing = float(LEVELS[name][0])
        self.label = f"{self.spacing * 1e3:g} mm"
        folder = os.path.join(work_dir, f"dp_{name}")
        self.val = None
        if os.path.exists(os.path.join(folder, "validation.json")):
            with open(os.path.join(folder, "validation.json")) as f:
                self.val = json.load(f)
        self.runs = {os.path.basename(os.path.dirname(p)): validate.load(os.path.dirname(p))
                     for p in sorted(glob.glob(os.path.join(folder, "*", "summary.json")))}
        self.checks = {c["name"]: c for c in self.val["checks"]} if self.val else {}

    @property
    def betas(self):
        if self.val and "betas" in self.val:
            return self.val["betas"]
        return sorted({beta_of(n) for n in self.runs if n.startswith("beta")})

    def failing(self):
        return [n for n, c in self.checks.items() if not c["pass"]]

    def status(self):
        if not self.val:
            return "**not run** (no validation.json)"
        if abs(self.val["spacing_m"] / self.spacing - 1) > 1e-9:
            return f"**validation.json is for {self.val['spacing_m'] * 1e3:g} mm**"
        return "validated"


def validate_args(name, out, binary):
    spacing, extra = LEVELS[name]
    return ["--sphfrac", binary, "--out", os.path.join(out, f"dp_{name}"), "--spacing", spacing] + extra + ["--reuse"]


def fmt_mm(v):
    return "–" if v is None else f"{1e3 * v:.2f}"


def fmt_deg(v):
    return "–" if v is None else f"{v:.0f}"


def fmt_mpa(v):
    return "–" if v is None else f"{v / 1e6:.1f}"


def case_label(case):
    return case if case == "intact" else f"β = {case[4:]}°"


def table(header, rows):
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + \
        ["| " + " | ".join(str(v) for v in row) + " |" for row in rows]


def header_section(levels):
    tests = "tests/validation/make_report.py"
    production = [" ".join(["tests/validation/validate.py"] + validate_args(n, "OUT", BIN))
                  for n in LEVELS if n not in CI_LEVELS]
    return ["# Validation report: gypsum specimens with one and two flaws, Brazilian discs (physics.md §5, "
            "checks 2, 9–14)", "",
            "Regenerate with:", "", "```",
            "# the CI levels, 2 mm and 1 mm (minutes), then the report:",
            f"{tests} --sphfrac {BIN} OUT",
            "# the production levels (hours each; --reuse keeps every finished run):"] + production + [
            "# the report from whatever OUT/dp_* holds (or run every level first with --levels):",
            f"{tests} OUT",
            f"{tests} --sphfrac {BIN} OUT --levels {' '.join(LEVELS)}",
            "```", "",
            "The `validation` ctest label runs the 2 mm level (β = 30°, 45°, 60°, three seeds), β = 30°, 45°, "
            "60° and the intact specimen at 1 mm with check 14 between the two, the β = 0° and 90° controls "
            "at 1 mm, the discs at their own 0.5 mm, the two-flaw cases at 2 mm, the 3-D prism and "
            "cylinder, and asserts the criteria that pass.", "",
            "Model: DP φ = 30°, UCS-calibrated cohesion c₀ = 10.77 MPa, ψ = 0, crack-band cohesion softening "
            "(R47: c = c₀ up to κᵖ = 0.01 with κᵖ averaged over R = 3 mm at 0.01 too, the nonlocal onset, "
            "then down to 0.2 c₀ with G_II = 139.07 J/m² over a band 3 spacings "
            "wide, i.e. −1 GPa per unit κᵖ at 1 mm, −0.5 GPa at 0.5 mm, −2 GPa at 2 mm), Grady–Kipp m = 9, "
            "σ_t = 3.2 MPa, flaws by particle volume (R32), spectral-split coupling.", "", "## Levels", ""] + table(
        ["spacing", "status", "platen speed m/s", "seeds", "β run", "β the solver refused", "finished run folders"],
        [[lv.label, lv.status(),
          lv.val["platen_speed_m_s"] if lv.val else "–", lv.val["seeds"] if lv.val else "–",
          ", ".join(f"{b}°" for b in lv.betas) or "–", refused(lv), ", ".join(lv.runs) or "none"]
         for lv in levels]) + [""]


def refused(level):
    """Flaw angles validate.py could not run at this level (the flaw lies between lattice sites)."""
    unresolved = (level.val or {}).get("unresolved_flaws") or {}
    return "; ".join(f"{b}°: {why}" for b, why in sorted(unresolved.items(), key=lambda kv: int(kv[0]))) or "–"


def criteria_section(level):
    lines = ["## Criteria (2 mm)", ""]
    if not level.val:
        return lines + ["The 2 mm level was not run.", ""]
    return lines + table(["check", "expectation", "values per seed", "result"],
                         [[f"`{c['name']}`", c["expectation"], f"`{json.dumps(c['values'])}`",
                           "pass" if c["pass"] else "**FAIL**"] for c in level.val["checks"]]) + [""]


def tip_row(beta, seed, tip, name, crack):
    if crack is None:
        return [f"{beta}°", seed, name] + ["–"] * 10 + ["no crack"]
    low, high = validate.kink_range(beta)
    return [f"{beta}°", seed, name, fmt_mpa(crack["axial_stress_Pa"]),
            f"({1e3 * crack['x_m']:.2f}, {1e3 * crack['y_m']:.2f})", fmt_mm(crack["nearest_flaw_tip_distance_m"]),
            fmt_deg(crack["kink_angle_deg"]), crack["face"] or "–", crack["branch"] or "–", crack["kink_particles"],
            fmt_deg(crack["angle_overall_from_vertical_deg"]), fmt_mm(crack["length_m"]), f"[{low}, {high}]",
            "pass" if validate.kink_passes(tip, crack, beta) else "**fail**"]


def tip_crack_section(levels):
    lines = ["## Tip cracks per flaw angle, seed and tip", "",
             "Measured on the particles' reference (initial) positions from the per-particle crack records: "
             "initiation = the crack's earliest particle; kink = the line through its particles cracked while "
             "the crack is inside the tip zone max(3 mm, 3 Δp), signed positive toward σ₁, from the flaw "
             "plane's extension beyond the tip. Revised check 10c range: [(90° − β) − 25°, 90°]. Each tip's row is "
             f"the crack check 10c judges: its earliest tensile crack of at least {validate.MIN_KINK_PARTICLES} "
             "particles (a crack of 2–3 particles gives only a lattice direction; this rule was set after "
             "seeing β = 60° at 2 mm fit 120° to two particles).", ""]
    header = ["β", "seed", "tip", "stress at initiation MPa", "at (x, y) mm", "tip distance mm", "kink °", "face",
              "branch", "particles fitted", "overall from vertical °", "length mm", "10c range °", "10c"]
    for level in levels:
        if not level.val:
            lines += [f"Spacing {level.label}: not run.", ""]
            continue
        rows, reach = [], validate.tip_reach(level.val["spacing_m"])
        for beta in [b for b in (30, 45, 60) if b in level.betas]:
            for seed in level.val["seeds"]:
                run = level.runs.get(f"beta{beta}_seed{seed}")
                tips = validate.kinked_tip_cracks(run, reach) if run else {}
                rows += [tip_row(beta, seed, tip, name, tips.get(tip)) for tip, name in validate.TIPS]
        lines += [f"Spacing {level.label}:", ""] + table(header, rows) + [""]
    return lines


def first_crack_row(beta, summary):
    c, kind = summary["first_tensile_crack"], "tensile"
    if c is None:
        c = summary["first_shear_crack"]
        kind = c["type"] if c else "none"
    return [f"{beta}°", kind, f"({1e3 * c['x_m']:.1f}, {1e3 * c['y_m']:.1f})" if c else "–",
            fmt_mm(c and c["nearest_flaw_tip_distance_m"]), fmt_deg(c and c["kink_angle_deg"]),
            (c and c["branch"]) or "–", fmt_deg(c and c["angle_from_vertical_deg"]),
            fmt_mpa(c and c["axial_stress_Pa"]), fmt_mpa(summary["peak_axial_stress_Pa"]), OBSERVED.get(beta, "–")]


def plot_run(run, prefix):
    """driver/plot_results.py's pictures of one run, copied into figures/ as prefix_<picture>."""
    subprocess.run(["/usr/bin/python3", PLOT, run["dir"]], check=True, stdout=subprocess.DEVNULL)
    for pic in ("damage_final.png", "crack_type.png", "crack_time.png", "stress_strain.png"):
        shutil.copy(os.path.join(run["dir"], pic), os.path.join(FIGURES, f"{prefix}_{pic}"))


def per_angle_section(level):
    lines = ["## Per flaw angle (seed 1, 2 mm)", ""]
    betas = [b for b in level.betas if f"beta{b}_seed1" in level.runs]
    if not level.val or not betas:
        return lines + ["No flawed run at 2 mm." if level.val else "The 2 mm level was not run.", ""]
    for beta in betas:
        plot_run(level.runs[f"beta{beta}_seed1"], f"beta{beta}")
    links = {pic: ", ".join(f"[β = {b}°](figures/beta{b}_{pic}.png)" for b in betas)
             for pic in ("crack_type", "damage_final")}
    return lines + table(["β", "first crack", "at (x, y) mm", "tip distance mm", "kink °", "branch",
                          "from vertical °", "axial stress at initiation MPa", "peak MPa",
                          "experiment (physics.md §4.4)"],
                         [first_crack_row(b, level.runs[f"beta{b}_seed1"]["summary"]) for b in betas]) + [
        "", f"Pictures (seed 1, 2 mm): crack type on reference positions ({CRACK_TYPE_COLOURS}): "
        f"{links['crack_type']}; damage at the end of the run (current positions): "
        f"{links['damage_final']}; crack-time maps and stress–strain curves beside them in `figures/`.", ""]


def strength_section(levels):
    validated = [lv for lv in levels if lv.val]
    betas = sorted({int(b) for lv in validated for b in lv.val.get("strength_ratios", {})})

    def ratio(level, beta):
        values = level.val.get("strength_ratios", {}).get(str(beta)) if level.val else None
        return f"{sum(values) / len(values):.3f}" if values else "–"

    def intact_peak(level):
        intact = level.runs.get("intact") if level.val else None
        return fmt_mpa(intact and intact["summary"]["peak_axial_stress_Pa"])

    rows = [["intact peak MPa"] + [intact_peak(lv) for lv in levels]]
    rows += [[f"β = {b}°: peak / intact peak"] + [ratio(lv, b) for lv in levels] for b in betas]
    return ["## Strength ratios", "",
            "Peak axial stress of the flawed specimen over the intact peak at the same spacing, mean over the "
            "level's seeds (validation.json's `strength_ratios`); – where not run.", ""] + table(
        [""] + [lv.label + ("" if lv.val else " (not run)") for lv in levels], rows) + [""]


def hole_stress_section():
    hole = os.path.join(ROOT, "tests", "verification", "results", "hole_stress.md")
    if not os.path.exists(hole):
        return []
    with open(hole) as f:
        text = f.read().strip().splitlines()
    if text and text[0].startswith("# "):
        text = text[1:]
    return ["## Check 11: elastic stress around an open flaw", "",
            "From `tests/verification/hole_stress.py` (results in `tests/verification/results/`, the spacings "
            "in the table are the ones run; `--quick` is the CI subset). Pictures: "
            "[circle](../verification/results/hoop_circle.png), "
            "[β = 90° ellipse](../verification/results/hoop_ellipse_b90.png).", ""] + text + [""]


def bending_section():
    """Check 16 from results/three_point_bending.json (tests/validation/three_point_bending.py)."""
    path = os.path.join(HERE, "results", "three_point_bending.json")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        result = json.load(f)
    rows = [[f"{r['spacing_m'] * 1e3:g} mm", str(r["particles"]), f"{r['peak_load_N']:.1f}",
             f"{r['deflection_at_peak_m'] * 1e3:.3f}", f"{r['crack_mouth_opening_at_peak_m'] * 1e3:.3f}",
             f"{r['fracture_energy_J_m2']:.1f}", f"{r['fracture_toughness_Pa_sqrt_m'] / 1e6:.3f}",
             f"{r['crack_reach_of_ligament']:.2f}", f"{r['final_load_over_peak']:.3f}"] for r in result["runs"]]
    return ["## Check 16: notched three-point-bending beam", "",
            "`cases/three_point_bending.toml` (span 160 mm, depth 40 mm, notch 20 mm; the shipped gypsum) by "
            "`tests/validation/three_point_bending.py`: G_F is the work of fracture (load against the mid-span "
            "deflection relative to the supports) over the ligament (RILEM 50-FMC), K_Ic the ASTM E399 value at "
            "the peak load. Check 16's bar: the same G_F at three "
            f"spacings to ±10 %; spread here {100 * result['fracture_energy_spread']:.1f} %. "
            "[Load–deflection](figures/three_point_bending_load_deflection.png).", "",
            *table(["spacing", "particles", "peak load N", "deflection at peak mm", "CMOD at peak mm", "G_F J/m²",
                    "K_Ic MPa√m", "crack reach (ligament)", "final load / peak"], rows), "",
            "The same beam elastic, compliance over the continuum's (deflection: beam theory with shear plus "
            "the notch by Castigliano from ASTM E399's factor; crack-mouth opening: Tada's V1): " +
            "; ".join(f"{e['spacing_m'] * 1e3:g} mm: deflection {e['deflection_compliance_over_continuum']:.3f}, "
                      f"CMOD {e['crack_mouth_opening_compliance_over_continuum']:.3f}" for e in result["elastic"]) + ".",
            ""]


def fmt_ms(v):
    return "–" if v is None else f"{1e3 * v:.3f}"


def disc_outline(diameter):
    """The disc's circle, x and y in mm."""
    angles = [2 * math.pi * k / 128 for k in range(129)]
    return [500 * diameter * math.cos(a) for a in angles], [500 * diameter * math.sin(a) for a in angles]


def first_of(d):
    centre, crush = d["first_central_tension_driven_s"], d["crushing_s"]
    if centre is None:
        return "neither" if crush is None else "crushing"
    return "central crack" if crush is None or centre < crush else "crushing"


def disc_row(level, case, d):
    judged = case in validate.DISCS

    def marked(text, criterion):
        return f"{text} ({check_mark(level, f'check12_{case}_{criterion}')})" if judged else text

    at = d["first_shear_record_near_platen_at_mm"]
    shear_at = "" if at is None else f" at ({at[0]:.2f}, {at[1]:.2f})"
    loading = {"flattened": f"2α = {d['flat_angle_deg'] or 0:.1f}°", "jaws": "curved jaws",
               "plain": "plain"}[d.get("loading", "flattened" if d["flat_angle_deg"] else "plain")]
    arc = d.get("contact_arc_at_peak_deg")
    return [f"{1e3 * d['diameter_m']:g}, {loading}", "–" if arc is None else f"{arc:.1f}",
            f"{d['sigma_t_Pa'] / 1e6:.2f}",
            f"{d['sigma_t_of_volume_Pa'] / 1e6:.2f}",
            marked(f"{d['sigma_t_Pa'] / d['sigma_t_of_volume_Pa']:.3f}", "sigma_t_of_the_order_of_sigma_t_of_its_volume"),
            marked("–" if d["first_tension_driven_r_over_R"] is None else f"{d['first_tension_driven_r_over_R']:.2f}",
                   "first_tensile_damage_near_centre"),
            marked(("–" if d["main_crack_angle_deg"] is None else f"{d['main_crack_angle_deg']:.1f}°") + ", " +
                   ("–" if d["main_crack_offset_over_R"] is None else f"{d['main_crack_offset_over_R']:.3f}"),
                   "main_crack_along_loaded_diameter"),
            fmt_ms(d["first_central_tension_driven_s"]), fmt_ms(d["crushing_s"]),
            marked(first_of(d), "crushing_after_central_crack"),
            fmt_ms(d["first_shear_record_near_platen_s"]) + shear_at, f"{d['wall_s']:.0f}"]


def size_effect_line(level, loading, check_name):
    small, large = (level.val["brazilian"][c] for c in validate.DISC_LOADINGS[loading])
    return (f"Size effect ({loading} discs): measured σ_t(54 mm) / σ_t(40 mm) = "
            f"{large['sigma_t_Pa'] / small['sigma_t_Pa']:.3f}; Weibull predicts σ_t(V_54) / σ_t(V_40) = "
            f"(V_40 / V_54)^(1/9) = {large['sigma_t_of_volume_Pa'] / small['sigma_t_of_volume_Pa']:.3f} "
            f"(`{check_name}`, measured < 1: {check_mark(level, check_name)}).")


def disc_figure(level, case):
    run = level.runs[case]
    convergence.crack_type_map(f"{case}: crack type at the end (reference positions)", run,
                               os.path.join(FIGURES, f"{case}_crack_type.png"),
                               outline=disc_outline(level.val["brazilian"][case]["diameter_m"]))
    return f"[D = {1e3 * level.val['brazilian'][case]['diameter_m']:g} mm](figures/{case}_crack_type.png)"


def brazilian_section(levels):
    lines = ["## Check 12: Brazilian discs", ""]
    level = next((lv for lv in levels if lv.val and "brazilian" in lv.val), None)
    if level is None:
        return lines + ["Not run (validate.py `--groups brazilian`).", ""]
    discs = level.val["brazilian"]
    spacings = ", ".join(sorted({f"{1e3 * level.runs[c]['summary']['particle_spacing_m']:g} mm"
                                 for c in discs if c in level.runs}))
    lines += [f"The discs run in the {level.label} level's validate.py pass, so their run folders are "
              f"`WORK_DIR/dp_{level.name}/<case>`, but at the discs' own case-file spacing ({spacings}) and platen "
              "speed, not at the level's. Check 12 (revised 2026-12-23) judges the flattened discs (R50) and those "
              "between the ISRM's curved jaws (radius 1.5 R), and reports the plain discs on flat platens "
              "(contact-dominated) unmarked. Contact arc: the arc at the centre subtended by twice the contact "
              "half-width, twice the RMS distance of the platens' reaction from the loading axis (a Hertz "
              "pressure's half-width). σ_t = k(α) 2 F_peak / (π D t) for a "
              "flattened disc, 2 F_peak / (π D t) between jaws or flat platens; σ_t of its volume = 3.2 MPa (V_prism / "
              "V_disc)^(1/9), criterion [0.7, 1.5]. A crack record is tension-driven when the particle's largest "
              "undamaged principal stress at its first record is tensile: a tensile crack, or Drucker–Prager "
              "yielding under the undamaged stress of a particle already damaging in tension (the disc centre's "
              "records are of this kind). First tension-driven record: its distance from the centre over R "
              f"(criterion ≤ {validate.CENTRAL_REACH}). Crushing: compressive shear records (all principal "
              f"stresses compressive) near a platen (|y| ≥ R/2) linked across {validate.CRUSH_EXTENT} R; the first "
              "shear record near a platen (a flat's corner yielding) is shown beside it. Main crack: the line "
              "fitted to the largest linked cluster of the particles whose first record is tension-driven within "
              "|y| ≤ R/2 in the last snapshot (at a disc's centre Drucker–Prager yields under tension-dominated "
              "stress before or instead of the Grady–Kipp cracks, which alone are a scatter along the split), its "
              "angle from "
              "the loaded (vertical) diameter and its distance from the centre over R (criterion ≤ 10°, ≤ 0.1). "
              "Marks: the check 12 criteria (`check12_<case>_*`).", ""]
    lines += table(["D mm, loading", "contact arc at the peak °", "σ_t MPa", "σ_t of its volume MPa", "σ_t / σ_t(V)",
                    "first tension-driven record r / R", "main crack: angle from the loaded diameter, offset / R",
                    "first central tension-driven record ms", "crushing ms", "first",
                    "first shear record near a platen ms (at x, y mm)", "wall s"],
                   [disc_row(level, c, d) for c, d in discs.items()])
    for loading, check_name in validate.SIZE_EFFECT_CHECKS.items():
        if all(c in discs for c in validate.DISC_LOADINGS[loading]):
            lines += ["", size_effect_line(level, loading, check_name)]
    links = ", ".join(disc_figure(level, c) for c in discs if c in level.runs)
    return lines + ["", f"Crack type at the end of each disc run on reference positions ({CRACK_TYPE_COLOURS}; "
                    f"black: the disc's outline): {links}.", ""]


def geometry_name(case, kind):
    """wong_two_flaw_2a_30_0 -> 2a-30-0, stepped: Wong & Einstein's L-beta-alpha name and the kind."""
    return f"{case[len('wong_two_flaw_'):].replace('_', '-')}, {kind}"


def tips_met(tips):
    """[1, 2] -> 1, 2 (inner/inner): tip 2 * flaw + t; the inner tips are 1 and 2; None = on a face."""
    names = ["face" if t is None else "inner" if t in (1, 2) else "outer" for t in tips]
    return ", ".join("–" if t is None else str(t) for t in tips) + f" ({'/'.join(names)})"


def coalescence_row(level, case, kind, row):
    c, run = row["coalescence"], level.runs.get(f"{case}_seed{row['seed']}")
    head = [geometry_name(case, kind), row["seed"], fmt_mpa(row["peak_Pa"])]
    if c is None:
        return head + ["no coalescence"] + ["–"] * 7
    after_peak = None if run is None else c["time_s"] - validate.time_at_peak(run)
    return head + [fmt_mpa(c["axial_stress_Pa"]), f"{row['stress_over_peak']:.3f}",
                   "–" if after_peak is None else f"{1e3 * after_peak:+.3f}",
                   f"({1e3 * c['x_m']:.1f}, {1e3 * c['y_m']:.1f})", tips_met(c["tips"]), "/".join(c["faces"]),
                   c["mechanism"], len(c["cracks"])]


def history_interval(level):
    """ms between the last two history rows of the level's first two-flaw run (the peak time's resolution)."""
    run = next((level.runs[f"{case}_seed{row['seed']}"] for case, result in level.val["coalescence"].items()
                for row in result["runs"] if f"{case}_seed{row['seed']}" in level.runs), None)
    return "–" if run is None else fmt_ms(run["history"][-1]["time_s"] - run["history"][-2]["time_s"])


def coalescence_level(level):
    results = level.val["coalescence"]
    rows = [coalescence_row(level, case, r["geometry"], row) for case, r in results.items() for row in r["runs"]]
    marks = "; ".join(f"{geometry_name(case, r['geometry'])} "
                      f"{check_mark(level, f'check13_{case}_inner_tips_coalesce_by_peak')}"
                      for case, r in results.items())
    return [f"### {level.label}", ""] + table(
        ["geometry (L-β-α)", "seed", "peak MPa", "coalescence MPa", "coalescence / peak",
         "coalescence − peak time ms", "at (x, y) mm", "tips met", "faces", "mechanism", "cracks in the chain"],
        rows) + [
        "", f"History sampled every {history_interval(level)} ms (the peak time's resolution). Check 13 (the inner "
        f"tips 1 and 2 linked at or before the peak time, in 2 seeds or the level's only one): {marks}.", ""]


def coalescence_figure(level, case, result):
    c = next((row["coalescence"] for row in result["runs"] if row["seed"] == 1), None)
    mark = c and ("coalescence", 1e3 * c["x_m"], 1e3 * c["y_m"])
    convergence.crack_type_map(f"{geometry_name(case, result['geometry'])}, seed 1, {level.label}: crack type at the "
                               "end", level.runs[f"{case}_seed1"], os.path.join(FIGURES, f"{case}_crack_type.png"),
                               mark=mark)
    return f"[{geometry_name(case, result['geometry'])}](figures/{case}_crack_type.png)"


def coalescence_section(levels):
    lines = ["## Check 13: two-flaw coalescence (Wong & Einstein 2009 L-beta-alpha geometries)", "",
             "Two open flaws 12.7 mm long at β = 30°, their inner tips a ligament L = 2a = 12.7 mm apart along the "
             "bridging angle α (2a-30-30 coplanar, 2a-30-0 stepped, 2a-30-90 stacked: the wings grow toward each "
             "other), run at each level's spacing over its seeds. Coalescence (driver/crack_analysis.hpp): the "
             "first moment a chain of linked cracks borders both flaws, at the platen stress of that step; its "
             "point is the particle that completed the bridge (reference position). Tips met: tip 2 · flaw + t "
             "(t = 0 the tip at −half length, 1 at +half length), so the inner tips are 1 and 2 and the outer "
             "ones 0 and 3; – where the chain meets a face outside the tip zones. Faces: where the chain meets "
             "each flaw. Mechanism: the crack types of the chain (tensile or shear when all of one type, else "
             "mixed). Coalescence − peak time: negative before the peak, the peak time being that of the "
             "largest axial stress in the run's history.csv. physics.md §4.3's nine coalescence categories "
             "could not be read, so coalescence is reported by its mechanism and the tips it joins, not by "
             "category number.", ""]
    run_at = [lv for lv in levels if lv.val and "coalescence" in lv.val]
    if not run_at:
        return lines + ["Not run (validate.py `--groups two_flaw`).", ""]
    for level in run_at:
        lines += coalescence_level(level)
    coarse = levels[0]
    results = (coarse.val or {}).get("coalescence", {})
    links = ", ".join(coalescence_figure(coarse, case, r) for case, r in results.items()
                      if f"{case}_seed1" in coarse.runs)
    if links:
        lines += [f"Crack type at the end of the seed-1 runs at {coarse.label} on reference positions "
                  f"({CRACK_TYPE_COLOURS}; green: the flaws; star: the coalescence point): {links}.", ""]
    return lines


def check_mark(level, name):
    if not level.val:
        return "not run"
    if name not in level.checks:
        return "–"
    return "pass" if level.checks[name]["pass"] else "FAIL"


def cases(levels):
    """intact and every beta with a finished seed-1 run at some level, in order."""
    names = {n for lv in levels for n in lv.runs if n == "intact" or n.endswith("_seed1")}
    betas = sorted(beta_of(n) for n in names if n.startswith("beta"))
    return (["intact"] if "intact" in names else []) + [f"beta{b}" for b in betas]


def case_runs(levels, case):
    """(level, run) of the case at every level that finished it, coarsest first."""
    folder = case if case == "intact" else f"{case}_seed1"
    return [(lv, lv.runs[folder]) for lv in levels if folder in lv.runs]


def change_row(coarse, fine, numbers):
    def present(level, quantity):
        n = numbers[level]
        if quantity.startswith("kink"):
            return n["kink"].get(next(t for t, name in validate.TIPS if quantity == f"kink {name}")) is not None
        return n[quantity] is not None

    marks = {}
    for quantity, change, ok in convergence.check14(numbers[coarse], numbers[fine]):
        if change is None:
            # a number at one spacing only is a criterion that did not hold (check14 fails it)
            at = [lv.label for lv in (coarse, fine) if present(lv, quantity)]
            marks[quantity] = f"**fail** (only at {at[0]})" if at else "–"
        else:
            text = f"{change:+.0f}°" if quantity.startswith("kink") else f"{100 * change:+.1f} %"
            marks[quantity] = f"{text} {'pass' if ok else '**fail**'}"
    return [f"{coarse.label} → {fine.label}", marks["peak"], marks["initiation"], marks["kink upper"],
            marks["kink lower"], "", ""]


def case_table(levels, case):
    runs = case_runs(levels, case)
    numbers = {lv: convergence.case_numbers(run) for lv, run in runs}
    rows = [[lv.label, fmt_mpa(n["peak"]), fmt_mpa(n["initiation"])] +
            [fmt_deg(n["kink"].get(t)) for t, _ in validate.TIPS] +
            [fmt_mm(n["wing"].get(t)) for t, _ in validate.TIPS] for lv, n in numbers.items()]
    if len(runs) >= 2:
        rows.append(change_row(runs[-2][0], runs[-1][0], numbers))
    missing = ", ".join(lv.label for lv in levels if lv not in numbers) or "none"
    return [f"### {case_label(case)}", ""] + table(
        ["spacing", "peak MPa", "first tip crack MPa", "kink upper °", "kink lower °", "wing at peak upper mm",
         "wing at peak lower mm"], rows) + ["", f"Not run at: {missing}.", ""]


def convergence_figures(levels, case):
    runs = [(f"Δp = {lv.label}", run) for lv, run in case_runs(levels, case)]
    convergence.stress_strain_overlay(case_label(case), runs,
                                      os.path.join(FIGURES, f"convergence_{case}_stress_strain.png"))
    convergence.damage_panels(f"{case_label(case)}: damage at the end of the run (reference positions)", runs,
                              os.path.join(FIGURES, f"convergence_{case}_damage.png"))
    return (f"{case_label(case)}: [stress–strain](figures/convergence_{case}_stress_strain.png), "
            f"[damage](figures/convergence_{case}_damage.png)")


def convergence_section(levels):
    names = list(dict.fromkeys(n for lv in levels for n in lv.checks))
    lines = ["## Convergence (check 14)", "",
             "Every criterion at every spacing (the finer levels have one seed, so no 2-of-3 allowance; – = not "
             "evaluated at that level):", ""] + table(
        ["check"] + [lv.label for lv in levels], [[f"`{n}`"] + [check_mark(lv, n) for lv in levels] for n in names])
    lines += ["", "Seed 1 of each case at each spacing that finished it (also at a level whose validate.py pass "
              "has not finished). First tip crack = the lower initiation stress of the two tips' first tensile "
              "cracks (`validate.first_tip_cracks` within `validate.tip_reach`); kink as in the tip-crack tables. "
              "Wing at peak: in `peak.h5`, the solid particles cracked in tension by the peak time, linked when "
              f"their reference positions lie within {convergence.WING_LINK} spacings of each other; the cluster "
              "connected to the one nearest each flaw tip (if it lies within the tip reach), measured "
              "as its extent along its principal axis (both tips give the same length when their wings have "
              "joined). The last row compares the two finest spacings that ran the case against check 14: peak "
              f"moves < {100 * convergence.PEAK_TOLERANCE:.0f} %, initiation < "
              f"{100 * convergence.INITIATION_TOLERANCE:.0f} %, each kink < {convergence.KINK_TOLERANCE_DEG:.0f}°.",
              ""]
    links = []
    for case in cases(levels):
        lines += case_table(levels, case)
        links.append(convergence_figures(levels, case))
    return lines + ["Pictures, every spacing side by side: " + "; ".join(links) + ".", ""]


def cost_row(level, name, summary):
    wall = f"{summary['wall_s']:.0f}"
    if summary.get("restarted_at_step") is not None:
        wall += f" (steps {summary['restarted_at_step']}– only)"
    return [level.label, name, summary["solid_particles"], summary["steps"], wall,
            f"{summary['particle_steps_per_s']:.3g}"]


def cost_section(levels):
    rows = [cost_row(lv, n, r["summary"]) for lv in levels for n, r in lv.runs.items()]
    return ["## Run costs", "", "Every finished run, from its summary.json (so the runs of a level whose "
            "validate.py pass is still going appear too); particle-steps/s counts every particle, platens "
            "included.", ""] + table(
        ["spacing", "run", "solid particles", "steps", "wall s", "particle-steps/s"], rows) + [""]


def extra_results_section(levels):
    lines = []
    for lv in levels:
        for key in sorted(set(lv.val or {}) - KNOWN_KEYS):
            lines += [f"### {lv.label}: `{key}`", "", "```json", json.dumps(lv.val[key], indent=1), "```", ""]
    return ["## Further results", ""] + lines if lines else []


def disagreement_section(levels):
    lines = ["## Where model and experiment disagree", ""]
    for lv in levels:
        failing = ", ".join(f"`{n}`" for n in lv.failing()) or "none"
        lines.append(f"- Failing at {lv.label} ({len(lv.val['seeds'])} seed(s)): {failing}." if lv.val
                     else f"- {lv.label}: not run.")
    lines.append("")
    notes = os.path.join(HERE, "DISAGREEMENTS.md")
    if os.path.exists(notes):
        with open(notes) as f:
            lines += [f.read().strip(), ""]
    variants = sorted(glob.glob(os.path.join(HERE, "results", "variants_*.md")))
    if variants:
        lines += ["### One angle and spacing per modelling variant", ""]
        for path in variants:
            with open(path) as f:
                lines += [f.read().strip(), ""]
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("work_dir")
    ap.add_argument("--sphfrac")
    ap.add_argument("--levels", nargs="+", choices=list(LEVELS), default=CI_LEVELS,
                    help="levels validate.py runs first (with --sphfrac)")
    args = ap.parse_args()
    if args.sphfrac:
        for name in args.levels:
            subprocess.run([sys.executable, os.path.join(HERE, "validate.py")] +
                           validate_args(name, args.work_dir, args.sphfrac), check=True)
    levels = [Level(args.work_dir, name) for name in LEVELS]
    coarse = levels[0]  # 2mm: the criteria and per-angle tables, as CI runs them
    os.makedirs(FIGURES, exist_ok=True)
    lines = (header_section(levels) + criteria_section(coarse) + tip_crack_section(levels) +
             per_angle_section(coarse) + strength_section(levels) + hole_stress_section() + bending_section() +
             brazilian_section(levels) + coalescence_section(levels) + convergence_section(levels) +
             cost_section(levels) + extra_results_section(levels) + disagreement_section(levels))
    with open(os.path.join(HERE, "REPORT.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("make_report: wrote tests/validation/REPORT.md")


if __name__ == "__main__":
    main()
