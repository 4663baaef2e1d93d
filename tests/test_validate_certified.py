"""The certified validator (ValidationSettings(method="certified"), the default): its motion
bounds, its verified clearances, its reproduction of the dense samples, and above all that it
accepts and rejects exactly the paths the dense 2 mm check does (recorded planner paths and
perturbations of them in tests/data/validator_paths.npz, built by
``benchmarks/validation_paths.py testdata``)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from ccdrake.robots import build_robot
from ccdrake.scenes.model import AttachedObject, Box, Cylinder, Obstacle, Scene, Sphere
from ccdrake.validation import ValidationSettings, check_state, validate, validator_for
from ccdrake.validation import _kernels as K
from ccdrake.validation.certified import CertifiedSweep, cert_model
from ccdrake.validation.checker import DenseCells

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
DENSE = ValidationSettings(method="dense")
CERT = ValidationSettings(method="certified")
DATA = Path(__file__).parent / "data" / "validator_paths.npz"


def _pose(p=(0, 0, 0)) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    return X


def _franka(obstacles=(), **kw) -> Scene:
    return Scene(robot="franka", start=READY, goal=READY, obstacles=tuple(obstacles), **kw)


def _shelf() -> Scene:
    """A table, a shelf board over the arm and a post beside it: pairs near the ready pose."""
    return _franka([
        Obstacle("table", Box((1.2, 1.2, 0.04)), _pose((0.4, 0.0, -0.03))),
        Obstacle("board", Box((0.5, 0.6, 0.02)), _pose((0.45, 0.0, 0.95))),
        Obstacle("post", Cylinder(0.03, 0.6), _pose((0.35, 0.35, 0.3))),
        Obstacle("ball", Sphere(0.05), _pose((0.6, -0.3, 0.4))),
    ])


def _random_path(rng, robot, T=6, spread=0.5):
    q = np.clip(READY + rng.normal(scale=spread, size=(T, 7)).cumsum(axis=0) * 0.5,
                robot.lower + 0.05, robot.upper - 0.05)
    return q


# ---------------------------------------------------------------------------- building blocks
def test_dense_cells_reproduce_the_dense_samples_bit_for_bit():
    rng = np.random.default_rng(0)
    scene = _shelf()
    V = validator_for(scene)
    P = _random_path(rng, V.robot)
    u, _, _ = V.dense_samples(P, 0.002)
    cells = DenseCells(V, P, 0.002)
    np.testing.assert_array_equal(cells.samples([(0.0, P.shape[0] - 1.0)]), u)
    spans = [(0.3, 0.31), (1.0, 1.0), (2.5, 3.7), (4.9, 5.0)]
    cells = DenseCells(V, P, 0.002)
    got = cells.samples(spans)
    want = u[np.any([(u >= a) & (u <= b) for a, b in spans], axis=0)]
    np.testing.assert_array_equal(got, want)
    # The car along arcs.
    car = Scene(robot="car", start=[0, 0, 0], goal=[0, 0, 0], car_size=(0.4, 0.2, 0.1),
                turning_radius=0.3, obstacles=(Obstacle("w", Box((0.1, 2, 0.2)), _pose((3, 0, 0))),))
    Vc = validator_for(car)
    Pc = np.cumsum(rng.normal(scale=0.2, size=(9, 3)), axis=0)
    uc, _, _ = Vc.dense_samples(Pc, 0.002)
    np.testing.assert_array_equal(DenseCells(Vc, Pc, 0.002).samples([(0.0, 8.0)]), uc)


def _sphere_points(n):
    v = np.random.default_rng(5).normal(size=(n, 3))
    return 0.25 * v / np.linalg.norm(v, axis=1, keepdims=True)


def _rim_points(n):
    rng = np.random.default_rng(6)
    a = rng.uniform(0, 2 * np.pi, n)
    return np.c_[0.1 * np.cos(a), 0.1 * np.sin(a), rng.uniform(-0.3, 0.3, n)]


def test_support_functions_bound_every_shape_point():
    rng = np.random.default_rng(1)
    R, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R * np.sign(np.linalg.det(R)), rng.normal(size=3)
    shapes = {
        K.BOX: (np.array([0.1, 0.2, 0.3]),
                lambda n: np.sign(rng.uniform(-1, 1, (n, 3))) * [0.1, 0.2, 0.3]),  # corners
        K.SPHERE: (np.array([0.25, 0, 0]), _sphere_points),
        K.CYLINDER: (np.array([0.1, 0.3, 0]), _rim_points),
    }
    verts = np.zeros((0, 3))
    for kind, (par, sample) in shapes.items():
        pts = sample(4000) @ X[:3, :3].T + X[:3, 3]
        for _ in range(20):
            n = rng.normal(size=3)
            n /= np.linalg.norm(n)
            h = K.support(kind, X, par, 0, 0, verts, n)
            assert h >= (pts @ n).max() - 1e-12  # an upper bound on n . x over the shape
            assert h <= (pts @ n).max() + 0.02  # and a tight one (dense surface samples)
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * 0.1
    n = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    assert K.support(K.CONVEX, X, np.zeros(3), 0, 8, cube, n) == pytest.approx(
        ((cube @ X[:3, :3].T + X[:3, 3]) @ n).max(), abs=1e-12)


def test_verified_separation_is_a_lower_bound_and_tight_along_drakes_normal():
    rng = np.random.default_rng(2)
    scene = _shelf()
    V = validator_for(scene)
    M = cert_model(V)
    sd = V.sd
    n_pairs = 0
    for q in _random_path(rng, V.robot, T=12, spread=0.4):
        sd.plant.SetPositions(sd.plant_context, q)
        X = M.poses(q)
        a, o, _, _ = K.state_kinematics(X, M.frame_body, M.X_BF, M.axis, M.rev, M.pts, M.pt_body,
                                        M.rpts, M.rpt_body, M.rpt_group, M.anc, len(M.groups))
        for p in sd.query_object().ComputeSignedDistancePairwiseClosestPoints(0.2):
            if not (V._is_robot[p.id_A] ^ V._is_robot[p.id_B]) or p.distance <= 1e-6:
                continue
            ga, ob, n = (p.id_A, p.id_B, np.asarray(p.nhat_BA_W)) if V._is_robot[p.id_A] else (
                p.id_B, p.id_A, -np.asarray(p.nhat_BA_W))
            for normal, tight in [(n, True)] + [(v / np.linalg.norm(v), False)
                                                 for v in rng.normal(size=(3, 3))]:
                sep, _, _ = K.pair_certificates(
                    X, M.pts, M.pt_body, a, o, M.rev, M.anc, M.geo_start, M.geo_end, M.geo_group,
                    np.array([M.geo_of[ga]]), np.array([-1]), normal[None].copy(),
                    np.array([M.obs_of[ob]]), M.ob_kind, M.ob_X, M.ob_par, M.ob_vs, M.ob_ve,
                    M.ob_verts, np.zeros((1, 7)))
                assert sep[0] <= p.distance + 1e-9
                if tight:
                    assert sep[0] >= p.distance * (1 - 5e-3) - 1e-6
            n_pairs += 1
    assert n_pairs > 10


def _shape_points(M, X):
    """World positions of the model's shape points (hull vertices, box corners) at poses X."""
    return np.einsum("pij,pj->pi", X[M.pt_body, :3, :3], M.pts) + X[M.pt_body, :3, 3]


