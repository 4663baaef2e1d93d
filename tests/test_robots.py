"""Robot models: Franka and car kinematics from Drake, pieces, pair filter, attached objects."""

from __future__ import annotations

import numpy as np
import pytest

from ccdrake.errors import ProblemError
from ccdrake.robots import CollisionPiece, RobotModel, build_robot
from ccdrake.robots.franka import BODIES, NEVER_COLLIDE, panda_urdf
from ccdrake.scenes.model import AttachedObject, Box, Cylinder, Obstacle, Scene

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def _pose(p=(0, 0, 0), R=None) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    if R is not None:
        X[:3, :3] = R
    return X


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _mdh_chain(q) -> dict[str, np.ndarray]:
    """Franka's published modified-DH (Craig) chain, written independently of the URDF."""
    a = [0, 0, 0, 0.0825, -0.0825, 0, 0.088]
    d = [0.333, 0, 0.316, 0, 0.384, 0, 0]
    alpha = [0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, np.pi / 2]
    X = np.eye(4)
    out = {}
    for i in range(7):
        X = (
            X
            @ _pose(R=_rx(alpha[i]))
            @ _pose((a[i], 0, 0))
            @ _pose(R=_rz(q[i]))
            @ _pose((0, 0, d[i]))
        )
        out[f"panda_link{i + 1}"] = X
    out["panda_link8"] = X @ _pose((0, 0, 0.107))
    out["panda_hand"] = out["panda_link8"] @ _pose(R=_rz(-np.pi / 4))
    out["panda_hand_tcp"] = out["panda_hand"] @ _pose((0, 0, 0.1034))
    return out


@pytest.fixture(scope="module")
def franka() -> RobotModel:
    return build_robot(Scene(robot="franka", start=READY, goal=READY))


