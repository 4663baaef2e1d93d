"""YAML scene format: round trips, every validation error, shipped examples, the registry."""

from __future__ import annotations

import copy
import importlib.util
import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

import ccdrake.scenes as mut
from ccdrake.errors import ProblemError
from ccdrake.scenes import yaml_io

BASE = {
    "name": "t",
    "robot": "franka",
    "start": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
    "goal": [0.5, -0.5, 0.0, -2.0, 0.0, 1.571, 0.785],
    "safe_distance": 0.005,
    "obstacles": [
        {
            "id": "table",
            "shape": {"type": "box", "size": [0.5, 0.5, 0.04]},
            "pose": {"position": [0.9, 0.0, 0.0]},
        },
        {
            "id": "post",
            "shape": {"type": "cylinder", "radius": 0.03, "length": 0.3},
            "pose": {"position": [0.9, 0.6, 0.2], "quaternion": [0, 0, 0, 1]},
        },
    ],
}



def write(tmp_path, data, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data), encoding="utf-8")
    return path


def with_change(path_keys, value):
    d = copy.deepcopy(BASE)
    node = d
    for k in path_keys[:-1]:
        node = node[k]
    if value is _DELETE:
        del node[path_keys[-1]]
    else:
        node[path_keys[-1]] = value
    return d


_DELETE = object()


def assert_names(exc, path, key, value_text):
    msg = str(exc.value)
    assert str(path.resolve()) in msg, msg
    assert f"'{key}'" in msg, msg
    assert value_text in msg, msg


# ------------------------------------------------------------------------------ round trips


def scenes_equal(a: mut.Scene, b: mut.Scene) -> None:
    assert a.robot == b.robot and a.name == b.name
    np.testing.assert_allclose(a.start, b.start, atol=0)
    if isinstance(a.goal, mut.PoseGoal):
        assert isinstance(b.goal, mut.PoseGoal)
        np.testing.assert_allclose(a.goal.pose, b.goal.pose, atol=1e-12)
        assert (a.goal.frame, a.goal.position_weight, a.goal.orientation_weight) == (
            b.goal.frame,
            b.goal.position_weight,
            b.goal.orientation_weight,
        )
    else:
        np.testing.assert_allclose(a.goal, b.goal, atol=0)
    assert [o.id for o in a.obstacles] == [o.id for o in b.obstacles]
    for oa, ob in zip(a.obstacles, b.obstacles):
        assert oa.shape == ob.shape
        np.testing.assert_allclose(oa.pose, ob.pose, atol=1e-12)
    assert (a.attached is None) == (b.attached is None)
    if a.attached is not None:
        assert (a.attached.id, a.attached.shape, a.attached.link, a.attached.touch_links) == (
            b.attached.id,
            b.attached.shape,
            b.attached.link,
            b.attached.touch_links,
        )
        np.testing.assert_allclose(a.attached.pose, b.attached.pose, atol=1e-12)
    assert (a.safe_distance, a.finger_opening, a.car_size, a.planner, a.seed) == (
        b.safe_distance,
        b.finger_opening,
        b.car_size,
        b.planner,
        b.seed,
    )


@pytest.mark.parametrize("name", ["franka_slot", "franka_wedge", "car_corridor"])
def test_round_trip_dict_json_and_file(name, tmp_path):
    scene = mut.load(name, check_states=False)
    d = mut.scene_to_dict(scene)
    back = mut.scene_from_dict(json.loads(json.dumps(d)), source="result.json")
    scenes_equal(scene, back)
    path = mut.dump(scene, tmp_path / "copy.yaml")
    again = mut.load(path, check_states=False)
    scenes_equal(scene, again)
    assert again.source == str(path.resolve())


def test_round_trip_keeps_planner_block_seed_and_absolute_mesh_path(tmp_path):
    scene = mut.load("franka_wedge", check_states=False, seed=7)
    d = mut.scene_to_dict(scene)
    mesh = next(o for o in d["obstacles"] if o["shape"]["type"] == "mesh")["shape"]["file"]
    assert mesh.startswith("/") and mesh.endswith("wedge.obj")
    d["planner"] = {"sqp": {"max_iterations": 30}, "waypoints": 24}
    moved = tmp_path / "elsewhere"
    moved.mkdir()
    path = moved / "s.yaml"
    path.write_text(yaml.safe_dump(d))
    back = mut.load(path, check_states=False)
    assert back.planner == {"sqp": {"max_iterations": 30}, "waypoints": 24}
    assert back.seed == 7
    assert back.obstacles[1].shape.path == mesh


