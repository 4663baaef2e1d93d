"""ccdrake.bench: the method interface, CHOMP, OMPL, the judge, suites, runner, report, CLI."""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from ccdrake.bench import MethodResult, get_method, method_names
from ccdrake.bench.methods import Method
from ccdrake.errors import ProblemError, SettingsError, SolverNotFound
from ccdrake.scenes import Box, Obstacle, Scene, dump

ROOT = Path(__file__).resolve().parents[1]
HAS_OMPL = importlib.util.find_spec("ompl") is not None
HAS_DASK = importlib.util.find_spec("distributed") is not None
needs_ompl = pytest.mark.skipif(not HAS_OMPL, reason="ompl not installed (pip install -e '.[bench]')")


@pytest.fixture(autouse=True)
def private_cache_root(tmp_path, monkeypatch):
    """Nothing a test runs may write to the user's ~/.cache."""
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path / "cache"))


def _pose(x, y, z):
    X = np.eye(4)
    X[:3, 3] = [x, y, z]
    return X


def tiny_car(name="tiny-car", dy=0.05) -> Scene:
    """The car from (0, 0, 0) to (2, 0, 0) past one box just off the straight line."""
    return Scene(robot="car", start=np.zeros(3), goal=np.array([2.0, 0.0, 0.0]),
                 obstacles=(Obstacle("block", Box((0.3, 0.3, 0.3)), _pose(1.0, dy, 0.15)),),
                 name=name, safe_distance=0.01)


@pytest.fixture
def tiny_files(tmp_path):
    a = dump(tiny_car("tiny-a", 0.05), tmp_path / "tiny_a.yaml")
    b = dump(tiny_car("tiny-b", -0.08), tmp_path / "tiny_b.yaml")
    return [str(a), str(b)]


# ---------------------------------------------------------------------------- methods
def test_every_method_name_builds_and_follows_the_interface():
    names = method_names()
    assert {"ccdrake", "no-interpolation", "kto", "chomp"} <= set(names)
    if HAS_OMPL:
        assert "ompl:RRTConnect" in names and "ompl:BITstar" in names
    for n in names:
        m = get_method(n)
        assert isinstance(m, Method) and m.name == n
        assert dataclasses.is_dataclass(m.settings)


def test_unknown_methods_and_settings_are_clear_errors():
    with pytest.raises(SolverNotFound, match="unknown method 'rrt'"):
        get_method("rrt")
    with pytest.raises(SettingsError, match=r"unknown setting\(s\) \['nope'\]"):
        get_method("chomp", {"nope": 1})
    with pytest.raises(SettingsError, match="waypoints"):
        get_method("chomp", {"waypoints": 2})
    with pytest.raises(SettingsError, match="interpolation"):
        get_method("ccdrake", {"interpolation": False})
    if HAS_OMPL:
        with pytest.raises(SolverNotFound, match="not in the OMPL wheel"):
            get_method("ompl:BiTRRT")
        with pytest.raises(SolverNotFound, match="available: ompl:RRTConnect"):
            get_method("ompl:NoSuch")


def test_method_result_claims_only_a_solved_path():
    assert MethodResult("solved", path=np.zeros((2, 3))).claimed
    assert not MethodResult("solved").claimed
    assert not MethodResult("time_limit", path=np.zeros((2, 3))).claimed


# ---------------------------------------------------------------------------- judge
def test_judge_rejects_a_path_that_does_not_start_at_the_start():
    from ccdrake.bench.judge import judge

    sc = tiny_car()
    # AORRTC's trap (PEERS.md): an "exact" zero-length path [goal, goal].
    j = judge(sc, MethodResult("solved", path=np.array([sc.goal, sc.goal])))
    assert j["validated"] and not j["endpoints_ok"] and not j["success"]
    assert j["start_error"] == pytest.approx(2.0)
    # The heading counts modulo 2 pi for the car.
    P = np.array([sc.start, [1.0, -0.5, 0.0], sc.goal + [0, 0, 2 * math.pi]])
    j = judge(sc, MethodResult("solved", path=P, time=1.0), time_limit=2.0)
    assert j["endpoints_ok"] and j["goal_error"] < 1e-12
    assert j["success"] == j["validated"]
    assert j["path_length_cartesian"] == pytest.approx(2 * math.hypot(1.0, 0.5), rel=1e-6)
    # Overrunning the time limit fails like a timeout.
    j = judge(sc, MethodResult("solved", path=P, time=3.0), time_limit=2.0)
    assert not j["within_time"] and not j["success"]


