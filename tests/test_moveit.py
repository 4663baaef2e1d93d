"""MoveIt PlanningScene + MotionPlanRequest loader, and the MotionBenchMaker problems."""

from __future__ import annotations

import copy
import os
from pathlib import Path

import numpy as np
import pytest
import yaml

from ccdrake import scenes
from ccdrake.errors import ProblemError
from ccdrake.scenes import moveit as mut
from ccdrake.scenes.yaml_io import make_pose, matrix_to_quaternion, rpy_to_matrix

START = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
GOAL = [0.45, 0.2, 0.19, -1.9, -0.38, 2.3, -0.19]


def mbm_dir() -> Path | None:
    """$CCDRAKE_MBM_DIR, else ../shared/benchmarks/motionbenchmaker/panda beside the repo."""
    env = os.environ.get("CCDRAKE_MBM_DIR")
    if env:
        return Path(env)
    p = (
        Path(__file__).resolve().parents[1].parent
        / "shared"
        / "benchmarks"
        / "motionbenchmaker"
        / "panda"
    )
    return p if p.is_dir() else None


MBM = mbm_dir()
needs_mbm = pytest.mark.skipif(
    MBM is None or not MBM.is_dir(), reason="MotionBenchMaker data not found"
)


def planning_scene(objects=(), attached=(), base=None):
    msg = {
        "name": "",
        "robot_model_name": "panda",
        "robot_state": {
            "joint_state": {
                "name": list(mut.ARM_JOINTS + mut.FINGER_JOINTS),
                "position": [0.0] * 9,
            },
            "multi_dof_joint_state": {
                "joint_names": ["virtual_joint"],
                "transforms": [base or {"translation": [0, 0, 0], "rotation": [0, 0, 0, 1]}],
            },
            "attached_collision_objects": list(attached),
        },
        "fixed_frame_transforms": [
            {
                "child_frame_id": "world",
                "transform": {"translation": [0, 0, 0], "rotation": [0, 0, 0, 1]},
            }
        ],
        "world": {"collision_objects": list(objects)},
    }
    return msg


def box_object(
    oid="wall", dims=(0.1, 0.5, 0.6), position=(0.6, 0.0, 0.3), orientation=(0, 0, 0, 1), **extra
):
    obj = {
        "id": oid,
        "header": {"frame_id": "world"},
        "primitives": [{"type": "box", "dimensions": list(dims)}],
        "primitive_poses": [{"position": list(position), "orientation": list(orientation)}],
    }
    obj.update(extra)
    return obj


def request(start=START, goal=GOAL, finger=0.065, attached=()):
    return {
        "group_name": "panda_arm",
        "start_state": {
            "joint_state": {
                "name": list(mut.ARM_JOINTS + mut.FINGER_JOINTS),
                "position": list(start) + [finger, finger],
            },
            "attached_collision_objects": list(attached),
        },
        "goal_constraints": [
            {
                "joint_constraints": [
                    {"joint_name": j, "position": g} for j, g in zip(mut.ARM_JOINTS, goal)
                ]
            }
        ],
    }


def write_pair(tmp_path, scene_msg, request_msg, stem="0001"):
    s, r = tmp_path / f"scene{stem}.yaml", tmp_path / f"request{stem}.yaml"
    s.write_text(yaml.safe_dump(scene_msg))
    r.write_text(yaml.safe_dump(request_msg))
    return s, r


# ------------------------------------------------------------------------------ basics


def test_primitives_poses_and_start_goal(tmp_path):
    yaw = 0.4
    q = matrix_to_quaternion(rpy_to_matrix([0, 0, yaw]))
    cyl = {
        "id": "can",
        "header": {"frame_id": ""},
        "primitives": [
            {"type": "cylinder", "dimensions": [0.14, 0.03]},
            {"type": 2, "dimensions": [0.05]},
        ],
        "primitive_poses": [
            {"position": [0.5, 0.3, 0.1], "orientation": q.tolist()},
            {
                "position": {"x": 0.1, "y": 0.0, "z": 0.0},
                "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
            },
        ],
        "pose": {"position": [0.0, 0.0, 0.2], "orientation": [0, 0, 0, 1]},
    }
    s, r = write_pair(tmp_path, planning_scene([box_object(), cyl]), request())
    scene = mut.from_moveit(s, r)
    assert [o.id for o in scene.obstacles] == ["wall", "can/0", "can/1"]
    wall, can, ball = scene.obstacles
    assert wall.shape == scenes.Box((0.1, 0.5, 0.6))
    assert can.shape == scenes.Cylinder(radius=0.03, length=0.14)  # [height, radius]
    assert ball.shape == scenes.Sphere(radius=0.05)
    np.testing.assert_allclose(can.pose[:3, 3], [0.5, 0.3, 0.3])  # object pose composed
    np.testing.assert_allclose(can.pose[:3, :3], rpy_to_matrix([0, 0, yaw]), atol=1e-12)
    np.testing.assert_allclose(ball.pose[:3, 3], [0.1, 0.0, 0.2])
    np.testing.assert_allclose(scene.start, START)
    np.testing.assert_allclose(scene.goal, GOAL)
    assert scene.finger_opening == 0.04  # 0.065 clamped to the Panda's finger range
    assert scene.name == f"{tmp_path.name}/scene0001" and scene.source == str(s.resolve())


