"""Compiled forward kinematics of a robot's kinematic tree, batched over configurations.

`RobotModel.body_poses` and `RobotModel.joint_axes` ask Drake one body (or joint frame) and one
configuration at a time: for the ~100 configurations of one collision query (waypoints and
midpoints) that alone costs milliseconds. Here the tree is read once from the plant (each joint's
fixed frames on its parent and child, its type and axis) and evaluated for every configuration
in one numba call: the poses of `RobotModel.bodies`, and the world axes and origins of the
position coordinates, the same quantities as Drake's (checked against it when built; `of`
returns None for a joint type it does not know, or if the check fails, and callers keep Drake).
"""

from __future__ import annotations

import numpy as np
from ccdrake._jit import njit

# Joint types of the compiled tree.
_WELD, _REVOLUTE, _PRISMATIC, _PLANAR = 0, 1, 2, 3


@njit(cache=True)
def _mul(A, B, out):  # pragma: no cover - compiled
    """out = A @ B for rigid 4x4 transforms (last row 0 0 0 1)."""
    for i in range(3):
        for j in range(4):
            s = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]
            if j == 3:
                s += A[i, 3]
            out[i, j] = s
    out[3, 0] = 0.0
    out[3, 1] = 0.0
    out[3, 2] = 0.0
    out[3, 3] = 1.0


@njit(cache=True)
def _joint_tf(kind, axis, q0, q1, q2, X_fixed, out):  # pragma: no cover - compiled
    """X_FM of a joint: weld (its fixed X_FM), revolute about axis, prismatic along axis,
    planar (x, y, theta about z)."""
    if kind == _WELD:
        for i in range(4):
            for j in range(4):
                out[i, j] = X_fixed[i, j]
        return
    for i in range(4):
        for j in range(4):
            out[i, j] = 1.0 if i == j else 0.0
    if kind == _PRISMATIC:
        out[0, 3] = axis[0] * q0
        out[1, 3] = axis[1] * q0
        out[2, 3] = axis[2] * q0
        return
    if kind == _PLANAR:
        c, s = np.cos(q2), np.sin(q2)
        out[0, 0], out[0, 1], out[1, 0], out[1, 1] = c, -s, s, c
        out[0, 3], out[1, 3] = q0, q1
        return
    # Revolute (Rodrigues).
    x, y, z = axis[0], axis[1], axis[2]
    c, s = np.cos(q0), np.sin(q0)
    C = 1.0 - c
    out[0, 0], out[0, 1], out[0, 2] = c + x * x * C, x * y * C - z * s, x * z * C + y * s
    out[1, 0], out[1, 1], out[1, 2] = y * x * C + z * s, c + y * y * C, y * z * C - x * s
    out[2, 0], out[2, 1], out[2, 2] = z * x * C - y * s, z * y * C + x * s, c + z * z * C


@njit(cache=True)
def chain_poses(Q, parent, kind, axis, qidx, X_PF, X_FM, X_MC, link_of_body, coord_link,
                coord_kind, coord_axis, want_axes, poses, axes, origins):  # pragma: no cover
    """Poses (T, B, 4, 4) of the wanted bodies and, with ``want_axes``, world axes and origins
    (T, n, 3) of the position coordinates, for every configuration row of Q (T, n).

    Links in topological order: link l hangs from link parent[l] (-1 the world) by a joint of
    type kind[l] with fixed frames X_PF[l] (on the parent) and X_MC[l] (the child body in the
    joint's child frame), so X_WC = X_WP X_PF X_FM(q) X_MC. Coordinate k belongs to the joint of
    link coord_link[k]: its axis is coord_axis[k] in the joint's F frame (revolute or
    prismatic, coord_kind 1 or 2) and its origin that of the joint's M frame, as
    `RobotModel.joint_axes` reports them.
    """
    T = Q.shape[0]
    L = parent.shape[0]
    n = coord_link.shape[0]
    Xw = np.empty((L, 4, 4))
    XF = np.empty((L, 4, 4))  # X_WF of each link's joint
    XM = np.empty((L, 4, 4))  # X_WM
    J = np.empty((4, 4))
    for t in range(T):
        for l in range(L):
            q0 = Q[t, qidx[l]] if qidx[l] >= 0 else 0.0
            q1 = Q[t, qidx[l] + 1] if kind[l] == _PLANAR else 0.0
            q2 = Q[t, qidx[l] + 2] if kind[l] == _PLANAR else 0.0
            _joint_tf(kind[l], axis[l], q0, q1, q2, X_FM[l], J)
            if parent[l] < 0:
                for i in range(4):
                    for j in range(4):
                        XF[l, i, j] = X_PF[l, i, j]
            else:
                _mul(Xw[parent[l]], X_PF[l], XF[l])
            _mul(XF[l], J, XM[l])
            _mul(XM[l], X_MC[l], Xw[l])
        for b in range(link_of_body.shape[0]):
            for i in range(4):
                for j in range(4):
                    poses[t, b, i, j] = Xw[link_of_body[b], i, j]
        if want_axes:
            for k in range(n):
                l = coord_link[k]
                for i in range(3):
                    axes[t, k, i] = (XF[l, i, 0] * coord_axis[k, 0] + XF[l, i, 1] * coord_axis[k, 1]
                                     + XF[l, i, 2] * coord_axis[k, 2])
                    origins[t, k, i] = XM[l, i, 3]


