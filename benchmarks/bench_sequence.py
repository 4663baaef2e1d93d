"""Benchmark: intersection graph + Algorithm 1 on a 200-object scene (run by hand).

    python benchmarks/bench_sequence.py [--chains 4] [--per-chain 40] [--ring 40] [--repeat 5]

The scene: a few chains (random walks of rotated boxes, neighbours overlapping) and a ring of
rotated boxes (one cycle, which Algorithm 1 must keep in V_init), spread out in a 12 m cube.
Prints the best-of-N wall time of ``intersection_graph`` and of ``leaf_sequence`` on the
precomputed graph (nerve condition, the default, and the paper's), and of ``leaf_sequence``
computing its own graph.
"""

from __future__ import annotations

import argparse
import itertools
import platform
import time

import numpy as np
from scipy.spatial.transform import Rotation

from ccdrake.geometry import ConvexObject
from ccdrake.geometry.intersect import intersection_graph
from ccdrake.sequence import homotopy_invariants, leaf_sequence


def _box(half: np.ndarray, rotation: np.ndarray, center: np.ndarray, name: str) -> ConvexObject:
    corners = np.array(list(itertools.product(*zip(-half, half, strict=True))))
    return ConvexObject.from_points(corners @ rotation.T + center, name=name)


def _frame(x: np.ndarray, roll: float) -> np.ndarray:
    """Rotation whose first column is the unit vector x, rolled by ``roll`` about it."""
    helper = np.eye(3)[np.argmin(np.abs(x))]
    y = np.cross(x, helper)
    y /= np.linalg.norm(y)
    z = np.cross(x, y)
    c, s = np.cos(roll), np.sin(roll)
    return np.stack([x, c * y + s * z, -s * y + c * z], axis=1)


def make_scene(chains: int, per_chain: int, ring: int, seed: int) -> list[ConvexObject]:
    """Chains of boxes along random walks and one ring of boxes; neighbours overlap."""
    rng = np.random.default_rng(seed)
    objs: list[ConvexObject] = []
    for c in range(chains):
        p = rng.uniform(0, 12, 3)
        d = rng.normal(size=3)
        for k in range(per_chain):
            d = d / np.linalg.norm(d)
            # box long along the walk (half 0.3 m), 0.5 m steps: neighbours overlap by ~0.1 m
            R = _frame(d, rng.uniform(0, 2 * np.pi))
            half = np.array([0.3, rng.uniform(0.1, 0.2), rng.uniform(0.1, 0.2)])
            objs.append(_box(half, R, p, f"chain{c}_{k}"))
            p = p + 0.5 * d
            d = d + rng.normal(scale=0.25, size=3)
    centre = np.array([6.0, 6.0, 6.0])
    radius = ring * 0.3 / (2 * np.pi)
    for k in range(ring):
        th = 2 * np.pi * k / ring
        R = Rotation.from_euler("z", th).as_matrix()
        p = centre + radius * np.array([np.cos(th), np.sin(th), 0.0])
        objs.append(_box(np.array([0.1, 0.25, 0.25]), R, p, f"ring{k}"))
    return objs


def best_of(fn, repeat: int) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chains", type=int, default=4)
    ap.add_argument("--per-chain", type=int, default=40)
    ap.add_argument("--ring", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)

    objs = make_scene(args.chains, args.per_chain, args.ring, args.seed)
    t_graph, edges = best_of(lambda: intersection_graph(objs), args.repeat)
    t_alg, seq = best_of(lambda: leaf_sequence(objs, graph=edges), args.repeat)
    t_paper, paper = best_of(
        lambda: leaf_sequence(objs, graph=edges, leaf_condition="paper"), args.repeat)
    t_all, _ = best_of(lambda: leaf_sequence(objs), args.repeat)
    comps, cycles = homotopy_invariants(range(len(objs)), edges)
    print(f"host: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(
        f"scene: {len(objs)} objects, {len(edges)} intersections, {comps} components, "
        f"{cycles} independent cycles"
    )
    print(
        f"V_init keeps {len(seq.initial)} objects; {seq.n_leaf_sets} leaf sets, "
        f"largest {max((len(s) for s in seq.leaf_sets), default=0)}"
    )
    print(f"intersection_graph:            {1e3 * t_graph:8.1f} ms (best of {args.repeat})")
    print(f"paper's condition: V_init keeps {len(paper.initial)} objects; "
          f"{paper.n_leaf_sets} leaf sets")
    print(f"leaf_sequence (given graph):   {1e3 * t_alg:8.1f} ms (nerve condition)")
    print(f"leaf_sequence (given graph):   {1e3 * t_paper:8.1f} ms (paper's condition)")
    print(f"leaf_sequence (graph + Alg. 1): {1e3 * t_all:7.1f} ms")


if __name__ == "__main__":
    main()
