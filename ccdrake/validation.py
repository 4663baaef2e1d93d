"""Independent, dense validation of a path against the scene's ORIGINAL geometry.

A path counts as a success only when this check passes (docs/architecture.md).
It shares no distance code with the planner: every distance comes from Drake's SceneGraph
(``ComputeSignedDistancePairwiseClosestPoints``) over the scene's own shapes, never from
``ccdrake.geometry`` or ``ccdrake.collision``.

What is checked
---------------
* Joint limits at every waypoint (linear interpolation keeps the segments inside the box).
* Collision and self-collision at dense samples of the piecewise-linear joint path. Samples are
  placed so that NO robot point moves more than ``step`` between consecutive checks: for each
  body the displacement of every point between two samples is at most the displacement of one
  of the 8 corners of the body's bounding box (the displacement ``|(R2 - R1) p + t2 - t1|`` is
  convex in ``p``), and intervals are bisected until every corner moves at most
  ``CHORD_SAFETY * step`` (the margin covers the arc being longer than its chord).
* Robot geometry: link meshes as Drake ``Convex``, finger boxes, the attached object's shape.
  Obstacles: Drake Box, Cylinder, Sphere; a convex mesh as ``Convex``; a NON-convex mesh (which
  Drake would replace by its hull) as one thin inward prism per triangle, plus an inside test
  (generalized winding number) of one probe point per robot geometry, so a robot part sitting in
  a notch is free and a part wholly inside the solid is caught.
* Self-collision with the robot model's own pair filter (`RobotModel.self_pairs`), applied to
  SceneGraph with a ``CollisionFilterDeclaration``.
* The ends (``check_ends``, on by default): the path starts at the scene's start and ends at
  its goal within stated tolerances (`Validator.check_ends`, the one place that defines
  "reaching the goal"): a path cut short, or one waypoint, is never valid.
* A nonholonomic car (a scene with ``turning_radius``): between waypoints the car drives the
  circular arc tangent to both headings, so the dense samples are taken ALONG THE ARC (a pure
  rotation about the arc's centre, built here from the two poses; a residual slip is spread
  linearly so the motion ends at the next waypoint), and joint limits are checked at every
  sample. Per step: the slip (the chord's component across the mean heading, m) must be at
  most ``slip_tolerance``; the curvature excess ``2 R |sin(dtheta / 2)| - |l|`` (m; > 0 means a
  radius below R) at most ``curvature_tolerance``; a Dubins car (``reverse: false``) may not
  back up by more than ``slip_tolerance``; no step may turn by pi or more (its arc would be
  ambiguous). A step's turn is its heading difference wrapped to [-pi, pi) (the heading is an
  angle). A violation names the step and the amount. The holonomic car and the Franka are
  checked along the straight joint-space segments, as before.

Drake's Convex-Convex distance is only trustworthy near contact, so distances are queried with a
small ``max_distance`` and clearances are reported capped at it.

``certified`` is true when every sampled clearance exceeds ``step / 2``: since each point moves at
most ``step`` between samples, it is then at most ``step / 2`` from where it was checked, so the
continuous path is collision-free, not only its samples.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
import weakref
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
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)

CHORD_SAFETY = 0.95  # corners may move this fraction of ``step`` between samples (arc > chord)
_MAX_REFINE = 40
COARSE_JOINT_STEP = 0.5  # rad (or m): joint motion per interval of the coarse sampling grid


@dataclass(frozen=True)
class ValidationSettings:
    """Settings of `validate`.

    step : max motion of any robot point between two checks, m (default 0.002).
    max_distance : distance query range, m; clearances are capped here (default 0.05).
    joint_tolerance : allowed excess over a joint limit, rad or m (default 1e-6).
    contact_tolerance : a pair collides when its signed distance is below minus this, m
        (default 0: any penetration counts; touching at exactly 0 does not).
    max_checks : refuse paths needing more dense samples than this (default 2,000,000).
    end_tolerance : how far the first waypoint may be from the start, and the last from a
        joint goal, per joint, rad (m for the car's x and y) (default 1e-4).
    goal_position_tolerance : a pose goal is reached when the goal frame's origin is within
        this of the target position, m (default 0.005; the planner treats a pose goal as a
        cost, see `PoseGoal`, and typically ends within 1-3 mm).
    goal_orientation_tolerance : and its rotation within this angle of the target, rad
        (default 0.02, about 1.1 degrees; not checked when the goal's orientation_weight is 0,
        a position-only goal).
    slip_tolerance : nonholonomic car: largest lateral slip of a step, m; also the largest
        backward motion of a Dubins step (default 1e-4).
    curvature_tolerance : nonholonomic car: largest curvature excess of a step,
        ``2 R |sin(dtheta / 2)| - |l|``, m; 1e-4 m on a 5 cm step allows a radius 0.2 % below
        R (default 1e-4).
    """

    step: float = 0.002
    max_distance: float = 0.05
    joint_tolerance: float = 1e-6
    contact_tolerance: float = 0.0
    max_checks: int = 2_000_000
    end_tolerance: float = 1e-4
    goal_position_tolerance: float = 0.005
    goal_orientation_tolerance: float = 0.02
    slip_tolerance: float = 1e-4
    curvature_tolerance: float = 1e-4

    def __post_init__(self) -> None:
        check_fields(self)  # types (ccdrake.settings); ranges below
        for name in ("step", "max_distance"):
            v = getattr(self, name)
            if not v > 0:
                raise SettingsError(
                    f"ValidationSettings.{name} must be a finite number > 0 (m); got {v!r}"
                )
        for name in ("joint_tolerance", "contact_tolerance", "end_tolerance",
                     "goal_position_tolerance", "goal_orientation_tolerance", "slip_tolerance",
                     "curvature_tolerance"):
            v = getattr(self, name)
            if not v >= 0:
                raise SettingsError(
                    f"ValidationSettings.{name} must be a finite number >= 0; got {v!r}"
                )
        if not self.max_checks >= 1:
            raise SettingsError(
                f"ValidationSettings.max_checks must be an int >= 1; got {self.max_checks!r}"
            )

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class EndCheck:
    """Whether a path starts at the scene's start and ends at its goal (`check_path_ends`).

    start_error : max over the joints of |first waypoint - start|, rad (m for the car's x, y).
    goal_kind : "joint", "pose" or "region" (a GoalRegion, `ccdrake.goals.satisfied`).
    goal_error : joint goal: max over the joints of |last waypoint - goal|, rad (or m); pose
        goal: distance from the goal frame's origin to the target position, m.
    goal_orientation_error : pose goal: rotation angle between the goal frame and the target,
        rad; NaN for a joint goal or a position-only pose goal (orientation_weight 0).
    start_ok, goal_ok : each within its tolerance (below).
    tolerance : the tolerances applied: {"end", "goal_position", "goal_orientation"}.
    """

    start_error: float
    goal_kind: str
    goal_error: float
    goal_orientation_error: float
    start_ok: bool
    goal_ok: bool
    tolerance: dict

    @property
    def ok(self) -> bool:
        return self.start_ok and self.goal_ok

    def summary(self) -> str:
        """One phrase per failed end ("" when both are met)."""
        parts = []
        if not self.start_ok:
            parts.append(f"the path does not start at the start (off by {self.start_error:.4g}; "
                         f"tolerance {self.tolerance['end']:.3g} per joint)")
        if not self.goal_ok:
            if self.goal_kind == "joint":
                parts.append(f"the path does not end at the goal (off by {self.goal_error:.4g}; "
                             f"tolerance {self.tolerance['end']:.3g} per joint)")
            elif self.goal_kind == "region":  # issue 8: details in `Validation.goal`
                parts.append(f"the path end misses its goal region by {self.goal_error:.4g} m "
                             f"/ {self.goal_orientation_error:.4g} rad")
            else:
                rot = ("" if not math.isfinite(self.goal_orientation_error) else
                       f", {self.goal_orientation_error:.4g} rad (tolerance "
                       f"{self.tolerance['goal_orientation']:.3g})")
                parts.append(f"the path does not reach the pose goal: {self.goal_error:.4g} m "
                             f"(tolerance {self.tolerance['goal_position']:.3g}){rot}")
        return "; ".join(parts)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["ok"] = self.ok
        return d


@dataclass(frozen=True)
class Violation:
    """The first thing wrong along a path.

    kind : "collision" (robot or attached object vs an obstacle), "self_collision", "joint_limit",
        "start" (the path does not start at the start), "goal" (it does not reach the goal,
        or a goal region: depth is the distance to the region, m); for a nonholonomic car also
        "slip", "curvature", "reverse" (a Dubins car backing up) and "turn" (a step turning by
        pi or more).
    path_fraction : where along the path, in [0, 1] (waypoint i of T is at i / (T - 1)).
    waypoint : index of the waypoint starting the segment where it happens.
    bodies : names involved (robot body or "attached:<id>", obstacle id; the joint for limits).
    depth : penetration depth or limit excess (m or rad); NaN for a part found wholly inside a
        non-convex mesh (the inside test gives no depth); for "start" / "goal", the distance
        from the end (`EndCheck.start_error` / `goal_error`); for the car's kinematics the
        amount: slip (m), curvature excess (m), backward motion (m), turn (rad).
    q : the configuration checked, (n,).
    """

    kind: str
    path_fraction: float
    waypoint: int
    bodies: tuple[str, ...]
    depth: float
    q: np.ndarray = field(repr=False, compare=False)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["q"] = np.asarray(self.q).tolist()
        d["bodies"] = list(self.bodies)
        return d


@dataclass(frozen=True)
class Validation:
    """Outcome of `validate`.

    valid : no collision, self-collision or limit violation anywhere, and (when the ends were
        checked) the path starts at the start and ends at the goal.
    min_clearance : min signed distance robot-obstacle over all checks, m (capped at max_distance;
        negative when penetrating).
    min_self_clearance : the same between checked robot pairs.
    n_checks : configurations checked (dense samples).
    n_violations : checks with a collision plus waypoints beyond a limit (a missed end is in
        ``ends``, not counted here).
    first_violation : the earliest `Violation` along the path, or None.
    certified : every sampled clearance exceeds step / 2 (continuous freedom, see module doc).
    elapsed : wall time, s.
    ends : the `EndCheck` (start and goal reached), or None when ``check_ends=False``.
    max_slip : nonholonomic car: largest |slip| of a step, m (None for other robots).
    max_curvature_ratio : nonholonomic car: largest step curvature times R over the steps of
        1 mm or more (<= 1 when no arc is tighter than the turning radius; a shorter step, as at
        a cusp, has no meaningful curvature and is judged by its excess in metres alone; None
        for other robots).
    """

    valid: bool
    min_clearance: float
    min_self_clearance: float
    n_checks: int
    n_violations: int
    first_violation: Violation | None
    certified: bool
    elapsed: float
    n_waypoints: int
    step: float
    max_distance: float
    ends: EndCheck | None = None
    max_slip: float | None = None
    max_curvature_ratio: float | None = None
    goal: dict | None = None  # goal region check of the end (`Validator.goal_end_check`)

    def summary(self) -> str:
        head = "VALID" if self.valid else "INVALID"
        scope = "" if self.ends is not None else " (ends not checked: collisions and limits only)"
        lines = [
            (
                f"{head}: {self.n_waypoints} waypoints, {self.n_checks} checks "
                f"(step {self.step * 1e3:.3g} mm), {self.elapsed:.3f} s{scope}"
            ),
            f"  min clearance {_fmt_clear(self.min_clearance, self.max_distance)}, "
            f"min self clearance {_fmt_clear(self.min_self_clearance, self.max_distance)}"
            + ("; certified between samples" if self.certified else ""),
        ]
        if self.ends is not None and not self.ends.ok:
            lines.append(f"  {self.ends.summary()}")
        if self.max_slip is not None:
            lines.append(
                f"  car kinematics along arcs: max slip {self.max_slip * 1e3:.3g} mm, "
                f"max curvature {self.max_curvature_ratio:.4g} / R"
            )
        if self.goal is not None and not self.goal["ok"]:
            lines.append(f"  goal region missed by {self.goal['distance'] * 1e3:.3f} mm / "
                         f"{self.goal['angle']:.4g} rad: {self.goal['message']}")
        v = self.first_violation
        if v is not None and v.kind not in ("start", "goal"):
            unit = "rad" if v.kind in ("joint_limit", "turn") else "m"
            lines.append(
                f"  first violation: {v.kind} at {v.path_fraction:.4f} of the path "
                f"(segment {v.waypoint}), {' / '.join(v.bodies)}, depth {v.depth:.4g} {unit}; "
                f"{self.n_violations} violating check(s)"
            )
        return "\n".join(lines)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["first_violation"] = (
            None if self.first_violation is None else self.first_violation.as_dict()
        )
        d["ends"] = None if self.ends is None else self.ends.as_dict()
        return d


def _fmt_clear(c: float, cap: float) -> str:
    return f">= {cap * 1e3:.3g} mm" if c >= cap else f"{c * 1e3:.3f} mm"


@dataclass(frozen=True)
class Contact:
    """A touching or penetrating pair in one configuration: kind, bodies, signed distance (m)."""

    kind: str
    bodies: tuple[str, str]
    distance: float

    @property
    def depth(self) -> float:
        return max(0.0, -self.distance) if math.isfinite(self.distance) else math.nan


@dataclass(frozen=True)
class StateCheck:
    """`check_state` outcome: valid, contacts (touching counts), clearance, limit excesses."""

    valid: bool
    contacts: tuple[Contact, ...]
    min_clearance: float
    min_self_clearance: float
    limit_violations: tuple[tuple[str, float], ...]

    def summary(self) -> str:
        if self.valid and not self.contacts:
            return f"free (clearance {_fmt_clear(self.min_clearance, math.inf)})"
        parts = [
            f"{c.kind} {c.bodies[0]} / {c.bodies[1]} depth {c.depth * 1e3:.3f} mm"
            for c in self.contacts
        ]
        parts += [f"joint {j} beyond its limit by {e:.4g}" for j, e in self.limit_violations]
        return "; ".join(parts)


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
        # (S, B, 4, 4), (B, 8, 3) -> (S, B, 8, 3)
        return (
            np.einsum("sbij,bkj->sbki", poses[:, :, :3, :3], self._corners)
            + poses[:, :, None, :3, 3]
        )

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
        # Coarse grid: at least 4 intervals per segment and no joint turning more than
        # COARSE_JOINT_STEP in one (a full turn would have a zero chord).
        steps = np.ceil(np.abs(np.diff(path, axis=0)).max(axis=1) / COARSE_JOINT_STEP)
        if not np.all(np.isfinite(steps)) or float(np.maximum(steps, 4).sum()) + 1 > max_checks:
            raise ProblemError(
                f"path needs more than max_checks={max_checks} checks: its joints move "
                f"{float(np.abs(np.diff(path, axis=0)).sum()):.4g} rad (or m) in total"
            )
        m = np.maximum(4, steps).astype(np.int64)
        u = np.concatenate(
            [i + np.arange(m[i]) / m[i] for i in range(T - 1)] + [np.array([T - 1.0])]
        )
        Q = self._interp(path, u)
        poses = self._poses(Q)
        W = self._corner_world(poses)
        # First pass: subdivide each coarse interval uniformly by its chord estimate.
        d = np.linalg.norm(W[1:] - W[:-1], axis=3).max(axis=(1, 2))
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
            d = np.linalg.norm(W[1:] - W[:-1], axis=3).max(axis=(1, 2))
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
        u, Q, poses = self.dense_samples(P, st.step, st.max_checks)
        if self._car is not None:  # arcs may leave the waypoints' box: limits at every sample
            exc = _limit_excess(Q, self.robot.lower, self.robot.upper)
            over = np.flatnonzero((exc > st.joint_tolerance).any(axis=1))
            if over.size:
                k = int(over[0])
                j = int(np.argmax(exc[k]))
                n_viol += int(over.size)
                violations.append(
                    Violation("joint_limit", float(u[k] / denom),
                              int(min(np.floor(u[k]), denom - 1)), (self._limit_names[j],),
                              float(exc[k, j]), Q[k].copy())
                )
        clear, self_clear, first_bad, bad_checks = self._contacts(Q, u, poses, denom, T, st)
        n_viol += len(bad_checks)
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
            n_checks=int(Q.shape[0]),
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
        )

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
        inside = self._inside(poses)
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


def _interp(path: np.ndarray, u: np.ndarray) -> np.ndarray:
    T = path.shape[0]
    i = np.minimum(np.floor(u).astype(np.int64), T - 2)
    s = (u - i)[:, None]
    return path[i] + s * (path[i + 1] - path[i])


def arc_motion(path: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Car configurations (m, 3) at path parameters u along the arcs between (T, 3) waypoints.

    Built independently of the planner's formulas: the arc of a step is the rotation by
    ``dtheta`` about the centre c that maps the pose at q_t to the slip-free end point
    ``p_t + l u_phi`` (c solves ``(I - Rot(dtheta)) c = p' - Rot(dtheta) p_t``); a straight
    segment when ``|dtheta| < 1e-9``. The residual slip ``s n_phi`` is added in proportion to
    the fraction of the step, so the motion ends at q_{t+1}.
    """
    T = path.shape[0]
    i = np.minimum(np.floor(u).astype(np.int64), T - 2)
    lam = np.clip(u - i, 0.0, 1.0)
    p0, p1 = path[i, :2], path[i + 1, :2]
    th0 = path[i, 2]
    dth = _wrap(path[i + 1, 2] - th0)
    phi = th0 + 0.5 * dth
    e_u = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    e_n = np.stack([-np.sin(phi), np.cos(phi)], axis=1)
    d = p1 - p0
    lon = np.einsum("ij,ij->i", d, e_u)
    lat = np.einsum("ij,ij->i", d, e_n)
    end = p0 + lon[:, None] * e_u
    straight = np.abs(dth) < 1e-9
    out = np.empty((u.shape[0], 3))
    out[:, 2] = th0 + lam * dth
    # Straight steps.
    out[:, :2] = p0 + lam[:, None] * (end - p0)
    k = np.flatnonzero(~straight)
    if k.size:
        c, s = np.cos(dth[k]), np.sin(dth[k])
        # Rot(dth) p0 and the centre from the 2x2 system (I - Rot) c = end - Rot p0.
        rp = np.stack([c * p0[k, 0] - s * p0[k, 1], s * p0[k, 0] + c * p0[k, 1]], axis=1)
        rhs = end[k] - rp
        a11, a12, a21, a22 = 1 - c, s, -s, 1 - c
        det = a11 * a22 - a12 * a21
        cx = (a22 * rhs[:, 0] - a12 * rhs[:, 1]) / det
        cy = (-a21 * rhs[:, 0] + a11 * rhs[:, 1]) / det
        r = p0[k] - np.stack([cx, cy], axis=1)
        ca, sa = np.cos(lam[k] * dth[k]), np.sin(lam[k] * dth[k])
        out[k, 0] = cx + ca * r[:, 0] - sa * r[:, 1]
        out[k, 1] = cy + sa * r[:, 0] + ca * r[:, 1]
    out[:, :2] += (lam * lat)[:, None] * e_n
    return out


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles to [-pi, pi): the turn of a step is the wrapped heading difference (the heading
    is an angle; a path may store it unwrapped or not)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _car_kinematics(P: np.ndarray, R: float, reverse: bool, st: ValidationSettings):
    """Per-step kinematic violations of a car path (in step order), max |slip| (m) and max
    curvature times R."""
    T = P.shape[0]
    d = np.diff(P[:, :2], axis=0)
    dth = _wrap(np.diff(P[:, 2]))
    phi = P[:-1, 2] + 0.5 * dth
    lon = np.cos(phi) * d[:, 0] + np.sin(phi) * d[:, 1]
    slip = np.abs(-np.sin(phi) * d[:, 0] + np.cos(phi) * d[:, 1])
    need = 2.0 * R * np.abs(np.sin(0.5 * dth))
    excess = need - np.abs(lon)
    with np.errstate(divide="ignore", invalid="ignore"):  # steps under 1 mm: no curvature
        ratio = np.where((need > 0) & (np.hypot(d[:, 0], d[:, 1]) >= 1e-3), need / np.abs(lon), 0.0)
    checks = [
        ("slip", slip, slip > st.slip_tolerance),
        ("curvature", excess, excess > st.curvature_tolerance),
        ("turn", np.abs(dth), np.abs(dth) >= np.pi - 1e-9),
    ]
    if not reverse:
        checks.append(("reverse", -lon, -lon > st.slip_tolerance))
    out = []
    for kind, amount, bad in checks:
        for t in np.flatnonzero(bad):
            out.append(Violation(kind, t / (T - 1), int(t), ("car",), float(amount[t]),
                                 P[t].copy()))
    out.sort(key=lambda v: (v.waypoint, v.kind))
    return out, float(slip.max(initial=0.0)), float(ratio.max(initial=0.0))


def _limit_excess(Q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    return np.maximum(np.maximum(lower - Q, Q - upper), 0.0)


def _settings(settings) -> ValidationSettings:
    if settings is None:
        return ValidationSettings()
    if not isinstance(settings, ValidationSettings):
        raise SettingsError(
            f"validate: settings must be a ValidationSettings or None; got "
            f"{type(settings).__name__}"
        )
    return settings


def _as_path(path, n: int) -> np.ndarray:
    where = "validate"
    if hasattr(path, "path") and not isinstance(path, np.ndarray):
        where = getattr(path, "source", "") or "validate: the result"
        path = path.path
    if path is None:
        raise ProblemError(f"{where}: key 'path': the result has no path")
    try:
        P = np.asarray(path, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ProblemError(
            f"{where}: path must be a (T, {n}) array of numbers; got {type(path).__name__} "
            f"({exc})"
        ) from None
    if P.ndim == 1 and P.shape[0] == n:
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] != n or P.shape[0] < 1:
        raise ProblemError(
            f"{where}: path must be a (T, {n}) array with T >= 1; got shape {np.shape(P)}"
        )
    bad = np.argwhere(~np.isfinite(P))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise ProblemError(
            f"{where}: key 'path[{i}][{j}]': path has non-finite entries ({bad.shape[0]}; "
            f"this one is {P[i, j]})"
        )
    return P


# ---------------------------------------------------------------------------- public functions
_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def validator_for(scene, robot: RobotModel | None = None) -> Validator:
    """The cached `Validator` of a scene (rebuilt when a different robot model is given)."""
    from ccdrake.scenes.model import Scene

    if not isinstance(scene, Scene):  # a name or file is not loaded here: say how to
        hint = f" (load it first: ccdrake.load_scene({scene!r}))" if isinstance(scene, str) else ""
        raise ProblemError(f"validate: scene must be a ccdrake Scene{hint}; got "
                           f"{type(scene).__name__} {str(scene)[:80]!r}")
    v = _CACHE.get(scene)
    if v is None or (robot is not None and v.robot is not robot):
        v = Validator(scene, robot)
        _CACHE[scene] = v
    return v


def validate(
    scene,
    path,
    *,
    check_ends: bool = True,
    step: float | None = None,
    robot: RobotModel | None = None,
    settings: ValidationSettings | None = None,
) -> Validation:
    """Dense check of a piecewise-linear joint path (T, n) against the scene's original geometry.

    A path is valid when it is free of collisions, self-collisions and limit violations AND
    (``check_ends``, the default) starts at the scene's start and ends at its goal within the
    stated tolerances (`ValidationSettings.end_tolerance`, ``goal_position_tolerance``,
    ``goal_orientation_tolerance``; see `Validator.check_ends`). ``check_ends=False`` checks
    only collisions and limits along what it is given: a bare state or a partial path.
    ``step`` (m) overrides ``settings.step``; ``robot`` reuses a built `RobotModel`. ``path`` may
    also be any object with a ``path`` attribute (a planner Result).
    """
    st = _settings(settings)
    if step is not None:
        st = dataclasses.replace(st, step=step)
    return validator_for(scene, robot).validate(path, st, check_ends=check_ends)


def check_path_ends(scene, path, *, robot: RobotModel | None = None,
                    settings: ValidationSettings | None = None) -> EndCheck:
    """Whether ``path`` starts at the scene's start and ends at its goal (`Validator.check_ends`)."""
    return validator_for(scene, robot).check_ends(path, settings)


def check_state(
    scene, q, *, robot: RobotModel | None = None, settings: ValidationSettings | None = None
) -> StateCheck:
    """Which bodies touch or penetrate at configuration q, and how deep (for scene loaders)."""
    return validator_for(scene, robot).check_state(q, settings)


__all__ = [
    "Contact",
    "EndCheck",
    "arc_motion",
    "StateCheck",
    "Validation",
    "ValidationSettings",
    "Validator",
    "Violation",
    "check_path_ends",
    "check_state",
    "validate",
    "validator_for",
]

