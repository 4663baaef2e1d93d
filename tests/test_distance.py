"""Batched pair kernels: GJK, SAT penetration, Frank-Wolfe, against independent references."""

import numpy as np
import pytest

from ccdrake.geometry import ConvexObject, ExponentialShaping, interpolated_sdf
from ccdrake.geometry.distance import frank_wolfe_min, gjk_distance, sat_penetration
from reference import projection_nnls


def _pad(objs):
    k = max(len(o.vertices) for o in objs)
    return np.stack([np.concatenate([o.vertices, np.repeat(o.vertices[:1], k - len(o.vertices), 0)]) for o in objs])


def _pairs(seed, m=120):
    rng = np.random.default_rng(seed)
    a = [ConvexObject.from_points(rng.normal(size=(18, 3)) * 0.1) for _ in range(m)]
    b = [ConvexObject.from_points(rng.normal(size=(10, 3)) * 0.1 + rng.normal(size=3) * 0.3) for _ in range(m)]
    return a, b


def _minkowski_distance(a, b):
    d = (a.vertices[:, None, :] - b.vertices[None]).reshape(-1, 3)
    return np.linalg.norm(projection_nnls(d, np.zeros(3), 1e7))


@pytest.mark.parametrize("seed", [0, 1])
def test_gjk_matches_minkowski_projection(seed):
    a, b = _pairs(seed)
    res, inter = gjk_distance(_pad(a), _pad(b))
    ref = np.array([_minkowski_distance(x, y) for x, y in zip(a, b)])
    sep = ref > 1e-6
    assert sep.sum() > 40 and (~sep).sum() > 10
    np.testing.assert_allclose(res.distance[sep], ref[sep], atol=1e-9)
    assert np.all(inter[~sep]) and not np.any(inter[ref > 1e-5])
    # Witness points lie on their polytopes and realise the distance.
    for i in np.flatnonzero(sep):
        assert a[i].signed_distance(res.point_a[i])[0] < 1e-9
        assert b[i].signed_distance(res.point_b[i])[0] < 1e-9
    np.testing.assert_allclose(np.linalg.norm(res.point_a - res.point_b, axis=1)[sep], res.distance[sep], atol=1e-12)


def test_sat_depth_is_the_minimum_translation():
    a, b = _pairs(2)
    _, inter = gjk_distance(_pad(a), _pad(b))
    checked = 0
    for i in np.flatnonzero(inter)[:25]:
        pen = sat_penetration(a[i], b[i], np.eye(4))
        depth, u = -pen.distance[0], pen.normal[0]
        assert depth >= 0
        moved_out = ConvexObject.from_points(a[i].vertices + u * (depth + 1e-6))
        assert _minkowski_distance(moved_out, b[i]) == pytest.approx(1e-6, abs=1e-8)
        # No shorter translation separates: along random directions a move of 0.999 depth still overlaps.
        for v in np.random.default_rng(i).normal(size=(20, 3)):
            v /= np.linalg.norm(v)
            moved = ConvexObject.from_points(a[i].vertices + v * 0.999 * depth)
            assert _minkowski_distance(moved, b[i]) < 1e-7
        # Witness pair along the normal, at the separation.
        np.testing.assert_allclose(pen.point_a[0] - pen.point_b[0], pen.distance[0] * u, atol=1e-12)
        checked += 1
    assert checked >= 10