def test_pose_forms_agree_and_match_drake_rpy():
    rpy = [0.3, -0.7, 2.1]
    X_rpy = yaml_io.parse_pose("f", "k", {"position": [1, 2, 3], "rpy": rpy})
    q = yaml_io.matrix_to_quaternion(X_rpy[:3, :3])
    X_q = yaml_io.parse_pose("f", "k", {"position": [1, 2, 3], "quaternion": q.tolist()})
    X_m = yaml_io.parse_pose("f", "k", {"matrix": X_rpy.tolist()})
    np.testing.assert_allclose(X_rpy, X_q, atol=1e-14)
    np.testing.assert_allclose(X_rpy, X_m, atol=1e-14)
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RollPitchYaw

    np.testing.assert_allclose(
        X_rpy[:3, :3], RollPitchYaw(rpy).ToRotationMatrix().matrix(), atol=1e-14
    )
    drake_q = Quaternion(w=q[3], x=q[0], y=q[1], z=q[2]).rotation()
    np.testing.assert_allclose(X_rpy[:3, :3], drake_q, atol=1e-14)


def test_quaternion_near_unit_is_normalised_and_matrix_reorthonormalised():
    X = yaml_io.parse_pose("f", "k", {"quaternion": [0, 0, 0.7071, 0.7071]})
    np.testing.assert_allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(X[:3, 0], [0, 1, 0], atol=1e-12)
    M = np.eye(4)
    M[0, 1] = 2e-4  # rounding in a hand-written matrix
    X = yaml_io.parse_pose("f", "k", {"matrix": M.tolist()})
    np.testing.assert_allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3), atol=1e-12)


def test_yaml_1_1_float_quirk_and_defaults(tmp_path):
    text = yaml.safe_dump(BASE).replace("safe_distance: 0.005", "safe_distance: 5e-3")
    assert "5e-3" in text
    scene = mut.load(write(tmp_path, text, "ok.yaml"), check_states=False)
    assert scene.safe_distance == 0.005
    assert scene.finger_opening == 0.04 and scene.attached is None
    np.testing.assert_allclose(scene.obstacles[0].pose[:3, 3], [0.9, 0, 0])


