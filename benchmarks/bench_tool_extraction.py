"""Tool extraction (paper Sec. V.B, Table II) over seeds: run by hand.

    python benchmarks/bench_tool_extraction.py [--seeds 0-29] [--modes interp,nointerp] [--out FILE]

One row per run (method, seed, status, validated success, total time, time per phase, SQP
iterations, stages, min clearance, host) is written as JSON lines; a summary table (success,
mean +- std and median of total time, mean time per phase) is printed and can be pasted into
benchmarks/README.md. Success means validated by `ccdrake.validate`.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

from ccdrake.planner import PlanSettings, plan
from ccdrake.result import machine_info
from ccdrake.scenes import load


def parse_seeds(text: str) -> list[int]:
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def summarize(rows: list[dict], method: str) -> str:
    rs = [r for r in rows if r["method"] == method]
    if not rs:
        return ""
    ok = [r for r in rs if r["success"]]
    tt = [r["total"] for r in rs]
    ts = [r["total"] for r in ok]
    phases = ["decomposition", "sequencing", "collision", "qp", "validation"]
    ph = ", ".join(f"{p} {statistics.mean(r['timings'].get(p, 0.0) for r in rs):.3f}" for p in phases)
    line = (f"| {method} | {len(ok)}/{len(rs)} | {statistics.mean(tt):.2f} ± {statistics.pstdev(tt):.2f} | "
            f"{statistics.median(tt):.2f} | "
            + (f"{statistics.mean(ts):.2f} ± {statistics.pstdev(ts):.2f}" if ts else "-") + f" | {ph} |")
    return line


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0-29")
    ap.add_argument("--modes", default="interp,nointerp")
    ap.add_argument("--out", default="benchmarks/results/tool_extraction.jsonl")
    ap.add_argument("--time-limit", type=float, default=60.0)
    args = ap.parse_args(argv)
    seeds = parse_seeds(args.seeds)
    rows = []
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    host = machine_info()
    with out.open("w") as fh:
        for mode in args.modes.split(","):
            st = PlanSettings(interpolation=(mode == "interp"), time_limit=args.time_limit)
            for seed in seeds:
                scene = load("tool-extraction", seed=seed)
                t = time.perf_counter()
                r = plan(scene, st)
                row = {
                    "method": r.method, "scene": "tool-extraction", "seed": seed, "status": r.status.value,
                    "success": r.success, "total": time.perf_counter() - t, "timings": r.timings,
                    "iterations": r.iterations, "stages": len(r.stages),
                    "min_clearance": r.min_clearance, "host": host,
                    "settings": {k: v for k, v in st.as_dict().items() if not isinstance(v, dict)},
                }
                rows.append(row)
                fh.write(json.dumps(row, default=str) + "\n")
                fh.flush()
                print(f"{r.method:>16} seed {seed:2d}: {r.status.value:<15} {row['total']:6.2f} s "
                      f"{r.iterations:4d} it  clearance {r.min_clearance * 1e3:6.2f} mm", file=sys.stderr, flush=True)
    print(f"machine: {host['cpu']}, {host['cores']} cores")
    print("| method | success | total time (s) | median (s) | success time (s) | mean time per phase (s) |")
    print("|---|---|---|---|---|---|")
    for m in ("ccdrake", "no-interpolation"):
        line = summarize(rows, m)
        if line:
            print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
