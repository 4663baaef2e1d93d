"""The paper's own numbers (Tables I-III of Lee, Lee and Lee), for side-by-side tables.

Transcribed from ../shared/paper/collision_constraint_interpolation.tex. Times are
"mean +- std" seconds on the authors' hardware; ``None`` where the paper prints "-". ``ours``
maps each paper row to the method that stands for it here (None: not available here). The
paper's "BMFT" is OMPL's BFMT; its "KPIECE"/"BKPIECE" are KPIECE1/BKPIECE1; "TrajOpt" is
stood in for by ``kto``.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperRow:
    label: str
    ours: str | None
    success: int
    n: int
    total: tuple[float, float]
    success_time: tuple[float, float] | None


def _r(label, ours, s, n, tm, ts, ss=None, sd=None):
    return PaperRow(label, ours, s, n, (tm, ts), None if ss is None else (ss, sd))


TABLES = {
    "I": {
        "title": "Table I: dish placing, with and without interpolation",
        "families": ("dish-rack",),
        "timeout": 30.0,
        "rows": (
            _r("Proposed", "ccdrake", 58, 60, 3.56, 0.69, 3.95, 0.68),
            _r("Without interpolation", "no-interpolation", 23, 60, 7.06, 0.33, 7.42, 0.27),
        ),
    },
    "II": {
        "title": "Table II: dish placing against the baselines (goal from ccdrake)",
        # Either the dish-rack generator itself (`ccdrake bench dish-rack:0-19 --methods
        # ccdrake,ompl:...`: the runner gives each baseline ccdrake's validated final
        # configuration as its goal, goals.jsonl) or the found goals exported as joint-goal
        # MoveIt problems (`ccdrake export-moveit`, or `benchmarks/bench_dish_rack.py`, which
        # writes the folder dish_rack_export/).
        "families": ("dish-rack", "dish_rack_export"),
        "timeout": 30.0,
        "rows": (
            _r("Proposed", "ccdrake", 20, 20, 3.28, 0.61, 3.28, 0.61),
            _r("RRTConnect", "ompl:RRTConnect", 9, 20, 20.08, 11.18, 10.45, 10.32),
            _r("BiTRRT", None, 10, 20, 22.21, 9.91, 16.24, 11.10),
            _r("TRRT", None, 2, 20, 26.37, 9.02, 1.36, 0.00),
            _r("BiEST", None, 4, 20, 23.42, 9.91, 16.24, 11.10),
            _r("BMFT", "ompl:BFMT", 2, 20, 21.34, 7.86, 10.85, 8.33),
            _r("PRMstar", "ompl:PRMstar", 0, 20, 31.67, 0.90),
            _r("LazyPRM", None, 0, 20, 30.03, 0.00),
            _r("KPIECE", "ompl:KPIECE1", 1, 20, 22.20, 9.09, 8.48, 0.0),
            _r("BKPIECE", "ompl:BKPIECE1", 4, 20, 21.34, 7.86, 10.85, 8.33),
            _r("TrajOpt", "kto", 0, 20, 4.76, 1.27),
            _r("CHOMP", "chomp", 2, 20, 22.74, 2.58, 15.28, 0.03),
        ),
    },
    "III": {
        "title": "Table III: tool extraction against the baselines",
        "families": ("tool-extraction", "tool-extraction-hard"),
        "timeout": 50.0,
        "rows": (
            _r("Proposed", "ccdrake", 30, 30, 6.52, 0.69, 6.52, 0.69),
            _r("RRTConnect", "ompl:RRTConnect", 1, 30, 48.83, 3.54, 32.91, 0.00),
            _r("BiTRRT", None, 19, 30, 30.33, 14.23, 23.15, 12.80),
            _r("TRRT", None, 0, 30, 50.03, 0.00),
            _r("BiEST", None, 0, 30, 50.07, 0.16),
            _r("BMFT", "ompl:BFMT", 1, 30, 49.51, 4.98, 32.41, 0.00),
            _r("PRMstar", "ompl:PRMstar", 0, 30, 50.28, 0.41),
            _r("LazyPRM", None, 0, 30, 50.04, 0.01),
            _r("KPIECE", "ompl:KPIECE1", 0, 30, 50.04, 0.015),
            _r("BKPIECE", "ompl:BKPIECE1", 0, 30, 50.07, 0.14),
            _r("TrajOpt", "kto", 17, 30, 3.41, 1.09, 2.71, 0.93),
            _r("CHOMP", "chomp", 0, 30, 32.66, 11.20),
        ),
    },
}


def tables_for(family: str) -> list[str]:
    """Keys of the paper tables that compare on ``family``."""
    return [k for k, t in TABLES.items() if family in t["families"]]
