"""The path optimisation problem of eqs. (7) and (8): one Drake MathematicalProgram per stage.

Decision variables X_1..X_T (T x n, waypoint-major). Cost: ``sum_t ||X_{t+1} - X_t||^2``
(eq. 7) as T - 1 quadratic costs, optionally a Cartesian path-length term
``w sum_t ||p(X_{t+1}) - p(X_t)||^2`` of a frame, and for a pose goal or a goal region a
task-space cost on X_T. Start fixed, goal fixed (joint goal) or free inside its region (goal
rows on X_T), joint limits, optional joint-step bounds and, for a nonholonomic car, its arc
kinematics. The collision constraint ``SDF^alpha_{V_k + V^l_k} >= d_hat`` (eq. 8, split as
eqs. 9-10) is a Drake evaluator (`CollisionConstraint`) over every waypoint.

Two objects, both values:

* `PathTemplate`: what does not change between the stages of one plan at a given T (scene,
  robot, collision model, safe distance and its end ramp, goal, costs). It holds the program
  without its collision constraint.
* `StageProgram` (``template.stage(env, arc_margin)``): one subproblem of Algorithm 2: the
  template's program cloned plus the collision constraint of environment ``env`` (fixed
  objects, interpolated pairs and their alphas). Because it is a Drake program, SNOPT, IPOPT or
  our SQP (`ccdrake.solvers.SqpSolver`) solve the very same statement.

Each stage program also carries its *fast routes*: for the collision constraint, the goal rows
and the car's kinematics, an object whose ``rows(x)`` gives every row of the SQP's linearisation
at once (every near (sample, piece, object) pair as its own row, which Drake's fixed-size view
cannot express); for the task-space costs, ``residual(x)`` (Gauss-Newton). `SqpSolver` reads
them once per program (`ccdrake.solvers.nlp.ProgramNlp`); any other Drake solver uses the
evaluators themselves (the collision constraint's Drake view is, per (sample, piece), the
minimum over objects of ``value - threshold``, with AutoDiff gradients).

Between waypoints: with ``midpoints`` (segment rows) the constraint is also imposed on the swept
hull of every robot piece between consecutive waypoints (`CollisionModel.query` with
``segments``), its gradient split between the two waypoints by the witness point's weights, so
the path cannot tunnel through a thin object between waypoints. A joint-space step moves robot
points on arcs, which leave the hull of the two end placements: with ``arc_margin`` each step's
segment rows keep the measured sagitta of their piece on top of the safe distance (without it a
path the SQP called feasible at 0.5 mm penetrated under the dense validator).

End states may sit closer to obstacles than d_hat (MoveIt goals 1-10 mm from objects). The
threshold is ramped near the ends: waypoint at distance i (in steps) from an end whose clearance
is c < d_hat gets ``min(d_hat, c_ramp + (d_hat - c_ramp) * i / ramp)`` with ``c_ramp = max(c, 0)``
times 0.9; `PathTemplate.end_handling` records what was done.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.solvers import MathematicalProgram, QuadraticCost

from ccdrake import goals
from ccdrake.collision import CollisionModel, Contacts
from ccdrake.environment import Environment
from ccdrake.errors import ProblemError
from ccdrake.scenes.model import GoalRegion, Scene
from ccdrake.solvers.nlp import Rows

log = logging.getLogger(__name__)

#: Descriptions of the program's evaluators (one of each per program), the keys of the routes.
COLLISION = "ccdrake_collision"
KINEMATICS = "ccdrake_car_kinematics"
GOAL_ROWS = "ccdrake_goal_region"
GOAL_COST = "ccdrake_goal_region_cost"
POSE_COST = "ccdrake_pose_goal"
PATH_LENGTH = "ccdrake_path_length"


@dataclass
class EndHandling:
    """How the safe distance was relaxed near the fixed ends (reported in the result)."""

    start_clearance: float
    goal_clearance: float
    ramp_waypoints: int
    relaxed_start: bool
    relaxed_goal: bool

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass
class CollisionRows:
    """The SQP's rows of one path: ``c + J dX >= 0`` (c (R,), J sparse (R, T*n)), and for each
    row its contact (kind, waypoints, piece, object, ...) as `ccdrake.collision.Contacts`."""

    c: np.ndarray
    J: sp.csr_matrix
    contacts: Contacts


def _inject(x, val, grad_rows):
    """Drake's evaluator return: ``val`` itself for a float x, AutoDiff with ``grad_rows @ dx``
    for an AutoDiff x (``grad_rows`` (m, len(x)))."""
    if x.dtype != object:
        return val
    return InitializeAutoDiff(val, grad_rows @ ExtractGradient(x))


def _values(x) -> np.ndarray:
    return ExtractValue(x).reshape(-1) if x.dtype == object else np.asarray(x, dtype=float)


class CollisionConstraint:
    """The collision constraint of eq. (8) of one stage: ``template``'s robot and objects in
    environment ``env``, with or without the arcs' margin (see the module docstring)."""

    description = COLLISION

    def __init__(self, template: PathTemplate, env: Environment, arc_margin: bool) -> None:
        if not isinstance(env, Environment):
            raise ProblemError(f"a stage needs an Environment; got {type(env).__name__}")
        self.template, self.env, self.arc_margin = template, env, bool(arc_margin)
        self.n_evals = 0
        self._memo: list = []

    # --- the SQP's view: all near pairs as rows
    def rows(self, x: np.ndarray) -> Rows:
        """Rows ``lo <= c + J dx <= hi`` at the flat path x (T*n): every near pair ``>= 0``,
        keyed by contact (kind, waypoints, piece, object, rank) for dual warm starts."""
        tp = self.template
        r = self.evaluate(np.asarray(x, dtype=float).reshape(tp.T, tp.n))
        R = r.c.shape[0]
        return Rows(r.c, r.J, np.zeros(R), np.full(R, np.inf), _row_keys(r.contacts))

    def evaluate(self, X_full: np.ndarray) -> CollisionRows:
        """The rows at path X (T, n), as `CollisionRows`. The last two evaluations are memoised
        (a stage's feasibility check and the SQP's first evaluation ask for the same path)."""
        X_full = np.asarray(X_full, dtype=float)
        key = (X_full.shape, X_full.tobytes())
        for k, val in self._memo:
            if k == key:
                return val
        out = self._evaluate(X_full)
        self._memo = [(key, out)] + self._memo[:1]
        return out

    def _evaluate(self, X_full: np.ndarray) -> CollisionRows:
        tp = self.template
        T, n = tp.T, tp.n
        bulge = None
        if self.arc_margin and tp.kinematics is not None:  # a car drives true arcs
            bulge = tp.kinematics.bulge(X_full)
        ct = tp.collision.query(X_full, tp.d_hat, env=self.env, ramp=tp.waypoint_frac,
                                arc_margin=self.arc_margin and bulge is None, bulge=bulge,
                                segments=tp.midpoints)
        self.n_evals += 1
        a, b = ct.waypoint, ct.waypoint_b
        seg = b >= 0
        keep = tp.free_mask[a] | (seg & tp.free_mask[np.maximum(b, 0)])
        ct = ct.select(keep)
        c = ct.value - ct.threshold
        a, b, seg = ct.waypoint, ct.waypoint_b, ct.waypoint_b >= 0
        R = c.shape[0]
        rows = np.repeat(np.arange(R), n)
        cols_a = (a[:, None] * n + np.arange(n)).ravel()
        sr = np.flatnonzero(seg)
        rows_b = np.repeat(sr, n)
        cols_b = (b[sr, None] * n + np.arange(n)).ravel()
        J = sp.csr_matrix(
            (np.concatenate([ct.grad.ravel(), ct.grad_b[sr].ravel()]),
             (np.concatenate([rows, rows_b]), np.concatenate([cols_a, cols_b]))),
            shape=(R, T * n),
        )
        return CollisionRows(c, J, ct)

    def interpolated_violated(self, X: np.ndarray, tol: float) -> bool:
        """Whether any interpolated (leaf) row is violated by more than ``tol`` at path X."""
        from ccdrake.environment import INTERPOLATED

        r = self.evaluate(X)
        return bool(np.any(r.c[r.contacts.kind == INTERPOLATED] < -tol))

    # --- Drake's view: fixed size, min over objects per (sample, piece)
    def num_outputs(self) -> int:
        tp = self.template
        n_samples = tp.T + (tp.T - 1 if tp.midpoints else 0)
        return n_samples * tp.collision.n_pieces

    def drake_eval(self, x):
        """Value (and AutoDiff gradient) of the fixed-size constraint vector at flat x (T*n)."""
        tp = self.template
        r = self.evaluate(_values(x).reshape(tp.T, tp.n))
        c, J, ct = r.c, r.J, r.contacts
        # Map each row to its (sample, piece) slot and take the min; a slot with no near pair is
        # inactive (the broadphase margin, the largest slack a row can report).
        n_slots = self.num_outputs()
        out = np.full(n_slots, tp.inactive_slack)
        sample = np.where(ct.waypoint_b >= 0, tp.T + ct.waypoint, ct.waypoint)
        slot = (sample * tp.collision.n_pieces + ct.piece).astype(np.int64)
        order = np.argsort(c, kind="stable")
        slots, first = np.unique(slot[order], return_index=True)
        best = order[first]  # the row with the smallest value in each slot
        out[slots] = c[best]
        if x.dtype != object:
            return out
        Jout = np.zeros((n_slots, tp.T * tp.n))
        Jout[slots] = J[best].toarray()
        return _inject(x, out, Jout)


