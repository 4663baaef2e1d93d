"""Exact intersection tests and distances between closed convex polytopes (paper Condition 1).

Tolerance semantic, one rule for the whole module: two closed polytopes A and B *intersect within
tol* iff ``dist(A, B) <= tol``, where ``dist`` is the Euclidean distance between the two sets
(0 when they overlap or touch). Touching therefore counts at any ``tol >= 0``; ``tol`` (metres)
only admits pairs that are apart by at most ``tol``. Use ``tol > 0`` (the default 1e-9 m): with
``tol = 0`` a touching contact may be decided either way by floating point rounding.

The decision is exact (no iterative solver) and runs in four stages, the first three vectorized
over all pairs at once:

1. AABB gap: a gap larger than ``tol`` along an axis rejects the pair (a lower bound on dist).
2. Separating axes on the face normals of both objects: ``min_{y in B} n.y - max_{x in A} n.x``
   larger than ``tol`` rejects (again a lower bound on dist).
3. Edge clipping: A and B meet iff an edge of A meets B or an edge of B meets A. (A vertex of the
   polytope ``A n B`` lies on faces of A and B whose dimensions sum to at most 3, so one of them is
   an edge or a vertex.) Each edge is clipped against the other's half-spaces.
4. For the rare pairs left (disjoint, but not separated by a face normal, or within ``tol``), the
   exact distance between disjoint polytopes: the minimum over vertex-triangle and
   segment-segment feature pairs (a closest pair of disjoint polytopes can be chosen with one
   point a vertex, or both on edges).

``penetration_lp`` is an independent linear-programming reference (HiGHS) used in tests.

Common points of more than two objects (the nerve of Condition 1, ``ccdrake.sequence``) are
decided by ``common_point_depths``: one LP per subset, many subsets stacked into one
block-diagonal LP. Its tolerance reads in the planes: a subset *has a common point within tol*
iff some point violates no face plane of any member by more than ``tol``, i.e. the members'
plane dilations by ``tol`` meet. For a pair within Euclidean distance ``d`` that holds at
``tol = d / 2`` (the midpoint of the closest points), so every edge of the intersection graph
passes it; the plane dilation is convex, so Helly's theorem holds for it exactly.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.optimize import linprog

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.convex import ConvexObject

log = logging.getLogger(__name__)

_PAIR_CHUNK_ELEMS = 2_000_000  # bounds the (pairs, features, features) temporaries, in doubles
_SEG_CHUNK = 1_000_000  # segment pairs per block in the distance kernel
_LP_BLOCKS = 256  # subsets per stacked LP in common_point_depths

__all__ = [
    "PlaneStack",
    "common_point_depths",
    "intersection_graph",
    "intersects",
    "penetration_lp",
    "polytope_distance",
]


# ---------------------------------------------------------------------------------- public API
def intersects(a: ConvexObject, b: ConvexObject, tol: float = 1e-9) -> bool:
    """True iff the closed polytopes ``a`` and ``b`` are within Euclidean distance ``tol`` (metres).

    Touching counts (distance 0). See the module docstring for the exact method.
    """
    _check_object(a, "a")
    _check_object(b, "b")
    tol = _check_tol(tol)
    packed = _Packed.build([a, b])
    i, j = np.array([0]), np.array([1])
    if not _aabb_overlap(packed, i, j, tol)[0]:
        return False
    return bool(_decide([a, b], packed, i, j, tol)[0])


def polytope_distance(a: ConvexObject, b: ConvexObject) -> float:
    """Euclidean distance between the closed polytopes ``a`` and ``b``, metres; 0 if they meet.

    Exact up to rounding: an edge-clipping test decides whether they meet, otherwise the minimum
    over vertex-triangle and segment-segment feature pairs is the distance.
    """
    _check_object(a, "a")
    _check_object(b, "b")
    packed = _Packed.build([a, b])
    if _edges_meet(packed, np.array([0]), np.array([1]))[0]:
        return 0.0
    return _disjoint_distance(a, b)


def intersection_graph(objects: Sequence[ConvexObject], tol: float = 1e-9) -> np.ndarray:
    """Intersection graph of ``objects``: an (E, 2) int64 array of pairs ``(i, j)``, ``i < j``.

    A pair is an edge iff ``intersects(objects[i], objects[j], tol)``; rows are sorted
    lexicographically. The AABB and separating-axis rejections run on all pairs at once, the edge
    clipping on all surviving pairs at once, and only pairs that are disjoint but not separated
    by a face normal reach the per-pair distance kernel.
    """
    objects = list(objects)
    for k, o in enumerate(objects):
        _check_object(o, f"objects[{k}]")
    tol = _check_tol(tol)
    n = len(objects)
    if n < 2:
        return np.zeros((0, 2), dtype=np.int64)
    packed = _Packed.build(objects)
    i, j = _aabb_pairs(packed, tol)
    n_aabb = i.size
    keep = _decide(objects, packed, i, j, tol)
    i, j = i[keep], j[keep]
    log.debug("intersection graph: %d objects, %d AABB pairs, %d edges", n, n_aabb, i.size)
    return np.ascontiguousarray(np.stack([i, j], axis=1).astype(np.int64))


def penetration_lp(a: ConvexObject, b: ConvexObject) -> float:
    """Largest common plane depth ``s*`` of ``a`` and ``b``, metres, by an LP (HiGHS).

    ``s* = max s  s.t.  N_a x + s <= b_a,  N_b x + s <= b_b`` with unit face normals. ``s* > 0``
    iff the interiors overlap, ``s* = 0`` when they touch, and ``s* < 0`` when they are disjoint,
    then with ``dist(a, b) >= -2 s*`` (each set dilated by ``-s*`` is inside its plane dilation).
    The LP is accurate to HiGHS's feasibility tolerance (about 1e-9 m here); use it as an
    independent reference, not for decisions at contact.
    """
    _check_object(a, "a")
    _check_object(b, "b")
    origin = 0.5 * (a.vertices.mean(axis=0) + b.vertices.mean(axis=0))
    normals = np.vstack([a.normals, b.normals])
    offsets = np.concatenate([a.offsets - a.normals @ origin, b.offsets - b.normals @ origin])
    A_ub = np.hstack([normals, np.ones((normals.shape[0], 1))])
    res = linprog(
        c=np.array([0.0, 0.0, 0.0, -1.0]),
        A_ub=A_ub,
        b_ub=offsets,
        bounds=[(None, None)] * 4,
        method="highs",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    if res.status != 0:  # pragma: no cover - bounded, feasible by construction
        raise ProblemError(f"penetration LP failed for {a!r} and {b!r}: {res.message}")
    return float(res.x[3])


def common_point_depths(
    objects: Sequence[ConvexObject], subsets: Sequence[Sequence[int]]
) -> np.ndarray:
    """Depth of the deepest common point of each subset of ``objects``, metres: (len(subsets),).

    For a subset ``tau`` (indices into ``objects``), ``s*(tau) = max s`` subject to
    ``N_i x + s <= b_i`` for every member ``i`` (unit face normals): ``s* > 0`` iff the members'
    interiors share a point, ``s* = 0`` when they only touch, ``s* < 0`` when they share none;
    ``s* >= -tol`` is "a common point within tol" (module docstring). For one object it is its
    plane inradius, for two the ``penetration_lp`` value. See `PlaneStack` (pack once, query
    many times).
    """
    return PlaneStack(objects).depths(subsets)


class PlaneStack:
    """The H-representations of ``objects`` packed once, for many `depths` queries.

    Vectorized over subsets: independent LPs share no variable, so up to ``_LP_BLOCKS`` of them
    are stacked into one block-diagonal LP whose objective is the sum of their ``s`` (maximising
    the sum maximises every block). Each block is centred on its members' vertex means. HiGHS's
    feasibility tolerances are 1e-10 (absolute, so about 1e-10 m): well below any touching
    tolerance in use (1e-9 m and up), but do not decide exact contact at tol = 0 with it.
    """

    def __init__(self, objects: Sequence[ConvexObject]):
        objects = list(objects)
        for k, o in enumerate(objects):
            _check_object(o, f"objects[{k}]")
        self.n = len(objects)
        self.counts = np.array([o.normals.shape[0] for o in objects], dtype=np.int64)
        self.first = np.concatenate([[0], np.cumsum(self.counts)[:-1]]).astype(np.int64)
        self.normals = np.vstack([o.normals for o in objects]) if objects else np.zeros((0, 3))
        self.offsets = np.concatenate([o.offsets for o in objects]) if objects else np.zeros(0)
        self.centres = np.array([o.vertices.mean(axis=0) for o in objects]).reshape(-1, 3)

    def depths(self, subsets: Sequence[Sequence[int]]) -> np.ndarray:
        """``s*`` of each subset (see `common_point_depths`), metres."""
        subs = [np.asarray(t, dtype=np.int64).ravel() for t in subsets]
        for k, t in enumerate(subs):
            if t.size == 0:
                raise ProblemError(
                    f"subsets[{k}] is empty; a common point needs at least one object"
                )
            if t.min() < 0 or t.max() >= self.n:
                raise ProblemError(
                    f"subsets[{k}] = {t.tolist()} has an index outside [0, {self.n})"
                )
        out = np.empty(len(subs))
        for s0 in range(0, len(subs), _LP_BLOCKS):
            out[s0 : s0 + _LP_BLOCKS] = _stacked_lp(self, subs[s0 : s0 + _LP_BLOCKS])
        return out


def _stacked_lp(pk: PlaneStack, subs: list[np.ndarray]) -> np.ndarray:
    """One block-diagonal LP for the subsets ``subs``: each block's ``s*`` (see above)."""
    counts, first, normals, offsets, centres = (
        pk.counts, pk.first, pk.normals, pk.offsets, pk.centres)
    K = len(subs)
    sizes = np.array([t.size for t in subs], dtype=np.int64)
    members = np.concatenate(subs)
    block = np.repeat(np.arange(K), sizes)
    centre = np.zeros((K, 3))
    np.add.at(centre, block, centres[members])
    centre /= sizes[:, None]
    pc = counts[members]  # planes per member
    start = np.concatenate([[0], np.cumsum(pc)[:-1]])
    plane = np.repeat(first[members] - start, pc) + np.arange(pc.sum())
    row_block = np.repeat(block, pc)
    N = normals[plane]
    b = offsets[plane] - np.einsum("rc,rc->r", N, centre[row_block])
    m = plane.size
    rows = np.repeat(np.arange(m), 4)
    cols = (4 * row_block[:, None] + np.arange(4)[None, :]).ravel()
    data = np.hstack([N, np.ones((m, 1))]).ravel()
    A = sparse.csr_matrix((data, (rows, cols)), shape=(m, 4 * K))
    res = linprog(
        c=np.tile([0.0, 0.0, 0.0, -1.0], K),
        A_ub=A,
        b_ub=b,
        bounds=(None, None),
        method="highs",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    if res.status != 0:  # pragma: no cover - bounded (polytopes), feasible (s free)
        raise ProblemError(f"common-point LP failed on {K} subsets: {res.message}")
    return res.x[3::4].copy()


# ------------------------------------------------------------------------------------ checks
def _check_object(o, what: str) -> None:
    if not isinstance(o, ConvexObject):
        raise ProblemError(f"{what} must be a ConvexObject; got {type(o).__name__}")


def _check_tol(tol) -> float:
    try:
        t = float(tol)
    except (TypeError, ValueError):
        raise SettingsError(f"tol must be a finite float >= 0 (metres); got {tol!r}") from None
    if not np.isfinite(t) or t < 0.0:
        raise SettingsError(f"tol must be a finite float >= 0 (metres); got {tol!r}")
    return t


# ------------------------------------------------------------------------------ packed arrays
@dataclass(frozen=True)
class _Packed:
    """Per-object arrays padded to common sizes by repeating a real row (harmless for max/min)."""

    lo: np.ndarray  # (n, 3)
    hi: np.ndarray  # (n, 3)
    verts: np.ndarray  # (n, V, 3)
    normals: np.ndarray  # (n, P, 3)
    offsets: np.ndarray  # (n, P)
    edge_a: np.ndarray  # (n, E, 3) edge start
    edge_d: np.ndarray  # (n, E, 3) edge vector

    @classmethod
    def build(cls, objects: Sequence[ConvexObject]) -> _Packed:
        def pad(rows: list[np.ndarray]) -> np.ndarray:
            m = max(r.shape[0] for r in rows)
            out = np.empty((len(rows), m) + rows[0].shape[1:])
            for k, r in enumerate(rows):
                out[k, : r.shape[0]] = r
                out[k, r.shape[0] :] = r[0]
            return out

        verts = [o.vertices for o in objects]
        e0 = [o.vertices[o.edges[:, 0]] for o in objects]
        ed = [o.vertices[o.edges[:, 1]] - o.vertices[o.edges[:, 0]] for o in objects]
        return cls(
            lo=np.array([v.min(axis=0) for v in verts]),
            hi=np.array([v.max(axis=0) for v in verts]),
            verts=pad(verts),
            normals=pad([o.normals for o in objects]),
            offsets=pad([o.offsets for o in objects]),
            edge_a=pad(e0),
            edge_d=pad(ed),
        )


def _chunks(n_pairs: int, per_pair: int):
    step = max(1, _PAIR_CHUNK_ELEMS // max(per_pair, 1))
    for s in range(0, n_pairs, step):
        yield slice(s, min(s + step, n_pairs))


# ---------------------------------------------------------------------------------- stages
def _aabb_overlap(pk: _Packed, i: np.ndarray, j: np.ndarray, tol: float) -> np.ndarray:
    """Stage 1 on given pairs: (m,) bool, False where an axis gap exceeds tol."""
    return np.all((pk.lo[j] - pk.hi[i] <= tol) & (pk.lo[i] - pk.hi[j] <= tol), axis=1)


def _aabb_pairs(pk: _Packed, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Stage 1 on all pairs: indices (i, j), i < j, of AABBs within tol of each other."""
    n = pk.lo.shape[0]
    ok = np.triu(np.ones((n, n), dtype=bool), k=1)
    for ax in range(3):
        lo, hi = pk.lo[:, ax], pk.hi[:, ax]
        ok &= lo[None, :] - hi[:, None] <= tol
        ok &= lo[:, None] - hi[None, :] <= tol
    i, j = np.nonzero(ok)
    return i, j


def _face_separation(pk: _Packed, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Stage 2: (m,) largest separation gap over the face normals of both objects of each pair."""
    m = i.size
    out = np.empty(m)
    P, V = pk.normals.shape[1], pk.verts.shape[1]
    for sl in _chunks(m, 2 * P * V):
        ii, jj = i[sl], j[sl]
        # gap along normal k of A: min over vertices y of B of n_k.y, minus offset b_k.
        g_ab = (pk.normals[ii] @ pk.verts[jj].transpose(0, 2, 1)).min(axis=2) - pk.offsets[ii]
        g_ba = (pk.normals[jj] @ pk.verts[ii].transpose(0, 2, 1)).min(axis=2) - pk.offsets[jj]
        out[sl] = np.maximum(g_ab.max(axis=1), g_ba.max(axis=1))
    return out


def _edges_meet(pk: _Packed, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Stage 3: (m,) bool, True iff an edge of one object of the pair meets the other object.

    A vertex of one inside the other settles most overlapping pairs cheaply (V x P per pair);
    only the rest are clipped edge by edge (E x P), one direction after the other.
    """
    m = i.size
    out = np.zeros(m, dtype=bool)
    E, P, V = pk.edge_a.shape[1], pk.normals.shape[1], pk.verts.shape[1]
    for sl in _chunks(m, 2 * max(E, V) * P):
        ii, jj = i[sl], j[sl]
        hit = _vertex_inside(pk, ii, jj) | _vertex_inside(pk, jj, ii)
        for src, dst in ((ii, jj), (jj, ii)):
            rest = np.flatnonzero(~hit)
            if rest.size:
                hit[rest] = _clip(pk, src[rest], dst[rest])
        out[sl] = hit
    return out


def _vertex_inside(pk: _Packed, ii: np.ndarray, jj: np.ndarray) -> np.ndarray:
    """Whether some vertex of object ii satisfies N_jj x <= b_jj (an endpoint of an edge)."""
    h = pk.verts[ii] @ pk.normals[jj].transpose(0, 2, 1) - pk.offsets[jj][:, None, :]
    return np.any(np.all(h <= 0.0, axis=2), axis=1)


def _clip(pk: _Packed, ii: np.ndarray, jj: np.ndarray) -> np.ndarray:
    """Whether some edge x(t) = a + t d, t in [0, 1], of object ii satisfies N_jj x <= b_jj."""
    nrm_t = pk.normals[jj].transpose(0, 2, 1)  # (m, 3, P)
    c = pk.edge_d[ii] @ nrm_t  # (m, E, P): n . d
    r = pk.offsets[jj][:, None, :] - pk.edge_a[ii] @ nrm_t  # b - n . a
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = r / c
    t_hi = np.minimum(1.0, np.where(c > 0, ratio, np.inf).min(axis=2))
    t_lo = np.maximum(0.0, np.where(c < 0, ratio, -np.inf).max(axis=2))
    blocked = np.any((c == 0) & (r < 0), axis=2)
    return np.any((t_lo <= t_hi) & ~blocked, axis=1)


def _decide(
    objects: Sequence[ConvexObject], pk: _Packed, i: np.ndarray, j: np.ndarray, tol: float
) -> np.ndarray:
    """Stages 2-4 on AABB-overlapping pairs: (m,) bool, ``dist <= tol``."""
    result = np.zeros(i.size, dtype=bool)
    if i.size == 0:
        return result
    alive = np.flatnonzero(_face_separation(pk, i, j) <= tol)
    meet = _edges_meet(pk, i[alive], j[alive])
    result[alive[meet]] = True
    rest = alive[~meet]
    if tol > 0.0:
        for k in rest:
            result[k] = _disjoint_distance(objects[i[k]], objects[j[k]]) <= tol
    log.debug(
        "intersect stages: %d pairs, %d past face axes, %d meet, %d by distance",
        i.size,
        alive.size,
        int(meet.sum()),
        rest.size,
    )
    return result


# --------------------------------------------------------------------------- distance kernel
def _disjoint_distance(a: ConvexObject, b: ConvexObject) -> float:
    """Distance between DISJOINT polytopes: min over vertex-triangle and segment-segment pairs."""
    d = min(
        _points_triangles_interior(a.vertices, b.vertices[b.faces]),
        _points_triangles_interior(b.vertices, a.vertices[a.faces]),
    )
    (pa, qa), (pb, qb) = _triangle_edges(a), _triangle_edges(b)
    step = max(1, _SEG_CHUNK // max(len(pb), 1))
    for s in range(0, len(pa), step):
        d = min(d, _segments_min_distance(pa[s : s + step], qa[s : s + step], pb, qb))
    return float(d)


def _triangle_edges(o: ConvexObject) -> tuple[np.ndarray, np.ndarray]:
    """Endpoints of all distinct triangle edges (true edges and coplanar diagonals)."""
    e = np.concatenate([o.faces[:, [0, 1]], o.faces[:, [1, 2]], o.faces[:, [2, 0]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    return o.vertices[e[:, 0]], o.vertices[e[:, 1]]


def _points_triangles_interior(p: np.ndarray, tri: np.ndarray) -> float:
    """Min of |plane distance| over (point, triangle) pairs whose projection falls inside the
    triangle (barycentric test); inf when none does. Boundary cases are covered by the segments."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    e0, e1 = b - a, c - a
    n = np.cross(e0, e1)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    rel = p[:, None, :] - a[None]  # (N, F, 3)
    h = np.einsum("nfc,fc->nf", rel, n)
    q = rel - h[..., None] * n[None]
    d00 = np.einsum("fc,fc->f", e0, e0)
    d01 = np.einsum("fc,fc->f", e0, e1)
    d11 = np.einsum("fc,fc->f", e1, e1)
    d20 = np.einsum("nfc,fc->nf", q, e0)
    d21 = np.einsum("nfc,fc->nf", q, e1)
    den = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    inside = (v >= 0) & (w >= 0) & (v + w <= 1)
    vals = np.abs(h[inside])
    return float(vals.min()) if vals.size else np.inf


def _segments_min_distance(p1, q1, p2, q2) -> float:
    """Min distance over all pairs of segments [p1, q1] (N) x [p2, q2] (M), closed form.

    Closest points of two segments by clamping the unconstrained line solution and re-projecting
    (the standard exact construction); edges have positive length.
    """
    u, v = q1 - p1, q2 - p2  # (N, 3), (M, 3)
    a = np.einsum("nc,nc->n", u, u)[:, None]
    e = np.einsum("mc,mc->m", v, v)[None, :]
    b = u @ v.T
    c = np.einsum("nc,nc->n", u, p1)[:, None] - u @ p2.T  # u . (p1 - p2)
    f = p1 @ v.T - np.einsum("mc,mc->m", v, p2)[None, :]  # v . (p1 - p2)
    den = a * e - b * b
    parallel = den <= 1e-14 * a * e
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(parallel, 0.0, np.clip((b * f - c * e) / den, 0.0, 1.0))
    t = (b * s + f) / e
    low, high = t < 0.0, t > 1.0
    t = np.clip(t, 0.0, 1.0)
    s = np.where(low, np.clip(-c / a, 0.0, 1.0), s)
    s = np.where(high, np.clip((b - c) / a, 0.0, 1.0), s)
    r = p1[:, None, :] - p2[None, :, :]
    diff = r + s[..., None] * u[:, None, :] - t[..., None] * v[None, :, :]
    return float(np.sqrt(np.einsum("nmc,nmc->nm", diff, diff).min()))
