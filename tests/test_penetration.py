"""Batched compiled penetration depth (SAT on packed hulls, EPA on vertex sets) against the
per-pair `sat_penetration` on Qhull hulls, which is exact and independent of both kernels."""

import numpy as np
import pytest

from ccdrake.geometry import ConvexObject
from ccdrake.geometry.distance import (
    PolytopeTable,
    epa_penetration_batch,
    gjk_distance,
    sat_penetration,
    sat_penetration_batch,
)
from ccdrake.geometry.primitives import box_polytope
from reference import projection_nnls


def _rot(rng, spread=None):
    """A random rotation (uniform), or one within ``spread`` (quaternion noise) of identity."""
    q = rng.normal(size=4) if spread is None else np.r_[1.0, rng.normal(size=3) * spread]
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _pose(R, p):
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, p
    return X


def _world(objs, X):
    return [o.vertices @ x[:3, :3].T + x[:3, 3] for o, x in zip(objs, X)]


def _pad(sets):
    k = max(len(v) for v in sets)
    out = np.stack([np.concatenate([v, np.repeat(v[:1], k - len(v), 0)]) for v in sets])
    return out, np.array([len(v) for v in sets])


def _reference(A, B, Xa, Xb):
    """sat_penetration per pair, in the world frame: distance, normal, point_a, point_b."""
    out = [np.zeros(len(A)), np.zeros((len(A), 3)), np.zeros((len(A), 3)), np.zeros((len(A), 3))]
    for m, (a, b) in enumerate(zip(A, B)):
        pen = sat_penetration(a, b, np.linalg.solve(Xb[m], Xa[m]))
        R, t = Xb[m, :3, :3], Xb[m, :3, 3]
        out[0][m] = pen.distance[0]
        out[1][m] = R @ pen.normal[0]
        out[2][m] = R @ pen.point_a[0] + t
        out[3][m] = R @ pen.point_b[0] + t
    return out


def _overlapping(wa, wb):
    (va, _), (vb, _) = _pad(wa), _pad(wb)
    return gjk_distance(va, vb)[1]


def _on_surfaces(A, B, Xa, Xb, pa, pb, tol=1e-9):
    """Whether each witness lies on its body's boundary."""
    ok = np.zeros(len(A), bool)
    for m, (a, b) in enumerate(zip(A, B)):
        aw = a.transformed(Xa[m, :3, :3], Xa[m, :3, 3])
        bw = b.transformed(Xb[m, :3, :3], Xb[m, :3, 3])
        ok[m] = abs(aw.signed_distance(pa[m])[0]) < tol and abs(bw.signed_distance(pb[m])[0]) < tol
    return ok


def _random_pairs(M, seed=0):
    """M pairs of random polytopes (general position) in random poses, mostly overlapping,
    with the overlapping ones' indices and their `sat_penetration` (the reference)."""
    rng = np.random.default_rng(seed)
    A = [ConvexObject.from_points(rng.normal(size=(rng.integers(5, 40), 3)) * 0.1) for _ in range(M)]
    B = [ConvexObject.from_points(rng.normal(size=(rng.integers(4, 14), 3)) * 0.1) for _ in range(M)]
    Xa = np.stack([_pose(_rot(rng), rng.normal(size=3) * 0.08) for _ in range(M)])
    Xb = np.stack([_pose(_rot(rng), rng.normal(size=3) * 0.08) for _ in range(M)])
    idx = np.flatnonzero(_overlapping(_world(A, Xa), _world(B, Xb)))
    ref = _reference([A[i] for i in idx], [B[i] for i in idx], Xa[idx], Xb[idx])
    return A, B, Xa, Xb, idx, ref


@pytest.fixture(scope="module")
def random_pairs():
    return _random_pairs(400)