# ---------------------------------------------------------------------------- CHOMP
def test_chomp_obstacle_cost_is_c1_and_its_derivative_matches():
    from ccdrake.bench.chomp import obstacle_cost

    eps = 0.03
    d = np.linspace(-0.05, 0.06, 1101)
    c, g = obstacle_cost(d, eps)
    h = 1e-7
    fd = (obstacle_cost(d + h, eps)[0] - obstacle_cost(d - h, eps)[0]) / (2 * h)
    assert np.allclose(g, fd, atol=1e-5)
    for knot in (0.0, eps):  # continuous value and slope at the knots
        lo, hi = obstacle_cost(np.array([knot - 1e-9, knot + 1e-9]), eps)
        assert abs(lo[0] - lo[1]) < 1e-8 and abs(hi[0] - hi[1]) < 1e-6
    assert np.all(c >= 0) and np.all(c[d > eps] == 0)


def test_chomp_covariant_step_spreads_a_local_push_smoothly():
    from scipy.linalg import cho_factor

    from ccdrake.bench.chomp import covariant_step, smoothness_matrix

    N = 21
    A = smoothness_matrix(N)
    g = np.zeros((N, 1))
    g[10] = -1.0  # push waypoint 10 up
    step = covariant_step(g, cho_factor(A), 1.0, 10.0)[:, 0]
    assert np.all(step > 0) and np.argmax(step) == 10  # every waypoint moves, the pushed most
    assert np.all(np.diff(step[:11]) > 0) and np.all(np.diff(step[10:]) < 0)
    capped = covariant_step(g, cho_factor(A), 1.0, 0.01)
    assert np.abs(capped).max() == pytest.approx(0.01)


def test_chomp_solves_the_tiny_car_problem_and_the_validator_agrees():
    from ccdrake.bench.judge import judge

    sc = tiny_car()
    res = get_method("chomp").solve(sc, 10.0, 0)
    assert res.status == "solved" and res.claimed
    assert res.path.shape == (48, 3)
    assert np.array_equal(res.path[0], sc.start) and np.array_equal(res.path[-1], sc.goal)
    assert res.info["iterations"] >= 1  # the straight line hits the block: CHOMP had to bend it
    j = judge(sc, res, time_limit=10.0)
    assert j["success"], j["violation"]


# ---------------------------------------------------------------------------- OMPL
@needs_ompl
def test_ompl_rrtconnect_solves_the_tiny_car_problem_in_se2():
    from ccdrake.bench.judge import judge

    sc = tiny_car()
    res = get_method("ompl:RRTConnect").solve(sc, 5.0, 7)
    assert res.claimed, res.message
    assert res.info["space"] == "se2" and res.info["edge_step"] == 0.002
    assert np.array_equal(res.path[0], sc.start)
    assert judge(sc, res, time_limit=5.0)["success"]


@needs_ompl
def test_ompl_same_seed_same_path_and_reeds_shepp_for_a_car_with_a_turning_radius():
    sc = tiny_car()
    a = get_method("ompl:RRTConnect", {"simplify": False}).solve(sc, 5.0, 11)
    b = get_method("ompl:RRTConnect", {"simplify": False}).solve(sc, 5.0, 11)
    assert a.claimed and np.array_equal(a.path, b.path)
    object.__setattr__(sc, "turning_radius", 0.5)  # as the car scenes of the maze issue carry
    from ccdrake.bench.judge import judge

    res = get_method("ompl:RRTConnect").solve(sc, 5.0, 3)
    assert res.claimed and res.info["space"] == "reeds_shepp"
    assert res.info["turning_radius"] == 0.5
    j = judge(sc, res, time_limit=5.0)
    assert j["endpoints_ok"] and j["success"], j["violation"]


