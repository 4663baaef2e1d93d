"""Issue 11: no false "valid", no lost or half-written results, every bad input a clear error.

One test (or a few) per case of the issue: the validator's end check, verified caches (also
with two processes), atomic writes under disk faults, Ctrl-C mid-plan (a subprocess), settings
of the wrong type, large meshes in bounded memory, garbage meshes, MoveIt and result-file
robustness, ``view --html`` without a public server, and the start/goal-in-collision rule.
"""

from __future__ import annotations

import dataclasses
import errno
import json
import logging
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from ccdrake import interrupt, scenes
from ccdrake.cli import main
from ccdrake.errors import ProblemError, SettingsError
from ccdrake.planner import PlanSettings, plan
from ccdrake.result import PlanStatus, Result
from ccdrake.validation import ValidationSettings, check_path_ends, validate

ROOT = Path(__file__).resolve().parents[1]
DATA = scenes.data_dir()


@pytest.fixture(autouse=True)
def private_cache_root(tmp_path, monkeypatch):
    """Nothing a test runs may write to the user's ~/.cache."""
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path / "cache"))


@pytest.fixture(scope="module")
def tool_result(tmp_path_factory):
    """A solved tool-extraction plan (seed 0), saved."""
    result = plan(scenes.load("tool-extraction", seed=0))
    assert result.success
    path = result.save(tmp_path_factory.mktemp("tool") / "result.json")
    return result, path


