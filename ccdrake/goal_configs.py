"""Goal configurations for free-end goals, found before the path (issue 17).

A goal region (`GoalRegion`, MoveIt semantics) or a pose target (`PoseGoal`) leaves the final
configuration free. Started from the start repeated, the SQP must drive the end into the region
through the collision rows alone, which it does not do for a pose 120 degrees away. MoveIt's
users get goal configurations from their IK plugin; so does the planner here: for every
alternative goal set, Drake's `InverseKinematics` on the validator's plant (the robot, its
attached object and the scene's obstacles in one SceneGraph) solves

* the region's position constraints: a box primitive as `AddPositionConstraint` on the box
  (in its own frame), a sphere as a point-to-point distance, a cylinder by its inscribed box;
  a union of primitives takes one primitive per solve, round robin;
* orientation constraints (absolute per-axis tolerances): `AddOrientationConstraint` with the
  smallest tolerance as the angle bound (the inscribed cone: every Euler or rotation-vector
  component of a rotation by theta is at most theta, up to O(theta^3)); with the x (or z)
  axis free, the angle between the link's and the target's x (or z) axes; any other free-axis
  pattern by the region's exact rows (`ccdrake.goals.goal_rows`);
* axis constraints (a link axis near a world plane) as an angle between vectors;
* joint constraints as bounds; joint limits; and a minimum signed distance to every obstacle
  and self-collision pair of the validator's filter (`AddMinimumDistanceLowerBoundConstraint`);

each region shrunk by a margin, from several seeds (the start, the middle of the joint range,
random ones from a fixed seed) with SNOPT, cost ``|q - seed|^2`` plus a pull towards the
region's centre (scaled by the region's size, so the answer does not sit on the boundary
nearest the seed, against a slot's tines) and the region's reference pose, if any. Each seed
first solves without the distance constraint (milliseconds); only an answer closer than the
wanted clearance is re-solved with it. Random seeds pull towards themselves (distinct
basins); the best answer is then polished towards the start. A configuration is kept only when the
independent checker accepts it (`ccdrake.validation.check_state`) AND it reaches the region
exactly (`ccdrake.goals.check_set`); the kept ones are deduplicated and ranked: the wanted
clearance first, then joint distance from the start (to 0.01 rad), then clearance. The search
stops with ``wanted`` configurations, after ``max_solves`` seeds, or on its time budget.

`plan_from_goal_configs` is the planner's use of them: the straight line from the start to the
best configuration is the initial path (the SQP still keeps the end free inside the region), the
next one is tried when a plan fails, and the Result says which was used.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
import weakref
from dataclasses import dataclass, field

import numpy as np

from ccdrake import goals
from ccdrake.errors import ProblemError
from ccdrake.scenes.model import GoalRegion, GoalSet, OrientationConstraint, PoseGoal
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class GoalConfigSettings:
    """IK goal configurations for free-end goals (GoalRegion, PoseGoal).

    enabled : seed the free end of a plan with IK goal configurations; False keeps the start
        repeated as the initial path [True].
    max_solves : IK seeds tried at most (per call, over all alternatives) [16].
    wanted : stop once this many distinct configurations with the wanted clearance are
        found [3].
    max_tries : goal configurations the planner tries, best first, before giving up [3].
    time_limit : s, the search stops after this once it holds a configuration [2.0].
    max_time : s, and after this (or ``time_limit`` if larger) in any case; the planner also
        caps it at a quarter of the plan's time limit [10.0].
    random_seed : seed of the random IK seeds (the search is deterministic) [0].
    min_distance : m, wanted signed distance to obstacles and between robot parts; None takes
        the plan's safe distance d_hat plus ``distance_margin`` [None].
    distance_margin : m, added to d_hat for ``min_distance`` None [5e-4].
    influence : m, pairs closer than ``min_distance`` plus this enter the distance
        constraint [0.01].
    position_margin : m, how far inside a position primitive the IK aims (capped at a quarter
        of its half-size) [1e-3].
    angle_margin : rad, shrink of every angular tolerance (capped at a quarter of it) [5e-3].
    dedup_tolerance : rad, two configurations whose joints all differ by less are one [0.05].
    attempt_share : fraction of the plan's remaining time any attempt but the last may use [0.5].
    pose_position_tolerance : m, a PoseGoal target (a cost, not a region) is seeded with its
        frame in a cube of this half-side [0.002].
    pose_orientation_tolerance : rad, and its rotation within this angle [0.01].
    pull_to_start : every seed's cost pulls towards the start; False pulls each towards its
        own seed (distinct basins) and then polishes the best answer towards the start [False].
    centre_weight : rad^2 of joint motion the IK trades for moving a region's point by its
        smallest half-size towards the centre (or a link by its smallest tolerance towards the
        target rotation); 0 leaves only the joint distance [1.0].
    target_scale : factor on a region's reference-pose weights (`GoalRegion.target`, 1/m^2 and
        1/rad^2) in the IK cost, where they compete with rad^2 of joint motion; 100 put the
        dish-rack placements at the reference pose, with no gain in planning (6/6 either way,
        medians within noise, benchmarks/README.md) [1].
    """

    enabled: bool = True
    max_solves: int = 32
    wanted: int = 3
    max_tries: int = 3
    time_limit: float = 2.0
    max_time: float = 10.0
    random_seed: int = 0
    min_distance: float | None = None
    distance_margin: float = 5e-4
    influence: float = 0.01
    position_margin: float = 1e-3
    angle_margin: float = 5e-3
    dedup_tolerance: float = 0.05
    attempt_share: float = 0.5
    pose_position_tolerance: float = 0.002
    pose_orientation_tolerance: float = 0.01
    pull_to_start: bool = False
    centre_weight: float = 1.0
    target_scale: float = 1.0

    _LABEL = "goal_configs"

    def __post_init__(self) -> None:
        check_fields(self)
        from ccdrake.errors import SettingsError

        def need(cond, key, what):
            if not cond:
                raise SettingsError(f"GoalConfigSettings.{key} must be {what}; got "
                                    f"{getattr(self, key)!r}")

        for key in ("max_solves", "wanted", "max_tries"):
            need(getattr(self, key) >= 1, key, ">= 1")
        need(self.time_limit > 0, "time_limit", "> 0 s")
        need(self.max_time > 0, "max_time", "> 0 s")
        need(self.min_distance is None or self.min_distance >= 0, "min_distance", "None or >= 0 m")
        for key in ("distance_margin", "position_margin", "angle_margin", "dedup_tolerance",
                    "centre_weight", "target_scale"):
            need(getattr(self, key) >= 0, key, ">= 0")
        need(self.influence > 0, "influence", "> 0 m")
        need(0 < self.attempt_share <= 1, "attempt_share", "in (0, 1]")
        need(self.pose_position_tolerance > 0, "pose_position_tolerance", "> 0 m")
        need(self.pose_orientation_tolerance > 0, "pose_orientation_tolerance", "> 0 rad")

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class GoalConfigs:
    """Goal configurations of a free-end goal, best first (`find_goal_configs`).

    configs : (K, n) configurations, each collision-free (`check_state`) and inside the region.
    alternatives : (K,) index of the goal set each one satisfies.
    distances : (K,) joint distance from the start, rad (Euclidean).
    clearances : (K,) validator clearance to obstacles, m (capped at its query range).
    solves : IK solves made; time : s spent.
    rejected : why solves were dropped, counts per reason ("solver", "collision", "region",
        "duplicate").
    message : one line for users (what was found, or why nothing was).
    """

    configs: np.ndarray
    alternatives: np.ndarray
    distances: np.ndarray
    clearances: np.ndarray
    solves: int
    time: float
    rejected: dict = field(default_factory=dict)
    message: str = ""
    min_distance: float = 0.0

    @property
    def found(self) -> int:
        return int(self.configs.shape[0])

    def __len__(self) -> int:
        return self.found

    def as_dict(self) -> dict:
        return {"found": self.found, "solves": self.solves, "time": self.time,
                "rejected": dict(self.rejected), "min_distance": self.min_distance,
                "distances": self.distances.tolist(), "clearances": self.clearances.tolist(),
                "alternatives": self.alternatives.tolist(), "message": self.message}


# ----------------------------------------------------------------------------- goal sets
def goal_sets(goal, settings: GoalConfigSettings | None = None) -> list[GoalSet]:
    """The alternatives IK seeds: a GoalRegion's goal sets, or for a PoseGoal its frame in a
    small cube and (unless its orientation weight is 0) within a small angle of its rotation."""
    st = settings or GoalConfigSettings()
    if isinstance(goal, GoalRegion):
        return list(goal.alternatives)
    if isinstance(goal, PoseGoal):
        from ccdrake.scenes.model import PositionConstraint, RegionPrimitive

        X = np.asarray(goal.pose)
        c = np.eye(4)
        c[:3, 3] = X[:3, 3]
        side = 2 * st.pose_position_tolerance
        pos = PositionConstraint(goal.frame, (RegionPrimitive("box", (side,) * 3, c),))
        ori = () if not goal.orientation_weight > 0 else (
            OrientationConstraint(goal.frame, X[:3, :3], np.full(3, st.pose_orientation_tolerance)),)
        return [GoalSet(position=(pos,), orientation=ori, name="pose target")]
    raise ProblemError(f"goal configurations need a GoalRegion or a PoseGoal; got "
                       f"{type(goal).__name__}")


def _shrink(v: float, margin: float) -> float:
    return v - min(margin, 0.25 * v)


class _Program:
    """One IK program for one goal set (one primitive of each position constraint), built once
    and re-solved from many seeds: the seed enters through the cost's coefficients."""

    def __init__(self, sd, context, robot, goal_set: GoalSet, choice: tuple[int, ...], target,
                 st, min_distance: float, with_distance: bool) -> None:
        from pydrake.math import RigidTransform, RotationMatrix
        from pydrake.multibody.inverse_kinematics import InverseKinematics

        plant = sd.plant
        self.context = context  # the IK keeps a pointer into it
        pctx = plant.GetMyMutableContextFromRoot(context)
        self.ik = ik = InverseKinematics(plant, pctx, with_joint_limits=True)
        self.q = q = ik.q()
        self.prog = prog = ik.get_mutable_prog()
        world = plant.world_frame()
        n = robot.n_dof
        for pc, k in zip(goal_set.position, choice):
            prim = pc.regions[k]
            frame = plant.GetFrameByName(pc.link)
            X = RigidTransform(prim.pose)
            if prim.kind == "sphere":
                r = _shrink(prim.dims[0], st.position_margin)
                ik.AddPointToPointDistanceConstraint(frame, pc.offset, world, prim.pose[:3, 3],
                                                     0.0, r)
                continue
            if prim.kind == "box":
                h = np.asarray(prim.dims) / 2
            else:  # cylinder (height, radius): its inscribed box
                height, rad = prim.dims
                h = np.array([rad / math.sqrt(2), rad / math.sqrt(2), height / 2])
            h = h - np.minimum(st.position_margin, 0.25 * h)
            ik.AddPositionConstraint(frame, pc.offset, world, X, -h, h)
        for oc in goal_set.orientation:
            frame = plant.GetFrameByName(oc.link)
            free = oc.tolerance >= math.pi
            tol = oc.tolerance
            if free.all():
                continue
            R_WD = RotationMatrix(oc.rotation)
            if not free.any():
                ik.AddOrientationConstraint(world, R_WD, frame, RotationMatrix(),
                                            _shrink(float(tol.min()), st.angle_margin))
            elif free.tolist() in ([True, False, False], [False, False, True]) and (
                    oc.parameterization == "xyz_euler"):
                # x free: the angle between the link's and the target's x axes bounds b and c;
                # z free: the angle between their z axes bounds a and b (cos = cos a cos b).
                ax = 0 if free[0] else 2
                e = np.eye(3)[ax]
                bound = _shrink(float(tol[~free].min()), st.angle_margin)
                ik.AddAngleBetweenVectorsConstraint(world, oc.rotation @ e, frame, e, 0.0, bound)
            else:  # any other pattern: the region's own rows (exact, local)
                self._rows(robot, GoalSet(orientation=(oc,)), st)
        for ac in goal_set.axes:
            frame = plant.GetFrameByName(ac.link)
            m = _shrink(ac.max_angle, st.angle_margin)
            ik.AddAngleBetweenVectorsConstraint(world, ac.normal, frame, ac.axis,
                                                math.pi / 2 - m, math.pi / 2 + m)
        for jc in goal_set.joints:
            lo, hi = jc.position - jc.below, jc.position + jc.above
            m = min(1e-4, 0.25 * (hi - lo))
            prog.AddBoundingBoxConstraint(max(lo + m, robot.lower[jc.index]),
                                          min(hi - m, robot.upper[jc.index]), q[jc.index])
        if with_distance:
            ik.AddMinimumDistanceLowerBoundConstraint(float(min_distance), float(st.influence))
        self.seed_cost = prog.AddQuadraticErrorCost(np.eye(n), np.zeros(n), q)
        if target is not None:  # the region's reference pose (dish-rack): a soft pull
            self._target_cost(plant, target, n, st.target_scale)
        if st.centre_weight > 0:  # towards the region's centre, away from its boundary
            self._centre_cost(plant, goal_set, choice, st.centre_weight)

    def _rows(self, robot, gs: GoalSet, st) -> None:
        """The goal set's exact rows (`goals.goal_rows`) as a Drake constraint with their
        analytic Jacobian (AutoDiff through the chain rule)."""
        from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

        margins = goals.GoalMargins(angle=st.angle_margin)
        _, _, lo, hi = goals.goal_rows(robot, gs, 0.5 * (robot.lower + robot.upper), margins)

        def rows(x):
            if x.dtype == object:
                c, J, _, _ = goals.goal_rows(robot, gs, ExtractValue(x).ravel(), margins)
                return InitializeAutoDiff(c.reshape(-1, 1), J @ ExtractGradient(x)).ravel()
            return goals.goal_rows(robot, gs, x, margins)[0]

        self.prog.AddConstraint(rows, lo, hi, self.q)

    def _target_cost(self, plant, target: PoseGoal, n: int, scale: float) -> None:
        """The region's reference pose as Drake position costs on the target frame: its origin
        (``w_p |dp|^2``) and, unless the orientation weight is 0, three points L = 0.1 m along
        its axes (``sum |dp_i|^2 = 2 L^2 theta^2`` for a small rotation theta, so each is
        weighted ``w_o / (2 L^2)``): smooth everywhere, unlike an angle."""
        X = np.asarray(target.pose)
        frame, world = plant.GetFrameByName(target.frame), plant.world_frame()
        L = 0.1
        pts = [(np.zeros(3), scale * target.position_weight)]
        if target.orientation_weight > 0:
            pts += [(L * e, scale * target.orientation_weight / (2 * L * L)) for e in np.eye(3)]
        for p, w in pts:
            self.ik.AddPositionCost(world, X[:3, :3] @ p + X[:3, 3], frame, p,
                                    np.asfortranarray(w * np.eye(3)))

    def _centre_cost(self, plant, goal_set: GoalSet, choice, w: float) -> None:
        """``w |p - c|^2 / s^2`` per position constraint (c its primitive's centre, s the
        primitive's smallest half-size) and ``w theta^2 / t^2`` per orientation constraint with
        no free axis (theta the angle to its target, t its smallest tolerance; as Drake's
        ``2 w / t^2 (1 - cos theta)``): a unit cost is the region's own size, so the answer
        sits inside it rather than on the boundary nearest the seed (where a slot's tines
        are)."""
        from pydrake.math import RotationMatrix

        world = plant.world_frame()
        for pc, k in zip(goal_set.position, choice):
            prim = pc.regions[k]
            half = {"box": min(prim.dims) / 2, "sphere": prim.dims[0]}.get(
                prim.kind, min(prim.dims[0] / 2, prim.dims[-1]))
            self.ik.AddPositionCost(world, prim.pose[:3, 3], plant.GetFrameByName(pc.link),
                                    pc.offset, np.asfortranarray(w / half**2 * np.eye(3)))
        for oc in goal_set.orientation:
            t = float(oc.tolerance.min())
            if np.any(oc.tolerance >= math.pi) or t <= 0:
                continue
            self.ik.AddOrientationCost(world, RotationMatrix(oc.rotation),
                                       plant.GetFrameByName(oc.link), RotationMatrix(),
                                       2 * w / t**2)

    def solve(self, q_seed: np.ndarray, q_pull: np.ndarray, solver, options):
        n = q_seed.shape[0]
        self.seed_cost.evaluator().UpdateCoefficients(2 * np.eye(n), -2 * q_pull,
                                                      float(q_pull @ q_pull))
        self.prog.SetInitialGuess(self.q, q_seed)
        res = solver.Solve(self.prog, None, options)
        return bool(res.is_success()), np.asarray(res.GetSolution(self.q), dtype=float)


