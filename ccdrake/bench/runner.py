"""Run a sweep: one row per (problem, method, repeat), written as JSON lines as it finishes.

``run_bench(suites, methods, out_dir, settings)`` builds the tasks (each carries its scene by
value, `ccdrake.bench.suites`), runs them

- in this process (``jobs=0``, for debugging and tests),
- in local worker processes (``jobs=N``, default the number of cores; a worker that dies is
  replaced and the tasks it held are re-run one at a time, so a crash is pinned on its task), or
- on a Dask distributed cluster (``scheduler="tcp://HOST:PORT"``; workers need ccdrake and the
  bench extra installed, no shared disk),

and appends each row to ``<out>/rows.jsonl`` (flushed per row), so an interrupted sweep loses
nothing finished; ``resume=True`` skips the (problem, method, repeat) keys already there. Each
invocation appends a record to ``<out>/sweeps.json`` (settings, machine, wall time, harness
overhead).

Pose goals: the baselines need a joint goal, so, as in the paper (Sec. V.A, "we used the
feasible final pose obtained by our framework as the goal position for the other methods"),
ccdrake first plans each pose-goal problem once (``<out>/goals.jsonl``, resumable too) and the
other methods get its validated final configuration as their goal; a problem ccdrake does not
solve gives the baselines a ``no_goal`` row.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import json
import logging
import os
import re
import sys
import time
import traceback
import zlib
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ccdrake.bench.methods import MethodResult, family_of, get_method, settings_dict
from ccdrake.bench.suites import Problem, load_suites, unpack_scene
from ccdrake.errors import ProblemError, SettingsError
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)

ROWS = "rows.jsonl"
GOALS = "goals.jsonl"
SWEEPS = "sweeps.json"
#: Lock file of a sweep folder: held (``flock``) by the one ``ccdrake bench`` writing to it.
LOCK = ".bench.lock"
#: Keys every row needs, with their types, for ``--resume`` and the report to use it.
ROW_TYPES = {"problem": str, "method": str, "family": str, "repeat": int, "status": str,
             "success": bool}
#: Row keys that hold timings, host or free text: everything else is equal between two runs of
#: the same sweep (serial, local workers or Dask), see `comparable`.
VOLATILE_KEYS = frozenset({
    "time", "time_first", "timings", "time_task", "time_judge", "time_setup", "validation_time",
    "finished_at", "machine", "message", "worker", "error",
})
OURS = ("ccdrake", "no-interpolation")


@dataclass(frozen=True)
class BenchSettings:
    """Settings of a sweep.

    timeout : each method's time limit per problem, s [10].
    repeats : runs per (problem, method); each gets its own seed [1].
    jobs : local worker processes; None = the number of cores; 0 = run in this process [None].
    scheduler : a Dask scheduler address (``tcp://HOST:PORT``); overrides ``jobs`` [None].
    seed : base seed; a row's seed is derived from it, the problem and the repeat [0].
    method_settings : overrides per method family ({"ompl": {"edge_step": 0.002}, ...}) [{}].
    resume : skip rows already in the output folder [False].
    progress : a progress bar on stderr; None = a bar when stderr is a terminal, else one
        line per finished task with an ETA [None]. False: quiet.
    connect_timeout : how long to try to reach ``scheduler`` before giving up, s [10].
    """

    timeout: float = 10.0
    repeats: int = 1
    jobs: int | None = None
    scheduler: str | None = None
    seed: int = 0
    method_settings: dict = field(default_factory=dict)
    resume: bool = False
    progress: bool | None = None
    connect_timeout: float = 10.0

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        if not (self.timeout > 0):
            raise SettingsError(f"BenchSettings.timeout must be > 0 s; got {self.timeout!r}")
        if int(self.repeats) < 1:
            raise SettingsError(f"BenchSettings.repeats must be >= 1; got {self.repeats!r}")
        if self.jobs is not None and int(self.jobs) < 0:
            raise SettingsError(f"BenchSettings.jobs must be >= 0; got {self.jobs!r}")
        if self.scheduler is not None:
            check_scheduler_address(self.scheduler)
        if not (self.connect_timeout > 0):
            raise SettingsError(f"BenchSettings.connect_timeout must be > 0 s; got "
                                f"{self.connect_timeout!r}")
        bad = sorted(set(self.method_settings) - {"ccdrake", "no-interpolation", "ompl", "kto",
                                                  "chomp"})
        if bad:
            raise SettingsError(f"BenchSettings.method_settings: unknown method families {bad}")

    def n_jobs(self) -> int:
        return (os.cpu_count() or 1) if self.jobs is None else int(self.jobs)


_ADDRESS = re.compile(r"^(?:(tcp|tls|ucx|ws|wss)://)?(\[[0-9a-fA-F:]+\]|[A-Za-z0-9_.-]+)"
                      r":(\d{1,5})$")


def check_scheduler_address(address) -> str:
    """``tcp://HOST:PORT`` (or ``HOST:PORT``, ``tls://...``); SettingsError naming the value."""
    m = _ADDRESS.match(str(address).strip()) if isinstance(address, str) else None
    if m is None or not 0 < int(m.group(3)) < 65536:
        raise SettingsError(f"--scheduler {address!r}: expected a Dask scheduler address like "
                            "tcp://HOST:8786")
    return address.strip()


def row_seed(base: int, problem: str, repeat: int) -> int:
    """A positive 31-bit seed from the base seed, the problem id and the repeat number."""
    return (zlib.crc32(f"{base}|{problem}|{repeat}".encode()) & 0x7FFFFFFF) or 1


def row_key(row: dict) -> tuple[str, str, int]:
    return (row["problem"], row["method"], int(row["repeat"]))


def comparable(row: dict) -> dict:
    """A row without its timings, host and free text (see `VOLATILE_KEYS`)."""
    return {k: v for k, v in row.items() if k not in VOLATILE_KEYS}


# ---------------------------------------------------------------------------- one task
def run_task(task: dict) -> dict:
    """Plan one (problem, method, repeat) and judge it; never raises (errors become rows).

    Runs on a worker: the scene comes by value in ``task["scene"]``.
    """
    from ccdrake import __version__
    from ccdrake.bench.judge import judge
    from ccdrake.result import machine_info

    t0 = time.perf_counter()
    row = {k: task[k] for k in ("problem", "family", "suite", "scene_seed", "method", "repeat",
                                "seed", "timeout")}
    row["goal_source"] = task.get("goal_source", "scene")
    err = None
    res = None
    scene = None
    try:
        if task.get("no_goal"):
            res = MethodResult("no_goal", message=task["no_goal"])
        else:
            scene = unpack_scene(task["scene"], source=task["problem"])
            method = get_method(task["method"], task.get("overrides"))
            row["settings"] = settings_dict(method.settings)
            t1 = time.perf_counter()
            row["time_setup"] = t1 - t0
            res = method.solve(scene, float(task["timeout"]), int(task["seed"]))
    except Exception as exc:  # a method bug must not end the sweep: record it on its row
        err = traceback.format_exc(limit=8)
        res = MethodResult("error", message=f"{type(exc).__name__}: {exc}"[:300])
        log.warning("task %s / %s failed: %s", task["problem"], task["method"], exc)
    t2 = time.perf_counter()
    try:
        j = (judge(scene, res, time_limit=float(task["timeout"])) if scene is not None
             else judge_nothing())
    except Exception as exc:
        err = (err or "") + traceback.format_exc(limit=8)
        j = judge_nothing()
        j["violation"] = f"judge failed: {type(exc).__name__}: {exc}"[:300]
    t3 = time.perf_counter()
    row.update({
        "status": res.status, "claimed": res.claimed, "success": j.pop("success"),
        "time": _num(res.time), "time_first": _num(res.time_first),
        "timings": {k: _num(v) for k, v in res.timings.items()}, "info": _plain(res.info),
        "message": res.message,
    })
    row.update(_plain(j))
    row.setdefault("settings", {})
    row.update({"time_judge": t3 - t2, "time_task": time.perf_counter() - t0,
                "error": err, "machine": machine_info(), "worker": os.getpid(),
                "version": __version__,
                "finished_at": datetime.datetime.now(datetime.UTC).isoformat(
                    timespec="seconds")})
    return row


def judge_nothing() -> dict:
    from ccdrake.bench.judge import judge

    return judge(None, MethodResult("none"))


def _num(v):
    if v is None:
        return None
    v = float(v)
    return v if v == v and abs(v) != float("inf") else None


def _plain(x):
    import numpy as np

    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, (np.floating, float)):
        return _num(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


# ---------------------------------------------------------------------------- executors
def _execute(fn: Callable[[dict], dict], tasks: list[dict], settings: BenchSettings,
             stats: dict) -> Iterator[tuple[dict, dict]]:
    """Yield (task, fn(task)) as they finish, with the executor the settings choose."""
    if not tasks:
        return
    if settings.scheduler:
        yield from _execute_dask(fn, tasks, settings.scheduler, stats, settings.connect_timeout)
    elif settings.n_jobs() == 0:
        stats["workers"] = 0
        for t in tasks:
            yield t, fn(t)
    else:
        yield from _execute_pool(fn, tasks, settings.n_jobs(), stats)


def _spawn_pool(n: int):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    # spawn: a fresh interpreter per worker (forking a process that holds pydrake, OMPL and
    # their threads is not safe).
    return ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"))


def _execute_pool(fn, tasks, n, stats) -> Iterator[tuple[dict, dict]]:
    from concurrent.futures import FIRST_COMPLETED, wait
    from concurrent.futures.process import BrokenProcessPool

    stats["workers"] = n
    t = time.perf_counter()
    pool = _spawn_pool(n)
    stats["startup"] = stats.get("startup", 0.0) + time.perf_counter() - t
    pending = list(tasks)
    retry: list[dict] = []
    futures: dict = {}
    try:
        while pending or futures:
            while pending and len(futures) < 2 * n:  # a short queue: a broken pool loses little
                task = pending.pop(0)
                futures[pool.submit(fn, task)] = task
            done, _ = wait(list(futures), return_when=FIRST_COMPLETED)
            broken = False
            for f in done:
                task = futures.pop(f)
                try:
                    yield task, f.result()
                except BrokenProcessPool:
                    broken = True
                    retry.append(task)
            if broken:
                retry += list(futures.values())
                futures.clear()
                pool.shutdown(wait=False, cancel_futures=True)
                log.warning("a worker process died; re-running %d task(s) one at a time",
                            len(retry))
                for task in retry:  # alone in a fresh worker: a second death is this task's
                    single = _spawn_pool(1)
                    try:
                        yield task, single.submit(fn, task).result()
                    except BrokenProcessPool:
                        yield task, crash_row(task, "the worker process died (crash)")
                    finally:
                        single.shutdown(wait=False, cancel_futures=True)
                retry = []
                pool = _spawn_pool(n)
    finally:
        pool.shutdown(wait=False, cancel_futures=True)


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())[:200]


