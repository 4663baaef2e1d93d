"""Batched collision queries with gradients: the hot path of the planner.

For a batch of configurations Q (T, n) the robot's convex pieces are placed by forward kinematics
(`ccdrake.robots.chain`, compiled and checked against Drake's MultibodyPlant; Drake itself for a
robot the chain does not model), and every (waypoint, piece, object) pair that survives an AABB
broadphase with ``margin`` is measured:

* fixed objects (the current environment V_k, eq. 9): exact signed distance between polytopes,
  GJK for separated pairs and the separating-axis depth for overlapping ones
  (`ccdrake.geometry.distance`);
* interpolated objects (a leaf object v^l_j being glued to its parent v_sigma(j), eq. 10):
  ``min over the piece of SDF^alpha`` by Frank-Wolfe (Section III), compared against the shaped
  threshold f(d_hat) so the constraint is exact at alpha = 0 and 1;
* self-collision pairs of the robot's pieces (GJK and penetration depth like fixed objects).

Each reported row gives the waypoint, the value, its threshold, and the gradient with respect to
that waypoint's q: ``d/dq = normal^T J_p(q)`` with ``J_p`` the translational Jacobian of the
witness point fixed on the robot body (the envelope theorem).

Every stage of a query is one compiled call over all its pairs (issue 16): placement and bounds,
broadphase, GJK, the penetration depth of every overlapping pair (EPA on support functions, the
separating-axis depth and witnesses; a straight-line start of a MoveIt problem has hundreds),
Frank-Wolfe, support-plane rows and gradient rows. What stays in Python is per kind of row, not
per pair.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field

import numpy as np

from ccdrake.environment import FIXED, INTERPOLATED, SELF, Environment
from ccdrake.errors import SettingsError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry._penetration import swept_split
from ccdrake.geometry._query import (
    gather_sets,
    near_boxes,
    place_pieces,
    sagitta,
    split_weights,
    support_rows,
)
from ccdrake.geometry.distance import (
    PolytopeTable,
    epa_penetration_batch,
    frank_wolfe_interpolated,
    gjk_distance_indexed,
    planar_penetration_batch,
    sat_penetration,
    sat_penetration_batch,
)
from ccdrake.settings import check_fields  # reliability hook

log = logging.getLogger(__name__)



@dataclass(frozen=True)
class CollisionSettings:
    """Settings of the collision queries.

    margin : pairs whose distance exceeds ``d_hat + margin`` are not reported, metres [0.05].
    gjk_rel_tol : relative GJK stopping tolerance on the distance [1e-10].
    fw_gap_tol : Frank-Wolfe duality-gap tolerance, shaped-SDF units (m) [1e-6].
    fw_max_iter : Frank-Wolfe iterations per query [40].
    fw_smoothing : log-sum-exp temperature of the SDF inside objects during the Frank-Wolfe
        search, m, so it does not stall on the medial-axis kinks; 0 = exact subgradients [5e-4].
    fw_warm_start : start Frank-Wolfe from the weights of the previous query's same pair [True].
    contact_vertices : extra support-plane rows per fixed pair (see `CollisionModel._rows`) [4].
    contact_band : how far behind the witness along the normal a vertex may lie to get a row, m
        [0.005].
    interpolated_between : how interpolated pairs are checked between waypoints: "midpoint"
        (Frank-Wolfe at the halfway configuration, its gradient split between the two
        waypoints) or "swept" (Frank-Wolfe over the swept hull, as fixed objects are). The
        swept hull's deepest point in a thin interpolated object sits on the object's medial
        plane once the growing front passes over the hull, where the (smoothed) SDF gradient
        vanishes, so the SQP cannot push the path out there; midpoints avoid that and are
        cheaper, but they let the path cross thin plates between samples, which the final solve
        (swept hulls of fixed objects) then cannot undo (benchmarks/README.md) [swept].
    self_collision : check the robot's self-collision pairs [True].
    self_margin : broadphase margin of self-collision pairs beyond d_hat, m (links are always
        close to their neighbours, so a small margin keeps the pair count low) [0.01].
    """

    margin: float = 0.05
    gjk_rel_tol: float = 1e-10
    fw_gap_tol: float = 1e-6
    fw_max_iter: int = 40
    fw_smoothing: float = 5e-4
    fw_warm_start: bool = True
    contact_vertices: int = 4
    contact_band: float = 0.005
    interpolated_between: str = "swept"
    self_collision: bool = True
    self_margin: float = 0.01

    def __post_init__(self) -> None:
        check_fields(self)  # ccdrake.settings: every field against its type (reliability hook)
        if not (np.isfinite(self.margin) and self.margin >= 0):
            raise SettingsError(f"CollisionSettings.margin must be >= 0 m; got {self.margin}")
        if not (0 < self.gjk_rel_tol < 1e-2):
            raise SettingsError(f"CollisionSettings.gjk_rel_tol must be in (0, 1e-2); got {self.gjk_rel_tol}")
        if not (self.fw_gap_tol > 0):
            raise SettingsError(f"CollisionSettings.fw_gap_tol must be > 0; got {self.fw_gap_tol}")
        if self.interpolated_between not in ("midpoint", "swept"):
            raise SettingsError("CollisionSettings.interpolated_between must be 'midpoint' or "
                                f"'swept'; got {self.interpolated_between!r}")
        if int(self.fw_max_iter) < 1:
            raise SettingsError(f"CollisionSettings.fw_max_iter must be >= 1; got {self.fw_max_iter}")


_ROW_FIELDS = ("waypoint", "value", "threshold", "grad", "kind", "piece", "other", "point",
               "normal", "waypoint_b", "grad_b")


@dataclass
class Contacts:
    """Constraint rows ``value + grad . dq_a + grad_b . dq_b >= threshold`` of one query, R rows.

    waypoint (R,) int a, value (R,), threshold (R,), grad (R, n) with respect to q_a, kind (R,)
    int (FIXED, INTERPOLATED, SELF), piece (R,) robot piece index, other (R,) object index (or
    the second piece for SELF), point (R, 3) witness point on the robot (world), normal (R, 3).
    Segment rows (the swept hull between waypoints a and b = a + 1) also have waypoint_b (R,)
    (-1 for waypoint rows) and grad_b (R, n) with respect to q_b.
    """

    waypoint: np.ndarray
    value: np.ndarray
    threshold: np.ndarray
    grad: np.ndarray
    kind: np.ndarray
    piece: np.ndarray
    other: np.ndarray
    point: np.ndarray
    normal: np.ndarray
    waypoint_b: np.ndarray | None = None
    grad_b: np.ndarray | None = None
    timings: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.waypoint_b is None:
            self.waypoint_b = np.full(self.waypoint.shape[0], -1, dtype=np.int64)
        if self.grad_b is None:
            self.grad_b = np.zeros_like(self.grad)

    @property
    def violation(self) -> np.ndarray:
        """(R,) max(0, threshold - value)."""
        return np.maximum(self.threshold - self.value, 0.0)

    def __len__(self) -> int:
        return int(self.waypoint.shape[0])

    @staticmethod
    def concatenate(parts: list[Contacts], n: int) -> Contacts:
        if not parts:
            z = np.zeros(0)
            zi = np.zeros(0, dtype=np.int64)
            return Contacts(zi, z, z, np.zeros((0, n)), zi, zi, zi, np.zeros((0, 3)), np.zeros((0, 3)))
        return Contacts(*[np.concatenate([getattr(p, f) for p in parts]) for f in _ROW_FIELDS])

    def select(self, keep: np.ndarray) -> Contacts:
        """The rows where ``keep`` (a mask or indices) holds."""
        return Contacts(*[getattr(self, f)[keep] for f in _ROW_FIELDS], timings=self.timings)

    def as_segment(self, n: int) -> Contacts:
        """Rows measured at midpoints ((q_a + q_{a+1}) / 2) as rows on both neighbours."""
        return Contacts(self.waypoint, self.value, self.threshold, 0.5 * self.grad, self.kind,
                        self.piece, self.other, self.point, self.normal, self.waypoint + 1,
                        0.5 * self.grad)


def _box(verts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds of vertex sets (..., K, 3): lo, hi (..., 3). Reduces a transposed copy
    (reducing along a middle axis is about ten times slower in numpy)."""
    vt = np.ascontiguousarray(np.moveaxis(verts, -1, -2))
    return vt.min(axis=-1), vt.max(axis=-1)


