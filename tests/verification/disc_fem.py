#!/usr/bin/env python3
"""An independent reference for the Brazilian disc's elastic centre stress (physics.md R50):
plane-strain linear finite elements (constant-strain triangles on a body-fitted Delaunay mesh,
scipy), nothing shared with the SPH solver. Three loadings:
- "rigid_flats": the flattened disc between rigid frictionless flat platens (the flats' nodes
  move by -/+ delta in y and slide freely in x), the SPH runs' loading;
- "uniform_flats": the same disc with a uniform pressure on its flats;
- "hondros_arcs": the round disc under a uniform radial pressure on two arcs of half-angle
  alpha, the load Hondros' solution assumes, so that the mesh is checked against the analytic
  centre stress (2 p / pi) (sin 2 alpha - alpha).
Each gives the centre's sigma_xx (the area-weighted mean over the elements whose centroid lies
within --centre-radius of the centre, as flattened_disc.py averages the particles) over
2P / (pi D t), P the platen force (the loads' resultant).

  disc_fem.py [--diameter 0.04] [--flat-angles 25.68 31.48] [--sizes 4e-4 2e-4 1e-4]

Prints each loading's factor per mesh size; the change between the two finest is the
reference's error (under 0.4 % at 0.2 mm)."""
import argparse
import functools
import math

import numpy as np
import scipy.sparse
import scipy.sparse.linalg
import scipy.spatial

YOUNG = 5.96e9
POISSON = 0.2
CENTRE_RADIUS = 1e-3


def mesh(radius, flat_y, size, arc_break=None):
    """Nodes and triangles of the disc x^2 + y^2 <= R^2, |y| <= flat_y (flat_y >= R: no flats),
    size h: a square lattice through the centre, kept 0.4 h inside, plus boundary nodes about h
    apart on the arcs and the flats (with nodes at the angles +-arc_break from the y axis, where
    an arc load ends); the domain is convex, so its Delaunay triangulation is the body-fitted
    mesh. Returns nodes (n, 2), triangles (m, 3) and the flags of the nodes on the top and the
    bottom flat."""
    n = int(radius / size) + 1
    grid = np.arange(-n, n + 1) * size
    gx, gy = np.meshgrid(grid, grid)
    inner = np.column_stack([gx.ravel(), gy.ravel()])
    keep = (np.hypot(inner[:, 0], inner[:, 1]) <= radius - 0.4 * size) & (np.abs(inner[:, 1]) <= flat_y - 0.4 * size)
    boundary = [inner[keep]]
    # the right half's boundary angles from the top (pi/2) down to the bottom (-pi/2)
    half_angle = math.acos(flat_y / radius) if flat_y < radius else 0.0
    breaks = [math.pi / 2 - half_angle, -math.pi / 2 + half_angle]
    if arc_break:
        breaks[1:1] = [math.pi / 2 - arc_break, -math.pi / 2 + arc_break]
    for start, end in zip(breaks[:-1], breaks[1:]):
        theta = np.linspace(start, end, max(2, int(round(radius * (start - end) / size)) + 1))
        for side in (1.0, -1.0):
            boundary.append(np.column_stack([side * radius * np.cos(theta), radius * np.sin(theta)]))
    if half_angle:
        half_width = radius * math.sin(half_angle)
        xs = np.linspace(-half_width, half_width, max(2, int(round(2 * half_width / size)) + 1))
        for sign in (1.0, -1.0):
            boundary.append(np.column_stack([xs, np.full_like(xs, sign * flat_y)]))
    nodes = np.unique(np.round(np.vstack(boundary), 15), axis=0)
    triangles = scipy.spatial.Delaunay(nodes).simplices
    area = triangle_areas(nodes, triangles)
    triangles[area < 0] = triangles[area < 0][:, ::-1]     # all counter-clockwise
    triangles = triangles[np.abs(area) > 1e-6 * size * size]   # hull slivers, if any
    tol = 1e-9 * radius
    on_flat = half_angle > 0
    top = on_flat & (np.abs(nodes[:, 1] - flat_y) < tol)
    bottom = on_flat & (np.abs(nodes[:, 1] + flat_y) < tol)
    return nodes, triangles, top, bottom


