"""The compiled pieces of a collision query against their numpy / Drake twins: forward
kinematics of the robot's tree, gradient rows, placement and bounds, broadphase, support-plane
rows, GJK on vertex sets read in place, Frank-Wolfe over compact vertex sets."""

import numpy as np
import pytest

from ccdrake.collision import CollisionModel, _box, _support_vertices
from ccdrake.geometry import ConvexObject, ExponentialShaping
from ccdrake.geometry._query import gather_sets, support_rows
from ccdrake.geometry.distance import frank_wolfe_interpolated, gjk_distance, gjk_distance_indexed
from ccdrake.geometry.primitives import box_polytope
from ccdrake.robots import build_robot
from ccdrake.robots.chain import KinematicChain
from ccdrake.scenes.model import Scene

Q_READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


@pytest.fixture(scope="module")
def franka():
    return build_robot(Scene("franka", Q_READY, Q_READY))


def _configs(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.lower, robot.upper, size=(n, robot.n_dof))


def test_chain_poses_and_axes_match_drake(franka):
    chain = KinematicChain.of(franka)
    assert chain is not None
    Q = _configs(franka, 20, seed=1)
    P, ax, org = chain.poses(Q, axes=True)
    np.testing.assert_allclose(P, franka.body_poses(Q), atol=1e-12)
    ref = franka.joint_axes(Q)
    np.testing.assert_allclose(ax, ref[0], atol=1e-12)
    np.testing.assert_allclose(org, ref[1], atol=1e-12)


def test_chain_gradients_match_drake_jacobians(franka):
    chain = KinematicChain.of(franka)
    Q = _configs(franka, 6, seed=2)
    _, ax, org = chain.poses(Q, axes=True)
    rng = np.random.default_rng(3)
    R = 40
    t = rng.integers(0, 6, R)
    b = rng.integers(0, len(franka.bodies), R)
    poses = franka.body_poses(Q)
    pB = rng.normal(size=(R, 3)) * 0.1
    pW = np.einsum("rij,rj->ri", poses[t, b, :3, :3], pB) + poses[t, b, :3, 3]
    n = rng.normal(size=(R, 3))
    scale = rng.uniform(0.2, 1.0, R)
    g = chain.gradients(ax, org, t, b, pW, n, scale)
    for r in range(R):
        J = franka.point_jacobians(Q[t[r]], [b[r]], pB[r][None])[0]
        np.testing.assert_allclose(g[r], scale[r] * n[r] @ J, atol=1e-12)


def test_chain_also_models_the_car():
    from ccdrake.scenes.registry import generate

    car = build_robot(generate("maze", seed=0))
    chain = KinematicChain.of(car)
    assert chain is not None and chain.n_dof == 3
    rng = np.random.default_rng(0)
    Q = rng.uniform([-2, -2, -np.pi], [2, 2, np.pi], size=(10, 3))
    np.testing.assert_allclose(chain.poses(Q), car.body_poses(Q), atol=1e-12)


def test_placement_bounds_and_broadphase_match_numpy(franka):
    objects = [box_polytope(np.random.default_rng(i).uniform(0.05, 0.3, 3),
                            np.r_[np.c_[np.eye(3), np.random.default_rng(i).uniform(-0.6, 0.6, 3)],
                                  [[0, 0, 0, 1]]]) for i in range(15)]
    cm = CollisionModel(franka, objects)
    Q = _configs(franka, 12, seed=4)
    poses, verts, lo, hi = cm._place(Q)
    X = franka.body_poses(Q)[:, cm.piece_body]
    ref = np.matmul(cm.piece_vertices[None], np.swapaxes(X[:, :, :3, :3], 2, 3)) + X[:, :, None, :3, 3]
    np.testing.assert_allclose(verts, ref, atol=1e-12)
    rlo, rhi = _box(ref)
    np.testing.assert_allclose(lo, rlo, atol=1e-12)
    np.testing.assert_allclose(hi, rhi, atol=1e-12)
    fixed = np.arange(2, 15)
    for swept in (False, True):
        blo, bhi = (rlo, rhi) if not swept else (np.minimum(rlo[:-1], rlo[1:]), np.maximum(rhi[:-1], rhi[1:]))
        ob = cm.object_bounds[fixed]
        near = np.all((blo[:, :, None] <= ob[None, None, :, 1] + 0.05)
                      & (bhi[:, :, None] >= ob[None, None, :, 0] - 0.05), axis=3)
        t_ref, p_ref, o_ref = np.nonzero(near)
        t, p, o = cm._near_fixed(lo, hi, 0.05, fixed, swept=swept)
        assert t_ref.size > 20
        np.testing.assert_array_equal(t, t_ref)
        np.testing.assert_array_equal(p, p_ref)
        np.testing.assert_array_equal(o, fixed[o_ref])