@pytest.mark.parametrize("seed", range(3))
def test_motion_bounds_hold_along_the_path(seed):
    """From random states of random paths, no point travels more than its bound up to the
    reach of a budget: group entries (path length), self pairs (path length relative to the
    pair's other part) and directional entries (displacement along the pair's normal)."""
    rng = np.random.default_rng(seed)
    V = validator_for(_shelf())
    M = cert_model(V)
    P = _random_path(rng, V.robot, T=5, spread=0.6)
    sweep = CertifiedSweep(V, M, P, CERT, arcs=False)
    G, Np = len(M.groups), len(M.pairs)
    binding = 0
    for u in rng.uniform(0.5, 3.5, 2):
        s = sweep.check(float(u))
        for limit in (4.0, 0.0):
            beta = np.full(s.beta.shape, 0.03)
            reach, _ = K.reach(s.u, limit, s.rate, s.Hin, s.Hout, s.s_lo, s.s_hi, sweep.w, beta)
            binding += int(np.sum(reach != limit))
            us = np.linspace(s.u, limit, 300)
            Q = V._interp(P, us)
            X = np.stack([M.poses(q) for q in Q])
            W = np.stack([_shape_points(M, x) for x in X])
            for e in range(len(beta)):
                inside = (us - s.u) * np.sign(limit - s.u) <= abs(reach[e] - s.u)
                We, Xe = W[inside], X[inside]
                if e < G:  # path length of every point of the group
                    r = slice(M.g_start[e], M.g_end[e])
                    L = np.linalg.norm(np.diff(We[:, r], axis=0), axis=2).sum(axis=0).max()
                elif e < G + Np:  # relative to the other group's body (a chain: ga is above gb)
                    ga, gb = M.pairs[e - G]
                    B = Xe[:, M.pt_body[M.g_start[ga]]]
                    r = slice(M.g_start[gb], M.g_end[gb])
                    rel = np.einsum("tji,tpj->tpi", B[:, :3, :3], We[:, r] - B[:, None, :3, 3])
                    L = np.linalg.norm(np.diff(rel, axis=0), axis=2).sum(axis=0).max()
                else:  # displacement along the pair's normal
                    k = e - G - Np
                    r = slice(M.geo_start[s.key_geo[k]], M.geo_end[s.key_geo[k]])
                    L = np.abs(np.diff(We[:, r] @ s.key_n[k], axis=0)).sum(axis=0).max()
                assert L <= 0.03 * (1 + 1e-6) + 1e-9, (e, L)
    assert binding > 0  # the budget bounds some reach