def _row_keys(ct: Contacts) -> np.ndarray:
    """(R,) int64 keys of collision rows by (kind, waypoint, waypoint_b, piece, other, rank
    within that tuple), constant across calls for the same contact."""
    base = ((((ct.kind.astype(np.int64) * 1024 + ct.waypoint) * 1025 + (ct.waypoint_b + 1))
             * 256 + ct.piece) * 4096 + ct.other)
    order = np.argsort(base, kind="stable")
    sb = base[order]
    first = np.r_[0, np.flatnonzero(np.diff(sb)) + 1]
    rank_sorted = np.arange(sb.size) - np.repeat(first, np.diff(np.r_[first, sb.size]))
    rank = np.empty_like(rank_sorted)
    rank[order] = rank_sorted
    return base * 64 + np.minimum(rank, 63)


# ---------------------------------------------------------------------------- routes of X_T
class _LastWaypoint:
    """Base of the routes on the final waypoint X_T (their binding's variables are X_T)."""

    def __init__(self, template: PathTemplate) -> None:
        self.template = template


class GoalRowsRoute(_LastWaypoint):
    """The goal set's rows on X_T (`ccdrake.goals.goal_rows`), the region shrunk by the margins;
    Drake's view is a fixed-size vector >= 0 (see `drake_eval`)."""

    description = GOAL_ROWS

    def rows(self, q) -> Rows:
        tp = self.template
        c, J, lo, hi = goals.goal_rows(tp.robot, tp.goal_set, np.asarray(q, float), tp.goal_margins)
        return Rows(c, sp.csr_matrix(J), lo, hi)

    def num_outputs(self) -> int:
        return self.drake_eval(np.asarray(self.template.scene.start, dtype=float)).shape[0]

    def drake_eval(self, q):
        """The rows as a fixed-size vector >= 0: (c - lo, hi - c), an infinite bound giving a
        constant 1, padded to 3 rows per position constraint (box 3, sphere 1, cylinder 2) so
        the nearest primitive may change between evaluations."""
        tp = self.template
        qv = _values(q)
        c, J, lo, hi = goals.goal_rows(tp.robot, tp.goal_set, qv, tp.goal_margins)
        rows_per = {"box": 3, "sphere": 1, "cylinder": 2}
        blocks, k = [], 0  # (first row, end row, padding rows): one per position constraint
        for pc in tp.goal_set.position:
            p, _, _ = goals._point_and_jacobian(tp.robot, qv, pc.link, pc.offset, jac=False)
            r = rows_per[goals._nearest(pc, p).kind]
            blocks.append((k, k + r, 3 - r))
            k += r
        blocks.append((k, c.shape[0], 0))
        vals, grads = [], []
        for a, b, extra in blocks:
            for side, bound in ((1.0, lo[a:b]), (-1.0, hi[a:b])):
                fin = np.isfinite(bound)
                vals.append(np.where(fin, side * (c[a:b] - np.where(fin, bound, 0.0)), 1.0))
                grads.append(np.where(fin[:, None], side * J[a:b], 0.0))
            if extra:
                vals.append(np.ones(2 * extra)), grads.append(np.zeros((2 * extra, tp.n)))
        return _inject(q, np.concatenate(vals), np.vstack(grads))


