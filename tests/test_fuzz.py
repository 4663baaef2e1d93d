"""Property-based fuzzing of every loader: scene YAML, MoveIt scene and request, result JSON,
planner settings (mappings, files and ``--set`` overrides).

Each case starts from a valid input and applies 1-3 mutations (delete a key or an item, replace
a value by a wrong type, NaN, inf, a huge or negative number, a wrong-length list, add an unknown
key, wrap a value in a list) or truncates the written file. The loader must then either accept
it, and what it returns must be sound (finite, round-trips), or raise a CcdrakeError whose
message names the file and a key; any other exception fails the test.

The default run takes a fast slice (``FAST`` examples per loader); ``pytest -m slow`` runs the
long corpus (``SLOW`` examples per loader and seed, ``$CCDRAKE_FUZZ_EXAMPLES``, default 1000). Each test counts its cases in ``CORPUS``; the counts
are printed at the end of the module (``-s`` shows them).
"""

from __future__ import annotations

import copy
import json
import math
import os
import re
import shutil
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ccdrake import scenes
from ccdrake.errors import CcdrakeError, SettingsError
from ccdrake.planner import PlanSettings
from ccdrake.result import Result
from ccdrake.scenes import moveit

FAST = 25  # examples per loader (and per seed) in the default run
SLOW = int(os.environ.get("CCDRAKE_FUZZ_EXAMPLES", "1000"))  # ... under -m slow
CORPUS: Counter = Counter()
DATA = scenes.data_dir()
MBM = Path(__file__).resolve().parents[1].parent / "shared" / "benchmarks" / "motionbenchmaker"

_NAN, _INF = float("nan"), float("inf")
REPLACEMENTS = [
    None, True, False, 0, -1, 1, 3, 2.5, -0.5, 1e-300, -1e308, 1e308, 10**40, -(10**40),
    _NAN, _INF, -_INF, "", "many", "off", "abc", "0.1", [], [0], [1, 2], [1.0, 2.0, 3.0],
    [0, 0, 0, 0, 0, 0, 0, 0], [[1, 2], [3]], {}, {"x": 1}, {"position": [0, 0]},
]


def _fuzz_settings(n: int):
    return settings(max_examples=n, deadline=None, derandomize=n <= FAST,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow, HealthCheck.data_too_large])


