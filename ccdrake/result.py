"""The result of a planning run: status, path, validation, timings, per-stage statistics.

Saved as JSON with the scene embedded (`Result.save` / `Result.load`), so `ccdrake validate
result.json` and `ccdrake view result.json` need nothing else.
"""

from __future__ import annotations

import json
import logging
import os
import platform
from dataclasses import MISSING, asdict, dataclass, field, fields
from enum import Enum
from pathlib import Path

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.io import atomic_write_text

log = logging.getLogger(__name__)


class PlanStatus(str, Enum):
    """Outcome of `ccdrake.plan` (values from OMPL's PlannerStatus and Drake's SolutionResult)."""

    SOLVED = "solved"  #: a path that the independent validator accepts
    APPROXIMATE = "approximate"  #: the optimiser converged but the validator rejects the path
    INVALID_START = "invalid_start"  #: the start is out of limits or in collision
    INVALID_GOAL = "invalid_goal"  #: the goal is out of limits or in collision
    INFEASIBLE = "infeasible"  #: the final solve ended infeasible (at its largest penalty)
    ITERATION_LIMIT = "iteration_limit"  #: the final solve ran out of QP solves while infeasible
    TIME_LIMIT = "time_limit"  #: the planner's time budget ran out
    SOLVER_ERROR = "solver_error"  #: a QP backend failed in the final solve
    #: stopped by the user (Ctrl-C, `ccdrake.interrupt`) at a stage boundary: the path so far,
    #: validated (``validation`` set) unless the message says it was not
    INTERRUPTED = "interrupted"


@dataclass
class StageRecord:
    """One subproblem of Algorithm 2 (or a final/refinement solve).

    kind : "initial" (V_init), "interpolate" (leaf set k at alpha), "final" (all fixed),
        "refine" (re-solve after densifying the path). leaf_set : k (0-based) or None.
    alpha : the schedule parameter (alpha itself for the uniform schedule, tau for the front
        schedule); alphas : the alpha of each interpolated pair.
    path : the path after this stage, (T, n), kept so viewers can replay the continuation.
    fixed : the fixed object indices (the stage's `ccdrake.environment.Environment`, with
        ``interpolated`` and ``alphas``), so a viewer shows exactly what the optimiser saw.
    """

    kind: str
    leaf_set: int | None
    alpha: float
    n_fixed: int
    interpolated: list
    status: str
    iterations: int
    time: float
    violation: float
    cost: float
    skipped: bool = False
    path: list | None = None
    alphas: list | None = None
    fixed: list | None = None

    @property
    def label(self) -> str:
        """What users see: "initial", "leaf set 1" (numbered from 1, as every printed line and
        the playback number them; ``leaf_set`` itself is 0-based), "final" or "refine"."""
        return self.kind if self.leaf_set is None else f"leaf set {self.leaf_set + 1}"


def _jsonable(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.floating):
        x = float(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, os.PathLike):
        return os.fspath(x)
    if isinstance(x, Enum):
        return x.value
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float) and not np.isfinite(x):
        return None if np.isnan(x) else ("inf" if x > 0 else "-inf")
    return x


def _cpu_name() -> str:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:  # not Linux
        return platform.processor() or platform.machine()
    for line in text.splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or platform.machine()


def machine_info() -> dict:
    """Host description recorded with every result and benchmark row."""
    return {"host": platform.node(), "cpu": _cpu_name(), "cores": os.cpu_count(),
            "python": platform.python_version()}


