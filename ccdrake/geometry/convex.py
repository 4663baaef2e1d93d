"""Closed convex polytopes with an exact, vectorized signed distance function.

Sign convention (as Drake and OMPL): positive outside, zero on the surface, negative inside.

Inside, the SDF is ``max_i (n_i . x - b_i)`` over the face planes (exact for a convex body: the
nearest boundary point of an interior point lies on the nearest face plane). Outside it is the
Euclidean distance to the polytope, which near edges and corners is larger than the plane bound.
The outside branch works in two vectorized passes:

1. A point whose projection onto its maximising face plane lies in the polytope is in that face's
   Voronoi region and its distance is that plane distance (the plane distance is a lower bound on
   the Euclidean one, and here it is attained).
2. Every other outside point has its nearest point on an edge or a vertex, so its distance is the
   minimum distance to the edge segments. The minimising edge is chosen from a fast expanded form
   and the distance is then recomputed in a cancellation-free form for that edge only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from ccdrake.errors import ProblemError

_CHUNK = 2048  # points per block: keeps the (block x planes) work arrays in cache


def as_points(x, name: str = "x") -> np.ndarray:
    """Return ``x`` as a C-contiguous float (N, 3) array, or raise ProblemError naming it."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1 and arr.shape[0] == 3:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ProblemError(f"{name} must have shape (N, 3); got shape {np.shape(x)}")
    if not np.all(np.isfinite(arr)):
        bad = int(np.argwhere(~np.isfinite(arr))[0][0])
        raise ProblemError(f"{name} must be finite; row {bad} is {arr[bad].tolist()}")
    return np.ascontiguousarray(arr)