def test_scene_json_from_results_needs_no_file_and_parsing_imports_no_pydrake(tmp_path):
    path = write(tmp_path, BASE, "ok.yaml")
    code = (
        "import sys, ccdrake.scenes as S; "
        f"s = S.load({str(path)!r}, check_states=False); "
        "S.scene_from_dict(S.scene_to_dict(s)); "
        "assert 'pydrake' not in sys.modules, 'pydrake imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


# ------------------------------------------------------------------------------ error paths

ERRORS = [
    # (change, key named in the message, text of the value, extra regex)
    ((["obstacle"], []), "obstacle", "'obstacle'", r"did you mean 'obstacles'"),
    (
        (["obstacles", 0, "pose", "positon"], [0, 0, 0]),
        "obstacles[0].pose.positon",
        "'positon'",
        r"unknown key",
    ),
    (
        (["obstacles", 0, "shape", "sizes"], [1, 1, 1]),
        "obstacles[0].shape.sizes",
        "'sizes'",
        r"unknown key",
    ),
    (
        (["goal"], {"pose": {"position": [0.4, 0, 0.4]}, "weight": 3}),
        "goal.weight",
        "'weight'",
        r"unknown key",
    ),
    (
        (["start"], [0.0] * 6),
        "start",
        "[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
        r"list of 7 numbers of length 6",
    ),
    ((["goal"], [0.0, float("nan"), 0, -1, 0, 1, 0]), "goal", "nan", r"finite"),
    ((["safe_distance"], float("inf")), "safe_distance", "inf", r"finite"),
    ((["safe_distance"], -0.01), "safe_distance", "-0.01", r">= 0"),
    (
        (["obstacles", 0, "shape", "size"], [0.5, -0.5, 0.04]),
        "obstacles[0].shape.size",
        "[0.5, -0.5, 0.04]",
        r"positive",
    ),
    ((["obstacles", 1, "shape", "radius"], 0.0), "obstacles[1].shape.radius", "0.0", r"positive"),
    (
        (["obstacles", 1, "shape", "radius"], "wide"),
        "obstacles[1].shape.radius",
        "'wide'",
        r"a number",
    ),
    ((["obstacles", 1, "shape", "length"], _DELETE), "obstacles[1].shape.length", "", r"missing"),
    ((["obstacles", 1, "shape", "type"], "cone"), "obstacles[1].shape.type", "'cone'", r"one of"),
    ((["obstacles", 1, "id"], "table"), "obstacles[1].id", "'table'", r"duplicate obstacle id"),
    (
        (["obstacles", 1, "pose", "quaternion"], [0, 0, 0, 0]),
        "obstacles[1].pose.quaternion",
        "[0, 0, 0, 0]",
        r"zero norm",
    ),
    (
        (["obstacles", 1, "pose", "quaternion"], [0, 0, 1, 1]),
        "obstacles[1].pose.quaternion",
        "[0, 0, 1, 1]",
        r"not unit \(norm 1.41",
    ),
    (
        (["obstacles", 1, "pose", "quaternion"], [0, 0, 1]),
        "obstacles[1].pose.quaternion",
        "[0, 0, 1]",
        r"4 numbers",
    ),
    (
        (["obstacles", 1, "pose", "rpy"], [0, 0, 1]),
        "obstacles[1].pose.rpy",
        "[0, 0, 1]",
        r"not both",
    ),
    (
        (
            ["obstacles", 0, "pose"],
            {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]},
        ),
        "obstacles[0].pose.matrix[3]",
        "[0, 0, 1, 1]",
        r"last row",
    ),
    (
        (
            ["obstacles", 0, "pose"],
            {"matrix": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]},
        ),
        "obstacles[0].pose.matrix",
        "[[2, 0, 0, 0]",
        r"not a proper rotation",
    ),
    (
        (["obstacles", 0, "pose"], {"matrix": [[1, 0, 0, 0]], "position": [0, 0, 0]}),
        "obstacles[0].pose.matrix",
        "['matrix', 'position']",
        r"excludes",
    ),
    ((["robot"], "ur5"), "robot", "'ur5'", r"'franka' or 'car'"),
    ((["finger_opening"], 0.05), "finger_opening", "0.05", r"at most 0.04"),
    ((["planner"], [1, 2]), "planner", "[1, 2]", r"mapping"),
    ((["name"], 3), "name", "3", r"a string"),
    ((["seed"], 1.5), "seed", "1.5", r"integer"),
    ((["goal"], _DELETE), "goal", "", r"missing \(required\)"),
    ((["obstacles"], {"id": "x"}), "obstacles", "{'id': 'x'}", r"list of obstacles"),
    (
        (["attached"], {"shape": {"type": "sphere", "radius": 0.02}, "link": "panda_link9"}),
        "attached.link",
        "'panda_link9'",
        r"Franka link",
    ),
    (
        (["attached"], {"shape": {"type": "sphere", "radius": 0.02}, "links": "panda_hand"}),
        "attached.links",
        "'links'",
        r"did you mean 'link'",
    ),
    (
        (
            ["attached"],
            {"shape": {"type": "sphere", "radius": 0.02}, "touch_links": ["panda_finger"]},
        ),
        "attached.touch_links[0]",
        "'panda_finger'",
        r"Franka link",
    ),
    (
        (["attached"], {"id": "table", "shape": {"type": "sphere", "radius": 0.02}}),
        "attached.id",
        "'table'",
        r"also an obstacle id",
    ),
]


@pytest.mark.parametrize(
    "change,key,value_text,extra", ERRORS, ids=[e[1] + ":" + e[3][:12] for e in ERRORS]
)
def test_errors_name_file_key_and_value(change, key, value_text, extra, tmp_path):
    path = write(tmp_path, with_change(*change))
    with pytest.raises(ProblemError, match=extra) as exc:
        mut.load(path, check_states=False)
    assert_names(exc, path, key, value_text)


