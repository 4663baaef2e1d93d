"""MotionBenchMaker problems (Franka Panda, MoveIt scenes): run by hand.

    python benchmarks/bench_motionbenchmaker.py [--root DIR] [--family box_panda] [--time-limit 20]

Plans every problem with default settings and writes one JSON row per problem (status,
validated success, time, objects kept in V_init) to results/motionbenchmaker.jsonl, then prints
success and median time per family. Success means validated by `ccdrake.validate`.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import statistics
import sys
import time
from pathlib import Path

from ccdrake.planner import PlanSettings, plan
from ccdrake.result import machine_info
from ccdrake.scenes.moveit import load_motionbenchmaker

DEFAULT_ROOT = Path(__file__).resolve().parents[2] / "shared" / "benchmarks" / "motionbenchmaker" / "panda"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=os.environ.get("CCDRAKE_MBM_DIR", str(DEFAULT_ROOT)))
    ap.add_argument("--family", default=None)
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--out", default="benchmarks/results/motionbenchmaker.jsonl")
    args = ap.parse_args(argv)
    problems = load_motionbenchmaker(args.root, family=args.family)
    st = PlanSettings(time_limit=args.time_limit)
    host = machine_info()
    rows = []
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w") as fh:
        for name, scene in problems:
            t = time.perf_counter()
            r = plan(scene, st)
            row = {"name": name, "status": r.status.value, "success": r.success,
                   "time": time.perf_counter() - t, "n_initial": r.n_initial, "n_objects": r.n_objects,
                   "iterations": r.iterations, "host": host}
            rows.append(row)
            fh.write(json.dumps(row) + "\n")
            print(f"{name}: {r.status.value} {row['time']:.2f} s", file=sys.stderr, flush=True)
    print(f"machine: {host['cpu']}, {host['cores']} cores; time limit {args.time_limit} s")
    print("| family | success | median time (s) | statuses |")
    print("|---|---|---|---|")
    fams = collections.defaultdict(list)
    for row in rows:
        fams[row["name"].split("/")[0]].append(row)
    for fam, rs in fams.items():
        ok = sum(r["success"] for r in rs)
        med = statistics.median(r["time"] for r in rs)
        st_count = dict(collections.Counter(r["status"] for r in rs))
        print(f"| {fam} | {ok}/{len(rs)} | {med:.2f} | {st_count} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