@needs_ompl
def test_ompl_optimizing_planner_stops_at_its_first_solution():
    res = get_method("ompl:BITstar", {"simplify": False}).solve(tiny_car(), 30.0, 3)
    assert res.claimed and res.info["planner_status"] == "Exact solution"
    assert res.time < 15.0  # without the cost threshold it runs the full 30 s (PEERS.md)


@needs_ompl
def test_ompl_reports_an_invalid_start():
    sc = dataclasses.replace(tiny_car(), start=np.array([1.0, 0.05, 0.0]))  # inside the block
    res = get_method("ompl:RRTConnect").solve(sc, 1.0, 1)
    assert res.status == "invalid_start" and not res.claimed


# ---------------------------------------------------------------------------- KTO
def test_kto_returns_a_result_with_its_attempts():
    res = get_method("kto", {"attempts": [[6, 10]]}).solve(tiny_car(), 5.0, 0)
    assert res.status in ("solved", "infeasible", "time_limit")
    assert res.info["attempts"][0]["control_points"] == 6
    assert res.path is not None and res.path.shape == (200, 3)


# ---------------------------------------------------------------------------- suites
def test_suite_specs():
    from ccdrake.bench.suites import load_suite, parse_seeds

    assert parse_seeds("0-3,7,2") == [0, 1, 2, 3, 7]
    with pytest.raises(ProblemError, match="ranges like 0-29"):
        parse_seeds("a-b")
    with pytest.raises(ProblemError, match="family 'maze-x' is neither a registered generator"):
        load_suite("maze-x:0-3")
    with pytest.raises(ProblemError, match="needs seeds"):
        load_suite("tool-extraction")
    probs = load_suite("tool-extraction:0-1")
    assert [p.id for p in probs] == ["tool-extraction/0000", "tool-extraction/0001"]
    assert {p.family for p in probs} == {"tool-extraction"}
    (p,) = load_suite("car_gap")
    assert p.id == "car_gap" and p.scene["scene"]["robot"] == "car"


def test_motionbenchmaker_folder_suite():
    from ccdrake.bench.suites import load_suite
    from ccdrake.scenes.moveit import default_mbm_dir

    root = default_mbm_dir()
    if root is None or not root.is_dir():
        pytest.skip("MotionBenchMaker data not found")
    probs = load_suite(f"{root / 'box_panda'}:1-2")
    assert [p.id for p in probs] == ["box_panda/0001", "box_panda/0002"]
    assert {p.family for p in probs} == {"box_panda"}


def test_scene_carried_by_value_with_its_mesh(tmp_path):
    from ccdrake.bench.suites import pack_scene, unpack_scene
    from ccdrake.scenes import load

    sc = load("franka_wedge")
    packed = json.loads(json.dumps(pack_scene(sc)))  # what crosses the wire
    (name,) = packed["meshes"]
    # A worker without the file: rename it in the message, as if the path did not exist there.
    gone = str(tmp_path / "elsewhere" / Path(name).name)
    packed["meshes"] = {gone: packed["meshes"][name]}
    for o in packed["scene"]["obstacles"]:
        if o["shape"]["type"] == "mesh":
            o["shape"]["file"] = gone
    back = unpack_scene(packed)
    (mesh,) = [o.shape for o in back.obstacles if o.shape.kind == "mesh"]
    assert Path(mesh.path).is_file() and "bench_meshes" in mesh.path
    assert Path(mesh.path).read_bytes() == Path(name).read_bytes()


# ---------------------------------------------------------------------------- runner
def _rows(path):
    from ccdrake.bench.runner import read_rows

    return read_rows(Path(path) / "rows.jsonl")


