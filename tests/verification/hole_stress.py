#!/usr/bin/python3
"""physics.md section 5, check 11: elastic hoop stress around an open flaw against the
closed form (Kirsch for a circle, Inglis / Kolosov-Muskhelishvili for an ellipse).

  hole_stress.py [--sphfrac BIN] [--out DIR] [--results DIR] [--quick] [--jobs N] [--reuse]

Setup. Elastic gypsum (E = 5.96 GPa, nu = 0.2, rho = 1600 kg/m3; no plasticity, no
damage), a square plate between rigid frictionless platens that close along y at
0.1 m/s each after a 150 us ramp, stopped at 2.5e-4 axial strain (far-field stress about
1.5 MPa; the run lasts about four wave transits of the plate, H/c_l = 49 us and 64 us). One hole at the centre:
  circle      R = 5 mm in a 100 mm plate (10 x the diameter), dp = 1, 0.5, 0.25 mm;
  ellipse_b*  a = 6.35 mm, b = 0.65 mm (12.7 x 1.3 mm, the Wong flaw's size) at
              beta = 0, 45, 90 deg from the horizontal in a 130 mm plate (10.2 x 2a),
              dp = 1.3, 0.65, 0.325 mm (1, 2, 4 particles across the aperture 2b).
The lattice is square and centred; the plate is N dp wide with N even at 0.65 and
0.325 mm and odd at 1.3 mm (131.3 mm), so that for beta = 0 and 90 the particle rows
next to the flaw faces sit dp/2 outside the nominal faces (the SPH surface, half a
spacing beyond the last particle, is then the nominal one): with N even at 1.3 mm the
rows fall at +-0.65 mm, exactly on the faces, and the driver removes nothing. Each
setting runs with sph.gradient_correction off and on; everything else is the solver's
default (cubic spline, h = 1.3 dp, artificial stress 0.3, sph.flaw_cut = "reference").

Extraction. The boundary is sampled densely (x = a cos eta, y = b sin eta in the hole's
frame). The first layer is the set of solid particles (reference positions) that are the
nearest particle to at least one boundary sample; each such particle gets the boundary
parameter eta of its own nearest boundary point, and its hoop stress is t.sigma.t with
the unit tangent t = (-a sin eta, b cos eta)/|.| of the ellipse at that point. Stresses
are normalised by the far-field stress sigma0 of the same snapshot: minus the mean
sigma_yy of all solid particles in the bands 0.2 H < |y| < 0.35 H across the full width
(any full-width cut carries the whole platen force in equilibrium, hole or not); the
platen stress of history.csv is reported beside it.

Two comparisons, both reported:
  boundary: the simulated particle value against the closed-form boundary hoop stress at
            its nearest boundary point (the formula of check 11; what drives initiation).
            The first layer sits on average dp/2 off the boundary, so this includes the
            sampling offset (first order in dp where the stress varies across the layer).
  field:    against the full-field solution (Muskhelishvili's complex potentials) at the
            particle's own position, projected on the same tangent: the solver's error
            with the sampling offset taken out.
Peak position: arc distance along the boundary, in spacings, between the simulated peak
and the analytic one (boundary: the formula's maximiser, the nearer of its two symmetric
copies; field: the first-layer particle with the largest analytic field value). The
simulated peak is the centre of the contiguous run of first-layer particles within 5 %
of the largest value (flat-topped peaks spread over several particles whose order a few
per cent of noise decides); the arg-max particle's distance is reported beside it.

Quasi-static check: the same numbers at the snapshot at ~75 % of the run; the change
to the final snapshot is reported (the shape of the field must not depend on the time).

Writes RESULTS/hole_stress.json, RESULTS/hole_stress.md and RESULTS/hoop_<case>.png.
--quick: circle at dp = 1 and 0.5 mm with the gradient correction and ellipse_b90 at 1.3 mm
with and without it (about 2 minutes on one free core), results under OUT/results unless --results is given; asserts the tolerances that
hold there and exits non-zero if one fails.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

E_PA, NU, RHO = 5.96e9, 0.2, 1600.0
PLATEN_SPEED = 0.1       # m/s, each platen
RAMP_TIME = 1.5e-4       # s
TARGET_STRAIN = 2.5e-4   # relative platen displacement / H
H_OVER_DP, CFL = 1.3, 0.2
C_L = math.sqrt((E_PA / (3 * (1 - 2 * NU)) + 4 * E_PA / (2 * (1 + NU)) / 3) / RHO)

CIRCLE_R = 5.0e-3
ELLIPSE_A, ELLIPSE_B = 6.35e-3, 0.65e-3

# --------------------------------------------------------------------------------------
# Closed form.
#
# Hoop stress on the boundary of an elliptical hole x = a cos(eta), y = b sin(eta) in an
# infinite plate under uniaxial stress S (tension positive) at angle psi from the major
# axis (Inglis 1913, in the form of Lekhnitskii, "Anisotropic plates", 1968, sec. 28, for
# the isotropic case; also Jaeger, Cook & Zimmerman, "Fundamentals of rock mechanics",
# 4th ed., sec. 8.11):
#   sigma_tt / S = [(1 - m^2) + 2 m cos 2psi - 2 cos 2(psi - eta)] / (1 + m^2 - 2 m cos 2eta),
#   m = (a - b)/(a + b).
# Multiplying numerator and denominator by (a + b)^2 / 2 gives the textbook form
# [2ab + (a^2 - b^2) cos 2psi - (a + b)^2 cos 2(psi - eta)] / (a^2 + b^2 - (a^2 - b^2) cos 2eta).
# It is checked below against the full-field solution (traction-free boundary, uniform
# far field, the same hoop stress), Kirsch's circle and the tip value 1 + 2a/b.
# --------------------------------------------------------------------------------------


def hoop_boundary(eta, a, b, psi):
    """sigma_tt / S on the boundary (Lekhnitskii's form of Inglis' solution)."""
    m = (a - b) / (a + b)
    return ((1 - m * m) + 2 * m * np.cos(2 * psi) - 2 * np.cos(2 * (psi - eta))) / (
        1 + m * m - 2 * m * np.cos(2 * eta))


def stress_field(xl, yl, a, b, psi, S):
    """Full field (sxx, syy, sxy) in the hole's frame (x along the major axis), for a
    traction-free elliptical hole under uniaxial S at angle psi from the major axis.
    Muskhelishvili, "Some basic problems of the mathematical theory of elasticity",
    sec. 81-82: conformal map z = R (zeta + m/zeta), R = (a + b)/2, and
      phi(zeta) = R [G zeta - (m G + conj(G'))/zeta],
      psi(zeta) = -R [G/zeta - (m G + G') zeta]
                  - R zeta (1 + m zeta^2)/(zeta^2 - m) [G + (m G + conj(G'))/zeta^2],
    G = S/4, G' = -(S/2) exp(-2 i psi) (the second potential from the boundary condition
    phi + omega/conj(omega') conj(phi') + conj(psi) = 0 on |zeta| = 1; checked numerically
    in self_check). Kolosov: sxx + syy = 4 Re Phi, syy - sxx + 2i sxy = 2 (conj(z) Phi' + Psi)."""
    R, m = 0.5 * (a + b), (a - b) / (a + b)
    z = np.asarray(xl, dtype=float) + 1j * np.asarray(yl, dtype=float)
    sq = np.sqrt(z * z - 4 * R * R * m)
    z1, z2 = (z + sq) / (2 * R), (z - sq) / (2 * R)
    zeta = np.where(np.abs(z1) >= np.abs(z2), z1, z2)
    G = S / 4.0
    Gp = -(S / 2.0) * np.exp(-2j * psi)
    A = m * G + np.conj(Gp)

    def psi_fun(w):
        return (-R * (G / w - (m * G + Gp) * w)
                - R * w * (1 + m * w * w) / (w * w - m) * (G + A / (w * w)))

    d = 1e-4 * np.abs(zeta)  # 4-point complex derivative, error O(d^4)
    dpsi = ((psi_fun(zeta + d) - psi_fun(zeta - d))
            - 1j * (psi_fun(zeta + 1j * d) - psi_fun(zeta - 1j * d))) / (4 * d)
    dphi = R * (G + A / zeta ** 2)
    ddphi = -2 * R * A / zeta ** 3
    dw = R * (1 - m / zeta ** 2)
    ddw = 2 * R * m / zeta ** 3
    Phi = dphi / dw
    dPhi = (ddphi * dw - dphi * ddw) / dw ** 3
    Psi = dpsi / dw
    s = 4 * Phi.real
    t = 2 * (np.conj(z) * dPhi + Psi)
    sxx = 0.5 * (s - t.real)
    syy = 0.5 * (s + t.real)
    sxy = 0.5 * t.imag
    return sxx, syy, sxy


def tangent(eta, a, b):
    tx, ty = -a * np.sin(eta), b * np.cos(eta)
    n = np.hypot(tx, ty)
    return tx / n, ty / n


def project(sxx, syy, sxy, tx, ty):
    return tx * tx * sxx + 2 * tx * ty * sxy + ty * ty * syy


def self_check():
    """Asserts on the closed form itself; returns what was checked."""
    eta = np.linspace(0, 2 * np.pi, 721)
    checks = {}
    # Kirsch: m = 0 gives 1 - 2 cos 2(psi - eta); 3S at 90 deg from the load, -S on it.
    for psi in (0.0, 0.3, np.pi / 2):
        assert np.allclose(hoop_boundary(eta, 1.0, 1.0, psi), 1 - 2 * np.cos(2 * (psi - eta)), atol=1e-12)
    assert abs(hoop_boundary(np.pi / 2, 1.0, 1.0, 0.0) - 3.0) < 1e-12
    assert abs(hoop_boundary(0.0, 1.0, 1.0, 0.0) + 1.0) < 1e-12
    checks["kirsch"] = "m = 0: 1 - 2 cos 2(psi - eta), 3 at 90 deg from the load, -1 on its axis"
    # Tip of the ellipse under load normal to the major axis: 1 + 2a/b.
    a, b = ELLIPSE_A, ELLIPSE_B
    assert abs(hoop_boundary(0.0, a, b, np.pi / 2) - (1 + 2 * a / b)) < 1e-9
    checks["inglis_tip"] = f"psi = 90 deg, eta = 0: {1 + 2 * a / b:.6g} = 1 + 2a/b"
    # Full field: traction-free boundary, hoop stress equal to the formula, uniform far field.
    worst = {}
    for aa, bb in ((a, b), (5e-3, 5e-3), (2e-3, 1e-3)):
        for psi in (0.0, np.pi / 4, np.pi / 2, 1.1):
            x, y = aa * np.cos(eta), bb * np.sin(eta)
            sxx, syy, sxy = stress_field(x, y, aa, bb, psi, 1.0)
            nx, ny = bb * np.cos(eta), aa * np.sin(eta)
            nn = np.hypot(nx, ny)
            nx, ny = nx / nn, ny / nn
            traction = np.hypot(sxx * nx + sxy * ny, sxy * nx + syy * ny)
            tx, ty = tangent(eta, aa, bb)
            hoop = project(sxx, syy, sxy, tx, ty)
            scale = np.max(np.abs(hoop))
            assert np.max(traction) < 1e-7 * scale, ("traction", aa, bb, psi, np.max(traction))
            assert np.allclose(hoop, hoop_boundary(eta, aa, bb, psi), atol=1e-7 * scale, rtol=0)
            far = stress_field(np.array([1e4 * aa, 0.0, -7e3 * aa]), np.array([0.0, 1e4 * aa, 7e3 * aa]),
                               aa, bb, psi, 1.0)
            want = (np.cos(psi) ** 2, np.sin(psi) ** 2, np.sin(psi) * np.cos(psi))
            for got, w in zip(far, want):
                assert np.allclose(got, w, atol=1e-6)
            worst[f"{aa * 1e3:g}x{bb * 1e3:g}mm_psi{math.degrees(psi):.0f}"] = float(np.max(traction) / scale)
    checks["full_field"] = ("Muskhelishvili potentials: boundary traction < 1e-7 of the peak hoop stress, "
                            "boundary hoop stress = the formula to 1e-7, far field uniaxial to 1e-6")
    return checks


# --------------------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------------------


def case_geometry(case):
    if case == "circle":
        return {"a": CIRCLE_R, "b": CIRCLE_R, "beta_deg": 0.0, "plate": 0.1}
    beta = float(case.split("_b")[1])
    return {"a": ELLIPSE_A, "b": ELLIPSE_B, "beta_deg": beta, "plate": 0.13}


def plate_size(case, dp):
    """N dp, N = round(plate / dp) made odd for the 1.3 mm ellipse lattice (see the docstring)."""
    g = case_geometry(case)
    n = int(round(g["plate"] / dp))
    if case != "circle" and n % 2 == 0 and abs(dp - 2 * ELLIPSE_B) < 1e-9:
        n += 1
    return n * dp


def estimated_steps(dp, height):
    dt = CFL * H_OVER_DP * dp / C_L
    t_end = 0.5 * RAMP_TIME + TARGET_STRAIN * height / (2 * PLATEN_SPEED)
    return int(math.ceil(t_end / dt))


def case_text(case, dp, gc, extra=None):
    g = case_geometry(case)
    extra = extra or {}
    plate = extra.get("plate_factor", 1.0)
    w = plate_size(case, dp) if plate == 1.0 else int(round(plate * g["plate"] / dp)) * dp
    speed = extra.get("platen_speed", PLATEN_SPEED)
    steps = int(estimated_steps(dp, w) * PLATEN_SPEED / speed) + 1
    # a [[refinement]] zone `ratio` times finer: its particles' time step is ratio times shorter
    ratio = extra.get("refinement", {}).get("spacing_ratio", 1)
    # Gray's artificial stress at 0.3, the solver's default when the tables were made (off
    # since 2026-12-23): the diagnostics' *_no_art_stress runs are today's default.
    sph = {"h_over_dp": repr(H_OVER_DP), "cfl": repr(CFL), "gradient_correction": "true" if gc else "false",
           "flaw_cut": '"reference"', "artificial_stress_epsilon": "0.3"}
    sph.update(extra.get("sph", {}))
    sph_text = "".join(f"{k} = {v}\n" for k, v in sph.items())
    return f"""# physics.md check 11 (tests/verification/hole_stress.py): {case}, dp = {dp * 1e3:g} mm
[specimen]
shape = "rectangle"
width_m = {w!r}
height_m = {w!r}
particle_spacing_m = {dp!r}

[[flaws]]
shape = "ellipse"
length_m = {2 * g['a']!r}
aperture_m = {2 * g['b']!r}
angle_deg = {g['beta_deg']!r}

[material]
density_kg_m3 = {RHO!r}
young_modulus_Pa = {E_PA!r}
poisson_ratio = {NU!r}
plasticity = "none"
damage = "none"

[sph]
{sph_text}
[loading]
platen_speed_m_s = {speed!r}
ramp_time_s = {RAMP_TIME!r}
contact = "frictionless"

[run]
target_axial_strain = {TARGET_STRAIN!r}
max_steps = {3 * steps * ratio}

[output]
history_every_steps = 20
snapshot_every_steps = {max(1, steps // 4) * ratio}
checkpoint_every_steps = 0
write_png = false
""" + refinement_text(extra.get("refinement")), w


def refinement_text(zone):
    """A [[refinement]] table around the flaws (zone: spacing_ratio, distance_m), or nothing."""
    if not zone:
        return ""
    return (f"\n[[refinement]]\nregion = \"flaws\"\nspacing_ratio = {zone['spacing_ratio']}\n"
            f"distance_m = {zone['distance_m']!r}\n")


def run_one(binary, outroot, name, text, reuse):
    case_file = os.path.join(outroot, name + ".toml")
    outdir = os.path.join(outroot, name)
    if reuse and os.path.exists(os.path.join(outdir, "summary.json")) and os.path.exists(case_file):
        with open(os.path.join(outdir, "summary.json")) as f:
            finished = json.load(f)["stop_reason"] == "target axial strain reached"
        with open(case_file) as f:
            if f.read() == text and finished:
                return outdir, None
    with open(case_file, "w") as f:
        f.write(text)
    if os.path.isdir(outdir):  # --force keeps files of an earlier (interrupted) run
        for fn in os.listdir(outdir):
            if fn.endswith(".h5"):
                os.remove(os.path.join(outdir, fn))
    cmd = [binary, "run", case_file, "-o", outdir, "--force", "--no-plots", "--kokkos-threads=1"]
    env = dict(os.environ, OMP_PROC_BIND="false")
    t0 = time.time()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout}")
    for fn in os.listdir(outdir):  # checkpoints are large and not needed here
        if fn.startswith("checkpoint_"):
            os.remove(os.path.join(outdir, fn))
    return outdir, time.time() - t0


# --------------------------------------------------------------------------------------
# Extraction
# --------------------------------------------------------------------------------------


class Boundary:
    def __init__(self, a, b, n=20000):
        self.a, self.b = a, b
        self.eta = np.linspace(0, 2 * np.pi, n, endpoint=False)
        self.x, self.y = a * np.cos(self.eta), b * np.sin(self.eta)
        ds = np.hypot(a * np.sin(self.eta), b * np.cos(self.eta)) * (2 * np.pi / n)
        self.s = np.concatenate([[0.0], np.cumsum(ds)[:-1]])
        self.perimeter = float(np.sum(ds))

    def arc(self, eta):
        e = np.mod(eta, 2 * np.pi)
        return np.interp(e, np.append(self.eta, 2 * np.pi), np.append(self.s, self.perimeter))

    def arc_distance(self, e1, e2):
        d = np.abs(self.arc(e1) - self.arc(e2))
        return np.minimum(d, self.perimeter - d)

    def nearest(self, px, py):
        """Index of the nearest boundary sample and the distance, per point."""
        idx = np.empty(len(px), dtype=int)
        dist = np.empty(len(px))
        for k in range(0, len(px), 256):
            dx = px[k:k + 256, None] - self.x[None, :]
            dy = py[k:k + 256, None] - self.y[None, :]
            d2 = dx * dx + dy * dy
            i = np.argmin(d2, axis=1)
            idx[k:k + 256] = i
            dist[k:k + 256] = np.sqrt(d2[np.arange(len(i)), i])
        return idx, dist


def read_snapshot(path):
    import h5py
    with h5py.File(path, "r") as f:
        kind = f["kind"][:]
        solid = kind == 0
        return {"ref": f["reference_position_m"][:, :2][solid],
                "stress": f["stress_xx_yy_xy_zz_Pa"][:][solid],
                "step": int(f["step"][0]), "time": float(f["time_s"][0])}


def far_field(snap, height):
    y = np.abs(snap["ref"][:, 1])
    band = (y > 0.2 * height) & (y < 0.35 * height)
    return float(-np.mean(snap["stress"][band, 1])), int(np.sum(band))


def first_layer(snap, geom, dp, boundary):
    beta = math.radians(geom["beta_deg"])
    c, s = math.cos(beta), math.sin(beta)
    x, y = snap["ref"][:, 0], snap["ref"][:, 1]
    xl, yl = c * x + s * y, -s * x + c * y
    a, b = geom["a"], geom["b"]
    near = np.where((np.abs(xl) < a + 3 * dp) & (np.abs(yl) < b + 3 * dp))[0]
    # nearest particle to each boundary sample: those particles are the first layer
    members = set()
    for k in range(0, len(boundary.x), 512):
        dx = boundary.x[k:k + 512, None] - xl[None, near]
        dy = boundary.y[k:k + 512, None] - yl[None, near]
        members.update(near[np.argmin(dx * dx + dy * dy, axis=1)].tolist())
    idx = np.array(sorted(members))
    bi, dist = boundary.nearest(xl[idx], yl[idx])
    eta = boundary.eta[bi]
    order = np.argsort(eta)
    idx, eta, dist = idx[order], eta[order], dist[order]
    sg = snap["stress"][idx]
    # stress in the hole's frame
    sxx = c * c * sg[:, 0] + 2 * c * s * sg[:, 2] + s * s * sg[:, 1]
    syy = s * s * sg[:, 0] - 2 * c * s * sg[:, 2] + c * c * sg[:, 1]
    sxy = -c * s * sg[:, 0] + (c * c - s * s) * sg[:, 2] + c * s * sg[:, 1]
    tx, ty = tangent(eta, a, b)
    return {"idx": idx, "eta": eta, "dist": dist, "xl": xl[idx], "yl": yl[idx],
            "hoop": project(sxx, syy, sxy, tx, ty), "tx": tx, "ty": ty}


def lattice_noise(snap, geom, dp, sigma0):
    """Particle-scale noise near the hole: the rms over the solid particles within a box of
    +-2a (and at least 10 dp) around the centre of (error - mean error of the 4 lattice
    neighbours), error = SPH stress - exact full field, all three in-plane components,
    over sigma0. A smooth error field gives ~0; an oscillation from particle to particle
    does not."""
    half = max(2 * geom["a"], 10 * dp)
    x, y = snap["ref"][:, 0], snap["ref"][:, 1]
    sel = np.where((np.abs(x) < half) & (np.abs(y) < half))[0]
    beta = math.radians(geom["beta_deg"])
    c, s_ = math.cos(beta), math.sin(beta)
    xl, yl = c * x[sel] + s_ * y[sel], -s_ * x[sel] + c * y[sel]
    fx, fy, fxy = stress_field(xl, yl, geom["a"], geom["b"], math.radians(90.0 - geom["beta_deg"]), -sigma0)
    gx = c * c * fx - 2 * c * s_ * fxy + s_ * s_ * fy  # back to the global frame
    gy = s_ * s_ * fx + 2 * c * s_ * fxy + c * c * fy
    gxy = c * s_ * fx + (c * c - s_ * s_) * fxy - c * s_ * fy
    err = snap["stress"][sel][:, :3] - np.stack([gx, gy, gxy], axis=1)
    i = np.round(x[sel] / dp * 2).astype(int)  # lattice sites sit at half or whole dp
    j = np.round(y[sel] / dp * 2).astype(int)
    index = {(a, b): k for k, (a, b) in enumerate(zip(i, j))}
    rows = []
    for k, (a, b) in enumerate(zip(i, j)):
        nb = [index.get((a + 2, b)), index.get((a - 2, b)), index.get((a, b + 2)), index.get((a, b - 2))]
        if None not in nb:
            rows.append(err[k] - 0.25 * sum(err[n] for n in nb))
    if not rows:
        return None
    return float(np.sqrt(np.mean(np.square(rows))) / sigma0)


def analyse_snapshot(snap, geom, dp, height, boundary):
    a, b = geom["a"], geom["b"]
    psi = math.radians(90.0 - geom["beta_deg"])
    sigma0, nband = far_field(snap, height)
    layer = first_layer(snap, geom, dp, boundary)
    sim = layer["hoop"] / sigma0
    # analytic, normalised by sigma0: S = -sigma0
    ana_b = -hoop_boundary(layer["eta"], a, b, psi)
    fx, fy, fxy = stress_field(layer["xl"], layer["yl"], a, b, psi, -1.0)
    ana_f = project(fx, fy, fxy, layer["tx"], layer["ty"])
    dense = -hoop_boundary(boundary.eta, a, b, psi)
    out = {"sigma0_band_Pa": sigma0, "band_particles": nband, "layer_particles": int(len(sim)),
           "mean_layer_offset_dp": float(np.mean(layer["dist"]) / dp),
           "step": snap["step"], "time_s": snap["time"]}
    P = boundary.perimeter
    s_layer = boundary.arc(layer["eta"])

    def circ(d):
        return np.abs((d + 0.5 * P) % P - 0.5 * P)

    for sign, label in ((1.0, "tensile"), (-1.0, "compressive")):
        i_sim = int(np.argmax(sign * sim))
        # Peak position: the centre (in arc length) of the contiguous run of first-layer
        # particles within 5 % of the peak value around the largest one. A flat-topped
        # peak spreads over several particles whose order is set by a few per cent of
        # noise; the arg-max particle alone is reported beside it ("argmax").
        n = len(sim)
        lo = hi = 0
        while lo < n - 1 and sign * sim[(i_sim - lo - 1) % n] >= 0.95 * sign * sim[i_sim]:
            lo += 1
        while hi < n - 1 and sign * sim[(i_sim + hi + 1) % n] >= 0.95 * sign * sim[i_sim]:
            hi += 1
        d_lo = (s_layer[(i_sim - lo) % n] - s_layer[i_sim] + 0.5 * P) % P - 0.5 * P
        d_hi = (s_layer[(i_sim + hi) % n] - s_layer[i_sim] + 0.5 * P) % P - 0.5 * P
        s_peak = (s_layer[i_sim] + 0.5 * (d_lo + d_hi)) % P
        # boundary comparison: the formula's extremum, its nearer symmetric copy
        j = int(np.argmax(sign * dense))
        peak_b = float(dense[j])
        copies = boundary.s[np.abs(dense - peak_b) <= 1e-9 * max(1.0, abs(peak_b))]
        pos_b = float(np.min(circ(s_peak - copies)))
        pos_b_argmax = float(np.min(circ(s_layer[i_sim] - copies)))
        # field comparison: the first-layer particle with the extreme analytic value
        i_f = int(np.argmax(sign * ana_f))
        # the lattice is point-symmetric: the nearer of the (equal) symmetric maxima
        ties = np.abs(ana_f - ana_f[i_f]) <= 1e-6 * abs(ana_f[i_f])
        pos_f = float(np.min(circ(s_peak - s_layer[ties])))
        pos_f_argmax = float(np.min(circ(s_layer[i_sim] - s_layer[ties])))
        out[label] = {
            "sim": float(sim[i_sim]), "sim_eta_deg": float(np.degrees(layer["eta"][i_sim])),
            "sim_plateau_particles": int(lo + hi + 1),
            "boundary": {"analytic": peak_b, "analytic_eta_deg": float(np.degrees(boundary.eta[j])),
                         "rel_err": float(sim[i_sim] / peak_b - 1.0),
                         "position_err_dp": pos_b / dp, "position_err_argmax_dp": pos_b_argmax / dp,
                         "analytic_at_argmax_over_peak": float(dense[np.argmin(np.abs(
                             boundary.eta - layer["eta"][i_sim]))] / peak_b)},
            "field": {"analytic": float(ana_f[i_f]), "analytic_eta_deg": float(np.degrees(layer["eta"][i_f])),
                      "rel_err": float(sim[i_sim] / ana_f[i_f] - 1.0),
                      "position_err_dp": pos_f / dp, "position_err_argmax_dp": pos_f_argmax / dp},
        }
    out["lattice_noise"] = lattice_noise(snap, geom, dp, sigma0)
    scale = float(np.max(np.abs(dense)))
    out["rms_err_boundary_over_peak"] = float(np.sqrt(np.mean((sim - ana_b) ** 2)) / scale)
    out["rms_err_field_over_peak"] = float(np.sqrt(np.mean((sim - ana_f) ** 2)) / np.max(np.abs(ana_f)))
    curve = {"eta_deg": np.degrees(layer["eta"]).round(3).tolist(), "sim": sim.round(5).tolist(),
             "field": ana_f.round(5).tolist()}
    return out, curve


def platen_stress_at(outdir, step):
    with open(os.path.join(outdir, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    best = min(rows, key=lambda r: abs(int(float(r["step"])) - step))
    return float(best["axial_stress_Pa"]), int(float(best["step"]))


def analyse_run(outdir, case, dp, gc, height):
    geom = case_geometry(case)
    boundary = Boundary(geom["a"], geom["b"])
    snaps = sorted(fn for fn in os.listdir(outdir) if fn.startswith("snapshot_") and fn.endswith(".h5"))
    final = read_snapshot(os.path.join(outdir, snaps[-1]))
    res, curve = analyse_snapshot(final, geom, dp, height, boundary)
    platen, pstep = platen_stress_at(outdir, final["step"])
    res["sigma0_platen_Pa"] = platen
    res["platen_over_band"] = platen / res["sigma0_band_Pa"]
    # quasi-static: the snapshot nearest 75 % of the run
    steps = [int(fn[9:-3]) for fn in snaps]
    target = 0.75 * final["step"]
    k = min(range(len(steps) - 1), key=lambda i: abs(steps[i] - target)) if len(steps) > 1 else None
    if k is not None:
        early, _ = analyse_snapshot(read_snapshot(os.path.join(outdir, snaps[k])), geom, dp, height, boundary)
        res["quasi_static"] = {
            "early_step": early["step"], "early_sigma0_Pa": early["sigma0_band_Pa"],
            "tensile_change": early["tensile"]["sim"] / res["tensile"]["sim"] - 1.0,
            "compressive_change": early["compressive"]["sim"] / res["compressive"]["sim"] - 1.0}
    # every snapshot past 20 % of the final far-field stress: how the numbers evolve
    series = []
    for fn in snaps[:-1]:
        if int(fn[9:-3]) > 0.98 * final["step"]:
            continue
        snap = read_snapshot(os.path.join(outdir, fn))
        if far_field(snap, height)[0] < 0.2 * res["sigma0_band_Pa"]:
            continue
        r, _ = analyse_snapshot(snap, geom, dp, height, boundary)
        series.append(r)
    series.append({k: v for k, v in res.items() if k not in ("quasi_static",)})
    res["series"] = [{"step": r["step"], "time_s": r["time_s"], "sigma0_band_Pa": r["sigma0_band_Pa"],
                      "tensile_sim": r["tensile"]["sim"], "tensile_err_boundary": r["tensile"]["boundary"]["rel_err"],
                      "tensile_err_field": r["tensile"]["field"]["rel_err"],
                      "compressive_sim": r["compressive"]["sim"],
                      "compressive_err_boundary": r["compressive"]["boundary"]["rel_err"],
                      "compressive_err_field": r["compressive"]["field"]["rel_err"],
                      "rms_err_field_over_peak": r["rms_err_field_over_peak"],
                      "lattice_noise": r["lattice_noise"]}
                     for r in series]
    with open(os.path.join(outdir, "summary.json")) as f:
        summary = json.load(f)
    res.update({"case": case, "dp_m": dp, "gradient_correction": gc, "plate_m": height,
                "particles_across_aperture": 2 * geom["b"] / dp,
                "particles": summary["particles"], "steps": summary["steps"], "wall_s": summary["wall_s"],
                "stop_reason": summary["stop_reason"]})
    return res, curve


# --------------------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------------------

# case: (spacings, gradient-correction settings)
FULL = {"circle": ([1.0e-3, 0.5e-3, 0.25e-3], (False, True)),
        "ellipse_b0": ([1.3e-3, 0.65e-3, 0.325e-3], (False, True)),
        "ellipse_b45": ([1.3e-3, 0.65e-3, 0.325e-3], (False, True)),
        "ellipse_b90": ([1.3e-3, 0.65e-3, 0.325e-3], (False, True))}
QUICK = {"circle": ([1.0e-3, 0.5e-3], (True,)), "ellipse_b90": ([1.3e-3], (False, True))}
# Diagnostics (full mode): loading rate, plate size, artificial stress, the cut.
DIAGNOSTICS = [
    ("circle_half_speed", "circle", 0.5e-3, True, {"platen_speed": 0.05}),
    ("circle_plate2x", "circle", 1.0e-3, True, {"plate_factor": 2.0}),
    ("circle_no_art_stress", "circle", 0.5e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b45_no_art_stress", "ellipse_b45", 0.65e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b45_no_cut", "ellipse_b45", 0.65e-3, True, {"sph": {"flaw_cut": '"none"'}}),
    ("ellipse_b0_no_art_stress", "ellipse_b0", 0.65e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b0_wendland", "ellipse_b0", 0.65e-3, True, {"sph": {"kernel": '"wendland_c2"'}}),
    ("ellipse_b0_fine_no_art_stress", "ellipse_b0", 0.325e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b45_fine_no_art_stress", "ellipse_b45", 0.325e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("circle_fine_no_art_stress", "circle", 0.25e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("circle_coarse_no_art_stress", "circle", 1.0e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b0_coarse_no_art_stress", "ellipse_b0", 1.3e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
    ("ellipse_b45_coarse_no_art_stress", "ellipse_b45", 1.3e-3, True, {"sph": {"artificial_stress_epsilon": 0.0}}),
]


def run_name(case, dp, gc):
    return f"{case}_dp{dp * 1e3:g}mm_gc{'on' if gc else 'off'}"


def order(e1, e2, dp1, dp2):
    if e1 is None or e2 is None or e1 <= 0 or e2 <= 0:
        return None
    return math.log(e1 / e2) / math.log(dp1 / dp2)


def convergence(runs, plan):
    conv = {}
    for case, (dps, gcs) in plan.items():
        for gc in gcs:
            rs = [next(r for r in runs if r["case"] == case and r["dp_m"] == dp and r["gradient_correction"] == gc)
                  for dp in dps]
            entry = {"dp_m": dps}
            for label in ("tensile", "compressive"):
                for cmp_ in ("boundary", "field"):
                    errs = [abs(r[label][cmp_]["rel_err"]) for r in rs]
                    entry[f"{label}_{cmp_}_abs_err"] = errs
                    entry[f"{label}_{cmp_}_order"] = [order(errs[i], errs[i + 1], dps[i], dps[i + 1])
                                                      for i in range(len(dps) - 1)]
            errs = [r["rms_err_field_over_peak"] for r in rs]
            entry["rms_field_err"] = errs
            entry["rms_field_order"] = [order(errs[i], errs[i + 1], dps[i], dps[i + 1]) for i in range(len(dps) - 1)]
            conv[f"{case}_gc{'on' if gc else 'off'}"] = entry
    return conv


def tolerance_checks(runs, conv, prefix=""):
    """Check 11: peak tensile hoop stress within 10 % and its position within one spacing at
    >= 4 particles across the aperture; the error falls as dp is halved."""
    checks = []
    for r in runs:
        if r["particles_across_aperture"] < 4 - 1e-9:
            continue
        tag = f"{prefix}{r['case']}_dp{r['dp_m'] * 1e3:g}mm_gc{'on' if r['gradient_correction'] else 'off'}"
        for cmp_ in ("boundary", "field"):
            t = r["tensile"][cmp_]
            checks.append({"name": f"{tag}_{cmp_}_tensile_peak_within_10pct",
                           "value": t["rel_err"], "passed": abs(t["rel_err"]) <= 0.10})
            checks.append({"name": f"{tag}_{cmp_}_tensile_position_within_1dp",
                           "value": t["position_err_dp"], "passed": t["position_err_dp"] <= 1.0})
    for key, entry in conv.items():
        for cmp_ in ("boundary", "field"):
            errs = entry[f"tensile_{cmp_}_abs_err"]
            checks.append({"name": f"{prefix}{key}_{cmp_}_tensile_error_falls_as_dp_halves", "value": errs,
                           "passed": all(errs[i + 1] < errs[i] for i in range(len(errs) - 1))})
    return checks


def pct(x):
    return "–" if x is None else f"{100 * x:+.1f} %"


def fmt_order(x):
    return "–" if x is None else f"{x:.2f}"


def main_table(runs, plan):
    L = ["| case | dp (mm) | across 2b | gc | tens. sim | tens. exact (bdy) | err bdy | pos bdy (dp) "
         "| tens. exact (field) | err field | pos field (dp) | comp. sim | comp. exact (bdy) | err bdy "
         "| comp. exact (field) | err field | sigma_platen/sigma_band | wall (s) |",
         "|" + "---|" * 18]
    for case, (dps, gcs) in plan.items():
        for gc in gcs:
            for dp in dps:
                r = next(x for x in runs if x["case"] == case and x["dp_m"] == dp and x["gradient_correction"] == gc)
                t, c = r["tensile"], r["compressive"]
                L.append(f"| {case} | {dp * 1e3:g} | {r['particles_across_aperture']:.3g} | {'on' if gc else 'off'} "
                         f"| {t['sim']:.3f} | {t['boundary']['analytic']:.3f} | {pct(t['boundary']['rel_err'])} "
                         f"| {t['boundary']['position_err_dp']:.2f} ({t['boundary']['position_err_argmax_dp']:.2f}) "
                         f"| {t['field']['analytic']:.3f} "
                         f"| {pct(t['field']['rel_err'])} | {t['field']['position_err_dp']:.2f} "
                         f"({t['field']['position_err_argmax_dp']:.2f}) "
                         f"| {c['sim']:.3f} | {c['boundary']['analytic']:.3f} | {pct(c['boundary']['rel_err'])} "
                         f"| {c['field']['analytic']:.3f} | {pct(c['field']['rel_err'])} "
                         f"| {r['platen_over_band']:.3f} | {r['wall_s']:.0f} |")
    return L


def conv_table(conv):
    L = ["Convergence order of |peak error| as dp halves (coarse->mid, mid->fine):", "",
         "| case | gc | tensile bdy | tensile field | compressive bdy | compressive field | rms field |",
         "|---|---|---|---|---|---|---|"]
    for key, e in conv.items():
        case, gc = key.rsplit("_gc", 1)
        cells = [", ".join(fmt_order(o) for o in e[k]) for k in
                 ("tensile_boundary_order", "tensile_field_order", "compressive_boundary_order",
                  "compressive_field_order", "rms_field_order")]
        L.append(f"| {case} | {gc} | " + " | ".join(cells) + " |")
    return L


def series_table(runs, plan):
    L = ["Time evolution at the finest spacing: per snapshot, far-field stress, peaks (sigma_tt/sigma0) and "
         "the particle-scale noise near the hole (rms of the SPH-minus-exact stress error minus its 4-neighbour "
         "mean, over sigma0; a smooth error gives ~0):", "",
         "| case | gc | snapshots: t (us), sigma0 (MPa), tensile, compressive, noise |", "|---|---|---|"]
    for case, (dps, gcs) in plan.items():
        for gc in gcs:
            r = next(x for x in runs if x["case"] == case and x["dp_m"] == dps[-1] and x["gradient_correction"] == gc)
            cells = "; ".join(f"{1e6 * q['time_s']:.0f}, {1e-6 * q['sigma0_band_Pa']:.2f}, {q['tensile_sim']:.3f}, "
                              f"{q['compressive_sim']:.3f}, {q['lattice_noise']:.3f}" for q in r["series"])
            L.append(f"| {case} dp {dps[-1] * 1e3:g} mm | {'on' if gc else 'off'} | {cells} |")
    return L


def write_markdown(path, runs, conv, plan, diags, noas=None):
    L = ["# Check 11: hoop stress around an open flaw (elastic), SPH vs closed form", "",
         "Hoop stress on the first particle layer around the hole, normalised by the far-field stress of "
         "the same snapshot (mean sigma_yy over full-width bands at 0.2-0.35 H). Peak values are sigma_tt/sigma0 "
         "(tension positive, load: uniaxial compression along y). *boundary*: against the closed form on the "
         "boundary at the particle's nearest boundary point; *field*: against the full-field solution at the "
         "particle's position. Position: arc distance of the simulated peak (centre of the particles within 5 % of "
         "it; in brackets the arg-max particle) from the analytic one, in spacings. "
         "gc: sph.gradient_correction. Final snapshot of each run.", "",
         "## Artificial stress epsilon = 0.3 (the solver default until 2026-12-23)", ""]
    L += main_table(runs, plan) + [""] + conv_table(conv) + [""] + series_table(runs, plan)
    if noas:
        noas_runs, noas_conv, noas_plan = noas
        L += ["", "## Artificial stress off (sph.artificial_stress_epsilon = 0), gradient correction on", ""]
        L += main_table(noas_runs, noas_plan) + [""] + conv_table(noas_conv) + [""] + series_table(noas_runs, noas_plan)
    if diags:
        L += ["", "## Diagnostics (gc on; compare with the main run of the same case and spacing)", "",
              "| run | dp (mm) | tens. sim | err bdy | err field | comp. sim "
              "| err bdy | err field | noise (final) | wall (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
        for name, r in sorted(diags.items()):
            t, c = r["tensile"], r["compressive"]
            L.append(f"| {name} | {r['dp_m'] * 1e3:g} | {t['sim']:.3f} | {pct(t['boundary']['rel_err'])} "
                     f"| {pct(t['field']['rel_err'])} | {c['sim']:.3f} | {pct(c['boundary']['rel_err'])} "
                     f"| {pct(c['field']['rel_err'])} | {r['lattice_noise']:.3f} | {r['wall_s']:.0f} |")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def plot(path, case, curves, plan, note=""):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    geom = case_geometry(case)
    psi = math.radians(90.0 - geom["beta_deg"])
    eta = np.linspace(0, 2 * np.pi, 4001)
    exact = -hoop_boundary(eta, geom["a"], geom["b"], psi)
    dps, gcs = plan[case]
    fig, axes = plt.subplots(1, len(gcs), figsize=(6.5 * len(gcs), 4.6), sharey=True, squeeze=False)
    axes = axes[0]
    colours = ["tab:blue", "tab:orange", "tab:green"]
    for ax, gc in zip(axes, gcs):
        ax.plot(np.degrees(eta), exact, "k-", lw=1.2, label="closed form on the boundary")
        for colour, dp in zip(colours, dps):
            c = curves[(case, dp, gc)]
            ax.plot(c["eta_deg"], c["field"], color=colour, lw=0.8, ls=":")
            ax.plot(c["eta_deg"], c["sim"], "o", ms=2.5, color=colour,
                    label=f"SPH dp = {dp * 1e3:g} mm (dotted: exact at the particles)")
        ax.set_xlabel("boundary parameter eta (deg; x = a cos eta, y = b sin eta in the hole frame)")
        ax.set_title(f"{case}, gradient correction {'on' if gc else 'off'}{note}")
        ax.grid(alpha=0.3)
        ax.set_xlim(0, 360)
    axes[0].set_ylabel("hoop stress / far-field stress (tension +)")
    axes[0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sphfrac", default=os.path.join(ROOT, "build", "openmp", "bin", "sphfrac"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "verification", "hole_stress"))
    ap.add_argument("--results", default=None)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--reuse", action="store_true", help="skip runs whose case file and outputs exist")
    ap.add_argument("--no-diagnostics", action="store_true")
    args = ap.parse_args()

    formula = self_check()
    print("hole_stress: closed form checked:", "; ".join(formula.values()), flush=True)

    plan = QUICK if args.quick else FULL
    results = args.results or (os.path.join(args.out, "results") if args.quick
                               else os.path.join(HERE, "results"))
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(results, exist_ok=True)

    jobs = []  # (name, case, dp, gc, text, height)
    for case, (dps, gcs) in plan.items():
        for dp in dps:
            for gc in gcs:
                text, w = case_text(case, dp, gc)
                jobs.append((run_name(case, dp, gc), case, dp, gc, text, w, False))
    if not args.quick and not args.no_diagnostics:
        for name, case, dp, gc, extra in DIAGNOSTICS:
            text, w = case_text(case, dp, gc, extra)
            jobs.append((name, case, dp, gc, text, w, True))
    # largest first, so the long runs overlap
    jobs.sort(key=lambda j: -(j[5] / j[2]) ** 3)

    def work(job):
        name, case, dp, gc, text, w, diag = job
        outdir, wall = run_one(args.sphfrac, args.out, name, text, args.reuse)
        print(f"hole_stress: {name}: {'reused' if wall is None else f'{wall:.0f} s'}", flush=True)
        return job, outdir

    runs, curves, diags, noas_curves = [], {}, {}, {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for job, outdir in pool.map(work, jobs):
            name, case, dp, gc, text, w, diag = job
            res, curve = analyse_run(outdir, case, dp, gc, w)
            res["name"] = name
            if diag:
                diags[name] = res
                if name.endswith("no_art_stress"):
                    noas_curves[(case, dp, gc)] = curve
            else:
                runs.append(res)
                curves[(case, dp, gc)] = curve

    conv = convergence(runs, plan)
    checks = tolerance_checks(runs, conv)
    # the artificial-stress-off diagnostics that form a spacing series (gc on)
    noas_runs = [r for n, r in diags.items() if n.endswith("no_art_stress")]
    noas_plan = {}
    for case in plan:
        dps = sorted({r["dp_m"] for r in noas_runs if r["case"] == case}, reverse=True)
        if len(dps) >= 2:
            noas_plan[case] = (dps, (True,))
    noas_conv = convergence(noas_runs, noas_plan)
    checks += tolerance_checks([r for r in noas_runs if r["case"] in noas_plan], noas_conv, "no_art_stress_")

    quick_asserts = []
    if args.quick:
        def get(case, dp, gc):
            return next(r for r in runs if r["case"] == case and r["dp_m"] == dp and r["gradient_correction"] == gc)
        # With the gradient correction (without it the tensile peak wanders by 2-3 spacings
        # at 0.5 mm: see results/hole_stress.md); 20 particles across the hole at 0.5 mm.
        c1, c2 = get("circle", 1.0e-3, True), get("circle", 0.5e-3, True)
        for cmp_ in ("boundary", "field"):
            quick_asserts.append((f"circle_gcon_{cmp_}_tensile_error_falls_from_1_to_0.5mm",
                                  abs(c2["tensile"][cmp_]["rel_err"]) < abs(c1["tensile"][cmp_]["rel_err"])))
        quick_asserts += [
            ("circle_dp0.5mm_gcon_field_tensile_peak_within_10pct", abs(c2["tensile"]["field"]["rel_err"]) <= 0.10),
            ("circle_dp1mm_gcon_boundary_tensile_position_within_1dp", c1["tensile"]["boundary"]["position_err_dp"] <= 1.0),
            ("circle_dp0.5mm_gcon_boundary_tensile_position_within_1dp", c2["tensile"]["boundary"]["position_err_dp"] <= 1.0),
            ("circle_dp0.5mm_gcon_field_tensile_position_within_1dp", c2["tensile"]["field"]["position_err_dp"] <= 1.0),
        ]
        # quasi-static: the platen stress and the far-field band agree
        for r in runs:
            quick_asserts.append((f"{r['name']}_platen_stress_within_2pct_of_far_field",
                                  abs(r["platen_over_band"] - 1.0) <= 0.02))

    doc = {"check": "physics.md section 5, check 11", "mode": "quick" if args.quick else "full",
           "closed_form_self_check": formula,
           "setup": {"E_Pa": E_PA, "nu": NU, "rho_kg_m3": RHO, "platen_speed_m_s": PLATEN_SPEED,
                     "ramp_time_s": RAMP_TIME, "target_axial_strain": TARGET_STRAIN, "h_over_dp": H_OVER_DP,
                     "circle_radius_m": CIRCLE_R, "ellipse_a_m": ELLIPSE_A, "ellipse_b_m": ELLIPSE_B,
                     "ellipse_tip_radius_m": ELLIPSE_B ** 2 / ELLIPSE_A,
                     "far_field": "minus mean sigma_yy of the solid particles with 0.2 H < |y_ref| < 0.35 H"},
           "runs": runs, "convergence": conv, "tolerance_checks": checks, "diagnostics": diags,
           "convergence_no_art_stress": noas_conv,
           "quick_asserts": [{"name": n, "passed": bool(p)} for n, p in quick_asserts]}
    with open(os.path.join(results, "hole_stress.json"), "w") as f:
        json.dump(doc, f, indent=1)
    write_markdown(os.path.join(results, "hole_stress.md"), runs, conv, plan, diags,
                   (noas_runs, noas_conv, noas_plan) if noas_plan else None)
    for case in plan:
        plot(os.path.join(results, f"hoop_{case}.png"), case, curves, plan)
    for case in noas_plan:
        plot(os.path.join(results, f"hoop_{case}_no_art_stress.png"), case, noas_curves, noas_plan,
             ", artificial stress off")

    with open(os.path.join(results, "hole_stress.md")) as f:
        print(f.read())
    failed = [n for n, p in quick_asserts if not p]
    for n, p in quick_asserts:
        print(f"hole_stress: {'PASS' if p else 'FAIL'} {n}")
    if failed:
        sys.exit(f"hole_stress: {len(failed)} assertion(s) failed: {', '.join(failed)}")


if __name__ == "__main__":
    main()
