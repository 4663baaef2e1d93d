"""The path program is a real Drake MathematicalProgram: SNOPT solves the very same program."""

import numpy as np
import pytest
from pydrake.solvers import SnoptSolver

from ccdrake.collision import CollisionModel
from ccdrake.geometry.decompose import decompose_scene
from ccdrake.program import PathProblem
from ccdrake.robots import build_robot
from ccdrake.scenes import load
from ccdrake.solvers import SqpSolver


@pytest.fixture(scope="module")
def car_problem():
    scene = load("car_gap")
    robot = build_robot(scene)
    objects = decompose_scene(scene)
    col = CollisionModel(robot, objects)
    names = [o.name for o in objects]
    col.set_environment([names.index("slit_north")])  # the straight line crosses it
    return scene, col, PathProblem(scene, robot, col, 10, scene.safe_distance)


def test_drake_constraint_is_min_of_rows(car_problem):
    scene, col, pb = car_problem
    X = pb.straight_line()
    c, J = pb.constraint.rows(X)
    out = pb.constraint.drake_eval(X.reshape(-1))
    assert out.shape == (pb.constraint.num_outputs(),)
    assert out.min() == pytest.approx(c.min()) and c.min() < 0
    # AutoDiff path gives the row gradient of the active slot.
    from pydrake.autodiffutils import ExtractGradient, InitializeAutoDiff

    ad = pb.constraint.drake_eval(InitializeAutoDiff(X.reshape(-1)).reshape(-1))
    g = ExtractGradient(ad)
    k = int(np.argmin(out))
    assert np.allclose(g[k], J.toarray()[int(np.argmin(c))])


def test_snopt_solves_the_same_program(car_problem):
    scene, col, pb = car_problem
    X0 = pb.straight_line()
    res = SnoptSolver().Solve(pb.prog, X0.reshape(-1))
    assert res.is_success(), res.get_solution_result()
    X = res.GetSolution(pb.X)
    c, _ = pb.constraint.rows(X)
    assert c.min() >= -1e-6
    np.testing.assert_allclose(X[0], scene.start)
    np.testing.assert_allclose(X[-1], scene.goal)


def test_our_sqp_on_the_drake_program_matches_the_matrix_view(car_problem):
    scene, col, pb = car_problem
    # A shallow start (2 cm into the slit's tip): our SQP pushes it out. (From the straight line
    # at full depth it stalls, as TrajOpt-style solvers do: that is what the continuation is for.)
    X0 = pb.straight_line()
    X0[1:-1, 1] = 0.05
    ours = SqpSolver().solve_model(pb.nlp(), pb.nlp().reduce(X0))
    assert ours.feasible
    X = pb.nlp().full(ours.x)
    c, _ = pb.constraint.rows(X)
    assert c.min() >= -1e-5
    # Cost of eq. (7) from both views agrees.
    assert pb.nlp().cost(ours.x)[0] == pytest.approx(float(np.sum(np.diff(X, axis=0) ** 2)), rel=1e-9)
