"""Certified steps: the clearance at a checked state bounds how far the robot may move before
the next check, so a path needs far fewer checks than the dense 2 mm sampling, with the same
verdict.

The idea
--------
Let c be the clearance of a robot part at a checked state (its distance to an obstacle, or to
another part). If along the path no point of the part travels more than L (path length, not
displacement) before some later parameter u, the clearance stays at least ``c - L`` up to u.
A span [a, b] between two checked states is *certified* when every part's clearance provably
stays at least ``certify_clearance`` (m) all along it: each point of the span is covered from
one of its ends (``L_a(a, s) <= c_a - keep`` or ``L_b(s, b) <= c_b - keep``). Certified spans
are free of collision as continuous motions, so every dense sample in them is free too.

Spans that are not certified are split where the two ends' reaches leave a gap; a span whose
motion is within `FALLBACK_STEPS` dense steps and still not certified (near contact, or in
collision) is checked at exactly the dense check's samples there (`DenseCells`, bit for bit
the samples of `Validator.dense_samples`). Violations are taken from those dense samples only,
so a path is rejected exactly when a dense sample is in collision: the certified method accepts
and rejects the same paths as the dense method. The minimum clearances reported are the least
over the dense samples checked and the free states checked; since a certified span only keeps
its clearance above ``certify_clearance``, a few more states (`REFINE_BUDGET`) are checked where
cubic models of the pairs' distances between a span's ends dip to the least found
(`CertifiedSweep._refine_minima`).

Motion bounds (straight joint-space segments: the Franka, the holonomic car)
--------------------------------------------------------------------------
For a point p on a part, along segments with joint directions D_s (the path is q(u), linear in
each segment), its speed is ``|J_p(q(t)) D_s|``. With the Jacobian at the checked state q_a and
the second derivatives of p(q) bounded by ``H_jk >= |d2 p / dq_j dq_k|`` (the distance of p from
the deeper revolute axis of two related joints, 1 for a prismatic joint under a revolute one):

    L(a, u) <= sum_s l_s max_p |J_p(q_a) D_s|  +  1/2 dW^T H dW,

with l_s the length of segment s covered and dW the joint travel from a to u (`_kernels.reach`
solves this piecewise quadratic for the reach). Near the state (`WINDOW` segments each side) the
first-order rates are exact (per part, the largest over the corners of its geometries' boxes:
the speed is convex in p) and H uses the axis distances at the state grown by the travel;
beyond, the rates are ``sum_j |D_sj| r_j`` (joint levers at the state, the corners' largest
distances from the axes: an attached object is a part like a link) and H uses
configuration-independent chain bounds. For a pair reported by Drake the bound is *directional*: only the displacement along
Drake's witness normal n can close the gap, ``|n . J_p D_s|`` replaces ``|J_p D_s|``, and the
clearance is the separation of the two shapes along n computed here from their own support
functions (`_kernels.pair_certificates`): a lower bound on the distance whatever Drake's value.
A pair of robot parts moves relative to each other only by the joints that move one and not
the other: the same bounds over those joints alone (the rest moves both rigidly).

The car on arcs (nonholonomic): each body point turns about the arc's centre, so its path
length per step is exactly ``|dtheta| |p - c| + |slip|`` (`arc_motion`), summed over the steps.

What is assumed of Drake
------------------------
Certification queries use ``certify_max_distance`` (default 0.1 m); a pair it does not report
counts as HALF that far (5 cm): a pair closer than that would have to be over-estimated
two-fold to go unreported (Drake's narrow phase was measured within 0.5 % of the separation
along its own normal on MotionBenchMaker scenes up to 0.2 m; its failures far from contact are
over-estimates beyond the sum of the shapes' sizes). Reported pairs are verified (above), so a
wrong Drake distance can only shorten a step.

What it does not model (the dense method is used instead): joints other than revolute,
prismatic and planar, robot or obstacle shapes other than Box, Sphere, Cylinder and Convex
(`Unsupported`), and a single configuration. The tests check the bounds against sampled motion
(tests/test_validate_certified.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Convex as DrakeConvex
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Sphere as DrakeSphere
from pydrake.multibody.tree import JointIndex

from ccdrake.errors import ProblemError
from ccdrake.validation import _kernels as K
from ccdrake.validation.paths import _wrap

FALLBACK_STEPS = 3.0  # an uncertified span moving at most this many dense steps is checked densely
PROBE_STEPS = 32.0  # ... and one between two states in collision, unless it moves more
WINDOW = 1  # segments each side of a checked state with exact first-order rates and local radii
SPLIT_MARGIN = 0.05  # a split point stays this fraction of the span away from its ends
REFINE_BUDGET = 8  # checks per path that locate the least clearance between checked states
REFINE_ABS, REFINE_REL = 3e-4, 0.1  # ... where a span's model dips to within this of the least


class Unsupported(Exception):
    """The robot has a joint or shape the certified sweep does not model (use the dense one)."""


# ---------------------------------------------------------------------------- the model
class CertModel:
    """What the certified sweep needs of a `Validator`, built once per validator.

    coords : per position coordinate, the body carrying its axis frame, that frame's pose in the
        body, the axis in that frame and whether it is revolute (Drake revolute, prismatic and
        planar joints: x, y along the parent frame's axes, theta about its z).
    groups : the self-collision groups with geometry, each on one body; ``anc[g, j]``: coordinate
        j moves group g; ``down[j, k]``: coordinate k's axis moves with coordinate j.
    points : per robot geometry, points of its body frame whose hull holds it (hull vertices of a
        Convex, box corners, a sphere's or cylinder's bounding box), sorted by geometry and group.
    obstacles : per obstacle geometry, its support data (`_kernels.support`).
    """

    def __init__(self, V) -> None:
        from ccdrake.validation.checker import _geometry_points

        self.V = V
        sd = V.sd
        plant = sd.plant
        insp = sd.inspector()
        n = plant.num_positions()
        bodies = list(sd.bodies)
        names = [b.name() for b in bodies]

        def body_index(body) -> int:
            if body.name() not in names:
                bodies.append(body)
                names.append(body.name())
            return names.index(body.name())

        frame_body, X_BF, axis, rev, joint_of = [None] * n, [None] * n, [None] * n, [None] * n, [None] * n
        planar = False
        for i in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(i))
            if j.num_positions() == 0:
                continue
            k0, kind = j.position_start(), j.type_name()
            Xc = j.frame_on_child().GetFixedPoseInBodyFrame().GetAsMatrix4()
            Xp = j.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix4()
            cb, pb = body_index(j.child_body()), body_index(j.parent_body())
            if kind == "revolute":
                entries = [(cb, Xc, np.asarray(j.revolute_axis(), float), True)]
            elif kind == "prismatic":
                entries = [(cb, Xc, np.asarray(j.translation_axis(), float), False)]
            elif kind == "planar":
                planar = True
                entries = [(pb, Xp, np.array([1.0, 0, 0]), False),
                           (pb, Xp, np.array([0, 1.0, 0]), False),
                           (cb, Xc, np.array([0, 0, 1.0]), True)]
            else:
                raise Unsupported(f"joint {j.name()!r} of type {kind}")
            for d, e in enumerate(entries):
                frame_body[k0 + d], X_BF[k0 + d], axis[k0 + d], rev[k0 + d] = e
                joint_of[k0 + d] = j
        self.n = n
        self.planar = planar
        self.bodies = bodies
        self.frame_body = np.array(frame_body, dtype=np.int64)
        self.X_BF = np.array(X_BF, dtype=float).reshape(n, 4, 4)
        self.axis = np.array(axis, dtype=float).reshape(n, 3)
        self.rev = np.array(rev, dtype=np.bool_)
        # Groups, their bodies and points.
        self.groups = [g for g, ids in sd.group_geometries.items() if ids]
        self.gindex = {g: i for i, g in enumerate(self.groups)}
        G = len(self.groups)
        pts, pt_body, pt_group, geo_start, geo_end, g_start, g_end = [], [], [], [], [], [], []
        self.geo_of: dict = {}
        self.geo_group: list[int] = []
        count = 0
        for gi, g in enumerate(self.groups):
            b = body_index(plant.GetBodyByName(sd.group_body[g]))
            g_start.append(count)
            for gid in sd.group_geometries[g]:
                shape = insp.GetShape(gid)
                if not isinstance(shape, (DrakeBox, DrakeSphere, DrakeCylinder, DrakeConvex)):
                    raise Unsupported(f"robot geometry {type(shape).__name__}")
                P = _geometry_points(insp, gid)[0]
                self.geo_of[gid] = len(geo_start)
                self.geo_group.append(gi)
                geo_start.append(count)
                pts.append(P)
                pt_body += [b] * len(P)
                pt_group += [gi] * len(P)
                count += len(P)
                geo_end.append(count)
            g_end.append(count)
        self.pts = np.vstack(pts)
        self.pt_body = np.array(pt_body, dtype=np.int64)
        # Bounding points for the joint levers: each geometry's box in its body frame.
        rp, rb, rg = [], [], []
        for k in range(len(geo_start)):
            Pk = self.pts[geo_start[k]:geo_end[k]]
            lo, hi = Pk.min(axis=0), Pk.max(axis=0)
            rp.append(np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                                for z in (lo[2], hi[2])]))
            rb += [pt_body[geo_start[k]]] * 8
            rg += [pt_group[geo_start[k]]] * 8
        self.rpts = np.vstack(rp)
        self.rpt_body = np.array(rb, dtype=np.int64)
        self.rpt_group = np.array(rg, dtype=np.int64)
        self.rg_start = np.searchsorted(self.rpt_group, np.arange(G)).astype(np.int64)
        self.rg_end = np.searchsorted(self.rpt_group, np.arange(G), side="right").astype(np.int64)
        self.pt_group = np.array(pt_group, dtype=np.int64)
        self.geo_start = np.array(geo_start, dtype=np.int64)
        self.geo_end = np.array(geo_end, dtype=np.int64)
        self.g_start = np.array(g_start, dtype=np.int64)
        self.g_end = np.array(g_end, dtype=np.int64)
        self.geo_group = np.array(self.geo_group, dtype=np.int64)
        # Which coordinates move which group, and which axes move with which coordinate.
        moved = [{int(b) for b in plant.GetBodiesKinematicallyAffectedBy([joint_of[k].index()])}
                 for k in range(n)]
        self.anc = np.zeros((G, n), dtype=np.bool_)
        for gi, g in enumerate(self.groups):
            bidx = int(plant.GetBodyByName(sd.group_body[g]).index())
            self.anc[gi] = [bidx in moved[k] for k in range(n)]
        self.down = np.zeros((n, n), dtype=np.bool_)
        for j in range(n):
            for k in range(n):
                if joint_of[k].index() != joint_of[j].index():
                    self.down[j, k] = int(joint_of[k].parent_body().index()) in moved[j]
        depth = self.down.sum(axis=0)
        self.order = np.argsort(-depth, kind="stable").astype(np.int64)  # deepest first
        # Self-collision group pairs checked, and the coordinates that move one and not the other.
        pairs = sorted(
            tuple(sorted((self.gindex[a], self.gindex[b])))
            for a, b in (tuple(p) for p in V._checked)
            if a in self.gindex and b in self.gindex
        )
        self.pairs = np.array(pairs, dtype=np.int64).reshape(-1, 2)
        self.pindex = {p: i for i, p in enumerate(pairs)}
        A, B = self.pairs[:, 0], self.pairs[:, 1]
        self.mask_a = self.anc[A] & ~self.anc[B]
        self.mask_b = self.anc[B] & ~self.anc[A]
        # The distinct (group, coordinates) motions of the pairs' sides, -1 for none.
        combos: dict = {}
        self.pair_combo = np.full((len(pairs), 2), -1, dtype=np.int64)
        for i in range(len(pairs)):
            for side, (g, m) in enumerate(((A[i], self.mask_a[i]), (B[i], self.mask_b[i]))):
                if m.any():
                    self.pair_combo[i, side] = combos.setdefault((int(g), m.tobytes()),
                                                                 len(combos))
        self.combo_group = np.array([g for g, _ in combos], dtype=np.int64)
        self.combo_mask = np.array([np.frombuffer(m, dtype=np.bool_) for _, m in combos],
                                   dtype=np.bool_).reshape(-1, n)
        # Obstacles.
        kinds, Xs, pars, vs, ve, verts = [], [], [], [], [], [np.zeros((0, 3))]
        self.obs_of: dict = {}
        nv = 0
        for gid, is_robot in V._is_robot.items():
            if is_robot:
                continue
            shape = insp.GetShape(gid)
            par = np.zeros(3)
            if isinstance(shape, DrakeBox):
                kind = K.BOX
                par[:] = [shape.width() / 2, shape.depth() / 2, shape.height() / 2]
            elif isinstance(shape, DrakeSphere):
                kind, par[0] = K.SPHERE, shape.radius()
            elif isinstance(shape, DrakeCylinder):
                kind, par[0], par[1] = K.CYLINDER, shape.radius(), shape.length() / 2
            elif isinstance(shape, DrakeConvex):
                kind = K.CONVEX
                hull = shape.GetConvexHull()
                Vh = np.array([hull.vertex(i) for i in range(hull.num_vertices())]).reshape(-1, 3)
                verts.append(Vh * np.asarray(shape.scale3()))
            else:
                raise Unsupported(f"obstacle geometry {type(shape).__name__}")
            self.obs_of[gid] = len(kinds)
            kinds.append(kind)
            Xs.append(insp.GetPoseInFrame(gid).GetAsMatrix4())
            pars.append(par)
            vs.append(nv)
            nv += len(verts[-1]) if kind == K.CONVEX else 0
            ve.append(nv)
        self.ob_kind = np.array(kinds, dtype=np.int64)
        self.ob_X = np.array(Xs, dtype=float).reshape(-1, 4, 4)
        self.ob_par = np.array(pars, dtype=float).reshape(-1, 3)
        self.ob_vs = np.array(vs, dtype=np.int64)
        self.ob_ve = np.array(ve, dtype=np.int64)
        self.ob_verts = np.ascontiguousarray(np.vstack(verts), dtype=float)
        self._global(np.asarray(V.scene.start, dtype=float))

    def poses(self, q: np.ndarray) -> np.ndarray:
        """(B, 4, 4) poses of `bodies` at q (sets the validator's plant positions)."""
        plant, ctx = self.V.sd.plant, self.V.sd.plant_context
        plant.SetPositions(ctx, q)
        return np.array([plant.EvalBodyPoseInWorld(ctx, b).GetAsMatrix4() for b in self.bodies])

    def _global(self, q_ref: np.ndarray) -> None:
        """Configuration-independent bounds Rglob (G, n) of the distance of a group's points
        from each revolute axis: along the chain of coordinates from the axis to the group the
        distances between consecutive axis origins are fixed (revolute joints), so their sum
        plus the points' distance from the last origin bounds it; a prismatic coordinate in the
        chain makes it unbounded. Also the matching second-order matrices."""
        X = self.poses(q_ref)
        _, o, _, _ = K.state_kinematics(X, self.frame_body, self.X_BF, self.axis, self.rev,
                                        self.pts, self.pt_body, self.rpts, self.rpt_body,
                                        self.rpt_group, self.anc, len(self.groups))
        Pw = np.einsum("pij,pj->pi", X[self.pt_body, :3, :3], self.pts) + X[self.pt_body, :3, 3]
        depth = self.down.sum(axis=0)
        G, n = self.anc.shape
        R = np.zeros((G, n))
        for g in range(G):
            P = Pw[self.g_start[g]:self.g_end[g]]
            for k in range(n):
                if not (self.anc[g, k] and self.rev[k]):
                    continue
                chain = sorted((m for m in range(n) if self.anc[g, m] and (m == k or self.down[k, m])),
                               key=lambda m: depth[m])
                if not all(self.rev[m] for m in chain):
                    R[g, k] = np.inf
                    continue
                s = sum(float(np.linalg.norm(o[chain[i + 1]] - o[chain[i]]))
                        for i in range(len(chain) - 1))
                R[g, k] = s + float(np.linalg.norm(P - o[chain[-1]], axis=1).max())
        self.Rglob = R
        C = np.where(self.rev[None], R, 1.0) * self.anc
        self.C_glob = C
        self.H_glob = K.second_order(C, self.rev, self.down, self.anc, self.anc, True)
        self.Hcombo_glob = K.second_order(np.ascontiguousarray(C[self.combo_group]), self.rev,
                                          self.down, self.anc, self.combo_mask, True)


def cert_model(V) -> CertModel | None:
    """The validator's `CertModel`, built on first use; None when its robot is unsupported."""
    m = getattr(V, "_cert_model", False)
    if m is False:
        try:
            m = CertModel(V)
        except Unsupported:
            m = None
        V._cert_model = m
    return m


# ---------------------------------------------------------------------------- one sweep
@dataclass
class _State:
    """A checked state: its clearances (Drake's, for the report) and what certifies from it."""

    u: float
    clear: float  # least robot-obstacle distance reported (capped at max_distance)
    self_clear: float
    ok: bool  # no penetration and no part inside a non-convex solid
    beta: np.ndarray  # (E,) budgets: groups (far pairs), self pairs, reported pair keys
    rate: np.ndarray  # (E, T-1) first-order path-length rates per segment
    Hin: np.ndarray  # (E, n, n)
    Hout: np.ndarray
    key_geo: np.ndarray  # (K,) robot geometry of each directional entry
    key_ob: np.ndarray  # (K,) obstacle geometry
    key_n: np.ndarray  # (K, 3) the pair's normal (towards the robot)
    key_slope: np.ndarray  # (K, S) its separation's derivative along the window's segments
    self_geo: np.ndarray  # (Ks, 2) reported self pairs (robot geometries)
    self_sep: np.ndarray  # (Ks,)
    self_slope: np.ndarray  # (Ks, S)
    cum_group: np.ndarray  # (G, T) cumulative group rates (span sizes)
    s_lo: int
    s_hi: int
    slopes: tuple = ()  # per kind (obstacle, self): (distance, slope ahead, slope behind) / u
    fwd: tuple | None = None  # (limit, reach) cached
    bwd: tuple | None = None


class CertifiedSweep:
    """The certified check of one path (see the module docstring). ``run()`` returns the
    dense-style outcome of `Validator._contacts` plus counts."""

    def __init__(self, V, model: CertModel, P: np.ndarray, st, arcs: bool) -> None:
        from ccdrake.validation.checker import DenseCells

        self.V, self.M, self.P, self.st, self.arcs = V, model, P, st, arcs
        self.T = P.shape[0]
        self.keep = st.certify_clearance
        self.md_q = max(st.certify_max_distance, st.max_distance)
        self.far = 0.5 * st.certify_max_distance
        self.cells = DenseCells(V, P, st.step, st.max_checks)
        D = np.diff(P, axis=0)
        if arcs:
            self.rates_arc = self._arc_rates(P)
            self.D = np.zeros_like(D)
        else:
            self.rates_arc = np.zeros((len(model.groups), self.T - 1))
            self.D = np.ascontiguousarray(D)
        self.w = np.abs(self.D)
        self.Wc = np.vstack([np.zeros(P.shape[1]), np.cumsum(self.w, axis=0)])
        self.states: dict[float, _State] = {}
        self._least = [st.max_distance, st.max_distance]  # over the free states checked
        self._check_budget()

    # ------------------------------------------------------------------ path set-up
    def _check_budget(self) -> None:
        """Refuse a path whose dense check would need more than max_checks samples (estimated
        from above by the motion bounds at the configuration-independent radii)."""
        st = self.st
        if self.arcs:
            per = self.rates_arc.max(axis=0)
        else:
            C = self.M.C_glob  # (G, n)
            per = (self.w @ C.T).max(axis=1)
        est = float(np.ceil(per / (0.95 * st.step)).sum()) + 1
        if not math.isfinite(est) or est > st.max_checks:
            raise ProblemError(
                f"path needs about {est:.4g} checks at step {st.step} m, more than "
                f"max_checks={st.max_checks}"
            )

    def _arc_rates(self, P: np.ndarray) -> np.ndarray:
        """(G, T-1) exact bounds on the path length per step of every group's points along the
        car's arcs (see `arc_motion`): a rotation about the arc's centre plus a uniform slip."""
        M = self.M
        if np.any(M.pt_body != M.pt_body[0]):
            raise Unsupported("an arc-following robot with more than one body")
        X = np.array([M.poses(q)[M.pt_body[0]] for q in P])  # (T, 4, 4) car body poses
        pts = np.einsum("tij,pj->tpi", X[:, :3, :3], M.pts) + X[:, None, :3, 3]  # (T, P, 3)
        th0 = P[:-1, 2]
        dth = _wrap(P[1:, 2] - th0)
        phi = th0 + 0.5 * dth
        e_u = np.stack([np.cos(phi), np.sin(phi)], axis=1)
        e_n = np.stack([-np.sin(phi), np.cos(phi)], axis=1)
        d = P[1:, :2] - P[:-1, :2]
        lon = (d * e_u).sum(axis=1)
        slip = (d * e_n).sum(axis=1)
        lat = np.abs(slip)
        p0 = P[:-1, :2]
        end = p0 + lon[:, None] * e_u
        c, s = np.cos(dth), np.sin(dth)
        turning = np.abs(dth) >= 1e-9
        rates = np.empty((len(M.groups), self.T - 1))
        origin = np.empty(self.T - 1)  # speed of the car's reference point (x, y), per unit u
        arc = []  # per step: (dtheta, centre, slip velocity, straight velocity or None)
        for t in range(self.T - 1):
            q2 = pts[t, :, :2]
            if turning[t]:
                rp = np.array([c[t] * p0[t, 0] - s[t] * p0[t, 1], s[t] * p0[t, 0] + c[t] * p0[t, 1]])
                rhs = end[t] - rp
                a11, a12, a21, a22 = 1 - c[t], s[t], -s[t], 1 - c[t]
                det = a11 * a22 - a12 * a21
                cen = np.array([(a22 * rhs[0] - a12 * rhs[1]) / det,
                                (-a21 * rhs[0] + a11 * rhs[1]) / det])
                v = abs(dth[t]) * np.linalg.norm(q2 - cen, axis=1) + lat[t]
                origin[t] = abs(dth[t]) * float(np.linalg.norm(p0[t] - cen)) + lat[t]
                arc.append((dth[t], cen, slip[t] * e_n[t], None))
            else:
                v = abs(lon[t]) + lat[t] + abs(dth[t]) * np.linalg.norm(q2 - p0[t], axis=1)
                origin[t] = abs(lon[t]) + lat[t]
                arc.append((dth[t], None, None, lon[t] * e_u[t] + slip[t] * e_n[t]))
            for g in range(len(M.groups)):
                rates[g, t] = v[M.g_start[g]:M.g_end[g]].max()
        self.origin_rate = origin * (1 + 1e-9) + 1e-12
        self._arc = arc
        return rates * (1 + 1e-9) + 1e-12

    # ------------------------------------------------------------------ checking a state
    def _travel(self, u: float) -> np.ndarray:
        i = min(math.floor(u), self.T - 2)
        return self.Wc[i] + (u - i) * self.w[i]

    def check(self, u: float) -> _State:
        """Query the state at path parameter u (Drake distances up to ``md_q``) and build its
        certificates (`_kernels.build_state`)."""
        if u in self.states:
            return self.states[u]
        V, M, st = self.V, self.M, self.st
        P, T = self.P, self.T
        if self.arcs:
            q = K.arc_config(P, u)
        else:
            i = min(math.floor(u), T - 2)
            q = P[i] + (u - i) * (P[i + 1] - P[i])
        X = M.poses(q)
        pairs = V.sd.query_object().ComputeSignedDistancePairwiseClosestPoints(self.md_q)
        clear, self_clear, ok = st.max_distance, st.max_distance, True
        ga, gb, ob, nrm, dist = [], [], [], [], []
        is_robot, geo_of, obs_of = V._is_robot, M.geo_of, M.obs_of
        near = [None, None]  # the closest obstacle pair and self pair
        for p in pairs:
            d = p.distance
            a, b = p.id_A, p.id_B
            ra, rb = is_robot[a], is_robot[b]
            k = 1 if ra and rb else 0
            if near[k] is None or d < near[k].distance:
                near[k] = p
            if ra and rb:
                self_clear = min(self_clear, d)
                ga.append(geo_of[a])
                gb.append(geo_of[b])
                ob.append(-1)
                nrm.append(p.nhat_BA_W)
            elif ra:
                clear = min(clear, d)
                ga.append(geo_of[a])
                gb.append(-1)
                ob.append(obs_of[b])
                nrm.append(p.nhat_BA_W)
            else:  # the normal points from B to A: flip it to point at the robot
                clear = min(clear, d)
                ga.append(geo_of[b])
                gb.append(-1)
                ob.append(obs_of[a])
                nrm.append(-np.asarray(p.nhat_BA_W))
            dist.append(d)
            if d < 0:
                ok = False
        if ok and V._solids and V._inside(X[None, :len(V.sd.bodies)]):
            ok = False
        K_ = len(ga)
        out = K.build_state(
            u, X, ok, np.array(ga, np.int64), np.array(gb, np.int64), np.array(ob, np.int64),
            np.array(nrm, dtype=float).reshape(K_, 3), np.array(dist, dtype=float),
            M.frame_body, M.X_BF, M.axis, M.rev, M.order, M.down, M.anc, M.Rglob, M.H_glob,
            M.pts, M.pt_body, M.rpts, M.rpt_body, M.rpt_group, M.geo_start, M.geo_end,
            M.geo_group, M.rg_start, M.rg_end, M.pairs, M.mask_a, M.mask_b, M.combo_group, M.combo_mask,
            M.pair_combo, M.Hcombo_glob, M.ob_kind, M.ob_X, M.ob_par,
            M.ob_vs, M.ob_ve, M.ob_verts, self.D, self.w, self.Wc, self.arcs, self.rates_arc,
            self.far, self.keep, WINDOW)
        (beta, rate, Hin, Hout, key_geo, key_ob, key_n, key_slope, self_geo, self_sep, self_slope,
         cum, s_lo, s_hi, ax, og) = out
        s = _State(u, float(clear), float(self_clear), ok, beta, rate, Hin, Hout, key_geo,
                   key_ob, key_n, key_slope, self_geo, self_sep, self_slope, cum, int(s_lo),
                   int(s_hi))
        if ok and self.arcs:  # (the car's steps are arcs: slopes of its closest pairs here)
            s.slopes = tuple(self._slopes(u, p, ax, og) for p in near)
        self.states[u] = s
        if ok:
            self._least[0] = min(self._least[0], s.clear)
            self._least[1] = min(self._least[1], s.self_clear)
        return s

    def _reach(self, s: _State, limit: float) -> np.ndarray:
        """(E,) reach of every entry of state s towards limit (cached; spans only shrink)."""
        fwd = limit >= s.u
        cached = s.fwd if fwd else s.bwd
        if cached is not None and (cached[0] >= limit if fwd else cached[0] <= limit):
            return np.minimum(cached[1], limit) if fwd else np.maximum(cached[1], limit)
        out, _ = K.reach(s.u, limit, s.rate, s.Hin, s.Hout, s.s_lo, s.s_hi, self.w, s.beta)
        if fwd:
            s.fwd = (limit, out)
        else:
            s.bwd = (limit, out)
        return out

    def _size(self, s: _State, b: float) -> float:
        """First-order motion bound of the fastest group from state s to b, m."""
        def cum(x):
            i = min(math.floor(x), self.T - 2)
            return s.cum_group[:, i] + (x - i) * (s.cum_group[:, i + 1] - s.cum_group[:, i])
        return float(np.abs(cum(b) - cum(s.u)).max())

    # ------------------------------------------------------------------ the walk
    def run(self):
        """Certify the path span by span, check the dense samples of the spans left over, and
        locate the least clearance between checked states (`_refine_minima`).
        Returns the dense samples checked (sorted u) and their outcome as
        `Validator._contacts` gives it: (clear, self_clear, first violation, number of
        violating samples)."""
        T = self.T
        self.certified: list = []
        self.fallback: list = []
        self._dense_u: list = []
        self._dense_out = [self.st.max_distance, self.st.max_distance, None, 0]
        stack = [(self.check(0.0).u, self.check(float(T - 1)).u)]
        self._check_dense(self._walk(stack))
        self._refine_minima()
        u = np.unique(np.concatenate(self._dense_u)) if self._dense_u else np.zeros(0)
        return u, *self._dense_out

    def _walk(self, stack: list) -> list:
        """Split spans until each is certified or small enough for the dense samples; returns
        the spans left to the dense samples."""
        st, M = self.st, self.M
        G, Np = len(M.groups), len(M.pairs)
        fallback = []
        while stack:
            a, b = stack.pop()
            sa, sb = self.states[a], self.states[b]
            ok, lo, hi = K.cover(G, Np, self._reach(sa, b), self._reach(sb, a), sa.key_geo,
                                 sa.key_ob, sb.key_geo, sb.key_ob, M.geo_group)
            if ok:
                self.certified.append((a, b))
                continue
            size = self._size(sa, b)
            if size <= FALLBACK_STEPS * st.step or (
                    not (sa.ok or sb.ok) and size <= PROBE_STEPS * st.step):
                fallback.append((a, b))  # near contact, or in collision: the dense samples
                continue
            if sa.ok and sb.ok:
                m = 0.5 * (lo + hi)  # the middle of the widest gap
            elif sa.ok:
                m = lo  # advance from the free end as far as it certifies
            elif sb.ok:
                m = hi
            else:
                m = 0.5 * (a + b)
            m = min(max(m, a + SPLIT_MARGIN * (b - a)), b - SPLIT_MARGIN * (b - a))
            self.check(m)
            stack.append((m, b))
            stack.append((a, m))
        self.fallback += fallback
        return fallback

    def _check_dense(self, spans: list) -> None:
        """Check the dense samples of spans (those not checked yet), as the dense method does."""
        if not spans:
            return
        V, st = self.V, self.st
        u = self.cells.samples(spans)
        if self._dense_u:
            u = np.setdiff1d(u, np.concatenate(self._dense_u))
        if not u.size:
            return
        Q = V._interp(self.P, u)
        poses = self.cells.poses(u) if V._solids else None
        denom = max(self.T - 1, 1)
        clear, self_clear, first, bad = V._contacts(Q, u, poses, denom, self.T, st)
        out = self._dense_out
        out[0], out[1] = min(out[0], clear), min(out[1], self_clear)
        if first is not None and (out[2] is None or first.path_fraction < out[2].path_fraction):
            out[2] = first
        out[3] += len(bad)
        self._dense_u.append(u)

    def min_clearances(self) -> tuple[float, float]:
        """Least robot-obstacle and self clearances over the dense samples checked, the states
        checked in free space (true clearances of the path, capped at max_distance)."""
        return (min(self._dense_out[0], self._least[0]),
                min(self._dense_out[1], self._least[1]))

    def _velocity(self, u: float, gid, p_W: np.ndarray, ax, og, fwd: bool):
        """Velocity (3,) per unit u of the world point p_W fixed on robot geometry gid, along
        the path at u, ahead (fwd) or behind; None at an end of the path."""
        M, T = self.M, self.T
        s = min(math.floor(u), T - 2)
        if not fwd and u <= s:  # at a waypoint: the segment before it
            s -= 1
        if s < 0:
            return None
        if self.arcs:
            dth, cen, vslip, straight = self._arc[s]
            if straight is not None:
                return np.r_[straight, 0.0]
            r = p_W[:2] - cen
            return np.r_[dth * -r[1] + vslip[0], dth * r[0] + vslip[1], 0.0]
        g = int(M.geo_group[M.geo_of[gid]])
        d = self.D[s] * M.anc[g]
        om = (d[M.rev, None] * ax[M.rev]).sum(axis=0)
        v0 = -(d[M.rev, None] * np.cross(ax[M.rev], og[M.rev])).sum(axis=0) + (
            d[~M.rev, None] * ax[~M.rev]).sum(axis=0)
        return np.cross(om, p_W) + v0

    def _slopes(self, u: float, p, ax, og) -> tuple | None:
        """(distance, its derivative along the path ahead, behind) per unit u of a reported
        pair at u, from its witness points (the distance of separated convex shapes changes
        at the normal speed of the witness points); None without a pair."""
        if p is None or not p.distance > 0:
            return None
        V = self.V
        qo = V.sd.query_object()
        n = np.asarray(p.nhat_BA_W)
        pa = qo.GetPoseInWorld(p.id_A).multiply(p.p_ACa)
        pb = qo.GetPoseInWorld(p.id_B).multiply(p.p_BCb)
        out = [float(p.distance)]
        for fwd in (True, False):
            va = self._velocity(u, p.id_A, pa, ax, og, fwd) if V._is_robot[p.id_A] else 0.0
            vb = self._velocity(u, p.id_B, pb, ax, og, fwd) if V._is_robot[p.id_B] else 0.0
            out.append(None if va is None or vb is None else float(n @ (va - vb)))
        return tuple(out)

    def _refine_minima(self) -> None:
        """Between checked states the clearance may dip below both (a certified step only
        keeps it above ``certify_clearance``). Each certified span gets a cubic model of the
        clearance (robot-obstacle, and self) from the distances and slopes of the closest
        pairs at its ends (`_slopes`); the spans whose model dips to near the least clearance
        found (`REFINE_ABS`, `REFINE_REL`: the models are rough) are checked at the model's
        minimum, lowest first, each span before the parts of any, splitting them, at most
        `REFINE_BUDGET` checks per path, so that the reported minimum is the path's."""
        import heapq

        st = self.st
        budget = REFINE_BUDGET
        for kind in (0, 1):
            heap = []  # (round, predicted value, span, where): each span once before its parts
            for a, b in self.certified:
                pred = self._predict(a, b, kind)
                if pred is not None:
                    heapq.heappush(heap, (0, pred[0], a, b, pred[1]))
            while heap and budget > 0:
                level, pred, a, b, m = heapq.heappop(heap)
                least = self.min_clearances()[kind]
                near = REFINE_ABS + REFINE_REL * least if level == 0 else -REFINE_ABS * 0.1
                if pred >= least + near or pred >= st.max_distance:
                    continue  # (the parts of a checked span: only a clear new minimum)
                self.check(m)
                budget -= 1
                self.certified.remove((a, b))
                self.certified += [(a, m), (m, b)]
                for x, y in ((a, m), (m, b)):
                    if self._size(self.states[x], y) <= 2 * st.step:
                        continue  # resolved to the dense samples' scale
                    pr = self._predict(x, y, kind)
                    if pr is not None:
                        heapq.heappush(heap, (level + 1, pr[0], x, y, pr[1]))

    def _predict(self, a: float, b: float, kind: int):
        """(least value, where) of the cubics through the distances and slopes at the ends of a
        certified span (every pair reported at both ends, from its verified separation and the
        slope of its supporting points; the car: its closest pairs, from Drake's witnesses),
        or None without a dip below the ends."""
        sa, sb = self.states[a], self.states[b]
        L = b - a
        if self.arcs:
            if not (sa.slopes and sb.slopes) or sa.slopes[kind] is None or \
                    sb.slopes[kind] is None or sa.slopes[kind][1] is None or \
                    sb.slopes[kind][2] is None:
                return None
            ka = kb = np.zeros((1, 2), np.int64)
            c, t = K.predict_dip(L, ka, np.array([sa.slopes[kind][0]]),
                                 np.array([sa.slopes[kind][1]]), kb,
                                 np.array([sb.slopes[kind][0]]), np.array([sb.slopes[kind][2]]))
        else:
            fa = min(math.floor(a), self.T - 2) - sa.s_lo  # the segment ahead of a
            fb = min(math.floor(b), self.T - 2)
            fb = (fb - 1 if b <= fb else fb) - sb.s_lo  # the segment behind b
            if not (0 <= fa < sa.key_slope.shape[1] and 0 <= fb < sb.key_slope.shape[1]):
                return None
            if kind == 0:
                G, Np = len(self.M.groups), len(self.M.pairs)
                c, t = K.predict_dip(
                    L, np.stack([sa.key_geo, sa.key_ob], axis=1), sa.beta[G + Np:] + self.keep,
                    sa.key_slope[:, fa].copy(), np.stack([sb.key_geo, sb.key_ob], axis=1),
                    sb.beta[G + Np:] + self.keep, sb.key_slope[:, fb].copy())
            else:
                c, t = K.predict_dip(L, sa.self_geo, sa.self_sep, sa.self_slope[:, fa].copy(),
                                     sb.self_geo, sb.self_sep, sb.self_slope[:, fb].copy())
        if not math.isfinite(c):
            return None
        return float(c), a + float(t) * L

    def arc_limit_samples(self, lower: np.ndarray, upper: np.ndarray, tol: float) -> np.ndarray:
        """Dense sample parameters where the car's joint limits must be checked: along arcs the
        position may leave the box of the waypoints, so the dense check tests every sample. A
        coarse interval whose positions provably stay within the limits (the excess at its ends
        plus its length times the largest speed of x, y or theta, halved) needs none; the others
        get their dense samples."""
        from ccdrake.validation.paths import _limit_excess

        P, T = self.P, self.T
        cus = [self.cells._coarse(i) for i in range(T - 1)]
        seg = np.concatenate([np.full(c.size - 1, i) for i, c in enumerate(cus)])
        lo = np.concatenate([c[:-1] for c in cus])
        hi = np.concatenate([c[1:] for c in cus])
        ends = np.unique(np.concatenate([lo, hi]))
        exc = _limit_excess(self.V._interp(P, ends), lower, upper)
        e_lo, e_hi = exc[np.searchsorted(ends, lo)], exc[np.searchsorted(ends, hi)]
        dth = np.abs(_wrap(P[1:, 2] - P[:-1, 2]))
        speed = np.stack([self.origin_rate, self.origin_rate, dth], axis=1)[seg]
        bound = np.maximum(e_lo, e_hi) + 0.5 * (hi - lo)[:, None] * speed
        bad = np.flatnonzero((bound > tol).any(axis=1))
        out = list(zip(lo[bad], hi[bad]))
        return self.cells.samples(out)
