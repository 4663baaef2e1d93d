"""Intersection and distance between closed convex polytopes (ccdrake.geometry.intersect)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry import ConvexObject, intersects, polytope_distance
from ccdrake.geometry.intersect import common_point_depths, intersection_graph, penetration_lp
from problems import box

HYP = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])




def random_hull(rng, n=12, scale=1.0):
    pts = rng.normal(size=(n, 3)) * scale * rng.uniform(0.3, 1.0, size=3)
    return ConvexObject.from_points(pts)


def minkowski_difference(a, b):
    """A - B as a ConvexObject: dist(A, B) = max(0, SDF_{A-B}(0)); independent reference."""
    diffs = (a.vertices[:, None, :] - b.vertices[None, :, :]).reshape(-1, 3)
    return ConvexObject.from_points(diffs)


def place_at_distance(a, b, delta):
    """Translate b so that dist(a, b) == delta (delta >= 0), via the Minkowski difference."""
    md = minkowski_difference(a, b)
    d, g = md.signed_distance_and_gradient(np.zeros((1, 3)))
    y = -d[0] * g[0]  # nearest boundary point of A - B to the origin
    t = y + delta * g[0]
    return b.transformed(np.eye(3), t)


UNIT = box([0, 0, 0], [1, 1, 1])


# ------------------------------------------------------------------------- touching and gaps
@pytest.mark.parametrize(
    "offset",
    [(1, 0, 0), (1, 1, 0), (1, 1, 1), (0, 0, -1), (1, 0.5, 0.25)],
    ids=["face", "edge", "vertex", "face-below", "face-shifted"],
)
def test_touching_boxes_intersect_and_small_gaps_do_not(offset):
    off = np.asarray(offset, float)
    touching = box(off, off + 1)
    assert intersects(UNIT, touching)
    assert polytope_distance(UNIT, touching) == pytest.approx(0.0, abs=1e-15)
    gap_dir = np.sign(off) * (np.abs(off) == 1)
    apart = box(off + 1e-6 * gap_dir, off + 1 + 1e-6 * gap_dir)
    assert not intersects(UNIT, apart)
    expected = 1e-6 * np.linalg.norm(gap_dir)
    assert polytope_distance(UNIT, apart) == pytest.approx(expected, rel=1e-6)
    # tol admits exactly the pairs within Euclidean distance tol
    assert intersects(UNIT, apart, tol=1.01 * expected)
    assert not intersects(UNIT, apart, tol=0.99 * expected)


def test_overlap_without_any_vertex_inside_is_found():
    rod = box([-0.1, -0.1, -2], [0.1, 0.1, 2])
    plate = box([-1, -1, -0.05], [1, 1, 0.05])
    assert not np.any(rod.contains(plate.vertices)) and not np.any(plate.contains(rod.vertices))
    for a, b in ((rod, plate), (plate, rod)):  # the piercing edges belong to one side only
        assert intersects(a, b, tol=0.0)
        assert polytope_distance(a, b) == 0.0
        assert intersection_graph([a, b]).tolist() == [[0, 1]]
    assert penetration_lp(rod, plate) > 0.04


def test_edge_edge_separation_not_seen_by_face_normals():
    r1 = Rotation.from_euler("x", 45, degrees=True).as_matrix()
    r2 = Rotation.from_euler("y", 45, degrees=True).as_matrix()
    a = box([-0.5] * 3, [0.5] * 3, r1)
    # two 45-degree ridges crossing: the gap is along z between the ridge edges
    b = box([-0.5] * 3, [0.5] * 3, r2).transformed(np.eye(3), [0, 0, np.sqrt(2) + 1e-3])
    assert polytope_distance(a, b) == pytest.approx(1e-3, rel=1e-9)
    assert not intersects(a, b)
    assert intersects(a, b, tol=2e-3)
    assert penetration_lp(a, b) < 0  # disjoint, although no face normal separates them


def test_penetration_lp_signs_and_bound():
    assert penetration_lp(UNIT, box([0.5] * 3, [1.5] * 3)) == pytest.approx(0.25, abs=1e-9)
    assert penetration_lp(UNIT, box([1, 0, 0], [2, 1, 1])) == pytest.approx(0.0, abs=1e-9)
    far = box([1.2, 0, 0], [2, 1, 1])
    assert penetration_lp(UNIT, far) == pytest.approx(-0.1, abs=1e-9)
    assert polytope_distance(UNIT, far) >= -2 * penetration_lp(UNIT, far) - 1e-9


# ---------------------------------------------------------- rotated polytopes vs references
@HYP
@given(seed=st.integers(0, 2**32 - 1))
def test_distance_matches_minkowski_reference(seed):
    rng = np.random.default_rng(seed)
    a = random_hull(rng, n=int(rng.integers(4, 16)))
    R = Rotation.random(random_state=int(rng.integers(2**31))).as_matrix()
    b = random_hull(rng, n=int(rng.integers(4, 16))).transformed(R, rng.normal(size=3) * 1.5)
    ref = max(0.0, float(minkowski_difference(a, b).signed_distance(np.zeros(3))[0]))
    d = polytope_distance(a, b)
    assert d == pytest.approx(ref, abs=1e-12, rel=1e-9)
    assert intersects(a, b) == (ref <= 1e-9)
    s = penetration_lp(a, b)
    if s > 1e-7:
        assert d == 0.0
    if d > 1e-7:
        assert s < 0 and d >= -2 * s - 1e-9


@HYP
@given(seed=st.integers(0, 2**32 - 1), delta=st.sampled_from([0.0, 4e-10, 2e-9, 1e-6, 1e-3]))
def test_near_contact_rotated_polytopes(seed, delta):
    """Generic vertex-face and edge-edge contacts placed at a known distance delta."""
    rng = np.random.default_rng(seed)
    Ra, Rb = Rotation.random(2, random_state=int(rng.integers(2**31))).as_matrix()
    a = box(-rng.uniform(0.2, 1, 3), rng.uniform(0.2, 1, 3), Ra)
    b0 = (
        random_hull(rng, n=10, scale=0.5)
        if rng.random() < 0.5
        else box(-rng.uniform(0.2, 1, 3), rng.uniform(0.2, 1, 3), Rb)
    )
    b = place_at_distance(a, b0.transformed(np.eye(3), rng.normal(size=3)), delta)
    assert polytope_distance(a, b) == pytest.approx(delta, abs=2e-12)
    assert intersects(a, b) == (delta <= 1e-9)
    assert intersects(a, b, tol=delta + 1e-8)


def test_distance_against_sampled_surfaces():
    """Brute force: closest pair among dense surface samples is an upper bound that converges."""
    rng = np.random.default_rng(7)
    R = Rotation.from_euler("xyz", [20, 35, 10], degrees=True).as_matrix()
    a = box([-0.5] * 3, [0.5] * 3, R)
    b = random_hull(rng, n=9, scale=0.4).transformed(
        Rotation.from_euler("zyx", [50, -20, 70], degrees=True).as_matrix(), [1.3, 0.4, -0.2]
    )

    def surface_samples(o, m):
        tri = o.vertices[o.faces]
        area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        k = rng.choice(len(tri), size=m, p=area / area.sum())
        u, v = rng.random((2, m))
        flip = u + v > 1
        u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
        t = tri[k]
        return t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])

    pa = np.vstack([surface_samples(a, 20000), a.vertices])
    sampled = float(b.signed_distance(pa).min())  # exact point-to-b distance over samples of a
    d = polytope_distance(a, b)
    assert d > 0.05
    assert d <= sampled + 1e-12
    assert sampled - d < 0.01


# --------------------------------------------------------------------------------- the graph
def random_scene(rng, n):
    objs = []
    for _ in range(n):
        R = Rotation.random(random_state=int(rng.integers(2**31))).as_matrix()
        if rng.random() < 0.6:
            half = rng.uniform(0.1, 0.6, 3)
            objs.append(box(-half, half, R).transformed(np.eye(3), rng.uniform(0, 3, 3)))
        else:
            objs.append(random_hull(rng, 8, 0.4).transformed(R, rng.uniform(0, 3, 3)))
    # a few exact contacts and near misses, the cases where the stages could disagree
    for k in range(0, n - 1, 4):
        objs[k + 1] = place_at_distance(objs[k], objs[k + 1], [0.0, 1e-6, 5e-10][k % 3])
    return objs


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_graph_equals_pairwise_intersects(seed):
    rng = np.random.default_rng(seed)
    objs = random_scene(rng, 30)
    edges = intersection_graph(objs)
    brute = [
        (i, j)
        for i, j in itertools.combinations(range(len(objs)), 2)
        if intersects(objs[i], objs[j])
    ]
    assert edges.dtype == np.int64 and edges.shape[1] == 2
    assert [tuple(e) for e in edges.tolist()] == brute
    ref = [
        (i, j)
        for i, j in itertools.combinations(range(len(objs)), 2)
        if minkowski_difference(objs[i], objs[j]).signed_distance(np.zeros(3))[0] <= 1e-9
    ]
    assert brute == ref
    assert len(brute) > 5


def test_graph_small_inputs_and_tol():
    assert intersection_graph([]).shape == (0, 2)
    assert intersection_graph([UNIT]).shape == (0, 2)
    apart = box([1 + 1e-6, 0, 0], [2, 1, 1])
    assert intersection_graph([UNIT, apart]).tolist() == []
    assert intersection_graph([UNIT, apart], tol=2e-6).tolist() == [[0, 1]]


# -------------------------------------------------------------------------------- misuse
def test_common_point_depths_match_exact_boxes_and_pair_lp():
    """Axis-aligned boxes: the common part of a subset is the box [max lo, min hi], whose depth
    in the plane metric is half its smallest extent (negative when empty); an exact reference.
    Rotated boxes: the stacked LP equals one LP per pair (penetration_lp)."""
    rng = np.random.default_rng(3)
    lo = rng.uniform(0, 2, (30, 3))
    hi = lo + rng.uniform(0.3, 1.5, (30, 3))
    boxes = [box(a, b) for a, b in zip(lo, hi, strict=True)]
    subsets = [rng.choice(30, size=rng.integers(1, 6), replace=False) for _ in range(600)]
    got = common_point_depths(boxes, subsets)  # more than one stacked LP (256 per LP)
    want = [(hi[t].min(axis=0) - lo[t].max(axis=0)).min() / 2 for t in subsets]
    np.testing.assert_allclose(got, want, atol=1e-9)
    assert (got > 0).any() and (got < 0).any()
    rot = [box(-h, h, Rotation.random(random_state=k).as_matrix()).transformed(
        np.eye(3), rng.uniform(0, 1.2, 3)) for k, h in enumerate(rng.uniform(0.2, 0.6, (8, 3)))]
    pairs = list(itertools.combinations(range(8), 2))
    got = common_point_depths(rot, pairs)
    np.testing.assert_allclose(got, [penetration_lp(rot[i], rot[j]) for i, j in pairs],
                               atol=1e-8)
    # touching counts: three unit cubes sharing one corner point have depth 0
    corner = [box(np.array(o), np.array(o) + 1) for o in ((0, 0, 0), (-1, -1, 0), (0, -1, -1))]
    assert abs(common_point_depths(corner, [(0, 1, 2)])[0]) < 1e-9
    assert common_point_depths(corner, []).shape == (0,)
    with pytest.raises(ProblemError, match=r"subsets\[1\] is empty"):
        common_point_depths(corner, [(0,), ()])
    with pytest.raises(ProblemError, match=r"subsets\[0\] = \[0, 3\] has an index outside"):
        common_point_depths(corner, [(0, 3)])


def test_misuse_raises():
    with pytest.raises(ProblemError, match="b must be a ConvexObject; got ndarray"):
        intersects(UNIT, np.zeros((8, 3)))
    with pytest.raises(ProblemError, match=r"objects\[1\] must be a ConvexObject"):
        intersection_graph([UNIT, "box"])
    with pytest.raises(SettingsError, match="tol must be a finite float >= 0"):
        intersects(UNIT, UNIT, tol=-1e-3)
    with pytest.raises(SettingsError, match="tol must be a finite float >= 0"):
        intersection_graph([UNIT, UNIT], tol=float("nan"))
    with pytest.raises(ProblemError, match="a must be a ConvexObject"):
        polytope_distance(None, UNIT)