def _execute_dask(fn, tasks, address, stats, timeout: float = 10.0
                  ) -> Iterator[tuple[dict, dict]]:
    try:
        from distributed import Client, as_completed
    except ImportError as exc:  # pragma: no cover - the bench extra brings it
        raise SettingsError(
            "--scheduler needs dask.distributed: pip install -e '.[bench]'"
        ) from exc
    t = time.perf_counter()
    try:
        client = Client(address, timeout=f"{timeout:g}s")
    except (OSError, TimeoutError) as exc:
        raise ProblemError(f"--scheduler {address}: cannot reach the Dask scheduler within "
                           f"{timeout:g} s ({type(exc).__name__}: {_one_line(exc)}); is "
                           "`dask scheduler` running there?") from None
    except ValueError as exc:
        raise SettingsError(f"--scheduler {address!r}: {_one_line(exc)}") from None
    stats["startup"] = stats.get("startup", 0.0) + time.perf_counter() - t
    stats["workers"] = len(client.scheduler_info().get("workers", {}))
    try:
        futures = {}
        for task in tasks:
            key = f"ccdrake-bench-{task['problem']}-{task['method']}-{task['repeat']}-{os.getpid()}"
            futures[client.submit(fn, task, key=key.replace("/", "_"), pure=False)] = task
        for fut in as_completed(list(futures)):
            task = futures[fut]
            try:
                yield task, fut.result()
            except Exception as exc:  # KilledWorker and the like
                yield task, crash_row(task, f"dask: {type(exc).__name__}: {exc}")
    finally:
        client.close()


