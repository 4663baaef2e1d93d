"""The independent path validator: dense checks against the scene's original geometry."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.robots import build_robot
from ccdrake.scenes.model import AttachedObject, Box, MeshShape, Obstacle, Scene, Sphere
from ccdrake.validation import ValidationSettings, Validator, check_state, validate

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def _pose(p=(0, 0, 0)) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    return X


def _car(obstacles=(), size=(0.4, 0.2, 0.1), **kw) -> Scene:
    return Scene(
        robot="car",
        start=[0, 0, 0],
        goal=[0, 0, 0],
        obstacles=tuple(obstacles),
        car_size=size,
        **kw,
    )


def _franka(obstacles=(), **kw) -> Scene:
    return Scene(robot="franka", start=READY, goal=READY, obstacles=tuple(obstacles), **kw)


DENSE = ValidationSettings(method="dense")


# ---------------------------------------------------------------------------- basics
@pytest.mark.parametrize("method", ["dense", "certified"])
def test_clear_path_is_valid_and_dense(method):
    table = Obstacle("table", Box((1.0, 1.0, 0.05)), _pose((0.4, 0, -0.1)))
    q1 = READY.copy()
    q1[0] = 1.0
    v = validate(_franka([table]), np.linspace(READY, q1, 5), check_ends=False,
                 settings=ValidationSettings(method=method))
    assert v.valid and v.first_violation is None and v.certified and v.method == method
    # The hand sweeps about 0.5 m: at 2 mm per check that needs more than 200 checks; the
    # certified method, far from everything, a handful.
    assert v.n_checks > 200 if method == "dense" else 2 <= v.n_checks < 50
    assert v.min_clearance == pytest.approx(0.05)  # capped at max_distance: the table is far
    assert 0 < v.min_self_clearance <= 0.05
    text = v.summary()
    assert text.startswith("VALID") and "certified" in text
    d = json.loads(json.dumps(v.as_dict()))
    assert d["valid"] is True and d["n_checks"] == v.n_checks


def test_path_through_a_box_is_rejected():
    # The ready pose's hand sits near (0.31, 0, 0.49); the box is in the way of joint 1.
    X = build_robot(_franka()).frame_pose(READY, "panda_hand")
    box = Obstacle("crate", Box((0.1, 0.1, 0.1)), _pose(X[:3, 3] + [0, 0.25, 0]))
    q1 = READY.copy()
    q1[0] = 1.2
    v = validate(_franka([box]), np.linspace(READY, q1, 8))
    assert not v.valid
    f = v.first_violation
    assert f.kind == "collision" and "crate" in f.bodies and f.depth > 0
    assert 0 < f.path_fraction < 1 and 0 <= f.waypoint < 7
    assert v.min_clearance < 0
    assert "INVALID" in v.summary() and "crate" in v.summary()


def test_graze_between_waypoints_is_caught_franka():
    # Two clear waypoints; the arm sweeps through a thin post between them.
    robot = build_robot(_franka())
    X = robot.frame_pose(READY, "panda_hand_tcp")
    post = Obstacle("post", Box((0.02, 0.02, 0.3)), _pose(X[:3, 3]))
    scene = _franka([post])
    qa, qb = READY.copy(), READY.copy()
    qa[0], qb[0] = -0.8, 0.8
    for q in (qa, qb):
        assert check_state(scene, q).valid
    v = validate(scene, np.stack([qa, qb]))
    assert not v.valid and v.first_violation.kind == "collision"
    assert 0.2 < v.first_violation.path_fraction < 0.8


def test_shallow_graze_between_waypoints_is_caught_car():
    # The car (width 0.2) drives along x; a box's face is 3 mm inside its side at x = 0 only.
    box = Obstacle("kerb", Box((0.05, 0.2, 0.2)), _pose((0.0, 0.1 - 0.003 + 0.1, 0.0)))
    path = np.array([[-1.0, 0, 0], [1.0, 0, 0]])
    scene = Scene(
        robot="car", start=path[0], goal=path[1], obstacles=(box,), car_size=(0.4, 0.2, 0.1)
    )
    assert check_state(scene, path[0]).valid and check_state(scene, path[1]).valid
    v = validate(scene, path)
    assert not v.valid
    f = v.first_violation
    assert f.kind == "collision" and f.bodies == ("car", "kerb")
    assert 0 < f.depth <= 0.003 + 1e-9  # the first touching check: the overlap is still short in x
    mid = check_state(scene, [0.0, 0.0, 0.0])
    assert mid.contacts[0].bodies == ("car", "kerb") and mid.contacts[0].depth == pytest.approx(
        0.003, abs=1e-9
    )
    # The front (x + 0.2) meets the kerb face (x = -0.025) at x = -0.225.
    assert f.path_fraction == pytest.approx((1.0 - 0.225) / 2.0, abs=0.002)


@pytest.mark.parametrize("method", ["dense", "certified"])
@pytest.mark.parametrize("seed", range(3))
def test_small_obstacle_on_a_corner_arc_is_never_missed(seed, method):
    # A 1.5 mm sphere on the arc of the car's corner while the car spins in place: with at most
    # 2 mm of corner motion per check, some check must overlap it.
    rng = np.random.default_rng(seed)
    a = rng.uniform(0.3, 0.9)
    corner = np.array([0.2, 0.1])
    r = np.linalg.norm(corner)
    phi = np.arctan2(corner[1], corner[0]) + a
    ball = Obstacle("ball", Sphere(0.0015), _pose((r * np.cos(phi), r * np.sin(phi), 0.05)))
    scene = _car([ball])
    path = np.array([[0, 0, 0.0], [0, 0, 1.2]])
    v = validate(scene, path, settings=ValidationSettings(method=method))
    assert not v.valid and v.first_violation.bodies == ("car", "ball")
    if method == "dense":
        assert v.n_checks >= r * 1.2 / 0.002
    else:  # the dense samples where the corner passes the ball, certified steps elsewhere
        assert 0 < v.n_fallback < r * 1.2 / 0.002


def test_self_collision_detected():
    folded = np.array([0.0, 0.0, 0.0, -0.1, 0.0, 0.0, 0.0])  # wrist folded onto link 5
    v = validate(_franka(), np.stack([READY, folded]))
    assert not v.valid
    f = v.first_violation
    assert f.kind == "self_collision" and "panda_link5" in f.bodies and f.depth > 0
    s = check_state(_franka(), folded)
    assert not s.valid and any(c.kind == "self_collision" for c in s.contacts)


def test_joint_limit_violation_detected():
    q = READY.copy()
    q[3] = 0.05  # joint 4's upper limit is -0.0698
    v = validate(_franka(), np.stack([READY, READY, q]))
    f = v.first_violation
    assert not v.valid and f.kind == "joint_limit"
    assert f.bodies == ("panda_joint4",) and f.waypoint == 2 and f.path_fraction == 1.0
    assert f.depth == pytest.approx(0.05 + 0.0698)
    # A tiny excess within the tolerance passes.
    q[3] = -0.0698 + 1e-9
    assert validate(_franka(), np.stack([READY, q]), check_ends=False).valid


def test_attached_object_collides_with_world_and_respects_touch_links():
    X_LO = _pose((0, 0, 0.13))
    att = AttachedObject(
        "tool",
        Box((0.02, 0.02, 0.12)),
        pose=X_LO,
        touch_links=("panda_leftfinger", "panda_rightfinger"),
    )
    robot = build_robot(_franka(attached=att))
    tip = robot.frame_pose(READY, "panda_hand") @ X_LO @ _pose((0, 0, 0.05))
    block = Obstacle("block", Box((0.04, 0.04, 0.04)), _pose(tip[:3, 3]))
    scene = _franka([block], attached=att)
    s = check_state(scene, READY)
    assert not s.valid
    assert [c.bodies for c in s.contacts if c.depth > 0] == [("attached:tool", "block")]
    # The tool overlaps the fingers (it is held), which are touch links: no self-collision.
    grip = AttachedObject(
        "tool",
        Box((0.02, 0.2, 0.12)),
        pose=_pose((0, 0, 0.1)),
        touch_links=("panda_leftfinger", "panda_rightfinger"),
    )
    assert check_state(_franka(attached=grip), READY).valid
    no_touch = AttachedObject("tool", Box((0.02, 0.2, 0.12)), pose=_pose((0, 0, 0.1)))
    s = check_state(_franka(attached=no_touch), READY)
    assert not s.valid and {c.kind for c in s.contacts} == {"self_collision"}


# ---------------------------------------------------------------------------- non-convex meshes
def _u_mesh(path, height=0.2):
    """A U prism: outer x in [-0.3, 0.3], y in [0, 0.4]; notch x in [-0.15, 0.15], y >= 0.1."""
    import trimesh

    poly = np.array(
        [
            (-0.3, 0),
            (0.3, 0),
            (0.3, 0.1),
            (0.3, 0.4),
            (0.15, 0.4),
            (0.15, 0.1),
            (-0.15, 0.1),
            (-0.15, 0.4),
            (-0.3, 0.4),
            (-0.3, 0.1),
        ]
    )
    caps = [(0, 1, 2), (0, 2, 5), (0, 5, 6), (0, 6, 9), (5, 2, 3), (5, 3, 4), (9, 6, 7), (9, 7, 8)]
    n = len(poly)
    V = np.vstack([np.c_[poly, np.full(n, -height / 2)], np.c_[poly, np.full(n, height / 2)]])
    F = [(c, b, a) for a, b, c in caps] + [(a + n, b + n, c + n) for a, b, c in caps]
    for i in range(n):
        j = (i + 1) % n
        F += [(i, j, j + n), (i, j + n, i + n)]
    mesh = trimesh.Trimesh(V, np.array(F), process=True)
    trimesh.repair.fix_normals(mesh)
    assert mesh.is_watertight and mesh.volume > 0
    mesh.export(str(path))
    return str(path)


def test_robot_in_the_notch_of_a_nonconvex_mesh_is_free(tmp_path):
    u = Obstacle("u", MeshShape(_u_mesh(tmp_path / "u.obj")), _pose())
    scene = _car([u], size=(0.1, 0.1, 0.1))
    # Inside the notch, 5 cm from every wall, yet well inside the U's convex hull.
    path = np.array([[0.0, 0.2, 0.0], [0.0, 0.3, 0.5]])
    v = validate(scene, path, check_ends=False)
    assert v.valid, v.summary()
    assert 0.04 < v.min_clearance <= 0.05 + 1e-9
    # Drake alone would use the U's convex hull, in which the car is deep inside.
    import trimesh

    hull_file = tmp_path / "u_hull.obj"
    trimesh.load(u.shape.path).convex_hull.export(str(hull_file))
    hull = Obstacle("hull", MeshShape(str(hull_file)), _pose())
    assert not validate(_car([hull], size=(0.1, 0.1, 0.1)), path, check_ends=False).valid
    # Touching an arm of the U is a collision.
    bad = validate(scene, np.array([[0.0, 0.25, 0.0], [0.12, 0.25, 0.0]]))
    assert not bad.valid and bad.first_violation.bodies == ("car", "u")
    assert bad.first_violation.depth > 0


def test_part_wholly_inside_a_nonconvex_mesh_is_caught(tmp_path):
    u = Obstacle("u", MeshShape(_u_mesh(tmp_path / "u.obj")), _pose())
    scene = _car([u], size=(0.02, 0.02, 0.02))
    # Deep inside the bottom bar (10 cm thick): no triangle is touched, the inside test fires.
    s = check_state(scene, [0.0, 0.05, 0.0])
    assert not s.valid and s.contacts[0].bodies == ("car", "u") and math.isnan(s.contacts[0].depth)
    v = validate(scene, np.array([[0.0, 0.05, 0.0], [0.05, 0.05, 0.0]]))
    assert not v.valid and v.first_violation.kind == "collision"


# ---------------------------------------------------------------------------- misuse
def test_settings_and_inputs_are_checked():
    with pytest.raises(SettingsError, match="step"):
        ValidationSettings(step=0)
    with pytest.raises(SettingsError, match="max_checks"):
        ValidationSettings(max_checks=0)
    with pytest.raises(ProblemError, match=r"\(T, 3\)"):
        validate(_car(), np.zeros((4, 7)))
    with pytest.raises(ProblemError, match="non-finite"):
        validate(_car(), np.array([[0, 0, np.nan]]))
    with pytest.raises(ProblemError, match="max_checks"):
        validate(
            _car(),
            np.array([[-5.0, 0, 0], [5.0, 0, 0]]),
            settings=ValidationSettings(max_checks=100),
        )


def test_validator_reuse_and_result_objects():
    scene = _car([Obstacle("wall", Box((0.1, 1.0, 0.2)), _pose((1.0, 0, 0)))])
    val = Validator(scene)

    class Result:
        path = np.array([[0.0, 0, 0], [0.5, 0, 0]])

    v = val.validate(Result(), ValidationSettings(max_distance=0.3, method="dense"),
                     check_ends=False)
    assert v.valid and v.min_clearance == pytest.approx(1.0 - 0.05 - 0.2 - 0.5, abs=1e-9)
    assert v.n_checks >= 0.5 / 0.002
    c = val.validate(Result(), ValidationSettings(max_distance=0.3), check_ends=False)
    assert c.valid and c.method == "certified" and c.n_checks < v.n_checks
    assert c.min_clearance == pytest.approx(v.min_clearance, abs=1e-9)
    one = val.validate(np.array([[0.0, 0.0, 0.0]]))
    assert one.valid and one.n_checks == 1


def test_whole_arm_inside_a_nonconvex_solid_is_caught(tmp_path):
    # The U scaled by 10: its bottom bar (1 m thick) swallows the whole arm, touching no triangle.
    u = Obstacle("slab", MeshShape(_u_mesh(tmp_path / "u.obj"), scale=10.0), _pose((0, -0.5, 0.5)))
    scene = _franka([u])
    s = check_state(scene, READY)
    assert not s.valid
    inner = {c.bodies[0] for c in s.contacts}
    assert {"panda_link0", "panda_hand", "panda_leftfinger"} <= inner
    assert all(c.bodies[1] == "slab" and math.isnan(c.depth) for c in s.contacts)
    q1 = READY.copy()
    q1[0] = 0.1
    v = validate(scene, np.stack([READY, q1]))
    assert not v.valid and v.first_violation.path_fraction == 0.0
    assert v.n_violations == v.n_checks


def test_winding_number_inside_test(tmp_path):
    import trimesh

    from ccdrake.robots.shapes import winding_inside

    mesh = trimesh.load(_u_mesh(tmp_path / "u.obj"))
    pts = np.array(
        [[0.0, 0.05, 0.0], [0.0, 0.25, 0.0], [-0.2, 0.3, 0.05], [0.0, 0.5, 0.0], [0, 0.05, 0.2]]
    )
    np.testing.assert_array_equal(
        winding_inside(pts, mesh.triangles), [True, False, True, False, False]
    )


# ---------------------------------------------------------------------------- nonholonomic car
def _car_to(goal, obstacles=(), **kw) -> Scene:
    """A car scene whose goal (and so its xy limits) covers the path's end."""
    return Scene(robot="car", start=[0, 0, 0], goal=goal, obstacles=tuple(obstacles),
                 car_size=(0.4, 0.2, 0.1), **kw)