def _nodes(doc, prefix=()):
    """Every (path, node) of a nested dict/list document, root first."""
    yield prefix, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _nodes(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _nodes(v, prefix + (i,))


def _parent(doc, path):
    node = doc
    for p in path[:-1]:
        node = node[p]
    return node


@st.composite
def mutated(draw, seed):
    """(document, touched key names, truncate-at fraction or None)."""
    doc = copy.deepcopy(seed)
    touched: list[str] = []
    for _ in range(draw(st.integers(1, 3))):
        paths = [p for p, _ in _nodes(doc)]
        path = paths[draw(st.integers(0, len(paths) - 1))]
        op = draw(st.sampled_from(["replace", "replace", "replace", "delete", "shorten",
                                   "lengthen", "unknown_key", "wrap", "stringify"]))
        touched += [str(p) for p in path if isinstance(p, str)]
        node = _parent(doc, path)[path[-1]] if path else doc
        if op == "replace" and path:
            value = draw(st.one_of(st.sampled_from(REPLACEMENTS).map(copy.deepcopy),
                                   st.floats(allow_nan=True, allow_infinity=True),
                                   st.integers(-(10**12), 10**12),
                                   st.text(max_size=8)))
            _parent(doc, path)[path[-1]] = value
        elif op == "delete" and path:
            del _parent(doc, path)[path[-1]]
        elif op == "shorten" and isinstance(node, list) and node:
            node.pop()
        elif op == "lengthen" and isinstance(node, list):
            node.append(copy.deepcopy(node[-1]) if node else 0.0)
        elif op == "unknown_key" and isinstance(node, dict):
            name = draw(st.sampled_from(["zzz_unknown", "poses", "typ", "Robot"]))
            node[name] = 1
            touched.append(name)
        elif op == "wrap" and path:
            _parent(doc, path)[path[-1]] = [node]
        elif op == "stringify" and path:
            _parent(doc, path)[path[-1]] = str(node)
    truncate = draw(st.one_of(st.none(), st.none(), st.floats(0.0, 1.0)))
    return doc, touched, truncate


def _write(path: Path, text: str, truncate) -> None:
    if truncate is not None:
        text = text[: int(len(text) * truncate)]
    path.write_text(text, encoding="utf-8")


def _check_error(exc: CcdrakeError, files, touched, truncated: bool) -> None:
    """A CcdrakeError must name the file (one of ``files``) and, unless the file was cut, a key
    (the ``key '...'`` form of the loaders, or a mutated key's name)."""
    msg = str(exc)
    assert any(str(f) in msg for f in files), f"message names no file: {msg}"
    if not truncated:
        assert re.search(r"key '[^']+'", msg) or any(t in msg for t in touched), (
            f"message names no key: {msg}"
        )


def _sound_scene(scene) -> None:
    assert np.all(np.isfinite(scene.start)) and scene.safe_distance >= 0
    for ob in scene.obstacles:
        assert np.all(np.isfinite(ob.pose))
    again = scenes.scene_from_dict(scenes.scene_to_dict(scene), source="round trip")
    np.testing.assert_allclose(again.start, scene.start)
    assert [o.id for o in again.obstacles] == [o.id for o in scene.obstacles]


# ---------------------------------------------------------------------------- scene YAML
SCENE_SEEDS = ["franka_slot", "franka_wedge", "car_corridor"]


def _scene_seed(name: str) -> dict:
    return yaml.safe_load((DATA / f"{name}.yaml").read_text())


def _scene_case(tmp_path: Path, seed_name: str, case) -> None:
    doc, touched, truncate = case
    folder = tmp_path / "scene"
    folder.mkdir(exist_ok=True)
    shutil.copy(DATA / "wedge.obj", folder / "wedge.obj")
    meshes = folder / "meshes"
    meshes.mkdir(exist_ok=True)
    shutil.copy(DATA / "wedge.obj", meshes / "wedge.obj")
    path = folder / f"{seed_name}.yaml"
    _write(path, yaml.safe_dump(doc, sort_keys=False), truncate)
    CORPUS["scene YAML"] += 1
    try:
        scene = scenes.load(path)
    except CcdrakeError as exc:
        _check_error(exc, [path.resolve(), path], touched, truncate is not None)
    else:
        _sound_scene(scene)


def _scene_test(n):
    @pytest.mark.parametrize("seed_name", SCENE_SEEDS)
    @_fuzz_settings(n)
    @given(data=st.data())
    def test(tmp_path, seed_name, data):
        _scene_case(tmp_path, seed_name, data.draw(mutated(_scene_seed(seed_name))))

    return test


test_scene_yaml_fuzz = _scene_test(FAST)
test_scene_yaml_fuzz_long = pytest.mark.slow(_scene_test(SLOW))


# ---------------------------------------------------------------------------- MoveIt
ARM = list(moveit.ARM_JOINTS)


def _moveit_seeds() -> list[tuple[dict, dict]]:
    scene_msg = {
        "name": "fuzz",
        "robot_model_name": "panda",
        "robot_state": {
            "joint_state": {"name": ARM + list(moveit.FINGER_JOINTS),
                            "position": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.03, 0.03]},
            "multi_dof_joint_state": {
                "joint_names": ["virtual_joint"],
                "transforms": [{"translation": [0.0, 0.0, 0.0], "rotation": [0, 0, 0, 1]}]},
            "attached_collision_objects": [{
                "link_name": "panda_hand",
                "touch_links": ["panda_leftfinger", "panda_rightfinger"],
                "object": {"id": "tool", "header": {"frame_id": "panda_hand"},
                           "primitives": [{"type": "cylinder", "dimensions": [0.1, 0.01]}],
                           "primitive_poses": [{"position": [0, 0, 0.15],
                                                "orientation": [0, 0, 0, 1]}]}}],
        },
        "fixed_frame_transforms": [{"header": {"frame_id": "world"}, "child_frame_id": "table",
                                    "transform": {"translation": {"x": 0.5, "y": 0, "z": 0},
                                                  "rotation": {"x": 0, "y": 0, "z": 0, "w": 1}}}],
        "world": {"collision_objects": [
            {"id": "box", "header": {"frame_id": "world"},
             "primitives": [{"type": "box", "dimensions": [0.2, 0.3, 0.1]},
                            {"type": 2, "dimensions": [0.05]}],
             "primitive_poses": [{"position": [0.6, 0.0, 0.05], "orientation": [0, 0, 0, 1]},
                                 {"position": {"x": 0.6, "y": 0.3, "z": 0.1},
                                  "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}],
             "pose": {"position": [0, 0, 0], "orientation": [0, 0, 0, 1]}},
            {"id": "tet", "header": {"frame_id": "table"},
             "meshes": [{"vertices": [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]],
                         "triangles": [{"vertex_indices": [0, 2, 1]}, [0, 1, 3], [0, 3, 2],
                                       [1, 2, 3]]}],
             "mesh_poses": [{"position": [0.0, -0.4, 0.0], "orientation": [0, 0, 0, 1]}]},
        ]},
    }
    joint_request = {
        "group_name": "panda_arm",
        "start_state": {"joint_state": {"name": ARM, "position": [0.1, -0.7, 0, -2.3, 0, 1.6, 0.8]}},
        "goal_constraints": [{"joint_constraints": [
            {"joint_name": j, "position": p}
            for j, p in zip(ARM, [0.4, 0.2, 0.19, -1.9, -0.38, 2.3, -0.19])]}],
    }
    pose_request = {
        "group_name": "panda_arm",
        "start_state": {"joint_state": {"name": ARM, "position": [0.1, -0.7, 0, -2.3, 0, 1.6, 0.8]}},
        "goal_constraints": [{
            "position_constraints": [{
                "link_name": "panda_hand", "header": {"frame_id": "world"},
                "target_point_offset": {"x": 0, "y": 0, "z": 0.1},
                "constraint_region": {"primitives": [{"type": 2, "dimensions": [0.01]}],
                                      "primitive_poses": [{"position": [0.4, 0.1, 0.4],
                                                           "orientation": [0, 0, 0, 1]}]}}],
            "orientation_constraints": [{"link_name": "panda_hand",
                                         "header": {"frame_id": "world"},
                                         "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}]}],
    }
    seeds = [(scene_msg, joint_request), (scene_msg, pose_request)]
    for family in ("box_panda", "bookshelf_thin_panda", "table_under_pick_panda"):
        folder = MBM / "panda" / family
        if (folder / "scene0001.yaml").is_file():
            seeds.append((yaml.safe_load((folder / "scene0001.yaml").read_text()),
                          yaml.safe_load((folder / "request0001.yaml").read_text())))
    return seeds


MOVEIT_SEEDS = _moveit_seeds()


def _moveit_case(tmp_path: Path, which: str, seed, case) -> None:
    doc, touched, truncate = case
    scene_msg, request_msg = seed
    s, r = tmp_path / "scene0001.yaml", tmp_path / "request0001.yaml"
    if which == "scene":
        _write(s, yaml.safe_dump(doc), truncate)
        r.write_text(yaml.safe_dump(request_msg))
    else:
        s.write_text(yaml.safe_dump(scene_msg))
        _write(r, yaml.safe_dump(doc), truncate)
    CORPUS[f"MoveIt {which}"] += 1
    try:
        scene = moveit.from_moveit(s, r, mesh_cache=tmp_path / "meshes")
    except CcdrakeError as exc:
        _check_error(exc, [s, r, s.resolve(), r.resolve()], touched, truncate is not None)
    else:
        _sound_scene(scene)


def _moveit_test(which: str, n: int):
    @pytest.mark.parametrize("index", range(len(MOVEIT_SEEDS)))
    @_fuzz_settings(n)
    @given(data=st.data())
    def test(tmp_path, index, data):
        seed = MOVEIT_SEEDS[index]
        doc = seed[0] if which == "scene" else seed[1]
        _moveit_case(tmp_path, which, seed, data.draw(mutated(doc)))

    return test


test_moveit_scene_fuzz = _moveit_test("scene", FAST)
test_moveit_request_fuzz = _moveit_test("request", FAST)
test_moveit_scene_fuzz_long = pytest.mark.slow(_moveit_test("scene", SLOW))
test_moveit_request_fuzz_long = pytest.mark.slow(_moveit_test("request", SLOW))


# ---------------------------------------------------------------------------- result JSON
@pytest.fixture(scope="module")
def result_seed(tmp_path_factory):
    """A real result (car_gap, planned once) as its JSON mapping."""
    from ccdrake.planner import plan

    result = plan(scenes.load("car_gap"))
    path = result.save(tmp_path_factory.mktemp("result") / "seed.json")
    return json.loads(path.read_text())


def _result_case(tmp_path: Path, case) -> None:
    doc, touched, truncate = case
    path = tmp_path / "result.json"
    _write(path, json.dumps(doc), truncate)
    CORPUS["result JSON"] += 1
    try:
        result = Result.load(path)
        scene = result.scene_object() if result.scene is not None else None
    except CcdrakeError as exc:
        _check_error(exc, [path], touched, truncate is not None)
        return
    # Accepted: the path is a rectangular float array of the scene robot's width, and the
    # result writes and reads back.
    if result.path is not None:
        assert result.path.ndim == 2 and result.path.dtype == float
        if scene is not None:
            assert result.path.shape[1] == scene.n_dof
    back = Result.from_dict(json.loads(json.dumps(result.to_dict())), source="round trip")
    assert back.status == result.status and len(back.stages) == len(result.stages)


def _result_test(n: int):
    @_fuzz_settings(n)
    @given(data=st.data())
    def test(tmp_path, result_seed, data):
        _result_case(tmp_path, data.draw(mutated(result_seed)))

    return test


test_result_json_fuzz = _result_test(FAST)
test_result_json_fuzz_long = pytest.mark.slow(_result_test(SLOW))


@pytest.mark.slow
@_fuzz_settings(60)
@given(data=st.data())
def test_cli_validate_on_mutated_results_never_raises(tmp_path, result_seed, data):
    """End to end: ``ccdrake validate`` on a mutated result exits 0, 1 or 2, never raises."""
    from ccdrake.cli import main

    doc, _, truncate = data.draw(mutated(result_seed))
    path = tmp_path / "result.json"
    _write(path, json.dumps(doc), truncate)
    CORPUS["ccdrake validate"] += 1
    assert main(["validate", str(path)]) in (0, 1, 2)


# ---------------------------------------------------------------------------- settings
SETTINGS_SEED = json.loads(json.dumps(PlanSettings().as_dict()))


def _settings_case(tmp_path: Path, case) -> None:
    doc, touched, truncate = case
    path = tmp_path / "settings.yaml"
    _write(path, yaml.safe_dump(doc), truncate)
    CORPUS["settings"] += 1
    try:
        try:
            values = yaml.safe_load(path.read_text())
        except yaml.YAMLError:
            return  # a cut YAML file is the YAML reader's business, not the settings'
        settings_obj = PlanSettings.from_dict(values, source=str(path))
    except CcdrakeError as exc:
        _check_error(exc, [path], touched, truncate is not None)
        return
    # Accepted: every value has its declared type (a bool is a bool) and round-trips.
    assert isinstance(settings_obj.interpolation, bool) and isinstance(settings_obj.waypoints, int)
    assert math.isfinite(settings_obj.eta) and settings_obj.alpha_schedule in ("front", "uniform")
    assert PlanSettings.from_dict(settings_obj.as_dict()) == settings_obj


def _settings_test(n: int):
    @_fuzz_settings(n)
    @given(data=st.data())
    def test(tmp_path, data):
        _settings_case(tmp_path, data.draw(mutated(SETTINGS_SEED)))

    return test


test_settings_fuzz = _settings_test(FAST)
test_settings_fuzz_long = pytest.mark.slow(_settings_test(SLOW))


def _override_test(n: int):
    keys = sorted(k for k, v in SETTINGS_SEED.items() if not isinstance(v, dict))
    keys += ["sqp.max_iter", "sqp.admm.rho", "collision.margin", "decomposition.threshold",
             "sqp.admm.nope", "nope", "sqp.", ".x"]

    @_fuzz_settings(n)
    @given(key=st.sampled_from(keys), text=st.one_of(
        st.sampled_from(["abc", "many", "off", "'off'", "true", "1e309", "-1", "0", "[1, 2]",
                         "{a: 1}", ".nan", "null", "3.5", "20", "[", "'"]),
        st.text(max_size=6)))
    def test(key, text):
        from ccdrake.cli import parse_overrides

        CORPUS["--set"] += 1
        try:
            PlanSettings.from_dict(parse_overrides([f"{key}={text}"]), source="--set")
        except SettingsError as exc:
            assert "--set" in str(exc)

    return test


test_set_override_fuzz = _override_test(FAST)
test_set_override_fuzz_long = pytest.mark.slow(_override_test(SLOW))


# ---------------------------------------------------------------------------- probe corpus
# Hostile command lines of issue 20 ("raw tracebacks and hangs"): each must exit 2 with ONE line
# on stderr that names the file, key or value, before any planning. A probe is (id, a function
# (tmp_path, result file) -> argv, the texts the line must contain).
def _garbage(path: Path, n: int = 3000) -> Path:
    path.write_bytes(np.random.default_rng(7).integers(0, 256, n, dtype=np.uint8).tobytes())
    return path


def _scene_with_mesh(tmp: Path, mesh: Path) -> Path:
    d = yaml.safe_load((DATA / "car_gap.yaml").read_text())
    d["obstacles"].append({"id": "junk", "shape": {"type": "mesh", "file": str(mesh)},
                           "pose": {"position": [3.0, 3.0, 0.0]}})
    f = tmp / "with_mesh.yaml"
    f.write_text(yaml.safe_dump(d))
    return f


def _huge_mesh(tmp: Path) -> Path:
    import trimesh

    f = tmp / "ico81920.obj"
    trimesh.creation.icosphere(subdivisions=6, radius=0.05).export(str(f))  # 81,920 faces
    return f


def _null_in_path(tmp: Path, result: Path) -> Path:
    d = json.loads(result.read_text())
    d["path"][4][2] = None
    f = tmp / "null.json"
    f.write_text(json.dumps(d))
    return f


def _folder(tmp: Path) -> Path:
    f = tmp / "meshes.obj"  # a folder with a mesh's name
    f.mkdir()
    return f


def _a_file(tmp: Path) -> Path:
    f = tmp / "a_file"
    f.write_text("x")
    return f


PROBES = [
    ("bench --out a file", lambda t, r: ["bench", "car_gap", "--jobs", "0", "--out",
                                         str(_a_file(t))], ["--out", "a_file", "is a file"]),
    ("bench --out under a file", lambda t, r: ["bench", "car_gap", "--jobs", "0", "--out",
                                               str(_a_file(t) / "sub")],
     ["a_file is a file, not a folder"]),
    ("bench --out read-only", lambda t, r: ["bench", "car_gap", "--jobs", "0", "--out",
                                            "/sys/ccdrake-bench"], ["/sys/ccdrake-bench",
                                                                    "permission denied"]),
    ("bench --scheduler malformed", lambda t, r: ["bench", "car_gap", "--out", str(t / "o"),
                                                  "--scheduler", "http//x"],
     ["--scheduler 'http//x'", "tcp://HOST:8786"]),
    ("bench empty suite", lambda t, r: ["bench", "", "--out", str(t / "o"), "--jobs", "0"],
     ["empty SUITE"]),
    ("bench missing MotionBenchMaker folder",
     lambda t, r: ["bench", str(t / "no" / "such" / "panda"), "--out", str(t / "o")],
     ["does not exist", "no such file or folder"]),
    ("binary scene file", lambda t, r: ["plan", str(_garbage(t / "scene.yaml")),
                                        "--out", str(t / "o.json")],
     ["scene.yaml", "not a YAML text file"]),
    ("binary request file", lambda t, r: ["plan", str(DATA / "franka_slot.yaml"), "--request",
                                          str(_garbage(t / "request.yaml")),
                                          "--out", str(t / "o.json")], ["not a YAML text file"]),
    ("--set waypoints=1000000", lambda t, r: ["plan", "car_gap", "--set", "waypoints=1000000",
                                              "--set", "max_waypoints=1000000",
                                              "--out", str(t / "o.json")],
     ["--set", "waypoints", "1000000"]),
    ("81,920-face mesh", lambda t, r: ["plan", str(_scene_with_mesh(t, _huge_mesh(t))), "--quiet",
                                       "--out", str(t / "o.json")],
     ["ico81920.obj", "81920 triangles", "max_faces"]),
    ("--param cells=100000", lambda t, r: ["plan", "maze", "--param", "cells=100000"],
     ["cells", "100000"]),
    ("--param cells=2", lambda t, r: ["plan", "maze", "--param", "cells=2"], ["cells", "got 2"]),
    ("--param safe_distance=far", lambda t, r: ["plan", "maze", "--param", "safe_distance=far"],
     ["'safe_distance'", "'far'"]),
    ("--param ends_along_x=sideways", lambda t, r: ["plan", "maze", "--param",
                                                    "ends_along_x=sideways"],
     ["'ends_along_x'", "'sideways'"]),
    ("random-bytes .stl", lambda t, r: ["plan", str(_scene_with_mesh(t, _garbage(t / "r.stl"))),
                                        "--quiet", "--out", str(t / "o.json")],
     ["r.stl is not a mesh"]),
    ("random-bytes .stl to decompose", lambda t, r: ["decompose", str(_garbage(t / "r.stl"))],
     ["r.stl is not a mesh"]),
    ("mesh path is a folder", lambda t, r: ["plan", str(_scene_with_mesh(t, _folder(t))),
                                            "--quiet",
                                            "--out", str(t / "o.json")],
     ["is a folder, not a mesh file", "obstacles[5].shape.file"]),
    ("decompose a folder", lambda t, r: ["decompose", str(_folder(t))],
     ["is a folder, not a mesh file"]),
    ("decompose --cache-dir FILE", lambda t, r: ["decompose", str(DATA / "wedge.obj"),
                                                 "--cache-dir", str(_a_file(t))],
     ["--cache-dir", "a_file", "is a file, not a folder"]),
    ("view a path with a null", lambda t, r: ["view", str(_null_in_path(t, r)), "--html",
                                              str(t / "p.html")],
     ["null.json", "key 'path[4][2]'"]),
    ("validate a path with a null", lambda t, r: ["validate", str(_null_in_path(t, r))],
     ["null.json", "key 'path[4][2]'"]),
    ("plan --out is the scene", lambda t, r: ["plan", str(DATA / "car_gap.yaml"), "--out",
                                              str(DATA / "car_gap.yaml")],
     ["car_gap.yaml", "destroy the input"]),
    ("plan --out is --html", lambda t, r: ["plan", "car_gap", "--out", str(t / "x"), "--html",
                                           str(t / "x")], ["--out and --html are the same file"]),
]


@pytest.mark.parametrize("name, argv, texts", PROBES, ids=[p[0] for p in PROBES])
def test_probe_corpus_one_line_exit_2(tmp_path, result_seed, capsys, name, argv, texts):
    from ccdrake.cli import main

    result_file = tmp_path / "seed.json"
    result_file.write_text(json.dumps(result_seed))
    args = argv(tmp_path, result_file)
    CORPUS["probes"] += 1
    code = main(args)
    err = capsys.readouterr().err.strip()
    assert code == 2, (name, code, err)
    lines = [ln for ln in err.splitlines() if not ln.startswith("WARNING")]
    assert len(lines) == 1 and lines[0].startswith("ccdrake "), err
    assert "Traceback" not in err and all(t in err for t in texts), (texts, err)


@pytest.fixture(scope="module", autouse=True)
def _report_corpus():
    yield
    if CORPUS:
        total = sum(CORPUS.values())
        print(f"\nfuzz corpus: {total} cases: " + ", ".join(f"{k} {v}" for k, v in
                                                          sorted(CORPUS.items())))
