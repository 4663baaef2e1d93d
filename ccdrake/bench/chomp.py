"""CHOMP (Ratliff, Zucker, Bagnell and Srinivasa, ICRA 2009), written here as a baseline: ``chomp``.

The trajectory is xi = (q_1 .. q_N), N interior waypoints between the fixed start q_0 and goal
q_{N+1}. With K the first-difference matrix, A = K^T K and e the end terms,

    U(xi) = F_smooth + lambda F_obs,   F_smooth = 1/2 || K xi + e ||^2                (paper eq. 2)
    F_obs = sum_t sum_u c(x_u(q_t)) ||x_u'||                                           (eq. 3)

where u runs over robot body points; here they are the witness points of our signed-distance
rows (`CollisionModel.query`: every robot piece near an object within ``epsilon``), x_u' their
workspace velocity (central differences of the body-fixed point at q_{t-1}, q_{t+1}) and c the
obstacle cost of the signed distance d (eq. 19 of the journal version):

    c(d) = -d + eps / 2            d < 0
           (d - eps)^2 / (2 eps)   0 <= d <= eps
           0                       d > eps

The functional gradient of F_obs at q_t is (eq. 4)

    sum_u J_u^T ||x_u'|| [ (I - xh' xh'^T) grad c - c kappa ],  kappa = (I - xh' xh'^T) x_u'' / ||x_u'||^2

with J_u the translational Jacobian of the point and xh' = x_u' / ||x_u'||. The covariant
update (eq. 5) is xi <- xi - (1 / eta) A^{-1} grad U: the metric A spreads a local push over the
whole trajectory smoothly. Beyond the paper: the step is scaled down so no joint moves more than
``max_step`` per iteration, waypoints are clipped to the joint limits, self-collision rows add
``c'(d) grad d`` (no velocity weighting), and with ``segments`` the rows of the swept hull between
consecutive waypoints (our continuous check) add the same plain term to both ends, so thin
objects are not skipped between waypoints. It stops at the first iterate whose rows all have
d >= ``clearance`` (CHOMP's own collision check) or at the time or iteration limit.
Deterministic: the seed is not used.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
from scipy.linalg import cho_factor, cho_solve

from ccdrake.bench.methods import SOLVED, MethodResult, apply_overrides
from ccdrake.errors import ProblemError, SettingsError
from ccdrake.settings import check_fields


@dataclass(frozen=True)
class ChompSettings:
    """Settings of CHOMP.

    waypoints : N + 2 waypoints including start and goal [48].
    epsilon : distance at which the obstacle cost starts, m [0.03].
    obstacle_weight : lambda, weight of F_obs against F_smooth [20].
    eta : the update's regularisation (inverse step size) [1.0].
    max_step : largest joint change per iteration, rad (or m) [0.05].
    max_iter : iterations [2000].
    clearance : signed distance every row must reach for CHOMP to stop, m [0.0].
    segments : also use the swept-hull rows between waypoints [True].
    """

    waypoints: int = 48
    epsilon: float = 0.03
    obstacle_weight: float = 20.0
    eta: float = 1.0
    max_step: float = 0.05
    max_iter: int = 2000
    clearance: float = 0.0
    segments: bool = True

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        if int(self.waypoints) < 3:
            raise SettingsError(f"ChompSettings.waypoints must be >= 3; got {self.waypoints!r}")
        for k in ("epsilon", "obstacle_weight", "eta", "max_step"):
            if not getattr(self, k) > 0:
                raise SettingsError(f"ChompSettings.{k} must be > 0; got {getattr(self, k)!r}")
        if int(self.max_iter) < 1:
            raise SettingsError(f"ChompSettings.max_iter must be >= 1; got {self.max_iter!r}")

    def as_dict(self) -> dict:
        return asdict(self)


def obstacle_cost(d: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """c(d) and c'(d) of the module doc, elementwise (C^1 in d)."""
    d = np.asarray(d, dtype=float)
    c = np.where(d < 0, -d + 0.5 * eps, np.where(d <= eps, (d - eps) ** 2 / (2 * eps), 0.0))
    g = np.where(d < 0, -1.0, np.where(d <= eps, (d - eps) / eps, 0.0))
    return c, g


