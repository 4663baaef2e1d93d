"""End to end: Algorithm 2 on the small planar gap and on one tool-extraction seed."""

import dataclasses
import importlib
import json

import numpy as np
import pytest

import ccdrake
from ccdrake.errors import SettingsError
from ccdrake.planner import PlanSettings, plan
from ccdrake.result import PlanStatus, Result
from ccdrake.scenes import load
from ccdrake.validation import validate


@pytest.fixture(scope="module")
def car_result():
    return plan(load("car_gap"))


def test_car_gap_solves_and_validates(car_result):
    r = car_result
    assert r.status == PlanStatus.SOLVED and r.success and bool(r)
    scene = load("car_gap")
    val = validate(scene, r.path)  # independent check, again
    assert val.valid and val.min_clearance > 0
    assert r.n_objects == 5 and r.n_initial == 1
    kinds = [s.kind for s in r.stages]
    assert kinds[0] == "initial" and "interpolate" in kinds and kinds[-1] in ("final", "refine")
    # The straight line collides, so the continuation had to move the path.
    assert not validate(scene, np.linspace(scene.start, scene.goal, 32)).valid
    for key in ("decomposition", "sequencing", "collision", "qp", "validation", "total"):
        assert key in r.timings


def test_result_json_round_trip(car_result, tmp_path):
    p = car_result.save(tmp_path / "r.json")
    d = json.loads(p.read_text())
    assert d["status"] == "solved" and d["success"] is True and d["scene"]["robot"] == "car"
    back = Result.load(p)
    np.testing.assert_allclose(back.path, car_result.path)
    assert back.success and validate(back.scene_object(), back.path).valid
    assert back.settings["waypoints"] == 32


def test_cli_validate_and_plan(car_result, tmp_path, capsys):
    from ccdrake.cli import main

    p = car_result.save(tmp_path / "r.json")
    assert main(["validate", str(p)]) == 0
    assert "VALID" in capsys.readouterr().out.upper()
    bad = Result.from_dict(car_result.to_dict())
    bad.path = np.linspace(load("car_gap").start, load("car_gap").goal, 10)
    q = bad.save(tmp_path / "bad.json")
    assert main(["validate", str(q)]) == 1


def test_tool_extraction_one_seed_end_to_end():
    scene = load("tool-extraction", seed=0)
    r = plan(scene)
    assert r.success, r.message
    assert validate(scene, r.path).valid
    assert r.n_initial < r.n_objects  # leaf sets were glued by interpolation


def test_no_interpolation_mode_reports_a_status():
    scene = load("car_gap")
    r = plan(scene, PlanSettings(interpolation=False, time_limit=20))
    assert r.method == "no-interpolation" and r.n_initial == r.n_objects
    assert isinstance(r.status, PlanStatus)
    assert r.success == (r.status == PlanStatus.SOLVED)
    if r.success:
        assert validate(scene, r.path).valid


def test_invalid_start_is_a_status_not_an_exception():
    scene = load("car_gap")
    bad = dataclasses.replace(scene, start=np.array([1.0, 0.3, 0.0]))  # inside slit_north
    r = plan(bad)
    assert r.status == PlanStatus.INVALID_START and not r.success and r.path is None
    assert "slit_north" in r.message


def test_goal_closer_than_safe_distance_is_ramped():
    scene = load("car_gap")
    # Goal 3 mm from the end wall (car half length 0.2, wall face at x = 2.5), d_hat = 10 mm.
    near = dataclasses.replace(scene, goal=np.array([2.297, 0.0, 0.0]))
    r = plan(near)
    assert r.success, r.message
    assert r.end_handling["relaxed_goal"] and not r.end_handling["relaxed_start"]
    assert 0 < r.end_handling["goal_clearance"] < scene.safe_distance


def test_settings_validation():
    with pytest.raises(SettingsError, match="waypoints"):
        PlanSettings(waypoints=2)
    with pytest.raises(SettingsError, match="alpha_schedule"):
        PlanSettings(alpha_schedule="log")
    with pytest.raises(SettingsError, match="unknown planner setting 'speed'"):
        PlanSettings.from_dict({"speed": 3})
    with pytest.raises(SettingsError, match=r"key 'sqp.iters': unknown SQPSettings setting"):
        PlanSettings.from_dict({"sqp": {"iters": 3}})
    s = PlanSettings.from_dict({"waypoints": 20, "sqp": {"max_iter": 7}})
    assert s.waypoints == 20 and s.stage_sqp.max_iter == 7 and s.final_sqp.max_iter == 7
    # Stage and final SQP are layers of their own; ``sqp`` sets both, their own keys win.
    s = PlanSettings.from_dict({"sqp": {"max_iter": 7, "admm": {"rho": 0.2}},
                                "final_sqp": {"max_iter": 9, "admm": {"max_iter": 50}}})
    assert (s.stage_sqp.max_iter, s.final_sqp.max_iter) == (7, 9)
    assert s.final_sqp.admm.rho == 0.2 and s.final_sqp.admm.max_iter == 50
    assert s.stage_sqp.stop_when_feasible and not s.final_sqp.stop_when_feasible
    with pytest.raises(SettingsError, match=r"key 'stage_max_iter': renamed; set "
                                            r"'stage_sqp.max_iter'"):
        PlanSettings.from_dict({"stage_max_iter": 3})
    assert json.dumps(s.as_dict(), default=str)