def crash_row(task: dict, why: str) -> dict:
    """The row of a task whose worker died."""
    row = run_task({**{k: task[k] for k in ("problem", "family", "suite", "scene_seed", "method",
                                             "repeat", "seed", "timeout")}, "no_goal": why})
    row["status"] = "crash"
    row["message"] = why
    return row


# ---------------------------------------------------------------------------- the sweep
def row_problem(row, types: dict | None = ROW_TYPES) -> str | None:
    """Why ``row`` is not a row of a sweep (not a mapping, a key missing or of the wrong type,
    e.g. ``"repeat": "zero"``), or None when it is one."""
    if not isinstance(row, dict):
        return f"expected a JSON object, got {type(row).__name__}"
    for k, t in (types or {}).items():
        v = row.get(k)
        if v is None:
            return f"key {k!r} missing"
        if not isinstance(v, t) or (t is int and isinstance(v, bool)):
            return f"key {k!r}: expected {t.__name__}, got {v!r}"[:200]
    return None


def read_rows(path: Path, types: dict | None = ROW_TYPES) -> list[dict]:
    """Rows of a JSONL file. A line that is not a row (a truncated last line after an
    interrupted write, binary bytes, a foreign JSON value, a row without the keys of
    `ROW_TYPES`) is skipped with a warning naming ``file:line``. ``types=None`` keeps any
    JSON object (for files of other records)."""
    rows = []
    path = Path(path)
    if not path.is_file():
        return rows
    try:
        fh = path.open("rb")
    except OSError as exc:
        raise ProblemError(f"{path}: cannot read the file ({exc.strerror})") from exc
    with fh:
        for i, raw in enumerate(fh):
            try:
                line = raw.decode("utf-8").strip()
            except UnicodeDecodeError:
                log.warning("%s:%d: row skipped: not UTF-8 text (a binary file?)", path, i + 1)
                continue
            if not line:
                continue
            try:
                row = json.loads(line)
            except (json.JSONDecodeError, RecursionError, ValueError):
                log.warning("%s:%d: unreadable row skipped (interrupted write?)", path, i + 1)
                continue
            why = row_problem(row, types) if types else (
                None if isinstance(row, dict) else "expected a JSON object")
            if why:
                log.warning("%s:%d: row skipped: %s", path, i + 1, why)
                continue
            rows.append(row)
    return rows