def test_car_arc_rates_bound_the_corners_path_length():
    rng = np.random.default_rng(3)
    car = Scene(robot="car", start=[0, 0, 0], goal=[0, 0, 0], car_size=(0.4, 0.2, 0.1),
                turning_radius=0.3, obstacles=(Obstacle("w", Box((0.1, 2, 0.2)), _pose((3, 0, 0))),))
    V = validator_for(car)
    M = cert_model(V)
    P = np.cumsum(rng.normal(scale=0.3, size=(7, 3)), axis=0)
    sweep = CertifiedSweep(V, M, P, CERT, arcs=True)
    us = np.linspace(0, 6, 3001)
    Q = V._interp(P, us)
    X = np.array([M.poses(q)[M.pt_body[0]] for q in Q])
    W = np.einsum("tij,pj->tpi", X[:, :3, :3], M.pts) + X[:, None, :3, 3]
    for s in range(6):
        sel = (us >= s) & (us <= s + 1)
        L = np.linalg.norm(np.diff(W[sel], axis=0), axis=2).sum(axis=0).max()
        assert L <= sweep.rates_arc[:, s].max() * (1 + 1e-6)


# ---------------------------------------------------------------------------- equal verdicts
def _boundary(valid_at, lo: float, hi: float, iters: int = 40) -> tuple[float, float]:
    """Bisect a parameter between a valid (lo) and an invalid (hi) dense verdict."""
    assert valid_at(lo) and not valid_at(hi)
    for _ in range(iters):
        m = 0.5 * (lo + hi)
        if valid_at(m):
            lo = m
        else:
            hi = m
    return lo, hi


def test_grazing_car_verdicts_equal_on_both_sides_of_the_dense_boundary():
    """A kerb moved toward the car's side until the dense check just fails: at the last
    passing and the first failing offset the certified check says the same."""
    path = np.array([[-1.0, 0, 0], [1.0, 0.02, 0.05]])

    def scene(y):
        kerb = Obstacle("kerb", Box((0.05, 0.2, 0.2)), _pose((0.013, y, 0.0)))
        return Scene(robot="car", start=path[0], goal=path[1], obstacles=(kerb,),
                     car_size=(0.4, 0.2, 0.1))

    lo, hi = _boundary(lambda y: validate(scene(-y), path, settings=DENSE).valid, -0.3, -0.15)
    for y, expect in ((lo, True), (hi, False)):
        c = validate(scene(-y), path, settings=CERT)
        assert c.method == "certified" and c.valid is expect, (y, c.summary())
        d = validate(scene(-y), path, settings=DENSE)
        assert c.min_clearance == pytest.approx(d.min_clearance, abs=1e-9)
        assert c.n_checks < d.n_checks


def test_grazing_franka_verdicts_equal_on_both_sides_of_the_dense_boundary():
    """The arm's hand sweeps past a post, moved toward it until the dense check just fails."""
    robot = build_robot(_franka())
    tip = robot.frame_pose(READY, "panda_hand_tcp")[:3, 3]
    qa, qb = READY.copy(), READY.copy()
    qa[0], qb[0] = -0.4, 0.4
    path = np.stack([qa, qb])

    def scene(dz):
        post = Obstacle("post", Box((0.02, 0.02, 0.2)), _pose(tip + [0.0, 0.0, -0.1 - dz]))
        return _franka([post])

    lo, hi = _boundary(lambda dz: validate(scene(dz), path, robot=robot, settings=DENSE,
                                           check_ends=False).valid, 0.06, -0.02, iters=30)
    for dz, expect in ((lo, True), (hi, False)):
        c = validate(scene(dz), path, robot=robot, settings=CERT, check_ends=False)
        assert c.valid is expect, (dz, c.summary())
        assert c.n_fallback > 0  # the dense samples near the graze decided


