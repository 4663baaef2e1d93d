"""Batched distance kernels between convex polytopes (pure numpy, vectorized over pairs).

Three kernels, each over M pairs at once (vertex sets padded to a common count by repeating a
vertex, which changes no support point):

* `gjk_distance`: exact Euclidean distance, witness points and normal for SEPARATED pairs by the
  Gilbert-Johnson-Keerthi iteration on the Minkowski difference A - B. The closest point of each
  simplex (at most 4 points) is found by enumerating its 15 faces: the closest point of a simplex
  to the origin is the projection onto the affine hull of the one face whose barycentric
  coordinates are all positive and whose projection is shortest. GJK terminates finitely on
  polytopes; we stop when the lower bound ``v.w / |v|`` is within ``rel_tol`` of ``|v|``.
* `sat_penetration`: exact signed distance of OVERLAPPING pairs (minus the minimum translation
  distance) by the separating-axis theorem: the best axis is a face normal of A or B or the cross
  product of an edge direction of A with one of B.
* `sat_penetration_batch` / `epa_penetration_batch`: the same depth for every overlapping pair
  of a query in one compiled call (`ccdrake.geometry._penetration`): SAT over packed hulls
  (`PolytopeTable`), or EPA on bare vertex sets (a swept hull, the union of two placements of
  a piece, whose hull is never built).
* `frank_wolfe_min`: min over x in conv(A) of a convex function g (the interpolated SDF of
  eq. (2) in the planner, Section III), by pairwise Frank-Wolfe with a secant line search. The
  duality gap ``grad g(x) . (x - s)`` is an upper bound on ``g(x) - min g`` and is returned.

Sign convention: distances are positive when separated, negative when penetrating. Normals point
from B to A: moving A along the normal increases the distance.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ccdrake.geometry._compiled import fw_interpolated, gjk_batch, gjk_indexed
from ccdrake.geometry._penetration import epa_batch, planar_batch, sat_batch
from ccdrake.geometry.convex import ConvexObject


@dataclass
class PairDistance:
    """Result of a batched pair query, all arrays with leading dimension M.

    distance : (M,) signed distance, m (negative = penetration depth).
    point_a, point_b : (M, 3) witness points on A and on B (world frame).
    normal : (M, 3) unit vector from B to A; d distance / d (translation of A) = normal.
    iterations : (M,) iterations used.
    simplex_a, weights : (M, 4) vertex indices into A's vertex array and their convex weights,
        so ``point_a = sum weights * va[simplex_a]`` (GJK only; None otherwise). Lets a caller
        split a witness point of a swept hull between the two poses that span it.
    kind : (M,) which axis won a penetration query: 0 a face of A, 1 a face of B, 2 an edge
        pair (the batched penetration kernels only; None otherwise).
    """

    distance: np.ndarray
    point_a: np.ndarray
    point_b: np.ndarray
    normal: np.ndarray
    iterations: np.ndarray
    simplex_a: np.ndarray | None = None
    weights: np.ndarray | None = None
    kind: np.ndarray | None = None


# Sub-faces of a simplex that contain slot 0 (the newest support point): by the GJK argument the
# closest point of the grown simplex lies on one of them. Solved all at once, in this order:
# the vertex, the edges (0, i), the triangles (0, i, j) and the tetrahedron.
_TRI_I = np.array([0, 0, 1])  # triangle (0, 1 + I, 1 + J) in terms of d_i = w_i - w_0
_TRI_J = np.array([1, 2, 2])


def _dot(a, b):
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _closest_on_simplex(w: np.ndarray, valid: np.ndarray):
    """Closest point to the origin of conv(w) for simplices w (M, 4, 3) whose slot 0 is the new
    support point (valid (M, 4) marks used slots).

    For each face containing slot 0 the projection of the origin onto its affine hull is solved
    in closed form (Cramer's rule), for all faces of one dimension at once; a face whose
    barycentric weights are all positive and whose projection is shortest holds the closest
    point. Returns weights (M, 4) and the point (M, 3).
    """
    m = w.shape[0]
    w0 = w[:, 0]
    d = w[:, 1:] - w0[:, None, :]  # (M, 3, 3): rows d1, d2, d3
    dd = np.matmul(d, d.transpose(0, 2, 1))  # Gram matrix (M, 3, 3)
    dw = np.matmul(d, w0[:, :, None])[..., 0]  # (M, 3)
    diag = np.maximum(dd.reshape(m, 9)[:, ::4], 1e-300)  # (M, 3)
    lam = np.zeros((m, 8, 4))  # candidate weights: vertex, 3 edges, 3 triangles, tetrahedron
    ok = np.zeros((m, 8), dtype=bool)
    lam[:, 0, 0] = 1.0
    ok[:, 0] = True
    # Edges (0, i).
    mu = -dw / diag
    lam[:, 1:4, 0] = 1.0 - mu
    e = np.arange(3)
    lam[:, 1 + e, 1 + e] = mu
    ok[:, 1:4] = valid[:, 1:] & (mu > -1e-12) & (mu < 1.0 + 1e-12)
    # Triangles (0, 1 + I, 1 + J).
    a, b, c = diag[:, _TRI_I], dd[:, _TRI_I, _TRI_J], diag[:, _TRI_J]
    det = a * c - b * b
    tri_ok = valid[:, 1 + _TRI_I] & valid[:, 1 + _TRI_J] & (det > 1e-12 * a * c)
    det = np.where(tri_ok, det, 1.0)
    di, dj = dw[:, _TRI_I], dw[:, _TRI_J]
    mu1 = (dj * b - di * c) / det
    mu2 = (di * b - dj * a) / det
    lam[:, 4:7, 0] = 1.0 - mu1 - mu2
    lam[:, 4 + e, 1 + _TRI_I] = mu1
    lam[:, 4 + e, 1 + _TRI_J] = mu2
    ok[:, 4:7] = tri_ok & (mu1 > -1e-12) & (mu2 > -1e-12) & (1.0 - mu1 - mu2 > -1e-12)
    # Tetrahedron: barycentric coordinates of the origin (its affine hull is R^3).
    p_, q_ = d[:, [1, 2, 0]], d[:, [2, 0, 1]]
    cr = p_[..., [1, 2, 0]] * q_[..., [2, 0, 1]] - p_[..., [2, 0, 1]] * q_[..., [1, 2, 0]]  # d2 x d3, d3 x d1, d1 x d2
    det = _dot(d[:, 0], cr[:, 0])
    vol = np.sqrt(diag[:, 0] * diag[:, 1] * diag[:, 2])
    tet_ok = valid[:, 3] & (np.abs(det) > 1e-12 * vol)
    det = np.where(tet_ok, det, 1.0)
    mus = -np.matmul(cr, w0[:, :, None])[..., 0] / det[:, None]  # (M, 3)
    lam[:, 7, 0] = 1.0 - mus.sum(axis=1)
    lam[:, 7, 1:] = mus
    ok[:, 7] = tet_ok & np.all(mus > -1e-12, axis=1) & (lam[:, 7, 0] > -1e-12)
    p = np.matmul(lam, w)  # (M, 8, 3)
    nrm = np.where(ok, _dot(p, p), np.inf)
    best = np.argmin(nrm, axis=1)
    rows = np.arange(m)
    lam_best = np.clip(lam[rows, best], 0.0, None)
    lam_best /= lam_best.sum(axis=1, keepdims=True)
    return lam_best, np.matmul(lam_best[:, None, :], w)[:, 0]


def gjk_distance(va: np.ndarray, vb: np.ndarray, *, rel_tol: float = 1e-10, max_iter: int = 64):
    """Distance between conv(va[m]) and conv(vb[m]) for every pair m (compiled kernel).

    va : (M, Ka, 3), vb : (M, Kb, 3) world-frame vertices. Returns (PairDistance, intersecting)
    where ``intersecting`` (M,) marks pairs whose hulls overlap or touch within 1e-12 m; their
    distance is 0 here (use `sat_penetration` for the depth). Runs
    `ccdrake.geometry._compiled.gjk_batch`, the same iteration as `gjk_distance_numpy` one pair
    at a time in compiled code (benchmarks/README.md has the speed-up).
    """
    va = np.ascontiguousarray(va, dtype=float)
    vb = np.ascontiguousarray(vb, dtype=float)
    m = va.shape[0]
    dist, pa, pb, normal = np.zeros(m), np.zeros((m, 3)), np.zeros((m, 3)), np.zeros((m, 3))
    iters, ia, lam = np.zeros(m, np.int64), np.zeros((m, 4), np.int64), np.zeros((m, 4))
    inter = np.zeros(m, dtype=bool)
    if m:
        gjk_batch(va, vb, float(rel_tol), int(max_iter), dist, pa, pb, normal, iters, ia, lam,
                  inter)
    return PairDistance(dist, pa, pb, normal, iters, ia, lam), inter


def gjk_distance_indexed(va, ta, pa, na, vb, tb, pb, nb, *, swept: bool = False,
                         rel_tol: float = 1e-10, max_iter: int = 64):
    """`gjk_distance` of pairs whose vertex sets are read in place, not gathered.

    A of pair m is ``va[ta[m], pa[m], :na[pa[m]]]`` (va (T, P, K, 3), e.g. the placed robot
    pieces, na (P,) their real vertex counts), or with ``swept`` the union of that and
    ``va[ta[m] + 1, pa[m], ...]`` (the swept hull between two waypoints; vertex i there is
    numbered K + i in ``simplex_a``); B is ``vb[tb[m], pb[m], :nb[pb[m]]]``. Same iteration and
    results as `gjk_distance` on the gathered sets (`ccdrake.geometry._compiled.gjk_indexed`).
    """
    ta, pa, tb, pb = (np.ascontiguousarray(x, dtype=np.int64) for x in (ta, pa, tb, pb))
    m = ta.shape[0]
    dist, p_a, p_b, normal = np.zeros(m), np.zeros((m, 3)), np.zeros((m, 3)), np.zeros((m, 3))
    iters, ia, lam = np.zeros(m, np.int64), np.zeros((m, 4), np.int64), np.zeros((m, 4))
    inter = np.zeros(m, dtype=bool)
    if m:
        gjk_indexed(va, ta, pa, np.ascontiguousarray(na, dtype=np.int64), bool(swept), vb, tb, pb,
                    np.ascontiguousarray(nb, dtype=np.int64), float(rel_tol), int(max_iter), dist,
                    p_a, p_b, normal, iters, ia, lam, inter)
    return PairDistance(dist, p_a, p_b, normal, iters, ia, lam), inter


def gjk_distance_numpy(va: np.ndarray, vb: np.ndarray, *, rel_tol: float = 1e-10,
                       max_iter: int = 64):
    """Distance between conv(va[m]) and conv(vb[m]) for every pair m, vectorized numpy.

    va : (M, Ka, 3), vb : (M, Kb, 3) world-frame vertices. Returns (PairDistance, intersecting)
    where ``intersecting`` (M,) marks pairs whose hulls overlap or touch within 1e-12 m; their
    distance is 0 here (use `sat_penetration` for the depth).

    The iteration runs on compacted arrays of the still-running pairs; the (pairs, vertices)
    arrays are compacted only when fewer than half of their rows are still running (computing
    a few finished rows' supports is cheaper than gathering the vertex arrays every time).
    """
    va = np.asarray(va, dtype=float)
    vb = np.asarray(vb, dtype=float)
    m = va.shape[0]
    # Final state per pair: simplex vertex indices and weights.
    ia_out = np.zeros((m, 4), dtype=np.int64)
    ib_out = np.zeros((m, 4), dtype=np.int64)
    lam_out = np.zeros((m, 4))
    lam_out[:, 1] = 1.0
    inter = np.zeros(m, dtype=bool)
    iters = np.zeros(m, dtype=np.int64)
    # Working state of the running pairs (row r is pair ids[r]); slot 0 takes each new point.
    ids = np.arange(m)
    ia = np.zeros((m, 4), dtype=np.int64)
    ib = np.zeros((m, 4), dtype=np.int64)
    lam = lam_out.copy()
    w = np.zeros((m, 4, 3))
    w[:, 1] = va[:, 0] - vb[:, 0]
    v = w[:, 1].copy()
    # Vertex arrays: rows pos[r] of (va_w, vb_w) hold pair ids[r].
    va_w, vb_w = va, vb
    pos = np.arange(m)
    for _ in range(max_iter):
        if ids.size == 0:
            break
        iters[ids] += 1
        n_w = va_w.shape[0]
        if ids.size < n_w:  # a few finished rows still in the vertex arrays
            dir_w = np.zeros((n_w, 3, 1))
            dir_w[pos, :, 0] = v
        else:
            dir_w = v[:, :, None]
        sa = np.argmin(np.matmul(va_w, dir_w)[..., 0], axis=1)  # support of A along -v
        sb = np.argmax(np.matmul(vb_w, dir_w)[..., 0], axis=1)  # support of B along v
        if ids.size < n_w:
            sa, sb = np.take(sa, pos), np.take(sb, pos)
        wn = va_w[pos, sa] - vb_w[pos, sb]
        vv = _dot(v, v)
        gap = vv - _dot(v, wn)
        # Stop: touching, converged (lower bound meets upper bound), or the new point adds nothing.
        touching = vv <= 1e-24
        dup = np.any((lam > 0.0) & (ia == sa[:, None]) & (ib == sb[:, None]), axis=1)
        done = touching | (gap <= rel_tol * vv) | dup
        inter[ids[touching]] = True
        go = np.flatnonzero(~done)
        if go.size < ids.size:
            fin = np.flatnonzero(done)
            ia_out[ids[fin]], ib_out[ids[fin]], lam_out[ids[fin]] = ia[fin], ib[fin], lam[fin]
            ids, ia, ib, lam, w, pos = ids[go], ia[go], ib[go], lam[go], w[go], pos[go]
            sa, sb, wn = sa[go], sb[go], wn[go]
            if ids.size == 0:
                break
        w[:, 0], ia[:, 0], ib[:, 0] = wn, sa, sb
        valid = lam > 0.0
        valid[:, 0] = True
        lam_g, v = _closest_on_simplex(w, valid)
        used = lam_g > 0.0
        # Compact the support set into slots 1..3 (stable order), freeing slot 0.
        order = np.argsort(~used, axis=1, kind="stable")[:, :3]
        rr = np.arange(ids.size)[:, None]
        w[:, 1:] = w[rr, order]
        ia[:, 1:] = ia[rr, order]
        ib[:, 1:] = ib[rr, order]
        lam[:, 1:] = lam_g[rr, order]
        lam[:, 0] = 0.0
        full = used.sum(axis=1) == 4  # origin inside a tetrahedron: overlap
        if np.any(full):
            # (Overlapping pairs lose one simplex point here; their witnesses come from SAT.)
            fin = np.flatnonzero(full)
            inter[ids[fin]] = True
            ia_out[ids[fin]], ib_out[ids[fin]], lam_out[ids[fin]] = ia[fin], ib[fin], lam[fin]
            keep = np.flatnonzero(~full)
            ids, ia, ib, lam, w, pos, v = ids[keep], ia[keep], ib[keep], lam[keep], w[keep], pos[keep], v[keep]
        if 2 * ids.size < va_w.shape[0]:
            va_w, vb_w = va_w[pos], vb_w[pos]
            pos = np.arange(ids.size)
    if ids.size:  # iteration limit: keep the current simplex
        ia_out[ids], ib_out[ids], lam_out[ids] = ia, ib, lam
    rows = np.arange(m)[:, None]
    pa = np.matmul(lam_out[:, None, :], va[rows, ia_out])[:, 0]
    pb = np.matmul(lam_out[:, None, :], vb[rows, ib_out])[:, 0]
    diff = pa - pb
    dist = np.sqrt(_dot(diff, diff))
    dist[inter] = 0.0
    with np.errstate(invalid="ignore", divide="ignore"):
        normal = diff / dist[:, None]
    normal[inter | (dist == 0)] = 0.0
    return PairDistance(dist, pa, pb, normal, iters, ia_out, lam_out), inter


def _unit_rows(d: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(d, axis=1, keepdims=True)
    return d / np.maximum(n, 1e-300)


def sat_penetration(a: ConvexObject, b: ConvexObject, X_ba: np.ndarray) -> PairDistance:
    """Exact signed distance of an overlapping pair by the separating-axis theorem.

    a, b : the two polytopes, each in its own frame; X_ba (4, 4) places a in b's frame. Results
    are in b's frame. The signed distance of penetrating convex sets is the maximum over unit
    axes u of ``min_a u.a - max_b u.b`` and is attained at a face normal of either or at the cross
    product of an edge of each. Cross products are formed only for edges that can carry the
    contact: an edge of one body must come within the face-axis depth bound D of the other
    (after the minimal translation, its translate touches the other body), tested with the
    1-Lipschitz SDF at its endpoints minus half its length, so the pruning is exact.

    Witness points are chosen on the two contact features with ``p_a - p_b = distance * u``;
    with that choice ``u . (J(p_a) - J(p_b))`` is the exact gradient of the distance for rigid
    motions (the envelope theorem over the continuous maximum).
    """
    R, t = X_ba[:3, :3], X_ba[:3, 3]
    va = a.vertices @ R.T + t
    vb = b.vertices
    na = a.normals @ R.T
    face_axes = np.concatenate([na, b.normals])
    pa = va @ face_axes.T
    pb = vb @ face_axes.T
    sep_f = pa.min(axis=0) - pb.max(axis=0)
    # Both orientations of every axis are candidates; face normals as outward of b, or of a:
    # for a's normal n, separation along -n means a beyond b on the -n side.
    sep_neg = (-pa).min(axis=0) - (-pb).max(axis=0)
    axes = np.concatenate([face_axes, -face_axes])
    seps = np.concatenate([sep_f, sep_neg])
    k = int(np.argmax(seps))
    best_sep, best_u, best_kind = float(seps[k]), axes[k], ("a" if k % len(face_axes) < len(na) else "b")
    depth = max(-best_sep, 0.0)
    # Edge-edge axes from edges that can carry the contact.
    ea0, ea1 = va[a.edges[:, 0]], va[a.edges[:, 1]]
    eb0, eb1 = vb[b.edges[:, 0]], vb[b.edges[:, 1]]
    la = np.linalg.norm(ea1 - ea0, axis=1)
    lb = np.linalg.norm(eb1 - eb0, axis=1)
    sa = b.signed_distance(np.concatenate([ea0, ea1])).reshape(2, -1).min(axis=0)
    Xab = np.linalg.inv(X_ba)
    eb_in_a = np.concatenate([eb0, eb1]) @ Xab[:3, :3].T + Xab[:3, 3]
    sb = a.signed_distance(eb_in_a).reshape(2, -1).min(axis=0)
    ca = np.flatnonzero(sa - 0.5 * la <= depth + 1e-12)
    cb = np.flatnonzero(sb - 0.5 * lb <= depth + 1e-12)
    edge_pair = None
    if ca.size and cb.size:
        da = _unit_rows(ea1[ca] - ea0[ca])
        db = _unit_rows(eb1[cb] - eb0[cb])
        cross = np.cross(da[:, None, :], db[None, :, :]).reshape(-1, 3)
        cn = np.linalg.norm(cross, axis=1)
        ok = np.flatnonzero(cn > 1e-9)
        if ok.size:
            u = cross[ok] / cn[ok, None]
            su = np.concatenate([u, -u])
            s_all = (va @ su.T).min(axis=0) - (vb @ su.T).max(axis=0)
            j = int(np.argmax(s_all))
            if s_all[j] > best_sep + 1e-12:
                best_sep, best_u, best_kind = float(s_all[j]), su[j], "edge"
                jj = ok[j % ok.size]
                edge_pair = (ca[jj // cb.size], cb[jj % cb.size])
    u = best_u
    if best_kind == "edge":
        i, j = edge_pair
        p_a, p_b = _line_closest(ea0[i], ea1[i], eb0[j], eb1[j])
        # Put the pair exactly along u at the separation (the common perpendicular).
        p_b = p_a - best_sep * u
    elif best_kind == "a":
        # a's face against b's support feature: a point of b's feature, lifted onto a's plane.
        proj = vb @ u
        feat = vb[proj >= proj.max() - 1e-12 * max(1.0, np.abs(proj).max())]
        p_b = feat.mean(axis=0)
        p_a = p_b + best_sep * u
    else:
        proj = va @ u
        feat = va[proj <= proj.min() + 1e-12 * max(1.0, np.abs(proj).max())]
        p_a = feat.mean(axis=0)
        p_b = p_a - best_sep * u
    return PairDistance(np.array([best_sep]), p_a[None], p_b[None], u[None], np.array([0]))


def _edge_planes(obj: ConvexObject) -> np.ndarray:
    """(E, 2) the two planes of each true edge: the hull's own adjacency when it has one, else
    the two planes that both endpoints lie on most closely."""
    if obj.edge_planes is not None and obj.edge_planes.shape == (obj.edges.shape[0], 2):
        return np.asarray(obj.edge_planes, dtype=np.int64)
    res = np.abs(obj.vertices @ obj.normals.T - obj.offsets)  # (V, P)
    worst = np.maximum(res[obj.edges[:, 0]], res[obj.edges[:, 1]])  # (E, P)
    return np.argsort(worst, axis=1)[:, :2].astype(np.int64)


@dataclass(frozen=True, eq=False)
class PolytopeTable:
    """Convex polytopes packed for the compiled penetration kernels, each in its own frame.

    vertices (N, K, 3) and n_vertices (N,); normals (N, F, 3) unit outward plane normals with
    hi / lo (N, F) the largest / smallest vertex projection on each (hi is the offset);
    n_planes (N,); edges (N, E, 2) true edges (vertex pairs) with edge_planes (N, E, 2) their
    two planes and n_edges (N,). Padding repeats the first entry; kernels read the counts.
    """

    vertices: np.ndarray
    n_vertices: np.ndarray
    normals: np.ndarray
    hi: np.ndarray
    lo: np.ndarray
    n_planes: np.ndarray
    edges: np.ndarray
    edge_planes: np.ndarray
    n_edges: np.ndarray

    @classmethod
    def of(cls, objects) -> PolytopeTable:
        objs = list(objects)
        n = max(len(objs), 1)
        K = max([len(o.vertices) for o in objs] + [1])
        F = max([len(o.normals) for o in objs] + [1])
        E = max([len(o.edges) for o in objs] + [1])
        V = np.zeros((n, K, 3))
        N = np.zeros((n, F, 3))
        hi = np.zeros((n, F))
        lo = np.zeros((n, F))
        ed = np.zeros((n, E, 2), np.int64)
        ep = np.zeros((n, E, 2), np.int64)
        nv, nf, ne = (np.zeros(n, np.int64) for _ in range(3))
        for i, o in enumerate(objs):
            k, f, e = len(o.vertices), len(o.normals), len(o.edges)
            V[i, :k], V[i, k:] = o.vertices, o.vertices[0]
            proj = o.vertices @ o.normals.T
            N[i, :f], hi[i, :f], lo[i, :f] = o.normals, proj.max(axis=0), proj.min(axis=0)
            ed[i, :e], ep[i, :e] = o.edges, _edge_planes(o)
            nv[i], nf[i], ne[i] = k, f, e
        return cls(V, nv, N, hi, lo, nf, ed, ep, ne)

    def _arrays(self):
        return (self.vertices, self.n_vertices, self.normals, self.hi, self.lo, self.edges,
                self.edge_planes, self.n_edges, self.n_planes)


def sat_penetration_batch(table_a: PolytopeTable, ia, Xa, table_b: PolytopeTable, ib,
                          Xb) -> PairDistance:
    """`sat_penetration` of M overlapping pairs in one compiled call, world frame.

    Pair m is polytope ``ia[m]`` of ``table_a`` placed by ``Xa[m]`` (4, 4) against ``ib[m]`` of
    ``table_b`` placed by ``Xb[m]``. Same candidate axes and witnesses as `sat_penetration`;
    edge pairs are pre-selected by the Gauss-map test (only pairs whose cross product can be a
    face normal of A - B are measured), which leaves the maximum unchanged. Where several axes
    attain the maximum to rounding (faces lying on faces), the first in `sat_penetration`'s
    order wins, as there. ``kind`` says which axis won (0 a face of A, 1 of B, 2 edges).
    """
    ia = np.ascontiguousarray(ia, dtype=np.int64)
    ib = np.ascontiguousarray(ib, dtype=np.int64)
    Xa = np.ascontiguousarray(Xa, dtype=float).reshape(-1, 4, 4)
    Xb = np.ascontiguousarray(Xb, dtype=float).reshape(-1, 4, 4)
    m = ia.shape[0]
    dist, pa, pb, nrm = np.zeros(m), np.zeros((m, 3)), np.zeros((m, 3)), np.zeros((m, 3))
    kind = np.zeros(m, np.int64)
    if m:
        sat_batch(*table_a._arrays(), *table_b._arrays(), ia, ib, Xa, Xb, dist, pa, pb, nrm, kind)
    return PairDistance(dist, pa, pb, nrm, np.zeros(m, np.int64), kind=kind)


def epa_penetration_batch(va, vb, n_a=None, n_b=None, *, rel_tol: float = 1e-10):
    """Penetration depth of M overlapping pairs of bare vertex sets by EPA, one compiled call.

    va (M, Ka, 3), vb (M, Kb, 3) world-frame vertices; n_a, n_b (M,) how many of each row are
    real (default all; the rest may be anything, e.g. padding). For polytopes EPA ends on a face
    of the Minkowski difference A - B, so depth and normal are exact to rounding; witnesses
    follow `sat_penetration`'s rules (see `ccdrake.geometry._penetration.epa_batch`). Returns
    (PairDistance, ok) with ``ok`` (M,) False where EPA failed (the pair is separated after
    all, or numerical trouble; its row is zero): measure those another way.
    """
    va = np.ascontiguousarray(va, dtype=float)
    vb = np.ascontiguousarray(vb, dtype=float)
    m = va.shape[0]
    na = np.full(m, va.shape[1], np.int64) if n_a is None else np.ascontiguousarray(n_a, np.int64)
    nb = np.full(m, vb.shape[1], np.int64) if n_b is None else np.ascontiguousarray(n_b, np.int64)
    dist, pa, pb, nrm = np.zeros(m), np.zeros((m, 3)), np.zeros((m, 3)), np.zeros((m, 3))
    kind = np.zeros(m, np.int64)
    status = np.zeros(m, np.int64)
    if m:
        epa_batch(va, na, vb, nb, float(rel_tol), dist, pa, pb, nrm, kind, status)
    return PairDistance(dist, pa, pb, nrm, status, kind=kind), status == 0


def planar_penetration(va: np.ndarray, vb: np.ndarray, plane_normal) -> PairDistance:
    """Signed distance of overlapping hulls for a robot that moves only in a plane.

    va, vb : (Ka, 3), (Kb, 3) vertices; plane_normal : (3,). A planar robot cannot leave an
    overlap along the normal, so the depth is the minimum translation IN the plane: the 2-D
    separating-axis test of the two hulls projected on the plane (axes: the edge normals of both
    projected convex polygons). Witnesses follow `sat_penetration`'s rule (the support vertex of
    the body that does not own the axis, lifted along the axis onto the other's support line).
    """
    from scipy.spatial import ConvexHull

    E = _plane_basis(plane_normal)  # (2, 3): plane coordinates

    def edge_normals(v):
        p = v @ E.T
        hull = ConvexHull(p)
        ring = p[hull.vertices]  # counter-clockwise
        d = np.roll(ring, -1, axis=0) - ring
        nrm = np.stack([d[:, 1], -d[:, 0]], axis=1)  # outward for a CCW ring
        return nrm / np.linalg.norm(nrm, axis=1, keepdims=True)

    na, nb = edge_normals(va), edge_normals(vb)
    axes2 = np.concatenate([na, nb, -na, -nb])
    owner_a = np.concatenate([np.ones(len(na), bool), np.zeros(len(nb), bool)] * 2)
    axes = axes2 @ E  # back to 3-D, in the plane
    pa = va @ axes.T
    pb = vb @ axes.T
    sep = pa.min(axis=0) - pb.max(axis=0)
    k = int(np.argmax(sep))
    u, best = axes[k], float(sep[k])
    if owner_a[k]:  # a's edge against b's support vertex
        p_b = vb[np.argmax(pb[:, k])]
        p_a = p_b + best * u
    else:
        p_a = va[np.argmin(pa[:, k])]
        p_b = p_a - best * u
    return PairDistance(np.array([best]), p_a[None], p_b[None], u[None], np.array([0]))


def _plane_basis(plane_normal) -> np.ndarray:
    """(2, 3) orthonormal in-plane axes of `planar_penetration`."""
    n = np.asarray(plane_normal, float)
    n = n / np.linalg.norm(n)
    e1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(n, e1)])


def planar_penetration_batch(va, vb, plane_normal, n_a=None, n_b=None) -> PairDistance:
    """`planar_penetration` of M pairs in one compiled call (`_penetration.planar_batch`).

    va (M, Ka, 3), vb (M, Kb, 3); n_a, n_b (M,) how many of each row are real (default all).
    Same axes, order and witnesses as `planar_penetration` (its 2-D hulls by a monotone chain
    instead of Qhull: where several axes tie, as parallel edges do, the first found may differ).
    """
    va = np.ascontiguousarray(va, dtype=float)
    vb = np.ascontiguousarray(vb, dtype=float)
    m = va.shape[0]
    na = np.full(m, va.shape[1], np.int64) if n_a is None else np.ascontiguousarray(n_a, np.int64)
    nb = np.full(m, vb.shape[1], np.int64) if n_b is None else np.ascontiguousarray(n_b, np.int64)
    E = _plane_basis(plane_normal)
    dist, pa, pb, nrm = np.zeros(m), np.zeros((m, 3)), np.zeros((m, 3)), np.zeros((m, 3))
    if m:
        planar_batch(va, na, vb, nb, E[0].copy(), E[1].copy(), dist, pa, pb, nrm)
    return PairDistance(dist, pa, pb, nrm, np.zeros(m, np.int64))


def _line_closest(p0, p1, q0, q1):
    """Closest points of the lines through (p0, p1) and (q0, q1) (non-parallel)."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, b, c = d1 @ d1, d1 @ d2, d2 @ d2
    d, e = d1 @ r, d2 @ r
    den = a * c - b * b
    s = (b * e - c * d) / den
    t = (a * e - b * d) / den
    return p0 + s * d1, q0 + t * d2


class FrankWolfeResult(NamedTuple):
    """The end of a batched Frank-Wolfe search, one row per pair."""

    x: np.ndarray  # (M, 3) minimiser found
    value: np.ndarray  # (M,) value of the (smoothed) function at x
    grad: np.ndarray  # (M, 3) its gradient at x
    weights: np.ndarray  # (M, K) convex weights of x over the vertices (the next warm start)
    gap: np.ndarray  # (M,) duality gap, a bound on value - min where the function is smooth
    iterations: np.ndarray  # (M,)
    exact: np.ndarray | None = None  # (M,) unsmoothed value at x (interpolated search only)


def frank_wolfe_min(
    fun: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]],
    va: np.ndarray,
    *,
    x0_weights: np.ndarray | None = None,
    gap_tol: float = 1e-6,
    max_iter: int = 40,
    grid: tuple[float, ...] = tuple(0.4 ** np.arange(10)),
    stop_above: float = np.inf,
):
    """Minimise a convex ``fun`` over conv(va[m]) for every m by pairwise Frank-Wolfe.

    fun : called as ``fun(x, rows)`` with points (M', 3) of the pairs ``rows`` (indices into
        the M pairs) still running; returns values (M',) and gradients (M', 3).
    va : (M, K, 3) vertices. x0_weights : (M, K) starting convex weights (warm start); rows
        of zeros (and the default, None) start at the vertex minimising the linearisation at the
        centroid.

    Each iteration moves weight from the worst active vertex (away vertex) to the best vertex
    (Frank-Wolfe vertex). The step is the best of a geometric grid of step lengths (1 down to
    2.6e-4 of the longest step), evaluated in one batched call: robust where the SDF has kinks
    (inside an object) and where the exponential shaping curves steeply; if no
    grid step decreases the value, the classic Frank-Wolfe direction towards the best vertex is
    tried the same way, and a pair that neither improves stops. The duality gap
    ``grad . (x - s)`` bounds ``value - min`` where ``fun`` is differentiable; a pair whose lower
    bound ``value - gap`` exceeds ``stop_above`` is certainly out of interest and stops early.
    Returns a `FrankWolfeResult` (``exact`` None).
    """
    m, k, _ = va.shape
    rows = np.arange(m)
    gs = np.asarray(grid, dtype=float)
    ng = gs.size
    lam = np.zeros((m, k)) if x0_weights is None else np.array(x0_weights, dtype=float)
    cold = np.flatnonzero(~(lam.sum(axis=1) > 0.5))  # rows without a (valid) warm start
    if cold.size:
        lam[cold] = 0.0
        _, g_c = fun(va[cold].mean(axis=1), rows[cold])
        lam[cold, np.argmin(np.einsum("mkj,mj->mk", va[cold], g_c), axis=1)] = 1.0
    x = np.einsum("mk,mkj->mj", lam, va)
    val, grad = fun(x, rows)
    gap = np.full(m, np.inf)
    iters = np.zeros(m, dtype=np.int64)
    active = np.ones(m, dtype=bool)

    def best_on_grid(act, x_act, d, gmax):
        """Best step of gamma = gmax * grid along d, batched: (gamma, value, grad)."""
        pts = x_act[:, None, :] + (gmax[:, None] * gs[None, :])[..., None] * d[:, None, :]
        v, g = fun(pts.reshape(-1, 3), np.repeat(act, ng))
        v = v.reshape(-1, ng)
        j = np.argmin(v, axis=1)
        r = np.arange(act.size)
        return gmax * gs[j], v[r, j], g.reshape(-1, ng, 3)[r, j]

    for _ in range(max_iter):
        act = np.flatnonzero(active)
        if act.size == 0:
            break
        s_dot = np.einsum("mkj,mj->mk", va[act], grad[act])
        s = np.argmin(s_dot, axis=1)
        r = np.arange(act.size)
        gap[act] = np.einsum("mj,mj->m", x[act], grad[act]) - s_dot[r, s]
        done = (gap[act] <= gap_tol) | (val[act] - gap[act] > stop_above)
        active[act[done]] = False
        keep = ~done
        act, s, s_dot, r = act[keep], s[keep], s_dot[keep], np.arange(int(keep.sum()))
        if act.size == 0:
            break
        iters[act] += 1
        a = np.argmax(np.where(lam[act] > 0, s_dot, -np.inf), axis=1)
        d = va[act, s] - va[act, a]
        gamma, v_new, g_new = best_on_grid(act, x[act], d, lam[act, a])
        improved = v_new < val[act]
        lam[act[improved], s[improved]] += gamma[improved]
        lam[act[improved], a[improved]] -= gamma[improved]
        # Where the pairwise step failed, try the classic step towards the FW vertex.
        fb = np.flatnonzero(~improved)
        if fb.size:
            af = act[fb]
            d2 = va[af, s[fb]] - x[af]
            gamma2, v2, g2 = best_on_grid(af, x[af], d2, np.ones(fb.size))
            ok2 = v2 < val[af]
            lam[af[ok2]] *= (1.0 - gamma2[ok2])[:, None]
            lam[af[ok2], s[fb][ok2]] += gamma2[ok2]
            v_new[fb[ok2]], g_new[fb[ok2]] = v2[ok2], g2[ok2]
            improved[fb[ok2]] = True
            active[af[~ok2]] = False
        upd = act[improved]
        lam[upd] = np.clip(lam[upd], 0.0, None)
        lam[upd] /= lam[upd].sum(axis=1, keepdims=True)
        x[upd] = np.einsum("mk,mkj->mj", lam[upd], va[upd])
        val[upd], grad[upd] = v_new[improved], g_new[improved]
    return FrankWolfeResult(x, val, grad, lam, gap, iters)


