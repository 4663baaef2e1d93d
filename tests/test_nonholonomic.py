"""Nonholonomic car kinematics (`ccdrake.nonholonomic`): rows, Jacobians, arcs, the program."""

from __future__ import annotations

import numpy as np
import pytest

import ccdrake.nonholonomic as mut
from ccdrake.errors import ProblemError


def _fd_jacobian(f, P, h=1e-6):
    x = P.reshape(-1)
    cols = []
    for j in range(x.size):
        e = np.zeros_like(x)
        e[j] = h
        cols.append((f((x + e).reshape(P.shape)) - f((x - e).reshape(P.shape))) / (2 * h))
    return np.stack(cols, axis=1)


def _circle_path(center, rho, a0, a1, n, *, left=True, forward=True):
    """Waypoints on a circle of radius rho, polar angle a0 -> a1, heading tangent to it."""
    a = np.linspace(a0, a1, n)
    p = np.asarray(center) + rho * np.stack([np.cos(a), np.sin(a)], axis=1)
    # Moving counter-clockwise (a increasing) the tangent is a + pi/2.
    th = a + np.pi / 2 if a1 > a0 else a - np.pi / 2
    if not forward:
        th = th + np.pi
    return np.column_stack([p, th])


@pytest.mark.parametrize("reverse", [True, False])
@pytest.mark.parametrize("max_turn", [mut.DEFAULT_MAX_TURN, None])
def test_jacobian_matches_finite_differences(reverse, max_turn):
    rng = np.random.default_rng(3)
    P = np.cumsum(rng.normal(scale=0.2, size=(9, 3)), axis=0)
    kin = mut.CarKinematics(0.25, reverse=reverse, max_turn=max_turn)
    J = kin.jacobian(P).toarray()
    assert J.shape == (kin.num_rows(9), 27)
    np.testing.assert_allclose(J, _fd_jacobian(kin.residuals, P), atol=1e-7)
    lo, hi = kin.bounds(9)
    assert lo.shape == hi.shape == (kin.num_rows(9),)


def test_residuals_on_arcs_lines_and_bad_steps():
    kin = mut.CarKinematics(0.5, reverse=False, max_turn=None)
    m = 6
    # A circle of radius 1 driven forward: no slip, curvature rows slack (1/1 < 1/0.5).
    P = _circle_path((0.3, -0.2), 1.0, 0.0, 1.2, m + 1)
    c = kin.residuals(P)
    np.testing.assert_allclose(c[:m], 0.0, atol=1e-12)
    assert np.all(c[m:] > 0)
    # The same circle at radius 0.4 < R: a curvature row is violated, slip still 0.
    Q = _circle_path((0.0, 0.0), 0.4, 0.0, 1.2, m + 1)
    c = kin.residuals(Q)
    np.testing.assert_allclose(c[:m], 0.0, atol=1e-12)
    assert np.all(np.minimum(c[m:2 * m], c[2 * m:]) < 0)
    # Sideways motion: the slip is the displacement, sign by the left normal.
    S = np.array([[0.0, 0.0, 0.0], [0.0, 0.05, 0.0]])
    st = mut.step_kinematics(S)
    assert st.slip[0] == pytest.approx(0.05) and st.longitudinal[0] == pytest.approx(0.0)
    # Reversing along a line: the Dubins car rejects it (both curvature rows < 0), the
    # Reeds-Shepp car accepts it.
    B = np.array([[0.0, 0.0, 0.0], [-0.1, 0.0, 0.0]])
    assert np.all(kin.residuals(B)[1:] < 0)
    rs = mut.CarKinematics(0.5, reverse=True, max_turn=None)
    np.testing.assert_allclose(rs.residuals(B), [0.0, 0.1, 0.1])
    # Turning on the spot violates both for either car.
    spin = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.3]])
    assert min(rs.residuals(spin)[1:]) < 0 and min(kin.residuals(spin)[1:]) < 0
    # The turn rows bound each step.
    tk = mut.CarKinematics(0.5, max_turn=0.5)
    lo, hi = tk.bounds(2)
    assert tk.residuals(spin)[3] == pytest.approx(0.3) and lo[3] == -0.5 and hi[3] == 0.5


def test_curvature_rows_are_exact_at_the_turning_radius():
    # A step on a circle of radius exactly R puts the tighter curvature row at 0 (not only for
    # small angles: a quarter turn in one step).
    R = 0.25
    kin = mut.CarKinematics(R, max_turn=None)
    P = _circle_path((1.0, 2.0), R, -0.3, -0.3 + np.pi / 2, 2)
    c = kin.residuals(P)
    assert min(c[1], c[2]) == pytest.approx(0.0, abs=1e-12)
    assert mut.step_kinematics(P).curvature[0] == pytest.approx(1 / R)