@dataclass
class Result:
    """What `ccdrake.plan` returns. ``success`` is True only for a validated path."""

    status: PlanStatus
    path: np.ndarray | None
    validation: dict | None = None
    cost: float = float("nan")
    min_clearance: float = float("nan")
    iterations: int = 0
    timings: dict = field(default_factory=dict)
    stages: list[StageRecord] = field(default_factory=list)
    sequence: dict | None = None
    n_objects: int = 0
    n_initial: int = 0
    end_handling: dict | None = None
    settings: dict = field(default_factory=dict)
    scene: dict | None = None
    message: str = ""
    method: str = "ccdrake"
    machine: dict = field(default_factory=machine_info)
    #: where the result was read from or last saved (for messages; not written to the JSON)
    source: str = field(default="", repr=False, compare=False)

    @property
    def success(self) -> bool:
        return self.status == PlanStatus.SOLVED and bool(self.validation and self.validation.get("valid"))

    def __bool__(self) -> bool:  # truthy only for a solution, as OMPL's PlannerStatus
        return self.success

    def summary(self) -> str:
        """One line: status, time, stages, clearance."""
        t = self.timings.get("total", float("nan"))
        clr = self.min_clearance * 1000 if np.isfinite(self.min_clearance) else float("nan")
        return (
            f"{self.status.value}: {t:.2f} s, {len(self.stages)} stages, {self.iterations} SQP iterations, "
            f"{self.n_initial}/{self.n_objects} objects in V_init, min clearance {clr:.2f} mm"
            + (f" ({self.message})" if self.message else "")
        )

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict:
        d = asdict(self)
        d.pop("source", None)
        d["status"] = self.status.value
        d["success"] = self.success
        return _jsonable(d)

    def save(self, path) -> Path:
        """Write the result as JSON, atomically (`ccdrake.io`): on failure (full disk, no
        permission) a ProblemError names the file and the reason, and a previous file at
        ``path`` is left intact."""
        text = json.dumps(self.to_dict(), indent=1, allow_nan=False, default=str)
        p = atomic_write_text(path, text, what="result file")
        self.source = str(p)
        return p

    @classmethod
    def load(cls, path) -> Result:
        """Read a result JSON written by `save`; ProblemError naming the file (and the key) when
        it cannot be read or does not hold a result."""
        p = Path(path).expanduser()
        try:
            raw = p.read_bytes()
        except OSError as exc:
            raise ProblemError(f"{p}: cannot read the result file ({exc.strerror or exc})") from exc
        try:
            d = json.loads(raw.decode("utf-8"))
        except UnicodeDecodeError as exc:
            raise ProblemError(f"{p}: not a result file (not UTF-8 text: {exc.reason} at byte "
                               f"{exc.start})") from exc
        except (json.JSONDecodeError, RecursionError) as exc:
            raise ProblemError(f"{p}: not a readable result JSON ({exc}); the file may be "
                               f"truncated") from exc
        return cls.from_dict(d, source=str(p))

    @classmethod
    def from_dict(cls, d: dict, source: str = "<dict>") -> Result:
        """A Result from its `to_dict` mapping; every key is checked (type and shape) and any
        defect raises ProblemError naming ``source``, the key and the value. Unknown keys (a
        newer ccdrake's) are ignored with a warning; ``success`` is recomputed, not read."""
        if not isinstance(d, dict):
            raise ProblemError(f"{source}: expected a result mapping (a JSON object) at the top "
                               f"level; got {type(d).__name__}")
        r = _Reader(source)
        status = d.get("status")
        if status is None:
            raise ProblemError(f"{source}: key 'status': missing (required)")
        try:
            status = PlanStatus(status)
        except (ValueError, TypeError):
            raise r.fail("status", f"expected one of {[s.value for s in PlanStatus]}", status) from None
        unknown = sorted(str(k) for k in d if k not in _RESULT_KEYS)
        if unknown:
            log.warning("%s: ignoring unknown result key(s) %s", source, unknown)
        scene = r.opt_dict("scene", d.get("scene"))
        n_dof = {"franka": 7, "car": 3}.get(scene.get("robot")) if scene else None
        kw = dict(
            validation=r.opt_dict("validation", d.get("validation")),
            cost=r.number("cost", d.get("cost")),
            min_clearance=r.number("min_clearance", d.get("min_clearance")),
            iterations=r.count("iterations", d.get("iterations", 0)),
            timings=r.timings("timings", d.get("timings", {})),
            sequence=r.opt_dict("sequence", d.get("sequence")),
            n_objects=r.count("n_objects", d.get("n_objects", 0)),
            n_initial=r.count("n_initial", d.get("n_initial", 0)),
            end_handling=r.opt_dict("end_handling", d.get("end_handling")),
            settings=r.opt_dict("settings", d.get("settings", {})) or {},
            scene=scene,
            message=r.string("message", d.get("message", "")),
            method=r.string("method", d.get("method", "ccdrake")),
            machine=r.opt_dict("machine", d.get("machine", {})) or {},
        )
        path = r.matrix("path", d.get("path"), n_dof, allow_none=True)
        stages_raw = d.get("stages", [])
        if not isinstance(stages_raw, list):
            raise r.fail("stages", "expected a list of stage records", stages_raw)
        stages = [r.stage(f"stages[{i}]", s, n_dof) for i, s in enumerate(stages_raw)]
        out = cls(status=status, path=path, stages=stages, **kw)
        out.source = source
        return out

    def scene_object(self):
        """The embedded scene as a `ccdrake.scenes.model.Scene` (checked like a scene file)."""
        where = self.source or "this result"
        if self.scene is None:
            raise ProblemError(f"{where}: key 'scene': the result has no embedded scene")
        from ccdrake.scenes import scene_from_dict

        return scene_from_dict(self.scene, source=f"{where} (embedded scene)")


_RESULT_KEYS = frozenset(f.name for f in fields(Result)) - {"source"} | {"success"}
_STAGE_FIELDS = {f.name: f for f in fields(StageRecord)}
_STAGE_REQUIRED = [f.name for f in fields(StageRecord) if f.default is MISSING]


