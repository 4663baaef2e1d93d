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

__all__ = ["check_scene_states", "state_problems"]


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
    for label, q in states:
        for j in np.flatnonzero((q < lower - 1e-9) | (q > upper + 1e-9)):
            problems.append(
                f"key '{label}': joint {j + 1} = {q[j]:.6g} is outside its limits "
                f"[{lower[j]:.6g}, {upper[j]:.6g}]"
            )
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