def _support_vertices(verts: np.ndarray, normal: np.ndarray, point: np.ndarray, k: int,
                      band: float):
    """Support-plane rows of face-against-face contacts: (row, vertex, s) triples.

    For each pair r (vertices ``verts[r]`` (K, 3), witness ``point[r]``, normal ``normal[r]``),
    up to ``k`` vertices whose height ``s = normal . (v - point)`` above the support plane is at
    most ``band``, smallest first. When a face lies on a face (a bar in a slot) the witness is an
    interior point of it and every corner of the face has s = 0: those corners are exactly the
    ones a small rotation drives into the obstacle, so they must get rows (an earlier version
    skipped s ~ 0 as "the witness itself" and the SQP met a kink it could not model). Only a
    vertex that coincides with the witness point is skipped.
    """
    R, K = verts.shape[:2]
    if k <= 0 or R == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    s = np.einsum("rkj,rj->rk", verts, normal) - np.einsum("rj,rj->r", point, normal)[:, None]
    same = np.einsum("rkj,rkj->rk", verts - point[:, None], verts - point[:, None]) < 1e-18
    s = np.where(same, np.inf, s)
    kk = min(k, K)
    order = np.argpartition(s, kk - 1, axis=1)[:, :kk] if kk < K else np.tile(np.arange(K), (R, 1))
    sv = np.take_along_axis(s, order, axis=1)
    r, c = np.nonzero(sv <= band)
    return r, order[r, c], sv[r, c]


def _pad(vertex_sets: list[np.ndarray]) -> np.ndarray:
    """Stack ragged (K_i, 3) vertex arrays into (N, K, 3), padding by repeating vertex 0."""
    k = max(v.shape[0] for v in vertex_sets)
    out = np.empty((len(vertex_sets), k, 3))
    for i, v in enumerate(vertex_sets):
        out[i, : v.shape[0]] = v
        out[i, v.shape[0] :] = v[0]
    return out