def _check_sat_batch(A, B, Xa, Xb, idx, ref):
    assert idx.size > 0.6 * len(A)
    res = sat_penetration_batch(PolytopeTable.of(A), idx, Xa[idx], PolytopeTable.of(B), idx, Xb[idx])
    d, n, pa, pb = ref
    np.testing.assert_allclose(res.distance, d, atol=1e-13)
    np.testing.assert_allclose(res.normal, n, atol=1e-12)
    np.testing.assert_allclose(res.point_a, pa, atol=1e-12)
    np.testing.assert_allclose(res.point_b, pb, atol=1e-12)
    assert set(np.unique(res.kind)) == {0, 1, 2}  # faces of both and edge pairs all won somewhere


def _check_epa(A, B, Xa, Xb, idx, ref):
    wa, wb = _world(A, Xa), _world(B, Xb)
    (va, na), (vb, nb) = _pad([wa[i] for i in idx]), _pad([wb[i] for i in idx])
    res, ok = epa_penetration_batch(va, vb, na, nb)
    assert ok.all()
    d, n, pa, pb = ref
    np.testing.assert_allclose(res.distance, d, atol=1e-12)
    np.testing.assert_allclose(res.normal, n, atol=1e-9)
    np.testing.assert_allclose(res.point_a, pa, atol=1e-9)
    np.testing.assert_allclose(res.point_a - res.point_b, res.distance[:, None] * res.normal, atol=1e-14)


def test_sat_batch_equals_sat_penetration_on_random_polytopes(random_pairs):
    _check_sat_batch(*random_pairs)


def test_epa_equals_sat_penetration_on_random_polytopes(random_pairs):
    _check_epa(*random_pairs)


@pytest.mark.slow
def test_both_kernels_on_thousands_of_random_pairs():
    pairs = _random_pairs(5000, seed=11)
    assert pairs[4].size > 3000
    _check_sat_batch(*pairs)
    _check_epa(*pairs)


@pytest.fixture(scope="module")
def box_pairs():
    """Boxes: axis-aligned (faces on faces), slightly turned, random; and a box inside another."""
    rng = np.random.default_rng(1)
    M = 450
    A = [box_polytope(rng.uniform(0.05, 0.3, 3)) for _ in range(M)]
    B = [box_polytope(rng.uniform(0.05, 0.3, 3)) for _ in range(M)]
    spreads = [0.0, 0.02, None]
    Xa = np.stack([_pose(_rot(rng, spreads[m % 3]), rng.normal(size=3) * 0.1) for m in range(M)])
    Xb = np.tile(np.eye(4), (M, 1, 1))
    A[0], B[0], Xa[0] = box_polytope([0.05, 0.05, 0.05]), box_polytope([0.5, 0.5, 0.5]), _pose(np.eye(3), [0.01, 0.02, 0])
    return A, B, Xa, Xb


def test_sat_batch_on_boxes_faces_and_deep_overlaps(box_pairs):
    A, B, Xa, Xb = box_pairs
    ov = _overlapping(_world(A, Xa), _world(B, Xb))
    idx = np.flatnonzero(ov)
    assert idx.size > 250 and idx[0] == 0
    res = sat_penetration_batch(PolytopeTable.of(A), idx, Xa[idx], PolytopeTable.of(B), idx, Xb[idx])
    d, n, pa, pb = (r[idx] for r in _reference(A, B, Xa, Xb))
    np.testing.assert_allclose(res.distance, d, atol=1e-13)
    np.testing.assert_allclose(res.normal, n, atol=1e-12)
    assert res.distance[0] == pytest.approx(-0.255)  # deep: the small box leaves through +y
    # Face contacts (aligned boxes included, where several axes tie): the same witnesses.
    face = res.kind != 2
    assert face.sum() > 100 and (idx % 3 == 0)[face].sum() > 60
    np.testing.assert_allclose(res.point_a[face], pa[face], atol=1e-12)
    # Edge against edge: a box has four parallel edges per direction, which give the same axis;
    # the kernel takes the pair that forms a face of A - B (the contact), so its witnesses lie
    # on both surfaces, at the separation along the normal.
    e = np.flatnonzero(res.kind == 2)
    assert e.size > 60
    on = _on_surfaces([A[idx[i]] for i in e], [B[idx[i]] for i in e], Xa[idx[e]], Xb[idx[e]],
                      res.point_a[e], res.point_b[e])
    assert on.all()
    np.testing.assert_allclose(res.point_a - res.point_b, res.distance[:, None] * res.normal, atol=1e-14)


