"""Compiled (numba) pieces of one collision query (`ccdrake.collision.CollisionModel.query`).

The placement of the robot's pieces with their bounding boxes, and the support-plane rows of
each measured pair, as single compiled loops instead of numpy expressions over padded (pairs,
vertices) arrays. Pure numerics: no pydrake, no scene objects.
"""

from __future__ import annotations

import numpy as np
from ccdrake._jit import njit

__all__ = ["gather_sets", "split_weights", "near_boxes", "place_pieces", "sagitta", "support_rows"]


@njit(cache=True)
def place_pieces(poses, piece_body, pv, nv, verts, lo, hi):  # pragma: no cover - compiled
    """World vertices verts (T, P, K, 3) of the pieces pv (P, K, 3) (body frames, padded by
    repeating vertex 0) on bodies piece_body (P,) at poses (T, B, 4, 4), and their axis-aligned
    bounds lo, hi (T, P, 3) over the nv[p] real vertices."""
    T = poses.shape[0]
    P, K = pv.shape[0], pv.shape[1]
    for t in range(T):
        for p in range(P):
            b = piece_body[p]
            X = poses[t, b]
            l0 = np.inf
            l1 = np.inf
            l2 = np.inf
            h0 = -np.inf
            h1 = -np.inf
            h2 = -np.inf
            for k in range(K):
                x, y, z = pv[p, k, 0], pv[p, k, 1], pv[p, k, 2]
                w0 = X[0, 0] * x + X[0, 1] * y + X[0, 2] * z + X[0, 3]
                w1 = X[1, 0] * x + X[1, 1] * y + X[1, 2] * z + X[1, 3]
                w2 = X[2, 0] * x + X[2, 1] * y + X[2, 2] * z + X[2, 3]
                verts[t, p, k, 0] = w0
                verts[t, p, k, 1] = w1
                verts[t, p, k, 2] = w2
                if k < nv[p]:
                    l0 = min(l0, w0)
                    l1 = min(l1, w1)
                    l2 = min(l2, w2)
                    h0 = max(h0, w0)
                    h1 = max(h1, w1)
                    h2 = max(h2, w2)
            lo[t, p, 0], lo[t, p, 1], lo[t, p, 2] = l0, l1, l2
            hi[t, p, 0], hi[t, p, 1], hi[t, p, 2] = h0, h1, h2


@njit(cache=True)
def support_rows(verts, t_idx, p_idx, nv, swept, normal, point, k, band, padded, out_r, out_v,
                 out_s):  # pragma: no cover - compiled
    """Support-plane rows (`ccdrake.collision._support_vertices`): for each pair r, up to k
    vertices of piece p_idx[r] at waypoint t_idx[r] (and, with ``swept``, at t_idx[r] + 1: the
    swept hull, vertex index K + i for vertex i there) whose height ``s = normal . (v - point)``
    is at most ``band``, smallest first; a vertex that coincides with the witness point is
    skipped. With ``padded`` the vertex sets are taken as `_support_vertices` sees the padded
    layout: each pose's vertex 0 counts once per padding slot too (K - nv + 1 times), so it may
    take several of the k rows. Writes (pair, vertex, s) triples; returns their count.
    """
    R = t_idx.shape[0]
    K = verts.shape[2]
    best_s = np.empty(k)
    best_v = np.empty(k, np.int64)
    c = 0
    for r in range(R):
        t = t_idx[r]
        p = p_idx[r]
        nx, ny, nz = normal[r, 0], normal[r, 1], normal[r, 2]
        qx, qy, qz = point[r, 0], point[r, 1], point[r, 2]
        m = 0  # kept so far, sorted by s
        for half in range(2 if swept else 1):
            for i in range(nv[p]):
                dx = verts[t + half, p, i, 0] - qx
                dy = verts[t + half, p, i, 1] - qy
                dz = verts[t + half, p, i, 2] - qz
                if dx * dx + dy * dy + dz * dz < 1e-18:
                    continue
                s = nx * dx + ny * dy + nz * dz
                mult = K - nv[p] + 1 if (padded and i == 0) else 1
                for _ in range(mult):
                    if s > band or (m == k and s >= best_s[m - 1]):
                        break
                    # Insert into the sorted list of the k smallest (after equal ones).
                    j = m if m < k else k - 1
                    while j > 0 and best_s[j - 1] > s:
                        best_s[j] = best_s[j - 1]
                        best_v[j] = best_v[j - 1]
                        j -= 1
                    best_s[j] = s
                    best_v[j] = i + half * K
                    if m < k:
                        m += 1
        for j in range(m):
            out_r[c] = r
            out_v[c] = best_v[j]
            out_s[c] = best_s[j]
            c += 1
    return c