def triangle_areas(nodes, triangles):
    p = nodes[triangles]
    return 0.5 * ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
                  - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1]))


def strain_matrices(nodes, triangles):
    """B (m, 3, 6) of each constant-strain triangle (counter-clockwise) and its area."""
    p = nodes[triangles]
    area = triangle_areas(nodes, triangles)
    b = np.stack([p[:, 1, 1] - p[:, 2, 1], p[:, 2, 1] - p[:, 0, 1], p[:, 0, 1] - p[:, 1, 1]], axis=1)
    c = np.stack([p[:, 2, 0] - p[:, 1, 0], p[:, 0, 0] - p[:, 2, 0], p[:, 1, 0] - p[:, 0, 0]], axis=1)
    B = np.zeros((len(triangles), 3, 6))
    B[:, 0, 0::2] = b
    B[:, 1, 1::2] = c
    B[:, 2, 0::2] = c
    B[:, 2, 1::2] = b
    return B / (2.0 * area)[:, None, None], area


def plane_strain_elasticity():
    lam = YOUNG * POISSON / ((1 + POISSON) * (1 - 2 * POISSON))
    mu = YOUNG / (2 * (1 + POISSON))
    return np.array([[lam + 2 * mu, lam, 0.0], [lam, lam + 2 * mu, 0.0], [0.0, 0.0, mu]])


def stiffness(nodes, triangles):
    B, area = strain_matrices(nodes, triangles)
    ke = np.einsum("eik,ij,ejl->ekl", B, plane_strain_elasticity(), B) * area[:, None, None]
    dofs = np.stack([2 * triangles, 2 * triangles + 1], axis=2).reshape(len(triangles), 6)
    rows = np.repeat(dofs, 6, axis=1).ravel()
    cols = np.tile(dofs, (1, 6)).ravel()
    n = 2 * len(nodes)
    return scipy.sparse.csr_matrix((ke.ravel(), (rows, cols)), shape=(n, n)), B


def boundary_edges(triangles):
    """Edges that belong to one triangle only (the mesh's boundary), as node pairs."""
    edges = np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique[counts == 1]


def pressure_loads(nodes, edges, pressure_on):
    """Consistent nodal forces of a uniform pressure 1 Pa (per unit thickness) on the boundary
    edges whose midpoint pressure_on(x, y) accepts, pushing along the inward normal."""
    f = np.zeros(2 * len(nodes))
    for a, b in edges:
        mid = 0.5 * (nodes[a] + nodes[b])
        if not pressure_on(mid):
            continue
        tangent = nodes[b] - nodes[a]
        normal = np.array([tangent[1], -tangent[0]])
        if np.dot(normal, mid) > 0:       # make it point inwards (the disc's centre is the origin)
            normal = -normal
        for node in (a, b):               # |normal| is the edge length: half to each end
            f[2 * node:2 * node + 2] += 0.5 * normal
    return f


def solve(K, f, fixed, values):
    free = np.setdiff1d(np.arange(K.shape[0]), fixed)
    u = np.zeros(K.shape[0])
    u[fixed] = values
    rhs = f[free] - K[free][:, fixed] @ values
    u[free] = scipy.sparse.linalg.spsolve(K[free][:, free].tocsc(), rhs)
    return u


def centre_sigma_xx(nodes, triangles, B, u):
    dofs = np.stack([2 * triangles, 2 * triangles + 1], axis=2).reshape(len(triangles), 6)
    strain = np.einsum("eij,ej->ei", B, u[dofs])
    stress = strain @ plane_strain_elasticity().T
    centroid = nodes[triangles].mean(axis=1)
    area = triangle_areas(nodes, triangles)
    near = np.hypot(centroid[:, 0], centroid[:, 1]) <= CENTRE_RADIUS
    return float(np.sum(stress[near, 0] * area[near]) / np.sum(area[near]))


def nearest(nodes, mask, point):
    candidates = np.flatnonzero(mask)
    return int(candidates[np.argmin(np.hypot(*(nodes[candidates] - point).T))])