def smoothness_matrix(n_interior: int) -> np.ndarray:
    """A = K^T K for first differences of N interior waypoints (tridiagonal 2, -1)."""
    A = 2.0 * np.eye(n_interior)
    i = np.arange(n_interior - 1)
    A[i, i + 1] = A[i + 1, i] = -1.0
    return A


def covariant_step(g: np.ndarray, A_chol, eta: float, max_step: float) -> np.ndarray:
    """-(1 / eta) A^{-1} g (eq. 5), scaled so no entry exceeds ``max_step``. g: (N, n)."""
    step = -cho_solve(A_chol, g) / eta
    big = float(np.abs(step).max()) if step.size else 0.0
    if big > max_step:
        step *= max_step / big
    return step


@dataclass
class ChompOutcome:
    """What `chomp` returns: the path (N + 2, n), whether its own check passed, iterations,
    the final minimum row distance (m), and the cost history (F_smooth, F_obs) per iteration."""

    path: np.ndarray
    collision_free: bool
    iterations: int
    min_distance: float
    history: list


def _body_point_motion(poses: np.ndarray, t: np.ndarray, body: np.ndarray, p_w: np.ndarray):
    """Velocity and acceleration (central differences) of world points p_w fixed on bodies at
    waypoints t (1 <= t <= T-2) of the pose table poses (T, B, 4, 4)."""
    X = poses[t, body]  # (R, 4, 4)
    p_b = np.einsum("rji,rj->ri", X[:, :3, :3], p_w - X[:, :3, 3])
    Xm, Xp = poses[t - 1, body], poses[t + 1, body]
    pm = np.einsum("rij,rj->ri", Xm[:, :3, :3], p_b) + Xm[:, :3, 3]
    pp = np.einsum("rij,rj->ri", Xp[:, :3, :3], p_b) + Xp[:, :3, 3]
    return 0.5 * (pp - pm), pp - 2.0 * p_w + pm


