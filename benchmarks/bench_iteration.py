"""Collision work per SQP iteration (issue 16, "a compiled iteration"): run by hand.

    python benchmarks/bench_iteration.py [--problems box_panda/0001,teh3] [--mbm-all]
        [--baseline REV] [--queries N] [--reps 3]

For each problem the planner runs with default settings while every `CollisionModel.query`
it makes is recorded (configurations and arguments). The recorded queries are then replayed,
in order and interleaved, on a fresh model of this tree and on one of the baseline revision
(its ccdrake/collision.py loaded from git, against this tree's geometry kernels), so both
timings come from one run on the same machine state. Printed per problem: the median time
per query of each, their ratio, the straight-line query (the first with T > 1) of each, and
the largest difference between the two of the binding row (value, gradient) of each
constrained pair, and how many pairs only one of them constrains.

``--mbm-all`` adds every MotionBenchMaker problem of ../shared (their straight-line queries:
the first ``--queries`` queries of each plan only, the plan is cut there). Problem names:
``<family>_panda/<NNNN>``, ``teh<seed>`` (tool-extraction-hard) or ``te<seed>``
(tool-extraction); ``teh0-29`` expands to a range.

``--outcomes`` instead plans every problem twice, with this tree's collision model and with the
baseline's (swapped in for `ccdrake.planner.CollisionModel`), and prints status, validated
success and SQP iterations of both, and the problems whose success flips.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ccdrake import collision as C
from ccdrake.planner import PlanSettings, plan
from ccdrake.result import machine_info
from ccdrake.scenes.moveit import load_motionbenchmaker
from ccdrake.scenes.registry import generate

ROOT = Path(__file__).resolve().parents[1]
MBM = ROOT.parents[0] / "shared" / "benchmarks" / "motionbenchmaker" / "panda"
DEFAULT = "box_panda/0001,bookshelf_thin_panda/0007,table_under_pick_panda/0001,teh3"


class _Enough(Exception):
    pass


def expand(names: str) -> list[str]:
    """``teh0-3,box_panda/0001`` -> teh0, teh1, teh2, teh3, box_panda/0001."""
    out = []
    for n in filter(None, names.split(",")):
        head = n.rstrip("0123456789-")
        tail = n[len(head):]
        if "-" in tail and head in ("teh", "te"):
            a, b = tail.split("-")
            out += [f"{head}{i}" for i in range(int(a), int(b) + 1)]
        else:
            out.append(n)
    return out


def load_scene(name: str):
    if name.startswith("teh"):
        return generate("tool-extraction-hard", seed=int(name[3:]))
    if name.startswith("te"):
        return generate("tool-extraction", seed=int(name[2:]))
    fam = name.split("/")[0]
    return dict(load_motionbenchmaker(str(MBM), family=fam))[name]


def record(scene, max_queries: int | None = None):
    """(model, [(Q, d_hat, kwargs)]) of the queries of one plan (the main model's only),
    the plan cut after ``max_queries`` queries with T > 1 when given."""
    calls = []
    orig = C.CollisionModel.query

    def rec(self, Q, d_hat, **kw):
        calls.append((self, np.array(Q, dtype=float, copy=True), d_hat, dict(kw)))
        out = orig(self, Q, d_hat, **kw)
        if max_queries is not None and sum(np.atleast_2d(c[1]).shape[0] > 1 for c in calls) >= max_queries:
            raise _Enough
        return out

    C.CollisionModel.query = rec
    try:
        result = plan(scene, PlanSettings(time_limit=60))
    except _Enough:
        result = None
    finally:
        C.CollisionModel.query = orig
    if not calls:  # the plan stopped before any query (an invalid start or goal)
        return None, [], result
    model = max({id(c[0]): c[0] for c in calls}.values(), key=lambda m: sum(c[0] is m for c in calls))
    return model, [(Q, d, kw) for m, Q, d, kw in calls if m is model], result


def load_baseline(rev: str):
    """ccdrake/collision.py of git revision ``rev`` as a module (this tree's other modules)."""
    src = subprocess.run(["git", "-C", str(ROOT), "show", f"{rev}:ccdrake/collision.py"],
                         check=True, capture_output=True, text=True).stdout
    path = Path(tempfile.mkdtemp()) / "collision_baseline.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location("ccdrake._collision_baseline", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


def _binding(c) -> dict:
    """Per constrained pair (kind, waypoint, waypoint_b, piece, other): its binding row (the
    smallest value), as (value, gradient wrt both waypoints)."""
    out = {}
    order = np.argsort(c.value, kind="stable")
    for i in order[::-1]:
        key = (int(c.kind[i]), int(c.waypoint[i]), int(c.waypoint_b[i]), int(c.piece[i]), int(c.other[i]))
        out[key] = (c.value[i], np.concatenate([c.grad[i], c.grad_b[i]]))
    return out


def _diff(a, b) -> tuple[float, float, int]:
    """(largest value difference, largest gradient difference) of the binding rows of the
    pairs both row sets constrain, and how many pairs only one of them has."""
    ka, kb = _binding(a), _binding(b)
    common = ka.keys() & kb.keys()
    dv = max((abs(ka[k][0] - kb[k][0]) for k in common), default=0.0)
    dg = max((np.abs(ka[k][1] - kb[k][1]).max() for k in common), default=0.0)
    return float(dv), float(dg), len(ka.keys() ^ kb.keys())


def replay(model, calls, base_mod, reps: int):
    """Per query: (baseline s, ours s, row difference, T, baseline wall s, ours wall s); times
    are process (CPU) times, which other jobs on a shared machine disturb less than wall time."""
    robot, objects, st = model.robot, model.objects, model.settings
    ours = C.CollisionModel(robot, objects, st)
    base = base_mod.CollisionModel(robot, objects, st)
    out = []
    for Q, d, kw in calls:
        tb, to, wb, wo = [], [], [], []
        for r in range(reps):  # the Frank-Wolfe warm starts see the same sequence in both
            t, w = time.process_time(), time.perf_counter()
            cb = base.query(Q, d, **kw)
            tb.append(time.process_time() - t)
            wb.append(time.perf_counter() - w)
            t, w = time.process_time(), time.perf_counter()
            co = ours.query(Q, d, **kw)
            to.append(time.process_time() - t)
            wo.append(time.perf_counter() - w)
        out.append((min(tb), min(to), _diff(cb, co), Q.shape[0], min(wb), min(wo)))
    return out, ours.n_fallback


def outcomes(names, base_mod, time_limit: float) -> None:
    """Plan each problem with this tree's collision model and the baseline's."""
    import ccdrake.planner as planner_module

    ours_cls = planner_module.CollisionModel
    print("| problem | ours: status, iterations | baseline: status, iterations |")
    print("|---|---|---|")
    tally = {"ours": [0, 0], "baseline": [0, 0]}
    flips = []
    try:
        for name in names:
            scene = load_scene(name)
            res = {}
            for label, cls in (("ours", ours_cls), ("baseline", base_mod.CollisionModel)):
                planner_module.CollisionModel = cls
                r = plan(scene, PlanSettings(time_limit=time_limit))
                res[label] = r
                tally[label][0] += bool(r.success)
                tally[label][1] += int(r.iterations)
            if res["ours"].success != res["baseline"].success:
                flips.append(f"{name} ({'now solved' if res['ours'].success else 'now FAILS'})")
            print(f"| {name} | {res['ours'].status.value} {'(valid)' if res['ours'].success else ''}, "
                  f"{res['ours'].iterations} | {res['baseline'].status.value} "
                  f"{'(valid)' if res['baseline'].success else ''}, {res['baseline'].iterations} |",
                  flush=True)
    finally:
        planner_module.CollisionModel = ours_cls
    print(f"solved: ours {tally['ours'][0]}/{len(names)}, baseline {tally['baseline'][0]}/{len(names)}; "
          f"SQP iterations in all: ours {tally['ours'][1]}, baseline {tally['baseline'][1]}; "
          f"flips: {', '.join(flips) or 'none'}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", default=DEFAULT)
    ap.add_argument("--mbm-all", action="store_true")
    ap.add_argument("--baseline", default="2d6a623")
    ap.add_argument("--queries", type=int, default=3, help="queries per plan with --mbm-all")
    ap.add_argument("--reps", type=int, default=3, help="runs of each query (the fastest counts)")
    ap.add_argument("--outcomes", action="store_true", help="compare plans, not queries")
    ap.add_argument("--time-limit", type=float, default=120.0, help="per plan with --outcomes, s")
    args = ap.parse_args(argv)
    base_mod = load_baseline(args.baseline)
    if args.outcomes:
        outcomes(expand(args.problems), base_mod, args.time_limit)
        return 0
    names = [(n, None) for n in expand(args.problems)]
    if args.mbm_all:
        names += [(n, args.queries) for n, _ in load_motionbenchmaker(str(MBM))]
    host = machine_info()
    print(f"machine: {host['cpu']}, {host['cores']} cores; baseline {args.baseline}; "
          f"fastest of {args.reps} per query; CPU (process) time, wall-time ratio in brackets")
    print("| problem | queries | baseline median (ms) | ours median (ms) | ratio (wall) | straight line: "
          "baseline / ours (ms) | max value / gradient diff | pairs in one only |")
    print("|---|---|---|---|---|---|---|---|")
    all_b, all_o, sl_b, sl_o = [], [], [], []
    n_fallback = 0
    for name, limit in names:
        model, calls, result = record(load_scene(name), limit)
        if model is None:
            print(f"| {name} | 0 | - | - | - | - | - | - |  ({result.status.value}: no query)")
            continue
        rows, fallback = replay(model, calls, base_mod, args.reps)
        n_fallback += fallback
        big = [r for r in rows if r[3] > 1]
        if not big:
            continue
        mb = statistics.median(r[0] for r in big)
        mo = statistics.median(r[1] for r in big)
        wr = statistics.median(r[4] for r in big) / statistics.median(r[5] for r in big)
        all_b += [r[0] for r in big]
        all_o += [r[1] for r in big]
        sl_b.append(big[0][0])
        sl_o.append(big[0][1])
        dv = max(r[2][0] for r in rows)
        dg = max(r[2][1] for r in rows)
        only = sum(r[2][2] for r in rows)
        print(f"| {name} | {len(big)} | {mb * 1e3:.1f} | {mo * 1e3:.1f} | {mb / mo:.1f} ({wr:.1f}) | "
              f"{big[0][0] * 1e3:.1f} / {big[0][1] * 1e3:.1f} | {dv:.1e} / {dg:.1e} | {only} |",
              flush=True)
    if all_b:
        print(f"problems: {len(sl_b)}; queries: {len(all_b)}; ours over 5 ms: "
              f"{sum(o > 5e-3 for o in all_o)}; straight lines over 5 ms: {sum(o > 5e-3 for o in sl_o)}")
        print(f"all queries: baseline median {statistics.median(all_b) * 1e3:.1f} ms, ours "
              f"{statistics.median(all_o) * 1e3:.1f} ms; straight lines: baseline median "
              f"{statistics.median(sl_b) * 1e3:.1f} ms, ours {statistics.median(sl_o) * 1e3:.1f} ms, "
              f"max {max(sl_o) * 1e3:.1f} ms; overlapping pairs EPA left to SAT: {n_fallback}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