def _unicycle(q0, arc_length, turn, n=20001):
    """Integrate x' = cos th, y' = sin th, th' = turn / arc_length over the arc (midpoint rule)."""
    s = np.linspace(0.0, arc_length, n)
    th = q0[2] + turn * s / arc_length
    ds = np.diff(s)
    thm = 0.5 * (th[1:] + th[:-1])
    x = q0[0] + np.concatenate([[0.0], np.cumsum(np.cos(thm) * ds)])
    y = q0[1] + np.concatenate([[0.0], np.cumsum(np.sin(thm) * ds)])
    return np.column_stack([x, y, th])


@pytest.mark.parametrize("k, turn", [(0.4, 1.1), (0.3, -0.7), (-0.35, 0.9), (0.5, 0.0)])
def test_arc_points_follow_the_unicycle(k, turn):
    q0 = np.array([0.2, -0.1, 0.4])
    ref = _unicycle(q0, k, turn)
    P = np.array([q0, ref[-1]])
    assert mut.step_kinematics(P).slip[0] == pytest.approx(0.0, abs=1e-7)
    assert mut.step_kinematics(P).arc_length[0] == pytest.approx(k, rel=1e-6)
    lam = np.linspace(0, 1, 11)
    got = mut.arc_points(P, lam)
    want = ref[np.round(lam * (len(ref) - 1)).astype(int)]
    np.testing.assert_allclose(got, want, atol=1e-6)


def test_densify_and_resample_keep_a_feasible_path_feasible():
    kin = mut.CarKinematics(0.3, reverse=True)
    P = np.vstack([_circle_path((0, 0), 0.5, 0.0, 1.0, 6), _circle_path((0, 0), 0.5, 1.0, 1.6, 4)[1:]])
    assert kin.violation(P) < 1e-12
    D = mut.densify(P)
    assert D.shape == (2 * len(P) - 1, 3)
    np.testing.assert_array_equal(D[0::2], P)
    assert kin.violation(D) < 1e-12
    S = mut.resample(P, 25)
    assert S.shape == (25, 3) and kin.violation(S) < 1e-10
    np.testing.assert_array_equal(S[[0, -1]], P[[0, -1]])
    np.testing.assert_allclose(mut.arc_length(S).sum(), mut.arc_length(P).sum(), rtol=1e-9)


def test_initial_path_drives_along_the_line():
    P = mut.initial_path([0, 0, 0], [1, 1, 0], 6)
    np.testing.assert_allclose(P[1:-1, 2], np.pi / 4)
    st = mut.step_kinematics(P)
    np.testing.assert_allclose(st.slip[1:-1], 0.0, atol=1e-12)
    # Backwards, a Reeds-Shepp car backs up; a Dubins car turns round.
    B = mut.initial_path([0, 0, 0], [-1, -0.2, 0], 5)
    assert np.all(mut.step_kinematics(B).longitudinal[1:-1] < 0)
    Bd = mut.initial_path([0, 0, 0], [-1, -0.2, 0], 5, reverse=False)
    assert np.all(mut.step_kinematics(Bd).longitudinal[1:-1] > 0)


def test_bad_inputs_raise():
    with pytest.raises(ProblemError, match="turning_radius"):
        mut.CarKinematics(0.0)
    with pytest.raises(ProblemError, match="max_turn"):
        mut.CarKinematics(0.2, max_turn=4.0)
    with pytest.raises(ProblemError, match=r"\(T, 3\)"):
        mut.step_kinematics(np.zeros((4, 2)))


def test_drake_evaluator_gradient_is_the_jacobian():
    from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

    rng = np.random.default_rng(1)
    P = np.cumsum(rng.normal(scale=0.1, size=(7, 3)), axis=0)
    kin = mut.CarKinematics(0.25, reverse=True)
    x = P.reshape(-1)
    np.testing.assert_allclose(kin.drake_eval(x), kin.residuals(P))
    ad = kin.drake_eval(InitializeAutoDiff(x).reshape(-1))
    np.testing.assert_allclose(ExtractValue(ad).reshape(-1), kin.residuals(P))
    np.testing.assert_allclose(ExtractGradient(ad), kin.jacobian(P).toarray())


# ---------------------------------------------------------------------------- the program
@pytest.fixture(scope="module")
def box_car():
    """A 3 x 3 maze's outer walls only (its V_init): the straight start-goal line is free of
    them but drives sideways, so only the kinematics make the problem non-trivial."""
    import dataclasses

    from ccdrake.collision import CollisionModel
    from ccdrake.geometry.decompose import decompose_scene
    from ccdrake.robots import build_robot
    from ccdrake.scenes.maze import maze_scene

    scene = maze_scene(0, cells=3)
    scene = dataclasses.replace(scene, obstacles=scene.obstacles[:4])  # south, north, west, east
    robot = build_robot(scene)
    col = CollisionModel(robot, decompose_scene(scene))
    return scene, robot, col


