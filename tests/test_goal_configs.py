"""IK goal configurations for free-end goals (issue 17): the search, its planner hook, the
MoveIt-style pose goals (dish rack, MotionBenchMaker conversion, export)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

import ccdrake
from ccdrake import goals
from ccdrake.errors import ProblemError, SettingsError
from ccdrake.goal_configs import GoalConfigSettings, find_goal_configs, goal_sets
from ccdrake.scenes import (
    AttachedObject,
    Box,
    GoalRegion,
    GoalSet,
    Obstacle,
    OrientationConstraint,
    PoseGoal,
    PositionConstraint,
    RegionPrimitive,
    Scene,
    from_moveit,
)
from ccdrake.scenes.pose_goal import hand_pose, pose_goal_region, pose_goal_set, with_pose_goal
from ccdrake.validation import check_state, validate

Q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def frame(p, R=None) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = np.eye(3) if R is None else R
    X[:3, 3] = p
    return X


def angle(R1, R2) -> float:
    return math.degrees(math.acos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1)))


def slot_scene(gap: float = 0.075) -> Scene:
    """The hand pushed horizontally into a slot between two plates (its fingertips 7.5 cm
    from each), 138.6 degrees from the start's orientation (hand down at Q0)."""
    a = math.radians(30)
    d = np.array([math.sin(a), math.cos(a), 0.0])  # the approach direction (hand z)
    hx = np.array([0.0, 0.0, -1.0])
    R = np.column_stack([hx, np.cross(d, hx), d])
    tcp = np.array([0.2, 0.5, 0.4])
    X = frame(tcp - R @ [0.0, 0.0, 0.1034], R)
    obstacles = (Obstacle("table", Box((1.2, 1.6, 0.04)), frame([0.3, 0.0, -0.03])),
                 Obstacle("floor", Box((0.3, 0.3, 0.02)), frame(tcp + [0.0, 0.0, -gap])),
                 Obstacle("roof", Box((0.3, 0.3, 0.02)), frame(tcp + [0.0, 0.0, gap])))
    return Scene("franka", Q0, pose_goal_region(X), obstacles=obstacles, name="slot")


@pytest.fixture(scope="module")
def slot():
    return slot_scene()


def assert_valid_configs(scene, found):
    """Every configuration: accepted by the independent checker and inside the region."""
    assert found.found >= 1, found.message
    for q, a in zip(found.configs, found.alternatives):
        assert check_state(scene, q).valid
        assert goals.check_set(ccdrake.validation.validator_for(scene).robot,
                               scene.goal.alternatives[a], q).ok
        assert goals.satisfied(ccdrake.validation.validator_for(scene).robot, scene.goal, q).ok


# ------------------------------------------------------------------------------ the search
def test_configurations_are_valid_inside_the_region_distinct_and_ranked(slot):
    found = find_goal_configs(slot)
    assert_valid_configs(slot, found)
    assert found.found >= 2 and found.time < 10
    assert found.clearances[0] >= found.min_distance  # the wanted clearance comes first
    good = found.clearances >= found.min_distance
    d = np.round(found.distances[good], 2)
    assert np.all(np.diff(d) >= 0)  # then by joint distance from the start
    np.testing.assert_allclose(found.distances, np.linalg.norm(found.configs - Q0, axis=1))
    for i in range(found.found):
        for j in range(i):
            assert np.max(np.abs(found.configs[i] - found.configs[j])) >= 0.05


def test_unreachable_alternative_is_skipped_and_the_index_reported(slot):
    far = GoalSet(position=(PositionConstraint(
        "panda_hand", (RegionPrimitive("box", (0.01,) * 3, frame([3.0, 0.0, 0.5])),)),),
        name="out of reach")
    scene = Scene("franka", Q0, GoalRegion((far, slot.goal.alternatives[0])),
                  obstacles=slot.obstacles)
    found = find_goal_configs(scene)
    assert_valid_configs(scene, found)
    assert set(found.alternatives.tolist()) == {1}


