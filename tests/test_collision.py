"""Batched collision queries on the Franka: gradients, Drake cross-check near contact, interpolation."""

import numpy as np
import pytest

from ccdrake.collision import FIXED, INTERPOLATED, SELF, CollisionModel, CollisionSettings
from ccdrake.environment import Environment
from ccdrake.geometry.interpolate import front_alpha
from ccdrake.geometry import ExponentialShaping
from ccdrake.geometry.decompose import box_polytope
from ccdrake.robots import build_robot
from ccdrake.scenes.model import Box, Obstacle, Scene
from ccdrake.validation import Validator

Q_READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def _pose(p):
    T = np.eye(4)
    T[:3, 3] = p
    return T


@pytest.fixture(scope="module")
def setup():
    rng = np.random.default_rng(0)
    obstacles = []
    for i in range(12):
        c = rng.uniform([-0.7, -0.7, 0.05], [0.7, 0.7, 1.0])
        if np.linalg.norm(c[:2]) < 0.25:
            c[0] += 0.5
        obstacles.append(Obstacle(f"b{i}", Box(tuple(rng.uniform(0.05, 0.25, 3))), _pose(c)))
    scene = Scene("franka", Q_READY, Q_READY, tuple(obstacles))
    robot = build_robot(scene)
    objects = [box_polytope(o.shape.size, o.pose, name=o.id) for o in obstacles]
    return scene, robot, objects


def _value(cm, q, kind, piece, other, d_hat=0.01):
    c = cm.query(q[None], d_hat)
    m = (c.kind == kind) & (c.piece == piece) & (c.other == other)
    return c.value[m][0] if m.any() else np.nan


def test_gradients_match_finite_differences(setup):
    scene, robot, objects = setup
    cm = CollisionModel(robot, objects, CollisionSettings(contact_vertices=0))  # one row per pair
    rng = np.random.default_rng(1)
    Q = np.clip(Q_READY + rng.normal(size=(16, 7)) * 0.5, robot.lower, robot.upper)
    c = cm.query(Q, 0.01)
    assert (c.kind == FIXED).sum() > 10 and np.any(c.value < 0) and np.any(c.value > 0)
    h = 1e-6
    errs_sep, errs_pen = [], []
    for i in range(len(c)):
        t, p, o, k = c.waypoint[i], c.piece[i], c.other[i], c.kind[i]
        fd = np.array([(_value(cm, Q[t] + h * e, k, p, o) - _value(cm, Q[t] - h * e, k, p, o)) / (2 * h)
                       for e in np.eye(7)])
        if np.all(np.isfinite(fd)):
            (errs_sep if c.value[i] > 0 else errs_pen).append(np.abs(fd - c.grad[i]).max())
        if len(errs_sep) + len(errs_pen) >= 40:
            break
    assert np.max(errs_sep) < 1e-5
    # Penetration: exact except at kinks (axis or feature switches, face-face contact).
    assert np.median(errs_pen) < 1e-5


def test_matches_drake_scenegraph_near_contact(setup):
    scene, robot, objects = setup
    cm = CollisionModel(robot, objects)
    val = Validator(scene, robot)
    rng = np.random.default_rng(2)
    compared = 0
    for _ in range(60):
        q = np.clip(Q_READY + rng.normal(size=7) * 0.6, robot.lower, robot.upper)
        c = cm.query(q[None], 0.0, margin=0.02)
        ours = {}
        for i in np.flatnonzero((c.kind == FIXED) & (c.value > 1e-4)):
            key = (robot.pieces[c.piece[i]].body, objects[c.other[i]].name)
            ours[key] = min(ours.get(key, np.inf), c.value[i])
        for is_self, la, lb, d in val._pairs(q, 0.02):
            if is_self or d < 1e-4:
                continue
            key = (la, lb)
            if key not in ours:
                continue
            if "finger" in la:  # our finger piece is the hull of Drake's four finger boxes
                assert ours[key] <= d + 1e-9, key
            else:
                assert ours[key] == pytest.approx(d, abs=2e-6), key
                compared += 1
    assert compared >= 5


def test_interpolated_rows_reduce_to_fixed_at_the_ends(setup):
    scene, robot, objects = setup
    f = ExponentialShaping(20.0)
    cm = CollisionModel(robot, objects)
    rng = np.random.default_rng(3)
    Q = np.clip(Q_READY + rng.normal(size=(24, 7)) * 0.5, robot.lower, robot.upper)
    parent, leaf = 0, 1
    ref_leaf = cm.query(Q, 0.01, env=Environment.of([leaf]))
    c = cm.query(Q, 0.01, env=Environment.of([], [(parent, leaf)], 1.0, f))
    assert not np.any(c.kind == FIXED) and np.any(c.kind == INTERPOLATED)
    for i in np.flatnonzero((c.kind == INTERPOLATED) & (c.value > 0.0)):
        m = (ref_leaf.waypoint == c.waypoint[i]) & (ref_leaf.piece == c.piece[i])
        if m.any() and ref_leaf.value[m][0] > 0:
            # Frank-Wolfe values are upper bounds of the exact minimum (GJK here), within 0.3 mm.
            exact = float(f.value(ref_leaf.value[m][0]))
            assert exact - 1e-9 <= c.value[i] <= exact + 3e-4
    # Thresholds are shaped: f(d_hat).
    np.testing.assert_allclose(c.threshold[c.kind == INTERPOLATED], f.threshold(0.01))