class _Reader:
    """Checked readers of result JSON values; errors name the file, the key and the value."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str, value) -> ProblemError:
        text = repr(value)
        text = text if len(text) <= 120 else text[:117] + "..."
        return ProblemError(f"{self.source}: key '{key}': {problem}; got {text}")

    def number(self, key: str, v) -> float:
        """A number; None is NaN and "inf" / "-inf" are infinities (as `_jsonable` writes)."""
        if v is None:
            return float("nan")
        if isinstance(v, str) and v in ("inf", "-inf"):
            return float(v)
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return float(v)
        raise self.fail(key, "expected a number, null, \"inf\" or \"-inf\"", v)

    def count(self, key: str, v) -> int:
        if isinstance(v, int) and not isinstance(v, bool) and v >= 0:
            return v
        raise self.fail(key, "expected an integer >= 0", v)

    def string(self, key: str, v) -> str:
        if isinstance(v, str):
            return v
        raise self.fail(key, "expected a string", v)

    def opt_dict(self, key: str, v) -> dict | None:
        if v is None or isinstance(v, dict):
            return v
        raise self.fail(key, "expected a mapping or null", v)

    def timings(self, key: str, v) -> dict:
        if not isinstance(v, dict):
            raise self.fail(key, "expected a mapping of phase names to seconds", v)
        return {str(k): self.number(f"{key}.{k}", t) for k, t in v.items()}

    def matrix(self, key: str, v, n: int | None, allow_none: bool = False) -> np.ndarray | None:
        """A (T, n) path: a list of T >= 1 rows of n numbers (n = the scene robot's dof)."""
        if v is None and allow_none:
            return None
        if not isinstance(v, list) or not v:
            raise self.fail(key, "expected a non-empty list of waypoints (lists of numbers)", v)
        width = None
        for i, row in enumerate(v):
            if not isinstance(row, list) or not row:
                raise self.fail(f"{key}[{i}]", "expected a list of joint values", row)
            if width is None:
                width = len(row)
            elif len(row) != width:
                raise self.fail(f"{key}[{i}]", f"ragged path: {len(row)} values where row 0 has "
                                f"{width}", row)
        if n is not None and width != n:
            raise self.fail(key, f"expected {n} joint values per waypoint for the scene's robot, "
                            f"got {width}", v[0])
        out = np.empty((len(v), width))
        for i, row in enumerate(v):
            for j, x in enumerate(row):
                out[i, j] = self.number(f"{key}[{i}][{j}]", x)
        return out

    def stage(self, key: str, s, n: int | None) -> StageRecord:
        if not isinstance(s, dict):
            raise self.fail(key, "expected a stage record (a mapping)", s)
        missing = [k for k in _STAGE_REQUIRED if k not in s]
        if missing:
            raise ProblemError(f"{self.source}: key '{key}.{missing[0]}': missing (required)")
        unknown = sorted(str(k) for k in s if k not in _STAGE_FIELDS)
        if unknown:
            log.warning("%s: ignoring unknown key(s) %s in %s", self.source, unknown, key)
        kw = {}
        for name in ("kind", "status"):
            kw[name] = self.string(f"{key}.{name}", s[name])
        leaf = s.get("leaf_set")
        if leaf is not None:
            leaf = self.count(f"{key}.leaf_set", leaf)
        kw["leaf_set"] = leaf
        for name in ("n_fixed", "iterations"):
            kw[name] = self.count(f"{key}.{name}", s[name])
        for name in ("alpha", "time", "violation", "cost"):
            kw[name] = self.number(f"{key}.{name}", s[name])
        kw["skipped"] = s.get("skipped", False)
        if not isinstance(kw["skipped"], bool):
            raise self.fail(f"{key}.skipped", "expected true or false", kw["skipped"])
        inter = s["interpolated"]
        if not isinstance(inter, list) or not all(
            isinstance(p, list) and len(p) == 2
            and all(isinstance(i, int) and not isinstance(i, bool) and i >= 0 for i in p)
            for p in inter
        ):
            raise self.fail(f"{key}.interpolated", "expected a list of [parent, object] index "
                            "pairs", inter)
        kw["interpolated"] = inter
        path = s.get("path")
        kw["path"] = None if path is None else self.matrix(f"{key}.path", path, n).tolist()
        alphas = s.get("alphas")
        if alphas is not None:
            if not isinstance(alphas, list):
                raise self.fail(f"{key}.alphas", "expected a list of numbers", alphas)
            alphas = [self.number(f"{key}.alphas[{i}]", a) for i, a in enumerate(alphas)]
        kw["alphas"] = alphas
        return StageRecord(**kw)