@pytest.mark.parametrize("padded", [False, True])
def test_support_rows_match_numpy(padded):
    """The compiled rows are `_support_vertices` over each piece's real vertices, smallest
    height first, or (``padded``) over the padded arrays, where vertex 0's copies count."""
    rng = np.random.default_rng(5)
    P, K = 3, 20
    nv = np.array([20, 12, 8])
    verts = rng.normal(size=(4, P, K, 3)) * 0.1
    for p in range(P):
        verts[:, p, nv[p]:] = verts[:, p, :1]
    R = 60
    t = rng.integers(0, 3, R)
    p = rng.integers(0, P, R)
    normal = rng.normal(size=(R, 3))
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    normal[::3] = (verts[t, p, 1] - verts[t, p, 0])[::3]  # vertex 0 low: its copies compete
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    point = verts[t, p, 1].copy()
    point[::2] = (verts[t, p, :5].mean(axis=1))[::2]
    dup = 0
    for swept in (False, True):
        k, band = 4, 0.12
        r, v, s = (np.empty(R * k, np.int64), np.empty(R * k, np.int64), np.empty(R * k))
        c = support_rows(verts, t, p, nv, swept, normal, point, k, band, padded, r, v, s)
        got = {}
        for i in range(c):
            got.setdefault(r[i], []).append((v[i], s[i]))
        for i in range(R):
            n = K if padded else nv[p[i]]
            sets = [verts[t[i], p[i], :n]] + ([verts[t[i] + 1, p[i], :n]] if swept else [])
            ids = np.concatenate([np.arange(n)] + ([K + np.arange(n)] if swept else []))
            rr, vi, hs = _support_vertices(np.concatenate(sets)[None], normal[i:i + 1], point[i:i + 1], k, band)
            ref = sorted(zip(ids[vi], hs), key=lambda z: z[1])
            if padded:  # a copy of vertex 0 stands for vertex 0 of its pose
                ref = [((K if a >= K else 0) if a % K >= nv[p[i]] else a, b)
                       for a, b in zip(ids[vi], hs)]
                ref = sorted(ref, key=lambda z: z[1])
            mine = got.get(i, [])
            assert sorted(a for a, _ in mine) == sorted(a for a, _ in ref)
            np.testing.assert_allclose([b for _, b in mine], [b for _, b in ref], atol=1e-15)
            dup += len(mine) - len({a for a, _ in mine})
        assert c > R
    assert (dup > 0) == padded  # copies of vertex 0 took rows only in the padded view


def test_indexed_gjk_equals_gjk_on_gathered_sets():
    rng = np.random.default_rng(6)
    P, K, T = 4, 30, 6
    pieces = [ConvexObject.from_points(rng.normal(size=(int(n), 3)) * 0.1) for n in (30, 25, 18, 10)]
    nv = np.array([len(o.vertices) for o in pieces])
    verts = np.zeros((T, P, K, 3))
    for t in range(T):
        for i, o in enumerate(pieces):
            v = o.vertices + rng.normal(size=3) * 0.15
            verts[t, i, : nv[i]], verts[t, i, nv[i]:] = v, v[0]
    objs = np.stack([box_polytope(rng.uniform(0.05, 0.2, 3)).vertices + rng.normal(size=3) * 0.1
                     for _ in range(5)])
    M = 500
    t, p, o = rng.integers(0, T - 1, M), rng.integers(0, P, M), rng.integers(0, 5, M)
    for swept in (False, True):
        va = np.concatenate([verts[t, p], verts[t + 1, p]], axis=1) if swept else verts[t, p]
        ref, inter_ref = gjk_distance(va, objs[o])
        res, inter = gjk_distance_indexed(verts, t, p, nv, objs[None], np.zeros(M, int), o,
                                          np.full(5, 8), swept=swept)
        assert inter_ref.sum() > 20 and (~inter_ref).sum() > 100
        np.testing.assert_array_equal(inter, inter_ref)
        np.testing.assert_array_equal(res.distance, ref.distance)
        np.testing.assert_array_equal(res.point_a, ref.point_a)
        np.testing.assert_array_equal(res.simplex_a, ref.simplex_a)


def test_frank_wolfe_on_compact_sets_equals_the_padded_layout():
    """Real vertices first with counts, and the padded layout's centroid as the cold start:
    the same iterates, hence the same results, as on the padded swept sets."""
    rng = np.random.default_rng(7)
    P, K, T = 3, 16, 5
    nv = np.array([16, 9, 5])
    verts = rng.normal(size=(T, P, K, 3)) * 0.06 + [0.5, 0.3, 0.15]
    for i in range(P):
        verts[:, i, nv[i]:] = verts[:, i, :1]
    v1, v2 = box_polytope([1, 0.1, 0.3], np.r_[np.c_[np.eye(3), [0.5, 0.05, 0.15]], [[0, 0, 0, 1]]]), \
        box_polytope([0.1, 0.5, 0.3], np.r_[np.c_[np.eye(3), [0.5, 0.35, 0.15]], [[0, 0, 0, 1]]])
    f = ExponentialShaping(20.0)
    t = np.repeat(np.arange(T - 1), P)
    p = np.tile(np.arange(P), T - 1)
    padded = np.concatenate([verts[t, p], verts[t + 1, p]], axis=1)
    ref = frank_wolfe_interpolated(v1, v2, 0.6, f, padded, smoothing=5e-4)
    S, cnt, cold = np.empty((t.size, 2 * K, 3)), np.empty(t.size, np.int64), np.empty((t.size, 3))
    gather_sets(verts, t, p, nv, True, S, cnt, cold)
    np.testing.assert_array_equal(cnt, 2 * nv[p])
    got = frank_wolfe_interpolated(v1, v2, 0.6, f, S, smoothing=5e-4, counts=cnt, cold_start=cold)
    np.testing.assert_allclose(got.x, ref.x, atol=1e-14)
    np.testing.assert_allclose(got.exact, ref.exact, atol=1e-14)
    np.testing.assert_array_equal(got.iterations, ref.iterations)