def _problem(scene, robot, col, T):
    from ccdrake.environment import Environment
    from ccdrake.program import PathTemplate

    return PathTemplate(scene, robot, col, T, scene.safe_distance).stage(Environment.of(range(4)))


def test_program_has_the_kinematic_constraint(box_car):
    scene, robot, col = box_car
    pb = _problem(scene, robot, col, 12)
    from ccdrake.program import KINEMATICS
    from ccdrake.solvers.nlp import ProgramNlp

    kin = pb.template.kinematics
    assert kin is not None and KINEMATICS in pb.constraint_routes
    descs = [b.evaluator().get_description() for b in pb.prog.GetAllConstraints()]
    assert KINEMATICS in descs
    nlp = ProgramNlp(pb.prog, pb.constraint_routes, pb.cost_routes)
    X = pb.template.straight_line()
    c, J, lo, hi = nlp.constraints(nlp.reduce(X.reshape(-1)))
    n_kin = kin.num_rows(12)
    assert J.shape == (c.size, nlp.n) and c.size >= n_kin
    klo, khi = kin.bounds(12)
    np.testing.assert_array_equal(lo[-n_kin:], klo)
    np.testing.assert_array_equal(hi[-n_kin:], khi)
    # The straight diagonal slips: the equality rows are violated.
    assert np.max(np.abs(c[-n_kin:][: 11])) > 0.01
    # The holonomic car has no such rows.
    import dataclasses

    holo = dataclasses.replace(scene, turning_radius=None)
    assert _problem(holo, robot, col, 12).template.kinematics is None


def test_snopt_solves_the_car_program(box_car):
    import dataclasses

    from pydrake.solvers import SnoptSolver

    from ccdrake.validation import validate

    scene, robot, col = box_car
    pb = _problem(scene, robot, col, 24)
    X0 = mut.initial_path(scene.start, scene.goal, 24)  # along the diagonal, ends slipping
    kin = pb.template.kinematics
    assert kin.violation(X0) > 0.05
    res = SnoptSolver().Solve(pb.prog, X0.reshape(-1))
    assert res.is_success(), res.get_solution_result()
    X = res.GetSolution(pb.X)
    assert kin.violation(X) < 1e-6
    assert pb.max_violation(X) <= 1e-6
    np.testing.assert_allclose(X[[0, -1]], [scene.start, scene.goal], atol=1e-9)
    # Our validator agrees (along the arcs, against the same four walls).
    v = validate(scene, X)
    assert v.valid, v.summary()
    assert v.max_slip < 1e-5 and v.max_curvature_ratio <= 1 + 1e-4
    # And the same program with the car forward-only.
    dub = dataclasses.replace(scene, reverse=False)
    pd = _problem(dub, robot, col, 24)
    rd = SnoptSolver().Solve(pd.prog, X.reshape(-1))
    assert rd.is_success(), rd.get_solution_result()
    assert np.all(mut.step_kinematics(rd.GetSolution(pd.X)).longitudinal > -1e-6)


def test_bulge_bounds_the_body_leaving_the_chord_hull():
    # A step on an arc of radius 0.3 turning 0.6 rad; body points within 0.17 m of the centre.
    kin = mut.CarKinematics(0.25, body_radius=0.17)
    P = _circle_path((0.0, 0.0), 0.3, 0.0, 0.6, 2)
    b = kin.bulge(P)[0]
    # Sample body points on the circle of radius 0.17 about the car: their distance to the chord
    # between their end positions never exceeds the bound.
    lam = np.linspace(0, 1, 201)
    Q = mut.arc_points(P, lam)
    ang = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    worst = 0.0
    for a in ang:
        off = 0.17 * np.array([np.cos(a), np.sin(a)])
        c, s = np.cos(Q[:, 2]), np.sin(Q[:, 2])
        pts = Q[:, :2] + np.column_stack([c * off[0] - s * off[1], s * off[0] + c * off[1]])
        p0, p1 = pts[0], pts[-1]
        u = (p1 - p0) / np.linalg.norm(p1 - p0)
        dev = np.abs((pts - p0) @ np.array([-u[1], u[0]]))
        worst = max(worst, dev.max())
    assert 0.5 * b < worst <= b
    assert kin.bulge(np.array([[0, 0, 0.0], [0.1, 0, 0.0]]))[0] == 0.0