@njit(cache=True)
def near_boxes(lo, hi, swept, ob, objs, reach, count_only, t_out, p_out, o_out):  # pragma: no cover
    """Broadphase: (waypoint, piece, object) triples whose boxes come within ``reach``.

    lo, hi (T, P, 3) piece bounds at each waypoint; with ``swept`` the box of steps t -> t + 1
    (the union of both, t < T - 1); ob (O, 2, 3) object bounds; objs the object indices to
    test. Writes the triples in (t, p, object) order and returns their count; with
    ``count_only`` only counts.
    """
    T = lo.shape[0] - (1 if swept else 0)
    P = lo.shape[1]
    c = 0
    for t in range(T):
        for p in range(P):
            l0, l1, l2 = lo[t, p, 0], lo[t, p, 1], lo[t, p, 2]
            h0, h1, h2 = hi[t, p, 0], hi[t, p, 1], hi[t, p, 2]
            if swept:
                l0 = min(l0, lo[t + 1, p, 0])
                l1 = min(l1, lo[t + 1, p, 1])
                l2 = min(l2, lo[t + 1, p, 2])
                h0 = max(h0, hi[t + 1, p, 0])
                h1 = max(h1, hi[t + 1, p, 1])
                h2 = max(h2, hi[t + 1, p, 2])
            for j in range(objs.shape[0]):
                o = objs[j]
                if (l0 <= ob[o, 1, 0] + reach and h0 >= ob[o, 0, 0] - reach
                        and l1 <= ob[o, 1, 1] + reach and h1 >= ob[o, 0, 1] - reach
                        and l2 <= ob[o, 1, 2] + reach and h2 >= ob[o, 0, 2] - reach):
                    if not count_only:
                        t_out[c] = t
                        p_out[c] = p
                        o_out[c] = o
                    c += 1
    return c


@njit(cache=True)
def sagitta(verts, verts_m, nv, out):  # pragma: no cover - compiled
    """out (T-1, P): the largest distance of a real vertex of each piece at the halfway
    configuration from the midpoint of its two end positions (`CollisionModel.query`)."""
    T1, P = verts_m.shape[0], verts_m.shape[1]
    for t in range(T1):
        for p in range(P):
            best = 0.0
            for k in range(nv[p]):
                d0 = verts_m[t, p, k, 0] - 0.5 * (verts[t, p, k, 0] + verts[t + 1, p, k, 0])
                d1 = verts_m[t, p, k, 1] - 0.5 * (verts[t, p, k, 1] + verts[t + 1, p, k, 1])
                d2 = verts_m[t, p, k, 2] - 0.5 * (verts[t, p, k, 2] + verts[t + 1, p, k, 2])
                best = max(best, d0 * d0 + d1 * d1 + d2 * d2)
            out[t, p] = np.sqrt(best)


@njit(cache=True)
def gather_sets(verts, t_idx, p_idx, nv, swept, out, counts, centroid):  # pragma: no cover
    """Vertex sets of pieces p_idx at waypoints t_idx, real vertices first: out (R, L, 3) row r
    holds piece p's nv[p] vertices at t (and with ``swept`` then at t + 1), counts[r] of them;
    the rest of the row repeats the first. centroid (R, 3): the mean of the padded set
    (verts[t, p] with its K slots, and verts[t + 1, p] when swept), the Frank-Wolfe cold start
    of the padded layout, kept so that results do not depend on the layout."""
    L = out.shape[1]
    K = verts.shape[2]
    for r in range(t_idx.shape[0]):
        t, p = t_idx[r], p_idx[r]
        n = nv[p]
        c = 0
        cx = 0.0
        cy = 0.0
        cz = 0.0
        for h in range(2 if swept else 1):
            for k in range(K):
                cx += verts[t + h, p, k, 0]
                cy += verts[t + h, p, k, 1]
                cz += verts[t + h, p, k, 2]
            for k in range(n):
                for j in range(3):
                    out[r, c, j] = verts[t + h, p, k, j]
                c += 1
        den = K * (2 if swept else 1)
        centroid[r, 0], centroid[r, 1], centroid[r, 2] = cx / den, cy / den, cz / den
        counts[r] = c
        for k in range(c, L):
            for j in range(3):
                out[r, k, j] = out[r, 0, j]


@njit(cache=True)
def split_weights(vsets, lam, nv_rows, sa, sb, pa, pb):  # pragma: no cover - compiled
    """For swept vertex sets laid out by `gather_sets` (nv_rows[r] vertices at q_t, then as
    many at q_{t+1}) and convex weights lam on them: each pose's total weight sa, sb and the
    weighted mean point of its vertices pa, pb (that pose's first vertex when its weight is 0)."""
    for r in range(vsets.shape[0]):
        n = nv_rows[r]
        for h in range(2):
            s = 0.0
            x = 0.0
            y = 0.0
            z = 0.0
            for k in range(h * n, (h + 1) * n):
                w = lam[r, k]
                s += w
                x += w * vsets[r, k, 0]
                y += w * vsets[r, k, 1]
                z += w * vsets[r, k, 2]
            d = max(s, 1e-300)
            if h == 0:
                sa[r] = s
                pa[r, 0], pa[r, 1], pa[r, 2] = x / d, y / d, z / d
            else:
                sb[r] = s
                pb[r, 0], pb[r, 1], pb[r, 2] = x / d, y / d, z / d