class _ResidualCost(_LastWaypoint):
    """A least-squares cost ``0.5 |r(x)|^2``; a subclass gives ``residual(x) -> (r, J)`` (the
    SQP's Gauss-Newton route) and this gives ``drake_eval`` (value, exact gradient ``J'r``)."""

    def drake_eval(self, x):
        r, J = self.residual(_values(x))
        val = np.array([0.5 * float(r @ r)])
        if x.dtype != object:
            return float(val[0])
        return _inject(x, val, (J.T @ r)[None, :]).ravel()[0]


class GoalCostRoute(_ResidualCost):
    """The goal region's centring cost on X_T (`ccdrake.goals.goal_cost`)."""

    description = GOAL_COST

    def residual(self, q):
        tp = self.template
        return goals.goal_cost(tp.robot, tp.goal_region, tp.goal_set, np.asarray(q, float))


class PoseCostRoute(_ResidualCost):
    """A pose goal's task-space cost on X_T: position and rotation-vector errors, weighted."""

    description = POSE_COST

    def residual(self, q):
        tp = self.template
        g = tp.pose_goal
        X = tp.robot.frame_pose(q, g.frame)
        Jw = tp.robot.frame_jacobian(q, g.frame)  # rows: angular, translational
        rp = X[:3, 3] - g.pose[:3, 3]
        rr = goals.rotation_vector(X[:3, :3] @ g.pose[:3, :3].T)
        wp, wo = np.sqrt(g.position_weight), np.sqrt(g.orientation_weight)
        r = np.concatenate([wp * rp, wo * rr])
        J = np.vstack([wp * Jw[3:], wo * Jw[:3]])  # small-angle Jacobian of the log map
        return r, J