def test_mesh_errors(tmp_path):
    d = copy.deepcopy(BASE)
    d["obstacles"].append({"id": "m", "shape": {"type": "mesh", "file": "parts/missing.obj"}})
    path = write(tmp_path, d)
    with pytest.raises(
        ProblemError, match=r"mesh file not found \(looked for .*parts/missing.obj\)"
    ) as exc:
        mut.load(path, check_states=False)
    assert_names(exc, path, "obstacles[2].shape.file", "'parts/missing.obj'")
    (tmp_path / "thing.step").write_text("x")
    d["obstacles"][2]["shape"] = {"type": "mesh", "file": "thing.step"}
    path = write(tmp_path, d)
    with pytest.raises(ProblemError, match=r"mesh file type must be one of") as exc:
        mut.load(path, check_states=False)
    assert_names(exc, path, "obstacles[2].shape.file", "'thing.step'")
    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / "ok.obj").write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    )
    d["obstacles"][2]["shape"] = {"type": "mesh", "file": "parts/ok.obj", "scale": -2}
    path = write(tmp_path, d)
    with pytest.raises(ProblemError, match="positive") as exc:
        mut.load(path, check_states=False)
    assert_names(exc, path, "obstacles[2].shape.scale", "-2")
    d["obstacles"][2]["shape"]["scale"] = 2
    scene = mut.load(write(tmp_path, d), check_states=False)
    assert scene.obstacles[2].shape.path == str((tmp_path / "parts" / "ok.obj").resolve())
    assert scene.obstacles[2].shape.scale == 2.0


@pytest.mark.parametrize(
    "text,match",
    [
        ("robot: franka\nrobot: car\n", r"duplicate key 'robot'"),
        ("robot: [franka\n", r"not valid YAML"),
        ("", r"the file is empty"),
        ("- 1\n- 2\n", r"expected a mapping"),
    ],
)
def test_yaml_level_errors_name_the_file(text, match, tmp_path):
    path = write(tmp_path, text)
    with pytest.raises(ProblemError, match=match) as exc:
        mut.load(path, check_states=False)
    assert str(path) in str(exc.value)


def test_relative_mesh_without_a_file_is_rejected(tmp_path, monkeypatch):
    # The source is only a label (no such file here), so nothing to resolve the path against.
    monkeypatch.chdir(tmp_path)
    d = copy.deepcopy(BASE)
    d["obstacles"][0]["shape"] = {"type": "mesh", "file": "a.obj"}
    with pytest.raises(
        ProblemError, match=r"result.json: key 'obstacles\[0\].shape.file': a relative mesh path"
    ):
        mut.scene_from_dict(d, source="result.json")


def test_start_and_goal_outside_joint_limits(tmp_path):
    d = copy.deepcopy(BASE)
    d["start"][3] = 0.5  # joint 4 must be in [-3.0718, -0.0698]
    d["goal"][0] = -3.2
    path = write(tmp_path, d)
    with pytest.raises(ProblemError) as exc:
        mut.load(path, check_states=True)
    msg = str(exc.value)
    assert str(path.resolve()) in msg
    assert re.search(
        r"key 'start': joint 4 = 0.5 is outside its limits \[-3.0718, -0.0698\]", msg
    ), msg
    assert re.search(r"key 'goal': joint 1 = -3.2 is outside", msg), msg
    assert mut.load(path, check_states=False).start[3] == 0.5


def test_start_in_collision_names_the_bodies(tmp_path):
    d = copy.deepcopy(BASE)
    # A sphere around the hand at the start (the "ready" pose: hand TCP near (0.31, 0, 0.49)).
    d["obstacles"].append(
        {
            "id": "blob",
            "shape": {"type": "sphere", "radius": 0.05},
            "pose": {"position": [0.307, 0.0, 0.55]},
        }
    )
    path = write(tmp_path, d)
    with pytest.raises(
        ProblemError, match=r"key 'start': the configuration .* is in collision"
    ) as exc:
        mut.load(path, check_states=True)
    assert "blob" in str(exc.value)
    assert "key 'goal'" not in str(exc.value)


@pytest.mark.parametrize("name", ["franka_slot", "franka_wedge", "car_corridor"])
def test_shipped_examples_pass_the_state_checks(name):
    assert mut.state_problems(mut.load(name, check_states=False)) == []


# ------------------------------------------------------------------------------ examples, registry


