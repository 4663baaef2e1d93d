"""Each stage is one Drake MathematicalProgram: our SQP (through Drake's solver interface) and
SNOPT solve the very same statement."""

import numpy as np
import pytest
from pydrake.autodiffutils import ExtractGradient, InitializeAutoDiff
from pydrake.solvers import SnoptSolver

from ccdrake.collision import CollisionModel
from ccdrake.environment import Environment
from ccdrake.geometry.decompose import decompose_scene
from ccdrake.program import COLLISION, PathTemplate
from ccdrake.robots import build_robot
from ccdrake.scenes import load
from ccdrake.solvers import SqpSolver
from ccdrake.solvers.nlp import ProgramNlp


@pytest.fixture(scope="module")
def car_stage():
    scene = load("car_gap")
    robot = build_robot(scene)
    objects = decompose_scene(scene)
    col = CollisionModel(robot, objects)
    names = [o.name for o in objects]
    tp = PathTemplate(scene, robot, col, 10, scene.safe_distance)
    stage = tp.stage(Environment.of([names.index("slit_north")]))  # the straight line crosses it
    return scene, tp, stage


def test_a_stage_is_its_own_program(car_stage):
    scene, tp, stage = car_stage
    descs = [b.evaluator().get_description() for b in stage.prog.GetAllConstraints()]
    assert COLLISION in descs
    # The template itself carries no collision constraint; another stage is another program.
    assert COLLISION not in [b.evaluator().get_description() for b in tp.prog.GetAllConstraints()]
    other = tp.stage(Environment.of([]))
    assert other.prog is not stage.prog and other.env != stage.env
    X = tp.straight_line()
    assert stage.max_violation(X) > 0.01 and other.max_violation(X) == 0.0


def test_drake_constraint_is_min_of_rows(car_stage):
    scene, tp, stage = car_stage
    X = tp.straight_line()
    rows = stage.collision.rows(X.reshape(-1))
    out = stage.collision.drake_eval(X.reshape(-1))
    assert out.shape == (stage.collision.num_outputs(),)
    assert out.min() == pytest.approx(rows.c.min()) and rows.c.min() < 0
    assert rows.keys.shape == rows.c.shape and np.unique(rows.keys).size == rows.keys.size
    # AutoDiff path gives the row gradient of the active slot.
    ad = stage.collision.drake_eval(InitializeAutoDiff(X.reshape(-1)).reshape(-1))
    g = ExtractGradient(ad)
    k = int(np.argmin(out))
    assert np.allclose(g[k], rows.J.toarray()[int(np.argmin(rows.c))])


def test_snopt_solves_the_same_program(car_stage):
    scene, tp, stage = car_stage
    X0 = tp.straight_line()
    res = SnoptSolver().Solve(stage.prog, X0.reshape(-1))
    assert res.is_success(), res.get_solution_result()
    X = res.GetSolution(stage.X)
    assert stage.max_violation(X) <= 1e-6
    np.testing.assert_allclose(X[0], scene.start)
    np.testing.assert_allclose(X[-1], scene.goal)


def test_our_sqp_and_snopt_solve_the_same_stage(car_stage):
    scene, tp, stage = car_stage
    # A shallow start (2 cm into the slit's tip): both push it out. (From the straight line at
    # full depth our SQP stalls, as TrajOpt-style solvers do: that is what the continuation is for.)
    X0 = tp.straight_line()
    X0[1:-1, 1] = 0.05
    solver = SqpSolver(fast_constraints=stage.constraint_routes, fast_costs=stage.cost_routes)
    ours = solver.Solve(stage.prog, X0.reshape(-1))
    det = solver.last_details
    assert det.feasible and ours.get_solution_result().name == "kSolutionFound"
    X = ours.GetSolution(stage.X)
    assert stage.max_violation(X) <= 1e-5
    np.testing.assert_allclose(X[[0, -1]], [scene.start, scene.goal])
    cost = float(np.sum(np.diff(X, axis=0) ** 2))
    assert det.cost == pytest.approx(cost, rel=1e-9)  # eq. (7), from the program's costs
    snopt = SnoptSolver().Solve(stage.prog, X0.reshape(-1))
    assert snopt.is_success()
    Xs = snopt.GetSolution(stage.X)
    # Both find a feasible local minimum of the same program; from the same start they agree
    # on the cost to a few percent (different methods, different stopping rules).
    assert stage.max_violation(Xs) <= 1e-5
    assert cost == pytest.approx(float(np.sum(np.diff(Xs, axis=0) ** 2)), rel=0.05)


def test_fixed_variables_are_eliminated(car_stage):
    scene, tp, stage = car_stage
    model = ProgramNlp(stage.prog, stage.constraint_routes, stage.cost_routes)
    assert model.n == (tp.T - 2) * tp.n  # start and (joint) goal fixed by their bounds
    X = tp.straight_line()
    np.testing.assert_array_equal(model.full(model.reduce(X.reshape(-1))), X.reshape(-1))
    rows = model.constraints(model.reduce(X.reshape(-1)))
    assert rows.J.shape == (rows.c.size, model.n) and model.row_blocks[0][0] == COLLISION


@pytest.fixture(scope="module")
def wedge_stage():
    scene = load("franka_wedge")  # pose goal: X_T is free, the task cost pulls it
    robot = build_robot(scene)
    col = CollisionModel(robot, decompose_scene(scene))
    tp = PathTemplate(scene, robot, col, 8, scene.safe_distance, path_length_weight=2.0)
    return scene, robot, tp, tp.stage(Environment.everything(len(col.objects)))


def test_cost_gradient_with_pose_goal_and_path_length(wedge_stage):
    scene, robot, tp, stage = wedge_stage
    nlp = ProgramNlp(stage.prog, stage.constraint_routes, stage.cost_routes)
    assert nlp.n == 7 * 7  # start fixed, the other 7 waypoints free
    rng = np.random.default_rng(0)
    X = np.clip(tp.straight_line(np.array(scene.start) + 0.3) + rng.normal(size=(8, 7)) * 0.05,
                robot.lower, robot.upper)
    x = nlp.reduce(X.reshape(-1))
    f, g, H = nlp.cost(x)
    h = 1e-6
    fd = np.array([(nlp.cost(x + h * e)[0] - nlp.cost(x - h * e)[0]) / (2 * h)
                   for e in np.eye(nlp.n)])
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-6)
    assert np.all(np.linalg.eigvalsh(H.toarray()) >= -1e-9)  # Gauss-Newton model is PSD
    # Drake's view of the program (AutoDiff through every cost binding) is the same function.
    full = nlp.full(x)
    total, grad = 0.0, np.zeros(full.size)
    for b in stage.prog.GetAllCosts():
        idx = np.asarray(stage.prog.FindDecisionVariableIndices(b.variables()))
        y = b.evaluator().Eval(InitializeAutoDiff(full[idx]))
        total += float(np.sum([v.value() for v in np.atleast_1d(y)]))
        np.add.at(grad, idx, np.sum(ExtractGradient(np.atleast_1d(y)), axis=0))
    assert total == pytest.approx(f, rel=1e-12)
    np.testing.assert_allclose(grad[nlp.free], g, rtol=1e-9, atol=1e-12)


def test_pose_goal_plan_reaches_the_pose():
    from ccdrake.planner import plan

    scene = load("franka_wedge")
    r = plan(scene)
    assert r.success, r.message
    robot = build_robot(scene)
    X = robot.frame_pose(r.path[-1], scene.goal.frame)
    assert np.linalg.norm(X[:3, 3] - scene.goal.pose[:3, 3]) < 0.02
