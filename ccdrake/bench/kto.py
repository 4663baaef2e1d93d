"""Drake's KinematicTrajectoryOptimization with SNOPT as a TrajOpt stand-in: ``kto``.

TrajOpt (Schulman et al. 2014, the paper's baseline) does not install here (tesseract's wheels
need a newer glibc, ../shared/PEERS.md), so this method is labelled a *stand-in*: a B-spline
path optimised by SNOPT with Drake's ``MinimumDistanceLowerBoundConstraint`` (signed distances
from SceneGraph over the scene's own shapes, self-collision included) imposed at sampled path
parameters, plus path-length and duration costs, joint position and velocity bounds, and the
start and goal as equality constraints, in two solves like Drake's examples: first without
collision constraints from the straight line, then with them from that result. Attempts with
more control points and samples follow while time remains (``attempts``); the first SNOPT
success is returned, sampled at ``output_samples`` parameters as the piecewise-linear path the
judge validates.

The plant and diagram are built from the scene like the validator's (`RobotModel.build_diagram`
with the obstacles registered as Drake shapes: primitives exactly, convex meshes as Convex,
non-convex meshes as one prism per triangle).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np

from ccdrake.bench.methods import SOLVED, MethodResult, apply_overrides
from ccdrake.errors import SettingsError
from ccdrake.settings import check_fields


@dataclass(frozen=True)
class KtoSettings:
    """Settings of the KTO stand-in.

    attempts : (control points, collision samples) per attempt, tried in order while time
        remains [((12, 50), (16, 100), (24, 200))].
    spline_order : B-spline order [4].
    min_distance : d_min of the distance constraint, m; None: the scene's safe distance capped
        at half the smaller end-state clearance (an end closer than d_min would make the
        problem infeasible) [None].
    influence_distance : pairs farther than this are ignored, m [0.05].
    path_length_weight, duration_weight : cost weights [1.0, 1.0].
    output_samples : path parameters at which the spline is sampled for the judge [200].
    dense_check : a SNOPT success counts only if no pair penetrates at any output sample
        (SceneGraph, the method's own geometry); otherwise the next attempt runs [True].
    major_chunk : SNOPT major iterations per call; calls repeat, warm-started, until SNOPT stops
        for another reason or the time is up (SNOPT 7.4 in Drake has no time limit) [40].
    snap_tolerance : the first and last samples are set to the start and goal exactly when
        within this of them (SNOPT meets the equality constraints to its tolerance), rad [1e-4].
    """

    attempts: tuple[tuple[int, int], ...] = ((12, 50), (16, 100), (24, 200))
    spline_order: int = 4
    min_distance: float | None = None
    influence_distance: float = 0.05
    path_length_weight: float = 1.0
    duration_weight: float = 1.0
    output_samples: int = 200
    dense_check: bool = True
    major_chunk: int = 40
    snap_tolerance: float = 1e-4

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        att = tuple(tuple(int(v) for v in a) for a in self.attempts)
        if not att or any(len(a) != 2 or a[0] < self.spline_order or a[1] < 2 for a in att):
            raise SettingsError(
                f"KtoSettings.attempts must be (control points >= spline_order, samples >= 2) "
                f"pairs; got {self.attempts!r}")
        object.__setattr__(self, "attempts", att)
        if self.min_distance is not None and self.min_distance < 0:
            raise SettingsError(f"KtoSettings.min_distance must be >= 0 m; got {self.min_distance}")
        if not self.influence_distance > 0:
            raise SettingsError(
                f"KtoSettings.influence_distance must be > 0 m; got {self.influence_distance}")
        if int(self.output_samples) < 2:
            raise SettingsError(f"KtoSettings.output_samples must be >= 2; got {self.output_samples}")

    def as_dict(self) -> dict:
        d = asdict(self)
        d["attempts"] = [list(a) for a in self.attempts]
        return d


def scene_diagram(scene, robot):
    """The robot, its attached object and the scene's obstacles in one Drake diagram."""
    from pydrake.geometry import ProximityProperties

    from ccdrake.robots.model import rigid
    from ccdrake.robots.shapes import drake_shapes

    def register(plant, scene_graph) -> None:
        world = plant.world_body()
        for ob in scene.obstacles:
            shapes = drake_shapes(ob.shape, ob.id, resolve=scene.resolve)
            for piece in shapes.pieces:
                plant.RegisterCollisionGeometry(world, rigid(ob.pose @ piece.X_OG), piece.shape,
                                                f"obstacle:{piece.name}", ProximityProperties())

    return robot.build_diagram(extra=register)


class KtoMethod:
    """``kto``: KinematicTrajectoryOptimization + SNOPT (a TrajOpt stand-in)."""

    name = "kto"

    def __init__(self, overrides: dict | None = None) -> None:
        self.settings = apply_overrides(KtoSettings, overrides, "kto")

    def solve(self, scene, time_limit: float, seed: int) -> MethodResult:
        from pydrake.solvers import SnoptSolver

        from ccdrake.robots import build_robot
        from ccdrake.validation import check_state

        t0 = time.perf_counter()
        st = self.settings
        if not isinstance(scene.goal, np.ndarray):
            return MethodResult("error", time=time.perf_counter() - t0,
                                message="KTO needs a joint goal (the runner derives one)")
        if not SnoptSolver().available() or not SnoptSolver().enabled():
            return MethodResult("error", time=time.perf_counter() - t0,
                                message="SNOPT is not available in this Drake build")
        robot = build_robot(scene)
        sd = scene_diagram(scene, robot)
        d_min = st.min_distance
        if d_min is None:
            c0 = check_state(scene, scene.start, robot=robot).min_clearance
            c1 = check_state(scene, scene.goal, robot=robot).min_clearance
            d_min = max(0.0, min(scene.safe_distance, 0.5 * min(c0, c1)))
        t_setup = time.perf_counter() - t0
        info = {"min_distance": d_min, "attempts": []}
        timings = {"setup": t_setup}
        best = None
        for n_ctrl, n_samples in st.attempts:
            left = float(time_limit) - (time.perf_counter() - t0)
            if left <= 0:
                break
            t1 = time.perf_counter()
            ok, path, detail = self._attempt(scene, robot, sd, d_min, n_ctrl, n_samples, left)
            detail.update({"control_points": n_ctrl, "samples": n_samples,
                           "time": time.perf_counter() - t1})
            info["attempts"].append(detail)
            best = path if path is not None else best
            if ok:
                total = time.perf_counter() - t0
                timings["optimize"] = total - t_setup
                return MethodResult(SOLVED, path=path, time=total, timings=timings, info=info,
                                    message=f"SNOPT info {detail.get('snopt_info')}")
        total = time.perf_counter() - t0
        timings["optimize"] = total - t_setup
        status = "time_limit" if total >= time_limit else "infeasible"
        return MethodResult(status, path=best, time=total, timings=timings, info=info,
                            message="no attempt converged")

    def _solve(self, prog, deadline: float):
        """SNOPT in chunks of ``major_chunk`` major iterations, warm-started from the last
        iterate, until it stops for another reason or the deadline passes (Drake's SNOPT 7.4
        has no time limit option)."""
        from pydrake.solvers import SnoptSolver, SolverOptions

        solver = SnoptSolver()
        opts = SolverOptions()
        opts.SetOption(solver.solver_id(), "Major iterations limit", int(self.settings.major_chunk))
        x0 = None
        while True:
            res = solver.Solve(prog, x0, opts)
            if int(res.get_solver_details().info) != 32 or time.perf_counter() >= deadline:
                return res
            x0 = res.GetSolution()

    def _attempt(self, scene, robot, sd, d_min, n_ctrl, n_samples, time_left):
        from pydrake.multibody.inverse_kinematics import MinimumDistanceLowerBoundConstraint
        from pydrake.planning import KinematicTrajectoryOptimization
        from pydrake.trajectories import BsplineTrajectory

        st = self.settings
        plant, ctx = sd.plant, sd.plant_context
        n = robot.n_dof
        q0, q1 = np.asarray(scene.start, float), np.asarray(scene.goal, float)
        trajopt = KinematicTrajectoryOptimization(n, int(n_ctrl), spline_order=int(st.spline_order))
        prog = trajopt.get_mutable_prog()
        trajopt.AddDurationCost(st.duration_weight)
        trajopt.AddPathLengthCost(st.path_length_weight)
        trajopt.AddPositionBounds(robot.lower, robot.upper)
        vlo = np.asarray(plant.GetVelocityLowerLimits(), float)
        vhi = np.asarray(plant.GetVelocityUpperLimits(), float)
        vlo = np.where(np.isfinite(vlo), vlo, -10.0)
        vhi = np.where(np.isfinite(vhi), vhi, 10.0)
        trajopt.AddVelocityBounds(vlo, vhi)
        trajopt.AddDurationConstraint(0.1, 60.0)
        trajopt.AddPathPositionConstraint(q0, q0, 0.0)
        trajopt.AddPathPositionConstraint(q1, q1, 1.0)
        zero = np.zeros(n)
        trajopt.AddPathVelocityConstraint(zero, zero, 0.0)
        trajopt.AddPathVelocityConstraint(zero, zero, 1.0)
        ctrl = np.linspace(q0, q1, int(n_ctrl)).T  # (n, n_ctrl)
        trajopt.SetInitialGuess(BsplineTrajectory(trajopt.basis(), [c.reshape(-1, 1) for c in ctrl.T]))
        deadline = time.perf_counter() + time_left
        res = self._solve(prog, deadline)
        detail = {"free_solve": int(res.get_solver_details().info)}
        if res.is_success():
            trajopt.SetInitialGuess(trajopt.ReconstructTrajectory(res))
        con = MinimumDistanceLowerBoundConstraint(plant, float(d_min), ctx, None,
                                                  float(d_min + st.influence_distance))
        for s in np.linspace(0.0, 1.0, int(n_samples)):
            trajopt.AddPathPositionConstraint(con, float(s))
        res = self._solve(prog, deadline)
        info = int(res.get_solver_details().info)
        detail["snopt_info"] = info
        traj = trajopt.ReconstructTrajectory(res)
        ts = np.linspace(traj.start_time(), traj.end_time(), int(st.output_samples))
        P = np.array([traj.value(t).ravel() for t in ts])
        for k, q in ((0, q0), (-1, q1)):
            if np.abs(P[k] - q).max() <= st.snap_tolerance:
                P[k] = q
        ok = bool(res.is_success())
        if ok and st.dense_check:
            worst = 0.0
            for q in P:
                sd.set_positions(q)
                for pair in sd.query_object().ComputeSignedDistancePairwiseClosestPoints(0.0):
                    worst = min(worst, pair.distance)
            detail["dense_min_distance"] = worst
            ok = worst >= 0.0
        return ok, P, detail