class CollisionModel:
    """The robot against a list of convex objects V_tot (world frame, the decomposition).

    Which objects are fixed and which (parent, leaf) pairs are interpolated at which alpha is an
    `ccdrake.environment.Environment` given to each `query`; the model itself holds only the
    geometry and a warm-start cache of Frank-Wolfe weights.
    """

    def __init__(
        self,
        robot,
        objects: list[ConvexObject],
        settings: CollisionSettings | None = None,
    ) -> None:
        self.robot = robot
        self.objects = list(objects)
        self.settings = settings or CollisionSettings()
        pieces = robot.pieces
        self.piece_body = np.array([p.body_index for p in pieces], dtype=np.int64)
        self.piece_vertices = _pad([p.shape.vertices for p in pieces])  # body frames
        self.piece_nv = np.array([len(p.shape.vertices) for p in pieces], dtype=np.int64)
        self.n_pieces = len(pieces)
        # Hulls packed for the compiled penetration kernels (pieces in their body frames).
        self.piece_table = PolytopeTable.of([p.shape for p in pieces])
        self.object_table = PolytopeTable.of(self.objects)
        if self.objects:
            self.object_vertices = _pad([o.vertices for o in self.objects])
            self.object_bounds = np.stack([o.bounds for o in self.objects])  # (O, 2, 3)
            self.object_nv = np.array([len(o.vertices) for o in self.objects], dtype=np.int64)
        else:
            self.object_vertices = np.zeros((0, 1, 3))
            self.object_bounds = np.zeros((0, 2, 3))
            self.object_nv = np.zeros(0, dtype=np.int64)
        self.n_fallback = 0  # overlapping pairs EPA could not measure (then SAT), for tests
        self._axes_cache = None
        self._kin: dict = {}  # Q bytes -> (axes, origins) from the compiled chain (last few)
        try:  # compiled forward kinematics, checked against Drake (None: Drake's, per waypoint)
            from ccdrake.robots.chain import KinematicChain

            self.chain = KinematicChain.of(robot)
        except AttributeError:  # a robot without a Drake plant
            self.chain = None
        self.plane_normal = getattr(robot, "plane_normal", None)
        self._fw_cache: dict = {}  # (parent, leaf, swept, tag) -> ((T, P) row table, weights)
        self.everything = Environment.everything(len(self.objects))

    # ------------------------------------------------------------------ queries
    def place(self, Q: np.ndarray):
        """Body poses (T, B, 4, 4) and world piece vertices (T, P, K, 3) for configurations Q."""
        poses, verts, _, _ = self._place(Q)
        return poses, verts

    def _place(self, Q: np.ndarray):
        """Poses, piece vertices and their bounds lo, hi (T, P, 3), in one compiled call after
        the forward kinematics (compiled too when the chain is known; its joint axes are kept
        for the gradients of rows at these configurations)."""
        Q = np.ascontiguousarray(np.atleast_2d(Q), dtype=float)
        if self.chain is not None:
            poses, ax, org = self.chain.poses(Q, axes=True)
            if len(self._kin) >= 4:
                self._kin.pop(next(iter(self._kin)))
            self._kin[(Q.shape, Q.tobytes())] = (ax, org)
        else:
            poses = self.robot.body_poses(Q)
        T, (P, K) = Q.shape[0], self.piece_vertices.shape[:2]
        verts, lo, hi = np.empty((T, P, K, 3)), np.empty((T, P, 3)), np.empty((T, P, 3))
        place_pieces(np.ascontiguousarray(poses), self.piece_body, self.piece_vertices,
                     self.piece_nv, verts, lo, hi)
        return poses, verts, lo, hi

    def _grad(self, Q, poses, t_idx, bodies, points, normal, scale=None) -> np.ndarray:
        """Gradient rows ``scale * normal^T J_p(q_t)`` (R, n) of world points on bodies at the
        waypoints t_idx of Q (the envelope theorem), compiled when the chain is known."""
        if self.chain is not None:
            Q = np.ascontiguousarray(np.atleast_2d(Q), dtype=float)
            kin = self._kin.get((Q.shape, Q.tobytes()))
            if kin is None:
                self._place(Q)
                kin = self._kin[(Q.shape, Q.tobytes())]
            return self.chain.gradients(kin[0], kin[1], t_idx, bodies, points, normal, scale)
        J = self.jacobian_rows(Q, poses, t_idx, bodies, points)
        g = np.einsum("rj,rjn->rn", normal, J)
        return g if scale is None else scale[:, None] * g

    def _support(self, verts, t_idx, p_idx, normal, point, k, band, swept=False):
        """Support-plane rows (`_support_vertices` of each piece, or of its swept hull with
        ``swept``): (pair, vertex, s) triples, compiled. As on the padded vertex arrays, a
        piece's vertex 0 counts once per padding slot too: counting each vertex once (k
        distinct vertices) raised the SQP's iterations on two of nine MotionBenchMaker problems
        (19 -> 35, 10 -> 25; issue 16), so the rows stay as they were."""
        R = t_idx.shape[0]
        if k <= 0 or R == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
        cap = R * k
        r, v, hs = np.empty(cap, np.int64), np.empty(cap, np.int64), np.empty(cap)
        c = support_rows(verts, np.ascontiguousarray(t_idx, dtype=np.int64),
                         np.ascontiguousarray(p_idx, dtype=np.int64), self.piece_nv, bool(swept),
                         np.ascontiguousarray(normal, dtype=float),
                         np.ascontiguousarray(point, dtype=float), int(k), float(band), True, r, v,
                         hs)
        return r[:c], v[:c], hs[:c]

    def query(self, Q, d_hat: float, *, env: Environment | None = None, ramp=None,
              arc_margin: bool = False, bulge=None, margin: float | None = None,
              segments: bool = False) -> Contacts:
        """All constraint rows for configurations Q (T, n) with safe distance d_hat (m).

        ``env`` the environment (default: every object fixed); ``ramp`` (T,) the fraction of
        d_hat each waypoint must keep (the program's end ramp; a segment row takes the smaller of
        its two waypoints'; default 1). With ``arc_margin`` the safe distance of each segment row
        grows by its piece's sagitta on that step: the swept hull holds the two end placements,
        but a joint-space straight line moves robot points on arcs that bulge out of it; the
        sagitta is measured, the largest distance of a piece vertex at the halfway configuration
        from the midpoint of its two end positions. ``bulge`` (T-1,) instead gives that margin
        per step (a robot that does not move along joint-space straight lines between waypoints,
        the nonholonomic car, knows its own). Thresholds are set here, once, by
        `Environment.thresholds`.

        With ``segments``, also rows between consecutive waypoints: the swept hull of each piece
        (the convex hull of its placements at q_t and q_{t+1}, as TrajOpt does) against fixed and
        interpolated objects, so the path cannot tunnel through a thin object between waypoints.
        Where a swept hull overlaps a fixed object, its penetration depth is used (EPA on the
        support function of the two placements; no hull is built), so the row stays continuous;
        self-collision uses midpoints.
        """
        t0 = time.perf_counter()
        env = self.everything if env is None else env
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        margin = self.settings.margin if margin is None else float(margin)
        reach = d_hat + margin
        poses, verts, lo, hi = self._place(Q)
        box = (lo, hi)
        sag = None
        mid = None  # the halfway configurations, placed once for the sagitta and the segments
        if segments and Q.shape[0] > 1 and (arc_margin or env.pairs or self.settings.self_collision):
            Qm = 0.5 * (Q[:-1] + Q[1:])
            mid = (Qm, *self._place(Qm))
        if arc_margin and segments and Q.shape[0] > 1:
            sag = np.empty((Q.shape[0] - 1, self.n_pieces))  # (T-1, P)
            sagitta(verts, mid[2], self.piece_nv, sag)
        tm = {"fk": time.perf_counter() - t0}
        parts = self._all_rows(Q, poses, verts, d_hat, reach, tm, env, box=box)
        if segments and Q.shape[0] > 1:
            parts += self._segment_rows(Q, poses, verts, d_hat, reach, tm, env, box=box, mid=mid)
        out = Contacts.concatenate([p for p in parts if p is not None], self.robot.n_dof)
        frac = np.ones(Q.shape[0]) if ramp is None else np.asarray(ramp, dtype=float)
        a, b = out.waypoint, out.waypoint_b
        f_row = np.where(b >= 0, np.minimum(frac[a], frac[np.maximum(b, 0)]), frac[a])
        d_row = d_hat * f_row
        if sag is not None:
            seg = b >= 0
            d_row[seg] += sag[a[seg], out.piece[seg]]
        elif bulge is not None and Q.shape[0] > 1:
            seg = b >= 0
            d_row[seg] += np.asarray(bulge, dtype=float)[a[seg]]
        out.threshold = env.thresholds(out.kind, d_row)
        tm["total"] = time.perf_counter() - t0
        out.timings = tm
        return out

    def _all_rows(self, Q, poses, verts, d_hat, reach, tm, env, self_only=False, box=None):
        """Waypoint rows: fixed objects (eq. 9), interpolated pairs (eq. 10), self-collision."""
        parts = []
        lo, hi = _box(verts) if box is None else box  # (T, P, 3)
        t = time.perf_counter()
        if not self_only:
            parts.append(self._fixed_rows(Q, poses, verts, lo, hi, d_hat, reach, env.fixed_array))
            t1 = time.perf_counter()
            tm["fixed"] = tm.get("fixed", 0.0) + t1 - t
            for (parent, leaf), a in zip(env.pairs, env.alphas):
                parts.append(self._interpolated_rows(Q, poses, verts, lo, hi, parent, leaf, a,
                                                     env.shaping, reach))
            t = time.perf_counter()
            tm["interpolated"] = tm.get("interpolated", 0.0) + t - t1
        if self.settings.self_collision and len(self.robot.self_pairs):
            parts.append(self._self_rows(Q, poses, verts, d_hat, d_hat + self.settings.self_margin, lo, hi))
        tm["self"] = tm.get("self", 0.0) + time.perf_counter() - t
        return parts

    def _near_fixed(self, lo, hi, reach, fixed, swept=False):
        """(waypoint, piece, object) triples of the fixed objects whose boxes come within
        ``reach`` of the pieces' boxes lo, hi (T, P, 3) (with ``swept``, of steps t -> t + 1)."""
        T, P = lo.shape[:2]
        cap = max(T - swept, 0) * P * fixed.size
        t_idx, p_idx, o_idx = (np.empty(cap, np.int64) for _ in range(3))
        c = near_boxes(lo, hi, bool(swept), self.object_bounds, np.ascontiguousarray(fixed, np.int64),
                       float(reach), False, t_idx, p_idx, o_idx)
        return t_idx[:c], p_idx[:c], o_idx[:c]

    def _fixed_rows(self, Q, poses, verts, lo, hi, d_hat, reach, fixed, only=None):
        if not fixed.size:
            return None
        if only is None:
            t_idx, p_idx, o_idx = self._near_fixed(lo, hi, reach, fixed)
        else:
            t_idx, p_idx, o_idx = only
        if t_idx.size == 0:
            return None
        res = self._polytope_pairs(verts, poses, t_idx, p_idx, obj_idx=o_idx)
        keep = res[0] <= reach
        return self._rows(Q, poses, t_idx[keep], p_idx[keep], o_idx[keep], res, keep,
                          FIXED, np.full(int(keep.sum()), d_hat), verts=verts)

    def _segment_rows(self, Q, poses, verts, d_hat, reach, tm, env, box=None, mid=None):
        """Rows between waypoints t and t + 1 (see `query`)."""
        parts = []
        t0 = time.perf_counter()
        K = verts.shape[2]
        wlo, whi = _box(verts) if box is None else box
        lo, hi = np.minimum(wlo[:-1], wlo[1:]), np.maximum(whi[:-1], whi[1:])
        fallback = None
        fixed = env.fixed_array
        if fixed.size:
            t_idx, p_idx, o_idx = self._near_fixed(wlo, whi, reach, fixed, swept=True)
            if t_idx.size:
                res, inter = gjk_distance_indexed(
                    verts, t_idx, p_idx, self.piece_nv, self.object_vertices[None],
                    np.zeros_like(t_idx), o_idx, self.object_nv, swept=True,
                    rel_tol=self.settings.gjk_rel_tol)
                keep = ~inter & (res.distance <= reach)
                parts.append(self._split_rows(Q, poses, t_idx[keep], p_idx[keep], o_idx[keep],
                                              res.distance[keep], res.normal[keep], res.simplex_a[keep],
                                              res.weights[keep], verts, FIXED, d_hat))
                if np.any(inter):
                    fallback = (t_idx[inter], p_idx[inter], o_idx[inter])
        t1 = time.perf_counter()
        tm["fixed"] = tm.get("fixed", 0.0) + t1 - t0
        midpoint = self.settings.interpolated_between == "midpoint"
        if env.pairs or self.settings.self_collision:
            if mid is None:
                Qm = 0.5 * (Q[:-1] + Q[1:])
                mid = (Qm, *self._place(Qm))
            Qm, poses_m, verts_m, lo_m, hi_m = mid
        n = self.robot.n_dof
        for (parent, leaf), a in zip(env.pairs, env.alphas):
            if midpoint:
                rows = self._interpolated_rows(Qm, poses_m, verts_m, lo_m, hi_m, parent, leaf, a,
                                               env.shaping, reach, tag="mid")
                parts.append(None if rows is None else rows.as_segment(n))
            else:
                parts.append(self._interpolated_rows(Q, poses, verts, lo, hi, parent, leaf, a,
                                                     env.shaping, reach, swept=K))
        t2 = time.perf_counter()
        tm["interpolated"] = tm.get("interpolated", 0.0) + t2 - t1
        if fallback is not None:
            parts.append(self._swept_penetration_rows(Q, poses, verts, fallback, d_hat))
        if self.settings.self_collision and len(self.robot.self_pairs):
            mid = self._all_rows(Qm, poses_m, verts_m, d_hat, reach, {}, env, self_only=True,
                                 box=(lo_m, hi_m))
            parts += [m.as_segment(n) for m in mid if m is not None]
        tm["segments"] = time.perf_counter() - t0
        return parts

    def _swept_penetration_rows(self, Q, poses, verts, pairs, d_hat):
        """Swept hulls that overlap a fixed object: their penetration depth, so the row stays
        continuous.

        The hull is never built: EPA (`epa_penetration_batch`) works on the support function of
        the two placements, all pairs in one compiled call. The gradient is split between the
        two waypoints by how many vertices of the contact feature each pose contributes, each
        part taken at the mean of that pose's feature vertices (`swept_split`, which counts
        each real vertex once).
        """
        t_idx, p_idx, o_idx = pairs
        R = t_idx.size
        nv = self.piece_nv[p_idx]
        K = verts.shape[2]
        S, cnt, cold = np.empty((R, 2 * K, 3)), np.empty(R, np.int64), np.empty((R, 3))
        gather_sets(verts, t_idx, p_idx, self.piece_nv, True, S, cnt, cold)  # real ones first
        if self.plane_normal is not None:
            dist, normal, point = self._planar_swept(S, nv, o_idx)
        else:
            pen, ok = epa_penetration_batch(S, self.object_vertices[o_idx], 2 * nv,
                                            self.object_nv[o_idx], rel_tol=self.settings.gjk_rel_tol)
            dist, normal, point = pen.distance, pen.normal, pen.point_a
            for m in np.flatnonzero(~ok):  # EPA failed (rounding): the hull and SAT, as before
                self.n_fallback += 1
                pts = S[m, : 2 * nv[m]]
                pm = sat_penetration(ConvexObject.from_points(pts), self.objects[o_idx[m]], np.eye(4))
                dist[m], normal[m], point[m] = pm.distance[0], pm.normal[0], pm.point_a[0]
        wt, pa_t, pa_u = np.empty(R), np.empty((R, 3)), np.empty((R, 3))
        if R:  # vertex 0 weighted by its padding copies, as the padded sets counted it
            swept_split(S, nv, K - nv + 1, normal, dist, wt, pa_t, pa_u)
        bodies = self.piece_body[p_idx]
        ga = self._grad(Q, poses, t_idx, bodies, pa_t, normal, wt)
        gb = self._grad(Q, poses, t_idx + 1, bodies, pa_u, normal, 1.0 - wt)
        return Contacts(t_idx, dist, np.full(R, d_hat), ga, np.full(R, FIXED), p_idx, o_idx, point, normal,
                        t_idx + 1, gb)

    def _planar_swept(self, S, nv, o_idx):
        """`planar_penetration` of swept hulls of a planar robot (one compiled call)."""
        pen = planar_penetration_batch(S, self.object_vertices[o_idx], self.plane_normal, 2 * nv,
                                       self.object_nv[o_idx])
        return pen.distance, pen.normal, pen.point_a

    def _split_rows(self, Q, poses, t_idx, p_idx, o_idx, dist, normal, idx, w, verts, kind, d_hat):
        """Rows of swept hulls: the witness point's weight on each pose splits the gradient.

        As in `_rows`, up to ``contact_vertices`` hull vertices within ``contact_band`` of the
        support plane get their own rows; each such vertex belongs to one pose, so its row
        touches one waypoint. ``idx`` (R, 4) index the swept vertex sets (vertex i of the piece
        at q_t is i, at q_{t+1} K + i), ``w`` are the witness weights on them.
        """
        if t_idx.size == 0:
            return None
        R = t_idx.size
        K = verts.shape[2]
        on_a = idx < K
        pts = verts[t_idx[:, None] + (~on_a), p_idx[:, None], np.where(on_a, idx, idx - K)]  # (R, 4, 3)
        wa = np.where(on_a, w, 0.0)
        wb = np.where(on_a, 0.0, w)
        sa, sb = wa.sum(axis=1), wb.sum(axis=1)
        pa = np.einsum("rk,rkj->rj", wa, pts) / np.maximum(sa, 1e-300)[:, None]
        pb = np.einsum("rk,rkj->rj", wb, pts) / np.maximum(sb, 1e-300)[:, None]
        bodies = self.piece_body[p_idx]
        ga = self._grad(Q, poses, t_idx, bodies, pa, normal, sa)
        gb = self._grad(Q, poses, t_idx + 1, bodies, pb, normal, sb)
        point = sa[:, None] * pa + sb[:, None] * pb
        thr_v = 0.0  # set by `query` (Environment.thresholds)
        out = [Contacts(t_idx, dist, np.full(R, thr_v), ga, np.full(R, kind), p_idx, o_idx, point, normal,
                        t_idx + 1, gb)]
        st = self.settings
        rr, vi, hs = self._support(verts, t_idx, p_idx, normal, point, 2 * st.contact_vertices,
                                   st.contact_band, swept=True)
        if rr.size:
            tw = t_idx[rr] + (vi >= K)  # each hull vertex belongs to one of the two poses
            v = verts[tw, p_idx[rr], vi % K]
            g = self._grad(Q, poses, tw, bodies[rr], v, normal[rr])
            out.append(Contacts(tw, dist[rr] + hs, np.full(rr.size, thr_v), g,
                                np.full(rr.size, kind), p_idx[rr], o_idx[rr], v, normal[rr]))
        return Contacts.concatenate(out, self.robot.n_dof)

    def _polytope_pairs(self, verts, poses, t_idx, p_idx, *, obj_idx=None, piece_b=None):
        """Signed distance of polytope pairs: GJK, then the penetration depth of overlapping ones.

        A is robot piece ``p_idx`` at waypoint ``t_idx`` (vertices ``verts`` (T, P, K, 3)); B is
        the world object ``obj_idx`` or the robot piece ``piece_b`` at the same waypoint. Vertex
        sets are read in place (`gjk_distance_indexed`), and every overlapping pair is measured
        in one compiled call (`epa_penetration_batch`: the SAT depth and witnesses; pairs where
        it fails go to `sat_penetration_batch` on the packed hulls).
        """
        if obj_idx is not None:
            vb, tb, pb_, nb = self.object_vertices[None], np.zeros_like(t_idx), obj_idx, self.object_nv
        else:
            vb, tb, pb_, nb = verts, t_idx, piece_b, self.piece_nv
        res, inter = gjk_distance_indexed(verts, t_idx, p_idx, self.piece_nv, vb, tb, pb_, nb,
                                          rel_tol=self.settings.gjk_rel_tol)
        dist, pa, normal, pb = res.distance, res.point_a, res.normal, res.point_b
        m = np.flatnonzero(inter)
        if m.size == 0:
            return dist, pa, normal, pb
        if self.plane_normal is not None:  # a planar robot: depth within its plane
            pen = planar_penetration_batch(verts[t_idx[m], p_idx[m]], vb[tb[m], pb_[m]],
                                           self.plane_normal, self.piece_nv[p_idx[m]], nb[pb_[m]])
            dist[m], pa[m], pb[m], normal[m] = pen.distance, pen.point_a, pen.point_b, pen.normal
            return dist, pa, normal, pb
        # EPA on the placed vertex sets (the SAT depth and witnesses, several times faster on
        # the robot's many-faced link hulls); SAT on the packed hulls where it fails.
        pen, ok = epa_penetration_batch(verts[t_idx[m], p_idx[m]], vb[tb[m], pb_[m]],
                                        self.piece_nv[p_idx[m]], nb[pb_[m]],
                                        rel_tol=self.settings.gjk_rel_tol)
        bad = m[~ok]
        if bad.size:
            self.n_fallback += bad.size
            Xa = poses[t_idx[bad], self.piece_body[p_idx[bad]]]
            if obj_idx is not None:  # world-frame obstacles
                sat = sat_penetration_batch(self.piece_table, p_idx[bad], Xa, self.object_table,
                                            obj_idx[bad], np.broadcast_to(np.eye(4), Xa.shape))
            else:  # a second robot piece (self-collision)
                Xb = poses[t_idx[bad], self.piece_body[piece_b[bad]]]
                sat = sat_penetration_batch(self.piece_table, p_idx[bad], Xa, self.piece_table,
                                            piece_b[bad], Xb)
            for f in ("distance", "point_a", "point_b", "normal"):
                getattr(pen, f)[~ok] = getattr(sat, f)
        dist[m], pa[m], pb[m], normal[m] = pen.distance, pen.point_a, pen.point_b, pen.normal
        return dist, pa, normal, pb

    def jacobian_rows(self, Q, poses, t_idx, bodies, points_w):
        """Translational Jacobians (R, 3, n) of world points fixed on bodies at waypoints t_idx.

        Analytic and vectorized (`RobotModel.point_jacobians_batch`) from the joint axes of Q,
        computed once per configuration batch; Drake's per-waypoint Jacobians otherwise.
        """
        R = t_idx.shape[0]
        if R == 0:
            return np.zeros((0, 3, self.robot.n_dof))
        cache = self._axes_cache
        if cache is None or cache[0].shape != Q.shape or not np.array_equal(cache[0], Q):
            cache = (Q.copy(), self.robot.joint_axes(Q) if hasattr(self.robot, "joint_axes") else None)
            self._axes_cache = cache
        if cache[1] is not None:
            return self.robot.point_jacobians_batch(cache[1], t_idx, bodies, points_w)
        J = np.zeros((R, 3, self.robot.n_dof))
        for t in np.unique(t_idx):
            rows = np.flatnonzero(t_idx == t)
            Xb = poses[t, bodies[rows]]
            pb = np.einsum("rji,rj->ri", Xb[:, :3, :3], points_w[rows] - Xb[:, :3, 3])
            J[rows] = self.robot.point_jacobians(Q[t], bodies[rows], pb)
        return J

    def _rows(self, Q, poses, t_idx, p_idx, o_idx, res, keep, kind, threshold, verts=None):
        """Rows of measured pairs, plus support-plane rows for near-parallel contacts.

        With ``verts`` (the placed piece vertices) and ``contact_vertices`` > 0, each pair also
        gets a row for each of up to that many other piece vertices within ``contact_band`` of
        the witness along the normal: ``n . (v - p_b) >= d_hat`` with gradient ``n^T J(v)``. At the
        current path such a row is never tighter than the distance itself, but when a flat face
        meets a face (a tool in a slot) the QP then sees which corner will become closest, instead
        of a kinked min that makes the SQP reject its steps.
        """
        dist, pa, normal = res[0][keep], res[1][keep], res[2][keep]
        if t_idx.size == 0:
            return None
        extra = None
        if verts is not None:
            st = self.settings
            r, vi, hs = self._support(verts, t_idx, p_idx, normal, pa, st.contact_vertices,
                                      st.contact_band)
            if r.size:
                extra = (r, verts[t_idx[r], p_idx[r], vi], dist[r] + hs)
        pts = pa if extra is None else np.concatenate([pa, extra[1]])
        rr = np.arange(t_idx.size) if extra is None else np.concatenate([np.arange(t_idx.size), extra[0]])
        grad = self._grad(Q, poses, t_idx[rr], self.piece_body[p_idx[rr]], pts, normal[rr])
        value = dist if extra is None else np.concatenate([dist, extra[2]])
        return Contacts(t_idx[rr], value, threshold[rr], grad, np.full(rr.size, kind), p_idx[rr], o_idx[rr],
                        pts, normal[rr])

    def _interpolated_rows(self, Q, poses, verts, lo, hi, parent, leaf, a, f, reach, swept=0,
                           tag="waypoint"):
        """Eq. (10) rows by Frank-Wolfe over each near piece; with ``swept`` = K the vertex sets are
        swept hulls (first K vertices at q_t, last K at q_{t+1}; ``lo``, ``hi`` their bounds) and
        the rows are segment rows."""
        v1, v2 = self.objects[parent], self.objects[leaf]
        ob = self.object_bounds
        b0, b1 = np.minimum(ob[parent, 0], ob[leaf, 0]), np.maximum(ob[parent, 1], ob[leaf, 1])
        near = np.all((lo <= b1 + reach) & (hi >= b0 - reach), axis=2)
        t_idx, p_idx = np.nonzero(near)
        if t_idx.size == 0:
            return None
        tau = self.settings.fw_smoothing
        # The vertex sets, real vertices first (a swept one: those at q_t, then at q_{t+1}).
        K = verts.shape[2] * (2 if swept else 1)
        vsets, counts = np.empty((t_idx.size, K, 3)), np.empty(t_idx.size, np.int64)
        cold = np.empty((t_idx.size, 3))
        gather_sets(verts, t_idx, p_idx, self.piece_nv, bool(swept), vsets, counts, cold)
        far = f.threshold(reach)
        # Warm start from the weights the same (waypoint, piece) pair ended with in the previous
        # query (SQP iterates move little), when the path has the same number of waypoints.
        key = (parent, leaf, swept, tag)
        x0 = np.zeros((t_idx.size, K))
        prev = self._fw_cache.get(key) if self.settings.fw_warm_start else None
        if prev is not None and prev[0].shape == near.shape and prev[1].shape[1] == K:
            table, lam_prev = prev
            j = table[t_idx, p_idx]
            hit = j >= 0
            x0[hit] = lam_prev[j[hit]]
        fw = frank_wolfe_interpolated(
            v1, v2, a, f, vsets, x0_weights=x0, gap_tol=self.settings.fw_gap_tol,
            max_iter=self.settings.fw_max_iter, stop_above=far, smoothing=tau, counts=counts,
            cold_start=cold)
        x, grad_x, lam, val = fw.x, fw.grad, fw.weights, fw.exact
        table = np.full(near.shape, -1, dtype=np.int64)
        table[t_idx, p_idx] = np.arange(t_idx.size)
        self._fw_cache[key] = (table, lam)
        # The value is the EXACT interpolated SDF at the minimiser found on the smoothed function
        # (an upper bound of the exact minimum, within about fw_smoothing of it); the gradient is
        # the smoothed one, which is consistent across neighbouring waypoints.
        thr = 0.0  # set by `query` (Environment.thresholds)
        keep = val <= far
        if not np.any(keep):
            return None
        if swept:  # each pose's share of the minimiser, and its point there
            n_all = t_idx.size
            sa, sb, pa, pb = np.empty(n_all), np.empty(n_all), np.empty((n_all, 3)), np.empty((n_all, 3))
            split_weights(vsets, lam, self.piece_nv[p_idx], sa, sb, pa, pb)
            sa, sb, pa, pb = sa[keep], sb[keep], pa[keep], pb[keep]
        t_idx, p_idx, x, val, grad_x = t_idx[keep], p_idx[keep], x[keep], val[keep], grad_x[keep]
        nrm = grad_x / np.maximum(np.linalg.norm(grad_x, axis=1, keepdims=True), 1e-300)
        R = t_idx.size
        bodies = self.piece_body[p_idx]
        if swept:
            ga = self._grad(Q, poses, t_idx, bodies, pa, grad_x, sa)
            gb = self._grad(Q, poses, t_idx + 1, bodies, pb, grad_x, sb)
            return Contacts(t_idx, val, np.full(R, thr), ga, np.full(R, INTERPOLATED), p_idx,
                            np.full(R, leaf), x, nrm, t_idx + 1, gb)
        grad = self._grad(Q, poses, t_idx, bodies, x, grad_x)
        return Contacts(t_idx, val, np.full(R, thr), grad, np.full(R, INTERPOLATED),
                        p_idx, np.full(R, leaf), x, nrm)

    def _self_rows(self, Q, poses, verts, d_hat, reach, lo=None, hi=None):
        pairs = self.robot.self_pairs
        if lo is None:
            lo, hi = _box(verts)
        i, j = pairs[:, 0], pairs[:, 1]
        near = np.all((lo[:, i] <= hi[:, j] + reach) & (hi[:, i] >= lo[:, j] - reach), axis=2)  # (T, K)
        t_idx, k_idx = np.nonzero(near)
        if t_idx.size == 0:
            return None
        pi, pj = i[k_idx], j[k_idx]
        dist, pa, normal, pb = self._polytope_pairs(verts, poses, t_idx, pi, piece_b=pj)
        keep = dist <= reach
        t_idx, pi, pj = t_idx[keep], pi[keep], pj[keep]
        if t_idx.size == 0:
            return None
        dist, pa, normal, pb = dist[keep], pa[keep], normal[keep], pb[keep]
        grad = (self._grad(Q, poses, t_idx, self.piece_body[pi], pa, normal)
                - self._grad(Q, poses, t_idx, self.piece_body[pj], pb, normal))
        return Contacts(t_idx, dist, np.full(t_idx.size, d_hat), grad, np.full(t_idx.size, SELF),
                        pi, pj, pa, normal)

    def clearance(self, Q, d_hat: float = 0.0, env: Environment | None = None) -> np.ndarray:
        """Minimum constraint slack (value - threshold) per waypoint, (T,); +inf where no pair is
        near. ``env`` default: every object fixed."""
        c = self.query(Q, d_hat, env=env)
        out = np.full(np.atleast_2d(Q).shape[0], np.inf)
        np.minimum.at(out, c.waypoint, c.value - c.threshold)
        return out

