"""MoveIt-style pose goals: a link's pose as a goal region (issue 17).

What a MoveIt user sends for "put the hand here": one ``Constraints`` message with a position
constraint (a point of the link, here the tool-centre offset of ``panda_hand``, inside a small
box around its target) and an orientation constraint (absolute x/y/z tolerances, XYZ Euler
angles of the error rotation). `pose_goal_set` builds that `GoalSet`; `pose_goal_region` wraps
it as the `GoalRegion` of a scene; `with_pose_goal` turns a scene's joint goal into the pose goal
of the hand at that configuration (the MotionBenchMaker problems "with their goals given as
poses"): the joint goal satisfies the region exactly, and the final configuration is free.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.scenes.model import (
    GoalRegion,
    GoalSet,
    OrientationConstraint,
    PositionConstraint,
    RegionPrimitive,
    Scene,
)

#: The MoveIt request style of issue 17: the hand's tool-centre point (panda_hand to the
#: fingertip centre, m) in a box of this full side (m), orientation tolerances (rad, each axis).
HAND = "panda_hand"
TCP_OFFSET = (0.0, 0.0, 0.1034)
BOX_SIDE = 0.01
ANGLE_TOLERANCE = 0.05


def pose_goal_set(X_WL, *, link: str = HAND, offset=TCP_OFFSET, box: float = BOX_SIDE,
                  tolerance: float = ANGLE_TOLERANCE, name: str = "pose goal") -> GoalSet:
    """The goal set "``link`` at pose X_WL (4, 4)": the point ``offset`` (m, link frame) inside a
    cube of side ``box`` (m, world-aligned) centred where X_WL puts it, and the link's rotation
    within ``tolerance`` (rad, absolute, about each axis, XYZ Euler) of X_WL's."""
    X = np.asarray(X_WL, dtype=float)
    if X.shape != (4, 4) or not np.all(np.isfinite(X)):
        raise ProblemError(f"pose goal on {link!r}: X_WL must be a finite 4x4 pose; got "
                           f"shape {X.shape}")
    if not (np.isfinite(box) and box > 0 and np.isfinite(tolerance) and tolerance >= 0):
        raise ProblemError(f"pose goal on {link!r}: box must be > 0 m and tolerance >= 0 rad; "
                           f"got box={box!r}, tolerance={tolerance!r}")
    off = np.asarray(offset, dtype=float).reshape(3)
    centre = np.eye(4)
    centre[:3, 3] = X[:3, :3] @ off + X[:3, 3]
    region = RegionPrimitive("box", (box, box, box), centre)
    return GoalSet(
        position=(PositionConstraint(link, (region,), off),),
        orientation=(OrientationConstraint(link, X[:3, :3], np.full(3, float(tolerance))),),
        name=name,
    )


def pose_goal_region(X_WL, **kw) -> GoalRegion:
    """`pose_goal_set` as a one-alternative GoalRegion (no reference-pose cost)."""
    return GoalRegion((pose_goal_set(X_WL, **kw),), name=kw.get("name", "pose goal"))


def hand_pose(q, link: str = HAND) -> np.ndarray:
    """X_WL (4, 4) of a Panda link at arm configuration q (7,), from the bare Panda plant."""
    from ccdrake.scenes.ik import _ik_plant

    plant = _ik_plant()
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (plant.num_positions(),) or not np.all(np.isfinite(q)):
        raise ProblemError(f"hand_pose: q must be {plant.num_positions()} finite joint angles; "
                           f"got {q!r}")
    if not plant.HasFrameNamed(link):
        raise ProblemError(f"hand_pose: {link!r} is not a frame of the Panda")
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q)
    return plant.GetFrameByName(link).CalcPoseInWorld(ctx).GetAsMatrix4()


def with_pose_goal(scene: Scene, q=None, **kw) -> Scene:
    """``scene`` with its goal replaced by the MoveIt pose goal of the hand at ``q`` (default:
    the scene's joint goal). Franka scenes only; ``kw`` as `pose_goal_set`."""
    if scene.robot != "franka":
        raise ProblemError(f"with_pose_goal: only Franka scenes have a hand pose; scene "
                           f"{scene.name!r} is a {scene.robot}")
    if q is None:
        if scene.free_goal:
            raise ProblemError(f"with_pose_goal: scene {scene.name!r} has no joint goal; pass q")
        q = scene.goal
    kw.setdefault("name", f"pose goal of {kw.get('link', HAND)} (from a joint goal)")
    return dataclasses.replace(scene, goal=pose_goal_region(hand_pose(q, kw.get("link", HAND)),
                                                            **kw))


__all__ = ["ANGLE_TOLERANCE", "BOX_SIDE", "TCP_OFFSET", "hand_pose", "pose_goal_region",
           "pose_goal_set", "with_pose_goal"]