_TRIS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _triangles(obj: ConvexObject) -> np.ndarray:
    """(F, 3, 3) boundary triangles of a polytope, cached per object."""
    t = _TRIS.get(obj)
    if t is None:
        t = np.ascontiguousarray(obj.vertices[obj.faces])
        _TRIS[obj] = t
    return t


def frank_wolfe_interpolated(v1: ConvexObject, v2: ConvexObject, alpha: float, shaping,
                             va: np.ndarray, *, x0_weights: np.ndarray | None = None,
                             gap_tol: float = 1e-6, max_iter: int = 40,
                             stop_above: float = np.inf, smoothing: float = 0.0,
                             grid: tuple[float, ...] = tuple(0.4 ** np.arange(10)),
                             counts: np.ndarray | None = None,
                             cold_start: np.ndarray | None = None):
    """`frank_wolfe_min` of eq. (2) for the pair v1 -> v2 over conv(va[m]), compiled.

    Same iteration and results as `frank_wolfe_min` with ``fun`` the interpolated SDF smoothed
    inside by ``smoothing`` (m); ``shaping`` is an `ExponentialShaping` or `LinearShaping`.
    ``counts`` (M,): only the first counts[m] vertices of row m are used (the rest pad; default
    all); ``cold_start`` (M, 3): the point whose linearisation picks a cold row's first vertex
    (default the mean of all K rows of va, padding included, as `frank_wolfe_min`). Returns a
    `FrankWolfeResult` whose ``exact`` is the unsmoothed value at x.
    """
    from ccdrake.geometry.interpolate import ExponentialShaping, LinearShaping

    if isinstance(shaping, ExponentialShaping):
        kind, eta, cap = 1, float(shaping.eta), float(shaping.cap)
    elif isinstance(shaping, LinearShaping):
        kind, eta, cap = 0, 1.0, 1.0
    else:
        raise TypeError(f"frank_wolfe_interpolated supports exponential and linear shaping; "
                        f"got {type(shaping).__name__}")
    va = np.ascontiguousarray(va, dtype=float)
    m, k, _ = va.shape
    counts = (np.full(m, k, np.int64) if counts is None
              else np.ascontiguousarray(counts, dtype=np.int64))
    cold = (va.mean(axis=1) if cold_start is None
            else np.ascontiguousarray(cold_start, dtype=float))
    lam = np.zeros((m, k)) if x0_weights is None else np.array(x0_weights, dtype=float)
    x, val, grad = np.zeros((m, 3)), np.zeros(m), np.zeros((m, 3))
    val_exact, gap, iters = np.zeros(m), np.zeros(m), np.zeros(m, dtype=np.int64)
    if m:
        fw_interpolated(va, counts, cold, lam, v1.normals, v1.offsets, _triangles(v1), v2.normals, v2.offsets,
                        _triangles(v2), float(alpha), kind, eta, cap, float(smoothing),
                        float(gap_tol), int(max_iter), float(stop_above),
                        np.asarray(grid, dtype=float), x, val, grad, val_exact, gap, iters)
    return FrankWolfeResult(x, val, grad, lam, gap, iters, val_exact)