def check_out_dir(out: Path) -> Path:
    """``--out`` must be a folder that can be written (created if missing): one line naming
    the folder and the reason (a file in the way, a file above it, permission, read-only)."""
    from ccdrake.io import check_writable

    out = Path(out).expanduser()
    if out.exists() and not out.is_dir():
        raise ProblemError(f"--out {out}: is a file, not a folder; choose a folder for the sweep")
    try:
        check_writable(out / ROWS, what="sweep rows file (--out)")
    except ProblemError as exc:
        raise ProblemError(f"--out {out}: {exc}") from exc
    return out


@contextlib.contextmanager
def sweep_lock(out: Path) -> Iterator[None]:
    """Hold ``<out>/.bench.lock`` (an exclusive, non-blocking ``flock``, with this process's
    pid written in it) for a whole sweep, so that two ``ccdrake bench`` runs cannot both write
    one folder's rows. The kernel releases a lock whose process died, so a stale lock file is
    taken over. Where ``flock`` is unavailable the pid in the file decides: a live pid refuses."""
    import socket

    path = Path(out) / LOCK
    try:
        fh = open(path, "a+")  # noqa: SIM115 - held for the whole sweep
    except OSError as exc:
        raise ProblemError(f"--out {out}: cannot create the lock file {path} ({exc.strerror})"
                           ) from exc
    try:
        fh.seek(0)
        owner = fh.read().strip()
        try:
            import fcntl

            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except (BlockingIOError, PermissionError):
            raise ProblemError(
                f"--out {out}: another `ccdrake bench` ({owner or 'pid unknown'}) is writing "
                f"to this folder; wait for it to finish or choose another --out") from None
        except (ImportError, OSError):  # no flock here: trust the pid when it is alive
            pid = _lock_pid(owner)
            if pid is not None and pid != os.getpid() and _pid_alive(pid):
                raise ProblemError(f"--out {out}: another `ccdrake bench` ({owner}) is writing "
                                   "to this folder; wait for it or choose another --out") from None
        if owner:
            log.info("%s: taking over a stale lock (%s)", path, owner)
        fh.seek(0)
        fh.truncate()
        fh.write(f"pid {os.getpid()} on {socket.gethostname()}\n")
        fh.flush()
        yield
    finally:
        with contextlib.suppress(OSError, ValueError):
            fh.seek(0)
            fh.truncate()
        fh.close()  # closing releases the flock


def _lock_pid(owner: str) -> int | None:
    parts = owner.split()
    return int(parts[1]) if len(parts) >= 2 and parts[0] == "pid" and parts[1].isdigit() else None


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True
    return True


class _Writer:
    def __init__(self, path: Path) -> None:
        self.path = path
        if path.is_file() and path.stat().st_size:
            with path.open("rb") as fh:
                fh.seek(-1, os.SEEK_END)
                needs_newline = fh.read(1) != b"\n"
        else:
            needs_newline = False
        self.fh = path.open("a")
        if needs_newline:
            self.fh.write("\n")

    def write(self, row: dict) -> None:
        self.fh.write(json.dumps(_plain(row), allow_nan=False, default=str) + "\n")
        self.fh.flush()

    def close(self) -> None:
        self.fh.close()


