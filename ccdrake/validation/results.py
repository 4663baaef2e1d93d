"""Settings and outcome records of the validator (`ccdrake.validate`)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ccdrake.errors import SettingsError
from ccdrake.settings import check_fields

METHODS = ("certified", "dense")


@dataclass(frozen=True)
class ValidationSettings:
    """Settings of `validate`.

    step : max motion of any robot point between two checks, m (default 0.002).
    max_distance : distance query range, m; clearances are capped here (default 0.05).
    joint_tolerance : allowed excess over a joint limit, rad or m (default 1e-6).
    contact_tolerance : a pair collides when its signed distance is below minus this, m
        (default 0: any penetration counts; touching at exactly 0 does not).
    max_checks : refuse paths needing more dense samples than this (default 2,000,000; the
        certified method estimates the count from above by its motion bounds).
    end_tolerance : how far the first waypoint may be from the start, and the last from a
        joint goal, per joint, rad (m for the car's x and y) (default 1e-4).
    goal_position_tolerance : a pose goal is reached when the goal frame's origin is within
        this of the target position, m (default 0.005; the planner treats a pose goal as a
        cost, see `PoseGoal`, and typically ends within 1-3 mm).
    goal_orientation_tolerance : and its rotation within this angle of the target, rad
        (default 0.02, about 1.1 degrees; not checked when the goal's orientation_weight is 0,
        a position-only goal).
    slip_tolerance : nonholonomic car: largest lateral slip of a step, m; also the largest
        backward motion of a Dubins step (default 1e-4).
    curvature_tolerance : nonholonomic car: largest curvature excess of a step,
        ``2 R |sin(dtheta / 2)| - |l|``, m; 1e-4 m on a 5 cm step allows a radius 0.2 % below
        R (default 1e-4).
    method : "certified" (default) or "dense". Both accept and reject the same paths: "dense"
        checks every sample placed so that no robot point moves more than ``step`` between
        checks; "certified" skips ahead where a state's clearance bounds the motion to the next
        check and checks those same dense samples only where no step can be certified
        (`ccdrake.validation.certified`).
    certify_max_distance : certified method: distance query range of its checks, m; a pair
        not reported counts as half this far (default 0.1).
    certify_clearance : certified method: the clearance a certified step keeps all along, m
        (default 1e-4).
    """

    step: float = 0.002
    max_distance: float = 0.05
    joint_tolerance: float = 1e-6
    contact_tolerance: float = 0.0
    max_checks: int = 2_000_000
    end_tolerance: float = 1e-4
    goal_position_tolerance: float = 0.005
    goal_orientation_tolerance: float = 0.02
    slip_tolerance: float = 1e-4
    curvature_tolerance: float = 1e-4
    method: str = "certified"
    certify_max_distance: float = 0.1
    certify_clearance: float = 1e-4

    def __post_init__(self) -> None:
        check_fields(self)  # types (ccdrake.settings); ranges below
        if self.method not in METHODS:
            raise SettingsError(
                f"ValidationSettings.method must be one of {list(METHODS)}; got {self.method!r}"
            )
        for name in ("step", "max_distance", "certify_max_distance", "certify_clearance"):
            v = getattr(self, name)
            if not v > 0:
                raise SettingsError(
                    f"ValidationSettings.{name} must be a finite number > 0 (m); got {v!r}"
                )
        for name in ("joint_tolerance", "contact_tolerance", "end_tolerance",
                     "goal_position_tolerance", "goal_orientation_tolerance", "slip_tolerance",
                     "curvature_tolerance"):
            v = getattr(self, name)
            if not v >= 0:
                raise SettingsError(
                    f"ValidationSettings.{name} must be a finite number >= 0; got {v!r}"
                )
        if not self.max_checks >= 1:
            raise SettingsError(
                f"ValidationSettings.max_checks must be an int >= 1; got {self.max_checks!r}"
            )

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class EndCheck:
    """Whether a path starts at the scene's start and ends at its goal (`check_path_ends`).

    start_error : max over the joints of |first waypoint - start|, rad (m for the car's x, y).
    goal_kind : "joint", "pose" or "region" (a GoalRegion, `ccdrake.goals.satisfied`).
    goal_error : joint goal: max over the joints of |last waypoint - goal|, rad (or m); pose
        goal: distance from the goal frame's origin to the target position, m.
    goal_orientation_error : pose goal: rotation angle between the goal frame and the target,
        rad; NaN for a joint goal or a position-only pose goal (orientation_weight 0).
    start_ok, goal_ok : each within its tolerance (below).
    tolerance : the tolerances applied: {"end", "goal_position", "goal_orientation"}.
    """

    start_error: float
    goal_kind: str
    goal_error: float
    goal_orientation_error: float
    start_ok: bool
    goal_ok: bool
    tolerance: dict

    @property
    def ok(self) -> bool:
        return self.start_ok and self.goal_ok

    def summary(self) -> str:
        """One phrase per failed end ("" when both are met)."""
        parts = []
        if not self.start_ok:
            parts.append(f"the path does not start at the start (off by {self.start_error:.4g}; "
                         f"tolerance {self.tolerance['end']:.3g} per joint)")
        if not self.goal_ok:
            if self.goal_kind == "joint":
                parts.append(f"the path does not end at the goal (off by {self.goal_error:.4g}; "
                             f"tolerance {self.tolerance['end']:.3g} per joint)")
            elif self.goal_kind == "region":  # issue 8: details in `Validation.goal`
                parts.append(f"the path end misses its goal region by {self.goal_error:.4g} m "
                             f"/ {self.goal_orientation_error:.4g} rad")
            else:
                rot = ("" if not math.isfinite(self.goal_orientation_error) else
                       f", {self.goal_orientation_error:.4g} rad (tolerance "
                       f"{self.tolerance['goal_orientation']:.3g})")
                parts.append(f"the path does not reach the pose goal: {self.goal_error:.4g} m "
                             f"(tolerance {self.tolerance['goal_position']:.3g}){rot}")
        return "; ".join(parts)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["ok"] = self.ok
        return d


@dataclass(frozen=True)
class Violation:
    """The first thing wrong along a path.

    kind : "collision" (robot or attached object vs an obstacle), "self_collision", "joint_limit",
        "start" (the path does not start at the start), "goal" (it does not reach the goal,
        or a goal region: depth is the distance to the region, m); for a nonholonomic car also
        "slip", "curvature", "reverse" (a Dubins car backing up) and "turn" (a step turning by
        pi or more).
    path_fraction : where along the path, in [0, 1] (waypoint i of T is at i / (T - 1)).
    waypoint : index of the waypoint starting the segment where it happens.
    bodies : names involved (robot body or "attached:<id>", obstacle id; the joint for limits).
    depth : penetration depth or limit excess (m or rad); NaN for a part found wholly inside a
        non-convex mesh (the inside test gives no depth); for "start" / "goal", the distance
        from the end (`EndCheck.start_error` / `goal_error`); for the car's kinematics the
        amount: slip (m), curvature excess (m), backward motion (m), turn (rad).
    q : the configuration checked, (n,).
    """

    kind: str
    path_fraction: float
    waypoint: int
    bodies: tuple[str, ...]
    depth: float
    q: np.ndarray = field(repr=False, compare=False)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["q"] = np.asarray(self.q).tolist()
        d["bodies"] = list(self.bodies)
        return d


@dataclass(frozen=True)
class Validation:
    """Outcome of `validate`.

    valid : no collision, self-collision or limit violation anywhere, and (when the ends were
        checked) the path starts at the start and ends at the goal.
    min_clearance : min signed distance robot-obstacle over all checks, m (capped at max_distance;
        negative when penetrating).
    min_self_clearance : the same between checked robot pairs.
    n_checks : configurations checked (dense samples).
    n_violations : checks with a collision plus waypoints beyond a limit (a missed end is in
        ``ends``, not counted here).
    first_violation : the earliest `Violation` along the path, or None.
    certified : the continuous path is proven free, not only its samples: every sampled
        clearance exceeds step / 2 (dense method; certified method: every dense sample it
        checked, the rest lies in certified steps) (see the package docstring).
    elapsed : wall time, s.
    ends : the `EndCheck` (start and goal reached), or None when ``check_ends=False``.
    max_slip : nonholonomic car: largest |slip| of a step, m (None for other robots).
    max_curvature_ratio : nonholonomic car: largest step curvature times R over the steps of
        1 mm or more (<= 1 when no arc is tighter than the turning radius; a shorter step, as at
        a cusp, has no meaningful curvature and is judged by its excess in metres alone; None
        for other robots).
    method : "dense" or "certified" (`ValidationSettings.method`; "dense" also when the
        certified method does not model the robot).
    n_fallback : certified method: dense samples checked where no step could be certified
        (included in n_checks); 0 for the dense method.
    """

    valid: bool
    min_clearance: float
    min_self_clearance: float
    n_checks: int
    n_violations: int
    first_violation: Violation | None
    certified: bool
    elapsed: float
    n_waypoints: int
    step: float
    max_distance: float
    ends: EndCheck | None = None
    max_slip: float | None = None
    max_curvature_ratio: float | None = None
    goal: dict | None = None  # goal region check of the end (`Validator.goal_end_check`)
    method: str = "dense"
    n_fallback: int = 0

    def summary(self) -> str:
        head = "VALID" if self.valid else "INVALID"
        scope = "" if self.ends is not None else " (ends not checked: collisions and limits only)"
        how = (f"step {self.step * 1e3:.3g} mm" if self.method == "dense" else
               f"certified steps, {self.n_fallback} at the {self.step * 1e3:.3g} mm samples")
        lines = [
            (
                f"{head}: {self.n_waypoints} waypoints, {self.n_checks} checks "
                f"({how}), {self.elapsed:.3f} s{scope}"
            ),
            f"  min clearance {_fmt_clear(self.min_clearance, self.max_distance)}, "
            f"min self clearance {_fmt_clear(self.min_self_clearance, self.max_distance)}"
            + ("; certified between samples" if self.certified else ""),
        ]
        if self.ends is not None and not self.ends.ok:
            lines.append(f"  {self.ends.summary()}")
        if self.max_slip is not None:
            lines.append(
                f"  car kinematics along arcs: max slip {self.max_slip * 1e3:.3g} mm, "
                f"max curvature {self.max_curvature_ratio:.4g} / R"
            )
        if self.goal is not None and not self.goal["ok"]:
            lines.append(f"  goal region missed by {self.goal['distance'] * 1e3:.3f} mm / "
                         f"{self.goal['angle']:.4g} rad: {self.goal['message']}")
        v = self.first_violation
        if v is not None and v.kind not in ("start", "goal"):
            unit = "rad" if v.kind in ("joint_limit", "turn") else "m"
            lines.append(
                f"  first violation: {v.kind} at {v.path_fraction:.4f} of the path "
                f"(segment {v.waypoint}), {' / '.join(v.bodies)}, depth {v.depth:.4g} {unit}; "
                f"{self.n_violations} violating check(s)"
            )
        return "\n".join(lines)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["first_violation"] = (
            None if self.first_violation is None else self.first_violation.as_dict()
        )
        d["ends"] = None if self.ends is None else self.ends.as_dict()
        return d


def _fmt_clear(c: float, cap: float) -> str:
    return f">= {cap * 1e3:.3g} mm" if c >= cap else f"{c * 1e3:.3f} mm"


@dataclass(frozen=True)
class Contact:
    """A touching or penetrating pair in one configuration: kind, bodies, signed distance (m)."""

    kind: str
    bodies: tuple[str, str]
    distance: float

    @property
    def depth(self) -> float:
        return max(0.0, -self.distance) if math.isfinite(self.distance) else math.nan


@dataclass(frozen=True)
class StateCheck:
    """`check_state` outcome: valid, contacts (touching counts), clearance, limit excesses."""

    valid: bool
    contacts: tuple[Contact, ...]
    min_clearance: float
    min_self_clearance: float
    limit_violations: tuple[tuple[str, float], ...]

    def summary(self) -> str:
        if self.valid and not self.contacts:
            return f"free (clearance {_fmt_clear(self.min_clearance, math.inf)})"
        parts = [
            f"{c.kind} {c.bodies[0]} / {c.bodies[1]} depth {c.depth * 1e3:.3f} mm"
            for c in self.contacts
        ]
        parts += [f"joint {j} beyond its limit by {e:.4g}" for j, e in self.limit_violations]
        return "; ".join(parts)


_DEFAULT: list = []  # the default settings, built once (checking the fields takes a millisecond)


def _settings(settings) -> ValidationSettings:
    if settings is None:
        if not _DEFAULT:
            _DEFAULT.append(ValidationSettings())
        return _DEFAULT[0]
    if not isinstance(settings, ValidationSettings):
        raise SettingsError(
            f"validate: settings must be a ValidationSettings or None; got "
            f"{type(settings).__name__}"
        )
    return settings
