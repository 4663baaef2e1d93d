"""What it means to reach a goal region, for the optimizer and for the validator.

A `GoalRegion` (``ccdrake.scenes.model``) is a tuple of alternative `GoalSet`s (MoveIt's
``goal_constraints``: the goal is reached when ANY set holds), each a conjunction of

* `PositionConstraint`: the link point ``offset`` (link frame, so rotated with the link:
  ``p = X_WL offset``) lies in one of the region's primitives (box, sphere, cylinder, each with
  its pose; MoveIt's ``constraint_region`` is their union);
* `OrientationConstraint`: the error rotation ``R_WD^T R_WL`` has XYZ Euler angles (or rotation
  vector components) within the absolute x/y/z tolerances;
* `AxisConstraint`: a link axis within an angle of a world plane (the dish's plane vertical);
* `JointConstraint`: a joint within ``[position - below, position + above]``.

Two independent uses:

* the optimizer's view (`goal_rows`, `goal_cost`): residuals and Jacobians of ONE set at the
  final configuration, as two-sided constraint rows ``lo <= c + J dq <= hi`` on the region shrunk
  by a margin (so an iterate that meets them to the SQP's tolerance is inside the true region),
  and a Gauss-Newton cost pulling the points to their region centres;
* the validator's view (`satisfied`): exact containment at one configuration, from frame poses
  only, with the distance to the region (m) and the angle excess (rad) when it misses.

Pure numpy; the robot enters only through ``robot.frame_pose(q, frame) -> (4, 4)`` and
``robot.frame_jacobian(q, frame) -> (6, n)`` (rows angular then translational, world frame).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.settings import check_fields
from ccdrake.scenes.model import (
    GoalRegion,
    GoalSet,
    OrientationConstraint,
    PoseGoal,
    PositionConstraint,
    RegionPrimitive,
)

__all__ = [
    "GoalCheck",
    "GoalMargins",
    "check_set",
    "euler_xyz",
    "goal_cost",
    "goal_rows",
    "order_alternatives",
    "point_distance",
    "region_target",
    "satisfied",
]

#: Slack of the validator's containment tests: positions (m) and angles (rad) float rounding
#: and the SQP's constraint tolerance on a zero-width tolerance; joints as the validator's end
#: tolerance of joint goals (1e-4 rad). A MoveIt tolerance of 0 is met to these.
EXACT_TOL = 1e-6
ANGLE_TOL = 1e-5
JOINT_TOL = 1e-4


@dataclass(frozen=True)
class GoalMargins:
    """How far inside the region the optimizer's rows aim (the validator uses the exact region).

    position : m, shrink of every region primitive, capped at a quarter of its smallest
        half-size [5e-4].
    angle : rad, shrink of every angular tolerance, capped at a quarter of it [2e-3].
    joint : rad (or m), shrink of every joint interval, capped at a quarter of it [1e-4].
    """

    position: float = 5e-4
    angle: float = 2e-3
    joint: float = 1e-4

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        for k in ("position", "angle", "joint"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v >= 0):
                raise SettingsError(f"GoalMargins.{k} must be a finite number >= 0; got {v!r}")


# ----------------------------------------------------------------------------- rotations
def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def euler_xyz(R: np.ndarray) -> np.ndarray:
    """Angles (a, b, c) with R = Rx(a) Ry(b) Rz(c), b in [-pi/2, pi/2] (the branch nearest zero
    for a rotation near the identity)."""
    b = math.asin(float(np.clip(R[0, 2], -1.0, 1.0)))
    a = math.atan2(-R[1, 2], R[2, 2])
    c = math.atan2(-R[0, 1], R[0, 0])
    return np.array([a, b, c])


def _euler_rate_inverse(e: np.ndarray) -> np.ndarray:
    """E^{-1} with omega = E (a', b', c')' for R = Rx(a) Ry(b) Rz(c) (omega in the outer frame)."""
    a, b = e[0], e[1]
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    # Columns: e_x, Rx(a) e_y, Rx(a) Ry(b) e_z.
    E = np.array([[1.0, 0.0, sb], [0.0, ca, -sa * cb], [0.0, sa, ca * cb]])
    if abs(cb) < 1e-6:  # gimbal lock: far outside any tolerance a goal would use
        return np.linalg.pinv(E)
    return np.linalg.inv(E)


def rotation_vector(R: np.ndarray) -> np.ndarray:
    """Axis-angle vector (3,) of a rotation matrix (the log map), stable near 0 and pi."""
    c = float(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    th = math.acos(c)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if th < 1e-8:
        return 0.5 * w
    if math.pi - th < 1e-6:
        A = (R + np.eye(3)) / 2
        axis = A[:, int(np.argmax(np.diag(A)))]
        return th * axis / np.linalg.norm(axis)
    return th / (2.0 * math.sin(th)) * w


def _left_jacobian_inverse(phi: np.ndarray) -> np.ndarray:
    """d log(D) = J_l^{-1}(phi) omega for D = exp(phi) perturbed on the left by omega."""
    th = float(np.linalg.norm(phi))
    K = _skew(phi)
    if th < 1e-6:
        return np.eye(3) - 0.5 * K + K @ K / 12.0
    coef = 1.0 / th**2 - (1.0 + math.cos(th)) / (2.0 * th * math.sin(th)) if th < math.pi - 1e-6 \
        else 1.0 / th**2
    return np.eye(3) - 0.5 * K + coef * K @ K


def _orientation_error(oc: OrientationConstraint, R_WL: np.ndarray) -> np.ndarray:
    D = oc.rotation.T @ R_WL
    return euler_xyz(D) if oc.parameterization == "xyz_euler" else rotation_vector(D)


# ----------------------------------------------------------------------------- regions
def _local(prim: RegionPrimitive, p: np.ndarray) -> np.ndarray:
    X = prim.pose
    return X[:3, :3].T @ (p - X[:3, 3])


def point_distance(prim: RegionPrimitive, p: np.ndarray) -> float:
    """Euclidean distance (m) from world point p (3,) to the solid primitive (0 inside)."""
    u = _local(prim, np.asarray(p, dtype=float))
    if prim.kind == "box":
        h = np.asarray(prim.dims) / 2
        return float(np.linalg.norm(np.maximum(np.abs(u) - h, 0.0)))
    if prim.kind == "sphere":
        return max(float(np.linalg.norm(u)) - prim.dims[0], 0.0)
    height, radius = prim.dims
    radial = max(float(np.hypot(u[0], u[1])) - radius, 0.0)
    axial = max(abs(float(u[2])) - height / 2, 0.0)
    return float(math.hypot(radial, axial))


def _point_and_jacobian(robot, q, link: str, offset: np.ndarray, jac: bool = True):
    X = robot.frame_pose(q, link)
    r = X[:3, :3] @ offset
    p = X[:3, 3] + r
    if not jac:
        return p, None, X
    Jw = robot.frame_jacobian(q, link)
    # v_p = v_o + omega x r  =>  J_p = J_v - [r]x J_omega
    return p, Jw[3:] - _skew(r) @ Jw[:3], X


def _nearest(pc: PositionConstraint, p: np.ndarray) -> RegionPrimitive:
    d = [point_distance(r, p) for r in pc.regions]
    return pc.regions[int(np.argmin(d))]


def _primitive_rows(prim: RegionPrimitive, p: np.ndarray, Jp: np.ndarray, margin: float):
    """Rows (c, J, lo, hi) keeping p in the primitive shrunk by ``margin`` (capped)."""
    R, c0 = prim.pose[:3, :3], prim.pose[:3, 3]
    u = R.T @ (p - c0)
    Ju = R.T @ Jp
    if prim.kind == "box":
        h = np.asarray(prim.dims) / 2
        m = np.minimum(margin, 0.25 * h)
        return u, Ju, -(h - m), h - m
    if prim.kind == "sphere":
        rad = prim.dims[0]
        m = min(margin, 0.25 * rad)
        # s = (rad^2 - |u|^2) / (2 rad) >= m is |u| <= sqrt(rad^2 - 2 rad m) < rad - m (smooth).
        s = (rad * rad - float(u @ u)) / (2 * rad)
        return np.array([s]), (-(u / rad) @ Ju)[None, :], np.array([m]), np.array([np.inf])
    height, rad = prim.dims
    m_r, m_z = min(margin, 0.25 * rad), min(margin, 0.25 * height / 2)
    s = (rad * rad - float(u[:2] @ u[:2])) / (2 * rad)
    c = np.array([s, u[2]])
    J = np.vstack([-(u[:2] / rad) @ Ju[:2], Ju[2]])
    return c, J, np.array([m_r, -(height / 2 - m_z)]), np.array([np.inf, height / 2 - m_z])


# ----------------------------------------------------------------------------- optimizer view
def goal_rows(robot, goal_set: GoalSet, q, margins: GoalMargins | None = None):
    """Constraint rows of one goal set at the final configuration q (n,).

    Returns (c (R,), J (R, n), lo (R,), hi (R,)) with the linearised rows
    ``lo <= c + J dq <= hi``. A union of primitives uses the one nearest to the current point.
    """
    mg = margins or GoalMargins()
    q = np.asarray(q, dtype=float)
    n = q.shape[0]
    cs, Js, los, his = [], [], [], []
    for pc in goal_set.position:
        p, Jp, _ = _point_and_jacobian(robot, q, pc.link, pc.offset)
        c, J, lo, hi = _primitive_rows(_nearest(pc, p), p, Jp, mg.position)
        cs.append(c), Js.append(J), los.append(lo), his.append(hi)
    for oc in goal_set.orientation:
        X = robot.frame_pose(q, oc.link)
        Jw = robot.frame_jacobian(q, oc.link)[:3]
        e = _orientation_error(oc, X[:3, :3])
        M = _euler_rate_inverse(e) if oc.parameterization == "xyz_euler" else \
            _left_jacobian_inverse(e)
        J = M @ oc.rotation.T @ Jw
        keep = oc.tolerance < math.pi  # a tolerance of pi or more leaves that axis free
        tol = oc.tolerance[keep]
        m = np.minimum(mg.angle, 0.25 * tol)
        cs.append(e[keep]), Js.append(J[keep]), los.append(-(tol - m)), his.append(tol - m)
    for ac in goal_set.axes:
        X = robot.frame_pose(q, ac.link)
        Jw = robot.frame_jacobian(q, ac.link)[:3]
        a = X[:3, :3] @ ac.axis
        s = float(a @ ac.normal)
        bound = math.sin(ac.max_angle)
        m = min(mg.angle, 0.25 * bound)  # sin(x - m) >= sin(x) - m
        cs.append(np.array([s])), Js.append((np.cross(a, ac.normal) @ Jw)[None, :])
        los.append(np.array([-(bound - m)])), his.append(np.array([bound - m]))
    for jc in goal_set.joints:
        if jc.index >= n:
            raise ProblemError(f"joint constraint {jc.name!r}: index {jc.index} >= {n} joints")
        lo, hi = jc.position - jc.below, jc.position + jc.above
        m = min(mg.joint, 0.25 * (hi - lo))
        e = np.zeros((1, n))
        e[0, jc.index] = 1.0
        cs.append(np.array([q[jc.index]])), Js.append(e)
        los.append(np.array([lo + m])), his.append(np.array([hi - m]))
    if not cs:
        return np.zeros(0), np.zeros((0, n)), np.zeros(0), np.zeros(0)
    return (np.concatenate(cs), np.vstack(Js), np.concatenate(los), np.concatenate(his))


def _centre(prim: RegionPrimitive) -> np.ndarray:
    return prim.pose[:3, 3]


def goal_cost(robot, region: GoalRegion, goal_set: GoalSet, q):
    """Gauss-Newton residual (r, J) of the centring cost ``0.5 |r|^2`` of one set at q.

    Points to their (nearest) primitive's centre with ``sqrt(position_weight)``, links to their
    target rotations (rotation vector) and axes to their planes with
    ``sqrt(orientation_weight)``, joints to their interval centres with
    ``sqrt(position_weight)`` (rad counted like m). The `GoalRegion.target` pose cost is
    separate (`ccdrake.program`'s pose-goal term).
    """
    q = np.asarray(q, dtype=float)
    n = q.shape[0]
    wp, wo = math.sqrt(region.position_weight), math.sqrt(region.orientation_weight)
    rs, Js = [], []
    if wp > 0:
        for pc in goal_set.position:
            p, Jp, _ = _point_and_jacobian(robot, q, pc.link, pc.offset)
            rs.append(wp * (p - _centre(_nearest(pc, p)))), Js.append(wp * Jp)
        for jc in goal_set.joints:
            e = np.zeros((1, n))
            e[0, jc.index] = wp
            mid = jc.position + 0.5 * (jc.above - jc.below)
            rs.append(np.array([wp * (q[jc.index] - mid)])), Js.append(e)
    if wo > 0:
        for oc in goal_set.orientation:
            X = robot.frame_pose(q, oc.link)
            Jw = robot.frame_jacobian(q, oc.link)[:3]
            phi = rotation_vector(oc.rotation.T @ X[:3, :3])
            # Axes with a free tolerance (>= pi) carry no pull.
            w = np.where(oc.tolerance < math.pi, wo, 0.0)
            Jphi = _left_jacobian_inverse(phi) @ oc.rotation.T @ Jw
            rs.append(w * phi), Js.append(w[:, None] * Jphi)
        for ac in goal_set.axes:
            X = robot.frame_pose(q, ac.link)
            Jw = robot.frame_jacobian(q, ac.link)[:3]
            a = X[:3, :3] @ ac.axis
            rs.append(np.array([wo * float(a @ ac.normal)]))
            Js.append(wo * (np.cross(a, ac.normal) @ Jw)[None, :])
    if not rs:
        return np.zeros(0), np.zeros((0, n))
    return np.concatenate(rs), np.vstack(Js)


# ----------------------------------------------------------------------------- validator view
@dataclass(frozen=True)
class GoalCheck:
    """Whether a configuration reaches a goal region (`satisfied`).

    ok : some alternative holds (up to `EXACT_TOL`, `ANGLE_TOL`, `JOINT_TOL`).
    distance : of the best alternative, the largest distance (m) from a constrained point to its
        region (0 when inside).
    angle : of the best alternative, the largest orientation or axis excess over its tolerance
        (rad).
    joint : of the best alternative, the largest joint excess over its interval (rad or m).
    message : what is missed, per constraint (empty when ok).
    alternative : index of the best alternative (the one that holds, else the nearest).
    """

    ok: bool
    distance: float
    message: str
    angle: float = 0.0
    joint: float = 0.0
    alternative: int = 0
    details: tuple = field(default=(), repr=False)

    def __iter__(self):  # ok, distance, message = satisfied(...)
        return iter((self.ok, self.distance, self.message))

    def as_dict(self) -> dict:
        return {"ok": bool(self.ok), "distance": float(self.distance), "angle": float(self.angle),
                "joint": float(self.joint), "alternative": int(self.alternative),
                "message": self.message}


def check_set(robot, goal_set: GoalSet, q) -> GoalCheck:
    """Exact check of one goal set at q (frame poses only, no Jacobians)."""
    q = np.asarray(q, dtype=float)
    dist = angle = joint = 0.0
    ok = True
    parts = []
    for pc in goal_set.position:
        p, _, _ = _point_and_jacobian(robot, q, pc.link, pc.offset, jac=False)
        d = min(point_distance(r, p) for r in pc.regions)
        dist = max(dist, d)
        if d > EXACT_TOL:
            ok = False
            parts.append(f"{pc.link} point {np.round(pc.offset, 4).tolist()} is {d * 1e3:.2f} mm "
                         f"from its region")
    for oc in goal_set.orientation:
        e = np.abs(_orientation_error(oc, robot.frame_pose(q, oc.link)[:3, :3]))
        exc = float(np.max(np.maximum(e - oc.tolerance, 0.0)))
        angle = max(angle, exc)
        if exc > ANGLE_TOL:
            ok = False
            parts.append(f"{oc.link} orientation error {np.round(e, 4).tolist()} rad exceeds the "
                         f"tolerance {np.round(oc.tolerance, 4).tolist()} by {exc:.4g} rad")
    for ac in goal_set.axes:
        a = robot.frame_pose(q, ac.link)[:3, :3] @ ac.axis
        tilt = math.asin(min(1.0, abs(float(a @ ac.normal))))
        exc = max(tilt - ac.max_angle, 0.0)
        angle = max(angle, exc)
        if exc > ANGLE_TOL:
            ok = False
            parts.append(f"{ac.link} axis {np.round(ac.axis, 3).tolist()} is "
                         f"{math.degrees(tilt):.2f} deg off its plane (allowed "
                         f"{math.degrees(ac.max_angle):.2f})")
    for jc in goal_set.joints:
        v = float(q[jc.index])
        exc = max(jc.position - jc.below - v, v - jc.position - jc.above, 0.0)
        joint = max(joint, exc)
        if exc > JOINT_TOL:
            ok = False
            parts.append(f"joint {jc.name or jc.index} = {v:.5g} is {exc:.4g} outside "
                         f"[{jc.position - jc.below:.5g}, {jc.position + jc.above:.5g}]")
    return GoalCheck(ok, dist, "; ".join(parts), angle, joint)


def satisfied(robot, goal, q) -> GoalCheck:
    """Whether configuration q (n,) reaches ``goal`` (a GoalRegion: any alternative).

    A joint goal (array) or a PoseGoal is not a region: ProblemError (their ends are checked by
    the validator's own end check).
    """
    if not isinstance(goal, GoalRegion):
        raise ProblemError(f"goals.satisfied needs a GoalRegion; got {type(goal).__name__}")
    checks = [check_set(robot, s, q) for s in goal.alternatives]
    best = min(range(len(checks)),
               key=lambda i: (not checks[i].ok, checks[i].distance + checks[i].angle
                              + checks[i].joint))
    c = checks[best]
    msg = c.message
    if not c.ok and len(checks) > 1:
        msg = f"none of {len(checks)} alternatives holds; nearest (#{best}): {msg}"
    return GoalCheck(c.ok, c.distance, msg, c.angle, c.joint, best, tuple(checks))


def order_alternatives(robot, goal: GoalRegion, q) -> list[int]:
    """Alternative indices, nearest to configuration q first (distance + angle + joint excess)."""
    checks = [check_set(robot, s, q) for s in goal.alternatives]
    return sorted(range(len(checks)),
                  key=lambda i: (checks[i].distance + checks[i].angle + checks[i].joint, i))


def region_target(goal) -> PoseGoal | None:
    """The reference-pose cost of a goal: a PoseGoal itself, a GoalRegion's target, else None."""
    if isinstance(goal, PoseGoal):
        return goal
    if isinstance(goal, GoalRegion):
        return goal.target
    return None
