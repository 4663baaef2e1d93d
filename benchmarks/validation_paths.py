"""Recorded paths for the validator: plan problems once, keep the paths, build perturbed ones.

    python benchmarks/validation_paths.py plan --set mbm60 --out benchmarks/results/validate_paths_mbm60.npz
    python benchmarks/validation_paths.py plan --set mixed --out /tmp/mixed.npz
    python benchmarks/validation_paths.py testdata --planned /tmp/mixed.npz --planned benchmarks/results/validate_paths_mbm60.npz

``plan`` runs `ccdrake.plan` (default settings) on a set of problems and writes every path it
returns (solved or not) with its problem's spec. ``testdata`` turns planned paths into
``tests/data/validator_paths.npz``: the planned paths, and perturbed ones that probe the
certified validator where it is weakest (grazing paths bisected onto the dense check's
boundary, paths with waypoints dropped, straight lines through obstacles), each with the dense
check's verdict and minimum clearances as the reference (see tests/test_validate_certified.py).

A problem spec is a string: ``mbm:<family>/<NNNN>`` (a MotionBenchMaker problem from
$CCDRAKE_MBM_DIR or ../shared beside the repo; the test data embeds these scenes as scene
dicts) or ``load:<name>[:<seed>]`` (`ccdrake.scenes.load`: a generator or a shipped example).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MBM_DEFAULT = ROOT.parent / "shared" / "benchmarks" / "motionbenchmaker" / "panda"

SETS = {
    "mixed": [
        *[f"load:tool-extraction:{s}" for s in (0, 1, 2)],
        *[f"load:tool-extraction-hard:{s}" for s in (0, 1, 2, 3)],
        "load:car_gap", "load:car_corridor",
        *[f"load:maze:{s}" for s in (0, 1)],
        *[f"load:dish-rack:{s}" for s in (0,)],
        "load:franka_slot", "load:franka_wedge",
    ],
}


def mbm_root() -> Path:
    return Path(os.environ.get("CCDRAKE_MBM_DIR", str(MBM_DEFAULT)))


_MBM_CACHE: dict = {}


def scene_of(spec: str, embedded: dict | None = None):
    """The Scene of a problem spec (an embedded scene dict wins when given)."""
    if embedded and spec in embedded:
        from ccdrake.scenes.yaml_io import scene_from_dict

        return scene_from_dict(embedded[spec], source=spec)
    kind, _, rest = spec.partition(":")
    if kind == "mbm":
        if not _MBM_CACHE:
            from ccdrake.scenes.moveit import load_motionbenchmaker

            _MBM_CACHE.update(dict(load_motionbenchmaker(mbm_root())))
        return _MBM_CACHE[rest]
    if kind == "load":
        from ccdrake.scenes import load

        name, _, seed = rest.partition(":")
        return load(name, int(seed) if seed else None)
    raise ValueError(f"unknown problem spec {spec!r}")


def specs_of(name: str) -> list[str]:
    if name == "mbm60":
        from ccdrake.scenes.moveit import load_motionbenchmaker

        return [f"mbm:{n}" for n, _ in load_motionbenchmaker(mbm_root())]
    return list(SETS[name])


def save_paths(out: str | Path, records: list[dict]) -> None:
    """records: {spec, kind, path (T, n), ...} -> one npz (paths concatenated, JSON index)."""
    flat = np.concatenate([np.asarray(r["path"], float).reshape(-1) for r in records])
    index = [{k: v for k, v in r.items() if k != "path"} | {"shape": list(np.shape(r["path"]))}
             for r in records]
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, paths=flat, index=np.array(json.dumps(index)))


def load_paths(file: str | Path) -> list[dict]:
    z = np.load(file)
    index = json.loads(str(z["index"]))
    flat, out, k = z["paths"], [], 0
    for row in index:
        m = int(np.prod(row["shape"]))
        out.append(row | {"path": flat[k:k + m].reshape(row["shape"])})
        k += m
    return out


def plan_set(specs: list[str], time_limit: float) -> list[dict]:
    from ccdrake.planner import PlanSettings, plan

    st = PlanSettings(time_limit=time_limit)
    records = []
    for spec in specs:
        scene = scene_of(spec)
        t = time.perf_counter()
        try:
            r = plan(scene, st)
        except Exception as exc:  # a problem that cannot be planned is skipped, and said so
            print(f"{spec}: {type(exc).__name__}: {exc}", file=sys.stderr, flush=True)
            continue
        dt = time.perf_counter() - t
        print(f"{spec}: {r.status.value} {dt:.2f} s", file=sys.stderr, flush=True)
        if r.path is None:
            continue
        records.append({"spec": spec, "kind": "planned", "status": r.status.value,
                        "success": bool(r.success), "plan_time": dt, "path": np.asarray(r.path)})
    return records


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("plan")
    p.add_argument("--set", required=True, help="mbm60 or " + ", ".join(SETS))
    p.add_argument("--out", required=True)
    p.add_argument("--time-limit", type=float, default=30.0)
    args = ap.parse_args(argv)
    if args.cmd == "plan":
        records = plan_set(specs_of(args.set), args.time_limit)
        save_paths(args.out, records)
        print(f"{len(records)} paths -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