def test_shipped_examples_load_and_cover_the_format():
    names = mut.example_names()
    assert {"franka_slot", "franka_wedge", "car_corridor"} <= set(names)
    scenes = {n: mut.load(n, check_states=False) for n in names}
    kinds = {o.shape.kind for s in scenes.values() for o in s.obstacles}
    assert kinds == {"box", "cylinder", "sphere", "mesh"}
    slot = scenes["franka_slot"]
    assert slot.attached.id == "rod" and slot.attached.touch_links == (
        "panda_leftfinger",
        "panda_rightfinger",
    )
    np.testing.assert_allclose(slot.attached.pose[:3, 3], [0, 0, 0.1234])
    # block_right is given as a matrix, block_left as position + quaternion
    np.testing.assert_allclose(slot.obstacles[2].pose[:3, 3], [0.62, -0.1, 0.145])
    wedge = scenes["franka_wedge"]
    assert isinstance(wedge.goal, mut.PoseGoal) and wedge.goal.frame == "panda_hand_tcp"
    np.testing.assert_allclose(wedge.goal.pose[:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    car = scenes["car_corridor"]
    assert car.robot == "car" and car.n_dof == 3 and car.car_size == (0.4, 0.2, 0.1)


def test_load_unknown_name_lists_what_is_known():
    with pytest.raises(
        ProblemError, match=r"neither an existing file nor a known scene name"
    ) as exc:
        mut.load("unknown")
    msg = str(exc.value)
    assert "'unknown'" in msg and "generators: [" in msg and "franka_slot" in msg
    with pytest.raises(ProblemError, match="neither"):
        mut.load("no/such/file.yaml")


def test_registry_calls_generator_with_seed_and_checks_it():
    seen = []

    def gen(seed):
        seen.append(seed)
        return mut.scene_from_dict(BASE, source=f"test-gen:{seed}")

    mut.register_generator("test-gen", gen)
    try:
        assert "test-gen" in mut.generator_names()
        scene = mut.load("test-gen", seed=11)
        assert seen == [11] and scene.source == "test-gen:11"
        mut.register_generator("test-gen", gen)  # same callable again: fine
        with pytest.raises(ProblemError, match=r"already registered.*replace=True"):
            mut.register_generator("test-gen", lambda seed: None)
        mut.register_generator("test-gen", lambda seed: "not a scene", replace=True)
        with pytest.raises(
            ProblemError, match=r"generator 'test-gen' must return a Scene; got str"
        ):
            mut.load("test-gen")
        with pytest.raises(ProblemError, match=r"must be callable"):
            mut.register_generator("x", 3)
    finally:
        mut.unregister_generator("test-gen")
    assert "test-gen" not in mut.generator_names()
    with pytest.raises(ProblemError, match=r"no scene generator named 'test-gen'"):
        mut.generate("test-gen")


def test_builtin_generator_names_come_from_existing_modules():
    from ccdrake.scenes import registry

    for name, module in registry.BUILTIN_MODULES.items():
        assert (name in mut.generator_names()) == (importlib.util.find_spec(module) is not None)


def test_dump_to_unwritable_place_raises(tmp_path):
    scene = mut.scene_from_dict(BASE)
    with pytest.raises(ProblemError, match="cannot write the scene file"):
        mut.dump(scene, tmp_path / "no" / "such" / "dir.yaml")


def test_matrix_to_quaternion_all_branches():
    rng = np.random.default_rng(1)
    for R in [np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1]), np.eye(3)]:
        q = yaml_io.matrix_to_quaternion(R)
        np.testing.assert_allclose(yaml_io.quaternion_to_matrix(q), R, atol=1e-14)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        R = yaml_io.quaternion_to_matrix(q)
        q2 = yaml_io.matrix_to_quaternion(R)
        assert math.isclose(abs(float(q @ q2)), 1.0, abs_tol=1e-12)


def test_the_documented_example_loads(tmp_path):
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    text = re.search(r"```yaml\n(.*?)```", doc, re.DOTALL).group(1)
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "wedge.obj").write_text((mut.data_dir() / "wedge.obj").read_text())
    scene = mut.load(write(tmp_path, text, "doc.yaml"), check_states=False)
    assert scene.name == "franka-slot" and scene.planner == {"waypoints": 40}
    assert [o.shape.kind for o in scene.obstacles] == [
        "box",
        "box",
        "box",
        "cylinder",
        "sphere",
        "mesh",
    ]
    assert scene.obstacles[-1].shape.path == str((tmp_path / "meshes" / "wedge.obj").resolve())