def _quarter_turn(rho=1.0, n=2):
    """A forward left quarter turn of radius rho from the origin (heading +x)."""
    a = np.linspace(0.0, np.pi / 2, n)
    return np.column_stack([rho * np.sin(a), rho * (1 - np.cos(a)), a])


def test_car_arcs_are_valid_and_measured():
    v = validate(_car(turning_radius=0.5), _quarter_turn(1.0, 5), check_ends=False)
    assert v.valid, v.summary()
    assert v.max_slip < 1e-12 and v.max_curvature_ratio == pytest.approx(0.5)
    assert "max slip" in v.summary()
    # Exactly at the turning radius is allowed, 10 % tighter is not.
    assert validate(_car(turning_radius=1.0), _quarter_turn(1.0, 3), check_ends=False).valid
    bad = validate(_car(turning_radius=1.1), _quarter_turn(1.0, 3), check_ends=False)
    f = bad.first_violation
    assert not bad.valid and f.kind == "curvature" and f.waypoint == 0
    assert f.depth == pytest.approx(2 * 1.1 * np.sin(np.pi / 8) - 2 * np.sin(np.pi / 8))
    assert bad.n_violations == 2  # both steps
    # The holonomic car (no turning radius) is not checked for kinematics.
    h = validate(_car(), _quarter_turn(1.0, 3), check_ends=False)
    assert h.valid and h.max_slip is None