def test_runner_writes_rows_and_resumes(tiny_files, tmp_path):
    from ccdrake.bench.runner import BenchSettings, comparable, run_bench

    out = tmp_path / "sweep"
    st = BenchSettings(timeout=5.0, jobs=0, progress=False)
    rows = run_bench(tiny_files, ["chomp", "ccdrake"], out, st)
    assert len(rows) == 4
    assert {(r["problem"], r["method"]) for r in rows} == {
        (p, m) for p in ("tiny-a", "tiny-b") for m in ("chomp", "ccdrake")}
    for r in rows:
        assert r["success"] and r["validated"] and r["endpoints_ok"]
        assert r["time"] > 0 and r["time_task"] >= r["time"] and r["machine"]["cores"]
        assert r["settings"]
    with pytest.raises(ProblemError, match="--resume"):
        run_bench(tiny_files, ["chomp"], out, st)
    # Interrupted: keep one row and half of the next line; resume re-runs only what is missing.
    lines = (out / "rows.jsonl").read_text().splitlines()
    (out / "rows.jsonl").write_text(lines[0] + "\n" + lines[1][:40])
    again = run_bench(tiny_files, ["chomp", "ccdrake"], out,
                      dataclasses.replace(st, resume=True))
    assert len(again) == 4
    assert sorted(json.dumps(comparable(r), sort_keys=True) for r in again) == sorted(
        json.dumps(comparable(r), sort_keys=True) for r in rows)
    sweeps = json.loads((out / "sweeps.json").read_text())
    assert [s["rows_written"] for s in sweeps] == [4, 3]
    assert 0 <= sweeps[0]["overhead"]["fraction"] < 1


def test_runner_local_worker_process(tiny_files, tmp_path, monkeypatch):
    from ccdrake.bench.runner import BenchSettings, run_bench

    monkeypatch.setenv("PYTHONPATH", str(ROOT))
    rows = run_bench(tiny_files[:1], ["chomp"], tmp_path / "w",
                     BenchSettings(timeout=5.0, jobs=1, progress=False))
    assert len(rows) == 1 and rows[0]["success"] and rows[0]["worker"] != os.getpid()


def test_pose_goal_problems_give_the_baselines_ccdrakes_final_configuration(tmp_path):
    from ccdrake.bench.runner import BenchSettings, run_bench
    from ccdrake.scenes import PoseGoal
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.785])
    q1 = np.array([0.4, -0.2, 0.1, -1.9, 0.0, 1.8, 0.785])
    from ccdrake.robots import build_robot

    sc0 = Scene(robot="franka", start=q0, goal=q1, name="pose")
    X = build_robot(sc0).frame_pose(q1, "panda_hand_tcp")
    sc = dataclasses.replace(sc0, goal=PoseGoal(X))
    f = dump(sc, tmp_path / "pose.yaml")
    rows = run_bench([str(f)], ["chomp"], tmp_path / "p",
                     BenchSettings(timeout=20.0, jobs=0, progress=False))
    goals = [json.loads(line) for line in (tmp_path / "p" / "goals.jsonl").read_text().splitlines()]
    assert goals[0]["success"] and len(goals[0]["goal"]) == 7
    (row,) = rows
    assert row["goal_source"] == "ccdrake" and row["success"]


