"""ConvexObject: exact SDF (inside plane max, outside Euclidean) against independent references."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccdrake.errors import ProblemError
from ccdrake.geometry import ConvexObject
from problems import box
from reference import polytope_sdf_reference, projection_nnls


def random_polytope(rng, n=30):
    return ConvexObject.from_points(rng.normal(size=(n, 3)) * rng.uniform(0.05, 1.0, size=3))




def test_box_structure_merges_coplanar_triangles():
    b = box([0, 0, 0], [1, 2, 3])
    assert len(b.vertices) == 8 and len(b.faces) == 12
    assert len(b.normals) == 6 and len(b.edges) == 12
    assert np.isclose(b.volume, 6.0)
    np.testing.assert_allclose(b.centroid, [0.5, 1, 1.5])


def test_box_sdf_known_values():
    b = box([-1, -1, -1], [1, 1, 1])
    pts = np.array([[0, 0, 0], [0.5, 0, 0], [2, 0, 0], [2, 2, 0], [2, 2, 2], [1, 1, 1]])
    expect = [-1, -0.5, 1, np.sqrt(2), np.sqrt(3), 0]
    np.testing.assert_allclose(b.signed_distance(pts), expect, atol=1e-15)
    # Corner region: the plane bound (1) is NOT the distance (sqrt 3).
    assert b.signed_distance([2, 2, 2])[0] > np.max(b.normals @ [2, 2, 2] - b.offsets) + 0.7


@pytest.mark.parametrize("seed", range(6))
def test_sdf_matches_brute_force_and_projection(seed):
    rng = np.random.default_rng(seed)
    p = random_polytope(rng)
    x = rng.normal(size=(3000, 3)) * 1.5
    s = p.signed_distance(x)
    ref = polytope_sdf_reference(p.vertices, p.faces, p.normals, p.offsets, x)
    np.testing.assert_allclose(s, ref, atol=1e-12)
    outside = np.flatnonzero(s > 0)[:60]
    proj = np.array([np.linalg.norm(x[i] - projection_nnls(p.vertices, x[i])) for i in outside])
    np.testing.assert_allclose(s[outside], proj, atol=1e-9)


@pytest.mark.parametrize("seed", range(4))
def test_gradient_matches_finite_differences(seed):
    rng = np.random.default_rng(100 + seed)
    p = random_polytope(rng, 20)
    x = rng.normal(size=(400, 3))
    g = p.gradient(x)
    h = 1e-6
    fd = np.stack(
        [(p.signed_distance(x + h * e) - p.signed_distance(x - h * e)) / (2 * h) for e in np.eye(3)], axis=1
    )
    # Skip points on a kink (ties between faces inside, where the SDF is not differentiable).
    smooth = np.linalg.norm(fd, axis=1) > 1 - 1e-4
    assert smooth.mean() > 0.9
    np.testing.assert_allclose(g[smooth], fd[smooth], atol=2e-5)
    np.testing.assert_allclose(np.linalg.norm(g, axis=1), 1.0, atol=1e-12)


def test_transformed_and_support():
    rng = np.random.default_rng(3)
    p = random_polytope(rng)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    t = rng.normal(size=3)
    moved = p.transformed(q, t)
    x = rng.normal(size=(500, 3))
    np.testing.assert_allclose(moved.signed_distance(x @ q.T + t), p.signed_distance(x), atol=1e-12)
    d = rng.normal(size=(10, 3))
    np.testing.assert_allclose(np.einsum("ij,ij->i", moved.support(d), d),
                               (moved.vertices @ d.T).max(axis=0))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000))
def test_sdf_lipschitz_and_sign(seed):
    rng = np.random.default_rng(seed)
    p = random_polytope(rng, 12)
    x, y = rng.normal(size=(2, 200, 3))
    sx, sy = p.signed_distance(x), p.signed_distance(y)
    assert np.all(np.abs(sx - sy) <= np.linalg.norm(x - y, axis=1) + 1e-12)
    assert np.all((sx <= 1e-12) == p.contains(x, tol=1e-12))


def test_errors_name_the_problem():
    with pytest.raises(ProblemError, match="at least 4"):
        ConvexObject.from_points(np.eye(3))
    with pytest.raises(ProblemError, match=r"\(plate\) are degenerate: they span 2 dimension"):
        ConvexObject.from_points(np.c_[np.random.rand(10, 2), np.zeros(10)], source="plate")
    with pytest.raises(ProblemError, match="finite"):
        ConvexObject.from_points([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, np.nan]])
    b = box([0, 0, 0], [1, 1, 1])
    with pytest.raises(ProblemError, match=r"shape \(N, 3\)"):
        b.signed_distance(np.zeros((4, 2)))