def test_car_slip_is_rejected_with_step_and_amount():
    P = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.4, 0.003, 0.0], [0.6, 0.003, 0.0]])
    v = validate(_car(turning_radius=0.3), P, check_ends=False)
    f = v.first_violation
    assert not v.valid and f.kind == "slip" and f.waypoint == 1
    assert f.depth == pytest.approx(0.003, rel=1e-3) and f.bodies == ("car",)
    assert "slip" in v.summary() and "segment 1" in v.summary()
    # Within the tolerance it passes; a looser tolerance is a setting.
    assert validate(_car(turning_radius=0.3), P, settings=ValidationSettings(slip_tolerance=0.01), check_ends=False).valid


def test_dubins_car_may_not_back_up():
    P = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.1, 0.0, 0.0]])
    assert validate(_car(turning_radius=0.3), P, check_ends=False).valid  # Reeds-Shepp: a cusp is fine
    v = validate(_car(turning_radius=0.3, reverse=False), P, check_ends=False)
    assert not v.valid and v.first_violation.kind == "reverse" and v.first_violation.waypoint == 1
    assert v.first_violation.depth == pytest.approx(0.2)


def test_car_sweep_is_checked_along_the_arc_not_the_chord():
    # One quarter-turn step of radius 1: the arc bulges to (0.707, 0.293) at its middle, the
    # straight joint-space segment passes (0.5, 0.5). A post near the arc's middle is clipped by
    # the car on the arc and missed by the car on the straight segment.
    post = Obstacle("post", Box((0.05, 0.05, 0.3)), _pose((0.75, 0.25, 0.0)))
    P = _quarter_turn(1.0, 2)
    arc = validate(_car_to(P[-1], [post], turning_radius=0.5), P)
    assert not arc.valid and arc.first_violation.kind == "collision"
    assert arc.first_violation.bodies == ("car", "post")
    assert 0.2 < arc.first_violation.path_fraction < 0.8
    line = validate(_car_to(P[-1], [post]), P)  # the holonomic car moves along the segment
    assert line.valid, line.summary()


