"""Held-out style problems of issue 17, built here without the repository's dish-rack generator.

A round plate (a cylinder, r = 0.10 m, 12 mm thick) held by its rim in the Panda's fingers is
to stand upright between two square tines of a rack, 2-4 mm of play on each side of it, the
hand above it pointing down. The goal is a MoveIt pose goal on ``panda_hand`` (the tool-centre
point in a 1 cm box, absolute orientation tolerances of 0.05 rad); the start holds the plate
flat 14-20 cm above its goal, the hand horizontal and turned about the vertical so that it is
121 degrees from its goal orientation. Start and goal configurations come from IK against the scene
(`ccdrake.goal_configs`), so both are collision-free, and the goal configuration satisfies
the pose goal: ``problem(k, goal="joint")`` is the same problem with that joint goal.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.goal_configs import GoalConfigSettings, find_goal_configs
from ccdrake.scenes import AttachedObject, Box, Cylinder, Obstacle, Scene
from ccdrake.scenes.pose_goal import pose_goal_region

TCP = 0.1034
RADIUS, THICK, GRIP = 0.10, 0.012, 0.012
FINGERS = ("panda_leftfinger", "panda_rightfinger")
NOMINAL = np.array([0.0, -0.4, 0.0, -2.2, 0.0, 1.8, 0.785])


def _frame(R, p) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, p
    return X


def _rot(axis, a) -> np.ndarray:
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def _attached() -> AttachedObject:
    # Plate frame O: normal O-z along the hand's y (the fingers close on it), its centre
    # r - grip beyond the fingertips along the hand's z.
    R_HO = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    return AttachedObject("plate", Cylinder(RADIUS, THICK), "panda_hand",
                          _frame(R_HO, [0.0, 0.0, TCP + RADIUS - GRIP]), touch_links=FINGERS)


def _rack(rng) -> tuple[list[Obstacle], np.ndarray, np.ndarray]:
    """Obstacles, the slot centre (the plate centre at the goal) and the slot normal."""
    yaw = rng.uniform(-0.4, 0.4)
    n = np.array([math.cos(yaw), math.sin(yaw), 0.0])  # slot normal (stacking direction)
    t = np.array([-n[1], n[0], 0.0])  # along the plate's plane, horizontal
    base_c = np.array([rng.uniform(0.45, 0.58), rng.uniform(-0.12, 0.12), 0.0])
    w = rng.uniform(0.003, 0.006)  # tine side
    play = rng.uniform(0.002, 0.004)
    pitch = THICK + w + 2 * play
    lift = 0.012
    H = rng.uniform(0.5, 0.8) * RADIUS  # tine height above the base top
    R = np.column_stack([n, t, [0.0, 0.0, 1.0]])
    obs = [Obstacle("table", Box((1.2, 1.6, 0.04)), _frame(np.eye(3), [0.5, 0.0, -0.02])),
           Obstacle("base", Box((6 * pitch + 0.04, 1.6 * RADIUS + 0.04, 0.01)),
                    _frame(R, base_c + [0.0, 0.0, 0.005]))]
    for row, s in enumerate((-0.6 * RADIUS, 0.6 * RADIUS)):
        for i, k in enumerate(np.arange(-2.5, 3.0)):
            c = base_c + k * pitch * n + s * t + [0.0, 0.0, 0.01 + H / 2 - 0.0005]
            obs.append(Obstacle(f"tine_{row}_{i}", Box((w, w, H)), _frame(R, c)))
    centre = base_c + [0.0, 0.0, 0.01 + lift + RADIUS]
    return obs, centre, n


def _angle(R1, R2) -> float:
    return math.degrees(math.acos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1)))


def _start_rotation(R_goal, rng, target: float = 121.0) -> np.ndarray:
    """The plate laid flat (90 degrees about its in-plane horizontal axis, either way) and
    turned about the vertical until the hand is ``target`` degrees from its goal orientation
    (the smallest such turn, to a random side)."""
    flip = 1.0 if rng.uniform() < 0.5 else -1.0
    R_flat = _rot(R_goal[:, 0], flip * math.pi / 2) @ R_goal
    side = 1.0 if rng.uniform() < 0.5 else -1.0
    psi = np.linspace(0.0, math.pi, 3601) * side
    ang = np.array([_angle(R_goal, _rot([0, 0, 1.0], p) @ R_flat) for p in psi])
    i = int(np.argmax(ang >= target))
    return _rot([0, 0, 1.0], psi[i]) @ R_flat


@cache
def _build(k: int):
    """(scene with the pose goal, goal configuration, attempts) of problem k."""
    st = GoalConfigSettings(max_solves=48, wanted=1, time_limit=10.0)
    for attempt in range(40):
        rng = np.random.default_rng([17, k, attempt])
        obs, centre, n = _rack(rng)
        hz = np.array([0.0, 0.0, -1.0])
        hy = n
        R_goal = np.column_stack([np.cross(hy, hz), hy, hz])
        tcp = centre + (RADIUS - GRIP) * np.array([0.0, 0.0, 1.0])
        X_goal = _frame(R_goal, tcp - TCP * hz)
        R_start = _start_rotation(R_goal, rng)
        towards = -np.array([centre[0], centre[1], 0.0]) / np.hypot(centre[0], centre[1])
        c_start = centre + rng.uniform(0.0, 0.08) * towards + [0.0, 0.0, rng.uniform(0.14, 0.2)]
        tcp_s = c_start - (RADIUS - GRIP) * R_start[:, 2]
        X_start = _frame(R_start, tcp_s - TCP * R_start[:, 2])
        base = {"robot": "franka", "obstacles": tuple(obs), "attached": _attached(),
                "finger_opening": THICK / 2, "safe_distance": 0.001, "name": f"heldout-dish/{k}",
                "source": "benchmarks/heldout_dish.py"}
        tight = {"box": 0.0005, "tolerance": 0.002}
        s0 = find_goal_configs(Scene(start=NOMINAL, goal=pose_goal_region(X_start, **tight),
                                     **base), settings=st)
        if not s0.found:
            continue
        start = s0.configs[0]
        g = find_goal_configs(Scene(start=start, goal=pose_goal_region(X_goal, **tight), **base),
                              settings=st)
        if not g.found:
            continue
        scene = Scene(start=start, goal=pose_goal_region(X_goal, name="held-out pose goal"),
                      **base)
        return scene, g.configs[0], attempt
    raise ProblemError(f"held-out dish problem {k}: no valid start and goal in 40 draws")


def problem(k: int, goal: str = "pose") -> Scene:
    """Held-out problem k (0, 1, ...): ``goal="pose"`` (the MoveIt pose goal) or ``"joint"``
    (the goal configuration found by IK, which satisfies the pose goal)."""
    import dataclasses

    scene, q_goal, _ = _build(int(k))
    if goal == "joint":
        return dataclasses.replace(scene, goal=q_goal)
    if goal != "pose":
        raise ProblemError(f"held-out dish: goal must be 'pose' or 'joint'; got {goal!r}")
    return scene


def start_goal_angle(scene: Scene) -> float:
    """Degrees between the hand's orientation at the start and the pose goal's."""
    from ccdrake.scenes.pose_goal import hand_pose

    return _angle(hand_pose(scene.start)[:3, :3], scene.goal.alternatives[0].orientation[0].rotation)
