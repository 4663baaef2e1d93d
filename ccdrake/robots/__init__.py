"""Robot models: Drake MultibodyPlant kinematics plus convex collision pieces for the planner.

``build_robot(scene)`` returns a `RobotModel` for ``scene.robot`` ("franka" or "car"), with the
scene's attached object welded to its link. See `ccdrake.robots.model` for the API.
"""

from __future__ import annotations

from ccdrake.errors import ProblemError
from ccdrake.robots.model import CollisionPiece, RobotModel, SceneDiagram


def build_robot(scene, *, decomposition=None) -> RobotModel:
    """The `RobotModel` of ``scene.robot`` with the scene's attached object.

    ``decomposition`` (a `ccdrake.geometry.decompose.DecompositionSettings`) controls how the
    attached object is split into convex pieces; None uses the defaults.
    """
    robot = getattr(scene, "robot", None)
    if robot == "franka":
        from ccdrake.robots.franka import build_franka

        return build_franka(scene, decomposition=decomposition)
    if robot == "car":
        from ccdrake.robots.car import build_car

        return build_car(scene, decomposition=decomposition)
    raise ProblemError(f"unknown robot {robot!r}; expected 'franka' or 'car'")


__all__ = ["CollisionPiece", "RobotModel", "SceneDiagram", "build_robot"]