def test_front_door_is_public():
    assert ccdrake.plan is plan and ccdrake.PlanStatus is PlanStatus
    scene = load("car_gap")
    # ccdrake.validate is the public function (the module is ccdrake.validation).
    importlib.import_module("ccdrake.validation")  # the module must not shadow the function

    assert ccdrake.validate(scene, [scene.start, scene.start], check_ends=False).valid
    assert not ccdrake.validate(scene, [scene.start, scene.start]).valid  # misses the goal
    assert not ccdrake.validate(scene, np.linspace(scene.start, scene.goal, 8)).valid


def test_alpha_steps_shrink_only_for_leaf_violations(monkeypatch):
    """A failed stage halves the alpha step only when the leaf objects are what is violated."""
    from ccdrake import planner as mut

    p = mut._Planner(load("car_gap"), PlanSettings(), None, 0.0)
    p.t0 = __import__("time").perf_counter()
    calls = []

    def fake_stage(template, X, kind, k, alphas, env, interp, tau=None, force=False):
        calls.append(tau)
        return X, False, None  # every subproblem "fails"

    class Col:
        objects = None

    class Pb:
        collision = Col()

    monkeypatch.setattr(p, "_stage", fake_stage)
    s = dataclasses.replace(PlanSettings(), alpha_schedule="uniform", alpha_step=0.25)
    p.s = s
    monkeypatch.setattr(p, "_interpolated_violated", lambda stage, X: False)
    p._leaf_set(Pb(), np.zeros((3, 3)), 0, [0], [(0, 1)])
    assert calls == [0.25, 0.5, 0.75, 1.0]  # fixed geometry violated: no retries
    calls.clear()
    monkeypatch.setattr(p, "_interpolated_violated", lambda stage, X: True)
    p._leaf_set(Pb(), np.zeros((3, 3)), 0, [0], [(0, 1)])
    assert calls[:3] == [0.25, 0.125, 0.0625]  # leaf violated: halve and retry
    assert len(calls) > 10


def test_iteration_limit_status():
    # Without interpolation and one QP solve, the straight line through the slit stays infeasible.
    settings = PlanSettings.from_dict({"interpolation": False, "final_sqp": {"max_iter": 1},
                                         "max_refinements": 0})
    r = plan(load("car_gap"), settings)
    assert r.status == PlanStatus.ITERATION_LIMIT and not r.success
    assert r.stages[-1].kind == "final" and r.stages[-1].status == "iteration_limit"
    assert r.stages[-1].violation > 0.01


def test_time_limit_stops_the_sqp_inside_a_stage():
    """The clock is read after every QP, not only between stages: with a budget that is gone
    before the first QP ends, every solved stage stops after one QP and the plan says so."""
    r = plan(load("car_gap"), {"time_limit": 1e-3, "skip_feasible": False})
    solved = [st for st in r.stages if not st.skipped]
    assert solved and all(st.iterations <= 1 for st in solved)
    assert "stopped" in {st.status for st in solved}
    assert r.status in (PlanStatus.TIME_LIMIT, PlanStatus.SOLVED)
    assert r.success == (r.status == PlanStatus.SOLVED)


def test_cli_plan_with_overrides(tmp_path, capsys):
    from ccdrake.cli import main, parse_overrides

    assert parse_overrides(["waypoints=20", "sqp.max_iter=7", "shaping=linear"]) == {
        "waypoints": 20, "sqp": {"max_iter": 7}, "shaping": "linear"}
    out = tmp_path / "r.json"
    assert main(["plan", "car_gap", "--out", str(out), "--quiet", "--set", "waypoints=20"]) == 0
    r = Result.load(out)
    assert r.success and r.path.shape[0] == 20 and r.settings["waypoints"] == 20
    assert "solved" in capsys.readouterr().out
    assert main(["plan", "car_gap", "--out", str(out), "--set", "speed=3"]) == 2
    assert "unknown planner setting 'speed'" in capsys.readouterr().err
    assert main(["plan", "car_gap", "--out", str(out), "--set", "waypoints"]) == 2
