"""Judging a method's path the same way for every method: `ccdrake.validate` plus endpoints.

A row counts as a success when the method claims a path (`MethodResult.claimed`) within the
time limit (a method that overruns it, as SNOPT can, fails like a timeout), the path starts at the scene's start, ends at its goal (joint goals; a pose goal is a cost, so only its
error is reported) and `ccdrake.validate` accepts it (dense 2 mm checks against the original
geometry, self-collision, joint limits). Also measured: joint-space and Cartesian path length
and the validator's minimum clearance.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ccdrake.errors import SettingsError
from ccdrake.scenes.model import GoalRegion, PoseGoal
from ccdrake.settings import check_fields


@dataclass(frozen=True)
class JudgeSettings:
    """Endpoint tolerances of the judge.

    start_tol : max |path[0] - start| per coordinate, rad or m [1e-6].
    goal_tol : max |path[-1] - goal| per coordinate for joint goals, rad or m [1e-4] (SNOPT's
        and our SQP's constraint tolerances are far below this).
    """

    start_tol: float = 1e-6
    goal_tol: float = 1e-4

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        for k in ("start_tol", "goal_tol"):
            v = getattr(self, k)
            if not (v > 0 and v != float("inf")):
                raise SettingsError(f"JudgeSettings.{k} must be a finite number > 0; got {v!r}")


def _end_error(scene, q, target) -> float:
    d = np.abs(np.asarray(q, float) - np.asarray(target, float))
    if scene.robot == "car":  # the heading: theta and theta + 2 pi k are the same pose
        d[2] = abs((d[2] + math.pi) % (2 * math.pi) - math.pi)
    return float(d.max())


def cartesian_frame(scene) -> str:
    """The frame whose travel is the Cartesian path length: the Panda's TCP, the car's body."""
    return "panda_hand_tcp" if scene.robot == "franka" else "car"


def judge(scene, result, *, robot=None, settings: JudgeSettings | None = None,
          time_limit: float | None = None) -> dict:
    """Row fields judging ``result`` (a `MethodResult`) on ``scene``; see the module doc."""
    from ccdrake.validation import validate

    st = settings or JudgeSettings()
    out = {"validated": False, "endpoints_ok": False, "success": False, "start_error": None,
           "goal_error": None, "path_length_joint": None, "path_length_cartesian": None,
           "min_clearance": None, "n_waypoints": 0, "validation_time": 0.0, "violation": None,
           "within_time": None}
    path = result.path
    if path is None:
        return out
    P = np.asarray(path, dtype=float)
    if P.ndim != 2 or P.shape[1] != scene.n_dof or P.shape[0] < 1 or not np.all(np.isfinite(P)):
        out["violation"] = f"malformed path of shape {P.shape}"
        return out
    out["n_waypoints"] = int(P.shape[0])
    out["start_error"] = _end_error(scene, P[0], scene.start)
    ok_start = out["start_error"] <= st.start_tol
    if isinstance(scene.goal, PoseGoal):
        robot = robot or _robot_of(scene)
        X = robot.frame_pose(P[-1], scene.goal.frame)
        out["goal_error"] = float(np.linalg.norm(X[:3, 3] - scene.goal.pose[:3, 3]))
        R = scene.goal.pose[:3, :3].T @ X[:3, :3]
        out["goal_rotation_error"] = float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
        ok_goal = True  # a pose goal is a cost term, not a constraint
    elif isinstance(scene.goal, GoalRegion):  # decided by the validator's goal check below
        ok_goal = True
    else:
        out["goal_error"] = _end_error(scene, P[-1], scene.goal)
        ok_goal = out["goal_error"] <= st.goal_tol
    out["endpoints_ok"] = bool(ok_start and ok_goal)
    out["path_length_joint"] = float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())
    t = time.perf_counter()
    val = validate(scene, P, robot=robot, check_ends=False)  # ends: checked above (heading mod 2 pi)
    out["validation_time"] = time.perf_counter() - t
    out["validated"] = bool(val.valid)
    if val.goal is not None:  # a goal region: the validator's end check (`ccdrake.goals`)
        out["goal_error"] = float(val.goal["distance"])
        out["goal_rotation_error"] = float(val.goal["angle"])
        ok_goal = bool(val.goal["ok"])
        out["endpoints_ok"] = bool(ok_start and ok_goal)
    out["min_clearance"] = float(val.min_clearance)
    if val.first_violation is not None:
        v = val.first_violation
        out["violation"] = (f"{v.kind} at {v.path_fraction:.3f} of the path, "
                            f"{' / '.join(v.bodies)}, depth {v.depth:.4g}")
    elif not ok_start:
        out["violation"] = f"path starts {out['start_error']:.3g} from the start"
    elif not ok_goal:
        out["violation"] = f"path ends {out['goal_error']:.3g} from the goal"
    rob = robot if robot is not None else _robot_of(scene)
    frame = cartesian_frame(scene)
    pts = np.array([rob.frame_pose(q, frame)[:3, 3] for q in P])
    out["path_length_cartesian"] = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
    out["within_time"] = bool(time_limit is None or not result.time > time_limit)
    out["success"] = bool(result.claimed and out["validated"] and out["endpoints_ok"]
                          and out["within_time"])
    return out


def _robot_of(scene):
    from ccdrake.validation import validator_for

    return validator_for(scene).robot