def _solver():
    """SNOPT (IPOPT if this Drake has no SNOPT) with a loose optimality tolerance: only a
    feasible point is needed (it is checked exactly afterwards), and the signed-distance
    constraint is not smooth enough for SNOPT to certify optimality to 1e-6 (it then ran to its
    iteration limit, 1-2 s a solve, on dish-rack pose goals)."""
    from pydrake.solvers import IpoptSolver, SnoptSolver, SolverOptions

    snopt = SnoptSolver()
    opts = SolverOptions()
    if snopt.available() and snopt.enabled():
        opts.SetOption(snopt.solver_id(), "Major optimality tolerance", 1e-3)
        opts.SetOption(snopt.solver_id(), "Major iterations limit", 100)
        return snopt, opts
    ipopt = IpoptSolver()
    opts.SetOption(ipopt.solver_id(), "max_iter", 200)
    return ipopt, opts


_CONTEXTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _context(validator):
    """A clone of the validator's diagram context (its collision filter included: the filter
    lives in the context), made once per validator (cloning took 0.17 s on a mesh scene)."""
    ctx = _CONTEXTS.get(validator)
    if ctx is None:
        ctx = _CONTEXTS[validator] = validator.sd.context.Clone()
    return ctx


def _short(summary: str, keep: int = 3) -> str:
    """The first ``keep`` parts of a state check's summary (deepest contacts first)."""
    parts = summary.split("; ")
    return "; ".join(parts[:keep]) + (f"; and {len(parts) - keep} more" if len(parts) > keep
                                      else "")