@njit(cache=True)
def point_gradients(axes, origins, revolute, moves, t_idx, body, points, normals, scale,
                    out):  # pragma: no cover - compiled
    """Rows ``scale[r] * normal[r]^T J(points[r])`` (R, n) of world points fixed on bodies.

    J is the translational Jacobian of `RobotModel.point_jacobians_batch`: column k is
    ``a_k x (p - o_k)`` for a revolute coordinate and ``a_k`` for a prismatic one, where
    coordinate k moves the body (moves (B, n)); axes and origins (T, n, 3) at each waypoint.
    Written without forming J: ``n . (a x (p - o)) = a . ((p - o) x n)``.
    """
    R = t_idx.shape[0]
    n = axes.shape[1]
    for r in range(R):
        t = t_idx[r]
        b = body[r]
        nx, ny, nz = normals[r, 0], normals[r, 1], normals[r, 2]
        px, py, pz = points[r, 0], points[r, 1], points[r, 2]
        sc = scale[r]
        for k in range(n):
            if not moves[b, k]:
                out[r, k] = 0.0
                continue
            ax, ay, az = axes[t, k, 0], axes[t, k, 1], axes[t, k, 2]
            if revolute[k]:
                lx, ly, lz = px - origins[t, k, 0], py - origins[t, k, 1], pz - origins[t, k, 2]
                cx, cy, cz = ly * nz - lz * ny, lz * nx - lx * nz, lx * ny - ly * nx
                out[r, k] = sc * (ax * cx + ay * cy + az * cz)
            else:
                out[r, k] = sc * (ax * nx + ay * ny + az * nz)