def test_attached_tool_and_self_collision_verdicts_match():
    """An attached bar (its levers count: it is rigid on the hand) sweeping into a wall, and
    the wrist folding onto link 5: both methods reject, at the same dense sample."""
    att = AttachedObject("bar", Box((0.02, 0.02, 0.35)), pose=_pose((0, 0, 0.2)),
                         touch_links=("panda_leftfinger", "panda_rightfinger", "panda_hand"))
    robot = build_robot(_franka(attached=att))
    X = robot.frame_pose(READY, "panda_hand") @ _pose((0, 0, 0.35))
    wall = Obstacle("wall", Box((0.3, 0.02, 0.3)), _pose(X[:3, 3] + [0, 0.2, 0]))
    scene = _franka([wall], attached=att)
    q1 = READY.copy()
    q1[0] = 0.8
    for P in (np.stack([READY, q1]), np.stack([READY, np.array([0, 0, 0, -0.1, 0, 0, 0.0])])):
        d = validate(scene, P, settings=DENSE, check_ends=False)
        c = validate(scene, P, settings=CERT, check_ends=False)
        assert not d.valid and not c.valid
        assert c.first_violation.kind == d.first_violation.kind
        assert c.first_violation.path_fraction == d.first_violation.path_fraction
        assert c.first_violation.bodies == d.first_violation.bodies
        assert c.min_clearance == pytest.approx(d.min_clearance, abs=1e-12)


def test_settings_choose_the_method():
    with pytest.raises(Exception, match="method"):
        ValidationSettings(method="fast")
    with pytest.raises(Exception, match="certify_max_distance"):
        ValidationSettings(certify_max_distance=0.0)
    scene = _shelf()
    P = np.stack([READY, READY + 0.05])
    assert validate(scene, P, settings=DENSE, check_ends=False).method == "dense"
    c = validate(scene, P, check_ends=False)
    assert c.method == "certified" and "certified steps" in c.summary()
    assert json.loads(json.dumps(c.as_dict()))["method"] == "certified"
    # One configuration: the dense check of it (there is nothing to step over).
    assert validate(scene, READY[None], check_ends=False).method == "dense"
    assert check_state(scene, READY).valid


# ---------------------------------------------------------------------------- recorded paths
def _recorded():
    if not DATA.is_file():
        return [], {}
    z = np.load(DATA)
    index, flat = json.loads(str(z["index"])), z["paths"]
    rows, k = [], 0
    for row in index:
        m = int(np.prod(row["shape"]))
        rows.append(row | {"path": flat[k:k + m].reshape(row["shape"])})
        k += m
    return rows, json.loads(str(z["scenes"]))


ROWS, SCENES = _recorded()
_SCENE_CACHE: dict = {}


def _scene_of(spec: str):
    if spec not in _SCENE_CACHE:
        if spec in SCENES:
            from ccdrake.scenes.yaml_io import scene_from_dict

            _SCENE_CACHE[spec] = scene_from_dict(SCENES[spec], source=spec)
        else:
            from ccdrake.scenes import load

            name, _, seed = spec.partition(":")[2].partition(":")
            _SCENE_CACHE[spec] = load(name, int(seed) if seed else None)
    return _SCENE_CACHE[spec]


def _close(c: float, d: float) -> bool:
    """Minimum clearances agree: the certified one is a true clearance of the path, the dense
    one the least over its samples (each may be the lower by their sampling)."""
    return abs(c - d) <= max(5e-4, 0.1 * abs(d))


FAST_SPECS = ("load:car_gap", "load:tool-extraction-hard:0", "mbm:box_panda/0006")


def _check_row(row, recompute: bool) -> None:
    V = validator_for(_scene_of(row["spec"]))
    c = V.validate(row["path"], CERT)
    ref = row
    if recompute:
        d = V.validate(row["path"], DENSE)
        assert d.valid == row["valid"], "the dense reference changed"
        ref = {"valid": d.valid, "min_clearance": d.min_clearance,
               "min_self_clearance": d.min_self_clearance}
    label = f"{row['spec']} {row['kind']}"
    assert c.valid == ref["valid"], (label, c.summary())
    assert _close(c.min_clearance, ref["min_clearance"]), (label, c.min_clearance, ref)
    assert _close(c.min_self_clearance, ref["min_self_clearance"]), (label, c.summary())
    if not ref["valid"] and ref["min_clearance"] < 0:  # the deepest dense sample is checked
        assert c.min_clearance == pytest.approx(ref["min_clearance"], abs=1e-12), label


@pytest.mark.skipif(not ROWS, reason="tests/data/validator_paths.npz not built")
def test_recorded_paths_have_the_dense_verdicts():
    rows = [r for r in ROWS if r["spec"] in FAST_SPECS]
    assert len(rows) >= 10 and {r["valid"] for r in rows} == {True, False}
    assert any("graze" in r["kind"] for r in rows)
    for row in rows:
        _check_row(row, recompute=False)


@pytest.mark.slow
@pytest.mark.skipif(not ROWS, reason="tests/data/validator_paths.npz not built")
def test_all_recorded_paths_have_the_dense_verdicts():
    """Every recorded path, its dense verdict recomputed here."""
    for row in ROWS:
        _check_row(row, recompute=True)