def test_base_offset_moves_world_objects_into_the_base_frame(tmp_path):
    base = {"translation": [1.0, 0.0, 0.5], "rotation": [0, 0, 0, 1]}
    s, r = write_pair(
        tmp_path, planning_scene([box_object(position=(1.6, 0.0, 0.8))], base=base), request()
    )
    np.testing.assert_allclose(mut.from_moveit(s, r).obstacles[0].pose[:3, 3], [0.6, 0.0, 0.3])


def test_inline_mesh_is_cached_by_content(tmp_path):
    mesh = {
        "vertices": [[0, 0, 0], {"x": 0.1, "y": 0, "z": 0}, [0, 0.1, 0], [0, 0, 0.1]],
        "triangles": [{"vertex_indices": [0, 2, 1]}, [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    }
    obj = {
        "id": "tet",
        "header": {"frame_id": "world"},
        "meshes": [mesh],
        "mesh_poses": [{"position": [0.5, 0, 0], "orientation": [0, 0, 0, 1]}],
    }
    cache = tmp_path / "cache"
    s, r = write_pair(tmp_path, planning_scene([obj]), request())
    a = mut.from_moveit(s, r, mesh_cache=cache)
    b = mut.from_moveit(s, r, mesh_cache=cache)
    path = Path(a.obstacles[0].shape.path)
    assert path.parent == cache.resolve() and path.suffix == ".obj"
    assert b.obstacles[0].shape.path == str(path) and len(list(cache.glob("*.obj"))) == 1
    import trimesh

    m = trimesh.load(path, force="mesh")
    assert m.vertices.shape == (4, 3) and m.faces.shape == (4, 3)
    np.testing.assert_allclose(m.vertices.max(axis=0), [0.1, 0.1, 0.1])
    mesh2 = copy.deepcopy(mesh)
    mesh2["vertices"][3] = [0, 0, 0.2]
    obj["meshes"] = [mesh2]
    s, r = write_pair(tmp_path, planning_scene([obj]), request())
    assert mut.from_moveit(s, r, mesh_cache=cache).obstacles[0].shape.path != str(path)


def test_pose_goal_from_position_and_orientation_constraints(tmp_path):
    req = request()
    R = rpy_to_matrix([np.pi, 0, 0.3])
    req["goal_constraints"] = [
        {
            "position_constraints": [
                {
                    "link_name": "panda_hand",
                    "header": {"frame_id": "world"},
                    "target_point_offset": {"x": 0, "y": 0, "z": 0.1},
                    "constraint_region": {
                        "primitives": [{"type": "sphere", "dimensions": [0.01]}],
                        "primitive_poses": [
                            {"position": [0.4, 0.1, 0.3], "orientation": [0, 0, 0, 1]}
                        ],
                    },
                }
            ],
            "orientation_constraints": [
                {
                    "link_name": "panda_hand",
                    "header": {"frame_id": "world"},
                    "orientation": matrix_to_quaternion(R).tolist(),
                    "absolute_x_axis_tolerance": 0.05,
                    "absolute_y_axis_tolerance": 0.06,
                    "absolute_z_axis_tolerance": 3.2,
                }
            ],
        }
    ]
    s, r = write_pair(tmp_path, planning_scene(), req)
    goal = mut.from_moveit(s, r).goal
    assert isinstance(goal, scenes.GoalRegion) and len(goal.alternatives) == 1
    (pc,), (oc,) = goal.alternatives[0].position, goal.alternatives[0].orientation
    assert pc.link == oc.link == "panda_hand"
    np.testing.assert_allclose(pc.offset, [0, 0, 0.1])
    assert pc.regions[0].kind == "sphere" and pc.regions[0].dims == (0.01,)
    np.testing.assert_allclose(pc.regions[0].pose[:3, 3], [0.4, 0.1, 0.3], atol=1e-12)
    np.testing.assert_allclose(oc.rotation, R, atol=1e-12)
    np.testing.assert_allclose(oc.tolerance, [0.05, 0.06, 3.2])
    assert oc.parameterization == "xyz_euler"


def test_partial_joint_constraints_and_alternatives_become_a_goal_region(tmp_path):
    req = request()
    jc = req["goal_constraints"][0]["joint_constraints"]
    req["goal_constraints"] = [
        {"joint_constraints": [dict(jc[0], tolerance_above=0.1, tolerance_below=0.2)]},
        {"joint_constraints": jc},
    ]
    s, r = write_pair(tmp_path, planning_scene(), req)
    goal = mut.from_moveit(s, r).goal
    assert isinstance(goal, scenes.GoalRegion) and len(goal.alternatives) == 2
    (j,) = goal.alternatives[0].joints
    assert (j.index, j.above, j.below) == (0, 0.1, 0.2)
    assert len(goal.alternatives[1].joints) == 7


# ------------------------------------------------------------------------------ attached objects


def attached_box(frame, pose, link="panda_hand"):
    return {
        "link_name": link,
        "touch_links": ["panda_leftfinger", "panda_rightfinger"],
        "object": {
            "id": "tool",
            "header": {"frame_id": frame},
            "primitives": [{"type": "box", "dimensions": [0.04, 0.04, 0.2]}],
            "primitive_poses": [
                {
                    "position": pose[:3, 3].tolist(),
                    "orientation": matrix_to_quaternion(pose[:3, :3]).tolist(),
                }
            ],
        },
    }


def test_attached_box_in_link_frame_and_in_world_frame_agree(tmp_path):
    X_LO = make_pose(rpy_to_matrix([0.0, 0.2, 0.5]), np.array([0.0, 0.01, 0.15]))
    s, r = write_pair(
        tmp_path,
        planning_scene([box_object()], attached=[attached_box("panda_hand", X_LO)]),
        request(),
    )
    in_link = mut.from_moveit(s, r)
    a = in_link.attached
    assert (a.id, a.link, a.touch_links) == (
        "tool",
        "panda_hand",
        ("panda_leftfinger", "panda_rightfinger"),
    )
    assert a.shape == scenes.Box((0.04, 0.04, 0.2))
    np.testing.assert_allclose(a.pose, X_LO, atol=1e-12)

    # Same object given in the world frame at the start state, attached through the request.
    X_WL = mut.franka_link_poses(np.array(START), 0.04)["panda_hand"]
    s2, r2 = write_pair(
        tmp_path,
        planning_scene([box_object()]),
        request(attached=[attached_box("world", X_WL @ X_LO)]),
        stem="0002",
    )
    np.testing.assert_allclose(mut.from_moveit(s2, r2).attached.pose, X_LO, atol=1e-12)

    # ... or in another link's frame.
    X_L8 = mut.franka_link_poses(np.array(START), 0.04)["panda_link8"]
    s3, r3 = write_pair(
        tmp_path,
        planning_scene([box_object()]),
        request(attached=[attached_box("panda_link8", np.linalg.inv(X_L8) @ X_WL @ X_LO)]),
        stem="0003",
    )
    np.testing.assert_allclose(mut.from_moveit(s3, r3).attached.pose, X_LO, atol=1e-12)

    # The scene round-trips through the YAML format with its attached object.
    back = scenes.scene_from_dict(scenes.scene_to_dict(in_link), source="x")
    np.testing.assert_allclose(back.attached.pose, X_LO, atol=1e-12)


def test_numpy_forward_kinematics_matches_the_robot_model():
    from ccdrake.robots import build_robot

    scene = scenes.Scene(robot="franka", start=START, goal=GOAL, finger_opening=0.03)
    robot = build_robot(scene)
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(robot.lower, robot.upper)
        poses = mut.franka_link_poses(q, 0.03)
        for link in (
            "panda_link3",
            "panda_link7",
            "panda_hand",
            "panda_hand_tcp",
            "panda_leftfinger",
            "panda_rightfinger",
        ):
            np.testing.assert_allclose(
                poses[link], robot.frame_pose(q, link), atol=1e-12, err_msg=link
            )


def test_forward_kinematics_at_zero_matches_the_published_geometry():
    """At q = 0 the Panda stands straight: link 4 at (0.0825, 0, 0.649), the flange (link 8) at
    (0.088, 0, 0.926) and the TCP 0.1034 m below it, z pointing down (Franka's DH table)."""
    poses = mut.franka_link_poses(np.zeros(7), 0.04)
    np.testing.assert_allclose(poses["panda_link4"][:3, 3], [0.0825, 0, 0.649], atol=1e-12)
    np.testing.assert_allclose(poses["panda_link8"][:3, 3], [0.088, 0, 0.926], atol=1e-12)
    np.testing.assert_allclose(poses["panda_hand_tcp"][:3, 3], [0.088, 0, 0.8226], atol=1e-12)
    np.testing.assert_allclose(poses["panda_hand_tcp"][:3, 2], [0, 0, -1], atol=1e-12)


# ------------------------------------------------------------------------------ errors


def _edit_scene(fn):
    msg = planning_scene([box_object()])
    fn(msg)
    return msg, request()


def _edit_request(fn):
    req = request()
    fn(req)
    return planning_scene([box_object()]), req


def _set(path, value):
    def f(msg):
        node = msg
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value

    return f


ERRORS = [
    (
        "scene",
        _edit_scene(_set(["world", "collision_objects", 0, "primitives", 0, "type"], "cone")),
        "world.collision_objects[0].primitives[0].type",
        "'cone'",
        "supported primitive types",
    ),
    (
        "scene",
        _edit_scene(
            _set(["world", "collision_objects", 0, "primitives", 0, "dimensions"], [0.1, 0.2])
        ),
        "world.collision_objects[0].primitives[0].dimensions",
        "[0.1, 0.2]",
        r"needs 3 dimensions \[x, y, z\]",
    ),
    (
        "scene",
        _edit_scene(
            _set(["world", "collision_objects", 0, "primitives", 0, "dimensions"], [0.1, -0.2, 0.3])
        ),
        "world.collision_objects[0].primitives[0].dimensions",
        "[0.1, -0.2, 0.3]",
        "positive",
    ),
    (
        "scene",
        _edit_scene(
            _set(
                ["world", "collision_objects", 0, "primitive_poses", 0, "orientation"], [0, 0, 0, 0]
            )
        ),
        "world.collision_objects[0].primitive_poses[0].orientation",
        "[0, 0, 0, 0]",
        "zero norm",
    ),
    (
        "scene",
        _edit_scene(
            _set(
                ["world", "collision_objects", 0, "primitive_poses", 0, "position"],
                [0, float("nan"), 0],
            )
        ),
        "world.collision_objects[0].primitive_poses[0].position",
        "nan",
        "finite",
    ),
    (
        "scene",
        _edit_scene(_set(["world", "collision_objects", 0, "primitive_poses"], [])),
        "world.collision_objects[0].primitive_poses",
        "'0 poses'",
        "one pose per entry",
    ),
    (
        "scene",
        _edit_scene(_set(["world", "collision_objects", 0, "operation"], 1)),
        "world.collision_objects[0].operation",
        "1",
        "only ADD",
    ),
    (
        "scene",
        _edit_scene(_set(["world", "collision_objects", 0, "header", "frame_id"], "camera")),
        "world.collision_objects[0].header.frame_id",
        "'camera'",
        "unknown frame",
    ),
    (
        "scene",
        _edit_scene(lambda m: m["world"]["collision_objects"].append(box_object())),
        "world.collision_objects[1].id",
        "'wall'",
        "duplicate object id",
    ),
    (
        "scene",
        _edit_scene(_set(["robot_model_name"], "ur5")),
        "robot_model_name",
        "'ur5'",
        "Franka Panda",
    ),
    (
        "scene",
        _edit_scene(_set(["world", "octomap"], {"octomap": {"data": [1, 2]}})),
        "world.octomap",
        "octomap",
        "not supported",
    ),
    (
        "request",
        _edit_request(_set(["goal_constraints", 0, "joint_constraints", 2, "joint_name"], "elbow")),
        "goal_constraints[0].joint_constraints[2].joint_name",
        "'elbow'",
        "Panda joint",
    ),
    (
        "request",
        _edit_request(_set(["goal_constraints"], [])),
        "goal_constraints",
        "",
        "missing or empty",
    ),
    (
        "request",
        _edit_request(_set(["start_state", "joint_state", "position"], [0.0] * 8)),
        "start_state.joint_state.position",
        "[0.0, 0.0",
        "one position per name",
    ),
    (
        "request",
        _edit_request(_set(["start_state", "joint_state", "name", 0], "shoulder")),
        "start_state.joint_state.name[0]",
        "'shoulder'",
        "Panda joint",
    ),
    (
        "request",
        _edit_request(_set(["group_name"], "left_arm")),
        "group_name",
        "'left_arm'",
        "panda_arm",
    ),
    (
        "request",
        _edit_request(
            _set(["start_state", "attached_collision_objects"], [attached_box("", np.eye(4))])
        ),
        "start_state.attached_collision_objects[0].object.header.frame_id",
        "''",
        "unambiguous",
    ),
    (
        "request",
        _edit_request(
            _set(
                ["start_state", "attached_collision_objects"],
                [attached_box("world", np.eye(4), link="gripper")],
            )
        ),
        "start_state.attached_collision_objects[0].link_name",
        "'gripper'",
        "Franka link",
    ),
]


@pytest.mark.parametrize(
    "which,msgs,key,value_text,match", ERRORS, ids=[e[2] + ":" + e[4][:10] for e in ERRORS]
)
def test_errors_name_file_key_and_value(which, msgs, key, value_text, match, tmp_path):
    s, r = write_pair(tmp_path, *msgs)
    with pytest.raises(ProblemError, match=match) as exc:
        mut.from_moveit(s, r)
    msg = str(exc.value)
    assert str(s if which == "scene" else r) in msg, msg
    assert f"'{key}'" in msg, msg
    assert value_text in msg, msg


def test_two_attached_objects_are_rejected(tmp_path):
    other = attached_box("panda_hand", np.eye(4))
    other["object"]["id"] = "second"
    s, r = write_pair(
        tmp_path,
        planning_scene(attached=[attached_box("panda_hand", np.eye(4))]),
        request(attached=[other]),
    )
    with pytest.raises(ProblemError, match=r"one attached object; got \['second', 'tool'\]"):
        mut.from_moveit(s, r)


# ------------------------------------------------------------------------------ MotionBenchMaker


@needs_mbm
def test_all_motionbenchmaker_problems_load():
    problems = mut.load_motionbenchmaker(MBM)
    assert len(problems) == 60
    families = sorted({n.split("/")[0] for n, _ in problems})
    assert families == ["bookshelf_thin_panda", "box_panda", "table_under_pick_panda"]
    for name, scene in problems:
        assert scene.robot == "franka" and scene.obstacles and scene.name == name
        assert scene.start.shape == (7,) and scene.goal.shape == (7,)
    name, box1 = next(p for p in problems if p[0] == "box_panda/0001")
    can = next(o for o in box1.obstacles if o.id == "Can1")
    assert can.shape == scenes.Cylinder(radius=0.03, length=0.14)
    np.testing.assert_allclose(
        can.pose[:3, 3], [0.5408380884576693, 0.3580155146897772, -0.3762264457751537]
    )
    np.testing.assert_allclose(box1.goal[:2], [0.4534448383669427, 1.7628])
    assert len(mut.load_motionbenchmaker(MBM, family="box")) == 20
    with pytest.raises(ProblemError, match=r"no MotionBenchMaker family 'shelf'; families: \["):
        mut.load_motionbenchmaker(MBM, family="shelf")


def test_load_motionbenchmaker_requires_request_files(tmp_path):
    fam = tmp_path / "box_panda"
    fam.mkdir()
    _, r = write_pair(fam, planning_scene([box_object()]), request(), stem="0003")
    r.unlink()
    with pytest.raises(ProblemError, match=r"scene0003.yaml: no matching request0003.yaml"):
        mut.load_motionbenchmaker(tmp_path)
    with pytest.raises(ProblemError, match="folder not found"):
        mut.load_motionbenchmaker(tmp_path / "nope")


def _validator_counts(problems):
    starts = goals = 0
    rejected = []
    for name, scene in problems:
        bad = scenes.state_problems(scene)
        starts += not any("key 'start'" in b for b in bad)
        goals += not any("key 'goal'" in b for b in bad)
        rejected += [f"{name}: {b}" for b in bad]
    return starts, goals, rejected


@needs_mbm
def test_validator_accepts_motionbenchmaker_states():
    """Counts the MBM starts and goals our validator accepts (README: report, do not drop)."""
    import dataclasses

    problems = mut.load_motionbenchmaker(MBM)
    starts, goals, rejected = _validator_counts(problems)
    print(f"validator accepts {starts}/{len(problems)} starts and {goals}/{len(problems)} goals")
    for line in rejected:
        print("  rejected:", line)
    assert all(("key 'start'" in r) != ("key 'goal'" in r) for r in rejected), rejected
    assert 0 <= starts <= len(problems) and 0 <= goals <= len(problems)
    # The machinery does reject: a start with the hand inside a sphere is reported, by name.
    _, scene = problems[0]
    big = scenes.Obstacle(
        id="engulf", shape=scenes.Sphere(0.1), pose=mut.franka_link_poses(scene.start)["panda_hand"]
    )
    bad = scenes.state_problems(dataclasses.replace(scene, obstacles=scene.obstacles + (big,)))
    assert any("key 'start'" in b and "engulf" in b and "depth" in b for b in bad), bad
