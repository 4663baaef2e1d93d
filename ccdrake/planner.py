"""Algorithm 2 of the paper (narrow passage planning by collision constraint interpolation).

    decompose the scene into convex objects V_tot                      (ccdrake.geometry.decompose)
    V^l, V_init <- Algorithm 1                                         (ccdrake.sequence)
    X <- initial path ignoring collisions; V_1 = V_init
    refine X against V_init
    for k = 1..K:  for alpha = dalpha, 2 dalpha, .., 1:  refine X by SQP on eq. (8)
                   V_{k+1} = V_k ∪ V^l_k
    final solve with every object fixed; validate

Public: `plan(scene, settings=None) -> Result`. With ``interpolation=False`` every object is
present from the start (the paper's ablation, Table I). The alpha step is the paper's fixed step
``alpha_step``, or adaptive (doubling after a subproblem that succeeds, halving and retrying from
the previous path after one that fails) when ``adaptive_alpha``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ccdrake import interrupt
from ccdrake.collision import CollisionModel, CollisionSettings
from ccdrake.discretization import joint_levers, step_limits, waypoint_count
from ccdrake.environment import Environment
from ccdrake.errors import ProblemError, SettingsError, SolverNotFound
from ccdrake.geometry.decompose import DecompositionSettings, decompose_scene
from ccdrake.geometry.interpolate import ExponentialShaping, LinearShaping, front_alpha
from ccdrake.goal_configs import GoalConfigSettings
from ccdrake.goals import GoalMargins
from ccdrake.program import PathTemplate
from ccdrake.result import PlanStatus, Result, StageRecord
from ccdrake.scenes.model import GoalRegion, Scene
from ccdrake.sequence import LEAF_CONDITIONS, leaf_sequence
from ccdrake.settings import MAX_WAYPOINTS, check_fields, check_problem_size, settings_from_dict
from ccdrake.solvers.admm import ADMMSettings
from ccdrake.solvers.drake import SqpSolver
from ccdrake.solvers.sqp import SQPSettings, SqpStatus

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PlanSettings:
    """Every number of the planner, with its unit and default.

    waypoints : smallest number of waypoints T, start and goal included [32].
    max_step : motion budget of one step, m: no joint alone may move a robot point more than
        this between consecutive waypoints (`ccdrake.discretization`); None disables the
        joint-step rows and keeps T = ``waypoints``. Off by default: on ``tool-extraction-hard``
        it gave larger T and more SQP iterations in all (benchmarks/README.md), although it
        removes the long steps whose swept hulls have vanishing gradients [None].
    step_fill : fraction of ``max_step`` the initial straight line may use; T grows (up to
        ``max_waypoints``) until it does [0.5].
    max_waypoints : largest T chosen from the path length [96].
    safe_distance : d_hat in m; None takes the scene's [None].
    interpolation : collision constraint interpolation; False is the paper's ablation [True].
    alpha_step : the paper's fixed increment of alpha [0.25].
    alpha_schedule : "front" steps a parameter tau in [0, 1] uniformly and maps it per leaf to
        the alpha at which the leaf's front has grown a fraction tau (`interpolate.front_alpha`);
        "uniform" steps alpha itself, as the paper does [front].
    adaptive_alpha : grow the step after successes, shrink and retry after failures [True].
    min_alpha_step : smallest step before a leaf set is declared failed [1/64].
    shaping : "exponential" (eq. 6) or "linear" [exponential].
    eta : exponential shaping factor, 1/m [20].
    max_leaf_set_size : cap on objects per leaf set (paper's remark on Lines 7-11) [None].
    leaf_condition : Condition 1 of Algorithm 1 (`ccdrake.sequence`): "nerve" (an object joins
        when the nerve of its intersections with the environment is a cone on its parent, so
        boxes overlapping at joints and CoACD pieces sharing faces are no holes), "paper"
        (exactly one intersection), or "contractible" (any collapsible nerve) [nerve].
    graph_tolerance : touching tolerance of the intersection graph, m (1e-4 suits CoACD pieces,
        which can miss each other by micrometres) [1e-6].
    midpoints : impose the constraint also halfway between waypoints [True].
    end_ramp : waypoints over which d_hat ramps up from an end's own clearance [3].
    path_length_weight : weight of the Cartesian path-length term, 1/m^2 [0].
    path_length_frame : frame of that term [panda_hand_tcp].
    skip_feasible : skip the SQP of a subproblem whose constraints already hold at the path [True].
    solver : the solver of every stage's Drake program: "sqp" (ours, `ccdrake.solvers.SqpSolver`,
        settings ``stage_sqp`` / ``final_sqp``), or a Drake solver by name, "snopt", "ipopt" or
        "nlopt" where the wheel has it (Drake's defaults; a cross-check, not tuned) [sqp].
    feasibility_tol : violation (m) under which a path counts as feasible for skipping [1e-5].
    goal_rows : a GoalRegion goal is imposed as hard rows on X_T (the region shrunk by
        ``goal_margin``) besides its centring cost; False leaves only the costs, and the validator
        decides [True].
    goal_margin : m, how far inside a goal region's primitives the rows aim (capped at a quarter
        of a primitive's half-size; angles use 2 mrad, joints 1e-4) [5e-4].
    arc_margin : in the final solve, add to each step's swept-hull rows the measured sagitta of
        the step's arcs out of the hull (`ccdrake.collision`) [True].
    max_refinements : times the path is densified (T -> 2T - 1) and re-solved when the validator
        rejects it [1].
    time_limit : wall-clock budget, s [120]. Read between stages and after every QP of a
        stage's SQP, so a plan ends about one SQP iteration (plus its validation) past the
        limit; Ctrl-C likewise.
    goal_configs : IK goal configurations of a free-end goal (issue 17, `ccdrake.goal_configs`):
        the initial path is the line to the best one, the next is tried on failure.
    decomposition, collision : nested settings.
    stage_sqp : the SQP of the intermediate subproblems (V_init and the interpolation stages),
        which only need a feasible, roughly refined path: 15 QP solves, cost_rtol 1e-2, and
        ``stop_when_feasible`` (the next stage only needs a feasible start; the final solve
        refines the cost); constraint_tol 1e-5 m, qp_margin 2e-5 m, and its ADMM stops after
        500 iterations (the trust-region test judges the inexact step, which saved QP time at
        the same success rate, benchmarks/README.md).
    final_sqp : the SQP of the final solve with every object fixed (and of its refinements):
        20 QP solves, cost_rtol 1e-4, the same tolerances and ADMM.
        In `from_dict`, an ``sqp`` mapping sets its keys in both.
    seed : recorded with the result (the planner itself is deterministic) [0].
    """

    waypoints: int = 32
    max_step: float | None = None
    step_fill: float = 0.5
    max_waypoints: int = 96
    safe_distance: float | None = None
    interpolation: bool = True
    alpha_step: float = 0.25
    alpha_schedule: str = "front"
    adaptive_alpha: bool = True
    min_alpha_step: float = 1.0 / 64
    shaping: str = "exponential"
    eta: float = 20.0
    max_leaf_set_size: int | None = None
    leaf_condition: str = "nerve"
    graph_tolerance: float = 1e-6
    midpoints: bool = True
    end_ramp: int = 3
    path_length_weight: float = 0.0
    path_length_frame: str = "panda_hand_tcp"
    skip_feasible: bool = True
    solver: str = "sqp"
    feasibility_tol: float = 1e-5
    goal_rows: bool = True
    goal_margin: float = 5e-4
    arc_margin: bool = True
    max_refinements: int = 1
    time_limit: float = 120.0
    goal_configs: GoalConfigSettings = field(default_factory=GoalConfigSettings)
    decomposition: DecompositionSettings = field(default_factory=DecompositionSettings)
    collision: CollisionSettings = field(default_factory=CollisionSettings)
    stage_sqp: SQPSettings = field(default_factory=lambda: SQPSettings(
        max_iter=15, cost_rtol=1e-2, stop_when_feasible=True, constraint_tol=1e-5,
        qp_margin=2e-5, admm=ADMMSettings(polish=True, max_iter=500)))
    final_sqp: SQPSettings = field(default_factory=lambda: SQPSettings(
        max_iter=20, cost_rtol=1e-4, constraint_tol=1e-5, qp_margin=2e-5,
        admm=ADMMSettings(polish=True, max_iter=500)))
    seed: int = 0

    _LABEL = "planner"  # "unknown planner setting ..."
    _ALLOW_INF = ("time_limit",)  # no time budget
    _CHOICES = {"alpha_schedule": ("front", "uniform"), "shaping": ("exponential", "linear"),
                "solver": ("sqp", "snopt", "ipopt", "nlopt"), "leaf_condition": LEAF_CONDITIONS}
    #: Keys of earlier versions and what replaced them (an error names the new key).
    _RENAMED = {"stage_cost_rtol": "stage_sqp.cost_rtol", "stage_max_iter": "stage_sqp.max_iter",
                "stage_stop_when_feasible": "stage_sqp.stop_when_feasible",
                "final_cost_rtol": "final_sqp.cost_rtol", "final_max_iter": "final_sqp.max_iter"}

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its annotation (ccdrake.settings)

        def need(cond, key, value, what):
            if not cond:
                raise SettingsError(f"PlanSettings.{key} must be {what}; got {value!r}")

        need(3 <= self.waypoints <= MAX_WAYPOINTS, "waypoints", self.waypoints,
             f"in [3, {MAX_WAYPOINTS}] (ccdrake.settings.MAX_WAYPOINTS)")
        need(self.max_waypoints <= MAX_WAYPOINTS, "max_waypoints", self.max_waypoints,
             f"<= {MAX_WAYPOINTS}")
        need(self.max_step is None or self.max_step > 0, "max_step", self.max_step, "None or > 0 m")
        need(0 < self.step_fill <= 1, "step_fill", self.step_fill, "in (0, 1]")
        need(self.max_waypoints >= self.waypoints, "max_waypoints", self.max_waypoints,
             ">= waypoints")
        need(self.safe_distance is None or self.safe_distance >= 0, "safe_distance", self.safe_distance, ">= 0 m")
        need(0 < self.alpha_step <= 1, "alpha_step", self.alpha_step, "in (0, 1]")
        need(0 < self.min_alpha_step <= self.alpha_step, "min_alpha_step", self.min_alpha_step, "in (0, alpha_step]")
        need(self.eta > 0, "eta", self.eta, "> 0 (1/m)")
        need(self.max_leaf_set_size is None or self.max_leaf_set_size >= 1, "max_leaf_set_size",
             self.max_leaf_set_size, "None or >= 1")
        need(self.graph_tolerance >= 0, "graph_tolerance", self.graph_tolerance, ">= 0 m")
        need(self.end_ramp >= 1, "end_ramp", self.end_ramp, ">= 1")
        need(self.path_length_weight >= 0, "path_length_weight", self.path_length_weight, ">= 0")
        need(self.feasibility_tol >= 0, "feasibility_tol", self.feasibility_tol, ">= 0")
        need(self.max_refinements >= 0, "max_refinements", self.max_refinements, ">= 0")
        need(self.goal_margin >= 0, "goal_margin", self.goal_margin, ">= 0 m")
        need(self.time_limit > 0, "time_limit", self.time_limit, "> 0 s")

    def as_dict(self) -> dict[str, Any]:
        d = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if hasattr(v, "as_dict"):
                v = v.as_dict()
            elif dataclasses.is_dataclass(v):
                v = dataclasses.asdict(v)
            d[f.name] = v
        return d

    @classmethod
    def from_dict(cls, d: dict, base: PlanSettings | None = None, source: str = "settings",
                  prefix: str = "") -> PlanSettings:
        """Settings from a (nested) dict, on top of ``base``.

        Nested settings take nested dicts (``{"sqp": {"admm": {"max_iter": 500}}}``). Unknown
        keys, wrong types and out-of-range values raise SettingsError naming ``source`` (a
        file, ``--set``), the dotted key (after ``prefix``, e.g. ``"planner."``) and the value.
        An ``sqp`` mapping sets its keys in both ``stage_sqp`` and ``final_sqp`` (their own
        mappings, when also given, win).
        """
        if isinstance(d, Mapping):
            d = dict(d)
            for old, new in cls._RENAMED.items():
                if old in d:
                    raise SettingsError(f"{source}: key '{prefix}{old}': renamed; set "
                                        f"'{prefix}{new}' instead (value {d[old]!r})")
            if "sqp" in d:
                both = d.pop("sqp")
                if not isinstance(both, Mapping):
                    raise SettingsError(f"{source}: key '{prefix}sqp' must be a mapping of SQP "
                                        f"settings (set in stage_sqp and final_sqp); got "
                                        f"{both!r:.80}")
                base_ = base or cls()
                settings_from_dict(SQPSettings, both, base=base_.stage_sqp, source=source,
                                   prefix=f"{prefix}sqp.")  # errors name the key as given
                for key in ("stage_sqp", "final_sqp"):
                    own = d.get(key, {})
                    d[key] = _merged(both, own) if isinstance(own, Mapping) else own
        return settings_from_dict(cls, d, base=base, source=source, prefix=prefix)

    def make_shaping(self):
        return ExponentialShaping(self.eta) if self.shaping == "exponential" else LinearShaping()


def _merged(base: Mapping, top: Mapping) -> dict:
    """``base`` with ``top`` on it, nested mappings merged key by key."""
    out = dict(base)
    for k, v in top.items():
        out[k] = _merged(out[k], v) if isinstance(v, Mapping) and isinstance(out.get(k), Mapping) else v
    return out


class _Clock:
    def __init__(self) -> None:
        self.t: dict[str, float] = {}

    def add(self, key: str, dt: float) -> None:
        self.t[key] = self.t.get(key, 0.0) + dt


def plan(scene: Scene | str | os.PathLike, settings: PlanSettings | Mapping | None = None, *,
         progress: Callable[[dict], None] | None = None, stop_on_sigint: bool = False) -> Result:
    """Plan a path for ``scene`` (a Scene, a YAML path or a generator name) by Algorithm 2.

    ``settings`` is a `PlanSettings`, a (nested) dict of settings (`PlanSettings.from_dict`) or
    None for the defaults; the scene's ``planner:`` block is applied on top. Returns a `Result`;
    its ``success`` is True only when `ccdrake.validate` accepts the path. ``progress``
    receives a dict after every stage (for progress displays). With ``stop_on_sigint``, Ctrl-C
    stops the plan after its current QP and returns the path so far with status
    INTERRUPTED (`ccdrake.interrupt`; ``request_stop()`` does the same from other code).
    """
    t_start = time.perf_counter()
    if isinstance(scene, (str, os.PathLike)):
        from ccdrake.scenes import load

        scene = load(scene)
    elif not isinstance(scene, Scene):
        raise ProblemError(
            f"plan: scene must be a Scene, a scene file path or a scene name; got "
            f"{type(scene).__name__} {scene!r:.80}"
        )
    if settings is None:
        settings = PlanSettings()
    elif isinstance(settings, Mapping):
        settings = PlanSettings.from_dict(settings, source="plan(settings=...)")
    elif not isinstance(settings, PlanSettings):
        raise SettingsError(
            f"plan: settings must be a PlanSettings, a dict of settings or None; got "
            f"{type(settings).__name__} {settings!r:.80}"
        )
    if progress is not None and not callable(progress):
        raise SettingsError(f"plan: progress must be a callable taking a dict, or None; got "
                            f"{type(progress).__name__} {progress!r:.80}")
    if scene.planner:
        settings = PlanSettings.from_dict(scene.planner, base=settings,
                                          source=scene.source or scene.name or "scene",
                                          prefix="planner.")
    try:
        with interrupt.stop_on_sigint() if stop_on_sigint else contextlib.nullcontext():
            if interrupt.stop_requested():  # Ctrl-C before planning began: nothing to keep
                from ccdrake.scenes import scene_to_dict

                return Result(status=PlanStatus.INTERRUPTED, path=None, settings=settings.as_dict(),
                              scene=scene_to_dict(scene), message="interrupted before planning began",
                              timings={"total": time.perf_counter() - t_start})
            if scene.free_goal and settings.goal_configs.enabled and not scene.nonholonomic:
                from ccdrake.goal_configs import plan_from_goal_configs  # issue 17

                return plan_from_goal_configs(scene, settings, progress, t_start, _Planner,
                                              _plan_alternatives)
            if isinstance(scene.goal, GoalRegion) and len(scene.goal.alternatives) > 1:
                return _plan_alternatives(scene, settings, progress, t_start)  # issue 8
            return _Planner(scene, settings, progress, t_start).run()
    finally:
        interrupt.clear_stop()


def _plan_alternatives(scene, settings, progress, t_start) -> Result:
    """Goal regions with alternative goal sets (issue 8): try them nearest-to-the-start first,
    each with an equal share of the time left, until one plan validates."""
    from ccdrake.goals import order_alternatives
    from ccdrake.validation import validator_for

    order = order_alternatives(validator_for(scene).robot, scene.goal, scene.start)
    res = None
    for i, idx in enumerate(order):
        left = settings.time_limit - (time.perf_counter() - t_start)
        if left <= 0 and res is not None:
            break
        st = dataclasses.replace(settings, time_limit=max(left, 1e-3) / (len(order) - i))
        res = _Planner(scene, st, progress, time.perf_counter(), goal_set=idx).run()
        if res.success:
            break
    res.timings["total"] = time.perf_counter() - t_start
    res.settings = settings.as_dict()
    return res


class _Planner:
    def __init__(self, scene, settings, progress, t_start, goal_set: int = 0, goal_q=None,
                 robot=None) -> None:
        self.scene, self.s, self.progress, self.t0 = scene, settings, progress, t_start
        self.goal_set = goal_set  # alternative of a GoalRegion goal (issue 8)
        self.goal_q, self.given_robot = goal_q, robot  # IK goal configuration (issue 17)
        self.clock = _Clock()
        self.stages: list[StageRecord] = []
        self.d_hat = scene.safe_distance if settings.safe_distance is None else settings.safe_distance

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def _result(self, status, path=None, message="", **kw) -> Result:
        from ccdrake.scenes import scene_to_dict

        self.clock.t["total"] = self.elapsed()
        return Result(
            status=status, path=path, stages=self.stages, timings=dict(self.clock.t),
            settings=self.s.as_dict(), scene=scene_to_dict(self.scene), message=message,
            method="ccdrake" if self.s.interpolation else "no-interpolation", **kw,
        )

    def run(self) -> Result:
        """Algorithm 2: set-up, V_init and the leaf sets, the final solve, validation."""
        early = self._setup()
        if early is not None:
            return early
        if self.progress is not None:  # the first line a user sees: set-up is done (issue 20)
            seq = self.seq
            self.progress({"kind": "setup", "leaf_set": None, "alpha": 0.0, "status": "ready",
                           "time": self.elapsed(), "iterations": 0, "violation": 0.0,
                           "elapsed": self.elapsed(), "skipped": False,
                           "waypoints": self.template.T, "objects": len(self.objects),
                           "initial": len(self.objects) if seq is None else len(seq.initial),
                           "leaf_sets": 0 if seq is None else len(seq.leaf_sets)})
        template, seq, robot = self.template, self.seq, self.robot
        X = self._initial_path(template)
        n_all = len(self.objects)
        end_kw = dict(sequence=None if seq is None else seq.as_dict(), n_objects=n_all,  # Ctrl-C
                      n_initial=n_all if seq is None else len(seq.initial))  # Ctrl-C
        if interrupt.stop_requested():  # Ctrl-C: stop at this stage boundary
            return self._interrupted(X, robot, template, end_kw)  # Ctrl-C
        if template.free_end:
            X = self._stage(template, X, "initial_path", None, 1.0, [], [], force=True)[0]
        X, failed, timed_out = self._continuation(template, X, seq)
        if interrupt.stop_requested():  # Ctrl-C: stop at this stage boundary
            return self._interrupted(X, robot, template, end_kw)  # Ctrl-C
        X, final_ok, val, template = self._final(template, X)
        self.clock.add("collision", self.collision_time)
        self.clock.add("qp", self.qp_time)
        status, msg = self._status(val, final_ok, timed_out)
        if failed and status != PlanStatus.SOLVED:
            msg = f"failed stages: {', '.join(failed)}; " + msg
        return self._result(
            status, X, msg, validation=val.as_dict(), cost=float(np.sum(np.diff(X, axis=0) ** 2)),
            min_clearance=float(val.min_clearance), iterations=self.n_iter,
            end_handling={**template.end_handling.as_dict(), "goal_set": self.goal_set}, **end_kw,
        )

    def _setup(self) -> Result | None:
        """Robot, end-state checks (the independent checker), V_tot, Algorithm 1, the collision
        model and the program; a Result when the start or goal is invalid, else None."""
        from ccdrake.robots import build_robot
        from ccdrake.validation import check_state
        from ccdrake.scenes.checks import goal_region_limit_problem, joint_limit_problems

        s, scene = self.s, self.scene
        t = time.perf_counter()
        robot = self.given_robot or build_robot(scene, decomposition=s.decomposition)
        self.clock.add("robot", time.perf_counter() - t)
        t = time.perf_counter()
        st = check_state(scene, scene.start, robot=robot)
        lim = (robot.lower, robot.upper, robot.joint_names)  # name the joint, value and limits
        if not st.valid:
            return self._result(PlanStatus.INVALID_START, message="; ".join(
                joint_limit_problems(scene.start, *lim) + [st.summary()]))
        if not scene.free_goal:
            sg = check_state(scene, scene.goal, robot=robot)
            if not sg.valid:
                return self._result(PlanStatus.INVALID_GOAL, message="; ".join(
                    joint_limit_problems(scene.goal, *lim) + [sg.summary()]))
        else:  # a region every alternative of which needs a joint beyond its limits
            why = goal_region_limit_problem(scene.goal, robot.lower, robot.upper,
                                            robot.joint_names)
            if why:
                return self._result(PlanStatus.INVALID_GOAL, message=why)
        self.clock.add("state_checks", time.perf_counter() - t)
        t = time.perf_counter()
        objects = decompose_scene(scene, s.decomposition)
        self.clock.add("decomposition", time.perf_counter() - t)
        t = time.perf_counter()
        if s.interpolation:
            seq = leaf_sequence(objects, max_leaf_set_size=s.max_leaf_set_size,
                                tol=s.graph_tolerance, leaf_condition=s.leaf_condition)
        else:
            seq = None
        self.clock.add("sequencing", time.perf_counter() - t)
        t = time.perf_counter()
        col = CollisionModel(robot, objects, s.collision)
        self.shaping = s.make_shaping()
        self.c_start = float(np.min(col.clearance(scene.start[None], 0.0)))
        self.c_goal = np.inf
        if not scene.free_goal:
            self.c_goal = float(np.min(col.clearance(np.asarray(scene.goal)[None], 0.0)))
        T, self.step_limit = self._discretize(robot, col)
        self.robot, self.col = robot, col
        self.template = self._template(T)
        self.clock.add("setup", time.perf_counter() - t)
        self.objects, self.seq = objects, seq
        self.n_iter = 0
        self.collision_time = 0.0
        self.qp_time = 0.0
        return None

    def _initial_path(self, template) -> np.ndarray:
        """The path that ignores collisions (Algorithm 2, line 3): the straight line, the start
        repeated for a free end, or the car driving along the line."""
        scene = self.scene
        T = template.T
        X = template.straight_line() if not template.free_end else np.tile(scene.start, (T, 1))
        if template.free_end and self.goal_q is not None:  # issue 17: the line to an IK goal
            X = template.straight_line(self.goal_q)
        if getattr(scene, "nonholonomic", False):  # issue 9 hook: the car drives the line
            from ccdrake.nonholonomic import initial_path

            X = initial_path(scene.start, scene.goal, T, scene.reverse)
        return X

    def _continuation(self, template, X, seq):
        """V_init, then each leaf set with its alphas (Algorithm 2, lines 4-12); returns the
        path, the names of the failed stages and whether the time limit (or Ctrl-C) cut it."""
        failed: list[str] = []
        if seq is None:  # no interpolation: the final solve faces every object at once
            return X, failed, False
        env = list(seq.initial)
        X, ok, _ = self._stage(template, X, "initial", None, 1.0, env, [])
        if not ok:
            failed.append("initial")
        for k, leaf_set in enumerate(seq.leaf_sets):
            if self.elapsed() > self.s.time_limit or interrupt.stop_requested():  # (or Ctrl-C)
                return X, failed, True
            interp = [(seq.parent[j], j) for j in leaf_set]
            X, ok = self._leaf_set(template, X, k, env, interp)
            if not ok:
                failed.append(f"leaf set {k + 1}")
            env = env + list(leaf_set)
        return X, failed, False

    def _final(self, template, X):
        """The final solve on every object, validated; densified and re-solved while the
        validator finds a gap between waypoints. Returns (X, final solve ok, validation, the
        template of the last solve)."""
        from ccdrake.validation import validate

        s, scene, robot, n_all = self.s, self.scene, self.robot, len(self.objects)
        X, final_ok, _ = self._stage(template, X, "final", None, 1.0, list(range(n_all)), [],
                                     force=True)
        t = time.perf_counter()
        val = validate(scene, X, robot=robot)
        self.clock.add("validation", time.perf_counter() - t)
        refinements = 0
        while (not val.valid and refinements < s.max_refinements and self.elapsed() < s.time_limit
               and not interrupt.stop_requested()):  # (or Ctrl-C)
            refinements += 1
            Xd = self._densify(X)
            t = time.perf_counter()
            template = self._template(Xd.shape[0])
            self.clock.add("setup", time.perf_counter() - t)
            X, final_ok, _ = self._stage(template, Xd, "refine", None, 1.0, list(range(n_all)),
                                         [], force=True)
            t = time.perf_counter()
            val = validate(scene, X, robot=robot)
            self.clock.add("validation", time.perf_counter() - t)
        return X, final_ok, val, template

    def _status(self, val, final_ok: bool, timed_out: bool) -> tuple[PlanStatus, str]:
        """The plan's status: SOLVED only when validated; otherwise what stopped it."""
        last = self.stages[-1]  # the final (or refine) solve
        if val.valid:
            return PlanStatus.SOLVED, ""
        if interrupt.stop_requested():  # Ctrl-C during the final solve: no refinement
            return PlanStatus.INTERRUPTED, "interrupted before the refinement; " + val.summary()
        if timed_out or self.elapsed() > self.s.time_limit:
            return PlanStatus.TIME_LIMIT, val.summary()
        if last.status == SqpStatus.QP_FAILURE.value:
            return PlanStatus.SOLVER_ERROR, val.summary()
        if final_ok:
            return PlanStatus.APPROXIMATE, val.summary()
        if last.status == SqpStatus.ITERATION_LIMIT.value:
            return PlanStatus.ITERATION_LIMIT, val.summary()
        return PlanStatus.INFEASIBLE, val.summary()

    def _interrupted(self, X, robot, template, end_kw) -> Result:
        """Ctrl-C (`ccdrake.interrupt`): the path so far, with status INTERRUPTED, validated
        unless a second Ctrl-C interrupts the validation too; the message says which."""
        from ccdrake.validation import validate

        last = self.stages[-1] if self.stages else None
        where = ("before the first stage (the path is the initial guess)" if last is None else
                 f"after {len(self.stages)} stage(s), the last {last.kind}"
                 + ("" if last.leaf_set is None else f" of leaf set {last.leaf_set + 1}")
                 + f" at alpha {last.alpha:.3g}")
        t = time.perf_counter()
        try:
            val = validate(self.scene, X, robot=robot)
        except KeyboardInterrupt:
            val = None
        self.clock.add("validation", time.perf_counter() - t)
        self.clock.add("collision", getattr(self, "collision_time", 0.0))
        self.clock.add("qp", getattr(self, "qp_time", 0.0))
        checked = ("not validated (interrupted again)" if val is None else
                   f"validated: {' '.join(val.summary().split())}")
        return self._result(
            PlanStatus.INTERRUPTED, X, f"interrupted {where}; the path so far was {checked}",
            validation=None if val is None else val.as_dict(),
            cost=float(np.sum(np.diff(X, axis=0) ** 2)),
            min_clearance=float("nan") if val is None else float(val.min_clearance),
            iterations=getattr(self, "n_iter", 0), end_handling=template.end_handling.as_dict(),
            **end_kw,
        )

    def _template(self, T: int) -> PathTemplate:
        """The program of T waypoints on the scene's robot and collision model, without the
        stages' collision constraints."""
        s = self.s
        check_problem_size(T, self.robot.n_dof, source="PlanSettings")  # before allocating
        return PathTemplate(
            self.scene, self.robot, self.col, T, self.d_hat, midpoints=s.midpoints, end_ramp=s.end_ramp,
            path_length_weight=s.path_length_weight, path_length_frame=s.path_length_frame,
            start_clearance=self.c_start, goal_clearance=self.c_goal, step_limit=self.step_limit,
            goal_set=self.goal_set, goal_rows=s.goal_rows,
            goal_margins=GoalMargins(position=s.goal_margin),
        )

    # --- issue 9 hooks: densification that keeps a nonholonomic car on its arcs
    def _densify(self, X):
        """T -> 2T - 1: midpoints of the steps (arc midpoints for a nonholonomic car)."""
        if getattr(self.scene, "nonholonomic", False):
            from ccdrake.nonholonomic import densify

            return densify(X)
        Xd = np.empty((2 * X.shape[0] - 1, X.shape[1]))
        Xd[0::2], Xd[1::2] = X, 0.5 * (X[:-1] + X[1:])
        return Xd


    def _discretize(self, robot, col):
        """(T, joint-step limit or None) from the straight line's motion (`discretization`)."""
        s, scene = self.s, self.scene
        goal = scene.start if scene.free_goal else np.asarray(scene.goal)
        Q = scene.start + np.linspace(0.0, 1.0, 5)[:, None] * (goal - scene.start)
        if s.max_step is None:
            return int(s.waypoints), None
        levers = joint_levers(robot, col, Q)
        T = waypoint_count(scene.start, goal, levers, s.max_step, s.step_fill,
                           int(s.waypoints), int(s.max_waypoints))
        return T, step_limits(levers, s.max_step)

    def _leaf_set(self, template, X, k, env, interp):
        """Glue leaf set k: alpha from 0 to 1 (Algorithm 2, lines 5-9)."""
        s = self.s
        alpha, step = 0.0, s.alpha_step
        ok_all = True
        while alpha < 1.0:
            if self.elapsed() > s.time_limit or interrupt.stop_requested():  # (or Ctrl-C)
                return X, False
            a_next = min(alpha + step, 1.0)
            if s.alpha_schedule == "front":
                obj = self.objects
                alphas = [float(front_alpha(obj[p], obj[j], self.shaping, a_next)) for p, j in interp]
            else:
                alphas = a_next
            X_new, ok, stage = self._stage(template, X, "interpolate", k, alphas, env, interp,
                                           tau=a_next)
            if ok:
                X, alpha = X_new, a_next
                if s.adaptive_alpha:
                    step = min(2.0 * step, 1.0)
            elif not self._interpolated_violated(stage, X_new):
                # The leaf objects are cleared; what is violated is fixed geometry, which a smaller
                # alpha step cannot help with: move on (the final stage decides).
                X, alpha, ok_all = X_new, a_next, False
            elif s.adaptive_alpha and (a_next - alpha) / 2 >= s.min_alpha_step:
                step = (a_next - alpha) / 2  # retry from the previous path with a smaller step
            else:
                X, alpha, ok_all = X_new, a_next, False  # keep going; the final stage decides
        return X, ok_all

    def _interpolated_violated(self, stage, X) -> bool:
        """Whether any interpolated (leaf) row of the stage is violated at path X."""
        t = time.perf_counter()
        out = stage.collision.interpolated_violated(X, self.s.stage_sqp.constraint_tol)
        self.collision_time += time.perf_counter() - t
        return out

    def _stop_now(self, info) -> bool:
        """SQP callback after every QP: stop the solve once the time limit has passed or Ctrl-C
        was pressed (the stage then ends STOPPED, and the planner stops at its boundary)."""
        return self.elapsed() > self.s.time_limit or interrupt.stop_requested()

    def _stage(self, template, X, kind, k, alpha, fixed, interp, force=False, tau=None):
        """One subproblem: its Drake program (`PathTemplate.stage`), solved from path X.

        ``alpha``: one value or one per interpolated pair; ``tau``: the schedule parameter.
        Returns (path, ok, the stage program).
        """
        t = time.perf_counter()
        final = kind in ("final", "refine")
        env = Environment.of(fixed, interp, alpha, self.shaping)
        # The arcs' bulge out of the swept hulls matters to the validator, i.e. to the path
        # that is returned: only the final and refinement solves pay for it.
        stage = template.stage(env, arc_margin=final and self.s.arc_margin)
        X = np.asarray(X, dtype=float)
        if self.s.skip_feasible and not force:
            tq = time.perf_counter()
            viol = stage.max_violation(X)
            self.collision_time += time.perf_counter() - tq
            if viol <= self.s.feasibility_tol:
                return self._record(stage, X, kind, k, alpha, tau, t, "skipped", 0, viol,
                                    float("nan")), True, stage
        sq = self.s.final_sqp if final else self.s.stage_sqp
        X, status, it, viol, cost, ok = self._solve(stage, X, sq)
        return self._record(stage, X, kind, k, alpha, tau, t, status, it, viol, cost), ok, stage

    def _solve(self, stage, X, sq):
        """Solve a stage's program with the configured solver from path X:
        (path, status text, iterations, violation, cost, ok)."""
        if self.s.solver == "sqp":
            solver = SqpSolver(sq, fast_constraints=stage.constraint_routes,
                               fast_costs=stage.cost_routes, callback=self._stop_now)
            result = solver.Solve(stage.prog, X.reshape(-1))
            res = solver.last_details
            X = result.GetSolution(stage.X)
            viol = float(res.violation)
            self.n_iter += res.iterations
            self.collision_time += res.timings.get("constraints", 0.0)
            self.qp_time += res.timings.get("qp", 0.0)
            ok = res.status == SqpStatus.CONVERGED or viol <= sq.constraint_tol
            return X, res.status.value, res.iterations, viol, res.cost, ok
        result = drake_solver(self.s.solver).Solve(stage.prog, X.reshape(-1), None)
        X = result.GetSolution(stage.X)
        viol = stage.max_violation(X)
        ok = result.is_success() or viol <= sq.constraint_tol
        return (X, result.get_solution_result().name, 0, viol,
                float(np.sum(np.diff(X, axis=0) ** 2)), ok)

    def _record(self, stage, X, kind, k, alpha, tau, t, status, it, viol, cost):
        """The stage's `StageRecord` (kept, logged, sent to ``progress``); returns X."""
        env = stage.env
        a_rec = float(tau if tau is not None else np.max(alpha))
        rec = StageRecord(kind=kind, leaf_set=k, alpha=a_rec, n_fixed=len(env.fixed),
                          interpolated=[list(p) for p in env.pairs], status=status,
                          iterations=int(it), time=time.perf_counter() - t, violation=viol,
                          cost=float(cost), skipped=status == "skipped", path=X.tolist(),
                          alphas=list(env.alphas), fixed=list(env.fixed))
        self.stages.append(rec)
        self.clock.add(f"stage_{kind}", rec.time)
        log.info("stage %s k=%s alpha=%.3f: %s in %d it, %.3f s, violation %.2e",
                 kind, k, a_rec, status, it, rec.time, viol)
        if self.progress is not None:
            self.progress({"kind": kind, "leaf_set": k, "alpha": a_rec, "status": status,
                           "time": rec.time, "iterations": it, "violation": viol,
                           "elapsed": self.elapsed(), "skipped": rec.skipped})
        return X


def drake_solver(name: str):
    """A Drake solver of the stages by name (`PlanSettings.solver`); SolverNotFound when this
    Drake wheel does not have it enabled."""
    from pydrake.solvers import IpoptSolver, NloptSolver, SnoptSolver

    cls = {"snopt": SnoptSolver, "ipopt": IpoptSolver, "nlopt": NloptSolver}[name]
    solver = cls()
    if not (solver.available() and solver.enabled()):
        raise SolverNotFound(f"PlanSettings.solver = {name!r}: {cls.__name__} is not available "
                             f"or not enabled in this Drake build")
    return solver
