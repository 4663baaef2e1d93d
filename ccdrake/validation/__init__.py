"""Independent validation of a path against the scene's ORIGINAL geometry.

A path counts as a success only when this check passes (docs/architecture.md).
It shares no distance code with the planner: every distance comes from Drake's SceneGraph
(``ComputeSignedDistancePairwiseClosestPoints``) over the scene's own shapes, never from
``ccdrake.geometry`` or ``ccdrake.collision``.

Two methods, one verdict (`ValidationSettings.method`): "dense" checks every sample below; the
default "certified" (`ccdrake.validation.certified`) proves whole stretches free from the
clearance of a checked state and the robot's motion bounds, and checks exactly the same dense
samples (`checker.DenseCells`) where it cannot, so it accepts and rejects the same paths at a
fraction of the checks. Modules: `results` (settings and outcomes), `paths` (input, linear and
arc interpolation, the car's kinematics), `checker` (the `Validator`, the dense samples, the
ends), `certified` and `_kernels` (the certified sweep).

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
import weakref

from ccdrake.errors import ProblemError
from ccdrake.robots import RobotModel
from ccdrake.validation.checker import Validator
from ccdrake.validation.paths import arc_motion
from ccdrake.validation.results import (
    Contact,
    EndCheck,
    StateCheck,
    Validation,
    ValidationSettings,
    Violation,
    _settings,
)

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
    "StateCheck",
    "Validation",
    "ValidationSettings",
    "Validator",
    "Violation",
    "arc_motion",
    "check_path_ends",
    "check_state",
    "validate",
    "validator_for",
]