def test_region_primitives_and_free_axes_are_met_exactly():
    """Sphere and cylinder regions, a union of two boxes (one unreachable), an orientation
    with its z axis free, an axis constraint and a joint bound: each kept configuration meets
    the set exactly (the IK uses inscribed shapes; `goals.check_set` decides)."""
    X = hand_pose(np.array([0.4, -0.2, 0.1, -2.0, 0.0, 1.9, 0.3]))
    tcp = X[:3, :3] @ [0, 0, 0.1034] + X[:3, 3]
    off = [0.0, 0.0, 0.1034]
    sets = [
        GoalSet(position=(PositionConstraint("panda_hand", (RegionPrimitive(
            "sphere", (0.01,), frame(tcp)),), off),),
            orientation=(OrientationConstraint("panda_hand", X[:3, :3], [0.05, 0.05, math.pi]),)),
        GoalSet(position=(PositionConstraint("panda_hand", (RegionPrimitive(
            "cylinder", (0.02, 0.01), frame(tcp)),), off),),
            orientation=(OrientationConstraint("panda_hand", X[:3, :3], [math.pi, 0.05, 0.05]),)),
        GoalSet(position=(PositionConstraint("panda_hand", (
            RegionPrimitive("box", (0.01,) * 3, frame([3.0, 0.0, 0.0])),
            RegionPrimitive("box", (0.01,) * 3, frame(tcp))), off),),
            orientation=(OrientationConstraint("panda_hand", X[:3, :3], [0.05, math.pi, 0.05]),),
            joints=(ccdrake.scenes.JointConstraint(0, 0.4, 0.3, 0.3),)),
        GoalSet(position=(PositionConstraint("panda_hand", (RegionPrimitive(
            "box", (0.02,) * 3, frame(tcp)),), off),),
            axes=(ccdrake.scenes.AxisConstraint("panda_hand", [0, 0, 1], [0, 0, 1], 0.05),)),
    ]
    for gs in sets:
        scene = Scene("franka", Q0, GoalRegion((gs,)))
        found = find_goal_configs(scene, settings=GoalConfigSettings(wanted=2))
        assert_valid_configs(scene, found)