@pytest.mark.skipif(not HAS_DASK, reason="dask.distributed not installed")
def test_dask_local_cluster_rows_equal_a_serial_run(tiny_files, tmp_path, monkeypatch):
    from distributed import LocalCluster

    from ccdrake.bench.runner import BenchSettings, comparable, run_bench

    monkeypatch.setenv("PYTHONPATH", str(ROOT))  # workers import this checkout's ccdrake
    methods = ["ccdrake", "chomp"]
    serial = run_bench(tiny_files, methods, tmp_path / "serial",
                       BenchSettings(timeout=10.0, jobs=0, progress=False))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        dist = run_bench(tiny_files, methods, tmp_path / "dask",
                         BenchSettings(timeout=10.0, scheduler=cluster.scheduler_address,
                                       progress=False))
    def key(r):
        return (r["problem"], r["method"], r["repeat"])

    assert len(dist) == len(serial) == 4
    assert {r["worker"] for r in dist}.isdisjoint({os.getpid()})
    a = [comparable(r) for r in sorted(serial, key=key)]
    b = [comparable(r) for r in sorted(dist, key=key)]
    assert a == b
    sweeps = json.loads((tmp_path / "dask" / "sweeps.json").read_text())
    assert sweeps[0]["overhead"]["workers"] == 2


# ---------------------------------------------------------------------------- report
def _synthetic_rows():
    rows = []
    rng = np.random.default_rng(0)
    for i in range(6):
        for m, p_ok, t in (("ccdrake", 1.0, 0.6), ("ompl:RRTConnect", 0.5, 4.0), ("kto", 0.0, 2.0)):
            ok = bool(rng.uniform() < p_ok) if p_ok not in (0.0, 1.0) else bool(p_ok)
            time_ = t * (1 + 0.1 * i) if ok or m == "kto" else 10.0
            rows.append({"problem": f"tool-extraction/{i:04d}", "family": "tool-extraction",
                         "method": m, "repeat": 0, "timeout": 10.0, "status": "solved" if ok else "time_limit",
                         "success": ok, "claimed": ok, "validated": ok, "time": time_,
                         "time_first": None, "path_length_joint": 1.0 if ok else None,
                         "path_length_cartesian": 0.5 if ok else None, "min_clearance": 0.001,
                         "machine": {"cpu": "test", "cores": 2}})
    return rows


