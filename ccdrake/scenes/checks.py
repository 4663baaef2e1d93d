"""Whether a scene's start and goal are valid: joint limits, then collisions (through the robot
model and the validator, hence pydrake, imported lazily). Kept apart from parsing
(`ccdrake.scenes.yaml_io`, `ccdrake.scenes.moveit`): a file that parses is a well-formed
problem, and whether its ends are valid is an outcome the planner reports as a status.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.scenes.fields import show as _show
from ccdrake.scenes.model import Scene

__all__ = ["check_scene_states", "goal_region_limit_problem", "joint_limit_problems",
           "state_problems"]


def _describe(report: Any) -> tuple[bool, str]:
    """(collision_free, description) from what ``ccdrake.validation.check_state`` returns.

    That is a ``StateCheck`` (``valid``, ``contacts`` of ``Contact(kind, bodies, distance)``,
    ``limit_violations``, ``summary()``). A report invalid only through joint limits counts as
    collision-free here, since :func:`state_problems` reports limits itself. A plain bool is
    accepted too.
    """
    if isinstance(report, (bool, np.bool_)):
        return bool(report), ""
    valid = bool(getattr(report, "valid", report))
    if valid:
        return True, ""
    contacts = tuple(getattr(report, "contacts", ()) or ())
    if not contacts and getattr(report, "limit_violations", ()):
        return True, ""
    parts = []
    for c in contacts[:6]:
        bodies = " / ".join(getattr(c, "bodies", ()) or ("?", "?"))
        depth = getattr(c, "depth", math.nan)
        how = f"depth {depth * 1e3:.3f} mm" if math.isfinite(depth) else "one inside the other"
        parts.append(f"{getattr(c, 'kind', 'collision')} {bodies} ({how})")
    if len(contacts) > 6:
        parts.append(f"and {len(contacts) - 6} more")
    if not parts:
        summary = getattr(report, "summary", None)
        parts.append(str(summary() if callable(summary) else report))
    return False, "; ".join(parts)


def joint_limit_problems(q, lower, upper, names=None) -> list[str]:
    """One message per joint of configuration ``q`` outside ``[lower, upper]``, naming the
    joint, its value and its limits: "joint 4 (panda_joint4) = 0.2 is outside its limits
    [-3.0718, -0.0698]"."""
    q = np.asarray(q, dtype=float).reshape(-1)
    lower = np.asarray(lower, dtype=float).reshape(-1)
    upper = np.asarray(upper, dtype=float).reshape(-1)
    out = []
    for j in np.flatnonzero((q < lower - 1e-9) | (q > upper + 1e-9)):
        label = f"joint {j + 1}" + (f" ({names[j]})" if names is not None else "")
        out.append(f"{label} = {q[j]:.6g} is outside its limits [{lower[j]:.6g}, "
                   f"{upper[j]:.6g}]")
    return out


def goal_region_limit_problem(goal: Any, lower, upper, names=None) -> str | None:
    """Why no configuration within the joint limits can satisfy a goal region, or None.

    A goal set whose joint constraint ``[position - below, position + above]`` misses the
    joint's limits ``[lower, upper]`` can never hold; when every alternative of the region has
    such a constraint the goal is invalid (INVALID_GOAL), as a joint goal beyond its limit is.
    The message names the goal set, the joint, its value with tolerances and the limits.
    """
    alternatives = getattr(goal, "alternatives", None)
    if not alternatives:
        return None
    lower = np.asarray(lower, dtype=float).reshape(-1)
    upper = np.asarray(upper, dtype=float).reshape(-1)
    why = []
    for i, gs in enumerate(alternatives):
        bad = None
        for c in gs.joints:
            if c.index >= lower.size:
                continue
            lo, hi = c.position - c.below, c.position + c.above
            if hi < lower[c.index] - 1e-9 or lo > upper[c.index] + 1e-9:
                name = c.name or (names[c.index] if names is not None else "")
                label = f"joint {c.index + 1}" + (f" ({name})" if name else "")
                which = repr(gs.name) if gs.name else str(i + 1)
                bad = (f"goal set {which}: {label} = {c.position:.6g} "
                       f"(-{c.below:.3g}/+{c.above:.3g}) is outside its limits "
                       f"[{lower[c.index]:.6g}, {upper[c.index]:.6g}]")
                break
        if bad is None:
            return None
        why.append(bad)
    return "the goal region cannot be reached within the joint limits: " + "; ".join(why)


def state_problems(scene: Scene, *, collisions: bool = True) -> list[str]:
    """What is wrong with the scene's start and goal: joint limits, then collisions.

    Returns one message per problem (empty when both are valid). A PoseGoal has no
    configuration to check.
    """
    from ccdrake.robots import build_robot  # lazily: pydrake
    from ccdrake.validation import check_state

    problems: list[str] = []
    states = [("start", scene.start)]
    if not scene.free_goal:
        states.append(("goal", scene.goal))
    # Limits do not depend on the attached object; leaving it out skips its decomposition.
    robot = build_robot(dataclasses.replace(scene, attached=None))
    lower = np.asarray(robot.lower, dtype=float).reshape(-1)
    upper = np.asarray(robot.upper, dtype=float).reshape(-1)
    if scene.free_goal:
        why = goal_region_limit_problem(scene.goal, lower, upper)
        if why:
            problems.append(f"key 'goal': {why}")
    for label, q in states:
        problems += [f"key '{label}': {why}" for why in joint_limit_problems(q, lower, upper)]
    if collisions:
        for label, q in states:
            ok, text = _describe(check_state(scene, q))
            if not ok:
                problems.append(
                    f"key '{label}': the configuration {_show(q.tolist())} is in collision: "
                    f"{text}"
                )
    return problems


def check_scene_states(scene: Scene, *, collisions: bool = True) -> None:
    """Raise ProblemError naming the scene file if :func:`state_problems` finds anything."""
    problems = state_problems(scene, collisions=collisions)
    if problems:
        raise ProblemError(f"{scene.source or scene.name}: " + "; ".join(problems))
