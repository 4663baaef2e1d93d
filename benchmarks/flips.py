"""Before / after on the same problems, in one run: which problems flip, and what changed.

    python benchmarks/flips.py --before /path/to/old/checkout --after . \
        --problems tool-extraction:0-29,tool-extraction-hard:0-29,mbm:all [--timeout 60] \
        [--set KEY=VALUE ...] [--out rows.jsonl]

Each tree gets one worker process (``PYTHONPATH=<tree>``, so the old checkout's ``ccdrake``
is imported there), warmed up by one untimed plan; problems are planned alternately in the two
workers, one at a time, so both see the same machine load. For each problem the row has, per
tree: status, validated success, SQP iterations, stage statuses and iterations, wall time and a
digest of the returned path. The summary lists every problem whose success flips (either way),
how many paths are bit-identical, and the median after/before time ratio.

Problem names: ``GENERATOR:SEEDS`` (``tool-extraction:0-29``, ``dish-rack:0+5``), ``mbm:all``
or ``mbm:FAMILY/NNNN`` for ../shared/benchmarks/motionbenchmaker/panda (``--mbm`` moves it), a
MoveIt pair ``moveit:SCENE.yaml:REQUEST.yaml``, or a scene file / shipped example name.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

WORKER = r'''
import hashlib, json, sys, time
import numpy as np
import ccdrake
from ccdrake.scenes import load, load_motionbenchmaker, from_moveit
settings = json.loads(sys.argv[1]); mbm_root = sys.argv[2]
mbm = None
def scene_of(p):
    global mbm
    if p.startswith("mbm:"):
        if mbm is None:
            mbm = dict(load_motionbenchmaker(mbm_root))
        return mbm[p[4:]]
    if p.startswith("moveit:"):
        _, s, r = p.split(":", 2)
        return from_moveit(s, r)
    if ":" in p and not p.endswith((".yaml", ".yml")):
        name, seed = p.rsplit(":", 1)
        return load(name, seed=int(seed))
    return load(p)
ccdrake.plan(load("tool-extraction", seed=0), settings)  # warm-up: numba, Drake
print("ready", flush=True)
for line in sys.stdin:
    p = line.strip()
    try:
        scene = scene_of(p)
        t = time.perf_counter()
        r = ccdrake.plan(scene, settings)
        dt = time.perf_counter() - t
        path = np.zeros(0) if r.path is None else np.asarray(r.path, dtype=float)
        row = {"problem": p, "status": r.status.value, "success": bool(r.success),
               "iterations": int(r.iterations or 0), "time": dt,
               "stages": [s.status for s in r.stages], "stage_it": [s.iterations for s in r.stages],
               "digest": hashlib.sha1(path.tobytes()).hexdigest()[:12],
               "n_initial": r.n_initial, "n_objects": r.n_objects, "message": r.message[:300]}
    except Exception as exc:  # a crash is a result too
        row = {"problem": p, "status": "error", "success": False, "iterations": 0, "time": 0.0,
               "stages": [], "stage_it": [], "digest": "", "message": repr(exc)[:300]}
    print(json.dumps(row), flush=True)
'''


def expand(spec: str, mbm_root: str) -> list[str]:
    out = []
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        if part == "mbm:all":
            root = Path(mbm_root)
            for fam in sorted(p for p in root.iterdir() if p.is_dir()):
                for req in sorted(fam.glob("request*.yaml")):
                    out.append(f"mbm:{fam.name}/{req.stem.removeprefix('request')}")
            continue
        name, _, seeds = part.rpartition(":")
        if name and not name.startswith(("mbm", "moveit")) and seeds[:1].isdigit():
            for s in seeds.split("+"):
                a, _, b = s.partition("-")
                out += [f"{name}:{i}" for i in range(int(a), int(b or a) + 1)]
        else:
            out.append(part)
    return out


def start(tree: str, settings: dict, mbm_root: str) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(Path(tree).resolve()))
    proc = subprocess.Popen([sys.executable, "-c", WORKER, json.dumps(settings), mbm_root],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env,
                            cwd=str(Path(tree).resolve()), stderr=subprocess.DEVNULL)
    assert proc.stdout.readline().strip() == "ready", f"worker for {tree} did not start"
    return proc


def ask(proc: subprocess.Popen, problem: str) -> dict:
    proc.stdin.write(problem + "\n")
    proc.stdin.flush()
    return json.loads(proc.stdout.readline())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", default=".")
    ap.add_argument("--problems", required=True)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--set", action="append", default=[], help="planner setting KEY=VALUE (JSON value)")
    ap.add_argument("--mbm", default=str(Path(__file__).resolve().parents[2] / "shared" /
                                         "benchmarks" / "motionbenchmaker" / "panda"))
    ap.add_argument("--out", default=None)
    a = ap.parse_args(argv)
    settings = {"time_limit": a.timeout}
    for kv in a.set:
        k, _, v = kv.partition("=")
        settings[k] = json.loads(v)
    problems = expand(a.problems, a.mbm)
    workers = {"before": start(a.before, settings, a.mbm), "after": start(a.after, settings, a.mbm)}
    out = open(a.out, "a") if a.out else None
    rows = []
    for i, p in enumerate(problems):
        order = ("before", "after") if i % 2 == 0 else ("after", "before")
        row = {"problem": p}
        for tree in order:
            row[tree] = ask(workers[tree], p)
        rows.append(row)
        b, f = row["before"], row["after"]
        same = "same" if b["digest"] == f["digest"] and b["iterations"] == f["iterations"] else "diff"
        print(f"{p:42s} before {b['status']:>14s} {b['time']:6.2f}s it {b['iterations']:4d} | "
              f"after {f['status']:>14s} {f['time']:6.2f}s it {f['iterations']:4d} | {same}",
              flush=True)
        if out:
            out.write(json.dumps(row) + "\n")
            out.flush()
    for w in workers.values():
        w.stdin.close()
    flips = [r for r in rows if r["before"]["success"] != r["after"]["success"]]
    same = sum(r["before"]["digest"] == r["after"]["digest"]
               and r["before"]["iterations"] == r["after"]["iterations"] for r in rows)
    ratios = [r["after"]["time"] / r["before"]["time"] for r in rows
              if r["before"]["success"] and r["after"]["success"] and r["before"]["time"] > 0]
    nb = sum(r["before"]["success"] for r in rows)
    na = sum(r["after"]["success"] for r in rows)
    print(f"\nsolved before {nb}/{len(rows)}, after {na}/{len(rows)}; identical paths and "
          f"iterations {same}/{len(rows)}")
    if ratios:
        print(f"median time after/before over problems both solve: {statistics.median(ratios):.3f}")
    for r in flips:
        word = "LOST" if r["before"]["success"] else "GAINED"
        print(f"  {word}: {r['problem']}: before {r['before']['status']}, after "
              f"{r['after']['status']} ({r['after']['message'][:120]})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
