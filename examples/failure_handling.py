"""Raise or return: misuse raises a CcdrakeError, outcomes come back as a status.

    python examples/failure_handling.py
"""

from __future__ import annotations

import dataclasses

import numpy as np

import ccdrake
from ccdrake.errors import CcdrakeError, SettingsError
from ccdrake.planner import PlanSettings


def main() -> int:
    # 1. Misuse: an unknown setting raises, and says what it expected.
    try:
        PlanSettings.from_dict({"waypoint": 40})
    except SettingsError as exc:
        print("SettingsError:", exc)

    # 2. Misuse: a scene file that does not exist raises ProblemError, naming it.
    try:
        ccdrake.load_scene("no/such/scene.yaml")
    except CcdrakeError as exc:
        print(type(exc).__name__ + ":", str(exc).splitlines()[0])

    # 3. An outcome: a start in collision is a status, not an exception.
    scene = ccdrake.load_scene("car_gap")
    bad = dataclasses.replace(scene, start=np.array([1.0, 0.3, 0.0]))  # inside a wall
    result = ccdrake.plan(bad)
    print("status:", result.status.value, "| success:", result.success, "|", result.message)

    # 4. An outcome: the ablation may fail where the continuation succeeds; check the status.
    ablation = ccdrake.plan(scene, PlanSettings(interpolation=False))
    print("no interpolation:", ablation.summary())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