def test_frank_wolfe_matches_dense_sampling():
    rng = np.random.default_rng(4)
    box = lambda lo, hi: ConvexObject.from_points(
        np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]))
    v1, v2 = box([0, 0, 0], [1, 0.1, 0.3]), box([0.45, 0.05, 0], [0.55, 0.6, 0.3])
    f = ExponentialShaping(20.0)
    pieces = [ConvexObject.from_points(rng.normal(size=(12, 3)) * 0.06 + [0.5, 0.3, 0.15] + rng.normal(size=3) * 0.1)
              for _ in range(40)]
    va = _pad(pieces)
    for alpha in (0.3, 0.9):
        def fun(x, rows, tau=5e-4):
            s1, g1 = v1.signed_distance_and_gradient(x, smooth_inside=tau)
            s2, g2 = v2.signed_distance_and_gradient(x, smooth_inside=tau)
            return ((1 - alpha) * f.value(s1) + alpha * f.value(s2),
                    ((1 - alpha) * f.derivative(s1))[:, None] * g1 + (alpha * f.derivative(s2))[:, None] * g2)

        fw = frank_wolfe_min(fun, va, max_iter=60)
        x, lam = fw.x, fw.weights
        val, _ = interpolated_sdf(v1, v2, alpha, x, f)
        for i, p in enumerate(pieces):
            w = rng.dirichlet(np.ones(len(p.vertices)) * 0.3, size=20000)
            ref = interpolated_sdf(v1, v2, alpha, w @ p.vertices, f)[0].min()
            assert val[i] <= ref + 2e-3  # FW finds at least as low as 20k random samples, within smoothing
            assert p.signed_distance(x[i][None])[0] <= 1e-9  # the minimiser is in the piece
        np.testing.assert_allclose(lam.sum(axis=1), 1.0)


def test_planar_penetration_measures_depth_in_the_plane():
    from ccdrake.geometry.distance import planar_penetration

    # A 0.4 x 0.2 x 0.1 car centred at z = 0 pushed 3 cm into a wall that stands on z = 0: in 3-D
    # the shortest way out is down (5 cm, through the floor), which a planar robot cannot take.
    car = _box_vertices([0.0, 0.0, 0.0], [0.4, 0.2, 0.1])
    wall = _box_vertices([0.0, 0.12, 0.15], [1.0, 0.1, 0.3])  # spans y 0.07..0.17: 3 cm overlap
    a = ConvexObject.from_points(car)
    b = ConvexObject.from_points(wall)
    full = sat_penetration(a, b, np.eye(4))
    assert full.distance[0] == pytest.approx(-0.03)  # here sideways is shorter than down
    deep = _box_vertices([0.0, 0.12, 0.15], [1.0, 0.16, 0.3])  # spans y 0.04..0.2: 6 cm overlap
    full = sat_penetration(a, ConvexObject.from_points(deep), np.eye(4))
    assert full.distance[0] == pytest.approx(-0.05) and abs(full.normal[0][2]) == pytest.approx(1.0)
    pen = planar_penetration(car, deep, [0, 0, 1])
    assert pen.distance[0] == pytest.approx(-0.06)
    np.testing.assert_allclose(pen.normal[0], [0, -1, 0], atol=1e-12)  # move the car to -y
    np.testing.assert_allclose(pen.point_a[0] - pen.point_b[0], pen.distance[0] * pen.normal[0], atol=1e-12)


def _box_vertices(center, size):
    c, h = np.asarray(center, float), np.asarray(size, float) / 2
    return c + h * np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_compiled_gjk_matches_numpy_gjk(seed):
    """The compiled kernel and the vectorized numpy GJK run the same iteration."""
    from ccdrake.geometry.distance import gjk_distance_numpy

    rng = np.random.default_rng(seed)
    va = rng.normal(size=(400, 24, 3)) * 0.1 + rng.normal(size=(400, 1, 3)) * 0.3
    vb = rng.normal(size=(400, 9, 3)) * 0.1
    ref, inter_ref = gjk_distance_numpy(va, vb)
    res, inter = gjk_distance(va, vb)
    assert inter_ref.sum() > 20 and (~inter_ref).sum() > 100
    np.testing.assert_array_equal(inter, inter_ref)
    sep = ~inter
    np.testing.assert_allclose(res.distance[sep], ref.distance[sep], atol=1e-12)
    np.testing.assert_allclose(res.point_a[sep], ref.point_a[sep], atol=1e-12)
    np.testing.assert_allclose(res.normal[sep], ref.normal[sep], atol=1e-9)
    # Witness weights reproduce the witness point from A's vertices.
    rows = np.arange(400)[:, None]
    pa = np.einsum("mk,mkj->mj", res.weights, va[rows, res.simplex_a])
    np.testing.assert_allclose(pa[sep], res.point_a[sep], atol=1e-12)
