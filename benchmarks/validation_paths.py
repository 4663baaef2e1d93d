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
    "slow": ["load:maze:0", "load:dish-rack:0", "load:dish-rack:1"],
    "hard": [f"load:tool-extraction-hard:{s}" for s in range(10)],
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
    """The records of a file written by `save_paths` or `build_testdata` (each with its path)."""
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


# ---------------------------------------------------------------------------- test data
def _reference(V, P) -> dict:
    """The dense check's outcome on a path: the reference the certified one must match."""
    from ccdrake.validation import ValidationSettings

    d = V.validate(P, ValidationSettings(method="dense"))
    return {"valid": bool(d.valid), "min_clearance": float(d.min_clearance),
            "min_self_clearance": float(d.min_self_clearance), "dense_checks": int(d.n_checks)}


def _graze(V, X, Y, label: str, log) -> list[tuple[str, np.ndarray]]:
    """Paths on both sides of the dense check's boundary along X + lam (Y - X): X valid, Y not.
    The boundary is bracketed with the certified check (fast), then confirmed and tightened
    with the dense one; a disagreement between the two is itself recorded (it would be a bug).
    The two paths returned sit about 1e-7 m of clearance on each side of the boundary."""
    from ccdrake.validation import ValidationSettings

    dense, cert = ValidationSettings(method="dense"), ValidationSettings()

    def path(lam):
        return X + lam * (Y - X)

    lo, hi = 0.0, 1.0
    for _ in range(18):
        m = 0.5 * (lo + hi)
        if V.validate(path(m), cert).valid:
            lo = m
        else:
            hi = m
    out = []
    dl, dh = V.validate(path(lo), dense), V.validate(path(hi), dense)
    if not (dl.valid and not dh.valid):
        log(f"  {label}: dense disagrees with certified at the bracket ({dl.valid}, {dh.valid})")
        out += [(f"{label}_disagree_lo", path(lo)), (f"{label}_disagree_hi", path(hi))]
        return out
    for _ in range(22):  # dense bisection down to the boundary
        m = 0.5 * (lo + hi)
        if m in (lo, hi):
            break
        if V.validate(path(m), dense).valid:
            lo = m
        else:
            hi = m
    # Step back from the boundary by about 1e-7 m of clearance on each side.
    c_lo = V.validate(path(lo), dense).min_clearance
    d_far = V.validate(path(max(0.0, lo - 1e-3)), dense).min_clearance
    slope = (c_lo - d_far) / 1e-3 if d_far != c_lo else -1.0
    delta = min(1e-7 / abs(slope), 1e-3) if slope else 1e-9
    a, b = max(0.0, lo - delta), min(1.0, hi + delta)
    if V.validate(path(a), dense).valid and not V.validate(path(b), dense).valid:
        out += [(f"{label}_pass", path(a)), (f"{label}_fail", path(b))]
    else:
        out += [(f"{label}_pass", path(lo)), (f"{label}_fail", path(hi))]
    return out


def perturbed(V, X: np.ndarray, seed: int, log) -> list[tuple[str, np.ndarray]]:
    """The perturbed paths of a planned path X (see the module docstring)."""
    from ccdrake.validation import ValidationSettings

    T = X.shape[0]
    rng = np.random.default_rng(seed)
    line = np.linspace(X[0], X[-1], T)
    out = [("line", line)]
    if T > 3:
        out.append(("every_other", np.vstack([X[::2], X[-1:]]) if (T - 1) % 2 else X[::2]))
    if not V.validate(X, ValidationSettings(method="dense")).valid:
        return out
    if not V.validate(line, ValidationSettings(method="dense")).valid:
        out += _graze(V, X, line, "graze_line", log)
    # A smooth random push (zero at the ends), scaled until it collides.
    t = np.linspace(0.0, 1.0, T)[:, None]
    bump = np.sin(np.pi * t) * rng.normal(size=(1, X.shape[1]))
    bump += np.sin(2 * np.pi * t) * rng.normal(size=(1, X.shape[1])) * 0.5
    for scale in (0.05, 0.2, 0.5, 1.0, 2.0):
        Y = X + scale * bump
        if not V.validate(Y, ValidationSettings(method="dense")).valid:
            out += _graze(V, X, Y, "graze_push", log)
            break
    return out


def build_testdata(planned: list[str], out: str, select: list[str] | None, log) -> None:
    """tests/data/validator_paths.npz: planned paths (``select``: their specs, default all),
    their perturbations, and the dense references; MotionBenchMaker scenes embedded."""
    from ccdrake.scenes.yaml_io import scene_to_dict
    from ccdrake.validation import validator_for

    recs = [r for f in planned for r in load_paths(f)]
    if select:
        recs = [r for r in recs if r["spec"] in select]
    rows, scenes = [], {}
    for k, rec in enumerate(recs):
        spec = rec["spec"]
        scene = scene_of(spec)
        if spec.startswith("mbm:"):
            scenes[spec] = scene_to_dict(scene)
            scene = scene_of(spec, scenes)  # the round-tripped scene the tests will build
        V = validator_for(scene)
        X = np.asarray(rec["path"], dtype=float)
        t = time.perf_counter()
        paths = [("planned", X)] + perturbed(V, X, k, log)
        for kind, P in paths:
            rows.append({"spec": spec, "kind": kind, "path": P} | _reference(V, P))
        log(f"{spec}: {len(paths)} paths, {time.perf_counter() - t:.1f} s")
    flat = np.concatenate([r["path"].reshape(-1) for r in rows])
    index = [{k: v for k, v in r.items() if k != "path"} | {"shape": list(r["path"].shape)}
             for r in rows]
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, paths=flat, index=np.array(json.dumps(index)),
                        scenes=np.array(json.dumps(scenes)))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("plan")
    p.add_argument("--set", required=True, help="mbm60 or " + ", ".join(SETS))
    p.add_argument("--out", required=True)
    p.add_argument("--time-limit", type=float, default=30.0)
    p = sub.add_parser("testdata")
    p.add_argument("--planned", action="append", required=True)
    p.add_argument("--select", action="append", default=None, help="only these specs")
    p.add_argument("--out", default=str(ROOT / "tests" / "data" / "validator_paths.npz"))
    args = ap.parse_args(argv)
    if args.cmd == "testdata":
        build_testdata(args.planned, args.out, args.select,
                       lambda m: print(m, file=sys.stderr, flush=True))
        return 0
    if args.cmd == "plan":
        records = plan_set(specs_of(args.set), args.time_limit)
        save_paths(args.out, records)
        print(f"{len(records)} paths -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