def _subprocess_env(tmp_path: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env["CCDRAKE_CACHE_DIR"] = str(tmp_path / "cache")
    return env


# ---------------------------------------------------------------------------- 1. ends
def test_validator_rejects_paths_that_miss_the_start_or_the_goal(tool_result, tmp_path, capsys):
    result, path = tool_result
    scene = result.scene_object()
    assert validate(scene, result.path).valid
    cut = validate(scene, result.path[:10])  # the issue's first 10 of 32 waypoints
    assert not cut.valid and cut.first_violation.kind == "goal" and not cut.ends.goal_ok
    assert cut.ends.goal_error > 0.1 and "does not end at the goal" in cut.summary()
    one = validate(scene, result.path[:1])
    assert not one.valid and one.ends.start_ok and not one.ends.goal_ok
    late = validate(scene, result.path[1:])
    assert not late.valid and not late.ends.start_ok and late.first_violation.kind == "start"
    # check_ends=False: collisions and limits only, along what it is given.
    part = validate(scene, result.path[:10], check_ends=False)
    assert part.valid and part.ends is None and "ends not checked" in part.summary()
    assert validate(scene, result.path[5], check_ends=False).valid  # a bare state
    # The CLI uses the end check; --no-end-check is the partial-path mode.
    short = Result.from_dict(result.to_dict())
    short.path = result.path[:10]
    short_file = short.save(tmp_path / "short.json")
    assert main(["validate", str(short_file)]) == 1
    assert "does not end at the goal" in capsys.readouterr().out
    assert main(["validate", str(short_file), "--no-end-check"]) == 0
    assert main(["validate", str(path)]) == 0


def test_pose_goal_is_checked_within_its_stated_tolerance():
    from ccdrake.robots import build_robot

    scene = scenes.load("franka_wedge")
    q_end = np.array([0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 0.785])
    X = build_robot(scene).frame_pose(q_end, scene.goal.frame)
    path = np.linspace(scene.start, q_end, 6)
    reached = dataclasses.replace(scene, goal=dataclasses.replace(scene.goal, pose=X))
    ends = check_path_ends(reached, path)
    assert ends.ok and ends.goal_kind == "pose" and ends.goal_error < 1e-9
    moved = X.copy()
    moved[0, 3] += 0.01  # 1 cm away: beyond the 5 mm default
    far = dataclasses.replace(scene, goal=dataclasses.replace(scene.goal, pose=moved))
    v = validate(far, path)
    assert not v.valid and v.first_violation.kind == "goal"
    assert v.ends.goal_error == pytest.approx(0.01, abs=1e-9)
    assert "does not reach the pose goal" in v.summary()
    loose = ValidationSettings(goal_position_tolerance=0.02)
    assert validate(far, path, settings=loose).ends.goal_ok
    # The orientation is checked too, unless the goal is position-only (weight 0).
    R = X.copy()
    c, s = np.cos(0.1), np.sin(0.1)
    R[:3, :3] = X[:3, :3] @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    turned = dataclasses.replace(scene, goal=dataclasses.replace(scene.goal, pose=R))
    e = check_path_ends(turned, path)
    assert not e.goal_ok and e.goal_orientation_error == pytest.approx(0.1, abs=1e-9)
    position_only = dataclasses.replace(turned.goal, orientation_weight=0.0)
    assert check_path_ends(dataclasses.replace(scene, goal=position_only), path).goal_ok


def test_planner_validation_includes_the_ends(tool_result):
    result, _ = tool_result
    assert result.validation["ends"]["ok"] and result.validation["ends"]["goal_kind"] == "joint"


# ---------------------------------------------------------------------------- 2. caches
def _fresh_panda_meshes():
    from ccdrake.robots import franka

    franka.panda_mesh_dir.cache_clear()
    franka._link_hulls.cache_clear()
    return franka


def test_truncated_franka_mesh_in_the_cache_is_rebuilt(caplog):
    franka = _fresh_panda_meshes()
    folder = franka.panda_mesh_dir()
    hand = folder / "hand.obj"
    good = hand.read_bytes()
    assert (folder / "hand.obj.sha256").is_file()
    hull = franka._link_hulls()["panda_hand"]
    hand.write_bytes(good[:1500])  # the issue's truncation
    franka = _fresh_panda_meshes()
    with caplog.at_level(logging.WARNING):
        franka.panda_mesh_dir()
    assert hand.read_bytes() == good
    assert "hand.obj is corrupt" in caplog.text
    again = franka._link_hulls()["panda_hand"]
    np.testing.assert_allclose(again.bounds, hull.bounds)
    # A file without its stamp (cut before the stamp was written) is not trusted either.
    (folder / "link3.obj.sha256").unlink()
    (folder / "link3.obj").write_text("v 0 0 0\n")
    franka = _fresh_panda_meshes()
    franka.panda_mesh_dir()
    assert len((folder / "link3.obj").read_text().splitlines()) > 100
    _fresh_panda_meshes()


def test_truncated_moveit_mesh_in_the_cache_is_rebuilt(tmp_path):
    from test_fuzz import MOVEIT_SEEDS

    scene_msg, request_msg = MOVEIT_SEEDS[0]
    s, r = tmp_path / "scene.yaml", tmp_path / "request.yaml"
    s.write_text(yaml.safe_dump(scene_msg))
    r.write_text(yaml.safe_dump(request_msg))
    cache = tmp_path / "meshes"
    first = scenes.from_moveit(s, r, mesh_cache=cache)
    mesh_path = Path(next(o.shape.path for o in first.obstacles if o.id == "tet"))
    good = mesh_path.read_bytes()
    mesh_path.write_bytes(good[: len(good) // 3])
    scenes.from_moveit(s, r, mesh_cache=cache)
    assert mesh_path.read_bytes() == good


def test_stale_stamp_never_vouches_for_new_data(tmp_path):
    from ccdrake.cache import entry_is_valid, read_entry, write_entry

    f = tmp_path / "entry.bin"
    write_entry(f, b"first version")
    assert read_entry(f) == b"first version"
    f.write_bytes(b"first versioN")  # same size, other content
    assert not entry_is_valid(f)
    write_entry(f, b"second")
    assert read_entry(f) == b"second"


_BUILDER = textwrap.dedent("""
    import sys, time
    from pathlib import Path
    import ccdrake.geometry.decompose as d
    import ccdrake.geometry.meshes as m
    go = Path(sys.argv[1])
    while not go.exists():
        time.sleep(0.01)
    real = m._run_coacd
    def slow(*a, **k):
        print("RAN", flush=True)
        time.sleep(1.0)  # keep the entry under construction long enough to collide
        return real(*a, **k)
    m._run_coacd = slow
    s = d.DecompositionSettings(mcts_nodes=4, mcts_iterations=20, mcts_max_depth=2,
                                resolution=500)
    pieces = d.decompose_mesh(sys.argv[2], s, sys.argv[3])
    print("PIECES", len(pieces))
""")


def test_two_processes_building_one_cache_entry(tmp_path):
    mesh = ROOT / "examples" / "meshes" / "u_bracket.obj"
    cache, go = tmp_path / "decomp", tmp_path / "go"
    env = _subprocess_env(tmp_path)
    procs = [subprocess.Popen([sys.executable, "-c", _BUILDER, str(go), str(mesh), str(cache)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              env=env, cwd=ROOT) for _ in range(2)]
    time.sleep(2.0)  # both imported and waiting
    go.touch()
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [e[-2000:] for _, e in outs]
    pieces = {line for out, _ in outs for line in out.splitlines() if line.startswith("PIECES")}
    assert len(pieces) == 1  # the same decomposition in both
    assert sum(out.count("RAN") for out, _ in outs) == 1  # one built it, the other read it
    from ccdrake.cache import entry_is_valid

    [entry] = cache.glob("*.npz")
    assert entry_is_valid(entry)


@pytest.mark.slow
def test_two_processes_converting_the_franka_meshes(tmp_path):
    code = ("import sys, time\nfrom pathlib import Path\ngo = Path(sys.argv[1])\n"
            "while not go.exists(): time.sleep(0.01)\n"
            "from ccdrake.robots.franka import panda_mesh_dir\nprint(panda_mesh_dir())\n")
    env = _subprocess_env(tmp_path)
    go = tmp_path / "go"
    procs = [subprocess.Popen([sys.executable, "-c", code, str(go)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
             for _ in range(2)]
    time.sleep(1.0)
    go.touch()
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [e[-2000:] for _, e in outs]
    folder = Path(outs[0][0].strip())
    from ccdrake.cache import entry_is_valid

    assert all(entry_is_valid(folder / f"{stem}.obj") for stem in ("link0", "hand", "finger"))
    assert not list(folder.glob("*.tmp"))


# ---------------------------------------------------------------------------- 3. writes
def _big_result() -> Result:
    return Result(status=PlanStatus.SOLVED, path=np.random.default_rng(0).normal(size=(900, 3)))


def test_disk_full_keeps_the_previous_result(tmp_path, monkeypatch):
    target = tmp_path / "result.json"
    _big_result().save(target)
    before = target.read_bytes()
    import ccdrake.io as cio

    def full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(cio.os, "fsync", full)
    with pytest.raises(ProblemError, match=r"result\.json: no space left on the device; the "
                                           r"previous file is unchanged"):
        Result(status=PlanStatus.INFEASIBLE, path=None).save(target)
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["result.json"]  # no temporary left


def test_file_size_limit_is_a_real_write_fault(tmp_path):
    """A real failing write (RLIMIT_FSIZE: the kernel refuses the bytes, as a full disk does)."""
    target = tmp_path / "result.json"
    Result(status=PlanStatus.SOLVED, path=np.zeros((3, 3))).save(target)
    before = target.read_bytes()
    code = textwrap.dedent(f"""
        import resource, numpy as np
        from ccdrake.result import Result, PlanStatus
        from ccdrake.errors import ProblemError
        resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))
        r = Result(status=PlanStatus.SOLVED, path=np.random.default_rng(0).normal(size=(900, 3)))
        try:
            r.save({str(target)!r})
        except ProblemError as exc:
            print("ERROR", exc)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=_subprocess_env(tmp_path), cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "ERROR cannot write the result file" in out.stdout and "too large" in out.stdout
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != "cache") == ["result.json"]


@pytest.mark.parametrize("where, reason", [
    ("file/result.json", "is a file, not a folder"),
    ("folder", "it is a folder"),
    ("/sys/ccdrake-result.json", "permission denied"),
])
def test_plan_refuses_an_unusable_out_before_planning(tmp_path, capsys, monkeypatch, where,
                                                      reason):
    (tmp_path / "file").write_text("x")
    (tmp_path / "folder").mkdir()
    out = where if where.startswith("/") else str(tmp_path / where)
    called = []
    monkeypatch.setattr("ccdrake.planner.plan", lambda *a, **k: called.append(1))
    assert main(["plan", "car_gap", "--out", out, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "result file (--out)" in err and reason in err and not called


def test_save_failure_after_planning_is_reported_and_keeps_the_old_file(tmp_path, capsys,
                                                                      monkeypatch):
    target = tmp_path / "result.json"
    target.write_text('{"old": true}')
    import ccdrake.io as cio

    real = cio.os.replace

    def broken(src, dst):
        if str(dst) == str(target):
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(cio.os, "replace", broken)
    assert main(["plan", "car_gap", "--out", str(target), "--quiet"]) == 3
    cap = capsys.readouterr()
    assert "no space left on the device" in cap.err and "NOT SAVED" in cap.out
    assert target.read_text() == '{"old": true}'


def test_html_export_is_atomic_and_needs_no_public_server(tool_result, tmp_path, capfd):
    from ccdrake.viz import html as viz

    _, path = tool_result
    seen = []
    real = viz._offline_meshcat

    def spy():
        mc = real()
        seen.append((mc.web_url(), mc.port()))
        return mc

    viz._offline_meshcat = spy
    try:
        out = tmp_path / "page.html"
        assert main(["view", str(path), "--html", str(out), "--no-interpolation"]) == 0
    finally:
        viz._offline_meshcat = real
    cap = capfd.readouterr()
    assert out.is_file() and "listening for connections" not in cap.err + cap.out
    [(url, port)] = seen
    assert url.startswith("http://localhost:") and not 7000 <= port <= 7099
    assert viz.external_references(out.read_text()) == []
    (tmp_path / "blocker").write_text("x")
    assert main(["view", str(path), "--html", str(tmp_path / "blocker" / "p.html")]) == 2


# ---------------------------------------------------------------------------- 4. Ctrl-C
def test_sigint_mid_plan_saves_the_path_so_far(tmp_path):
    out = tmp_path / "result.json"
    cmd = [sys.executable, "-m", "ccdrake", "plan", "tool-extraction", "--seed", "0",
           "--out", str(out), "--set", "adaptive_alpha=false", "--set", "alpha_step=0.015625",
           "--set", "min_alpha_step=0.015625", "--set", "skip_feasible=false"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=_subprocess_env(tmp_path), cwd=ROOT)
    stages = 0
    for line in proc.stderr:
        if "violation" in line:
            stages += 1
        if stages == 3:
            proc.send_signal(signal.SIGINT)
            break
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 130, stderr[-2000:]
    assert "KeyboardInterrupt" not in stderr and "Traceback" not in stderr
    d = json.loads(out.read_text())
    assert d["status"] == "interrupted" and d["success"] is False
    assert 3 <= len(d["stages"]) < 20  # stopped at a stage boundary, long before the 66 stages
    assert "interrupted after" in d["message"] and "validated: " in d["message"]
    assert d["validation"] is not None and len(d["path"]) == 32
    assert "interrupted" in stdout


def test_request_stop_returns_interrupted_and_says_what_was_validated(monkeypatch):
    scene = scenes.load("tool-extraction", seed=0)
    settings = PlanSettings(adaptive_alpha=False, alpha_step=0.125, min_alpha_step=0.125,
                            skip_feasible=False)
    seen = []

    def progress(info):
        if info["kind"] == "setup":  # the set-up line (issue 20) is no stage
            return
        seen.append(info["kind"])
        if len(seen) == 2:
            interrupt.request_stop()

    r = plan(scene, settings, progress=progress)
    assert r.status == PlanStatus.INTERRUPTED and not r.success and len(r.stages) == 2
    assert r.validation is not None and "validated: " in r.message
    assert not interrupt.stop_requested()  # plan cleared the flag
    # A second interrupt during the validation of the partial path: said so, still returned.
    import ccdrake.validation as val_mod

    def impatient(*a, **k):
        raise KeyboardInterrupt

    seen.clear()
    monkeypatch.setattr(val_mod, "validate", impatient)
    r2 = plan(scene, settings, progress=progress)
    assert r2.status == PlanStatus.INTERRUPTED and r2.validation is None
    assert "not validated (interrupted again)" in r2.message
    # A stop requested before planning began (Ctrl-C while loading): no path, said so.
    interrupt.request_stop()
    r3 = plan(scene, settings)
    assert r3.status == PlanStatus.INTERRUPTED and r3.path is None and not r3.stages
    assert r3.message == "interrupted before planning began" and not interrupt.stop_requested()


def test_stop_on_sigint_turns_the_first_ctrl_c_into_a_request():
    with interrupt.stop_on_sigint():
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)
        assert interrupt.stop_requested()
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
    interrupt.clear_stop()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


# ---------------------------------------------------------------------------- 5. settings
def test_settings_of_the_wrong_type_name_the_source_key_and_value(tmp_path, capsys):
    for args, key, value in [(["--set", "time_limit=abc"], "time_limit", "'abc'"),
                             (["--set", "waypoints=many"], "waypoints", "'many'"),
                             (["--set", "sqp.admm.max_iter=2.5"], "sqp.admm.max_iter", "2.5"),
                             (["--set", "interpolation='off'"], "interpolation", "'off'")]:
        assert main(["plan", "car_gap", "--quiet", "--out", str(tmp_path / "r.json"),
                     *args]) == 2
        err = capsys.readouterr().err
        assert f"--set: key '{key}'" in err and f"got {value}" in err, err
    d = yaml.safe_load((DATA / "car_gap.yaml").read_text())
    d["planner"] = {"waypoints": "many"}
    f = tmp_path / "bad_planner.yaml"
    f.write_text(yaml.safe_dump(d))
    assert main(["plan", str(f), "--quiet", "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err
    assert str(f.resolve()) in err and "key 'planner.waypoints'" in err and "'many'" in err
    d["planner"] = {"interpolation": "off"}  # a string: must not silently mean True
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(SettingsError, match=r"key 'planner.interpolation' must be True or "
                                            r"False; got 'off'"):
        plan(scenes.load(f))
    with pytest.raises(SettingsError, match=r"PlanSettings.time_limit must be a number; got '20'"):
        PlanSettings(time_limit="20")
    with pytest.raises(SettingsError, match=r"PlanSettings.interpolation must be True or False"):
        PlanSettings(interpolation=1)


def test_plan_accepts_a_dict_of_settings_and_says_what_it_wants():
    scene = scenes.load("car_gap")
    r = plan(scene, {"waypoints": 12, "sqp": {"max_iter": 20}, "max_refinements": 0})
    assert r.settings["waypoints"] == 12 and r.settings["final_sqp"]["max_iter"] == 20
    assert r.path.shape == (12, 3)
    with pytest.raises(ProblemError, match=r"plan: scene must be a Scene, a scene file path or "
                                           r"a scene name; got int 42"):
        plan(42)
    with pytest.raises(SettingsError, match=r"plan: settings must be a PlanSettings, a dict"):
        plan(scenes.load("car_gap"), 7)
    with pytest.raises(SettingsError, match=r"plan\(settings=...\): key 'waypoints' must be an "
                                            r"integer; got 'x'"):
        plan(scenes.load("car_gap"), {"waypoints": "x"})


def _settings_classes():
    from ccdrake.collision import CollisionSettings
    from ccdrake.geometry.decompose import DecompositionSettings
    from ccdrake.geometry.interpolate import ExponentialShaping
    from ccdrake.scenes.tool_extraction import ToolExtractionParams
    from ccdrake.solvers.admm import ADMMSettings
    from ccdrake.solvers.sqp import SQPSettings
    from ccdrake.viz import PlaybackSettings

    return [PlanSettings, CollisionSettings, SQPSettings, ADMMSettings, DecompositionSettings,
            ValidationSettings, PlaybackSettings, ToolExtractionParams, ExponentialShaping]


@pytest.mark.parametrize("cls", _settings_classes(), ids=lambda c: c.__name__)
def test_every_settings_field_rejects_a_wrong_type(cls):
    """Each field of each settings class, given a value of another type, raises SettingsError
    naming Class.field (never a TypeError from a comparison further down)."""
    default = cls()
    for f in dataclasses.fields(cls):
        value = getattr(default, f.name)
        wrong = [object()]
        if isinstance(value, bool):
            wrong += ["yes", 1, None]
        elif isinstance(value, int):
            wrong += ["many", 2.5, True]
        elif isinstance(value, float):
            wrong += ["abc", float("nan"), True]
        elif isinstance(value, str):
            wrong += [3, True]
        elif isinstance(value, tuple):
            wrong += [0.5, (1.0,), ("a", "b")]
        elif dataclasses.is_dataclass(value):
            wrong += [{"x": 1}, 3]
        for w in wrong:
            with pytest.raises(SettingsError, match=rf"{cls.__name__}\.{f.name} must be"):
                cls(**{f.name: w})


# ---------------------------------------------------------------------------- meshes
def test_large_mesh_in_bounded_memory(tmp_path):
    import tracemalloc

    import trimesh

    from ccdrake.geometry.convex import ConvexObject
    from ccdrake.geometry.decompose import decompose_mesh

    sphere = trimesh.creation.icosphere(subdivisions=6, radius=0.1)  # the issue's 81,920 faces
    assert len(sphere.faces) == 81920
    tracemalloc.start()
    try:
        obj = ConvexObject.from_points(sphere.vertices, "ico")
        rng = np.random.default_rng(1)
        x = rng.normal(size=(500, 3))
        x *= (rng.uniform(0.02, 0.2, 500) / np.linalg.norm(x, axis=1))[:, None]
        d = obj.signed_distance(x)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 400e6  # was a 25 GiB (vertices x faces) array
    r = np.linalg.norm(x, axis=1)
    assert np.all(np.abs(d - (r - 0.1)) < 2e-5)  # the polytope is within 1e-5 of the sphere
    some = np.random.default_rng(2).choice(len(obj.normals), 500, replace=False)
    assert np.allclose((obj.vertices @ obj.normals[some].T).max(axis=0), obj.offsets[some],
                       rtol=0, atol=1e-12)  # each offset is the support value over all vertices
    f = tmp_path / "ico.obj"
    sphere.export(str(f))
    [piece] = decompose_mesh(f)
    assert len(piece.vertices) == 40962


def test_huge_non_convex_mesh_is_refused_by_the_validator_with_a_clear_message(tmp_path):
    import trimesh

    from ccdrake.robots.shapes import SOUP_MAX, drake_shapes

    a = trimesh.creation.icosphere(subdivisions=5, radius=0.1)
    b = a.copy()
    b.apply_translation([0.3, 0, 0])
    f = tmp_path / "two.obj"
    trimesh.util.concatenate([a, b]).export(str(f))
    assert len(a.faces) * 2 > SOUP_MAX
    with pytest.raises(ProblemError, match=r"non-convex mesh .* 40960 triangles.*simplify"):
        drake_shapes(scenes.MeshShape(str(f)), "two")


def test_binary_garbage_obj_is_not_a_mesh(tmp_path, capsys):
    f = tmp_path / "garbage.obj"
    f.write_bytes(np.random.default_rng(0).integers(0, 256, 3000, dtype=np.uint8).tobytes())
    assert main(["decompose", str(f)]) == 2
    assert "garbage.obj is not a mesh (binary data" in capsys.readouterr().err
    d = yaml.safe_load((DATA / "car_gap.yaml").read_text())
    d["obstacles"].append({"id": "junk", "shape": {"type": "mesh", "file": str(f)}})
    scene_file = tmp_path / "s.yaml"
    scene_file.write_text(yaml.safe_dump(d))
    assert main(["plan", str(scene_file), "--quiet", "--out", str(tmp_path / "r.json")]) == 2
    assert "garbage.obj is not a mesh" in capsys.readouterr().err


# ---------------------------------------------------------------------------- MoveIt, results
@pytest.mark.parametrize("which, key, value", [
    ("scene", "robot_state", "nope"),
    ("request", "start_state", ["a"]),
    ("scene", "world", [1]),
    ("request", "goal_constraints", "x"),
])
def test_moveit_bad_inputs_are_clear_errors(tmp_path, which, key, value):
    from test_fuzz import MOVEIT_SEEDS

    scene_msg, request_msg = (dict(m) for m in MOVEIT_SEEDS[0])
    (scene_msg if which == "scene" else request_msg)[key] = value
    s, r = tmp_path / "scene.yaml", tmp_path / "request.yaml"
    s.write_text(yaml.safe_dump(scene_msg))
    r.write_text(yaml.safe_dump(request_msg))
    with pytest.raises(ProblemError) as exc:
        scenes.from_moveit(s, r, mesh_cache=tmp_path / "m")
    msg = str(exc.value)
    assert str(s if which == "scene" else r) in msg and f"key '{key}'" in msg


def test_moveit_empty_object_id_is_refused(tmp_path):
    """Found by the fuzz suite: an empty id loaded, but the scene could then not be read back
    from the result file that embeds it."""
    import copy

    from test_fuzz import MOVEIT_SEEDS

    scene_msg, request_msg = copy.deepcopy(MOVEIT_SEEDS[0])
    scene_msg["world"]["collision_objects"][0]["id"] = ""
    s, r = tmp_path / "scene.yaml", tmp_path / "request.yaml"
    s.write_text(yaml.safe_dump(scene_msg))
    r.write_text(yaml.safe_dump(request_msg))
    with pytest.raises(ProblemError, match=r"key 'world.collision_objects\[0\].id': expected a "
                                           r"non-empty object id"):
        scenes.from_moveit(s, r, mesh_cache=tmp_path / "m")


def test_result_file_defects_name_the_file_and_key(tool_result, tmp_path, capsys, caplog):
    result, _ = tool_result
    good = result.to_dict()

    def write(d, name):
        p = tmp_path / name
        p.write_text(json.dumps(d))
        return p

    ragged = json.loads(json.dumps(good))
    ragged["path"][3] = ragged["path"][3][:5]
    with pytest.raises(ProblemError, match=r"ragged\.json: key 'path\[3\]': ragged path"):
        Result.load(write(ragged, "ragged.json"))
    with pytest.raises(ProblemError, match=r"list\.json: expected a result mapping"):
        Result.load(write([good], "list.json"))
    extra = json.loads(json.dumps(good))
    extra["stages"][0]["future_field"] = 1
    with caplog.at_level(logging.WARNING):
        loaded = Result.load(write(extra, "extra.json"))
    assert len(loaded.stages) == len(result.stages) and "future_field" in caplog.text
    bad_stage = json.loads(json.dumps(good))
    del bad_stage["stages"][1]["kind"]
    with pytest.raises(ProblemError, match=r"key 'stages\[1\].kind': missing"):
        Result.load(write(bad_stage, "stage.json"))
    nan = json.loads(json.dumps(good))
    nan["path"][4][2] = None  # NaN as the writer stores it
    p = write(nan, "nan.json")
    assert main(["validate", str(p)]) == 2
    err = capsys.readouterr().err
    assert "nan.json" in err and "key 'path[4][2]'" in err and "non-finite" in err
    noscene = json.loads(json.dumps(good))
    noscene["scene"] = None
    p = write(noscene, "noscene.json")
    assert main(["validate", str(p)]) == 2
    assert "noscene.json: key 'scene': the result has no embedded scene" in capsys.readouterr().err
    half = tmp_path / "half.json"
    half.write_text(json.dumps(good)[:5000])
    with pytest.raises(ProblemError, match=r"half\.json: not a readable result JSON.*truncated"):
        Result.load(half)


# ---------------------------------------------------------------------------- the state rule
def test_start_in_collision_is_a_status_with_a_result_file(tmp_path, capsys):
    d = yaml.safe_load((DATA / "car_gap.yaml").read_text())
    d["start"] = [1.0, 0.3, 0.0]  # inside slit_north
    f = tmp_path / "bad_start.yaml"
    f.write_text(yaml.safe_dump(d))
    scene = scenes.load(f)  # loading a well-formed file does not judge its states
    with pytest.raises(ProblemError, match="key 'start'.*in collision"):
        scenes.load(f, check_states=True)  # on request, it does
    out = tmp_path / "r.json"
    assert main(["plan", str(f), "--quiet", "--out", str(out)]) == 1
    r = Result.load(out)
    assert r.status == PlanStatus.INVALID_START and "slit_north" in r.message
    assert plan(scene).status == PlanStatus.INVALID_START
    assert "invalid_start" in capsys.readouterr().out



# ---------------------------------------------------------------------------- issue 20
# "Inputs that silently do the wrong thing": each must be an error (or a status) that says so.
def _moveit_files(tmp_path, scene_msg=None, request_msg=None):
    import copy

    from test_fuzz import MOVEIT_SEEDS

    s0, r0 = copy.deepcopy(MOVEIT_SEEDS[0])
    s, r = tmp_path / "scene0001.yaml", tmp_path / "request0001.yaml"
    s.write_text(yaml.safe_dump(scene_msg if scene_msg is not None else s0))
    r.write_text(yaml.safe_dump(request_msg if request_msg is not None else r0))
    return s, r, s0, r0


@pytest.mark.parametrize("which, path, bad", [
    ("scene", (), "wrold"),                                  # the issue's misspelt world
    ("scene", ("world",), "collision_object"),               # ... and collision_objects
    ("scene", ("world", "collision_objects", 0), "primitve_poses"),
    ("scene", ("robot_state",), "attached_collision_object"),
    ("request", (), "goal_constraint"),
    ("request", ("goal_constraints", 0, "joint_constraints", 0), "postion"),
    ("request", ("start_state", "joint_state"), "positions"),
])
def test_moveit_unknown_key_is_an_error_naming_file_and_key(tmp_path, which, path, bad):
    s, r, s0, r0 = _moveit_files(tmp_path)
    node = s0 if which == "scene" else r0
    for p in path:
        node = node[p]
    node[bad] = 1
    s, r, _, _ = _moveit_files(tmp_path, s0, r0)
    with pytest.raises(ProblemError) as exc:
        scenes.from_moveit(s, r, mesh_cache=tmp_path / "m")
    msg = str(exc.value)
    f = s if which == "scene" else r
    assert str(f) in msg and "unknown key" in msg and bad in msg


def test_moveit_misspelt_world_no_longer_plans_with_no_obstacles(tmp_path, capsys):
    s, r, s0, r0 = _moveit_files(tmp_path)
    s0["wrold"] = s0.pop("world")
    s, r, _, _ = _moveit_files(tmp_path, s0, r0)
    assert main(["plan", str(s), "--request", str(r), "--out", str(tmp_path / "o.json")]) == 2
    err = capsys.readouterr().err
    assert "key 'wrold': unknown key (did you mean 'world'?)" in err and str(s) in err
    assert not (tmp_path / "o.json").exists()
    # The real MotionBenchMaker field names (and MoveIt 2's) load.
    s0["world"] = s0.pop("wrold")
    s0["is_diff"] = False
    s0["robot_state"]["is_diff"] = False
    r0.update({"pipeline_id": "ompl", "planner_id": "RRTConnect", "num_planning_attempts": 1,
               "allowed_planning_time": 5.0, "max_velocity_scaling_factor": 0.0,
               "workspace_parameters": {"header": {"frame_id": ""}, "min_corner": [-1, -1, -1],
                                        "max_corner": [1, 1, 1]},
               "path_constraints": {"name": "", "joint_constraints": []}})
    s, r, _, _ = _moveit_files(tmp_path, s0, r0)
    assert len(scenes.from_moveit(s, r, mesh_cache=tmp_path / "m").obstacles) == 3


def test_moveit_path_constraints_are_refused_not_ignored(tmp_path):
    s, r, s0, r0 = _moveit_files(tmp_path)
    r0["path_constraints"] = {"joint_constraints": [{"joint_name": "panda_joint1",
                                                     "position": 0.0}]}
    s, r, _, _ = _moveit_files(tmp_path, s0, r0)
    with pytest.raises(ProblemError, match=r"request0001.yaml: key 'path_constraints': path "
                                           r"and trajectory constraints are not supported"):
        scenes.from_moveit(s, r, mesh_cache=tmp_path / "m")


def test_ccdrake_scene_yaml_with_request_is_refused_clearly(tmp_path, capsys):
    s, r, _, _ = _moveit_files(tmp_path)
    scene_yaml = DATA / "franka_slot.yaml"
    assert main(["plan", str(scene_yaml), "--request", str(r), "--quiet",
                 "--out", str(tmp_path / "o.json")]) == 2
    err = capsys.readouterr().err
    assert f"{scene_yaml}: a ccdrake scene YAML" in err and "without --request" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("case", ["out=scene", "out=request", "html=scene", "html=out"])
def test_plan_refuses_to_overwrite_its_input_or_its_result(tmp_path, capsys, monkeypatch, case):
    s, r, _, _ = _moveit_files(tmp_path)
    y = tmp_path / "s.yaml"
    y.write_text((DATA / "car_gap.yaml").read_text())
    called = []
    monkeypatch.setattr("ccdrake.planner.plan", lambda *a, **k: called.append(1))
    out, html = str(tmp_path / "r.json"), None
    argv = ["plan", str(y)]
    if case == "out=scene":
        out = str(y)
    elif case == "out=request":
        argv = ["plan", str(s), "--request", str(r)]
        out = str(tmp_path / "." / "request0001.yaml")  # another spelling of the same file
    elif case == "html=scene":
        html = str(y)
    else:
        html = out
    before = {p: p.read_bytes() for p in (y, s, r)}
    assert main(argv + ["--out", out, "--quiet"] + (["--html", html] if html else [])) == 2
    err = capsys.readouterr().err
    assert ("destroy the input" in err or "the page would replace the result" in err), err
    assert not called and all(p.read_bytes() == b for p, b in before.items())


def test_two_bench_runs_on_one_out_folder_do_not_both_run(tmp_path, capsys):
    from ccdrake.bench.runner import LOCK, sweep_lock

    out = tmp_path / "sweep"
    out.mkdir()
    with sweep_lock(out):  # another sweep holds the folder (flock: per open file)
        assert main(["bench", "car_gap", "--out", str(out), "--jobs", "0"]) == 2
        err = capsys.readouterr().err
        assert f"--out {out}: another `ccdrake bench` (pid {os.getpid()}" in err
    assert not (out / "rows.jsonl").exists()
    # A lock file left by a dead process is taken over.
    (out / LOCK).write_text("pid 999999 on elsewhere\n")
    with sweep_lock(out):
        assert (out / LOCK).read_text().startswith(f"pid {os.getpid()} ")


def test_bench_empty_suite_is_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["bench", "", "--out", str(tmp_path / "o"), "--jobs", "0"]) == 2
    assert "empty SUITE" in capsys.readouterr().err


def test_generator_parameters_have_the_type_of_their_default(capsys):
    with pytest.raises(ProblemError, match=r"parameter 'ends_along_x' must be true or false "
                                           r"\(default True\); got 'sideways'"):
        scenes.load("maze", seed=0, ends_along_x="sideways")
    assert main(["plan", "maze", "--param", "ends_along_x=sideways", "--quiet"]) == 2
    assert "'ends_along_x' must be true or false" in capsys.readouterr().err


def test_scientific_numbers_without_a_dot_are_numbers_on_the_command_line():
    from ccdrake.cli import parse_overrides, parse_params

    assert parse_params(["cell=45e-2", "wall=5E-2"]) == {"cell": 0.45, "wall": 0.05}
    assert parse_overrides(["safe_distance=1e-5"]) == {"safe_distance": 1e-5}
    assert PlanSettings.from_dict(parse_overrides(["feasibility_tol=1e-5"]),
                                  source="--set").feasibility_tol == 1e-5
    assert scenes.load("maze", seed=0, **parse_params(["cell=45e-2"])).name.startswith("maze")


def test_joint_goal_beyond_its_limit_is_invalid_goal_naming_joint_value_and_limit(tmp_path):
    d = yaml.safe_load((DATA / "franka_slot.yaml").read_text())
    d["goal"] = {"any_of": [{"joints": [{"index": 3, "position": 0.2, "below": 0.01,
                                         "above": 0.01}]}]}
    f = tmp_path / "beyond.yaml"
    f.write_text(yaml.safe_dump(d))
    r = plan(scenes.load(f))
    assert r.status == PlanStatus.INVALID_GOAL and not r.stages
    assert "joint 4" in r.message and "0.2" in r.message and "-0.0698" in r.message
    problems = scenes.state_problems(scenes.load(f), collisions=False)
    assert any("joint 4" in p and "outside its limits" in p for p in problems)
    # One reachable alternative is enough: then the region is a goal like any other.
    d["goal"]["any_of"].append({"joints": [{"index": 3, "position": -2.0}]})
    f.write_text(yaml.safe_dump(d))
    assert not scenes.state_problems(scenes.load(f), collisions=False)
    # A fixed joint goal beyond its limit: the same naming.
    d["goal"] = [0.9, 0.2, 0.0, 0.2, 0.0, 2.2, 0.785]
    f.write_text(yaml.safe_dump(d))
    r = plan(scenes.load(f))
    assert r.status == PlanStatus.INVALID_GOAL
    assert "joint 4 (panda_joint4) = 0.2 is outside its limits [-3.0718, -0.0698]" in r.message


# "Raw tracebacks and hangs": the cases that are not one command line (those are the probe
# corpus of tests/test_fuzz.py, `test_probe_corpus_one_line_exit_2`).
def test_bench_skips_rows_it_does_not_recognise_with_file_and_line(tmp_path, caplog, capsys):
    from ccdrake.bench.runner import ROWS, read_rows

    out = tmp_path / "sweep"
    out.mkdir()
    good = {"problem": "car_gap", "family": "car_gap", "method": "ccdrake", "repeat": 0,
            "status": "solved", "success": True, "time": 1.0, "machine": {}}
    lines = [json.dumps(good), "42", json.dumps({"foreign": "row"}),
             json.dumps({**good, "repeat": "zero"}), json.dumps({**good, "repeat": True}), "[1, 2]"]
    rows = out / ROWS
    rows.write_bytes(("\n".join(lines) + "\n").encode() + bytes(range(128, 256)) + b"\n"
                     + b'{"cut": ')
    with caplog.at_level(logging.WARNING):
        got = read_rows(rows)
    assert got == [good]
    for line in range(2, 9):
        assert f"{rows}:{line}:" in caplog.text, line
    assert "'repeat': expected int, got 'zero'" in caplog.text
    caplog.clear()
    assert main(["bench", "report", str(out), "--no-plots"]) == 0  # the one good row
    assert (out / "report.md").is_file()
    # --resume skips the good row's task and warns about the rest; a binary rows file is no row.
    rows.write_bytes(bytes(range(128, 256)) * 4)
    with caplog.at_level(logging.WARNING):
        assert read_rows(rows) == []
    assert f"{rows}:1: row skipped: not UTF-8 text" in caplog.text
    assert main(["bench", "report", str(out)]) == 2
    assert "no rows to report" in capsys.readouterr().err


def test_bench_unreachable_scheduler_is_one_clear_error_after_a_short_timeout(tmp_path):
    pytest.importorskip("distributed")
    from ccdrake.bench.runner import BenchSettings, run_bench

    st = BenchSettings(scheduler="tcp://127.0.0.1:9", connect_timeout=1.0, progress=False)
    t0 = time.perf_counter()
    with pytest.raises(ProblemError, match=r"--scheduler tcp://127.0.0.1:9: cannot reach the "
                                           r"Dask scheduler within 1 s"):
        run_bench(["car_gap"], ["ccdrake"], tmp_path / "o", st)
    assert time.perf_counter() - t0 < 25  # not the old 30 s wait (a loose bound: shared CPU)
    with pytest.raises(SettingsError, match="expected a Dask scheduler address"):
        BenchSettings(scheduler="tcp://host:99999")


def test_relative_cache_dir_is_made_absolute(tmp_path, monkeypatch):
    from ccdrake.cache import cache_dir, cache_root

    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", "relcache")
    assert cache_root() == tmp_path / "relcache" and cache_root().is_absolute()
    assert cache_dir("moveit_meshes").as_uri().startswith("file:///")


def test_public_functions_refuse_wrong_argument_types_clearly():
    import ccdrake

    P = np.zeros((3, 3))
    with pytest.raises(ProblemError, match="scene must be a ccdrake Scene; got NoneType"):
        ccdrake.validate(None, P)
    with pytest.raises(ProblemError, match=r"load it first: ccdrake.load_scene\('car_gap'\)"):
        ccdrake.validate("car_gap", P)
    with pytest.raises(SettingsError, match="progress must be a callable taking a dict, or None; "
                                            "got int 5"):
        ccdrake.plan(scenes.load("car_gap"), progress=5)


def test_broken_stdout_pipe_is_quiet(tool_result, tmp_path):
    _, path = tool_result
    env = _subprocess_env(tmp_path)
    proc = subprocess.Popen([sys.executable, "-m", "ccdrake", "validate", str(path)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    proc.stdout.close()  # the reader (`| head -c 10`) is gone before the line is printed
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=300) == 141 and "Traceback" not in err and "BrokenPipe" not in err


# "Feedback and first impressions".
def test_plan_prints_a_set_up_line_first(capsys):
    assert main(["plan", "car_gap", "--out", os.devnull]) == 0
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("  [")]
    assert "set-up" in err[0] and "waypoints" in err[0] and "leaf set(s) to glue" in err[0]
    assert any("leaf set 1 " in ln for ln in err) and not any("leaf set 0" in ln for ln in err)


def test_stage_labels_number_leaf_sets_from_one():
    from ccdrake.result import StageRecord

    rec = StageRecord("interpolate", 0, 0.5, 1, [], "converged", 1, 0.1, 0.0, 0.0)
    assert rec.label == "leaf set 1"
    assert dataclasses.replace(rec, kind="final", leaf_set=None).label == "final"


def test_bench_progress_lines_with_an_eta_when_not_on_a_terminal(capsys):
    from ccdrake.bench.runner import _progress

    bar = _progress(3, None, "bench")  # pytest's stderr is no terminal
    for i, ok in enumerate((True, False)):
        bar.update({"method": "ccdrake", "problem": f"p/{i}", "success": ok,
                    "status": "solved" if ok else "infeasible", "time": 1.5})
    bar.close()
    lines = capsys.readouterr().err.splitlines()
    assert lines[0] == "bench: 3 task(s) to run"
    assert lines[1].startswith("[bench 1/3] ccdrake p/0: ok (1.5 s); elapsed 0:00:0")
    assert "[bench 2/3] ccdrake p/1: infeasible" in lines[2] and "ETA 0:00:0" in lines[2]
    assert _progress(3, False, "bench") is None


def test_view_says_which_url_to_open_and_how_to_stop(tool_result, monkeypatch, capsys):
    _, path = tool_result

    class FakeMeshcat:
        def web_url(self):
            return "http://localhost:7001"

    monkeypatch.setattr("pydrake.geometry.StartMeshcat", lambda: FakeMeshcat())
    monkeypatch.setattr("ccdrake.viz.animate", lambda *a, **k: None)

    def ctrl_c(_):
        raise KeyboardInterrupt

    monkeypatch.setattr("ccdrake.viz.time.sleep", ctrl_c)
    assert main(["view", str(path)]) == 0
    err = capsys.readouterr().err
    assert "open http://localhost:7001 in a browser" in err and "Ctrl-C here to stop" in err


def test_export_moveit_writes_the_usual_permissions(tool_result, tmp_path):
    from ccdrake.scenes.moveit_export import export_moveit

    result, _ = tool_result
    umask = os.umask(0)
    os.umask(umask)
    for f in export_moveit(result.scene_object(), result.path[-1], tmp_path / "m"):
        assert f.stat().st_mode & 0o777 == 0o666 & ~umask  # 0644 with the usual umask 022


def test_numba_kernels_are_cached_per_machine_by_source_and_compiling_is_announced(
        tmp_path, monkeypatch):
    import hashlib

    import numba

    from ccdrake import _jit
    from ccdrake.geometry import _compiled

    monkeypatch.setenv(_jit.ENV_VAR, str(tmp_path / "nb"))
    loc = _jit.CcdrakeCacheLocator.from_function(_compiled.gjk_batch.py_func, _compiled.__file__)
    digest = hashlib.sha256(Path(_compiled.__file__).read_bytes()).hexdigest()[:24]
    assert loc.get_cache_path() == str(tmp_path / "nb" / f"geometry._compiled-{digest}")
    assert Path(loc.get_cache_path()).is_dir()
    assert _jit.CcdrakeCacheLocator.from_function(np.linalg.norm, np.linalg.__file__) is None
    # The notice: once per process, for ccdrake's kernels only, never when loaded from cache.
    monkeypatch.setitem(_jit._STATE, "announced", False)
    said = []
    remove = _jit.on_compile(said.append)
    try:
        def not_ours(x):
            return x + 1

        numba.njit(not_ours)(1)
        assert not said

        def ours(x):
            return x + 2

        ours.__module__ = "ccdrake.geometry.fake"
        numba.njit(ours)(1)
        numba.njit(ours)(2.5)
        assert len(said) == 1 and "compiling ccdrake's numba kernels" in said[0]
    finally:
        remove()
