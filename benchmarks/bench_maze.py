"""Nonholonomic car in a maze (paper Sec. V.C, issue 9) over seeds: run by hand.

    python benchmarks/bench_maze.py [--seeds 0-19] [--cells 8] [--cell 0.45] [--walls runs]
        [--methods ccdrake,nointerp,ompl:RRTConnect,ompl:BKPIECE1] [--ompl-time 30]
        [--time-limit 120] [--out benchmarks/results/maze.jsonl] [--set KEY=VALUE ...]

One JSON row per (method, seed): the maze parameters, status, validated success, wall time,
time per phase, SQP iterations, stages, waypoints, min clearance, the kinematics found by the
validator (max slip, max curvature x R), the first violation (kind, step, amount), the host.
Every path, ours and OMPL's, is judged by `ccdrake.validate` (dense, 2 mm, original geometry,
the car swept along each ARC, slip and curvature per step); OMPL's curves are turned into
waypoints whose every step is one arc (`ompl_car.to_waypoints`). A summary table (validated
successes, median and mean time, of all runs and of the successes) is printed at the end.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from ccdrake.cli import parse_overrides  # noqa: E402
from ccdrake.planner import PlanSettings, plan  # noqa: E402
from ccdrake.result import machine_info  # noqa: E402
from ccdrake.scenes import load  # noqa: E402
from ccdrake.validation import validate  # noqa: E402


def parse_seeds(text: str) -> list[int]:
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def _validation_fields(val) -> dict:
    f = val.first_violation
    return {
        "success": bool(val.valid),
        "min_clearance": float(val.min_clearance),
        "max_slip": val.max_slip,
        "max_curvature_ratio": val.max_curvature_ratio,
        "violation": None if f is None else {
            "kind": f.kind, "step": f.waypoint, "amount": f.depth, "bodies": list(f.bodies),
            "path_fraction": f.path_fraction},
    }


def run_ours(scene, settings: PlanSettings) -> dict:
    t = time.perf_counter()
    r = plan(scene, settings)
    total = time.perf_counter() - t
    row = {
        "status": r.status.value, "total": total, "timings": r.timings,
        "iterations": r.iterations, "stages": len(r.stages),
        "waypoints": None if r.path is None else len(r.path), "message": r.message[:300],
        "stage_statuses": _count(s.status for s in r.stages),
        "n_objects": r.n_objects, "n_initial": r.n_initial,
        "leaf_sets": None if not r.sequence else len(r.sequence["leaf_sets"]),
    }
    if r.path is not None:
        row.update(_validation_fields(validate(scene, r.path)))
    else:
        row.update(success=False)
    if row["success"] != r.success:  # pragma: no cover - the planner validates the same way
        row["note"] = "planner and benchmark validation disagree"
    return row


def run_ompl(scene, planner: str, time_limit: float, seed: int) -> dict:
    from ompl_car import plan_ompl

    t = time.perf_counter()
    o = plan_ompl(scene, planner, time_limit, seed=seed)
    row = {"status": o.status, "exact": o.exact, "plan_time": o.plan_time,
           "simplify_time": o.simplify_time, "n_checks": o.n_checks, "ompl_states": o.n_states}
    if o.path is not None:
        tv = time.perf_counter()
        val = validate(scene, o.path)
        row["validation_time"] = time.perf_counter() - tv
        row["waypoints"] = len(o.path)
        row.update(_validation_fields(val))
    else:
        row.update(success=False)
    row["total"] = o.plan_time + o.simplify_time  # OMPL's own time (our validation excluded)
    row["wall"] = time.perf_counter() - t
    return row


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out.get(k) or {}, v) if isinstance(v, dict) else v
    return out


def _count(items) -> dict:
    out: dict = {}
    for k in items:
        out[k] = out.get(k, 0) + 1
    return out


def summarize(rows: list[dict]) -> str:
    lines = ["| method | validated | returned a path | median time (s) | mean time (s) | "
             "median time of successes (s) |", "|---|---|---|---|---|---|"]
    for method in dict.fromkeys(r["method"] for r in rows):
        rs = [r for r in rows if r["method"] == method]
        ok = [r for r in rs if r.get("success")]
        paths = [r for r in rs if r.get("waypoints")]
        tt = [r["total"] for r in rs]
        ts = [r["total"] for r in ok]
        lines.append(
            f"| {method} | {len(ok)}/{len(rs)} | {len(paths)}/{len(rs)} | "
            f"{statistics.median(tt):.2f} | {statistics.mean(tt):.2f} | "
            + (f"{statistics.median(ts):.2f}" if ts else "-") + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0-19")
    ap.add_argument("--cells", type=int, default=8)
    ap.add_argument("--cell", type=float, default=0.45)
    ap.add_argument("--reverse", choices=("true", "false"), default="true")
    ap.add_argument("--walls", choices=("runs", "cells"), default="runs",
                    help="wall boxes: one per straight run, or one per cell side")
    ap.add_argument("--methods", default="ccdrake,nointerp,ompl:RRTConnect,ompl:BKPIECE1")
    ap.add_argument("--ompl-time", type=float, default=30.0)
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--set", action="append", default=[], dest="overrides", metavar="KEY=VALUE",
                    help="planner setting override for our methods (as `ccdrake plan --set`)")
    ap.add_argument("--out", default="benchmarks/results/maze.jsonl")
    args = ap.parse_args(argv)
    seeds = parse_seeds(args.seeds)
    params = {"cells": args.cells, "cell": args.cell, "reverse": args.reverse == "true",
              "walls": args.walls}
    host = machine_info()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = []
    over = parse_overrides(args.overrides)
    with out.open("a") as fh:
        for method in args.methods.split(","):
            for seed in seeds:
                scene = load("maze", seed=seed, **params)
                if over:  # on top of the scene's own planner block (which plan() applies)
                    scene = dataclasses.replace(scene, planner=_merge(scene.planner, over))
                if method in ("ccdrake", "nointerp"):
                    st = PlanSettings(interpolation=method == "ccdrake", time_limit=args.time_limit)
                    row = run_ours(scene, st)
                    row["settings"] = PlanSettings.from_dict(scene.planner, base=st).as_dict()
                elif method.startswith("ompl:"):
                    row = run_ompl(scene, method.split(":", 1)[1], args.ompl_time, seed)
                else:
                    raise SystemExit(f"unknown method {method!r}")
                row.update(method=method, scene="maze", seed=seed, params=params,
                           scene_planner=scene.planner, host=host)
                rows.append(row)
                fh.write(json.dumps(row, default=str) + "\n")
                fh.flush()
                v = row.get("violation") or {}
                print(f"{method:>18} seed {seed:2d}: {str(row['status']):<22} "
                      f"{'VALID  ' if row.get('success') else 'invalid'} {row['total']:7.2f} s"
                      + (f"  ({v.get('kind')} at step {v.get('step')}, {v.get('amount'):.3g})"
                         if v else ""), flush=True)
    print()
    print(summarize(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
