"""The `Validator`: a scene built once in a Drake diagram, checked densely (see the package
docstring, `ccdrake.validation`)."""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Convex as DrakeConvex
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import ProximityProperties
from pydrake.geometry import Sphere as DrakeSphere

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.robots import RobotModel, build_robot
from ccdrake.robots.attached import attached_group
from ccdrake.robots.model import rigid
from ccdrake.robots.shapes import SolidMesh, drake_shapes, winding_inside
from ccdrake.validation.paths import _as_path, _car_kinematics, _interp, _limit_excess, arc_motion
from ccdrake.validation.results import (
    Contact,
    EndCheck,
    StateCheck,
    Validation,
    ValidationSettings,
    Violation,
    _settings,
)

log = logging.getLogger(__name__)

CHORD_SAFETY = 0.95  # corners may move this fraction of ``step`` between samples (arc > chord)
_MAX_REFINE = 40
COARSE_JOINT_STEP = 0.5  # rad (or m): joint motion per interval of the coarse sampling grid

# ---------------------------------------------------------------------------- the checker
@dataclass(eq=False)
class _Solid:
    solid: SolidMesh
    body: int  # -1 for the world
    X_FO: np.ndarray  # mesh frame in its body (or world) frame
    owner: str  # obstacle id or attached group
    lo: np.ndarray = field(init=False)
    hi: np.ndarray = field(init=False)
    tris: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.lo = self.solid.vertices.min(axis=0)
        self.hi = self.solid.vertices.max(axis=0)
        self.tris = self.solid.triangles


