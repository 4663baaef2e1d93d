"""Named tiny problems used by several test files and benchmarks: geometry and QPs."""

from __future__ import annotations

import itertools

import numpy as np
import scipy.sparse as sp

from ccdrake.errors import ProblemError
from ccdrake.geometry import ConvexObject
from ccdrake.solvers.qp import QPProblem


def box(lo, hi, rotation=None, name=""):
    """Box [lo, hi] as a ConvexObject, optionally rotated about its centre."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array(list(itertools.product(*zip(lo, hi, strict=True))))
    if rotation is not None:
        mid = 0.5 * (lo + hi)
        corners = (corners - mid) @ np.asarray(rotation).T + mid
    return ConvexObject.from_points(corners, name=name)


def make_path_qp(T: int = 32, n: int = 7, n_collision: int = 100, seed: int = 0,
                 smooth_weight: float = 1.0, prox_weight: float = 1e-2) -> QPProblem:
    """A synthetic QP shaped like one SQP step of the path problem (eq. 8), for tests/benchmarks.

    Variables: T waypoints x n joints stacked waypoint-major (x[t*n + j]). Cost:
    ``smooth_weight * sum_t ||X_{t+1} - X_t||^2 + prox_weight * ||X - X_ref||^2`` (block
    tridiagonal P). Rows: start and goal fixed (2n equalities), ``n_collision`` linearised
    collision rows ``g . X_t >= b`` each on one random interior waypoint, and joint limits as
    identity rows. ``b`` is drawn so that a bumped path is feasible while the straight line
    (the unconstrained optimum) is not, so many rows are active at the solution.
    """
    if T < 3 or n < 1 or n_collision < 0:
        raise ProblemError(f"make_path_qp needs T >= 3, n >= 1, n_collision >= 0; "
                           f"got T={T}, n={n}, n_collision={n_collision}")
    rng = np.random.default_rng(seed)
    N = T * n
    # Smoothness: D' D with D the (T-1) x T first difference, kron identity(n).
    Dt = sp.diags([-np.ones(T - 1), np.ones(T - 1)], [0, 1], shape=(T - 1, T))
    L = sp.kron(Dt.T @ Dt, sp.eye(n))
    P = sp.csc_matrix(2.0 * smooth_weight * L + 2.0 * prox_weight * sp.eye(N))
    start, goal = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    s = np.linspace(0.0, 1.0, T)[:, None]
    line = (1 - s) * start + s * goal
    bump = np.sin(np.pi * s) * rng.uniform(-0.6, 0.6, n)
    feas = line + bump
    x_ref = (line + 0.5 * bump).reshape(-1)
    q = -2.0 * prox_weight * x_ref
    rows, cols, vals, lo, hi = [], [], [], [], []
    # Start and goal equalities.
    for k, (t, val) in enumerate(((0, start), (T - 1, goal))):
        rows.append(np.arange(n) + k * n), cols.append(t * n + np.arange(n))
        vals.append(np.ones(n))
        lo.append(val), hi.append(val)
    m = 2 * n
    # Collision rows g . X_t >= b, each on one interior waypoint.
    ts = rng.integers(1, T - 1, n_collision)
    g = rng.standard_normal((n_collision, n))
    g /= np.linalg.norm(g, axis=1, keepdims=True)
    g *= np.sign(np.einsum("ij,ij->i", g, bump[ts]) + 1e-12)[:, None]  # push along the bump
    b = np.einsum("ij,ij->i", g, feas[ts]) - rng.uniform(0.0, 0.05, n_collision)
    rows.append(np.repeat(np.arange(n_collision) + m, n))
    cols.append((ts[:, None] * n + np.arange(n)).reshape(-1)), vals.append(g.reshape(-1))
    lo.append(b), hi.append(np.full(n_collision, np.inf))
    m += n_collision
    # Joint limits.
    lim = np.maximum(np.abs(feas).max(axis=0), np.abs(line).max(axis=0)) + 0.3
    rows.append(np.arange(N) + m), cols.append(np.arange(N)), vals.append(np.ones(N))
    lo.append(np.tile(-lim, T)), hi.append(np.tile(lim, T))
    m += N
    A = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(m, N))
    return QPProblem(P=P, q=q, A=A, l=np.concatenate(lo), u=np.concatenate(hi))


def voxel_mesh(filled, pitch: float):
    """Watertight surface of a boolean voxel grid (cells ``pitch`` wide, the grid's corner at the
    origin) as a trimesh: one quad per face between a filled and an empty cell."""
    import trimesh

    grid = np.pad(np.asarray(filled, bool), 1)
    verts: dict[tuple, int] = {}
    faces = []
    for ax in range(3):
        u, v = (a for a in range(3) if a != ax)
        step = np.diff(grid.astype(np.int8), axis=ax)  # +1: empty -> filled along ax
        for sign in (1, -1):
            for idx in np.argwhere(step == sign):
                base = idx.copy()
                base[ax] += 1
                quad = []
                for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    p = base.copy()
                    p[u] += du
                    p[v] += dv
                    quad.append(verts.setdefault(tuple(p), len(verts)))
                a, b, c, d = quad
                faces += [(a, b, c), (a, c, d)] if sign == -1 else [(a, c, b), (a, d, c)]
    V = (np.array(sorted(verts, key=verts.get), float) - 1) * pitch
    mesh = trimesh.Trimesh(V, np.array(faces), process=True)
    trimesh.repair.fix_normals(mesh)
    return mesh
