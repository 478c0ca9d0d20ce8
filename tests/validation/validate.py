#!/usr/bin/env python3
"""Validation against physics.md section 5 (checks 2, 9, 10 as revised 2026-12-15): runs
the shipped gypsum cases at a coarse CI resolution and evaluates every criterion over
three Weibull seeds (a criterion on flaw angles passes if it holds for at least 2 of them).
Crack positions and angles come from the solver's per-particle crack records, measured
on reference (initial) positions (driver/crack_analysis.hpp).

  validate.py --sphfrac BIN --out DIR [--spacing M] [--platen-speed V] [--seeds N] [--betas B ...]
              [--groups uniaxial brazilian two_flaw prism_3d cylinder_3d] [--reuse] [--assert NAME ...]
              [--disc-loadings flattened jaws plain] [--cylinder-thickness M] [--jobs N]
              [--cylinder-variants full elastic_gk flattened] [--set KEY=VALUE ...]

Groups: uniaxial (checks 2, 9, 10; the default), brazilian (check 12: the shipped discs at
their own spacing, flattened, between curved jaws and plain, or those --disc-loadings
names), two_flaw (check 13: the shipped two-flaw cases at --spacing), prism_3d (3-D: the
beta = 45 deg prism's first tensile cracks start at the flaw tips, 4 layers thick),
cylinder_3d (check 12 on the 3-D Brazilian cylinder, 10 layers long unless
--cylinder-thickness says otherwise, with the full model and without plasticity).

--jobs N runs up to N cases at once, each on one thread (the results do not depend on the
thread count; two one-thread runs use 2 cores better than one two-thread run).

Writes DIR/validation.json (every criterion: value, expectation, pass/fail per seed).
Exits non-zero if a criterion named with --assert fails (CI asserts those; the rest are
reported in tests/validation/REPORT.md, failures included)."""
import argparse
import concurrent.futures
import csv
import glob
import json
import math
import os
import subprocess
import sys
import tomllib

CASES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
SIGMA_Y = 26.59e6    # DP yield onset, plane-strain uniaxial (physics.md 3.3, phi = 30 deg)
SIGMA_LIM = 34.49e6  # DP limit
UCS_EXPERIMENT = 34.5e6  # molded gypsum (physics.md 4.2)
WEIBULL_M = 9.0
PRISM_VOLUME = 0.0762 * 0.1524 * 0.0254  # the volume the discs' Weibull k is calibrated on
SIGMA_T_PRISM = 3.2e6
# Check 12 (revised 2026-12-23) judges the discs loaded as laboratories do (flattened, R50, and
# between the ISRM's curved jaws) and reports the plain discs on flat platens (contact-dominated)
# beside them. Diameters, m.
FLATTENED_DISCS = {"brazilian_flattened_40": 0.040, "brazilian_flattened_54": 0.054}
JAW_DISCS = {"brazilian_jaws_40": 0.040, "brazilian_jaws_54": 0.054}
DISCS = {**FLATTENED_DISCS, **JAW_DISCS}
PLAIN_DISCS = {"brazilian_disc_40": 0.040, "brazilian_disc_54": 0.054}
DISC_LOADINGS = {"flattened": FLATTENED_DISCS, "jaws": JAW_DISCS, "plain": PLAIN_DISCS}
# The judged loadings' size-effect checks (the flattened discs' keeps its older name: CI asserts it).
SIZE_EFFECT_CHECKS = {"flattened": "check12_size_effect_larger_disc_weaker",
                      "jaws": "check12_size_effect_larger_disc_weaker_between_jaws"}
CENTRAL_REACH = 0.2  # check 12: the first tensile damage within 0.2 R of the centre
CRUSH_EXTENT = 0.1   # crushing: compressive shear records near a platen linked across 0.1 R
CRACK_LINK = 1.5     # cracked particles within 1.5 spacings belong to one cluster
DISC_THICKNESS = 0.0254
TWO_FLAW_CASES = {"wong_two_flaw_2a_30_30": "coplanar", "wong_two_flaw_2a_30_0": "stepped",
                  "wong_two_flaw_2a_30_90": "stacked (wing-to-wing)"}
YOUNG_MODULUS = 5.96e9  # the shipped gypsum's E, Pa
E_PLANE_STRAIN = YOUNG_MODULUS / (1.0 - 0.2 ** 2)


REUSE = False  # --reuse: load finished runs instead of running them again
POOL = None  # --jobs N > 1: the runs started at once, each on one thread
EVERY_RUN_OVERRIDES = []  # --set: case keys given to every run


def shipped_platen_speed():
    """The gypsum cases' platen speed, m/s (one for all of them: test_case_config checks it)."""
    with open(os.path.join(CASES, "gypsum_intact.toml"), "rb") as f:
        return tomllib.load(f)["loading"]["platen_speed_m_s"]


class Unresolved(Exception):
    """The solver refused the case: a flaw lies between lattice sites at this spacing."""


def interrupted_checkpoint(outdir):
    """The newest checkpoint of a run in outdir that was interrupted (SIGINT/SIGTERM: its
    summary.json says so), or None."""
    with open(os.path.join(outdir, "summary.json")) as f:
        if not json.load(f)["stop_reason"].startswith("interrupted"):
            return None
    return max(glob.glob(os.path.join(outdir, "checkpoint_*.h5")), default=None)


