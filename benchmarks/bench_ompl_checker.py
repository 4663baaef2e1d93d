"""Cost per state of the OMPL methods' state checkers (issue 20, "Honest baselines").

    python benchmarks/bench_ompl_checker.py [MBM_FAMILY_FOLDER] [--states 2000] [--problem 1]

Random states, uniform in the Panda's joint limits (seed 0), on one MotionBenchMaker problem
(default: bookshelf_thin_panda/0001 of ../shared/benchmarks/motionbenchmaker), checked one per
call as OMPL's state validity checker calls them, by

- ``python``: the earlier checker (our collision model at margin zero, numpy GJK),
- ``drake``: Drake's SceneGraph ``HasCollisions`` on the validator's collision geometry,

and in edge batches of 64 (how `_MotionValidator` calls them). Also how often the two agree
and how often each says "free" where the validator (`check_state`) finds contact. Prints the
machine.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from ccdrake.bench.ompl import OmplSettings, make_checker  # noqa: E402
from ccdrake.result import machine_info  # noqa: E402
from ccdrake.scenes.moveit import find_motionbenchmaker_problem, from_moveit  # noqa: E402


def per_state(chk, Q: np.ndarray, batch: int) -> tuple[float, np.ndarray]:
    """Seconds per state and the verdicts, calling ``chk.valid`` on batches of ``batch``."""
    out = np.empty(len(Q), dtype=bool)
    chk.valid(Q[:batch])  # warm-up (numba, Drake caches)
    t = time.perf_counter()
    for a in range(0, len(Q), batch):
        out[a:a + batch] = chk.valid(Q[a:a + batch])
    return (time.perf_counter() - t) / len(Q), out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?", default=str(
        ROOT.parent / "shared" / "benchmarks" / "motionbenchmaker" / "panda"
        / "bookshelf_thin_panda"))
    ap.add_argument("--problem", default="1")
    ap.add_argument("--states", type=int, default=2000)
    args = ap.parse_args(argv)

    s, r, name = find_motionbenchmaker_problem(args.folder, args.problem)
    scene = from_moveit(s, r, name=name)
    print(f"machine: {machine_info()}")
    print(f"problem: {name} ({len(scene.obstacles)} obstacles), {args.states} random states")
    checkers = {k: make_checker(scene, OmplSettings(checker=k)) for k in ("python", "drake")}
    rng = np.random.default_rng(0)
    robot = checkers["python"].robot
    Q = rng.uniform(robot.lower, robot.upper, size=(args.states, robot.n_dof))
    verdict = {}
    for k, chk in checkers.items():
        t1, v1 = per_state(chk, Q, 1)
        t64, v64 = per_state(chk, Q, 64)
        assert np.array_equal(v1, v64)
        verdict[k] = v1
        print(f"  {k:>6}: {t1 * 1e6:7.1f} us per state one at a time, {t64 * 1e6:7.1f} us in "
              f"batches of 64; {v1.mean():.1%} of the states free")
    a, b = verdict["python"], verdict["drake"]
    print(f"  ratio python / drake (one at a time): see above; agreement {np.mean(a == b):.1%} "
          f"({int(np.sum(a & ~b))} free only for python, {int(np.sum(b & ~a))} free only for "
          "drake)")
    from ccdrake.validation import check_state

    disagree = np.flatnonzero(a != b)[:50]
    if disagree.size:
        truth = np.array([check_state(scene, Q[i]).valid for i in disagree])
        print(f"  validator on {disagree.size} disagreeing states: python right "
              f"{int(np.sum(truth == a[disagree]))}, drake right {int(np.sum(truth == b[disagree]))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