def test_held_object_counts_in_the_distance_constraint():
    """A rod held across the hand, a pillar where it would be at the goal's nearest
    configuration, the rotation about the hand's z axis free: IK turns the rod away."""
    q = np.array([0.3, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    X = hand_pose(q)
    rod = AttachedObject("rod", Box((0.4, 0.02, 0.02)), "panda_hand", frame([0, 0, 0.1]),
                         touch_links=("panda_leftfinger", "panda_rightfinger"))
    tip = X[:3, :3] @ [0.2, 0.0, 0.1] + X[:3, 3]
    pillar = Obstacle("pillar", Box((0.04, 0.04, 0.04)), frame(tip))
    gs = GoalSet(position=(PositionConstraint("panda_hand", (RegionPrimitive(
        "box", (0.01,) * 3, frame(X[:3, 3])),)),),
        orientation=(OrientationConstraint("panda_hand", X[:3, :3], [0.05, 0.05, math.pi]),))
    scene = Scene("franka", Q0, GoalRegion((gs,)), obstacles=(pillar,), attached=rod)
    assert not check_state(scene, q).valid  # the rod is in the pillar at the nearest pose
    found = find_goal_configs(scene)
    assert_valid_configs(scene, found)


def test_no_configuration_gives_a_clear_message():
    X = frame([0.5, 0.0, 0.3], np.diag([1.0, -1.0, -1.0]))
    tcp = X[:3, :3] @ [0, 0, 0.1034] + X[:3, 3]
    block = Obstacle("block", Box((0.3, 0.3, 0.3)), frame(tcp))  # the region is inside it
    scene = Scene("franka", Q0, pose_goal_region(X), obstacles=(block,))
    found = find_goal_configs(scene, settings=GoalConfigSettings(max_solves=6))
    assert found.found == 0 and found.configs.shape == (0, 7)
    assert found.message.startswith("IK found no collision-free configuration reaching the goal")
    assert "collision" in found.message and "block" in found.message
    res = ccdrake.plan(scene, {"waypoints": 8, "time_limit": 3,
                               "goal_configs": {"max_solves": 6}})
    assert not res.success
    assert res.message.startswith("IK found no collision-free configuration")
    assert res.end_handling["goal_config"] is None and res.end_handling["goal_configs_found"] == 0


def test_pose_goal_target_is_seeded_inside_its_tolerances():
    X = hand_pose(np.array([0.3, -0.4, 0.2, -2.1, 0.1, 1.8, 0.5]))
    st = GoalConfigSettings()
    (gs,) = goal_sets(PoseGoal(X, frame="panda_hand"), st)
    assert gs.position[0].regions[0].dims == (0.004,) * 3
    found = find_goal_configs(Scene("franka", Q0, PoseGoal(X, frame="panda_hand")))
    assert found.found >= 1
    Y = hand_pose(found.configs[0])
    assert np.linalg.norm(Y[:3, 3] - X[:3, 3]) <= math.sqrt(3) * 0.002 + 1e-9
    assert angle(X[:3, :3], Y[:3, :3]) <= math.degrees(0.01) + 1e-6


def test_settings_are_checked():
    with pytest.raises(SettingsError, match="GoalConfigSettings.max_tries"):
        GoalConfigSettings(max_tries=0)
    with pytest.raises(SettingsError, match="goal_configs.wanted"):
        ccdrake.PlanSettings.from_dict({"goal_configs": {"wanted": "3"}})
    with pytest.raises(ProblemError, match="GoalRegion or a PoseGoal"):
        goal_sets(Q0)


# ------------------------------------------------------------------------------ the planner
def test_pose_goal_120_degrees_from_the_start_is_reached(slot):
    """Issue 17: from the start repeated the region rows never reach a pose this far away;
    from the line to an IK goal configuration the plan validates, goal region included."""
    X = slot.goal.alternatives[0].orientation[0].rotation
    assert angle(hand_pose(Q0)[:3, :3], X) >= 120.0
    res = ccdrake.plan(slot, ccdrake.PlanSettings(time_limit=60))
    assert res.success, res.summary()
    assert res.validation["goal"]["ok"]
    assert validate(slot, res.path).valid
    assert goals.satisfied(ccdrake.validation.validator_for(slot).robot, slot.goal,
                           res.path[-1]).ok
    assert res.end_handling["goal_config"] == 0 and res.end_handling["goal_configs_found"] >= 1
    assert res.timings["goal_configs"] > 0


def test_joint_goals_do_not_search(monkeypatch):
    import ccdrake.goal_configs as gc

    def boom(*a, **k):
        raise AssertionError("IK searched for a joint goal")

    monkeypatch.setattr(gc, "find_goal_configs", boom)
    res = ccdrake.plan(Scene("franka", Q0, Q0 + 0.1), ccdrake.PlanSettings(waypoints=6))
    assert res.success and "goal_config" not in res.end_handling


# ------------------------------------------------------------------------------ pose goals
def test_pose_goal_of_a_joint_goal_is_met_by_it():
    qg = np.array([0.5, -0.3, 0.2, -2.0, 0.1, 1.9, 0.6])
    scene = with_pose_goal(Scene("franka", Q0, qg, name="mbm-like"))
    (gs,) = scene.goal.alternatives
    assert gs.position[0].regions[0].dims == (0.01,) * 3
    np.testing.assert_allclose(gs.orientation[0].tolerance, 0.05)
    robot = ccdrake.validation.validator_for(scene).robot
    assert goals.satisfied(robot, scene.goal, qg).ok
    assert not goals.satisfied(robot, scene.goal, Q0).ok
    with pytest.raises(ProblemError, match="no joint goal"):
        with_pose_goal(scene)


def test_export_writes_a_pose_goal_that_reads_back(tmp_path):
    from ccdrake.scenes.moveit_export import export_moveit

    qg = np.array([0.5, -0.3, 0.2, -2.0, 0.1, 1.9, 0.6])
    scene = Scene("franka", Q0, qg, obstacles=(Obstacle("b", Box((0.1, 0.1, 0.1)),
                                                        frame([0.6, 0.4, 0.1])),))
    sp, rp = export_moveit(scene, qg, tmp_path, 2, goal="pose")
    req = yaml.safe_load(rp.read_text())
    (g,) = req["goal_constraints"]
    assert set(g) == {"position_constraints", "orientation_constraints"}
    back = from_moveit(sp, rp, safe_distance=scene.safe_distance)
    assert isinstance(back.goal, GoalRegion)
    robot = ccdrake.validation.validator_for(back).robot
    assert goals.satisfied(robot, back.goal, qg).ok
    (gs,) = back.goal.alternatives
    np.testing.assert_allclose(gs.orientation[0].rotation, hand_pose(qg)[:3, :3], atol=1e-9)
    # the joint export is unchanged: one set of zero-tolerance joint constraints
    sp, rp = export_moveit(scene, qg, tmp_path, 3)
    np.testing.assert_allclose(from_moveit(sp, rp).goal, qg, atol=1e-12)
    with pytest.raises(ProblemError, match="'joint' or 'pose'"):
        export_moveit(scene, qg, tmp_path, 4, goal="region")


def test_pose_goal_set_checks_its_input():
    with pytest.raises(ProblemError, match="4x4"):
        pose_goal_set(np.eye(3))
    with pytest.raises(ProblemError, match="box must be > 0"):
        pose_goal_set(np.eye(4), box=0.0)


def test_dish_rack_goal_kinds():
    from ccdrake.scenes.dish_rack import dish_rack_scene, reference_configuration

    placed = dish_rack_scene(1)
    pose = dish_rack_scene(1, goal="pose")
    joint = dish_rack_scene(1, goal="joint")
    q_ref = reference_configuration(placed)
    np.testing.assert_allclose(joint.goal, q_ref, atol=1e-9)
    robot = ccdrake.validation.validator_for(pose).robot
    assert goals.satisfied(robot, pose.goal, q_ref).ok
    assert not goals.satisfied(robot, pose.goal, pose.start).ok
    assert ccdrake.scenes.load("dish-rack", seed=1, goal="pose").goal.alternatives[0].name == \
        pose.goal.alternatives[0].name
    with pytest.raises(ProblemError, match="goal must be one of"):
        dish_rack_scene(1, goal="region")