def test_franka_has_seven_dofs_and_published_limits(franka):
    assert franka.n_dof == 7
    assert franka.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    np.testing.assert_allclose(
        franka.lower, [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
    )
    np.testing.assert_allclose(
        franka.upper, [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
    )
    assert franka.bodies == BODIES
    assert franka.in_limits(READY) and not franka.in_limits(np.zeros(7))


def test_franka_fk_at_zero_matches_hand_computed_chain(franka):
    X = franka.frame_pose(np.zeros(7), "panda_hand")
    # Straight arm: flange at x = a7 = 0.088, z = d1 + d3 + d5 - flange = 0.926, pointing down.
    np.testing.assert_allclose(X[:3, 3], [0.088, 0.0, 0.926], atol=1e-9)
    np.testing.assert_allclose(X[:3, 2], [0, 0, -1], atol=1e-9)
    tcp = franka.frame_pose(np.zeros(7), "panda_hand_tcp")
    np.testing.assert_allclose(tcp[:3, 3], [0.088, 0.0, 0.926 - 0.1034], atol=1e-9)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_franka_fk_matches_dh_chain_at_random_q(franka, seed):
    q = np.random.default_rng(seed).uniform(franka.lower, franka.upper)
    ref = _mdh_chain(q)
    poses = franka.body_poses(q[None, :])[0]
    for name in ("panda_link1", "panda_link4", "panda_link7", "panda_hand"):
        np.testing.assert_allclose(
            poses[franka.body_index(name)], ref[name], atol=1e-9, err_msg=name
        )
    np.testing.assert_allclose(
        franka.frame_pose(q, "panda_hand_tcp"), ref["panda_hand_tcp"], atol=1e-9
    )


def test_body_poses_batch_equals_single_rows(franka):
    Q = np.random.default_rng(3).uniform(franka.lower, franka.upper, (5, 7))
    P = franka.body_poses(Q)
    assert P.shape == (5, len(franka.bodies), 4, 4)
    for t in range(5):
        for b in (0, 5, 10):
            np.testing.assert_allclose(
                P[t, b], franka.frame_pose(Q[t], franka.bodies[b]), atol=1e-12
            )


def test_point_jacobians_match_finite_differences(franka):
    rng = np.random.default_rng(4)
    q = rng.uniform(franka.lower + 0.1, franka.upper - 0.1)
    idx = np.array([2, 5, 8, 8, 9, 10])
    pts = rng.uniform(-0.1, 0.1, (idx.size, 3))
    J = franka.point_jacobians(q, idx, pts)
    assert J.shape == (idx.size, 3, 7)

    def world_points(qq):
        P = franka.body_poses(qq[None, :])[0, idx]
        return np.einsum("mij,mj->mi", P[:, :3, :3], pts) + P[:, :3, 3]

    h = 1e-6
    fd = np.stack(
        [(world_points(q + h * e) - world_points(q - h * e)) / (2 * h) for e in np.eye(7)], axis=2
    )
    np.testing.assert_allclose(J, fd, atol=1e-7)


def test_frame_jacobian_matches_finite_differences(franka):
    q = READY + 0.1
    J = franka.frame_jacobian(q, "panda_hand_tcp")
    assert J.shape == (6, 7)
    h = 1e-6
    for j in range(7):
        e = np.eye(7)[j] * h
        Xp, Xm = (
            franka.frame_pose(q + e, "panda_hand_tcp"),
            franka.frame_pose(q - e, "panda_hand_tcp"),
        )
        np.testing.assert_allclose(J[3:, j], (Xp[:3, 3] - Xm[:3, 3]) / (2 * h), atol=1e-7)
        dR = (Xp[:3, :3] - Xm[:3, :3]) / (2 * h) @ franka.frame_pose(q, "panda_hand_tcp")[:3, :3].T
        np.testing.assert_allclose(J[:3, j], [dR[2, 1], dR[0, 2], dR[1, 0]], atol=1e-6)


def test_fingers_fixed_at_the_scene_opening():
    for w in (0.0, 0.025):
        r = build_robot(Scene(robot="franka", start=READY, goal=READY, finger_opening=w))
        assert r.n_dof == 7 and r.finger_opening == w
        hand = r.frame_pose(READY, "panda_hand")
        left = r.frame_pose(READY, "panda_leftfinger")
        right = r.frame_pose(READY, "panda_rightfinger")
        np.testing.assert_allclose(np.linalg.solve(hand, left)[:3, 3], [0, w, 0.0584], atol=1e-12)
        np.testing.assert_allclose(np.linalg.solve(hand, right)[:3, 3], [0, -w, 0.0584], atol=1e-12)
    with pytest.raises(ProblemError, match="finger_opening"):
        panda_urdf(0.05)


def test_franka_pieces_and_self_pairs(franka):
    assert [p.body for p in franka.pieces] == BODIES
    for p in franka.pieces:
        assert isinstance(p, CollisionPiece)
        assert franka.bodies[p.body_index] == p.body
        np.testing.assert_allclose(p.radius, np.linalg.norm(p.shape.vertices, axis=1).max())
    # The hand is 20 cm wide across the fingers' travel; the finger hull is a few cm.
    hand = franka.pieces[BODIES.index("panda_hand")].shape.bounds
    assert 0.19 < hand[1, 1] - hand[0, 1] < 0.22
    finger = franka.pieces[BODIES.index("panda_leftfinger")].shape.bounds
    np.testing.assert_allclose(finger[1] - finger[0], [0.022, 0.0185 + 0.0075, 0.05450], atol=2e-3)
    pairs = {
        frozenset((franka.pieces[i].body, franka.pieces[j].body)) for i, j in franka.self_pairs
    }
    assert all(i < j for i, j in franka.self_pairs)
    assert not pairs & NEVER_COLLIDE
    for k in range(7):  # adjacent links are never checked
        assert frozenset((f"panda_link{k}", f"panda_link{k + 1}")) not in pairs
    for checked in [
        ("panda_link0", "panda_hand"),
        ("panda_link5", "panda_hand"),
        ("panda_link1", "panda_leftfinger"),
    ]:
        assert frozenset(checked) in pairs


def test_piece_hull_contains_link_geometry_and_moves_with_the_body(franka):
    q = np.random.default_rng(6).uniform(franka.lower, franka.upper)
    P = franka.body_poses(q[None, :])[0]
    b = franka.body_index("panda_link4")
    piece = franka.pieces[b]
    world = piece.shape.transformed(P[b, :3, :3], P[b, :3, 3])
    # Drake's own Convex geometry of that link, placed by Drake, lies in the transformed hull.
    sd = franka.diagram
    sd.set_positions(q)
    qo = sd.query_object()
    gid = sd.group_geometries["panda_link4"][0]
    X_WG = qo.GetPoseInWorld(gid).GetAsMatrix4()
    hull = qo.inspector().GetConvexHull(gid)
    verts = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    assert world.contains(verts @ X_WG[:3, :3].T + X_WG[:3, 3], tol=1e-7).all()


def test_attached_object_pieces_follow_the_hand():
    X_LO = _pose((0, 0, 0.16))
    att = AttachedObject(
        "tool",
        Box((0.03, 0.03, 0.12)),
        link="panda_hand",
        pose=X_LO,
        touch_links=("panda_leftfinger", "panda_rightfinger"),
    )
    r = build_robot(Scene(robot="franka", start=READY, goal=READY, attached=att))
    extra = [p for p in r.pieces if p.group == "attached:tool"]
    assert len(extra) == 1 and extra[0].body == "panda_hand"
    q = READY + 0.2
    X_WH = r.frame_pose(q, "panda_hand")
    P = r.body_poses(q[None, :])[0, extra[0].body_index]
    world = extra[0].shape.transformed(P[:3, :3], P[:3, 3])
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * [
        0.015,
        0.015,
        0.06,
    ]
    expected = (X_WH @ X_LO @ np.c_[corners, np.ones(8)].T).T[:, :3]
    np.testing.assert_allclose(
        np.sort(world.vertices, axis=0), np.sort(expected, axis=0), atol=1e-12
    )
    # Checked against the arm but not its own link nor the touch links.
    att_i = r.pieces.index(extra[0])
    partners = {r.pieces[i].body for i, j in r.self_pairs if j == att_i}
    assert "panda_link3" in partners and "panda_link7" in partners
    assert not partners & {"panda_hand", "panda_leftfinger", "panda_rightfinger"}


def test_attached_cylinder_is_contained_and_bad_links_raise():
    att = AttachedObject("rod", Cylinder(0.02, 0.2), link="panda_hand", pose=_pose((0, 0, 0.15)))
    r = build_robot(Scene(robot="franka", start=READY, goal=READY, attached=att))
    pieces = [p for p in r.pieces if p.group == "attached:rod"]
    assert pieces
    # The decomposition of a cylinder contains it: rim points lie inside some piece.
    t = np.linspace(0, 2 * np.pi, 50)
    rim = np.c_[0.02 * np.cos(t), 0.02 * np.sin(t), np.full(50, 0.25)]
    assert np.all(np.any([p.shape.contains(rim, tol=1e-9) for p in pieces], axis=0))
    bad = AttachedObject("rod", Cylinder(0.02, 0.2), link="gripper")
    with pytest.raises(ProblemError, match="link 'gripper'"):
        build_robot(Scene(robot="franka", start=READY, goal=READY, attached=bad))
    bad = AttachedObject("rod", Cylinder(0.02, 0.2), touch_links=("finger",))
    with pytest.raises(ProblemError, match="touch_links"):
        build_robot(Scene(robot="franka", start=READY, goal=READY, attached=bad))


def test_misuse_raises(franka):
    with pytest.raises(ProblemError, match="7 finite numbers"):
        franka.frame_pose(np.zeros(6), "panda_hand")
    with pytest.raises(ProblemError, match="unknown frame 'nope'"):
        franka.frame_pose(READY, "nope")
    with pytest.raises(ProblemError, match=r"\(T, 7\)"):
        franka.body_poses(np.zeros((3, 6)))
    with pytest.raises(ProblemError, match="body indices"):
        franka.point_jacobians(READY, [11], np.zeros((1, 3)))
    with pytest.raises(ProblemError, match="unknown robot"):
        build_robot(type("S", (), {"robot": "kuka"})())


# ---------------------------------------------------------------------------- car
def test_car_poses_jacobians_and_limits():
    obstacles = (
        Obstacle("wall", Box((0.2, 4.0, 0.5)), _pose((3.0, 0.0, 0.0))),
        Obstacle("post", Box((0.2, 0.2, 0.5)), _pose((-1.0, -2.0, 0.0))),
    )
    scene = Scene(
        robot="car", start=[0, 0, 0], goal=[1, 1, 0], obstacles=obstacles, car_size=(0.4, 0.2, 0.1)
    )
    car = build_robot(scene)
    assert car.n_dof == 3 and car.bodies == ["car"]
    np.testing.assert_allclose(car.lower[:2], [-1.1 - 0.5, -2.1 - 0.5])
    np.testing.assert_allclose(car.upper[:2], [3.1 + 0.5, 2.0 + 0.5])
    np.testing.assert_allclose([car.lower[2], car.upper[2]], [-2 * np.pi, 2 * np.pi])
    q = np.array([0.5, -0.3, 0.7])
    X = car.body_poses(q[None, :])[0, 0]
    np.testing.assert_allclose(X, _pose((0.5, -0.3, 0.0), _rz(0.7)), atol=1e-12)
    p = np.array([[0.2, 0.1, 0.05]])
    J = car.point_jacobians(q, [0], p)[0]
    c, s = np.cos(0.7), np.sin(0.7)
    dtheta = np.array([-s * 0.2 - c * 0.1, c * 0.2 - s * 0.1, 0.0])
    np.testing.assert_allclose(J, np.c_[[1, 0, 0], [0, 1, 0], dtheta], atol=1e-12)
    piece = car.pieces[0]
    np.testing.assert_allclose(piece.shape.bounds, [[-0.2, -0.1, -0.05], [0.2, 0.1, 0.05]])
    assert len(car.self_pairs) == 0
    with pytest.raises(ProblemError, match="car_size"):
        from ccdrake.robots.car import build_car

        build_car(scene, size=(0.4, -0.2, 0.1))