def _choices(goal_set: GoalSet) -> list[tuple[int, ...]]:
    """Round-robin primitive choices of a goal set's position constraints (one per solve)."""
    sizes = [len(pc.regions) for pc in goal_set.position]
    k = max(sizes, default=1)
    return [tuple(i % s for s in sizes) for i in range(k)]


def _seeds(robot, start: np.ndarray, count: int, rng) -> list[np.ndarray]:
    """The start, the middle of the joint range, then uniform random configurations."""
    lo, hi = robot.lower, robot.upper
    lo_f = np.where(np.isfinite(lo), lo, -math.pi)
    hi_f = np.where(np.isfinite(hi), hi, math.pi)
    out = [np.clip(start, lo_f, hi_f), 0.5 * (lo_f + hi_f)]
    pad = 0.05 * (hi_f - lo_f)
    while len(out) < count:
        out.append(rng.uniform(lo_f + pad, hi_f - pad))
    return out[:count]


def find_goal_configs(scene, *, robot=None, settings: GoalConfigSettings | None = None,
                      d_hat: float | None = None, time_limit: float | None = None,
                      goal=None) -> GoalConfigs:
    """Collision-free configurations reaching ``scene.goal`` (or ``goal``), best first.

    ``robot`` reuses a built RobotModel (the validator's plant is built from it); ``d_hat``
    (m) sets the wanted clearance (``settings.min_distance`` None: d_hat + distance_margin;
    d_hat None: the scene's safe distance); ``time_limit`` (s) caps ``settings.max_time``.
    Never raises for an unreachable goal: the result is then empty and its message says why.
    """
    from ccdrake.validation import validator_for

    t0 = time.perf_counter()
    st = settings or GoalConfigSettings()
    goal = scene.goal if goal is None else goal
    sets = goal_sets(goal, st)
    validator = validator_for(scene, robot)
    robot = validator.robot
    start = np.asarray(scene.start, dtype=float)
    d_hat = float(scene.safe_distance if d_hat is None else d_hat)
    want_d = st.min_distance if st.min_distance is not None else d_hat + st.distance_margin
    hard = max(st.max_time, st.time_limit)
    hard = hard if time_limit is None else min(hard, float(time_limit))
    soft = min(st.time_limit, hard)
    target = goals.region_target(goal) if isinstance(goal, GoalRegion) else None
    solver, options = _solver()
    for gs in sets:  # unknown frames: a clear error before any solve
        for c in (*gs.position, *gs.orientation, *gs.axes):
            robot._frame(c.link)
    programs: dict = {}
    context = _context(validator)

    def program(a: int, choice, with_distance: bool) -> _Program:
        key = (a, choice, with_distance)
        if key not in programs:
            programs[key] = _Program(validator.sd, context, robot, sets[a], choice, target, st,
                                     want_d, with_distance)
        return programs[key]

    def clear(chk) -> float:
        return float(min(chk.min_clearance, chk.min_self_clearance))

    def attempt(a, ch, seed, pull):
        """(q, state check, the first solve's check) from one seed: the solve without the
        distance constraint, then, if that leaves the wanted clearance, with it from there;
        None if the first solve failed."""
        ok, q = program(a, ch, False).solve(seed, pull, solver, options)
        if not ok:
            return None
        q = np.clip(q, robot.lower, robot.upper)
        chk = validator.check_state(q)
        if chk.valid and clear(chk) >= want_d:
            return q, chk, chk
        _, q2 = program(a, ch, True).solve(q, pull, solver, options)
        q2 = np.clip(q2, robot.lower, robot.upper)
        chk2 = validator.check_state(q2)
        return (q2, chk2, chk) if (chk2.valid or not chk.valid) else (q, chk, chk)

    def reject(a, res) -> str | None:
        if res is None:
            return "solver"
        q, chk, first = res
        if not chk.valid:
            worst.setdefault("collision", _short(chk.summary()))
            return "collision"
        reach = goals.check_set(robot, sets[a], q)
        if not reach.ok:
            if not first.valid:  # inside the region it collided; out of it, it missed
                worst.setdefault("collision", "inside the region: " + _short(first.summary()))
                return "collision"
            worst.setdefault("region", reach.message)
            return "region"
        return None

    jobs = [(a, ch) for a, gs in enumerate(sets) for ch in _choices(gs)]
    rng = np.random.default_rng(st.random_seed)
    seeds = _seeds(robot, start, st.max_solves, rng)
    kept: list[tuple] = []  # (q, alternative, primitive choice, distance, clearance)
    rejected = {"solver": 0, "collision": 0, "region": 0, "duplicate": 0}
    worst: dict[str, str] = {}
    solves = 0
    for i, seed in enumerate(seeds):
        dt = time.perf_counter() - t0
        if dt > hard or (kept and dt > soft):
            break
        if sum(k[4] >= want_d for k in kept) >= st.wanted:
            break
        a, ch = jobs[i % len(jobs)]
        # The start is pulled towards itself; other seeds towards themselves (each lands in
        # its own basin: distinct configurations; the best is polished at the end).
        solves += 1
        res = attempt(a, ch, seed, start if i == 0 or st.pull_to_start else seed)
        why = reject(a, res)
        if why is not None:
            rejected[why] += 1
            continue
        q, chk, _ = res
        if any(np.max(np.abs(q - k[0])) < st.dedup_tolerance for k in kept):
            rejected["duplicate"] += 1
            continue
        kept.append((q, a, ch, float(np.linalg.norm(q - start)), clear(chk)))
    # Wanted clearance first, then joint distance (to 0.01 rad), then clearance.
    def rank(k):
        return (k[4] < want_d, round(k[3], 2), -k[4])

    kept.sort(key=rank)
    if kept and not st.pull_to_start and time.perf_counter() - t0 <= soft:
        q0, a0, ch0 = kept[0][:3]  # the best, polished towards the start (one more solve)
        res = attempt(a0, ch0, q0, start)
        if reject(a0, res) is None:
            cand = (res[0], a0, ch0, float(np.linalg.norm(res[0] - start)), clear(res[1]))
            if rank(cand) < rank(kept[0]):
                kept[0] = cand
                kept = [kept[0]] + [k for k in kept[1:] if np.max(np.abs(k[0] - cand[0]))
                                    >= st.dedup_tolerance]
        solves += 1
    n = robot.n_dof
    dt = time.perf_counter() - t0
    if kept:
        msg = (f"{len(kept)} goal configuration(s) from {solves} IK solve(s) in {dt:.2f} s; "
               f"the best {kept[0][3]:.2f} rad from the start, clearance "
               f"{kept[0][4] * 1e3:.1f} mm")
    else:
        why = ", ".join(f"{v} {k}" for k, v in rejected.items() if v)
        msg = (f"IK found no collision-free configuration reaching the goal in {solves} "
               f"solve(s) ({dt:.2f} s; rejected: {why or 'none'})")
        for k in ("collision", "region"):
            if k in worst:
                msg += f"; first {k} reject: {worst[k]}"
    return GoalConfigs(
        configs=np.array([k[0] for k in kept]).reshape(-1, n),
        alternatives=np.array([k[1] for k in kept], dtype=np.int64),
        distances=np.array([k[3] for k in kept]), clearances=np.array([k[4] for k in kept]),
        solves=solves, time=dt, rejected=rejected, message=msg, min_distance=float(want_d))