def test_arc_motion_matches_the_planner_arcs_and_ends_at_the_waypoints():
    from ccdrake.nonholonomic import arc_points
    from ccdrake.validation import arc_motion

    rng = np.random.default_rng(2)
    P = np.cumsum(rng.normal(scale=0.2, size=(6, 3)), axis=0)  # slips: spread linearly
    u = np.linspace(0, 5, 57)
    np.testing.assert_allclose(arc_motion(P, u), arc_points(P, u), atol=1e-12)
    np.testing.assert_allclose(arc_motion(P, np.arange(6.0)), P, atol=1e-12)


def test_car_step_turns_are_wrapped_headings():
    # A heading stored wrapped to [-pi, pi) jumps by 2 pi between waypoints: the step turns by
    # the small angle, and the motion follows that arc.
    from ccdrake.validation import arc_motion

    a = np.linspace(np.pi - 0.2, np.pi + 0.2, 5)
    P = np.column_stack([np.cos(a - np.pi / 2), np.sin(a - np.pi / 2), a])  # unit circle, CCW
    W = P.copy()
    W[:, 2] = (W[:, 2] + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(np.diff(W[:, 2])).max() > 6.0
    scene = _car(turning_radius=0.5)
    assert validate(scene, W, check_ends=False).valid
    u = np.linspace(0, 4, 17)
    np.testing.assert_allclose(arc_motion(W, u)[:, :2], arc_motion(P, u)[:, :2], atol=1e-12)