def test_epa_on_boxes_equals_sat_batch(box_pairs):
    A, B, Xa, Xb = box_pairs
    wa, wb = _world(A, Xa), _world(B, Xb)
    idx = np.flatnonzero(_overlapping(wa, wb))
    sat = sat_penetration_batch(PolytopeTable.of(A), idx, Xa[idx], PolytopeTable.of(B), idx, Xb[idx])
    epa, ok = epa_penetration_batch(np.stack([wa[i] for i in idx]), np.stack([wb[i] for i in idx]))
    assert ok.all()
    np.testing.assert_allclose(epa.distance, sat.distance, atol=1e-13)
    np.testing.assert_allclose(epa.normal, sat.normal, atol=1e-12)
    np.testing.assert_array_equal(epa.kind, sat.kind)
    np.testing.assert_allclose(epa.point_a, sat.point_a, atol=1e-12)


def test_epa_on_swept_hulls_equals_sat_on_their_qhull_hulls():
    """The swept hull of a piece between two poses (the union of two placements, no hull built)
    against boxes: EPA's depth and normal are those of SAT on the Qhull hull of the union."""
    rng = np.random.default_rng(2)
    piece = ConvexObject.from_points(rng.normal(size=(40, 3)) * [0.05, 0.05, 0.12])
    sets, boxes = [], []
    for _ in range(200):
        R0, p0 = _rot(rng), rng.normal(size=3) * 0.05
        R1, p1 = _rot(rng, 0.1) @ R0, p0 + rng.normal(size=3) * 0.03
        sets.append(np.concatenate([piece.vertices @ R0.T + p0, piece.vertices @ R1.T + p1]))
        boxes.append(box_polytope(rng.uniform(0.05, 0.3, 3), _pose(_rot(rng), rng.normal(size=3) * 0.1)))
    va = np.stack(sets)
    vb = np.stack([b.vertices for b in boxes])
    _, inter = gjk_distance(va, vb)
    idx = np.flatnonzero(inter)
    assert idx.size > 120
    res, ok = epa_penetration_batch(va[idx], vb[idx])
    assert ok.all()
    edges = 0
    for r, i in enumerate(idx):
        hull = ConvexObject.from_points(va[i])
        pen = sat_penetration(hull, boxes[i], np.eye(4))
        assert res.distance[r] == pytest.approx(pen.distance[0], abs=1e-12)
        np.testing.assert_allclose(res.normal[r], pen.normal[0], atol=1e-9)
        if res.kind[r] != 2:
            np.testing.assert_allclose(res.point_a[r], pen.point_a[0], atol=1e-9)
        else:  # a box's parallel edges share an axis: the witnesses are those of the contact
            edges += 1
            assert abs(hull.signed_distance(res.point_a[r])[0]) < 1e-9
            assert abs(boxes[i].signed_distance(res.point_b[r])[0]) < 1e-9
    assert edges > 30 and idx.size - edges > 30