@dataclass(frozen=True, eq=False)
class ConvexObject:
    """A closed convex polytope.

    Attributes
    ----------
    vertices : (V, 3) float
        Hull vertices, metres.
    faces : (F, 3) int
        Triangles into ``vertices``, counter-clockwise seen from outside.
    normals : (P, 3) float
        Unit outward normals of the distinct face planes (coplanar triangles merged).
    offsets : (P,) float
        Plane offsets: the polytope is ``{x : normals @ x <= offsets}``.
    edges : (E, 2) int
        Vertex pairs of the true edges (between two distinct planes; coplanar diagonals dropped).
    name : str
        Free label (obstacle id, link name), used in messages.
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    offsets: np.ndarray
    edges: np.ndarray
    name: str = ""
    edge_planes: np.ndarray | None = field(default=None, repr=False)
    _center: np.ndarray = field(init=False, repr=False)
    _offsets_c: np.ndarray = field(init=False, repr=False)
    _edge_a: np.ndarray = field(init=False, repr=False)
    _edge_d: np.ndarray = field(init=False, repr=False)
    _edge_dd: np.ndarray = field(init=False, repr=False)
    _plane_edges: np.ndarray = field(init=False, repr=False)
    _plane_nbrs: np.ndarray = field(init=False, repr=False)
    _vertices_c: np.ndarray = field(init=False, repr=False)
    _tol: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        center = self.vertices.mean(axis=0)
        object.__setattr__(self, "_center", center)
        object.__setattr__(self, "_offsets_c", self.offsets - self.normals @ center)
        a = self.vertices[self.edges[:, 0]] - center
        d = self.vertices[self.edges[:, 1]] - self.vertices[self.edges[:, 0]]
        object.__setattr__(self, "_edge_a", np.ascontiguousarray(a))
        object.__setattr__(self, "_edge_d", np.ascontiguousarray(d))
        object.__setattr__(self, "_edge_dd", np.einsum("ij,ij->i", d, d))
        object.__setattr__(self, "_plane_edges", _plane_edge_table(self))
        object.__setattr__(self, "_plane_nbrs", _plane_neighbours(self))
        object.__setattr__(self, "_vertices_c", np.ascontiguousarray(self.vertices - center))
        scale = max(float(np.abs(self.vertices - center).max()), 1e-12)
        object.__setattr__(self, "_tol", 1e-12 * scale)
        for arr in (self.vertices, self.faces, self.normals, self.offsets, self.edges):
            arr.setflags(write=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_points(cls, points, name: str = "", *, source: str | None = None) -> ConvexObject:
        """Convex hull of ``points`` ((N, 3), metres).

        Raises ProblemError when the points are not finite or span less than three dimensions
        (fewer than four affinely independent points); ``source`` (a file name, an obstacle id)
        is named in the message.
        """
        where = f" ({source})" if source else (f" ({name})" if name else "")
        pts = as_points(points, "points" + where)
        if pts.shape[0] < 4:
            raise ProblemError(
                f"a convex object needs at least 4 affinely independent points{where}; "
                f"got {pts.shape[0]} points"
            )
        scale = float(np.ptp(pts, axis=0).max())
        centered = pts - pts.mean(axis=0)
        sv = np.linalg.svd(centered, compute_uv=False)
        if scale == 0.0 or sv[-1] <= 1e-9 * max(scale, 1e-300) * np.sqrt(pts.shape[0]):
            rank = int(np.sum(sv > 1e-9 * max(sv[0], 1e-300)))
            raise ProblemError(
                f"points{where} are degenerate: they span {rank} dimension(s), a convex object "
                f"needs 4 affinely independent points (a solid)"
            )
        try:
            hull = ConvexHull(pts)
        except QhullError as exc:  # pragma: no cover - guarded by the rank test above
            raise ProblemError(f"convex hull failed{where}: {exc}") from exc
        return cls._from_hull(pts, hull, name)

    @classmethod
    def _from_hull(cls, pts: np.ndarray, hull: ConvexHull, name: str) -> ConvexObject:
        used = np.unique(hull.simplices)
        remap = -np.ones(pts.shape[0], dtype=np.int64)
        remap[used] = np.arange(used.size)
        vertices = pts[used].copy()
        faces = remap[hull.simplices]
        eq = hull.equations  # n . x + c <= 0 inside, n unit outward
        # Orient every triangle counter-clockwise seen from outside.
        tri = vertices[faces]
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        flip = np.einsum("ij,ij->i", cross, eq[:, :3]) < 0
        faces[flip] = faces[flip][:, [0, 2, 1]]
        # Merge coplanar triangles into distinct planes.
        scale = max(float(np.ptp(vertices, axis=0).max()), 1e-12)
        plane_of = _cluster_planes(eq[:, :3], -eq[:, 3], scale)
        n_planes = plane_of.max() + 1
        normals = np.zeros((n_planes, 3))
        offsets = np.zeros(n_planes)
        counts = np.bincount(plane_of, minlength=n_planes).astype(float)
        np.add.at(normals, plane_of, eq[:, :3])
        np.add.at(offsets, plane_of, -eq[:, 3])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        offsets /= counts
        # Recompute offsets from vertices so that every vertex satisfies every plane exactly.
        offsets = np.max(vertices @ normals.T, axis=0)
        edges, edge_planes = _true_edges(faces, plane_of)
        return cls(vertices, faces, normals, offsets, edges, name, edge_planes)

    def transformed(self, rotation, translation, name: str | None = None) -> ConvexObject:
        """The object moved rigidly: ``x -> rotation @ x + translation``."""
        R = np.asarray(rotation, dtype=float).reshape(3, 3)
        p = np.asarray(translation, dtype=float).reshape(3)
        normals = self.normals @ R.T
        return ConvexObject(
            self.vertices @ R.T + p,
            self.faces.copy(),
            normals,
            self.offsets + normals @ p,
            self.edges.copy(),
            self.name if name is None else name,
            self.edge_planes,
        )

    # ------------------------------------------------------------------ queries
    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) axis-aligned bounds: lower row, upper row."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    @property
    def centroid(self) -> np.ndarray:
        """Volume centroid, (3,)."""
        tri = self.vertices[self.faces] - self._center
        vol6 = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
        return self._center + (vol6[:, None] * tri.sum(axis=1)).sum(axis=0) / (4 * vol6.sum())

    @property
    def volume(self) -> float:
        tri = self.vertices[self.faces] - self._center
        return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6)

    def support(self, directions) -> np.ndarray:
        """Support points: for each row d of ``directions`` ((N, 3)), argmax over vertices of d.v."""
        d = as_points(directions, "directions")
        return self.vertices[np.argmax(d @ self.vertices.T, axis=1)]

    def contains(self, x, tol: float = 0.0) -> np.ndarray:
        """(N,) bool: points within ``tol`` of every face plane (closed set)."""
        pts = as_points(x)
        return np.all(pts @ self.normals.T - self.offsets <= tol, axis=1)

    def signed_distance(self, x) -> np.ndarray:
        """Exact signed distance of points ``x`` ((N, 3)) to the polytope, (N,) metres."""
        return self.signed_distance_and_gradient(x)[0]

    def gradient(self, x) -> np.ndarray:
        """Gradient of the SDF at ``x``, (N, 3) unit vectors.

        Outside: ``(x - y) / |x - y|`` with y the nearest point. Inside: the normal of the nearest
        face plane (a subgradient where planes tie, e.g. on the medial axis).
        """
        return self.signed_distance_and_gradient(x)[1]

    def signed_distance_and_gradient(self, x, *, smooth_inside: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """SDF values (N,) and gradients (N, 3) in one pass (blocks of points stay in cache).

        ``smooth_inside`` (m, default 0 = exact): inside the polytope, replace the max over face
        planes by its log-sum-exp ``tau log sum exp(h_i / tau)``, which is smooth across the
        medial axis, exceeds the max by at most ``tau log(planes)``, and equals it up to
        exponentially small terms near a face. Used only to steer Frank-Wolfe past the kinks.
        """
        xc = as_points(x) - self._center
        n = xc.shape[0]
        sdf = np.empty(n)
        grad = np.empty((n, 3))
        for s in range(0, n, _CHUNK):
            sdf[s : s + _CHUNK], grad[s : s + _CHUNK] = self._sdf_block(xc[s : s + _CHUNK], smooth_inside)
        return sdf, grad

    def _sdf_block(self, xc: np.ndarray, tau: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        normals, off = self.normals, self._offsets_c
        h = xc @ normals.T
        h -= off
        imax = np.argmax(h, axis=1)
        rows = np.arange(h.shape[0])
        sdf = h[rows, imax]
        grad = normals[imax]
        out = np.flatnonzero(sdf > 0.0)
        if tau > 0.0:
            ins = np.flatnonzero(sdf <= 0.0)
            if ins.size:
                e = np.exp((h[ins] - sdf[ins, None]) / tau)
                tot = e.sum(axis=1)
                sdf[ins] = sdf[ins] + tau * np.log(tot)
                grad[ins] = (e @ normals) / tot[:, None]
        if out.size == 0:
            return sdf, grad
        # Pass 1: face Voronoi regions. The projection onto the maximising plane lies in P, which
        # for a point of that plane means: inside the half-spaces of its neighbouring planes
        # (the face polygon is the plane cut by its neighbours).
        proj = xc[out] - sdf[out, None] * grad[out]
        first = imax[out]
        nb = self._plane_nbrs[first]  # (M, Kn)
        viol = (np.einsum("mj,mkj->mk", proj, normals[nb]) - off[nb]).max(axis=1)
        face = viol <= self._tol
        rest = out[~face]
        if rest.size == 0:
            return sdf, grad
        # Pass 2: edge and vertex regions. Candidates: edges of the best plane and of the best of
        # its neighbours; the nearest candidate point y is certified by the normal-cone test
        # (x - y).(v - y) <= 0 for every vertex v, and uncertified points fall back to all edges.
        # Both branches are exact.
        first = first[~face]
        nb = nb[~face]
        second = nb[np.arange(rest.size), np.argmax(h[rest[:, None], nb], axis=1)]
        cand = np.concatenate([self._plane_edges[first], self._plane_edges[second]], axis=1)
        xr = xc[rest]
        d, g, y = self._segment_distance(xr, cand)
        cert = self._certified(xr, y, d)
        if not np.all(cert):
            bad = np.flatnonzero(~cert)
            allc = np.broadcast_to(np.arange(len(self.edges)), (bad.size, len(self.edges)))
            d[bad], g[bad], _ = self._segment_distance(xr[bad], allc)
        sdf[rest] = d
        ok = d > 0
        grad[rest[ok]] = g[ok]
        return sdf, grad

    def _segment_distance(self, xc: np.ndarray, cand: np.ndarray):
        """Nearest point among candidate edges ((M, K) indices) for centred points (M, 3)."""
        a = self._edge_a[cand]  # (M, K, 3)
        dv = self._edge_d[cand]
        dd = self._edge_dd[cand]
        rel = xc[:, None, :] - a
        t = np.clip(np.einsum("mkj,mkj->mk", rel, dv) / dd, 0.0, 1.0)
        diff = rel - t[..., None] * dv
        d2 = np.einsum("mkj,mkj->mk", diff, diff)
        k = np.argmin(d2, axis=1)
        rows = np.arange(xc.shape[0])
        diff = diff[rows, k]
        dist = np.sqrt(d2[rows, k])
        with np.errstate(invalid="ignore", divide="ignore"):
            g = diff / dist[:, None]
        return dist, g, xc - diff

    def _certified(self, xc: np.ndarray, y: np.ndarray, d: np.ndarray) -> np.ndarray:
        """True where y is the nearest point of P to x: (x - y).(v - y) <= tol for all vertices."""
        r = xc - y
        m = r @ self._vertices_c.T - np.einsum("ij,ij->i", r, y)[:, None]
        return m.max(axis=1) <= self._tol * (1.0 + d)

    def __repr__(self) -> str:
        label = f" {self.name!r}" if self.name else ""
        return (
            f"ConvexObject{label}(vertices={len(self.vertices)}, planes={len(self.normals)}, "
            f"bounds={self.bounds.round(4).tolist()})"
        )


def _cluster_planes(normals: np.ndarray, offsets: np.ndarray, scale: float) -> np.ndarray:
    """Label triangles that share a plane (normal within 1e-9, offset within 1e-9 * scale)."""
    key = np.round(np.hstack([normals, (offsets / scale)[:, None]]) * 1e7).astype(np.int64)
    _, labels = np.unique(key, axis=0, return_inverse=True)
    return labels.reshape(-1)


def _true_edges(faces: np.ndarray, plane_of: np.ndarray) -> np.ndarray:
    """Undirected edges whose two adjacent triangles lie on different planes."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    tri = np.tile(np.arange(faces.shape[0]), 3)
    key = np.sort(e, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    key, tri = key[order], tri[order]
    # In a closed triangulated hull each edge appears exactly twice, adjacent after sorting.
    first, second = key[0::2], key[1::2]
    if first.shape != second.shape or np.any(first != second):  # pragma: no cover
        raise ProblemError("hull triangulation is not a closed 2-manifold")
    pa, pb = plane_of[tri[0::2]], plane_of[tri[1::2]]
    distinct = pa != pb
    return np.ascontiguousarray(first[distinct]), np.stack([pa[distinct], pb[distinct]], axis=1)


def _plane_edge_table(obj: ConvexObject) -> np.ndarray:
    """(P, K) edge indices bounding each plane's polygon, padded by repeating the first one.

    From the hull adjacency (each true edge separates two planes) when known, else by testing
    the endpoints against every plane; grouped by a sort, with no per-plane loop.
    """
    P, E = len(obj.normals), len(obj.edges)
    if obj.edge_planes is not None:
        pe = np.repeat(np.arange(E), obj.edge_planes.shape[1])
        pp = obj.edge_planes.reshape(-1)
    else:  # built without adjacency: test both endpoints against every plane
        ev = obj.vertices[obj.edges]
        scale = max(float(np.ptp(obj.vertices, axis=0).max()), 1e-12)
        on = np.abs(np.einsum("ekj,pj->epk", ev, obj.normals) - obj.offsets[None, :, None])
        pe, pp = np.nonzero(np.all(on <= 1e-9 * scale, axis=2))
    order = np.lexsort((pe, pp))
    pe, pp = pe[order], pp[order]
    counts = np.bincount(pp, minlength=P)
    k = max(int(counts.max()), 1)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    slot = np.arange(pp.size) - start[pp]
    table = np.full((P, k), -1, dtype=np.int64)
    table[pp, slot] = pe
    first = np.where(counts > 0, table[:, 0], 0)
    table = np.where(table < 0, first[:, None], table)
    return table


def _plane_neighbours(obj: ConvexObject) -> np.ndarray:
    """(P, K) planes sharing an edge with each plane, padded by repetition.

    Falls back to all planes when the hull adjacency is unknown (then the face test is global).
    """
    P = len(obj.normals)
    if obj.edge_planes is None or obj.edge_planes.shape[1] != 2:
        return np.broadcast_to(np.arange(P), (P, P)).copy()
    a, b = obj.edge_planes[:, 0], obj.edge_planes[:, 1]
    src = np.concatenate([a, b])
    dst = np.concatenate([b, a])
    order = np.lexsort((dst, src))
    src, dst = src[order], dst[order]
    counts = np.bincount(src, minlength=P)
    k = max(int(counts.max()), 1)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    table = np.full((P, k), -1, dtype=np.int64)
    table[src, np.arange(src.size) - start[src]] = dst
    first = np.where(counts > 0, table[:, 0], np.arange(P))
    return np.where(table < 0, first[:, None], table)