class PathLengthRoute(_ResidualCost):
    """``w sum_t |p(X_{t+1}) - p(X_t)|^2`` of a frame's origin over the whole path, as the
    residual ``sqrt(2 w) (p(X_{t+1}) - p(X_t))`` (binding: all of X)."""

    description = PATH_LENGTH

    def residual(self, x):
        tp = self.template
        T, n = tp.T, tp.n
        X = np.asarray(x, dtype=float).reshape(T, n)
        P = np.stack([tp.robot.frame_pose(q, tp.path_length_frame)[:3, 3] for q in X])
        Jp = np.stack([tp.robot.frame_jacobian(q, tp.path_length_frame)[3:] for q in X])
        s = np.sqrt(2.0 * tp.path_length_weight)
        r = s * (P[1:] - P[:-1]).reshape(-1)
        # Block (t, t+1) = J_{t+1}, block (t, t) = -J_t of r_t = p(X_{t+1}) - p(X_t).
        i = np.arange(3 * (T - 1))[:, None].repeat(n, axis=1)
        t_of, col = i // 3, np.arange(n)[None, :]
        data = s * np.concatenate([Jp[1:].reshape(-1, n), -Jp[:-1].reshape(-1, n)])
        J = sp.csr_matrix((data.ravel(), (np.concatenate([i, i]).ravel(),
                                          np.concatenate([(t_of + 1) * n + col,
                                                          t_of * n + col]).ravel())),
                          shape=(3 * (T - 1), T * n))
        return r, J


class KinematicsRoute:
    """A nonholonomic car's arc kinematics (`ccdrake.nonholonomic.CarKinematics`) on X."""

    description = KINEMATICS

    def __init__(self, kinematics, T: int) -> None:
        self.kinematics, self.T = kinematics, int(T)

    def rows(self, x) -> Rows:
        c, J, lo, hi = self.kinematics.rows(np.asarray(x, dtype=float).reshape(self.T, -1))
        return Rows(c, J, lo, hi)

    def drake_eval(self, x):
        return self.kinematics.drake_eval(x)


