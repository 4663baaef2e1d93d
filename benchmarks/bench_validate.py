"""Benchmark: validating a 32-waypoint Franka path among ~30 boxes; body_poses and point_jacobians.

Run: ``python benchmarks/bench_validate.py [--repeat N] [--json OUT]``. Target: a validation
under 1 s (after the one-time scene build, which is reported apart). Prints one table; the
figures depend on the machine (2 shared cores where the project was written).

Dense against certified validation (issue 16) on recorded planner paths:

    python benchmarks/bench_validate.py --paths benchmarks/results/validate_paths_mbm60.npz [--limit N]

times both methods on every path in the file (`benchmarks/validation_paths.py plan` writes
them), in one process, alternating, median of ``--repeat`` runs each after a warm-up (the
scene's validator is built first and not timed), checks that the verdicts agree, and prints
per-path rows and the medians and ratio.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time

import numpy as np

from ccdrake.robots import build_robot
from ccdrake.scenes.model import Box, Obstacle, Scene
from ccdrake.validation import ValidationSettings, Validator, validate


def _pose(p) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    return X


READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
GOAL = np.array([1.6, -0.3, 0.4, -1.9, 0.3, 1.9, 0.2])


def shelf_scene(n_boxes: int = 30, seed: int = 0) -> Scene:
    """A table and random boxes close to the path's sweep, those hit by the path removed.

    Boxes are drawn 0.1 to 0.35 m from the bodies' origins along the path, so many sit within the
    validator's 5 cm query range (the narrow phase runs); the path stays VALID.
    """
    rng = np.random.default_rng(seed)
    robot = build_robot(Scene(robot="franka", start=READY, goal=GOAL))
    P = robot.body_poses(np.linspace(READY, GOAL, 64))[:, :, :3, 3].reshape(-1, 3)
    path = np.linspace(READY, GOAL, 32)
    table = Obstacle("table", Box((1.6, 1.6, 0.04)), _pose([0.3, 0.0, -0.03]))
    boxes: list[Obstacle] = []
    k = 0
    while len(boxes) < n_boxes - 1:
        while len(boxes) < n_boxes - 1:
            c = P[rng.integers(len(P))] + rng.normal(size=3) * 0.25
            if np.min(np.linalg.norm(P - c, axis=1)) < 0.1 or c[2] < 0.05:
                continue
            boxes.append(Obstacle(f"box{k}", Box(tuple(rng.uniform(0.04, 0.12, 3))), _pose(c)))
            k += 1
        scene = Scene(robot="franka", start=READY, goal=GOAL, obstacles=(table, *boxes))
        v = validate(scene, path, robot=robot, settings=ValidationSettings(step=0.01))
        if v.first_violation is not None:
            hit = set(v.first_violation.bodies)
            boxes = [b for b in boxes if b.id not in hit]
    return Scene(
        robot="franka", start=READY, goal=GOAL, obstacles=(table, *boxes), name="bench_shelf"
    )


def _time(fn, repeat: int) -> tuple[float, float]:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), min(times)


def compare_paths(files: list[str], repeat: int, limit: int | None, out: str | None) -> int:
    """Dense vs certified validation time per recorded path (see the module docstring)."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from validation_paths import load_paths, scene_of

    from ccdrake.validation import validator_for

    records = [r for f in files for r in load_paths(f)]
    if limit:
        records = records[:limit]
    dense, cert = ValidationSettings(method="dense"), ValidationSettings(method="certified")
    rows = []
    print(f"{'path':<44} {'T':>3} {'valid':>5} {'dense ms':>9} {'cert ms':>8} {'ratio':>6} "
          f"{'checks':>11} {'clear mm d/c':>15}")
    for rec in records:
        scene = scene_of(rec["spec"])
        v = validator_for(scene)
        P = rec["path"]
        d, c = v.validate(P, dense), v.validate(P, cert)  # warm-up (and the verdicts)
        td, tc = [], []
        for _ in range(repeat):
            t = time.perf_counter()
            v.validate(P, dense)
            td.append(time.perf_counter() - t)
            t = time.perf_counter()
            v.validate(P, cert)
            tc.append(time.perf_counter() - t)
        row = {"spec": rec["spec"], "kind": rec.get("kind", "planned"), "T": int(P.shape[0]),
               "dense_valid": d.valid, "cert_valid": c.valid,
               "dense_s": statistics.median(td), "cert_s": statistics.median(tc),
               "dense_checks": d.n_checks, "cert_checks": c.n_checks, "cert_fallback": c.n_fallback,
               "dense_clear": d.min_clearance, "cert_clear": c.min_clearance,
               "dense_self": d.min_self_clearance, "cert_self": c.min_self_clearance}
        rows.append(row)
        flag = "" if d.valid == c.valid else "  VERDICTS DIFFER"
        print(f"{rec['spec'][:44]:<44} {row['T']:>3} {d.valid!s:>5} {1e3 * row['dense_s']:9.1f} "
              f"{1e3 * row['cert_s']:8.1f} {row['dense_s'] / row['cert_s']:6.1f} "
              f"{d.n_checks:>5}/{c.n_checks:<5} {1e3 * d.min_clearance:7.3f}/{1e3 * c.min_clearance:<7.3f}"
              f"{flag}", flush=True)
    md = statistics.median(r["dense_s"] for r in rows)
    mc = statistics.median(r["cert_s"] for r in rows)
    ratios = [r["dense_s"] / r["cert_s"] for r in rows]
    differ = sum(r["dense_valid"] != r["cert_valid"] for r in rows)
    summary = {
        "paths": len(rows), "valid": sum(r["dense_valid"] for r in rows),
        "verdicts_differ": differ,
        "dense_median_ms": 1e3 * md, "cert_median_ms": 1e3 * mc,
        "cert_max_ms": 1e3 * max(r["cert_s"] for r in rows),
        "ratio_of_medians": md / mc, "median_ratio": statistics.median(ratios),
        "min_ratio": min(ratios),
        "max_clearance_diff_mm": 1e3 * max(abs(r["dense_clear"] - r["cert_clear"]) for r in rows),
        "host": platform.node(), "cpu": platform.processor() or platform.machine(),
        "repeat": repeat,
    }
    for k, val in summary.items():
        print(f"{k:<24} {val:.4g}" if isinstance(val, float) else f"{k:<24} {val}")
    if out:
        with open(out, "w") as fh:
            json.dump({"summary": summary, "rows": rows}, fh, indent=1)
    return 1 if differ else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", default=None, help="write the figures to this JSON file")
    ap.add_argument("--paths", action="append", default=None,
                    help="recorded paths (npz); compare dense and certified validation on them")
    ap.add_argument("--limit", type=int, default=None, help="only the first N recorded paths")
    args = ap.parse_args(argv)
    if args.paths:
        return compare_paths(args.paths, args.repeat, args.limit, args.json)

    scene = shelf_scene()
    path = np.linspace(READY, GOAL, 32)
    t = time.perf_counter()
    robot = build_robot(scene)
    t_robot = time.perf_counter() - t
    t = time.perf_counter()
    validator = Validator(scene, robot)
    t_build = time.perf_counter() - t
    result = validator.validate(path, ValidationSettings())
    med, best = _time(lambda: validator.validate(path, ValidationSettings()), args.repeat)

    rng = np.random.default_rng(1)
    Q = rng.uniform(robot.lower, robot.upper, (32, robot.n_dof))
    bp_med, _ = _time(lambda: robot.body_poses(Q), max(args.repeat, 20))
    M = 4 * len(robot.bodies)
    idx = np.repeat(np.arange(len(robot.bodies)), 4)
    pts = rng.uniform(-0.05, 0.05, (M, 3))

    def jac32():
        for q in Q:
            robot.point_jacobians(q, idx, pts)

    pj_med, _ = _time(jac32, max(args.repeat, 20))
    rows = {
        "obstacles": len(scene.obstacles),
        "waypoints": len(path),
        "validate_checks": result.n_checks,
        "validate_valid": result.valid,
        "validate_median_s": med,
        "validate_best_s": best,
        "validate_per_check_us": 1e6 * med / result.n_checks,
        "robot_build_s": t_robot,
        "validator_build_s": t_build,
        "body_poses_32_median_ms": 1e3 * bp_med,
        f"point_jacobians_32x{M}pts_median_ms": 1e3 * pj_med,
        "host": platform.node(),
        "cpu": platform.processor() or platform.machine(),
    }
    width = max(len(k) for k in rows)
    for k, v in rows.items():
        print(f"{k:<{width}}  {v:.4g}" if isinstance(v, float) else f"{k:<{width}}  {v}")
    print(result.summary())
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
