"""Slow, independent reference implementations for tests (not used by the package)."""

from __future__ import annotations

import numpy as np
from scipy.optimize import nnls


def point_triangle_distance(p: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """Distance from points p (N, 3) to every triangle tri (F, 3, 3): (N, F), brute force.

    Minimum over the triangle interior (projection with a barycentric test), its three edges and
    its three vertices: a different algorithm from the package's Voronoi-region kernel.
    """
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    rel = p[:, None, :] - a[None]
    h = np.einsum("nfj,fj->nf", rel, n)
    q = p[:, None, :] - h[..., None] * n[None]
    # barycentric coordinates of q
    v0, v1 = b - a, c - a
    v2 = q - a[None]
    d00 = np.einsum("fj,fj->f", v0, v0)
    d01 = np.einsum("fj,fj->f", v0, v1)
    d11 = np.einsum("fj,fj->f", v1, v1)
    d20 = np.einsum("nfj,fj->nf", v2, v0)
    d21 = np.einsum("nfj,fj->nf", v2, v1)
    den = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    u = 1 - v - w
    inside = (u >= 0) & (v >= 0) & (w >= 0)
    best = np.where(inside, np.abs(h), np.inf)
    for s, e in ((a, b), (b, c), (c, a)):
        d = e - s
        t = np.clip(np.einsum("nfj,fj->nf", p[:, None, :] - s[None], d) / np.einsum("fj,fj->f", d, d), 0, 1)
        y = s[None] + t[..., None] * d[None]
        best = np.minimum(best, np.linalg.norm(p[:, None, :] - y, axis=2))
    return best


def polytope_sdf_reference(vertices: np.ndarray, faces: np.ndarray, normals, offsets, p) -> np.ndarray:
    """Signed distance by brute force over the surface triangles; sign from the half-spaces."""
    dist = point_triangle_distance(np.asarray(p, float), vertices[faces]).min(axis=1)
    inside = np.all(np.asarray(p) @ normals.T - offsets <= 0, axis=1)
    return np.where(inside, -dist, dist)


def projection_nnls(vertices: np.ndarray, x: np.ndarray, weight: float = 1e6) -> np.ndarray:
    """Projection of x onto conv(vertices) by non-negative least squares (scipy), sum-to-one row
    weighted; accurate to about 1/weight."""
    A = np.vstack([vertices.T, weight * np.ones(len(vertices))])
    b = np.concatenate([x, [weight]])
    lam, _ = nnls(A, b, maxiter=20 * len(vertices))
    return vertices.T @ lam
