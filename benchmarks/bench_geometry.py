"""Geometry kernels (issue 2 targets): run by hand, `python benchmarks/bench_geometry.py`.

* exact SDF + gradient of 100,000 points against a 100-face polytope (target < 50 ms)
* interpolated SDF (eq. 2, exponential shaping) of the same points (target < 100 ms)
* batched GJK, 600 separated pairs of a 152-vertex hull against a box (the collision query's
  typical batch; no fixed target, see `bench_collision.py` for the query as a whole)
Median of 7 runs after one warm-up, in one process. Compare before/after in one machine state:
the machine is shared, absolute figures drift.
"""

from __future__ import annotations


import numpy as np

from ccdrake.geometry import ConvexObject, ExponentialShaping, interpolated_sdf
from ccdrake.geometry.distance import gjk_distance
from ccdrake.result import machine_info

from common import timed as _timed


def timed_(fn):
    return _timed(fn, 7)




def main() -> None:
    rng = np.random.default_rng(0)
    d = rng.normal(size=(52, 3))
    poly = ConvexObject.from_points(d / np.linalg.norm(d, axis=1, keepdims=True) * 0.2)
    assert len(poly.faces) == 100, len(poly.faces)
    other = ConvexObject.from_points(rng.normal(size=(40, 3)) * 0.12 + [0.15, 0, 0])
    x = rng.uniform(-0.4, 0.4, size=(100_000, 3))
    inside = float(np.mean(poly.signed_distance(x) <= 0))
    t_sdf = timed_(lambda: poly.signed_distance_and_gradient(x))
    f = ExponentialShaping(20.0)
    t_int = timed_(lambda: interpolated_sdf(poly, other, 0.4, x, f))
    hull = rng.normal(size=(152, 3)) * [0.05, 0.05, 0.12]
    box = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * 0.05
    va = np.broadcast_to(hull, (600, 152, 3)).copy()
    vb = box[None] + (rng.normal(size=(600, 1, 3)) * 0.3 + [0.4, 0, 0])
    res, inter = gjk_distance(va, vb)
    t_gjk = timed_(lambda: gjk_distance(va, vb))
    m = machine_info()
    print(f"machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}")
    print(f"polytope: {len(poly.faces)} triangles, {len(poly.normals)} planes; {inside:.0%} of points inside")
    print(f"SDF + gradient, 100k points: {t_sdf * 1e3:.1f} ms (target < 50 ms)")
    print(f"interpolated SDF + gradient, 100k points: {t_int * 1e3:.1f} ms (target < 100 ms)")
    print(f"GJK, 600 pairs (152 vs 8 vertices, {int(inter.sum())} overlapping): {t_gjk * 1e3:.1f} ms, "
          f"{res.iterations.mean():.1f} iterations on average")


if __name__ == "__main__":
    main()