def test_report_tables_and_plots_from_synthetic_rows(tmp_path):
    from ccdrake.bench.report import summarize, write_report

    rows = _synthetic_rows()
    (tmp_path / "rows.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    paths = write_report(tmp_path)
    md = paths["report"].read_text()
    s = {x["method"]: x for x in summarize(rows)}
    assert s["ccdrake"]["success"] == 6 and s["kto"]["success"] == 0
    times = [r["time"] for r in rows if r["method"] == "ccdrake"]
    assert s["ccdrake"]["total_mean"] == pytest.approx(np.mean(times))
    assert s["ccdrake"]["total_std"] == pytest.approx(np.std(times))
    line = next(ln for ln in md.splitlines() if ln.startswith("| ccdrake |"))
    assert f"6/6 | {np.mean(times):.2f} ± {np.std(times):.2f}" in line
    assert "| ompl:BiTRRT | unavailable (not in the OMPL wheel)" in md
    assert "Table III" in md and "| Proposed | 30/30 | 6.52 ± 0.69" in md
    assert "| BiTRRT | 19/30 | 30.33 ± 14.23 | 23.15 ± 12.80 | unavailable" in md
    assert "vs best OMPL planner ompl:RRTConnect" in md
    csv_lines = paths["csv"].read_text().splitlines()
    assert csv_lines[0].startswith("family,method,timeout,n,success")
    assert any(ln.startswith("tool-extraction,ccdrake,10.0,6,6") for ln in csv_lines)
    assert len(paths["plots"]) == 2
    for p in paths["plots"]:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paper_tables_follow_the_protocol_of_each_family():
    """Table I compares on the dish-rack scenes, Table II on their exported found goals (the
    paper hands the found goal to the baselines), Table III on tool extraction."""
    from ccdrake.bench.paper import tables_for

    assert tables_for("dish-rack") == ["I", "II"]  # a dish-rack sweep with baselines is Table II
    assert tables_for("dish_rack_export") == ["II"]
    assert tables_for("tool-extraction-hard") == ["III"]
    assert tables_for("box_panda") == []


def test_report_of_an_empty_folder_is_an_error(tmp_path):
    from ccdrake.bench.report import write_report

    with pytest.raises(ProblemError, match="no rows"):
        write_report(tmp_path)


# ---------------------------------------------------------------------------- CLI
def test_cli_bench_and_bench_report(tiny_files, tmp_path, capsys):
    from ccdrake.cli import main

    out = tmp_path / "cli"
    assert main(["bench", tiny_files[0], "--methods", "chomp", "--jobs", "0", "--out", str(out),
                 "--timeout", "5", "--no-plots", "--set", "chomp.waypoints=32"]) == 0
    assert "1 row(s)" in capsys.readouterr().out
    (row,) = _rows(out)
    assert row["settings"]["waypoints"] == 32 and row["success"]
    assert main(["bench", "report", str(out)]) == 0
    assert (out / "plots" / "success_tiny-a.png").is_file()
    assert main(["bench", "nosuch:0-2", "--out", str(tmp_path / "x")]) == 2
    assert "family 'nosuch'" in capsys.readouterr().err
    assert main(["bench", tiny_files[0], "--methods", "rrt", "--out", str(tmp_path / "y")]) == 2
    assert main(["bench", tiny_files[0], "--set", "chomp.nope=1", "--methods", "chomp",
                 "--out", str(tmp_path / "z")]) == 2
    assert "unknown setting(s) ['nope']" in capsys.readouterr().err


def test_cli_plan_moveit_request_and_folder_problem(tmp_path, capsys):
    from test_moveit import box_object, planning_scene, request, write_pair

    from ccdrake.cli import main
    from ccdrake.result import Result

    fam = tmp_path / "mbm" / "wall_panda"
    fam.mkdir(parents=True)
    s, r = write_pair(fam, planning_scene([box_object(position=(0.9, 0.0, 0.3))]), request(),
                      stem="0003")
    out = tmp_path / "r.json"
    code = main(["plan", str(s), "--request", str(r), "--out", str(out), "--quiet"])
    res = Result.load(out)
    assert code == (0 if res.success else 1) and res.scene["obstacles"][0]["id"] == "wall"
    assert res.success
    code = main(["plan", str(tmp_path / "mbm"), "--problem", "3", "--out", str(out), "--quiet"])
    assert code == 0 and "wall_panda/0003" in capsys.readouterr().out
    assert main(["plan", str(tmp_path / "mbm"), "--problem", "9", "--quiet",
                 "--out", str(out)]) == 2
    assert "no scene/request pair number 9" in capsys.readouterr().err
    assert main(["plan", str(s), "--request", str(tmp_path / "none.yaml"), "--quiet"]) == 2


@needs_ompl
def test_ompl_state_checker_is_compiled_and_sees_the_validators_geometry():
    """Issue 20: the default checker is Drake's HasCollisions on the validator's collision
    geometry; where it and the old numpy checker (the decomposition, primitives as containing
    polytopes) disagree, it agrees with the validator."""
    from ccdrake.bench.ompl import OmplSettings, _DrakeChecker, make_checker
    from ccdrake.scenes import load
    from ccdrake.validation import check_state

    scene = load("franka_slot")
    assert OmplSettings().checker == "drake"
    drake = make_checker(scene, OmplSettings())
    old = make_checker(scene, OmplSettings(checker="python"))
    assert isinstance(drake, _DrakeChecker) and not isinstance(old, _DrakeChecker)
    rng = np.random.default_rng(0)
    Q = rng.uniform(drake.lo, drake.hi, size=(300, 7))
    Q[0] = scene.start
    a, b = drake.valid(Q), old.valid(Q)
    assert a[0] and b[0] and 0.1 < a.mean() < 0.95
    assert np.mean(a != b) < 0.05
    for i in np.flatnonzero(a != b)[:10]:
        assert a[i] == check_state(scene, Q[i]).valid
    outside = Q[:2].copy()
    outside[:, 3] = 0.5  # beyond joint 4's upper limit
    assert not drake.valid(outside).any()
    with pytest.raises(SettingsError, match="checker"):
        OmplSettings(checker="fcl")