def make_tasks(problems: list[Problem], methods: list[str], settings: BenchSettings) -> list[dict]:
    """One task per (problem, method, repeat), problems outermost."""
    tasks = []
    for p in problems:
        for r in range(int(settings.repeats)):
            for m in methods:
                tasks.append({
                    "problem": p.id, "family": p.family, "suite": p.suite, "scene_seed": p.seed,
                    "method": m, "overrides": dict(settings.method_settings.get(family_of(m), {})),
                    "repeat": r, "seed": row_seed(settings.seed, p.id, r),
                    "timeout": float(settings.timeout), "scene": p.scene,
                })
    return tasks


def _has_pose_goal(packed: dict) -> bool:
    return isinstance(packed["scene"].get("goal"), dict)


class _Progress:
    """Progress of a sweep on stderr: a tqdm bar on a terminal, else (a log file, a pipe, CI)
    one line per finished task with the elapsed time and an ETA from the mean task time."""

    def __init__(self, total: int, desc: str, bar: bool) -> None:
        self.total, self.desc, self.done = total, desc, 0
        self.t0 = time.perf_counter()
        self.bar = None
        if bar:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=total, desc=desc, unit="run", file=sys.stderr,
                                dynamic_ncols=True)
            except ImportError:  # pragma: no cover - the bench extra brings it
                self.bar = None
        if self.bar is None and total:
            print(f"{desc}: {total} task(s) to run", file=sys.stderr, flush=True)

    def update(self, row: dict) -> None:
        self.done += 1
        what = "ok" if row.get("success") else row.get("status")
        t = row.get("time")
        label = f"{row.get('method')} {row.get('problem')}: {what}" + (
            f" ({t:.1f} s)" if isinstance(t, (int, float)) else "")
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_postfix_str(label)
            return
        elapsed = time.perf_counter() - self.t0
        eta = elapsed / self.done * (self.total - self.done)
        print(f"[{self.desc} {self.done}/{self.total}] {label}; elapsed {_clock(elapsed)}, "
              f"ETA {_clock(eta)}", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


def _progress(total: int, enabled: bool | None, desc: str) -> _Progress | None:
    """None when ``enabled`` is False; a bar when it is True or stderr is a terminal; else
    lines."""
    if enabled is False:
        return None
    return _Progress(total, desc, bar=bool(enabled) or sys.stderr.isatty())


def run_bench(suites: Iterable[str] | list[Problem], methods: list[str], out_dir,
              settings: BenchSettings | None = None,
              on_row: Callable[[dict], None] | None = None) -> list[dict]:
    """Run the sweep (see the module doc); returns every row in ``out_dir`` afterwards."""
    from ccdrake.bench.methods import parse_methods

    settings = settings or BenchSettings()
    methods = parse_methods(",".join(methods))
    for fam, ov in settings.method_settings.items():  # bad overrides fail now, not per task
        for m in methods:
            if family_of(m) == fam:
                get_method(m, ov)
    out = check_out_dir(Path(out_dir))
    with sweep_lock(out):
        return _run_locked(suites, methods, out, settings, on_row)


def _run_locked(suites, methods, out: Path, settings: BenchSettings, on_row) -> list[dict]:
    from ccdrake.result import machine_info

    rows_path = out / ROWS
    existing = read_rows(rows_path)
    if existing and not settings.resume:
        raise ProblemError(
            f"{rows_path} already has {len(existing)} row(s): pass --resume to continue that "
            f"sweep, or choose another --out"
        )
    t_start = time.perf_counter()
    started_at = datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds")
    suites = list(suites)
    problems = suites if suites and isinstance(suites[0], Problem) else load_suites(suites)
    t_loaded = time.perf_counter()
    tasks = make_tasks(problems, methods, settings)
    done = {row_key(r) for r in existing}
    tasks = [t for t in tasks if (t["problem"], t["method"], t["repeat"]) not in done]
    stats: dict = {"startup": 0.0}
    tasks = _resolve_pose_goals(tasks, out, settings, stats)
    writer = _Writer(rows_path)
    bar = _progress(len(tasks), settings.progress, "bench")
    new_rows = []
    t_run = time.perf_counter()
    try:
        for _task, row in _execute(run_task, tasks, settings, stats):
            writer.write(row)
            new_rows.append(row)
            if bar is not None:
                bar.update(row)
            if on_row is not None:
                on_row(row)
    finally:
        writer.close()
        if bar is not None:
            bar.close()
        wall = time.perf_counter() - t_run
        _record_sweep(out, {
            "started_at": started_at,
            "suites": [s.suite if isinstance(s, Problem) else s for s in suites][:50],
            "methods": methods, "settings": _plain(dataclasses.asdict(settings)),
            "machine": machine_info(), "tasks": len(tasks), "rows_written": len(new_rows),
            "load_time": t_loaded - t_start, "wall": wall,
            "overhead": overhead(new_rows, wall, stats),
        })
    return read_rows(rows_path)


def overhead(rows: list[dict], wall: float, stats: dict) -> dict:
    """Harness time beyond the planners' own, for one sweep.

    ``method`` sums the methods' own solve times; ``judge`` the validation of their paths;
    ``task_other`` the rest inside the tasks (scene unpacking, method set-up, row building);
    ``dispatch`` the remainder of ``wall x workers`` (executor start, queueing, idle workers at
    the end). ``fraction`` = 1 - method / (wall x workers); ``fraction_without_judge`` leaves
    the judge's validation out of the overhead.
    """
    workers = max(1, int(stats.get("workers") or 1))
    method = sum(r.get("time") or 0.0 for r in rows)
    judge_t = sum(r.get("time_judge") or 0.0 for r in rows)
    task = sum(r.get("time_task") or 0.0 for r in rows)
    capacity = wall * workers
    out = {"workers": workers, "wall": wall, "method": method, "judge": judge_t,
           "task_other": max(0.0, task - method - judge_t),
           "dispatch": max(0.0, capacity - task), "startup": stats.get("startup", 0.0)}
    if capacity > 0 and rows:
        out["fraction"] = max(0.0, 1.0 - method / capacity)
        out["fraction_without_judge"] = max(0.0, 1.0 - (method + judge_t) / capacity)
    return out


def _record_sweep(out: Path, record: dict) -> None:
    path = out / SWEEPS
    try:
        hist = json.loads(path.read_text()) if path.is_file() else []
    except (OSError, json.JSONDecodeError):
        hist = []
    hist.append(record)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(hist, indent=1))
    tmp.replace(path)