def test_epa_touching_and_depth_is_the_minimum_translation():
    """Faces exactly touching (GJK ends on a lower simplex) and a random deep case checked by
    moving A out by the depth along the normal (and not by less)."""
    a = box_polytope([0.2, 0.2, 0.2])
    b = box_polytope([0.2, 0.2, 0.2], _pose(np.eye(3), [0.2, 0.05, 0.03]))
    res, ok = epa_penetration_batch(a.vertices[None], b.vertices[None])
    assert ok[0] and abs(res.distance[0]) < 1e-12
    np.testing.assert_allclose(res.normal[0], [-1, 0, 0], atol=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(10):
        pa_ = rng.normal(size=(25, 3)) * 0.1
        pb_ = rng.normal(size=(12, 3)) * 0.1 + rng.normal(size=3) * 0.05
        r, ok = epa_penetration_batch(pa_[None], pb_[None])
        if not ok[0]:
            continue
        depth, u = -r.distance[0], r.normal[0]
        moved = pa_ + u * (depth + 1e-6)
        d = (moved[:, None] - pb_[None]).reshape(-1, 3)
        assert np.linalg.norm(projection_nnls(d, np.zeros(3), 1e7)) == pytest.approx(1e-6, abs=1e-8)


def test_depth_is_continuous_along_a_motion():
    """The SQP needs a continuous row: along a smooth motion of a box through a plate the
    depth changes by no more than the motion of any point (it is 1-Lipschitz in translation
    and bounded by the turn's lever for rotation)."""
    plate = box_polytope([0.6, 0.6, 0.02])
    bar = box_polytope([0.4, 0.04, 0.04])
    s = np.linspace(0, 1, 400)
    X = np.stack([_pose(np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]]),
                        [0.1 * t, 0.0, 0.05 - 0.1 * t]) for t, a in zip(s, 0.6 * s)])
    table = PolytopeTable.of([bar])
    res = sat_penetration_batch(table, np.zeros(s.size, np.int64), X, PolytopeTable.of([plate]),
                                np.zeros(s.size, np.int64), np.tile(np.eye(4), (s.size, 1, 1)))
    wa = np.stack([bar.vertices @ x[:3, :3].T + x[:3, 3] for x in X])
    _, inter = gjk_distance(wa, np.repeat(plate.vertices[None], s.size, 0))
    epa, ok = epa_penetration_batch(wa[inter], np.repeat(plate.vertices[None], inter.sum(), 0))
    assert inter.sum() > 100 and ok.all()
    np.testing.assert_allclose(epa.distance, res.distance[inter], atol=1e-12)
    step = np.abs(np.diff(wa, axis=0)).max()  # largest coordinate motion of a vertex per step
    dd = np.abs(np.diff(res.distance[inter]))
    assert dd.max() <= np.sqrt(3) * step + 1e-12


def test_planar_batch_equals_planar_penetration():
    """A car-like box turned in the plane against random polytopes: depth within the plane,
    normal and witnesses as the per-pair 2-D separating-axis test on Qhull's hulls."""
    from ccdrake.geometry.distance import planar_penetration, planar_penetration_batch

    rng = np.random.default_rng(8)
    M = 400
    box = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    turn = lambda a: np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    va = np.stack([(box * [0.2, 0.1, 0.05]) @ turn(rng.uniform(0, 6.3)).T + [*rng.normal(size=2) * 0.1, 0]
                   for _ in range(M)])
    vb = np.stack([rng.normal(size=(12, 3)) * [0.2, 0.2, 0.3] + [*rng.normal(size=2) * 0.1, 0.1]
                   for _ in range(M)])
    idx = np.flatnonzero(gjk_distance(va, vb)[1])
    assert idx.size > 300
    res = planar_penetration_batch(va[idx], vb[idx], [0, 0, 1])
    for r, i in enumerate(idx):
        ref = planar_penetration(va[i], vb[i], [0, 0, 1])
        assert res.distance[r] == pytest.approx(ref.distance[0], abs=1e-12)
        np.testing.assert_allclose(res.normal[r], ref.normal[0], atol=1e-12)
        np.testing.assert_allclose(res.point_a[r], ref.point_a[0], atol=1e-12)
    assert np.all(np.abs(res.normal[:, 2]) < 1e-15)  # never out of the plane