def run(binary, case, outdir, overrides, threads=None):
    """Run a case into outdir (on `threads` threads, or Kokkos' default); with --reuse a
    finished run is loaded and an interrupted one continues from its newest checkpoint."""
    cmd = [binary, "run", os.path.join(CASES, case + ".toml"), "-o", outdir, "--force", "--no-plots"]
    for o in overrides + EVERY_RUN_OVERRIDES:
        cmd += ["--set", o]
    if REUSE and os.path.exists(os.path.join(outdir, "summary.json")):
        checkpoint = interrupted_checkpoint(outdir)
        if checkpoint is None:
            return load(outdir)
        cmd = [binary, "run", "--restart", checkpoint, "-o", outdir, "--force", "--no-plots"]
    if threads:
        cmd.append(f"--kokkos-threads={threads}")
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode == 2 and "removes no particle" in result.stdout:
        raise Unresolved(result.stdout.strip().splitlines()[-1])
    if result.returncode != 0:
        sys.exit(f"validate: {' '.join(cmd)} failed:\n{result.stdout}")
    return load(outdir)


def start(binary, case, outdir, overrides):
    """run(), as a future: in the pool of --jobs on one thread, or at once without one (its
    Unresolved then raised by .result(), as from the pool)."""
    if POOL:
        return POOL.submit(run, binary, case, outdir, overrides, 1)
    future = concurrent.futures.Future()
    try:
        future.set_result(run(binary, case, outdir, overrides))
    except Unresolved as why:
        future.set_exception(why)
    return future