class Validator:
    """A scene built once in a Drake diagram (robot, attached object, obstacles), checked often."""

    def __init__(self, scene, robot: RobotModel | None = None) -> None:
        self.scene = scene
        self.robot = robot if robot is not None else build_robot(scene)
        if self.robot.n_dof != scene.n_dof:
            raise ProblemError(
                f"robot has {self.robot.n_dof} positions but the scene's {scene.robot} "
                f"needs {scene.n_dof}"
            )
        self._obstacle_geoms: dict[str, list] = {}
        self._solids: list[_Solid] = []
        self._obstacle_probes: list[tuple[str, np.ndarray]] = []
        self.sd = self.robot.build_diagram(extra=self._register_obstacles)
        sd = self.sd
        inspector = sd.query_object().inspector()
        self._label: dict = {}
        self._is_robot: dict = {}
        for group, ids in sd.group_geometries.items():
            for gid in ids:
                self._label[gid] = group
                self._is_robot[gid] = True
        for ob, ids in self._obstacle_geoms.items():
            for gid in ids:
                self._label[gid] = ob
                self._is_robot[gid] = False
        # Per body: bounding-box corners (body frame) of all its collision geometry; probes.
        body_of_group = sd.group_body
        B = len(self.robot.bodies)
        pts: list[list[np.ndarray]] = [[] for _ in range(B)]
        probes: list[tuple[str, int, np.ndarray]] = []
        for group, ids in sd.group_geometries.items():
            b = self.robot.body_index(body_of_group[group])
            for gid in ids:
                P, probe = _geometry_points(inspector, gid)
                pts[b].append(P)
                probes.append((group, b, probe))
        corners = np.zeros((B, 8, 3))
        for b in range(B):
            if pts[b]:
                allp = np.vstack(pts[b])
                lo, hi = allp.min(axis=0), allp.max(axis=0)
                corners[b] = np.array(
                    [
                        [x, y, z]
                        for x in (lo[0], hi[0])
                        for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])
                    ]
                )
        self._corners = corners
        self._probe_group = [p[0] for p in probes]
        self._probe_body = np.array([p[1] for p in probes], dtype=np.int64)
        self._probe_pt = np.array([p[2] for p in probes]).reshape(-1, 3)
        self._checked = self.robot.checked_group_pairs
        att = getattr(scene, "attached", None)
        if att is not None:
            shapes = drake_shapes(att.shape, attached_group(att), resolve=scene.resolve)
            if shapes.solid is not None:
                self._solids.append(
                    _Solid(
                        shapes.solid,
                        self.robot.body_index(att.link),
                        np.asarray(att.pose),
                        attached_group(att),
                    )
                )
        self._limit_names = list(self.robot.joint_names)
        # A nonholonomic car: (R, reverse); samples follow arcs (see `arc_motion`).
        self._car = (
            (float(scene.turning_radius), bool(scene.reverse))
            if getattr(scene, "robot", None) == "car"
            and getattr(scene, "turning_radius", None) is not None
            else None
        )
        self._interp = arc_motion if self._car is not None else _interp

    # ------------------------------------------------------------------ building
    def _register_obstacles(self, plant, scene_graph) -> None:
        world = plant.world_body()
        for ob in self.scene.obstacles:
            shapes = drake_shapes(ob.shape, ob.id, resolve=self.scene.resolve)
            ids = []
            for piece in shapes.pieces:
                X = ob.pose @ piece.X_OG
                ids.append(
                    plant.RegisterCollisionGeometry(
                        world,
                        rigid(X),
                        piece.shape,
                        f"obstacle:{piece.name}",
                        ProximityProperties(),
                    )
                )
                if shapes.solid is None:
                    self._obstacle_probes.append((ob.id, X[:3, :3] @ piece.probe + X[:3, 3]))
            if shapes.visual is not None:
                plant.RegisterVisualGeometry(
                    world,
                    rigid(ob.pose),
                    shapes.visual,
                    f"obstacle_visual:{ob.id}",
                    np.array([0.6, 0.6, 0.6, 0.6]),
                )
            self._obstacle_geoms[ob.id] = ids
            if shapes.solid is not None:
                self._solids.append(_Solid(shapes.solid, -1, np.asarray(ob.pose), ob.id))

    # ------------------------------------------------------------------ kinematics
    def _poses(self, Q: np.ndarray) -> np.ndarray:
        sd = self.sd
        out = np.empty((Q.shape[0], len(sd.bodies), 4, 4))
        plant, ctx = sd.plant, sd.plant_context
        for t in range(Q.shape[0]):
            plant.SetPositions(ctx, Q[t])
            for b, body in enumerate(sd.bodies):
                out[t, b] = plant.EvalBodyPoseInWorld(ctx, body).GetAsMatrix4()
        return out

    def _corner_world(self, poses: np.ndarray) -> np.ndarray:
        return _corner_world(poses, self._corners)

    def dense_samples(self, path: np.ndarray, step: float, max_checks: int = 2_000_000):
        """Path parameters u in [0, T-1] (waypoint i at u = i) such that no robot point moves
        more than ``CHORD_SAFETY * step`` between consecutive samples; also the configurations
        (S, n) and body poses (S, B, 4, 4) there. Segments are straight in joint space, or arcs
        for a nonholonomic car (`arc_motion`)."""
        T = path.shape[0]
        if T == 1:
            u = np.zeros(1)
            return u, path.copy(), self._poses(path)
        h = CHORD_SAFETY * step
        m = coarse_counts(path, max_checks)
        u = np.concatenate(
            [i + np.arange(m[i]) / m[i] for i in range(T - 1)] + [np.array([T - 1.0])]
        )
        Q = self._interp(path, u)
        poses = self._poses(Q)
        W = self._corner_world(poses)
        # First pass: subdivide each coarse interval uniformly by its chord estimate.
        d = _chords(W[:-1], W[1:])
        n = np.maximum(1, np.ceil(d / h).astype(np.int64))
        if int(n.sum()) + 1 > max_checks:
            raise ProblemError(
                f"path needs about {int(n.sum())} checks at step {step} m, more than "
                f"max_checks={max_checks}"
            )
        extra = [
            u[k] + (u[k + 1] - u[k]) * np.arange(1, n[k]) / n[k] for k in np.flatnonzero(n > 1)
        ]
        if extra:
            new_u = np.concatenate(extra)
            u, Q, poses, W = self._merge(path, u, Q, poses, W, new_u)
        # Then bisect every interval still too long, until none is.
        for _ in range(_MAX_REFINE):
            d = _chords(W[:-1], W[1:])
            bad = np.flatnonzero(d > h)
            if bad.size == 0:
                break
            if u.size + bad.size > max_checks:
                raise ProblemError(
                    f"path needs more than max_checks={max_checks} checks at step {step} m"
                )
            u, Q, poses, W = self._merge(path, u, Q, poses, W, 0.5 * (u[bad] + u[bad + 1]))
        else:  # pragma: no cover - bisection halves chords; 40 rounds cannot fail for a finite path
            raise ProblemError("dense sampling did not converge")
        return u, Q, poses

    def _merge(self, path, u, Q, poses, W, new_u):
        Qn = self._interp(path, new_u)
        Pn = self._poses(Qn)
        Wn = self._corner_world(Pn)
        uu = np.concatenate([u, new_u])
        order = np.argsort(uu, kind="stable")
        return (
            uu[order],
            np.concatenate([Q, Qn])[order],
            np.concatenate([poses, Pn])[order],
            np.concatenate([W, Wn])[order],
        )

    # ------------------------------------------------------------------ queries
    def _pairs(self, q: np.ndarray, max_distance: float):
        """Signed distance pairs at q: list of (is_self, label_a, label_b, distance)."""
        sd = self.sd
        sd.plant.SetPositions(sd.plant_context, q)
        out = []
        for p in sd.query_object().ComputeSignedDistancePairwiseClosestPoints(max_distance):
            a, b = p.id_A, p.id_B
            ra, rb = self._is_robot[a], self._is_robot[b]
            la, lb = self._label[a], self._label[b]
            if ra and rb:
                out.append((True, la, lb, p.distance))
            elif ra:
                out.append((False, la, lb, p.distance))
            else:
                out.append((False, lb, la, p.distance))
        return out

    def _inside(self, poses: np.ndarray) -> list[tuple[int, str, str, str]]:
        """(sample index, kind, inner part, solid owner) for probe points found inside
        non-convex solids (obstacle meshes, or an attached mesh)."""
        hits: list[tuple[int, str, str, str]] = []
        if not self._solids:
            return hits
        S = poses.shape[0]
        X = poses[:, self._probe_body]  # (S, P, 4, 4)
        R, t = X[:, :, :3, :3], X[:, :, :3, 3]
        robot_w = np.einsum("spij,pj->spi", R, self._probe_pt) + t  # (S, P, 3)
        for sol in self._solids:
            if sol.body < 0:  # an obstacle: every robot part (and the attached object) is probed
                X_WO = np.broadcast_to(sol.X_FO, (S, 4, 4))
                cols = [j for j, g in enumerate(self._probe_group) if g != sol.owner]
                pts = [robot_w[:, j] for j in cols]
                labels = [("collision", self._probe_group[j]) for j in cols]
            else:  # the attached object: robot parts it is checked against, and the obstacles
                X_WO = poses[:, sol.body] @ sol.X_FO
                cols = [
                    j
                    for j, g in enumerate(self._probe_group)
                    if frozenset((g, sol.owner)) in self._checked
                ]
                pts = [robot_w[:, j] for j in cols] + [
                    np.broadcast_to(pw, (S, 3)) for _, pw in self._obstacle_probes
                ]
                labels = [("self_collision", self._probe_group[j]) for j in cols]
                labels += [("collision", ob) for ob, _ in self._obstacle_probes]
            if not pts:
                continue
            Pw = np.stack(pts, axis=1)  # (S, k, 3)
            Rt = np.swapaxes(X_WO[:, :3, :3], 1, 2)
            Po = np.einsum("sij,skj->ski", Rt, Pw - X_WO[:, None, :3, 3])
            si, ki = np.nonzero(np.all((Po >= sol.lo) & (Po <= sol.hi), axis=2))
            if si.size:
                inside = winding_inside(Po[si, ki], sol.tris)
                for s_, k_ in zip(si[inside].tolist(), ki[inside].tolist()):
                    hits.append((s_, labels[k_][0], labels[k_][1], sol.owner))
        return hits

    def check_state(self, q, settings: ValidationSettings | None = None) -> StateCheck:
        """Contacts (touching or penetrating pairs), clearances and limit excesses at one q."""
        st = _settings(settings)
        q = self.robot._q(q)
        contacts = []
        clear, self_clear = st.max_distance, st.max_distance
        for is_self, la, lb, dist in self._pairs(q, st.max_distance):
            if is_self:
                self_clear = min(self_clear, dist)
            else:
                clear = min(clear, dist)
            if dist <= 0.0:
                contacts.append(
                    Contact("self_collision" if is_self else "collision", (la, lb), float(dist))
                )
        for _, kind, inner, owner in self._inside(self._poses(q[None, :])):
            contacts.append(Contact(kind, (inner, owner), math.nan))
        lim = _limit_excess(q[None, :], self.robot.lower, self.robot.upper)[0]
        limits = tuple(
            (self._limit_names[j], float(lim[j])) for j in np.flatnonzero(lim > st.joint_tolerance)
        )
        bad = any(
            c.distance < -st.contact_tolerance or math.isnan(c.distance) for c in contacts
        ) or bool(limits)
        contacts.sort(key=lambda c: -c.depth if math.isfinite(c.depth) else -math.inf)
        return StateCheck(not bad, tuple(contacts), float(clear), float(self_clear), limits)

    def validate(self, path, settings: ValidationSettings | None = None, *,
                 check_ends: bool = True) -> Validation:
        """See `validate`."""
        st = _settings(settings)
        if not isinstance(check_ends, (bool, np.bool_)):
            raise SettingsError(f"validate: check_ends must be True or False; got {check_ends!r}")
        t0 = time.perf_counter()
        P = _as_path(path, self.robot.n_dof)
        T = P.shape[0]
        denom = max(T - 1, 1)
        violations: list[Violation] = []
        n_viol = 0
        # Joint limits at the waypoints.
        exc = _limit_excess(P, self.robot.lower, self.robot.upper)
        over = exc > st.joint_tolerance
        if over.any():
            n_viol += int(over.any(axis=1).sum())
            i = int(np.flatnonzero(over.any(axis=1))[0])
            j = int(np.argmax(exc[i]))
            violations.append(
                Violation(
                    "joint_limit",
                    i / denom,
                    i,
                    (self._limit_names[j],),
                    float(exc[i, j]),
                    P[i].copy(),
                )
            )
        max_slip = max_ratio = None
        if self._car is not None and T > 1:
            kin_violations, max_slip, max_ratio = _car_kinematics(P, *self._car, st)
            n_viol += len(kin_violations)
            violations += kin_violations[:1]
        sweep = self._certified_sweep(P, st)
        if sweep is None:
            u, Q, poses = self.dense_samples(P, st.step, st.max_checks)
            Ql, ul = Q, u
        else:  # the dense samples only where no step was certified
            u, *dense_out = sweep.run()
            Q = self._interp(P, u)
            ul = (sweep.arc_limit_samples(self.robot.lower, self.robot.upper, st.joint_tolerance)
                  if self._car is not None else np.zeros(0))
            Ql = self._interp(P, ul)
        if self._car is not None and ul.size:  # arcs may leave the waypoints' box
            exc = _limit_excess(Ql, self.robot.lower, self.robot.upper)
            over = np.flatnonzero((exc > st.joint_tolerance).any(axis=1))
            if over.size:
                k = int(over[0])
                j = int(np.argmax(exc[k]))
                n_viol += int(over.size)
                violations.append(
                    Violation("joint_limit", float(ul[k] / denom),
                              int(min(np.floor(ul[k]), denom - 1)), (self._limit_names[j],),
                              float(exc[k, j]), Ql[k].copy())
                )
        if sweep is None:
            clear, self_clear, first_bad, bad_checks = self._contacts(Q, u, poses, denom, T, st)
            n_checks, n_bad = int(Q.shape[0]), len(bad_checks)
        else:  # the certified steps' ends are true clearances of the path too
            _, _, first_bad, n_bad = dense_out
            clear, self_clear = sweep.min_clearances()
            n_checks = len(set(u.tolist()) | set(sweep.states))
        n_viol += n_bad
        if first_bad is not None:
            violations.append(first_bad)
        first = min(violations, key=lambda v: v.path_fraction) if violations else None
        certified = first is None and min(clear, self_clear) > st.step / 2
        ends = self.check_ends(P, st) if check_ends else None
        if ends is not None and not ends.ok:
            if first is None:  # physical violations first; else the end that is missed
                first = (Violation("start", 0.0, 0, ("start",), ends.start_error, P[0].copy())
                         if not ends.start_ok else
                         Violation("goal", 1.0, max(T - 2, 0), ("goal",), ends.goal_error,
                                   P[-1].copy()))
        # Goal regions (issue 8): `check_ends` decides; the full check is reported as ``goal``.
        goal = self.goal_end_check(P[-1]) if check_ends else None
        return Validation(
            valid=first is None,
            min_clearance=float(clear),
            min_self_clearance=float(self_clear),
            n_checks=n_checks,
            n_violations=int(n_viol),
            first_violation=first,
            certified=bool(certified),
            elapsed=time.perf_counter() - t0,
            n_waypoints=T,
            step=st.step,
            max_distance=st.max_distance,
            ends=ends,
            max_slip=max_slip,
            max_curvature_ratio=max_ratio,
            goal=None if goal is None else goal.as_dict(),
            method="dense" if sweep is None else "certified",
            n_fallback=0 if sweep is None else int(Q.shape[0]),
        )

    def _certified_sweep(self, P: np.ndarray, st: ValidationSettings):
        """The `CertifiedSweep` of a path, or None for the dense method (asked for, a single
        configuration, or a robot the certified method does not model)."""
        if st.method != "certified" or P.shape[0] < 2:
            return None
        from ccdrake.validation.certified import CertifiedSweep, Unsupported, cert_model

        model = cert_model(self)
        if model is None:
            return None
        try:
            return CertifiedSweep(self, model, P, st, arcs=self._car is not None)
        except Unsupported:
            return None

    def _contacts(self, Q, u, poses, denom: int, T: int, st: ValidationSettings):
        """Every dense sample against the original geometry (SceneGraph distances, then probe
        points inside non-convex solids): (clearance, self-clearance, the earliest violation or
        None, the indices of the bad samples)."""
        clear, self_clear = st.max_distance, st.max_distance
        first_bad: Violation | None = None
        bad_checks: set[int] = set()
        for k in range(Q.shape[0]):
            worst = None
            for is_self, la, lb, dist in self._pairs(Q[k], st.max_distance):
                if is_self:
                    self_clear = min(self_clear, dist)
                else:
                    clear = min(clear, dist)
                if dist < -st.contact_tolerance and (worst is None or dist < worst[3]):
                    worst = (is_self, la, lb, dist)
            if worst is not None:
                bad_checks.add(k)
                if first_bad is None:
                    first_bad = Violation(
                        "self_collision" if worst[0] else "collision",
                        float(u[k] / denom),
                        int(min(np.floor(u[k]), denom - 1) if T > 1 else 0),
                        (worst[1], worst[2]),
                        float(-worst[3]),
                        Q[k].copy(),
                    )
        inside = self._inside(poses) if Q.shape[0] and poses is not None else []
        if inside:
            bad_checks.update(h[0] for h in inside)
            s, kind, inner, owner = min(inside)
            v = Violation(
                kind,
                float(u[s] / denom),
                int(min(np.floor(u[s]), denom - 1) if T > 1 else 0),
                (inner, owner),
                math.nan,
                Q[s].copy(),
            )
            if first_bad is None or v.path_fraction < first_bad.path_fraction:
                first_bad = v
        return clear, self_clear, first_bad, bad_checks

    def goal_end_check(self, q):
        """`ccdrake.goals.satisfied` of the scene's GoalRegion at the end configuration q; None
        for a joint or pose goal (not a region)."""
        from ccdrake.goals import satisfied
        from ccdrake.scenes.model import GoalRegion

        if not isinstance(self.scene.goal, GoalRegion):
            return None
        return satisfied(self.robot, self.scene.goal, np.asarray(q, dtype=float))

    # ------------------------------------------------------------------ the ends
    def check_ends(self, path, settings: ValidationSettings | None = None) -> EndCheck:
        """Does ``path`` (T, n) start at the scene's start and end at its goal? The one place
        that decides what "reaching the goal" means: a joint goal within ``end_tolerance`` per
        joint; a `PoseGoal` within ``goal_position_tolerance`` (and, unless its
        orientation_weight is 0, ``goal_orientation_tolerance``), measured in this validator's
        own plant. (Goal regions, e.g. MoveIt constraint regions, belong here too.)"""
        st = _settings(settings)
        P = _as_path(path, self.robot.n_dof)
        tol = {"end": st.end_tolerance, "goal_position": st.goal_position_tolerance,
               "goal_orientation": st.goal_orientation_tolerance}
        start_err = float(np.max(np.abs(P[0] - np.asarray(self.scene.start, dtype=float))))
        goal = self.scene.goal
        region = self.goal_end_check(P[-1])
        if region is not None:  # a GoalRegion (issue 8): `ccdrake.goals.satisfied`
            return EndCheck(start_err, "region", region.distance, region.angle,
                            start_err <= st.end_tolerance, bool(region.ok), tol)
        if hasattr(goal, "frame"):  # a PoseGoal
            pos_err, rot_err = self._pose_errors(P[-1], goal)
            if not goal.orientation_weight > 0:
                rot_err = math.nan
            goal_ok = pos_err <= st.goal_position_tolerance and not (
                rot_err > st.goal_orientation_tolerance
            )
            return EndCheck(start_err, "pose", pos_err, rot_err,
                            start_err <= st.end_tolerance, bool(goal_ok), tol)
        goal_err = float(np.max(np.abs(P[-1] - np.asarray(goal, dtype=float))))
        return EndCheck(start_err, "joint", goal_err, math.nan, start_err <= st.end_tolerance,
                        goal_err <= st.end_tolerance, tol)

    def _pose_errors(self, q: np.ndarray, goal) -> tuple[float, float]:
        """Position (m) and rotation-angle (rad) errors of the goal frame at q."""
        plant, ctx = self.sd.plant, self.sd.plant_context
        if not plant.HasFrameNamed(goal.frame):
            raise ProblemError(
                f"validate: the pose goal's frame {goal.frame!r} is not a frame of the "
                f"{self.scene.robot} model"
            )
        plant.SetPositions(ctx, q)
        X = plant.GetFrameByName(goal.frame).CalcPoseInWorld(ctx).GetAsMatrix4()
        target = np.asarray(goal.pose, dtype=float)
        pos = float(np.linalg.norm(X[:3, 3] - target[:3, 3]))
        R = X[:3, :3] @ target[:3, :3].T
        cos = float(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
        return pos, float(math.acos(cos))



def coarse_counts(path: np.ndarray, max_checks: int) -> np.ndarray:
    """Intervals per segment of the dense check's coarse grid (T-1,): at least 4, and no joint
    turning more than COARSE_JOINT_STEP in one (a full turn would have a zero chord)."""
    steps = np.ceil(np.abs(np.diff(path, axis=0)).max(axis=1) / COARSE_JOINT_STEP)
    if not np.all(np.isfinite(steps)) or float(np.maximum(steps, 4).sum()) + 1 > max_checks:
        raise ProblemError(
            f"path needs more than max_checks={max_checks} checks: its joints move "
            f"{float(np.abs(np.diff(path, axis=0)).sum()):.4g} rad (or m) in total"
        )
    return np.maximum(4, steps).astype(np.int64)


def _corner_world(poses: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(S, B, 4, 4) body poses, (B, 8, 3) body-frame corners -> (S, B, 8, 3) world corners.
    Elementwise products and sums only, so a sample's corners do not depend on the batch it
    is computed in (the certified sweep recomputes dense samples on parts of a path)."""
    R = poses[:, :, None, :3, :3]
    c = corners[None]
    return (R[..., 0] * c[..., 0:1] + R[..., 1] * c[..., 1:2] + R[..., 2] * c[..., 2:3]
            + poses[:, :, None, :3, 3])


def _chords(Wa: np.ndarray, Wb: np.ndarray) -> np.ndarray:
    """(S,) the largest corner displacement between corner sets (S, B, 8, 3), elementwise."""
    d = Wb - Wa
    return np.sqrt(d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2]).max(
        axis=(1, 2))


class DenseCells:
    """The dense check's samples (`Validator.dense_samples`) on parts of a path, bit for bit.

    The dense samples of a coarse interval depend on that interval alone (its uniform first
    pass from its chord, then bisection of each cell), so they can be computed where needed:
    ``samples(spans)`` returns every dense sample parameter inside the given [a, b] spans,
    equal to the ones `dense_samples` returns there, computing poses only inside the coarse
    intervals that meet them (in batches, as the dense check does). The certified sweep checks
    these where it cannot certify a step.
    """

    def __init__(self, validator: Validator, path: np.ndarray, step: float,
                 max_checks: int = 2_000_000) -> None:
        self.v, self.path = validator, path
        self.h = CHORD_SAFETY * step
        self.T = path.shape[0]
        self.m = coarse_counts(path, max_checks) if self.T > 1 else np.zeros(0, np.int64)
        self._W: dict[float, np.ndarray] = {}
        self._X: dict[float, np.ndarray] = {}

    def _eval(self, us) -> None:
        """Body poses and corners at the parameters not seen yet, in one batch."""
        need = [x for x in dict.fromkeys(np.asarray(us, dtype=float).tolist()) if x not in self._W]
        if need:
            X = self.v._poses(self.v._interp(self.path, np.array(need)))
            self._X.update(zip(need, X))
            self._W.update(zip(need, self.v._corner_world(X)))

    def poses(self, us: np.ndarray) -> np.ndarray:
        """(S, B, 4, 4) body poses at the parameters (those of the samples are cached)."""
        self._eval(us)
        return np.stack([self._X[x] for x in np.asarray(us, dtype=float).tolist()]) if len(us) \
            else np.zeros((0, len(self.v.sd.bodies), 4, 4))

    def _corners(self, us: np.ndarray) -> np.ndarray:
        self._eval(us)
        return np.stack([self._W[x] for x in np.asarray(us, dtype=float).tolist()])

    def _coarse(self, i: int) -> np.ndarray:
        """Segment i's coarse parameters and the next segment's first (its end)."""
        m = self.m
        cu = i + np.arange(m[i]) / m[i]
        end = (i + 1) + np.arange(m[i + 1])[:1] / m[i + 1] if i + 1 < self.T - 1 else (
            np.array([self.T - 1.0]))
        return np.concatenate([cu, end])

    def samples(self, spans) -> np.ndarray:
        """Sorted dense sample parameters u inside the spans [(a, b), ...] (a <= u <= b)."""
        if self.T == 1:
            return np.zeros(1)
        spans = sorted((float(a), float(b)) for a, b in spans)
        if not spans:
            return np.zeros(0)
        A = np.array([a for a, _ in spans])
        B = np.array([b for _, b in spans])

        def meets(lo, hi):  # (k,) intervals [lo, hi] meeting some span
            j = np.searchsorted(A, hi, side="right") - 1  # the last span starting <= hi
            return (j >= 0) & (B[np.maximum(j, 0)] >= lo)

        # Coarse intervals meeting the spans, then their uniform first pass.
        lo_c, hi_c = [], []
        segs = sorted({i for a, b in spans
                       for i in range(max(0, int(np.floor(a))),
                                      min(self.T - 2, int(np.floor(b))) + 1)})
        for i in segs:
            cu = self._coarse(i)
            lo_c.append(cu[:-1])
            hi_c.append(cu[1:])
        lo_c, hi_c = np.concatenate(lo_c), np.concatenate(hi_c)
        keep = meets(lo_c, hi_c)
        lo_c, hi_c = lo_c[keep], hi_c[keep]
        self._eval(np.concatenate([lo_c, hi_c]))
        d = _chords(self._corners(lo_c), self._corners(hi_c))
        n = np.maximum(1, np.ceil(d / self.h).astype(np.int64))
        xs, ys = [], []
        for k in range(lo_c.size):
            pts = np.concatenate([[lo_c[k]], lo_c[k] + (hi_c[k] - lo_c[k]) * np.arange(1, n[k])
                                  / n[k], [hi_c[k]]])
            xs.append(pts[:-1])
            ys.append(pts[1:])
        x, y = np.concatenate(xs), np.concatenate(ys)
        keep = meets(x, y)
        x, y = x[keep], y[keep]
        out = [x, y]
        # Bisect the cells as the dense check does, all at once, until no chord is too long.
        for _ in range(_MAX_REFINE):
            self._eval(np.concatenate([x, y]))
            bad = _chords(self._corners(x), self._corners(y)) > self.h
            if not bad.any():
                break
            x, y = x[bad], y[bad]
            mid = 0.5 * (x + y)
            out.append(mid)
            x, y = np.concatenate([x, mid]), np.concatenate([mid, y])
        else:  # pragma: no cover - as in dense_samples
            raise ProblemError("dense sampling did not converge")
        u = np.unique(np.concatenate(out))
        j = np.searchsorted(A, u, side="right") - 1
        return u[(j >= 0) & (B[np.maximum(j, 0)] >= u)]


def _geometry_points(inspector, gid) -> tuple[np.ndarray, np.ndarray]:
    """Points in the body frame whose hull holds the geometry, and one interior point."""
    shape = inspector.GetShape(gid)
    X = inspector.GetPoseInFrame(gid).GetAsMatrix4()
    if isinstance(shape, DrakeBox):
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
    elif isinstance(shape, DrakeSphere):
        half = np.full(3, shape.radius())
    elif isinstance(shape, DrakeCylinder):
        half = np.array([shape.radius(), shape.radius(), shape.length() / 2])
    elif isinstance(shape, DrakeConvex):
        hull = shape.GetConvexHull()
        local = np.array([hull.vertex(i) for i in range(hull.num_vertices())]) * np.asarray(
            shape.scale3()
        )
        P = local @ X[:3, :3].T + X[:3, 3]
        return P, P.mean(axis=0)
    else:  # pragma: no cover - the robot and scene shapes are the four above
        raise ProblemError(f"validator: unsupported robot geometry {type(shape).__name__}")
    local = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half
    return local @ X[:3, :3].T + X[:3, 3], X[:3, 3].copy()