def chomp(col, q_start, q_goal, settings: ChompSettings | None = None, *,
          time_limit: float = 10.0, init: np.ndarray | None = None) -> ChompOutcome:
    """Run CHOMP on a `CollisionModel` ``col`` (its robot, objects all fixed) between two
    configurations; ``init`` (N + 2, n) replaces the straight-line initial trajectory."""
    from ccdrake.collision import FIXED, SELF

    s = settings or ChompSettings()
    t0 = time.perf_counter()
    robot = col.robot
    q0, q1 = np.asarray(q_start, float), np.asarray(q_goal, float)
    T = int(s.waypoints)
    if init is None:
        X = np.linspace(q0, q1, T)
    else:
        X = np.array(init, dtype=float)
        if X.shape != (T, robot.n_dof):
            raise ProblemError(f"chomp: init must be ({T}, {robot.n_dof}); got {X.shape}")
        X[0], X[-1] = q0, q1
    N = T - 2
    A = smoothness_matrix(N)
    A_chol = cho_factor(A)
    lo, hi = robot.lower, robot.upper
    history = []
    it = 0
    dmin = -np.inf
    free = False
    while True:
        c = col.query(X, 0.0, margin=s.epsilon, segments=s.segments)
        seg = c.waypoint_b >= 0
        dmin = float(c.value.min()) if len(c) else np.inf
        free = dmin >= s.clearance
        f_smooth = 0.5 * float(np.sum(np.diff(X, axis=0) ** 2))
        cost, dcost = obstacle_cost(c.value, s.epsilon)
        grad = np.zeros_like(X)
        # Fixed-object waypoint rows: the functional gradient of eq. (4).
        w = np.flatnonzero((~seg) & (c.kind == FIXED) & (c.waypoint > 0) & (c.waypoint < T - 1))
        f_obs = 0.0
        if w.size:
            poses = robot.body_poses(X)
            t_idx = c.waypoint[w]
            body = col.piece_body[c.piece[w]]
            xd, xdd = _body_point_motion(poses, t_idx, body, c.point[w])
            speed = np.linalg.norm(xd, axis=1)
            ok = speed > 1e-12
            xh = np.where(ok[:, None], xd / np.maximum(speed, 1e-12)[:, None], 0.0)
            P = np.eye(3)[None] - xh[:, :, None] * xh[:, None, :]
            gc = dcost[w][:, None] * c.normal[w]
            kappa = np.einsum("rij,rj->ri", P, xdd) / np.maximum(speed, 1e-12)[:, None] ** 2
            kappa[~ok] = 0.0
            speed_w = np.where(ok, speed, 1.0)  # a standing point still feels its cost
            force = speed_w[:, None] * (np.einsum("rij,rj->ri", P, gc) - cost[w][:, None] * kappa)
            axes = robot.joint_axes(X)
            if axes is not None:
                J = robot.point_jacobians_batch(axes, t_idx, body, c.point[w])
            else:  # pragma: no cover - both robots have supported joints
                J = np.stack([robot.point_jacobians(X[t], [b], [p_b])[0] for t, b, p_b in
                              zip(t_idx, body, c.point[w])])
            np.add.at(grad, t_idx, np.einsum("rjn,rj->rn", J, force))
            f_obs += float(np.sum(cost[w] * speed_w))
        # Self-collision and swept-hull rows: plain gradient c'(d) grad d on their waypoints.
        o = np.flatnonzero(seg | (c.kind == SELF))
        if o.size:
            np.add.at(grad, c.waypoint[o], dcost[o][:, None] * c.grad[o])
            sb = o[seg[o]]
            np.add.at(grad, c.waypoint_b[sb], dcost[sb][:, None] * c.grad_b[sb])
            f_obs += float(np.sum(cost[o]))
        history.append((f_smooth, f_obs))
        if free or it >= s.max_iter or time.perf_counter() - t0 > time_limit:
            break
        g_smooth = np.zeros_like(X)
        g_smooth[1:-1] = 2 * X[1:-1] - X[:-2] - X[2:]  # A xi + b
        g = g_smooth[1:-1] + s.obstacle_weight * grad[1:-1]
        step = covariant_step(g, A_chol, s.eta, s.max_step)
        X[1:-1] = np.clip(X[1:-1] + step, lo, hi)
        it += 1
    return ChompOutcome(X, bool(free), it, dmin, history)


class ChompMethod:
    """``chomp``: `chomp` on the scene's decomposition (see the module doc)."""

    name = "chomp"

    def __init__(self, overrides: dict | None = None) -> None:
        self.settings = apply_overrides(ChompSettings, overrides, "chomp")

    def solve(self, scene, time_limit: float, seed: int) -> MethodResult:
        from ccdrake.collision import CollisionModel, CollisionSettings
        from ccdrake.geometry.decompose import DecompositionSettings, decompose_scene
        from ccdrake.robots import build_robot

        t0 = time.perf_counter()
        if not isinstance(scene.goal, np.ndarray):
            return MethodResult("error", time=time.perf_counter() - t0,
                                message="CHOMP needs a joint goal (the runner derives one)")
        robot = build_robot(scene)
        objects = decompose_scene(scene, DecompositionSettings())
        col = CollisionModel(robot, objects, CollisionSettings(
            margin=self.settings.epsilon, contact_vertices=0, self_margin=self.settings.epsilon))
        t_setup = time.perf_counter() - t0
        out = chomp(col, scene.start, scene.goal, self.settings,
                    time_limit=max(1e-3, float(time_limit) - t_setup))
        total = time.perf_counter() - t0
        status = SOLVED if out.collision_free else (
            "time_limit" if total >= time_limit else "iteration_limit")
        return MethodResult(
            status, path=out.path, time=total, timings={"setup": t_setup, "optimize": total - t_setup},
            info={"iterations": out.iterations, "min_distance": out.min_distance,
                  "f_smooth": out.history[-1][0], "f_obs": out.history[-1][1]},
            message=f"{out.iterations} iterations, min row distance {out.min_distance * 1e3:.2f} mm")