class KinematicChain:
    """The robot's tree as arrays for `chain_poses`; build with `KinematicChain.of(robot)`.

    moves (B, n): which coordinates move each body of `RobotModel.bodies`; revolute (n,).
    """

    def __init__(self, arrays, n_bodies: int, n_dof: int, revolute: np.ndarray) -> None:
        self._a = arrays
        self.n_bodies = n_bodies
        self.n_dof = n_dof
        self.revolute = revolute
        parent, link_of_body, coord_link = arrays[0], arrays[7], arrays[8]
        moves = np.zeros((n_bodies, n_dof), dtype=np.bool_)
        for b, l in enumerate(link_of_body):
            chain = set()
            while l >= 0:
                chain.add(int(l))
                l = parent[l]
            moves[b] = [int(c) in chain for c in coord_link]
        self.moves = moves

    @classmethod
    def of(cls, robot, *, check: int = 3, tol: float = 1e-9) -> KinematicChain | None:
        """The chain of ``robot`` (a `RobotModel`), or None when a joint type is not
        supported or the poses differ from Drake's by more than ``tol`` on ``check`` random
        configurations within the joint limits."""
        try:
            chain = cls._build(robot)
        except _Unsupported:
            return None
        rng = np.random.default_rng(0)
        lo = np.where(np.isfinite(robot.lower), robot.lower, -3.0)
        hi = np.where(np.isfinite(robot.upper), robot.upper, 3.0)
        Q = rng.uniform(lo, hi, size=(check, robot.n_dof))
        P, ax, org = chain.poses(Q, axes=True)
        if not np.allclose(P, robot.body_poses(Q), atol=tol, rtol=0):
            return None
        ref = robot.joint_axes(Q)
        if ref is not None and not (np.allclose(ax, ref[0], atol=tol, rtol=0)
                                    and np.allclose(org, ref[1], atol=tol, rtol=0)
                                    and np.array_equal(chain.revolute, ref[2])
                                    and np.array_equal(chain.moves, robot._joint_model()[1])):
            return None
        return chain

    def gradients(self, axes, origins, t_idx, body, points, normals, scale=None) -> np.ndarray:
        """`point_gradients` (R, n): ``scale * normal^T J(point)`` per row."""
        R = len(t_idx)
        out = np.empty((R, self.n_dof))
        if R:
            sc = np.ones(R) if scale is None else np.ascontiguousarray(scale, dtype=float)
            point_gradients(axes, origins, self.revolute, self.moves,
                            np.ascontiguousarray(t_idx, dtype=np.int64),
                            np.ascontiguousarray(body, dtype=np.int64),
                            np.ascontiguousarray(points, dtype=float),
                            np.ascontiguousarray(normals, dtype=float), sc, out)
        return out

    @classmethod
    def _build(cls, robot) -> KinematicChain:
        from pydrake.multibody.tree import JointIndex

        plant = robot.plant
        world = plant.world_body().index()
        by_child = {}
        for i in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(i))
            by_child[j.child_body().index()] = j
        order: list = []  # joints in topological order
        seen = {}

        def visit(body_index):
            if body_index == world:
                return -1
            if body_index in seen:
                return seen[body_index]
            j = by_child.get(body_index)
            if j is None:  # a free body (no joint): not a fixed-base tree
                raise _Unsupported
            p = visit(j.parent_body().index())
            order.append((j, p))
            seen[body_index] = len(order) - 1
            return seen[body_index]

        link_of_body = np.array([visit(b.index()) for b in robot._body_objs], dtype=np.int64)
        L = len(order)
        parent = np.array([p for _, p in order], dtype=np.int64)
        kind = np.zeros(L, np.int64)
        axis = np.zeros((L, 3))
        qidx = np.full(L, -1, np.int64)
        X_PF = np.zeros((L, 4, 4))
        X_FM = np.tile(np.eye(4), (L, 1, 1))
        X_MC = np.zeros((L, 4, 4))
        n = robot.n_dof
        coord_link = np.full(n, -1, np.int64)
        coord_kind = np.zeros(n, np.int64)
        coord_axis = np.zeros((n, 3))
        for l, (j, _) in enumerate(order):
            t = j.type_name()
            X_PF[l] = j.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix4()
            X_MC[l] = j.frame_on_child().GetFixedPoseInBodyFrame().inverse().GetAsMatrix4()
            if t == "weld":
                kind[l] = _WELD
                X_FM[l] = j.X_FM().GetAsMatrix4()
                continue
            k0 = j.position_start()
            qidx[l] = k0
            if t == "revolute":
                kind[l] = _REVOLUTE
                axis[l] = np.asarray(j.revolute_axis(), float)
                coord_link[k0], coord_kind[k0], coord_axis[k0] = l, 1, axis[l]
            elif t == "prismatic":
                kind[l] = _PRISMATIC
                axis[l] = np.asarray(j.translation_axis(), float)
                coord_link[k0], coord_kind[k0], coord_axis[k0] = l, 2, axis[l]
            elif t == "planar":
                kind[l] = _PLANAR
                coord_link[k0:k0 + 3] = l
                coord_kind[k0:k0 + 3] = (2, 2, 1)
                coord_axis[k0:k0 + 3] = np.eye(3)
            else:
                raise _Unsupported
        if np.any(coord_link < 0):
            raise _Unsupported  # a coordinate outside the robot's bodies' chains
        arrays = (parent, kind, axis, qidx, X_PF, X_FM, X_MC, link_of_body, coord_link, coord_kind,
                  coord_axis)
        return cls(arrays, len(link_of_body), n, coord_kind == 1)

    def poses(self, Q, axes: bool = False):
        """Body poses (T, B, 4, 4) for Q (T, n); with ``axes`` also (axes, origins), each
        (T, n, 3), of the position coordinates (as `RobotModel.joint_axes`)."""
        Q = np.ascontiguousarray(np.atleast_2d(Q), dtype=float)
        T = Q.shape[0]
        P = np.empty((T, self.n_bodies, 4, 4))
        ax = np.empty((T, self.n_dof, 3)) if axes else np.empty((0, self.n_dof, 3))
        org = np.empty_like(ax)
        chain_poses(Q, *self._a, bool(axes), P, ax, org)
        return (P, ax, org) if axes else P


class _Unsupported(Exception):
    pass