@functools.lru_cache(maxsize=4)
def discretised(radius, flat_y, size, arc_break):
    """The mesh with its stiffness and strain matrices, built once for the loadings that share it
    (the rigid and the uniform flats)."""
    nodes, triangles, top, bottom = mesh(radius, flat_y, size, arc_break)
    K, B = stiffness(nodes, triangles)
    return nodes, triangles, top, bottom, K, B


def centre_factor(loading, diameter, flat_angle_deg, size):
    """Centre sigma_xx over 2P/(pi D) per unit thickness for one mesh size, and the mesh's
    node count."""
    radius = 0.5 * diameter
    alpha = 0.5 * math.radians(flat_angle_deg)
    flat_y = radius * math.cos(alpha) if loading != "hondros_arcs" else 2.0 * radius
    nodes, triangles, top, bottom, K, B = discretised(radius, flat_y, size,
                                                      alpha if loading == "hondros_arcs" else None)
    if loading == "rigid_flats":
        delta = 1e-3 * diameter
        anchors = [nearest(nodes, top, np.array([0.0, flat_y])), nearest(nodes, bottom, np.array([0.0, -flat_y]))]
        fixed = np.concatenate([2 * np.flatnonzero(top) + 1, 2 * np.flatnonzero(bottom) + 1, 2 * np.array(anchors)])
        values = np.concatenate([np.full(top.sum(), -delta), np.full(bottom.sum(), delta), np.zeros(2)])
        u = solve(K, np.zeros(K.shape[0]), fixed, values)
        force = -(K @ u)[2 * np.flatnonzero(top) + 1].sum()   # the platen's push on the disc, N per m
    else:
        edges = boundary_edges(triangles)
        if loading == "uniform_flats":
            f = pressure_loads(nodes, edges, lambda m: abs(abs(m[1]) - flat_y) < 1e-9 * radius)
        else:
            f = pressure_loads(nodes, edges, lambda m: abs(m[0]) <= abs(m[1]) * math.tan(alpha) + 1e-12)
        force = -f[2 * np.flatnonzero(nodes[:, 1] > 0) + 1].sum()
        # rigid-body modes: the centre node fixed, the top node of the y axis kept on it
        centre = nearest(nodes, np.ones(len(nodes), bool), np.zeros(2))
        top_node = nearest(nodes, nodes[:, 1] > 0.5 * radius, np.array([0.0, radius]))
        fixed = np.array([2 * centre, 2 * centre + 1, 2 * top_node])
        u = solve(K, f, fixed, np.zeros(3))
    nominal = 2.0 * force / (math.pi * diameter)
    return centre_sigma_xx(nodes, triangles, B, u) / nominal, len(nodes)


def hondros_factor(alpha):
    """Centre tension of a disc under a uniform radial pressure p on two arcs of half-angle
    alpha (radians), (2p/pi)(sin 2 alpha - alpha), over 2P/(pi D t) with P = 2 p R t sin alpha
    the arcs' resultant, the force a platen measures."""
    return (math.sin(2.0 * alpha) - alpha) / math.sin(alpha)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--diameter", type=float, default=0.04)
    ap.add_argument("--flat-angles", type=float, nargs="+", default=[25.68, 31.48])
    ap.add_argument("--sizes", type=float, nargs="+", default=[4e-4, 2e-4, 1e-4])
    args = ap.parse_args()
    for angle in args.flat_angles:
        for loading in ("hondros_arcs", "uniform_flats", "rigid_flats"):
            values = []
            for size in args.sizes:
                value, count = centre_factor(loading, args.diameter, angle, size)
                values.append(value)
                print(f"D = {args.diameter * 1e3:g} mm, 2 alpha = {angle:g} deg, {loading}, h = {size * 1e3:g} mm "
                      f"({count} nodes): centre sigma_xx / (2P/(pi D t)) = {value:.4f}", flush=True)
            extra = f", Hondros {hondros_factor(0.5 * math.radians(angle)):.4f}" if loading == "hondros_arcs" else ""
            print(f"  -> change between the two finest meshes {values[-1] - values[-2]:+.4f}{extra}", flush=True)


if __name__ == "__main__":
    main()
