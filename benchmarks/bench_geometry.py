"""Geometry kernels (issue 2 targets): run by hand, `python benchmarks/bench_geometry.py`.

* exact SDF + gradient of 100,000 points against a 100-face polytope (target < 50 ms)
* interpolated SDF (eq. 2, exponential shaping) of the same points (target < 100 ms)
Median of 7 runs after one warm-up, in one process.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from ccdrake.geometry import ConvexObject, ExponentialShaping, interpolated_sdf
from ccdrake.result import machine_info


def timed(fn, reps=7):
    fn()
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main() -> None:
    rng = np.random.default_rng(0)
    d = rng.normal(size=(52, 3))
    poly = ConvexObject.from_points(d / np.linalg.norm(d, axis=1, keepdims=True) * 0.2)
    assert len(poly.faces) == 100, len(poly.faces)
    other = ConvexObject.from_points(rng.normal(size=(40, 3)) * 0.12 + [0.15, 0, 0])
    x = rng.uniform(-0.4, 0.4, size=(100_000, 3))
    inside = float(np.mean(poly.signed_distance(x) <= 0))
    t_sdf = timed(lambda: poly.signed_distance_and_gradient(x))
    f = ExponentialShaping(20.0)
    t_int = timed(lambda: interpolated_sdf(poly, other, 0.4, x, f))
    m = machine_info()
    print(f"machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}")
    print(f"polytope: {len(poly.faces)} triangles, {len(poly.normals)} planes; {inside:.0%} of points inside")
    print(f"SDF + gradient, 100k points: {t_sdf * 1e3:.1f} ms (target < 50 ms)")
    print(f"interpolated SDF + gradient, 100k points: {t_int * 1e3:.1f} ms (target < 100 ms)")


if __name__ == "__main__":
    main()