# ----------------------------------------------------------------------------- the planner's use
def plan_from_goal_configs(scene, settings, progress, t_start, planner_cls, alternatives):
    """Plan a free-end goal from IK goal configurations (issue 17).

    The robot is built once and shared by the IK (the validator's plant) and every attempt.
    Attempt i runs ``planner_cls(scene, settings', progress, t, goal_set=a_i, goal_q=q_i,
    robot=robot)``: its initial path is the straight line to q_i, its end stays free in goal
    set a_i. An attempt that does not validate hands the time left to the next configuration
    (at most ``max_tries``; every attempt but the last may use ``attempt_share`` of the time
    left). With no goal configuration the plan runs as before (the start repeated;
    ``alternatives(scene, settings, progress, t_start)`` for several goal sets), and a failure's
    message starts with why IK found none. ``end_handling`` records ``goal_config`` (index of
    the configuration used, None without), ``goal_configs_found``, the IK summary and the
    attempts' statuses; ``timings["goal_configs"]`` the IK time.
    """
    from ccdrake.robots import build_robot
    from ccdrake.validation import check_state

    st = settings.goal_configs
    robot = build_robot(scene, decomposition=settings.decomposition)
    if not check_state(scene, scene.start, robot=robot).valid:  # the planner says why
        return planner_cls(scene, settings, progress, t_start, robot=robot).run()
    d_hat = scene.safe_distance if settings.safe_distance is None else settings.safe_distance
    left = settings.time_limit - (time.perf_counter() - t_start)
    found = find_goal_configs(scene, robot=robot, settings=st, d_hat=d_hat,
                              time_limit=max(min(0.25 * settings.time_limit, 0.5 * left), 1e-3))
    info = {"goal_configs_found": found.found, "goal_configs": found.as_dict()}
    log.info("goal configurations: %s", found.message)
    if not found.found:
        if isinstance(scene.goal, GoalRegion) and len(scene.goal.alternatives) > 1:
            res = alternatives(scene, settings, progress, t_start)
        else:
            res = planner_cls(scene, settings, progress, t_start, robot=robot).run()
        res.end_handling = {**(res.end_handling or {}), "goal_config": None, **info}
        res.timings["goal_configs"] = found.time
        if not res.success:
            res.message = f"{found.message}; planned from the start repeated: {res.message}"
        return res
    tries = min(found.found, st.max_tries)
    first = res = None
    attempts: list[str] = []
    for i in range(tries):
        left = settings.time_limit - (time.perf_counter() - t_start)
        if left <= 0 and res is not None:
            break
        share = 1.0 if i == tries - 1 else st.attempt_share
        sub = dataclasses.replace(settings, time_limit=max(left * share, 1e-3))
        res = planner_cls(scene, sub, progress, time.perf_counter(),
                          goal_set=int(found.alternatives[i]), goal_q=found.configs[i],
                          robot=robot).run()
        attempts.append(res.status.value)
        res.end_handling = {**(res.end_handling or {}), "goal_config": i, **info}
        if first is None:
            first = res
        if res.success:
            break
    out = res if res.success else first
    out.end_handling["goal_config_attempts"] = attempts
    out.timings["goal_configs"] = found.time
    out.timings["total"] = time.perf_counter() - t_start
    out.settings = settings.as_dict()
    if not out.success and len(attempts) > 1:
        out.message = (f"none of {len(attempts)} goal configurations gave a valid path "
                       f"({', '.join(attempts)}); the first: {out.message}")
    return out