def test_self_collision_rows_and_environment_in_place(setup):
    scene, robot, objects = setup
    cm = CollisionModel(robot, objects)
    folded = Q_READY.copy()
    folded[5] = robot.lower[5]
    folded[3] = robot.upper[3]
    c = cm.query(np.stack([Q_READY, folded]), 0.01)
    assert np.any(c.kind == SELF)
    c2 = cm.query(np.stack([Q_READY, folded]), 0.01, env=Environment.of([]))
    assert not np.any(c2.kind == FIXED)  # no fixed objects after the in-place update


def test_front_alpha_schedule():
    parent = box_polytope((1.0, 0.1, 0.3), _pose([0.5, 0.05, 0.15]))
    leaf = box_polytope((0.1, 0.5, 0.3), _pose([0.5, 0.35, 0.15]))
    f = ExponentialShaping(20.0)
    tau = np.linspace(0, 1, 9)
    a = front_alpha(parent, leaf, f, tau)
    assert a[0] == 0.0 and a[-1] == 1.0 and np.all(np.diff(a) > 0)
    # The front (zero level along the leaf's axis) advances about evenly in tau.
    from ccdrake.geometry import interpolated_sdf
    y = np.linspace(0.1, 0.6, 2001)
    pts = np.c_[np.full_like(y, 0.5), y, np.full_like(y, 0.15)]
    fronts = [y[interpolated_sdf(parent, leaf, ai, pts, f)[0] <= 0].max() for ai in a[1:-1]]
    steps = np.diff(fronts)
    assert steps.min() > 0.3 * steps.max()


def test_support_plane_rows_bound_the_pair_distance(setup):
    scene, robot, objects = setup
    rng = np.random.default_rng(5)
    Q = np.clip(Q_READY + rng.normal(size=(16, 7)) * 0.5, robot.lower, robot.upper)
    plain = CollisionModel(robot, objects, CollisionSettings(contact_vertices=0)).query(Q, 0.01)
    extra = CollisionModel(robot, objects, CollisionSettings(contact_vertices=4, contact_band=0.01)).query(Q, 0.01)
    assert len(extra) > len(plain)
    best = {}
    for t, p, o, v in zip(plain.waypoint, plain.piece, plain.other, plain.value):
        best[(t, p, o)] = v
    for t, p, o, v, k in zip(extra.waypoint, extra.piece, extra.other, extra.value, extra.kind):
        if k == FIXED:
            assert v >= best[(t, p, o)] - 1e-12  # never tighter than the distance at this path
            assert v <= best[(t, p, o)] + 0.01 + 1e-12  # within the band
    # Analytic Jacobians agree with Drake's per-waypoint ones.
    poses = robot.body_poses(Q)
    ja = robot.joint_axes(Q)
    t = extra.waypoint
    b = np.array([robot.pieces[p].body_index for p in extra.piece])
    J = robot.point_jacobians_batch(ja, t, b, extra.point)
    i = 3
    pB = poses[t[i], b[i], :3, :3].T @ (extra.point[i] - poses[t[i], b[i], :3, 3])
    np.testing.assert_allclose(J[i], robot.point_jacobians(Q[t[i]], [b[i]], pB[None])[0], atol=1e-12)


def test_overlapping_rows_match_per_pair_sat_on_hulls(setup):
    """Waypoint, self-collision and swept-hull rows of overlapping pairs (measured by the
    batched compiled kernels) against `sat_penetration` per pair (swept: on the Qhull hull of
    the two placements)."""
    from ccdrake.geometry import ConvexObject
    from ccdrake.geometry.distance import sat_penetration

    scene, robot, objects = setup
    cm = CollisionModel(robot, objects, CollisionSettings(contact_vertices=0))
    rng = np.random.default_rng(7)
    Q = np.clip(Q_READY + np.cumsum(rng.normal(size=(24, 7)) * 0.12, axis=0), robot.lower, robot.upper)
    c = cm.query(Q, 0.01, segments=True)
    poses = robot.body_poses(Q)
    pieces = robot.pieces
    n_way = n_self = n_seg = 0
    for i in np.flatnonzero(c.value < 0):
        t, p, o = c.waypoint[i], c.piece[i], c.other[i]
        Xa = poses[t, pieces[p].body_index]
        if c.waypoint_b[i] < 0 and c.kind[i] == FIXED:
            pen = sat_penetration(pieces[p].shape, objects[o], Xa)
            n_way += 1
        elif c.waypoint_b[i] < 0 and c.kind[i] == SELF:
            Xb = poses[t, pieces[o].body_index]
            pen = sat_penetration(pieces[p].shape, pieces[o].shape, np.linalg.solve(Xb, Xa))
            pen.normal[0] = Xb[:3, :3] @ pen.normal[0]
            n_self += 1
        elif c.kind[i] == FIXED:  # a swept hull between t and t + 1
            X2 = poses[t + 1, pieces[p].body_index]
            v = pieces[p].shape.vertices
            pts = np.concatenate([v @ Xa[:3, :3].T + Xa[:3, 3], v @ X2[:3, :3].T + X2[:3, 3]])
            pen = sat_penetration(ConvexObject.from_points(pts), objects[o], np.eye(4))
            n_seg += 1
        else:
            continue
        assert c.value[i] == pytest.approx(pen.distance[0], abs=1e-12)
        np.testing.assert_allclose(c.normal[i], pen.normal[0], atol=1e-9)
    assert n_way > 5 and n_self > 5 and n_seg > 5, (n_way, n_self, n_seg)
    assert cm.n_fallback == 0
