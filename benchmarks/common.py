"""Shared by the benchmark scripts."""

from __future__ import annotations

import statistics
import time


def timed(fn, reps: int = 9) -> float:
    """Median wall time of ``fn()`` over ``reps`` runs after one warm-up, seconds."""
    fn()
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)