def _resolve_pose_goals(tasks: list[dict], out: Path, settings: BenchSettings,
                        stats: dict) -> list[dict]:
    """Give baseline tasks of pose-goal problems ccdrake's final configuration as a goal."""
    need = {}
    for t in tasks:
        if family_of(t["method"]) not in OURS and _has_pose_goal(t["scene"]):
            need.setdefault(t["problem"], t)
    if not need:
        return tasks
    goals_path = out / GOALS
    known = {g["problem"]: g for g in read_rows(goals_path, {"problem": str, "status": str})}
    todo = []
    for pid, t in need.items():
        if pid not in known:
            todo.append({**t, "method": "ccdrake", "repeat": 0,
                         "overrides": dict(settings.method_settings.get("ccdrake", {})),
                         })
    if todo:
        writer = _Writer(goals_path)
        bar = _progress(len(todo), settings.progress, "goals (ccdrake)")
        try:
            for _t, g in _execute(_goal_task, todo, settings, stats):
                writer.write(g)
                known[g["problem"]] = g
                if bar is not None:
                    bar.update({"method": "ccdrake", **g})
        finally:
            writer.close()
            if bar is not None:
                bar.close()
    outl = []
    for t in tasks:
        if t["problem"] in need and family_of(t["method"]) not in OURS:
            g = known.get(t["problem"])
            if g is None or g.get("goal") is None:
                t = {**t, "no_goal": "ccdrake found no validated final configuration to use as "
                                     "this pose-goal problem's joint goal"}
            else:
                packed = dict(t["scene"])
                packed["scene"] = {**packed["scene"], "goal": list(g["goal"])}
                t = {**t, "scene": packed, "goal_source": "ccdrake"}
        outl.append(t)
    return outl


def _goal_task(task: dict) -> dict:
    scene = unpack_scene(task["scene"], source=task["problem"])
    method = get_method("ccdrake", task.get("overrides"))
    res = method.solve(scene, float(task["timeout"]), int(task["seed"]))
    from ccdrake.bench.judge import judge

    j = judge(scene, res)
    goal = [float(v) for v in res.path[-1]] if (j["success"] and res.path is not None) else None
    return {"problem": task["problem"], "goal": goal, "status": res.status,
            "success": j["success"], "time": _num(res.time)}