# ---------------------------------------------------------------------------- the statements
@dataclass
class StageProgram:
    """One subproblem of Algorithm 2 as a Drake program (see the module docstring).

    prog : the MathematicalProgram; X : (T, n) its decision variables; collision : the stage's
    `CollisionConstraint`; constraint_routes / cost_routes : description -> fast route, in the
    order the SQP stacks their rows; template : the `PathTemplate` it was made from.
    """

    prog: MathematicalProgram
    X: np.ndarray
    collision: CollisionConstraint
    constraint_routes: dict
    cost_routes: dict
    template: PathTemplate

    @property
    def env(self) -> Environment:
        return self.collision.env

    def max_violation(self, X: np.ndarray) -> float:
        """Largest violation (m, rad) at path X of the rows the SQP sees: collision, the car's
        kinematics, the goal rows on X_T, the joint-step bounds."""
        X = np.asarray(X, dtype=float)
        worst = 0.0
        for name, route in self.constraint_routes.items():
            x = X[-1] if name == GOAL_ROWS else X.reshape(-1)
            r = route.rows(x)
            if r.c.size:
                worst = max(worst, float(np.max(np.maximum(r.lo - r.c, r.c - r.hi))))
        tp = self.template
        if tp.step_limit is not None:
            worst = max(worst, float(np.max(np.abs(np.diff(X, axis=0)) - tp.step_limit)))
        return worst


