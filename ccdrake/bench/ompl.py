"""OMPL's geometric planners (the ``ompl`` pip wheel) as benchmarked methods: ``ompl:<Planner>``.

State validity (``checker``), as a MoveIt user's OMPL has it, compiled:

- ``"drake"`` (default): Drake's SceneGraph ``HasCollisions`` (C++, FCL broadphase and
  narrowphase) on the validator's own collision geometry: the robot's and the attached
  object's collision shapes with the validator's self-collision filter
  (`RobotModel.build_diagram`), and the obstacles as the validator registers them
  (`ccdrake.robots.shapes.drake_shapes`: primitives exactly, convex meshes as Convex, a
  non-convex mesh as its triangles). A state is valid when it is inside the joint limits and
  no unfiltered pair touches or overlaps. A robot part wholly inside a non-convex obstacle
  mesh (no triangle touched) is not seen by the state check; the judge's validator still is.
- ``"python"``: the earlier checker, our collision model at margin zero (GJK on the scene's
  convex decomposition against the robot's convex pieces, batched in numpy), kept to measure
  the difference (benchmarks/README.md: about 6x slower per state).

Edges are checked by a Python `MotionValidator` that spaces the states like the validator
does: no robot point moves more than
``edge_step`` (m) between two checked states (chords of the pieces' vertices measured on a
``coarse_joint_step`` grid, so arcs are not much longer). With ``edge_step`` at the validator's
2 mm, an edge OMPL accepts is one our validator accepts unless the decomposition and the
original shapes differ by more than the step (measured in benchmarks/README.md). States are
checked in bisection order in chunks, so a colliding edge is usually rejected early.

Traps handled (../shared/PEERS.md): the asymptotically optimal planners (RRTstar,
InformedRRTstar, SORRTstar, PRMstar, BITstar, AORRTC) stop at their first exact solution
(``stop_at_first``: a path-length objective with an infinite cost threshold, which any
solution meets; otherwise they run to the timeout); paths are re-checked after
simplification (a simplified path failing ``check()`` is dropped for the raw one); the judge
checks endpoints (AORRTC can return [goal, goal]). The wheel's MotionValidator trampoline does
not fill KPIECE's ``lastValid`` (partial extensions are dropped), so KPIECE1/BKPIECE1/LBKPIECE1
extend all-or-nothing here.

The car (``robot: car``): a scene with a ``turning_radius`` attribute plans in OMPL's
Reeds-Shepp space (or Dubins when the scene says ``reverse: false``); otherwise in SE2. Curved
edges are output densely (``output_step``) as a polyline with the heading unwrapped.

Not in this wheel, so not run (the tables say "unavailable"): BiTRRT, TRRT, BiEST, LazyPRM
(`PAPER_UNAVAILABLE`).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from ccdrake.bench.methods import SOLVED, MethodResult, apply_overrides
from ccdrake.errors import SettingsError, SolverNotFound
from ccdrake.settings import check_fields

#: Geometric planners of OMPL 2.0's wheel (those present are offered).
GEOMETRIC_PLANNERS = ("RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "SORRTstar", "KPIECE1",
                      "BKPIECE1", "LBKPIECE1", "PRM", "PRMstar", "FMT", "BFMT", "BITstar", "AORRTC")
#: Asymptotically optimal planners: they run to the timeout unless stopped at a first solution.
OPTIMIZING = frozenset({"RRTstar", "InformedRRTstar", "SORRTstar", "PRMstar", "BITstar", "AORRTC"})
#: Planners of the paper's tables that this wheel does not have.
PAPER_UNAVAILABLE = ("BiTRRT", "TRRT", "BiEST", "LazyPRM")
_CHORD_SAFETY = 0.95  # as the validator: chords may be this fraction of the step (arc > chord)


def available_planners() -> list[str]:
    """The geometric planners of the installed OMPL wheel ([] when ompl is not installed)."""
    try:
        from ompl import geometric as og
    except ImportError:
        return []
    return [p for p in GEOMETRIC_PLANNERS if hasattr(og, p)]


@dataclass(frozen=True)
class OmplSettings:
    """Settings of the OMPL methods.

    edge_step : max motion of any robot point between two checked states of an edge, m
        [0.002, the validator's step].
    coarse_joint_step : joint motion per interval of the grid on which that motion is
        measured, rad (or m) [0.1].
    chunk : states per collision query when checking an edge [64].
    range : the planners' maximum extension (``setRange``), in state-space distance; None
        keeps each planner's default [None].
    simplify : shortcut and smooth the path (``simplifySolution``) after it is found [True].
    simplify_time : budget of the simplification, s; at most half the time left [1.0].
    stop_at_first : stop the optimizing planners at their first exact solution [True].
    car_space : "auto" (Reeds-Shepp / Dubins when the scene has ``turning_radius``, else
        SE2), "se2", "reeds_shepp" or "dubins" [auto].
    turning_radius : for car_space reeds_shepp / dubins when the scene has none, m [None].
    output_step : max state-space distance between output states on curved (car) edges [0.02].
    checker : state validity: "drake" (SceneGraph HasCollisions on the validator's geometry,
        compiled) or "python" (our collision model, numpy) [drake].
    """

    edge_step: float = 0.002
    coarse_joint_step: float = 0.1
    chunk: int = 64
    range: float | None = None
    simplify: bool = True
    simplify_time: float = 1.0
    stop_at_first: bool = True
    car_space: str = "auto"
    turning_radius: float | None = None
    output_step: float = 0.02
    checker: str = "drake"

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        for k in ("edge_step", "coarse_joint_step", "output_step"):
            if not (getattr(self, k) > 0):
                raise SettingsError(f"OmplSettings.{k} must be > 0; got {getattr(self, k)!r}")
        if int(self.chunk) < 1:
            raise SettingsError(f"OmplSettings.chunk must be >= 1; got {self.chunk!r}")
        if self.range is not None and not self.range > 0:
            raise SettingsError(f"OmplSettings.range must be None or > 0; got {self.range!r}")
        if self.checker not in ("drake", "python"):
            raise SettingsError(f"OmplSettings.checker must be 'drake' or 'python'; got "
                                f"{self.checker!r}")
        if self.car_space not in ("auto", "se2", "reeds_shepp", "dubins"):
            raise SettingsError(
                f"OmplSettings.car_space must be auto, se2, reeds_shepp or dubins; got "
                f"{self.car_space!r}")

    def as_dict(self) -> dict:
        return asdict(self)


class _Checker:
    """Validity of states and edges from our collision model (margin zero)."""

    def __init__(self, scene, settings: OmplSettings) -> None:
        from ccdrake.collision import CollisionModel, CollisionSettings
        from ccdrake.geometry.decompose import DecompositionSettings, decompose_scene
        from ccdrake.robots import build_robot

        self.robot = build_robot(scene)
        objects = decompose_scene(scene, DecompositionSettings())
        self.col = CollisionModel(self.robot, objects,
                                  CollisionSettings(margin=0.0, contact_vertices=0, self_margin=0.0))
        self.lo, self.hi = self.robot.lower, self.robot.upper
        self.s = settings
        self.n_states = 0
        self.n_edges = 0

    def valid(self, Q: np.ndarray) -> np.ndarray:
        """(T,) bool: inside the limits and no robot piece overlapping an object or another
        checked piece (GJK intersection test on the collision model's polytopes, the boolean
        form of ``CollisionModel.clearance(Q, 0) >= 0`` without its penetration depths)."""
        from ccdrake.geometry.distance import gjk_distance

        Q = np.atleast_2d(Q)
        self.n_states += Q.shape[0]
        ok = np.all((Q >= self.lo - 1e-12) & (Q <= self.hi + 1e-12), axis=1)
        idx = np.flatnonzero(ok)
        if idx.size == 0:
            return ok
        col = self.col
        _, verts = col.place(Q[idx])  # (T, P, K, 3)
        lo, hi = verts.min(axis=2), verts.max(axis=2)
        bad = np.zeros(idx.size, dtype=bool)
        ob = col.object_bounds
        if ob.shape[0]:
            near = np.all((lo[:, :, None, :] <= ob[None, None, :, 1, :])
                          & (hi[:, :, None, :] >= ob[None, None, :, 0, :]), axis=3)
            t, p, o = np.nonzero(near)
            if t.size:
                _, inter = gjk_distance(verts[t, p], col.object_vertices[o])
                bad[t[inter]] = True
        pairs = self.robot.self_pairs
        if len(pairs):
            i, j = pairs[:, 0], pairs[:, 1]
            near = np.all((lo[:, i] <= hi[:, j]) & (hi[:, i] >= lo[:, j]), axis=2)
            near[bad] = False
            t, k = np.nonzero(near)
            if t.size:
                _, inter = gjk_distance(verts[t, i[k]], verts[t, j[k]])
                bad[t[inter]] = True
        ok[idx] = ~bad
        return ok

    def edge_params(self, Qc: np.ndarray) -> np.ndarray:
        """Path parameters in (0, 1] spacing an edge given its coarse samples Qc (m+1, n)."""
        _, verts = self.col.place(Qc)
        d = np.linalg.norm(verts[1:] - verts[:-1], axis=3).max(axis=(1, 2))
        m = Qc.shape[0] - 1
        n = np.maximum(1, np.ceil(d / (_CHORD_SAFETY * self.s.edge_step)).astype(np.int64))
        u = np.concatenate([(k + np.arange(1, n[k] + 1) / n[k]) / m for k in range(m)])
        return u

    def edge_ok(self, Q: np.ndarray) -> bool:
        """All states of an edge valid, checked in bisection order in chunks."""
        self.n_edges += 1
        N = Q.shape[0]
        order = _bisection_order(N)
        for a in range(0, N, int(self.s.chunk)):
            if not np.all(self.valid(Q[order[a:a + int(self.s.chunk)]])):
                return False
        return True


class _DrakeChecker(_Checker):
    """States checked by Drake's SceneGraph ``HasCollisions`` on the validator's collision
    geometry (see the module doc); edge spacing as `_Checker` (the collision model's pieces)."""

    def __init__(self, scene, settings: OmplSettings) -> None:
        super().__init__(scene, settings)
        self._scene = scene
        self.sd = self.robot.build_diagram(extra=self._register_obstacles)
        self._port = self.sd.scene_graph.get_query_output_port()

    def _register_obstacles(self, plant, scene_graph) -> None:
        """The obstacles' collision pieces, as `ccdrake.validation.Validator` registers them."""
        from pydrake.geometry import ProximityProperties

        from ccdrake.robots.model import rigid
        from ccdrake.robots.shapes import drake_shapes

        world = plant.world_body()
        for ob in self._scene.obstacles:
            shapes = drake_shapes(ob.shape, ob.id, resolve=self._scene.resolve)
            for piece in shapes.pieces:
                plant.RegisterCollisionGeometry(world, rigid(ob.pose @ piece.X_OG), piece.shape,
                                                f"obstacle:{piece.name}", ProximityProperties())

    def valid(self, Q: np.ndarray) -> np.ndarray:
        """(T,) bool: inside the limits and ``HasCollisions()`` false."""
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        self.n_states += Q.shape[0]
        ok = np.all((Q >= self.lo - 1e-12) & (Q <= self.hi + 1e-12), axis=1)
        plant, ctx = self.sd.plant, self.sd.plant_context
        sg_ctx, port = self.sd.sg_context, self._port
        for t in np.flatnonzero(ok):
            plant.SetPositions(ctx, Q[t])
            if port.Eval(sg_ctx).HasCollisions():
                ok[t] = False
        return ok


def make_checker(scene, settings: OmplSettings) -> _Checker:
    """The state and edge checker ``settings.checker`` names."""
    return (_Checker if settings.checker == "python" else _DrakeChecker)(scene, settings)


def _bisection_order(n: int) -> np.ndarray:
    """Indices 0..n-1 ordered by their bit-reversed rank (a van der Corput order): spread first."""
    if n <= 2:
        return np.arange(n)[::-1]
    bits = int(math.ceil(math.log2(n)))
    idx = np.arange(1 << bits)
    rev = np.zeros_like(idx)
    for b in range(bits):
        rev |= ((idx >> b) & 1) << (bits - 1 - b)
    keys = np.argsort(rev, kind="stable")
    return keys[keys < n]


class _Space:
    """An OMPL state space for the scene's robot and conversions to and from our q."""

    def __init__(self, scene, robot, settings: OmplSettings) -> None:
        from ompl import base as ob

        self.ob = ob
        self.n = robot.n_dof
        self.kind = "real"
        if scene.robot == "car":
            kind = settings.car_space
            radius = getattr(scene, "turning_radius", None) or settings.turning_radius
            if kind == "auto":
                kind = "se2" if radius is None else (
                    "reeds_shepp" if getattr(scene, "reverse", True) else "dubins")
            if kind in ("reeds_shepp", "dubins") and not radius:
                raise SettingsError(f"ompl: car_space {kind} needs a turning radius (scene "
                                    f"turning_radius or the turning_radius setting)")
            if kind == "se2":
                space = ob.SE2StateSpace()
            elif kind == "reeds_shepp":
                space = ob.ReedsSheppStateSpace(float(radius))
            else:
                space = ob.DubinsStateSpace(float(radius))
            b = ob.RealVectorBounds(2)
            for i in range(2):
                b.setLow(i, float(robot.lower[i]))
                b.setHigh(i, float(robot.upper[i]))
            space.setBounds(b)
            self.kind = kind
            self.turning_radius = radius
        else:
            space = ob.RealVectorStateSpace(self.n)
            b = ob.RealVectorBounds(self.n)
            for i in range(self.n):
                b.setLow(i, float(robot.lower[i]))
                b.setHigh(i, float(robot.upper[i]))
            space.setBounds(b)
        self.space = space
        self._scratch = space.allocState()

    def to_q(self, s) -> np.ndarray:
        if self.kind == "real":
            return np.array([s[i] for i in range(self.n)])
        return np.array([s.getX(), s.getY(), s.getYaw()])

    def state(self, q):
        s = self.space.allocState()
        if self.kind == "real":
            for i in range(self.n):
                s[i] = float(q[i])
        else:
            s.setXY(float(q[0]), float(q[1]))
            s.setYaw(float((q[2] + math.pi) % (2 * math.pi) - math.pi))
        return s

    def along(self, s1, s2, u: np.ndarray) -> np.ndarray:
        """States at parameters u of the motion s1 -> s2, as (len(u), n) configurations."""
        if self.kind in ("real", "se2"):
            q1, q2 = self.to_q(s1), self.to_q(s2)
            dq = q2 - q1
            if self.kind == "se2":  # SE2 turns the short way, as its interpolate does
                dq[2] = (dq[2] + math.pi) % (2 * math.pi) - math.pi
            return q1 + np.asarray(u)[:, None] * dq
        out = np.empty((len(u), self.n))
        for k, t in enumerate(u):
            self.space.interpolate(s1, s2, float(t), self._scratch)
            out[k] = self.to_q(self._scratch)
        return out

    def coarse(self, s1, s2, step: float) -> np.ndarray:
        if self.kind in ("real", "se2"):
            dq = self.to_q(s2) - self.to_q(s1)
            if self.kind == "se2":
                dq[2] = (dq[2] + math.pi) % (2 * math.pi) - math.pi
            d = float(np.abs(dq).max())
        else:
            d = float(self.space.distance(s1, s2))
        m = max(1, int(math.ceil(d / step)))
        return np.linspace(0.0, 1.0, m + 1)


class OmplMethod:
    """``ompl:<Planner>``: one geometric planner of the OMPL wheel (see the module doc)."""

    def __init__(self, planner: str, overrides: dict | None = None) -> None:
        avail = available_planners()
        if planner not in avail:
            if not avail:
                raise SolverNotFound("ompl is not installed: pip install -e '.[bench]'")
            why = (" (in the paper's tables, but not in the OMPL wheel: reported as unavailable)"
                   if planner in PAPER_UNAVAILABLE else "")
            raise SolverNotFound(f"unknown OMPL planner {planner!r}{why}; available: "
                                 f"{', '.join('ompl:' + p for p in avail)}")
        self.planner = planner
        self.name = f"ompl:{planner}"
        self.settings = apply_overrides(OmplSettings, overrides, self.name)

    def solve(self, scene, time_limit: float, seed: int) -> MethodResult:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou

        t0 = time.perf_counter()
        st = self.settings
        ou.setLogLevel(ou.LOG_NONE)
        ou.RNG.setSeed(int(seed))
        if not isinstance(scene.goal, np.ndarray):
            return MethodResult("error", time=time.perf_counter() - t0,
                                message="OMPL needs a joint goal (the runner derives one)")
        chk = make_checker(scene, st)
        sp = _Space(scene, chk.robot, st)
        ss = og.SimpleSetup(sp.space)
        ss.setStateValidityChecker(lambda s: bool(chk.valid(sp.to_q(s)[None])[0]))
        si = ss.getSpaceInformation()

        class _Motion(ob.MotionValidator):
            def checkMotion(self, s1, s2, *rest):
                Qc = sp.along(s1, s2, sp.coarse(s1, s2, st.coarse_joint_step))
                u = chk.edge_params(Qc)
                return chk.edge_ok(sp.along(s1, s2, u))

        mv = _Motion(si)
        si.setMotionValidator(mv)
        start, goal = sp.state(scene.start), sp.state(scene.goal)
        ss.setStartAndGoalStates(start, goal)
        planner = getattr(og, self.planner)(si)
        if st.range is not None and hasattr(planner, "setRange"):
            planner.setRange(float(st.range))
        ss.setPlanner(planner)
        if st.stop_at_first and self.planner in OPTIMIZING:
            # PEERS.md: these run to the timeout unless an objective's cost threshold is met;
            # an infinite threshold is met by any solution, so they stop at the first.
            obj = ob.PathLengthOptimizationObjective(si)
            obj.setCostThreshold(ob.Cost(math.inf))
            ss.setOptimizationObjective(obj)
        ss.setup()
        t_setup = time.perf_counter() - t0
        budget = max(1e-3, float(time_limit) - t_setup)
        ptc = ob.timedPlannerTerminationCondition(budget)
        if st.stop_at_first:
            ptc = ob.plannerOrTerminationCondition(
                ptc, ob.exactSolnPlannerTerminationCondition(ss.getProblemDefinition()))
        t1 = time.perf_counter()
        status = ss.solve(ptc)
        t_plan = time.perf_counter() - t1
        status_text = str(status.asString() if hasattr(status, "asString") else status)
        info = {"planner_status": status_text, "edge_step": st.edge_step, "checker": st.checker,
                "space": sp.kind, "states_checked": chk.n_states, "edges_checked": chk.n_edges}
        timings = {"setup": t_setup, "plan": t_plan}
        if sp.kind in ("reeds_shepp", "dubins"):
            info["turning_radius"] = float(sp.turning_radius)
        if not ss.haveExactSolutionPath():
            low = status_text.lower()
            code = ("invalid_start" if "invalid start" in low else
                    "invalid_goal" if "invalid goal" in low else
                    "approximate" if "approximate" in low else
                    "time_limit" if ("timeout" in low or "approximate" in low) else
                    low.replace(" ", "_") or "failed")
            return MethodResult(code, time=time.perf_counter() - t0, timings=timings, info=info,
                                message=status_text)
        time_first = time.perf_counter() - t0
        raw = ss.getSolutionPath()
        raw_states = [sp.to_q(s) for s in raw.getStates()]
        info["raw_states"] = len(raw_states)
        info["raw_length"] = float(raw.length())
        states = raw_states
        left = float(time_limit) - (time.perf_counter() - t0)
        if st.simplify and left > 0.01:
            t2 = time.perf_counter()
            # Half of what is left: OMPL's simplifier overruns its budget by one edge check.
            ss.simplifySolution(min(st.simplify_time, 0.5 * left))
            timings["simplify"] = time.perf_counter() - t2
            simp = ss.getSolutionPath()
            if simp.check():
                states = [sp.to_q(s) for s in simp.getStates()]
                info["simplified"] = True
            else:  # PEERS.md: simplification can break a path; keep the checked raw one
                info["simplified"] = False
                info["simplify_rejected"] = True
        path = self._polyline(sp, states, scene, st)
        total = time.perf_counter() - t0
        return MethodResult(SOLVED, path=path, time=total,
                            time_first=time_first if total - time_first > 1e-3 else None,
                            timings=timings, info=info, message=status_text)

    @staticmethod
    def _polyline(sp: _Space, states: list[np.ndarray], scene, st: OmplSettings) -> np.ndarray:
        P = np.asarray(states, dtype=float)
        if sp.kind == "real":
            return P
        pieces = [P[:1]]
        for a, b in zip(states[:-1], states[1:]):
            s1, s2 = sp.state(a), sp.state(b)
            d = float(sp.space.distance(s1, s2))
            m = max(1, int(math.ceil(d / st.output_step)))
            pieces.append(sp.along(s1, s2, np.arange(1, m + 1) / m))
        Q = np.vstack(pieces)
        Q[:, 2] = np.unwrap(Q[:, 2])
        Q[:, 2] += scene.start[2] - Q[0, 2]  # a multiple of 2 pi: the path starts at the start
        Q[0] = scene.start
        return Q