def load(outdir):
    with open(os.path.join(outdir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(outdir, "cracks.json")) as f:
        cracks = json.load(f)["cracks"]
    with open(os.path.join(outdir, "history.csv")) as f:
        history = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    return {"summary": summary, "cracks": cracks, "history": history, "dir": outdir}


def peak_row(r):
    """Index of the history row with the largest axial stress."""
    history = r["history"]
    return max(range(len(history)), key=lambda i: history[i]["axial_stress_Pa"])


def post_peak_drop(r):
    """1 - (lowest axial stress after the peak) / peak."""
    history, i_peak = r["history"], peak_row(r)
    peak = history[i_peak]["axial_stress_Pa"]
    return 1.0 - min(row["axial_stress_Pa"] for row in history[i_peak:]) / peak


def tensile_cracks(r):
    """Cracks whose particles cracked in tension first, by initiation time."""
    return [c for c in r["cracks"] if c["type"] == "tensile"]


def shear_cracks(r):
    """Cracks that started as shear localisation (shear, or mixed: shear then tension)."""
    return [c for c in r["cracks"] if c["type"] in ("shear", "mixed")]


def first_tip_cracks(r, reach, min_particles=1):
    """Earliest tensile crack of at least `min_particles` starting within `reach` of each flaw tip."""
    first = {}
    for c in tensile_cracks(r):
        tip = c["nearest_flaw_tip"]
        if (tip is not None and c["nearest_flaw_tip_distance_m"] <= reach and tip not in first
                and c["particles"] >= min_particles):
            first[tip] = c
    return first


# A kink is a line through at least this many particles (driver/crack_analysis.cpp's
# min_kink_particles): a crack of 2-3 particles has only a lattice direction, so check 10c
# judges each tip's earliest tensile crack that reaches it.
MIN_KINK_PARTICLES = 4


def kinked_tip_cracks(r, reach):
    """Check 10c's cracks: each tip's earliest tensile crack with a fitted kink."""
    return first_tip_cracks(r, reach, MIN_KINK_PARTICLES)


# A single flaw's tips by number and name: tip 1 lies at +half length along the flaw.
TIPS = ((1, "upper"), (0, "lower"))


def tip_initiation_stress(tips):
    """The lower initiation stress (Pa) of the tips' cracks, None without any."""
    return min((c["axial_stress_Pa"] for c in tips.values()), default=None)


def tip_reach(spacing):
    """Check 10a's distance max(2h, w) from a tip (h = 1.3 dp, w = 1.3 mm)."""
    return max(2 * 1.3 * spacing, 1.3e-3)


def toward_sigma1_face(tip, beta):
    """The face a wing toward sigma_1 leaves from: tip 1 (at +half length along the flaw)
    is the upper tip for 0 < beta < 180, so its wing leaves the upper face."""
    return "upper" if tip == 1 else "lower"


def kink_range(beta):
    """Revised check 10c: the signed kink toward sigma_1 lies in [(90 - beta) - 25, 90] deg."""
    return (90 - beta) - 25, 90


def kink_passes(tip, crack, beta):
    """Revised check 10c for one tip's first tensile crack: kink in range, leaving the face
    that turns it toward sigma_1 (or the tip's end)."""
    low, high = kink_range(beta)
    k = crack["kink_angle_deg"]
    return k is not None and low <= k <= high and crack["face"] in (toward_sigma1_face(tip, beta), "tip")


def kinks_pass(kinked, beta):
    """Revised check 10c for one run: both tips have a kinked crack and each passes."""
    return len(kinked) == 2 and all(kink_passes(t, c, beta) for t, c in kinked.items())


def sigma_t_of_volume(volume):
    """Weibull size effect: the mean strength of a volume with the prism's k."""
    return SIGMA_T_PRISM * (PRISM_VOLUME / volume) ** (1.0 / WEIBULL_M)


def crack_records(r):
    """Per solid particle of the final snapshot: reference position (x, y, z; z = 0 in 2-D),
    the time of its first crack record (a shear record, if any, came first; inf if none),
    whether that record is tension-driven (its largest undamaged principal stress tensile: a
    tensile crack, or Drucker-Prager yielding under the undamaged stress of a particle already
    damaging in tension, as at a disc's centre) or compressive shear (all three compressive).
    Read once per run (kept in r): the failure sequence and the main crack both ask for them."""
    if "crack_records" in r:
        return r["crack_records"]
    import h5py
    import numpy as np
    last = sorted(glob.glob(os.path.join(r["dir"], "snapshot_*.h5")))[-1]
    with h5py.File(last, "r") as f:
        solid = np.asarray(f["kind"]) == 0
        ref = np.asarray(f["reference_position_m"])[solid]
        shear = (np.asarray(f["shear_crack_step"]) >= 0)[solid]
        tensile = (np.asarray(f["tensile_crack_step"]) >= 0)[solid]
        time = np.where(shear, np.asarray(f["shear_crack_time_s"])[solid], np.asarray(f["tensile_crack_time_s"])[solid])
        largest = np.asarray(f["crack_principal_stress_Pa"])[solid].max(axis=1)
    recorded = shear | tensile
    r["crack_records"] = {"ref": ref, "time": np.where(recorded, time, np.inf),
                          "tension_driven": recorded & (largest > 0), "compressive_shear": shear & (largest <= 0)}
    return r["crack_records"]


def central_tension_driven(r, radius, until_s=None):
    """Reference positions (x, y, z) of the particles whose first crack record is
    tension-driven (crack_records) within the central half of the loaded diameter
    (|y| <= R/2); with until_s, only those recorded by that time. A disc's split: at its
    centre Drucker-Prager yields under tension-dominated stress before (or instead of) the
    Grady-Kipp cracks, so the tensile cracks alone are a scatter along it."""
    import numpy as np
    records = crack_records(r)
    chosen = records["tension_driven"] & (np.abs(records["ref"][:, 1]) <= 0.5 * radius)
    if until_s is not None:
        chosen &= records["time"] <= until_s
    return records["ref"][chosen]


def linked_clusters(points, link):
    """The clusters (index lists) of points linked within `link`, largest first."""
    import numpy as np
    unvisited, clusters = set(range(len(points))), []
    while unvisited:
        cluster, frontier = [], [unvisited.pop()]
        while frontier:
            i = frontier.pop()
            cluster.append(i)
            near = [j for j in unvisited if np.linalg.norm(points[j] - points[i]) <= link]
            unvisited.difference_update(near)
            frontier += near
        clusters.append(cluster)
    return sorted(clusters, key=len, reverse=True)


def linked_extent(points, link):
    """The largest distance between two points of one cluster of points linked within `link`."""
    import numpy as np
    return max((float(np.max(np.linalg.norm(points[c][:, None] - points[c][None], axis=2)))
                for c in linked_clusters(points, link)), default=0.0)


def disc_failure_sequence(r, radius):
    """A disc's failure sequence from its crack records (crack_records, reference positions):
    the time and r / R of the first tension-driven record anywhere, the time of the first
    within CENTRAL_REACH R of the centre, and when crushing starts: a cluster of compressive
    shear records at |y| >= R/2 first spans CRUSH_EXTENT R (a rigid flat's corners yield at
    any load; a crushed zone is a band that grows from them)."""
    import numpy as np
    records = crack_records(r)
    ref, time, tension_driven = records["ref"][:, :2], records["time"], records["tension_driven"]
    central = tension_driven & (np.hypot(ref[:, 0], ref[:, 1]) <= CENTRAL_REACH * radius)
    first = np.argmin(np.where(tension_driven, time, np.inf)) if tension_driven.any() else None
    crushing = records["compressive_shear"] & (np.abs(ref[:, 1]) >= 0.5 * radius)
    crush_s = None
    link = CRACK_LINK * r["summary"]["particle_spacing_m"]
    for t in np.unique(time[crushing]):
        if linked_extent(ref[crushing & (time <= t)], link) >= CRUSH_EXTENT * radius:
            crush_s = float(t)
            break
    return {"first_tension_driven_s": float(time[first]) if first is not None else None,
            "first_tension_driven_r_over_R": float(np.hypot(*ref[first]) / radius) if first is not None else None,
            "first_central_tension_driven_s": float(time[central].min()) if central.any() else None,
            "crushing_s": crush_s}


def load_drop_time(r, fraction=0.9):
    """When the load first falls below `fraction` of its peak after the peak (the split that
    ends a Brazilian test), or the last history row's time."""
    rows = r["history"]
    peak = max(range(len(rows)), key=lambda i: rows[i]["axial_stress_Pa"])
    for row in rows[peak + 1:]:
        if row["axial_stress_Pa"] < fraction * rows[peak]["axial_stress_Pa"]:
            return row["time_s"]
    return rows[-1]["time_s"]


def principal_axes(pts):
    """The centroid of the points (one per row) and their principal axes as columns, of
    increasing variance."""
    import numpy as np
    centroid = pts.mean(axis=0)
    _, vectors = np.linalg.eigh(np.cov((pts - centroid).T))
    return centroid, vectors


def disc_main_crack(r, radius):
    """The main crack of a disc: the largest cluster (linked within CRACK_LINK spacings) of
    the particles whose first crack record is tension-driven within the central half of the
    loaded diameter (central_tension_driven), fitted by a line: (angle from the loading axis
    in degrees, distance of the line from the centre / R), or None for fewer than 3 such
    particles."""
    pts = central_tension_driven(r, radius)[:, :2]
    if len(pts) < 3:
        return None
    pts = pts[linked_clusters(pts, CRACK_LINK * r["summary"]["particle_spacing_m"])[0]]
    if len(pts) < 3:
        return None
    centroid, vectors = principal_axes(pts)
    d = vectors[:, 1]
    angle = math.degrees(math.acos(min(1.0, abs(d[1]))))
    distance = abs(centroid[0] * d[1] - centroid[1] * d[0])
    return angle, float(distance / radius)


def disc_sigma_t(summary):
    """sigma_t = k(alpha) 2F/(pi D t) for a flattened disc or cylinder (R50), 2F/(pi D t) for a plain one."""
    flattened = summary.get("flattened_disc_tensile_strength_Pa")
    return flattened if flattened is not None else summary["brazilian_tensile_strength_Pa"]


def disc_numbers(r, diameter):
    """Check 12's numbers of one disc run: sigma_t (k(alpha) 2F/(pi D t) for a flattened disc,
    2F/(pi D t) for a plain one) against sigma_t of its volume; the failure sequence by mechanism
    (disc_failure_sequence) and by record type (where and when the first tensile-type crack
    starts, the first within CENTRAL_REACH R, the first shear or mixed crack at |y| >= R/2);
    the main crack's line."""
    summary = r["summary"]
    radius = 0.5 * diameter
    first = summary["first_tensile_crack"]
    loading = next(name for name, discs in DISC_LOADINGS.items() if summary["case"] in discs)
    central = [c for c in tensile_cracks(r) if math.hypot(c["x_m"], c["y_m"]) <= CENTRAL_REACH * radius]
    near_platen = [c for c in shear_cracks(r) if abs(c["y_m"]) >= 0.5 * radius]
    volume = math.pi * radius ** 2 * DISC_THICKNESS
    main_crack = disc_main_crack(r, radius)
    return {
        **disc_failure_sequence(r, radius), "diameter_m": diameter, "bts_Pa": summary["brazilian_tensile_strength_Pa"],
        "loading": loading, "flat_angle_deg": summary.get("flat_angle_deg"),
        "contact_half_width_at_peak_m": summary.get("contact_half_width_at_peak_m"),
        "contact_arc_at_peak_deg": summary.get("contact_arc_at_peak_deg"),
        "sigma_t_Pa": disc_sigma_t(summary),
        "sigma_t_of_volume_Pa": sigma_t_of_volume(volume),
        "first_tensile_record_r_over_R": math.hypot(first["x_m"], first["y_m"]) / radius if first else None,
        "first_tensile_record_s": first["time_s"] if first else None,
        "first_central_tensile_record_s": central[0]["time_s"] if central else None,
        "first_shear_record_near_platen_s": near_platen[0]["time_s"] if near_platen else None,
        "first_shear_record_near_platen_at_mm":
            [1e3 * near_platen[0]["x_m"], 1e3 * near_platen[0]["y_m"]] if near_platen else None,
        "main_crack_angle_deg": main_crack[0] if main_crack else None,
        "main_crack_offset_over_R": main_crack[1] if main_crack else None,
        "axial_strain_rate_per_s": summary["axial_strain_rate_per_s"],
        "wall_s": summary["wall_s"], "particle_steps_per_s": summary["particle_steps_per_s"]}


def brazilian_checks(args, check):
    """Check 12 on the shipped discs of the asked loadings at their own spacing and platen speed:
    the flattened discs and those between curved jaws judged, the plain discs on flat platens
    reported."""
    out = {}
    discs = {c: d for loading in args.disc_loadings for c, d in DISC_LOADINGS[loading].items()}
    started = {case: start(args.sphfrac, case, os.path.join(args.out, case), []) for case in discs}
    for case, diameter in discs.items():
        r = started[case].result()
        d = out[case] = disc_numbers(r, diameter)
        if case not in DISCS:
            continue
        name = f"check12_{case}"
        first_r = d["first_tension_driven_r_over_R"]
        check(f"{name}_first_tensile_damage_near_centre", [first_r], [first_r is not None and first_r <= CENTRAL_REACH],
              f"the first tension-driven crack record within {CENTRAL_REACH} R of the centre (values: r / R)")
        angle, offset = d["main_crack_angle_deg"], d["main_crack_offset_over_R"]
        check(f"{name}_main_crack_along_loaded_diameter", [[angle, offset]],
              [angle is not None and angle <= 10 and offset <= 0.1],
              "tension-driven crack records of the central half within 10 deg of the loaded diameter, their line within "
              "0.1 R of the centre (values: angle deg, offset / R)")
        crush, centre = d["crushing_s"], d["first_central_tension_driven_s"]
        check(f"{name}_crushing_after_central_crack", [[centre, crush]],
              [centre is not None and (crush is None or centre < crush)],
              f"the first tension-driven record within {CENTRAL_REACH} R of the centre before crushing: compressive "
              f"shear records near a platen (|y| >= R/2) linked across {CRUSH_EXTENT} R (values: times s)")
        ratio = d["sigma_t_Pa"] / d["sigma_t_of_volume_Pa"]
        check(f"{name}_sigma_t_of_the_order_of_sigma_t_of_its_volume", [ratio], [0.7 <= ratio <= 1.5],
              "sigma_t (k(alpha) 2 F_peak / (pi D t) flattened, 2 F_peak / (pi D t) between jaws) within "
              "[0.7, 1.5] of sigma_t of the disc's volume, 3.2 MPa (V_prism / V_disc)^(1/m) (values: the ratio)")
    for loading, check_name in SIZE_EFFECT_CHECKS.items():
        if loading not in args.disc_loadings:
            continue
        small, large = (out[c] for c in DISC_LOADINGS[loading])
        predicted = large["sigma_t_of_volume_Pa"] / small["sigma_t_of_volume_Pa"]
        measured = large["sigma_t_Pa"] / small["sigma_t_Pa"]
        check(check_name, [[measured, predicted]], [measured < 1.0],
              f"sigma_t(54 mm) / sigma_t(40 mm) of the {loading} discs < 1, Weibull predicts "
              "(V_40 / V_54)^(1/m) (values: measured, predicted)")
    return out


def main_crack_plane(r, radius):
    """The main crack of a 3-D cylinder: the particles whose first crack record is
    tension-driven within the central half of the loaded diameter (central_tension_driven)
    by the time the load first falls below 90 % of its peak (the split; later records are
    post-failure fragmentation), their x-y trace fitted by a line, the plane through it along
    the cylinder's axis: (angle in degrees between its normal and x, the normal of the loaded
    diametral plane x = 0; distance of the plane from the axis / R; the fraction of the
    particle layers the crack reaches), or None for fewer than 4 such particles. The x-y
    trace, not a 3-D plane fit: in a cylinder 10 layers long a crack spread over the central
    half is thinnest along z, so the least principal axis of its particles is not the normal
    of its plane."""
    import numpy as np
    pts = central_tension_driven(r, radius, until_s=load_drop_time(r))
    if len(pts) < 4:
        return None
    centroid, vectors = principal_axes(pts[:, :2])
    normal = vectors[:, 0]
    angle = math.degrees(math.acos(min(1.0, abs(normal[0]))))
    distance = abs(centroid[0] * normal[0] + centroid[1] * normal[1])
    layers = len(np.unique(np.round(pts[:, 2] / (0.5 * r["summary"]["particle_spacing_m"]))))
    all_layers = round(r["summary"]["loaded_depth_m"] / r["summary"]["particle_spacing_m"])
    return angle, float(distance / radius), layers / all_layers


# name: (case overrides, check-name suffix). Each runs brazilian_cylinder_40_3d at its 0.1 m/s,
# above the cylinder's Grady-Kipp transition rate: at the twins' quasi-static 0.025 m/s the
# flattened cylinder splits 10 layers long but not 4 (CI's length; REPORT_3D.md, session 21).
CYLINDER_VARIANTS = {
    "full": ([], ""),
    "elastic_gk": (["material.plasticity=none"], "_elastic_gk"),
    # the flattened disc's flats through the cylinder's length (R50, 2 alpha = 30 deg asked)
    "flattened": (['specimen.shape="flattened_disc"', "specimen.flat_angle_deg=30"], "_flattened"),
}


def cylinder_3d_checks(args, check):
    """The 3-D Brazilian cylinder at its case's 1 mm, shortened to --cylinder-thickness (10
    layers by default: 15 minutes on 2 cores each, not in CI; CI runs the control 4 layers
    long): the full DP+GK model (physics.md check 12), and the same cylinder without
    plasticity (elastic + Grady-Kipp), the control that tells the tensile fracture path in
    3-D from the contact crushing that Drucker-Prager adds."""
    out = {}
    cylinder_thickness = args.cylinder_thickness
    radius = 0.02
    volume = math.pi * radius ** 2 * cylinder_thickness
    started = {name: start(args.sphfrac, "brazilian_cylinder_40_3d",
                           os.path.join(args.out, "brazilian_cylinder_40_3d" + CYLINDER_VARIANTS[name][1]),
                           [f"specimen.thickness_m={cylinder_thickness}"] + CYLINDER_VARIANTS[name][0])
               for name in args.cylinder_variants}
    for name in args.cylinder_variants:
        overrides, suffix = CYLINDER_VARIANTS[name]
        variant = "brazilian_cylinder" + suffix
        r = started[name].result()
        plane = main_crack_plane(r, radius)
        first = r["summary"]["first_tensile_crack"]
        sequence = disc_failure_sequence(r, radius)
        bts = disc_sigma_t(r["summary"])
        out[variant] = {
            **sequence, "overrides": overrides, "thickness_m": cylinder_thickness, "bts_Pa": bts,
            "sigma_t_of_volume_Pa": sigma_t_of_volume(volume), "first_tensile_crack": first,
            "first_shear_crack": r["summary"]["first_shear_crack"], "cracks": r["summary"]["cracks"],
            "main_crack_normal_angle_from_x_deg": plane[0] if plane else None,
            "main_crack_offset_over_R": plane[1] if plane else None,
            "main_crack_layer_fraction": plane[2] if plane else None,
            "wall_s": r["summary"]["wall_s"], "particle_steps_per_s": r["summary"]["particle_steps_per_s"]}
        check(f"check12_3d_brazilian_cylinder{suffix}_cracks_along_loaded_diametral_plane", [plane],
              [plane is not None and plane[0] <= 15 and plane[1] <= 0.1 and plane[2] >= 0.8],
              "tension-driven crack records of the central half by the post-peak load drop to 90 % fit a plane whose "
              "normal is within 15 deg of x (the loaded diametral plane x = 0), within 0.1 R of the axis, "
              "reaching >= 80 % of the particle layers (values: angle deg, offset / R, layer fraction)")
        r_first = sequence["first_tension_driven_r_over_R"]
        check(f"check12_3d_brazilian_cylinder{suffix}_first_tensile_damage_near_axis", [r_first],
              [r_first is not None and r_first <= 0.3],
              "first tension-driven crack record within 0.3 R of the cylinder's axis (values: x-y distance / R)")
        check(f"check12_3d_brazilian_cylinder{suffix}_bts_of_the_order_of_sigma_t", [bts / sigma_t_of_volume(volume)],
              [0.5 <= bts / sigma_t_of_volume(volume) <= 2.0],
              "sigma_BTS = 2 F_peak / (pi D t) (flattened: k(alpha) times it) within [0.5, 2] of sigma_t of the "
              "cylinder's volume (values: the ratio)")
    return out


def prism_3d_checks(args, check):
    """The beta = 45 deg prism in 3-D at --spacing, 4 particle layers thick (CI)."""
    out = {}
    prism_thickness = 4 * args.spacing
    r = run(args.sphfrac, "wong_flaw_45_3d", os.path.join(args.out, "wong_flaw_45_3d"),
            [f"specimen.particle_spacing_m={args.spacing}", f"specimen.thickness_m={prism_thickness}",
             f"loading.platen_speed_m_s={args.platen_speed}", "output.history_every_steps=20"])
    reach = tip_reach(args.spacing)
    tips = first_tip_cracks(r, reach)
    kinked = kinked_tip_cracks(r, reach)
    peak_time = time_at_peak(r)
    out["prism_beta45"] = {
        "thickness_m": prism_thickness, "peak_Pa": r["summary"]["peak_axial_stress_Pa"],
        "tip_cracks": {str(t): {k: c[k] for k in ("time_s", "axial_stress_Pa", "x_m", "y_m", "z_m", "face",
                                                  "kink_angle_deg", "branch", "particles", "plane_normal")}
                       for t, c in tips.items()},
        "first_tensile_crack": r["summary"]["first_tensile_crack"],
        "wall_s": r["summary"]["wall_s"], "particle_steps_per_s": r["summary"]["particle_steps_per_s"]}
    check("check10a_3d_beta45_tensile_cracks_start_at_both_tips", [sorted(tips)],
          [len(tips) == 2 and all(c["time_s"] <= peak_time for c in tips.values())],
          f"a tensile crack starts within max(2h, w) = {reach * 1e3:.2f} mm of each flaw tip by the peak "
          "(values: tips with one)")
    check("check10c_3d_beta45_kink_angle", [{t: (c["kink_angle_deg"], c["face"]) for t, c in kinked.items()}],
          [kinks_pass(kinked, 45)],
          "revised check 10c on the x-y trace: each tip's first kinked tensile crack turns toward sigma_1 by "
          "[(90 - beta) - 25, 90] deg from the flaw's face or tip (values: kink deg, face)")
    return out


def time_at_peak(r):
    return r["history"][peak_row(r)]["time_s"]


def two_flaw_checks(args, base, seeds, check):
    """Check 13 on the shipped two-flaw cases: the inner tips (flaw 0's tip 1, flaw 1's tip 0,
    i.e. tips 1 and 2) link by the peak."""
    out = {}
    started = {(case, s): start(args.sphfrac, case, os.path.join(args.out, f"{case}_seed{s}"),
                                base + [f"loading.platen_speed_m_s={args.platen_speed}", f"material.seed={s}"])
               for case in TWO_FLAW_CASES for s in seeds}
    for case, kind in TWO_FLAW_CASES.items():
        rows, passed = [], []
        for s in seeds:
            r = started[(case, s)].result()
            with open(os.path.join(r["dir"], "cracks.json")) as f:
                coalescences = json.load(f)["coalescences"]
            peak = r["summary"]["peak_axial_stress_Pa"]
            c = next((c for c in coalescences if c["flaws"] == [0, 1]), None)
            row = {"seed": s, "peak_Pa": peak, "coalescence": c,
                   "stress_over_peak": c["axial_stress_Pa"] / peak if c else None,
                   "wall_s": r["summary"]["wall_s"], "particle_steps_per_s": r["summary"]["particle_steps_per_s"]}
            rows.append(row)
            passed.append(c is not None and c["tips"] == [1, 2] and c["time_s"] <= time_at_peak(r))
        out[case] = {"geometry": kind, "runs": rows}
        check(f"check13_{case}_inner_tips_coalesce_by_peak",
              [[(row["coalescence"] or {}).get("mechanism"), row["stress_over_peak"]] for row in rows], passed,
              f"{kind}: a crack chain links the two inner tips (tips 1 and 2) at or before the peak time "
              "(values per seed: mechanism, axial stress at coalescence / peak)", 2)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sphfrac", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", type=float, default=2e-3)
    ap.add_argument("--platen-speed", type=float, default=shipped_platen_speed(),
                    help="m/s, each platen (default: the shipped gypsum cases' speed)")
    ap.add_argument("--seeds", type=int, default=3, help="Weibull seeds 1..N per flaw angle")
    ap.add_argument("--betas", type=int, nargs="+", default=[0, 30, 45, 60, 90],
                    help="flaw angles to run (the controls need 0, 45 and 90)")
    ap.add_argument("--assert", dest="asserted", action="append", default=[])
    ap.add_argument("--groups", nargs="+", default=["uniaxial"], choices=["uniaxial", "brazilian", "two_flaw", "prism_3d", "cylinder_3d"])
    ap.add_argument("--disc-loadings", nargs="+", default=list(DISC_LOADINGS), choices=list(DISC_LOADINGS),
                    help="brazilian: the discs to run, by how they are loaded (flattened and jaws judged, "
                         "plain reported)")
    ap.add_argument("--cylinder-thickness", type=float, default=10e-3,
                    help="cylinder_3d: the cylinder's length along its axis, m (1 mm layers)")
    ap.add_argument("--cylinder-variants", nargs="+", default=list(CYLINDER_VARIANTS), choices=list(CYLINDER_VARIANTS),
                    help="cylinder_3d: the full DP+GK model, the elastic + Grady-Kipp control, or both")
    ap.add_argument("--reuse", action="store_true", help="load runs already finished in --out")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                    help="a case key for every run, after the group's own (repeatable)")
    ap.add_argument("--no-intact", action="store_true",
                    help="skip the intact specimens (checks 2 and 9, the strength ratios and the beta = 90 "
                         "peak control): for the finest spacing, where they cost hours")
    ap.add_argument("--no-half-speed", action="store_true",
                    help="skip the intact specimen at half the platen speed (check 9's rate criterion), the "
                         "longest run of a spacing")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once, each on one thread (default 1: one run at "
                                                            "a time on Kokkos' default threads)")
    args = ap.parse_args()
    global REUSE, POOL
    REUSE = args.reuse
    if args.jobs > 1:
        POOL = concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs)
    EVERY_RUN_OVERRIDES.extend(args.overrides)
    seeds = tuple(range(1, args.seeds + 1))
    dp = args.spacing
    base = [f"specimen.particle_spacing_m={dp}", "output.history_every_steps=20"]
    checks = []

    def check(name, values, passed, expectation, seeds_needed=None):
        """values/passed: one entry per seed (or a single one)."""
        n_pass = sum(1 for p in passed if p)
        ok = n_pass >= min(seeds_needed or len(passed), len(passed))
        checks.append({"name": name, "expectation": expectation, "values": values,
                       "passed_per_run": passed, "pass": ok})

    def uniaxial():
        # Check 2 and 9: intact specimen.
        speed = args.platen_speed
        intact = intact_slow = None
        # Every run started first (the longest, at half speed, first of all), then read.
        if not args.no_intact and not args.no_half_speed:
            intact_slow = start(args.sphfrac, "gypsum_intact", os.path.join(args.out, "intact_half_speed"),
                                base + [f"loading.platen_speed_m_s={speed / 2}"])
        if not args.no_intact:
            intact = start(args.sphfrac, "gypsum_intact", os.path.join(args.out, "intact"),
                           base + [f"loading.platen_speed_m_s={speed}"])
        flawed = {beta: [start(args.sphfrac, f"wong_flaw_{beta}", os.path.join(args.out, f"beta{beta}_seed{s}"),
                               base + [f"loading.platen_speed_m_s={speed}", f"material.seed={s}"])
                         for s in seeds] for beta in args.betas}
        if not args.no_intact:
            intact = intact.result()
            modulus = intact["summary"]["apparent_modulus_Pa"]
            check("check2_apparent_modulus", [modulus], [abs(modulus / E_PLANE_STRAIN - 1) <= 0.05],
                  "E_app = E/(1-nu^2) = 6.21 GPa +-5% (frictionless platens)")
            peak = intact["summary"]["peak_axial_stress_Pa"]
            check("check9_intact_peak_between_yield_and_limit", [peak], [SIGMA_Y <= peak <= SIGMA_LIM],
                  "26.6 MPa <= peak <= 34.5 MPa")
            check("check9_intact_peak_vs_experiment", [peak / UCS_EXPERIMENT],
                  [abs(peak / UCS_EXPERIMENT - 1) <= 0.15], "peak / 34.5 MPa within 1 +- 15%")
            drop = post_peak_drop(intact)
            check("check9_intact_fails_with_a_drop", [drop], [drop >= 0.20],
                  "axial stress falls >= 20% below the peak after it (softening, issue 12)")
        if intact_slow:
            intact_slow = intact_slow.result()
            slow_peak = intact_slow["summary"]["peak_axial_stress_Pa"]
            check("check9_half_platen_speed_moves_peak_below_5pct", [slow_peak / peak],
                  [abs(slow_peak / peak - 1) < 0.05], "|peak(v/2)/peak(v) - 1| < 5%")

        # Check 10: wing cracks at 30, 45, 60 deg; controls at 0 and 90 deg.
        runs, unresolved = {}, {}
        for beta in args.betas:
            try:
                runs[beta] = [r.result() for r in flawed[beta]]
            except Unresolved as why:  # reported, not run: its checks are absent at this spacing
                unresolved[str(beta)] = str(why)
        reach = tip_reach(dp)
        for beta in [b for b in (30, 45, 60) if b in runs]:
            vals_a, pass_a, vals_b, pass_b, vals_c, pass_c, vals_d, pass_d, vals_e, pass_e = ([] for _ in range(10))
            for r in runs[beta]:
                cracks = tensile_cracks(r)
                first = cracks[0] if cracks else None
                d = first["nearest_flaw_tip_distance_m"] if first else math.inf
                vals_a.append(d)
                pass_a.append(d <= reach)
                tips = first_tip_cracks(r, reach)
                if len(tips) == 2:
                    a, b = tips[0], tips[1]
                    mismatch = math.hypot(a["x_m"] + b["x_m"], a["y_m"] + b["y_m"])  # flaw centred at 0
                else:
                    mismatch = math.inf
                vals_b.append(mismatch)
                pass_b.append(mismatch <= max(2e-3, dp))
                kinked = kinked_tip_cracks(r, reach)
                kinks = [(c["kink_angle_deg"], c["face"], c["branch"]) for _, c in sorted(kinked.items())]
                vals_c.append(kinks)
                pass_c.append(kinks_pass(kinked, beta))
                long_wings = [c for c in tips.values() if c["length_m"] >= 12.7e-3]
                wing_dir = [c["angle_overall_from_vertical_deg"] for c in long_wings]
                vals_d.append(wing_dir)
                pass_d.append(bool(wing_dir) and all(w is not None and w <= 15 for w in wing_dir))
                shear = shear_cracks(r)
                initiation = tip_initiation_stress(tips)
                wing_stress = math.inf if initiation is None else initiation
                shear_stress = shear[0]["axial_stress_Pa"] if shear else math.inf
                vals_e.append([wing_stress, shear_stress, r["summary"]["peak_axial_stress_Pa"]])
                pass_e.append(wing_stress < shear_stress and wing_stress < r["summary"]["peak_axial_stress_Pa"])
            check(f"check10a_beta{beta}_first_tensile_crack_at_a_tip", vals_a, pass_a,
                  f"distance to nearest tip <= max(2h, w) = {reach * 1e3:.2f} mm", 2)
            check(f"check10b_beta{beta}_both_tips_point_symmetric", vals_b, pass_b,
                  "both tips crack; mirrored initiation points within max(2 mm, dp)", 2)
            check(f"check10c_beta{beta}_kink_angle", vals_c, pass_c,
                  f"both tips: signed kink toward sigma_1 in [(90 - beta) - 25, 90] = {list(kink_range(beta))} deg, "
                  "leaving the face that turns it toward sigma_1 (reference positions, particles cracked within "
                  f"the tip zone; each tip's earliest tensile crack of >= {MIN_KINK_PARTICLES} particles)", 2)
            check(f"check10d_beta{beta}_wings_turn_vertical", vals_d, pass_d,
                  "wings longer than 12.7 mm within 15 deg of vertical", 2)
            check(f"check10e_beta{beta}_wings_before_shear_and_peak", vals_e, pass_e,
                  "wing initiation stress < first shear crack stress and < peak", 2)

        # Controls.
        intact_peak = intact["summary"]["peak_axial_stress_Pa"] if intact else None
        if 0 in runs:
            vals, passed = [], []
            for r in runs[0]:
                cracks = tensile_cracks(r)
                first = cracks[0] if cracks else None
                # Central third of a horizontal 12.7 mm flaw: |x| <= 2.12 mm.
                x = abs(first["x_m"]) if first else math.inf
                vals.append(x)
                passed.append(x <= 12.7e-3 / 6 + dp / 2)
            check("check10_control_beta0_first_damage_mid_flaw", vals, passed,
                  "first tensile crack within the central third of the flaw faces", 2)
        if 90 in runs and intact:
            vals, passed = [], []
            for r in runs[90]:
                peak90 = r["summary"]["peak_axial_stress_Pa"]
                vals.append(peak90 / intact_peak)
                passed.append(abs(peak90 / intact_peak - 1) <= 0.10)
            check("check10_control_beta90_peak_near_intact", vals, passed,
                  "peak(90 deg) within 10% of the intact peak", 2)
        if 90 in runs:
            vals, passed = [], []
            for r in runs[90]:
                tip = [c for c in tensile_cracks(r) if c["nearest_flaw_tip_distance_m"] <= reach]
                vals.append([(c["kink_angle_deg"], c["branch"], c["particles"]) for c in tip])
                passed.append(all(c["branch"] == "coplanar" for c in tip if c["particles"] >= 3))
            check("check10_control_beta90_tip_cracks_along_the_flaw", vals, passed,
                  "tensile tip cracks of >= 3 particles, if any, run along the flaw (coplanar: |kink| <= 20 deg); "
                  "values (kink, branch, particles)", 2)
        if 90 in runs and 45 in runs:
            p90 = [r["summary"]["peak_axial_stress_Pa"] for r in runs[90]]
            p45 = [r["summary"]["peak_axial_stress_Pa"] for r in runs[45]]
            check("check10_control_peak90_above_peak45", [p90, p45], [a > b for a, b in zip(p90, p45)],
                  "sigma_peak(90 deg) > sigma_peak(45 deg)", 2)

        # Flawed strength as the experiments report it: peak / intact peak.
        strength_ratios = {str(b): [r["summary"]["peak_axial_stress_Pa"] / intact_peak for r in rs]
                           for b, rs in sorted(runs.items())} if intact else {}
        run_costs = {os.path.basename(r["dir"]): {k: r["summary"][k] for k in
                                                  ("solid_particles", "steps", "wall_s", "particle_steps_per_s")}
                     for r in [x for x in (intact, intact_slow) if x] + [r for rs in runs.values() for r in rs]}
        return {"betas": sorted(runs), "unresolved_flaws": unresolved, "strength_ratios": strength_ratios,
                "runs": run_costs}

    result = {"spacing_m": dp, "platen_speed_m_s": args.platen_speed, "seeds": seeds, "checks": checks}
    if "uniaxial" in args.groups:
        result.update(uniaxial())
    if "brazilian" in args.groups:
        result["brazilian"] = brazilian_checks(args, check)
    if "two_flaw" in args.groups:
        result["coalescence"] = two_flaw_checks(args, base, seeds, check)
    if "prism_3d" in args.groups:
        result["prism_3d"] = prism_3d_checks(args, check)
    if "cylinder_3d" in args.groups:
        result["cylinder_3d"] = cylinder_3d_checks(args, check)
    with open(os.path.join(args.out, "validation.json"), "w") as f:
        json.dump(result, f, indent=1)
    failed = []
    for c in checks:
        mark = "PASS" if c["pass"] else "FAIL"
        asserted = " (asserted)" if c["name"] in args.asserted else ""
        print(f"{mark}  {c['name']}{asserted}: {c['values']}  [{c['expectation']}]")
        if c["name"] in args.asserted and not c["pass"]:
            failed.append(c["name"])
    unknown = set(args.asserted) - {c["name"] for c in checks}
    if unknown:
        sys.exit(f"validate: unknown check names {sorted(unknown)}")
    if failed:
        sys.exit(f"validate: asserted checks failed: {failed}")


if __name__ == "__main__":
    main()
