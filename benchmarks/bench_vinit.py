"""V_init under the paper's Condition 1 and under the nerve condition, per scene family (run by hand).

    python benchmarks/bench_vinit.py [--maze-seeds 0-9] [--dish-seeds 12-14,27-29]
        [--hard-seeds 0-4] [--mbm /work/shared/benchmarks/motionbenchmaker/panda]
        [--changes 0-29]

Every scene is decomposed as the planner does it (the scene's ``planner`` block applied to the
default `PlanSettings`: decomposition settings and ``graph_tolerance``), its intersection graph
computed once, and Algorithm 1 run with ``leaf_condition`` "paper", "nerve" (the default) and
"contractible". Per family: how many objects, V_init and the number of leaf sets K under each
condition (median and range over the scenes), on how many scenes the nerve condition changes
the sequence (V_init, leaf sets or parents), whether the nerve sequence keeps the union's
Betti numbers (`ccdrake.sequence.nerve_betti` of V_init equal to that of V_tot, on every scene),
and the wall time of the graph and of the nerve sequencing (median and max, ms).
``--changes`` counts the tool-extraction seeds whose leaf sequence (V_init, sets, parents) the
nerve condition changes. Prints markdown tables.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_maze import parse_seeds  # noqa: E402

from ccdrake.geometry.decompose import decompose_scene  # noqa: E402
from ccdrake.geometry.intersect import intersection_graph  # noqa: E402
from ccdrake.planner import PlanSettings  # noqa: E402
from ccdrake.scenes import load, load_motionbenchmaker  # noqa: E402
from ccdrake.sequence import leaf_sequence, nerve_betti  # noqa: E402

CONDITIONS = ("paper", "nerve", "contractible")
MBM = "/work/shared/benchmarks/motionbenchmaker/panda"


def sequence_scene(scene) -> dict:
    """Decompose, graph, sequence under each condition; sizes, times and the Betti check."""
    s = PlanSettings.from_dict(scene.planner or {})
    objects = decompose_scene(scene, s.decomposition)
    tol = s.graph_tolerance
    t = time.perf_counter()
    edges = intersection_graph(objects, tol=tol)
    row = {"objects": len(objects), "graph_ms": 1e3 * (time.perf_counter() - t)}
    seqs = {}
    for cond in CONDITIONS:
        t = time.perf_counter()
        seqs[cond] = leaf_sequence(objects, graph=edges, tol=tol, leaf_condition=cond)
        row[f"{cond}_ms"] = 1e3 * (time.perf_counter() - t)
        row[f"{cond}_init"] = len(seqs[cond].initial)
        row[f"{cond}_K"] = seqs[cond].n_leaf_sets
    betti = nerve_betti(objects, tol=tol, edges=edges)
    row["betti"] = betti
    row["kept"] = nerve_betti(objects, seqs["nerve"].initial, tol=tol, edges=edges) == betti
    a, b = seqs["paper"], seqs["nerve"]
    row["changed"] = (a.initial, a.leaf_sets, a.parent) != (b.initial, b.leaf_sets, b.parent)
    row["seqs"] = seqs
    return row


def _rng(vals) -> str:
    vals = list(vals)
    med = statistics.median(vals)
    med = f"{med:g}" if med == int(med) else f"{med:.1f}"
    lo, hi = min(vals), max(vals)
    return f"{med} ({lo}-{hi})" if lo != hi else f"{med}"


def _ms(vals) -> str:
    vals = list(vals)
    return f"{statistics.median(vals):.1f} / {max(vals):.1f}"


def families(args) -> list[tuple[str, list]]:
    maze = parse_seeds(args.maze_seeds)
    out = [
        ("maze 8x8 walls=runs", [load("maze", seed=k) for k in maze]),
        ("maze 8x8 walls=cells", [load("maze", seed=k, walls="cells") for k in maze]),
        ("maze 10x10 walls=cells", [load("maze", seed=k, cells=10, walls="cells")
                                    for k in maze]),
    ]
    root = Path(args.mbm)
    if root.is_dir():
        for fam in sorted(d.name for d in root.iterdir() if d.is_dir()):
            scenes = [sc for _, sc in load_motionbenchmaker(root, fam, check_states=False)]
            out.append((f"MotionBenchMaker {fam}", scenes))
    out.append(("dish-rack (CoACD comb racks)",
                [load("dish-rack", seed=k) for k in parse_seeds(args.dish_seeds)]))
    out.append(("tool-extraction-hard",
                [load("tool-extraction-hard", seed=k) for k in parse_seeds(args.hard_seeds)]))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maze-seeds", default="0-9")
    ap.add_argument("--dish-seeds", default="12-14,27-29")
    ap.add_argument("--hard-seeds", default="0-4")
    ap.add_argument("--mbm", default=MBM, help="MotionBenchMaker panda folder (skipped if absent)")
    ap.add_argument("--changes", default="0-29",
                    help="tool-extraction seeds whose sequences are compared ('' to skip)")
    args = ap.parse_args(argv)
    print(f"host: {platform.processor() or platform.machine()}, "
          f"python {platform.python_version()}, {time.strftime('%Y-%m-%d')}")
    print()
    print("| family | scenes | objects | V_init paper | V_init nerve | V_init contractible "
          "| K paper | K nerve | sequence changed | union b0,b1,b2 | nerve keeps it "
          "| graph ms (med/max) | nerve seq. ms (med/max) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for label, scenes in families(args):
        rows = [sequence_scene(sc) for sc in scenes]
        bettis = sorted({r["betti"] for r in rows})
        print(f"| {label} | {len(rows)} | {_rng(r['objects'] for r in rows)} | "
              + " | ".join(_rng(r[f"{c}_init"] for r in rows) for c in CONDITIONS) + " | "
              + f"{_rng(r['paper_K'] for r in rows)} | {_rng(r['nerve_K'] for r in rows)} | "
              + f"{sum(r['changed'] for r in rows)}/{len(rows)} | "
              + ("; ".join(",".join(map(str, b)) for b in bettis)) + " | "
              + f"{sum(r['kept'] for r in rows)}/{len(rows)} | "
              + f"{_ms(r['graph_ms'] for r in rows)} | {_ms(r['nerve_ms'] for r in rows)} |",
              flush=True)
    if args.changes:
        seeds = parse_seeds(args.changes)
        print()
        print("| family | seeds | sequence changed by the nerve condition | V_init paper -> nerve "
              "(changed seeds) |")
        print("|---|---|---|---|")
        for fam in ("tool-extraction", "tool-extraction-hard"):
            changed = []
            for k in seeds:
                r = sequence_scene(load(fam, seed=k))
                if r["changed"]:
                    changed.append(f"{k}: {r['paper_init']} -> {r['nerve_init']}")
            print(f"| {fam} | {args.changes} | {len(changed)}/{len(seeds)} | "
                  + (", ".join(changed) or "-") + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