class PathTemplate:
    """Eq. (7)/(8) for one scene at T waypoints, without the stage's collision constraint.

    scene, robot (`ccdrake.robots.RobotModel`), collision (`CollisionModel`), T waypoints,
    d_hat safe distance (m); see `ccdrake.planner.PlanSettings` for the keyword arguments.
    """

    def __init__(
        self,
        scene: Scene,
        robot,
        collision: CollisionModel,
        T: int,
        d_hat: float,
        *,
        midpoints: bool = True,
        end_ramp: int = 3,
        path_length_weight: float = 0.0,
        path_length_frame: str = "panda_hand_tcp",
        start_clearance: float = np.inf,
        goal_clearance: float = np.inf,
        step_limit: np.ndarray | None = None,
        goal_set: int = 0,
        goal_rows: bool = True,
        goal_margins: goals.GoalMargins | None = None,
    ) -> None:
        if T < 3:
            raise ProblemError(f"the path needs at least 3 waypoints; got T={T}")
        self.scene, self.robot, self.collision = scene, robot, collision
        self.inactive_slack = float(collision.settings.margin)
        self.T, self.n = int(T), robot.n_dof
        self.d_hat = float(d_hat)
        self.midpoints = bool(midpoints)
        # Goal regions (issue 8): a GoalRegion's alternative ``goal_set`` is imposed as hard rows
        # on X_T (``goal_rows``) plus a centring cost; its ``target`` is the pose-goal cost.
        self.goal_region = scene.goal if isinstance(scene.goal, GoalRegion) else None
        self.goal_set = None if self.goal_region is None else self.goal_region.alternatives[goal_set]
        self.goal_rows_on = bool(goal_rows) and self.goal_set is not None
        self.goal_margins = goal_margins or goals.GoalMargins()
        self.pose_goal = goals.region_target(scene.goal)
        self.free_end = self.pose_goal is not None or self.goal_region is not None
        self.path_length_weight = float(path_length_weight)
        self.path_length_frame = path_length_frame
        T, n = self.T, self.n
        self.free_mask = np.ones(T, dtype=bool)
        self.free_mask[0] = False
        if not self.free_end:
            self.free_mask[-1] = False
        self.waypoint_frac, self.end_handling = _end_ramp(T, self.d_hat, end_ramp,
                                                          start_clearance, goal_clearance)
        self.step_limit = None if step_limit is None else np.asarray(step_limit, dtype=float)
        if self.step_limit is not None and (self.step_limit.shape != (n,)
                                            or not np.all(self.step_limit > 0)):
            raise ProblemError(f"step_limit must be ({n},) positive; got {step_limit!r}")
        from ccdrake.nonholonomic import CarKinematics

        self.kinematics = CarKinematics.for_scene(scene)
        self._build()

    def _build(self) -> None:
        """The template program: variables, costs, bounds, goal and kinematic rows."""
        T, n, scene, robot = self.T, self.n, self.scene, self.robot
        prog = MathematicalProgram()
        X = prog.NewContinuousVariables(n, T, "X").T  # column-major storage: waypoint-major
        self.prog, self.X = prog, X
        I = np.eye(n)
        step = QuadraticCost(2.0 * np.block([[I, -I], [-I, I]]), np.zeros(2 * n), 0.0,
                             is_convex=True)  # ||X_{t+1} - X_t||^2, eq. (7)
        for t in range(T - 1):
            prog.AddCost(step, np.concatenate([X[t], X[t + 1]]))
        prog.AddBoundingBoxConstraint(np.tile(robot.lower, T), np.tile(robot.upper, T),
                                      X.reshape(-1))
        prog.AddBoundingBoxConstraint(scene.start, scene.start, X[0])
        if not self.free_end:
            prog.AddBoundingBoxConstraint(scene.goal, scene.goal, X[-1])
        if self.step_limit is not None:  # |X_{t+1} - X_t| <= step_limit (`discretization`)
            Dt = sp.diags([-np.ones(T - 1), np.ones(T - 1)], [0, 1], shape=(T - 1, T))
            D = sp.kron(Dt, sp.eye(n), format="csc")  # rows: step t, joint j
            lim = np.tile(self.step_limit, T - 1)
            prog.AddLinearConstraint(D, -lim, lim, X.reshape(-1))
        self.cost_routes: dict = {}
        self.constraint_routes: dict = {}
        if self.pose_goal is not None:
            self._add_cost(PoseCostRoute(self), X[-1])
        if self.goal_set is not None:  # goal region: centring cost and (one-sided) rows on X_T
            self._add_cost(GoalCostRoute(self), X[-1])
        if self.path_length_weight > 0:
            self._add_cost(PathLengthRoute(self), X.reshape(-1))
        if self.kinematics is not None:
            route = KinematicsRoute(self.kinematics, T)
            lo, hi = self.kinematics.bounds(T)
            prog.AddConstraint(route.drake_eval, lo, hi, X.reshape(-1),
                               description=route.description)
            self.constraint_routes[route.description] = route
        if self.goal_rows_on:
            route = GoalRowsRoute(self)
            m = route.num_outputs()
            prog.AddConstraint(route.drake_eval, np.zeros(m), np.full(m, np.inf), X[-1],
                               description=route.description)
            self.constraint_routes[route.description] = route

    def _add_cost(self, route, variables) -> None:
        self.prog.AddCost(route.drake_eval, variables, description=route.description)
        self.cost_routes[route.description] = route

    def stage(self, env: Environment, arc_margin: bool = False) -> StageProgram:
        """The subproblem of environment ``env`` (eq. 8): the template plus its collision
        constraint. ``arc_margin``: segment rows keep the arcs' sagitta (module docstring)."""
        con = CollisionConstraint(self, env, arc_margin)
        prog = self.prog.Clone()
        m = con.num_outputs()
        prog.AddConstraint(con.drake_eval, np.zeros(m), np.full(m, np.inf), self.X.reshape(-1),
                           description=con.description)
        # Row order of the SQP's linearisation: collision, then the car, then the goal.
        routes = {con.description: con, **self.constraint_routes}
        return StageProgram(prog, self.X, con, routes, dict(self.cost_routes), self)

    def straight_line(self, goal_q=None) -> np.ndarray:
        """Initial path ignoring collisions: linear in joint space (Algorithm 2, line 3)."""
        q1 = self.scene.goal if goal_q is None else goal_q
        s = np.linspace(0, 1, self.T)[:, None]
        return (1 - s) * self.scene.start + s * np.asarray(q1, dtype=float)


def _end_ramp(T, d_hat, end_ramp, start_clearance, goal_clearance):
    """Fractions of d_hat per waypoint (T,) near ends closer than d_hat, and `EndHandling`."""
    frac = np.ones(T)
    ramp = max(int(end_ramp), 1)
    relaxed = []
    for clearance, idx in ((start_clearance, np.arange(T)), (goal_clearance, np.arange(T)[::-1])):
        if np.isfinite(clearance) and clearance < d_hat:
            c0 = 0.9 * max(clearance, 0.0) / d_hat
            f = np.minimum(1.0, c0 + (1 - c0) * np.arange(T) / ramp)
            frac[idx] = np.minimum(frac[idx], f)
            relaxed.append(True)
        else:
            relaxed.append(False)
    return frac, EndHandling(float(start_clearance), float(goal_clearance), ramp, *relaxed)
