"""Issue 17: pose goals planned from IK goal configurations, before vs after: run by hand.

    python benchmarks/bench_pose_goals.py [--families dish,mbm,heldout] [--dish-seeds 0-5]
        [--mbm-every 6] [--heldout 0-5] [--modes before,after,joint] [--time-limit 30]
        [--out benchmarks/results/pose_goals.jsonl]

Families (every goal a MoveIt pose goal on panda_hand: the tool-centre point in a 1 cm box,
absolute orientation tolerances of 0.05 rad):

* ``dish``: ``dish-rack`` with ``goal=pose`` (the reference pose of the paper's task);
* ``mbm``: MotionBenchMaker problems (every ``--mbm-every``-th of ../shared) with their joint
  goals given as the hand's pose there (`ccdrake.scenes.pose_goal.with_pose_goal`);
* ``heldout``: `heldout_dish` (a plate held by its rim stood between tines 2-4 mm from it,
  the hand 121 degrees from its goal orientation at the start), built outside the generator;
* ``placement``: ``dish-rack``'s own goal (Table I's region with its reference-pose cost), a
  free end too, so changed by the IK seeding as well (not a pose goal; ``--families`` adds it).

Modes: ``before`` plans the pose goal as main did (the start repeated as the initial path:
``goal_configs.enabled=false``), ``after`` from IK goal configurations (the default now),
``joint`` the joint goal of the same problem (the dish's reference configuration, the MBM
goal state, the held-out IK goal) for reference. Success means validated by `ccdrake.validate`
with the goal region. Scenes, decompositions and robots are prepared before any timing.
``--cpu-clock`` measures (and limits) process CPU time instead of wall time, for a shared
machine; run it with ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 NUMBA_NUM_THREADS=1``.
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

_WALL = time.perf_counter
_CPU_CLOCK = False


def use_cpu_clock() -> None:
    """Make every ``time.perf_counter`` of this process (the planner's time limit and its
    timings) read the process's CPU time: on a machine shared by many jobs a wall-clock limit
    measures the others' load. Single-threaded BLAS keeps CPU time close to the work done."""
    global _CPU_CLOCK
    _CPU_CLOCK = True
    time.perf_counter = time.process_time

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tool_extraction import parse_seeds


def scenes(args) -> list[tuple[str, str, dict]]:
    """(family, name, {"pose": scene, "joint": scene}) of every problem asked for."""
    out = []
    fams = args.families.split(",")
    if "dish" in fams:
        from ccdrake.scenes.dish_rack import dish_rack_scene

        for s in parse_seeds(args.dish_seeds):
            out.append(("dish", f"dish-rack/{s}", {"pose": dish_rack_scene(s, goal="pose"),
                                                    "joint": dish_rack_scene(s, goal="joint")}))
    if "placement" in fams:  # Table I's goal (a region with a reference-pose cost), for checks
        from ccdrake.scenes.dish_rack import dish_rack_scene

        for s in parse_seeds(args.dish_seeds):
            out.append(("placement", f"dish-rack/{s}", {"pose": dish_rack_scene(s),
                                                         "joint": dish_rack_scene(s, goal="joint")}))
    if "mbm" in fams:
        from ccdrake.scenes.moveit import default_mbm_dir, load_motionbenchmaker
        from ccdrake.scenes.pose_goal import with_pose_goal

        probs = load_motionbenchmaker(args.mbm_root or default_mbm_dir())
        for name, sc in probs[::args.mbm_every]:
            out.append(("mbm", name, {"pose": with_pose_goal(sc), "joint": sc}))
    if "heldout" in fams:
        import heldout_dish

        for k in parse_seeds(args.heldout):
            out.append(("heldout", f"heldout-dish/{k}",
                        {"pose": heldout_dish.problem(k), "joint": heldout_dish.problem(k, "joint")}))
    return out


def prepare(scene) -> None:
    from ccdrake.geometry.decompose import decompose_scene
    from ccdrake.robots import build_robot

    st = PlanSettings.from_dict(scene.planner)
    decompose_scene(scene, st.decomposition)
    build_robot(scene, decomposition=st.decomposition)


def run_one(family, name, scene, mode, time_limit) -> dict:
    over = {"time_limit": time_limit, "goal_configs": {"enabled": mode != "before"}}
    t, c = _WALL(), time.process_time()
    res = plan(scene, PlanSettings.from_dict(over))
    total, cpu = _WALL() - t, time.process_time() - c
    val = res.validation or {}
    eh = res.end_handling or {}
    goal = val.get("goal")
    return {"family": family, "name": name, "mode": mode, "status": res.status.value,
            "success": bool(res.success), "goal_ok": None if goal is None else bool(goal["ok"]),
            "time": cpu if _CPU_CLOCK else total, "wall": total, "cpu": cpu,
            "iterations": res.iterations,
            "goal_config": eh.get("goal_config"), "goal_configs_found": eh.get("goal_configs_found"),
            "attempts": eh.get("goal_config_attempts"),
            "ik_time": res.timings.get("goal_configs"), "message": res.message[:300],
            "machine": machine_info()}


def table(rows) -> str:
    lines = ["| family | mode | solved | median time (s) | median time solved (s) |",
             "|---|---|---|---|---|"]
    keys = dict.fromkeys((r["family"], r["mode"]) for r in rows)
    for fam, mode in keys:
        rs = [r for r in rows if r["family"] == fam and r["mode"] == mode]
        ok = [r["time"] for r in rs if r["success"]]
        lines.append(f"| {fam} | {mode} | {len(ok)}/{len(rs)} | "
                     f"{statistics.median(r['time'] for r in rs):.2f} | "
                     + (f"{statistics.median(ok):.2f} |" if ok else "- |"))
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--families", default="dish,mbm,heldout")
    ap.add_argument("--dish-seeds", default="0-5")
    ap.add_argument("--mbm-every", type=int, default=6, help="every k-th MBM problem (60/6 = 10)")
    ap.add_argument("--mbm-root", default=None)
    ap.add_argument("--heldout", default="0-5")
    ap.add_argument("--modes", default="before,after,joint")
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--out", default="benchmarks/results/pose_goals.jsonl")
    ap.add_argument("--cpu-clock", action="store_true",
                    help="time limits and times in process CPU seconds (a shared machine)")
    a = ap.parse_args(argv)
    if a.cpu_clock:
        use_cpu_clock()
    modes = a.modes.split(",")
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    print(f"machine: {machine_info()}; clock: {'process CPU' if a.cpu_clock else 'wall'}",
          flush=True)
    t0 = time.perf_counter()
    probs = scenes(a)
    for _, _, sc in probs:
        for s in sc.values():
            prepare(s)
    print(f"prepared {len(probs)} problems in {time.perf_counter() - t0:.1f} s", flush=True)
    rows = []
    with out.open("w") as fh:
        for fam, name, sc in probs:
            for mode in modes:
                if fam == "placement" and mode == "joint":  # the same runs as dish's joint
                    continue
                r = run_one(fam, name, sc["joint" if mode == "joint" else "pose"], mode,
                            a.time_limit)
                rows.append(r)
                fh.write(json.dumps(r) + "\n")
                fh.flush()
                print(f"{name:28s} {mode:6s} {r['status']:15s} success={r['success']} "
                      f"{r['time']:6.2f} s goal_config={r['goal_config']} "
                      f"attempts={r['attempts']}", flush=True)
    print("\n" + table(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
