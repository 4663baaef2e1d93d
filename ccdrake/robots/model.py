"""The robot model the planner and the validator share: Drake kinematics plus convex pieces.

A `RobotModel` wraps a finalized Drake `MultibodyPlant` (kinematics only, no SceneGraph) and turns
its queries into arrays at the edge: body poses for a batch of waypoints, translational Jacobians
of points fixed on bodies (the ``J_p(q)`` of ``d/dq SDF(p(q)) = grad SDF(p)^T J_p(q)``), and frame
poses and Jacobians for pose goals. It also carries the robot's collision pieces for the planner
(convex polytopes in body frames) and the self-collision pair list.

The same robot can be built a second time inside a diagram with a SceneGraph
(`RobotModel.build_diagram`), with its original collision shapes (link meshes as Drake
``Convex``, finger boxes, the attached object's own shape), for the validator and the viewer.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometryId,
    GeometrySet,
    SceneGraph,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import FrameIndex, JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder

from ccdrake.errors import ProblemError
from ccdrake.geometry.convex import ConvexObject

log = logging.getLogger(__name__)


@dataclass(frozen=True, eq=False)
class CollisionPiece:
    """One convex collision piece of the robot, fixed on a body.

    name : label ("panda_link3", "attached:tool:2").
    body : name of the body carrying it (a plant body name).
    body_index : index into `RobotModel.bodies` (and axis 1 of `RobotModel.body_poses`).
    shape : the polytope in the BODY frame, metres.
    radius : max distance of a vertex from the body origin, metres (for step bounds).
    group : self-collision group: the body name for the robot's own pieces, ``"attached:<id>"``
        for the attached object's pieces. `RobotModel.self_pairs` is built from group pairs.
    """

    name: str
    body: str
    body_index: int
    shape: ConvexObject
    radius: float
    group: str = ""


def make_piece(
    name: str, body: str, body_index: int, shape: ConvexObject, group: str = ""
) -> CollisionPiece:
    """A `CollisionPiece` with its radius computed from the shape's vertices."""
    radius = float(np.sqrt((shape.vertices**2).sum(axis=1).max()))
    return CollisionPiece(name, body, body_index, shape, radius, group or body)


@dataclass(eq=False)
class SceneDiagram:
    """A robot built in a Drake diagram with a SceneGraph (for the validator and the viewer).

    plant, scene_graph, diagram : the systems; ``context`` is the diagram's context and
    ``plant_context`` / ``sg_context`` its subsystem contexts.
    group_geometries : collision GeometryIds of each self-collision group (body names and
        ``"attached:<id>"``), the same groups as `CollisionPiece.group`.
    bodies : plant Body of each name in `RobotModel.bodies`.
    """

    diagram: object
    plant: MultibodyPlant
    scene_graph: SceneGraph
    context: object
    plant_context: object
    sg_context: object
    group_geometries: dict[str, list[GeometryId]]
    group_body: dict[str, str]
    bodies: list

    def set_positions(self, q) -> None:
        self.plant.SetPositions(self.plant_context, np.asarray(q, dtype=float))

    def query_object(self):
        return self.scene_graph.get_query_output_port().Eval(self.sg_context)

    def inspector(self):
        return self.scene_graph.model_inspector()


# loader(plant, scene_graph_or_None) adds the robot's model instance(s) to a plant before Finalize
# and returns nothing; geometry_hook(plant, scene_graph) adds extra geometry (attached object)
# and returns {group name: (body name, [GeometryId])}.
Loader = Callable[[MultibodyPlant], None]
GeometryHook = Callable[[MultibodyPlant, SceneGraph], dict]


class RobotModel:
    """Kinematics and collision pieces of one robot.

    Attributes
    ----------
    name : "franka" or "car".
    n_dof : number of positions n.
    lower, upper : (n,) joint limits (rad or m).
    joint_names : names of the n position coordinates' joints (one per coordinate; the car's planar
        joint appears three times with suffixes _x, _y, _theta).
    bodies : names of the bodies that carry pieces (axis 1 of `body_poses`).
    pieces : the convex pieces (`CollisionPiece`), body frames.
    self_pairs : (K, 2) int piece index pairs checked for self-collision (i < j).
    plant, plant_context : a finalized kinematics-only MultibodyPlant and its default context.
    """

    def __init__(
        self,
        *,
        name: str,
        plant: MultibodyPlant,
        joint_names: list[str],
        bodies: list[str],
        pieces: list[CollisionPiece],
        self_pairs: np.ndarray,
        loader: Loader,
        geometry_hook: GeometryHook | None = None,
        finger_opening: float | None = None,
    ) -> None:
        self.name = name
        self.plant = plant
        self.plant_context = plant.CreateDefaultContext()
        self.n_dof = int(plant.num_positions())
        self.lower = np.asarray(plant.GetPositionLowerLimits(), dtype=float).copy()
        self.upper = np.asarray(plant.GetPositionUpperLimits(), dtype=float).copy()
        for arr in (self.lower, self.upper):
            arr.setflags(write=False)
        self.joint_names = list(joint_names)
        self.bodies = list(bodies)
        self.pieces = list(pieces)
        self.self_pairs = np.asarray(self_pairs, dtype=np.int64).reshape(-1, 2)
        self.self_pairs.setflags(write=False)
        self.finger_opening = finger_opening
        # Normal of the plane a planar robot moves in (None: it moves in 3-D). Penetration
        # depths are then measured along directions in that plane, the only ones it can move.
        self.plane_normal: np.ndarray | None = None
        self._loader = loader
        self._geometry_hook = geometry_hook
        self._body_objs = [plant.GetBodyByName(b) for b in self.bodies]
        self._world = plant.world_frame()
        self._diagram: SceneDiagram | None = None

    # ------------------------------------------------------------------ helpers
    def _q(self, q, what: str = "q") -> np.ndarray:
        arr = np.asarray(q, dtype=float).reshape(-1)
        if arr.shape != (self.n_dof,) or not np.all(np.isfinite(arr)):
            raise ProblemError(
                f"{what} must be {self.n_dof} finite numbers for the {self.name} robot; "
                f"got shape {np.shape(q)}"
            )
        return arr

    def _Q(self, Q) -> np.ndarray:
        arr = np.asarray(Q, dtype=float)
        if arr.ndim == 1:
            arr = arr[None, :]
        if arr.ndim != 2 or arr.shape[1] != self.n_dof or not np.all(np.isfinite(arr)):
            raise ProblemError(
                f"Q must be a finite (T, {self.n_dof}) array of configurations; "
                f"got shape {np.shape(Q)}"
            )
        return arr

    def _frame(self, frame_name: str):
        if not self.plant.HasFrameNamed(frame_name):
            names = sorted(
                {self.plant.get_frame(FrameIndex(i)).name() for i in range(self.plant.num_frames())}
            )
            raise ProblemError(
                f"unknown frame {frame_name!r} for the {self.name} robot; known: {names}"
            )
        return self.plant.GetFrameByName(frame_name)

    def body_index(self, body: str) -> int:
        """Index of a body name in `bodies`."""
        try:
            return self.bodies.index(body)
        except ValueError:
            raise ProblemError(
                f"unknown body {body!r}; the {self.name} robot's bodies are {self.bodies}"
            ) from None

    @property
    def checked_group_pairs(self) -> set[frozenset[str]]:
        """Pairs of self-collision groups (see `CollisionPiece.group`) that `self_pairs` checks."""
        return {
            frozenset((self.pieces[i].group, self.pieces[j].group))
            for i, j in self.self_pairs.tolist()
        }

    @property
    def groups(self) -> list[str]:
        """Self-collision group names, in piece order, without repeats."""
        return list(dict.fromkeys(p.group for p in self.pieces))

    def in_limits(self, q, tol: float = 0.0) -> bool:
        q = self._q(q)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    # ------------------------------------------------------------------ kinematics
    def body_poses(self, Q) -> np.ndarray:
        """X_WB of every body in `bodies` for each row of ``Q`` ((T, n)): (T, B, 4, 4)."""
        Q = self._Q(Q)
        T, B = Q.shape[0], len(self._body_objs)
        out = np.empty((T, B, 4, 4))
        plant, ctx, bodies = self.plant, self.plant_context, self._body_objs
        for t in range(T):
            plant.SetPositions(ctx, Q[t])
            for b, body in enumerate(bodies):
                out[t, b] = plant.EvalBodyPoseInWorld(ctx, body).GetAsMatrix4()
        return out

    def _joint_model(self):
        """Per position coordinate: (joint, kind, axis in its frame, use parent frame) and the
        (B, n) mask of which coordinates move which body in `bodies`, built once."""
        if getattr(self, "_jm", None) is not None:
            return self._jm
        from pydrake.multibody.tree import JointIndex

        plant = self.plant
        coords = [None] * self.n_dof
        for i in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(i))
            if j.num_positions() == 0:
                continue
            k0, kind = j.position_start(), j.type_name()
            if kind == "revolute":
                coords[k0] = (j, "rot", np.asarray(j.revolute_axis(), float), False)
            elif kind == "prismatic":
                coords[k0] = (j, "lin", np.asarray(j.translation_axis(), float), True)
            elif kind == "planar":  # (x, y) along the parent frame's axes, theta about its z
                coords[k0] = (j, "lin", np.array([1.0, 0, 0]), True)
                coords[k0 + 1] = (j, "lin", np.array([0, 1.0, 0]), True)
                coords[k0 + 2] = (j, "rot", np.array([0, 0, 1.0]), True)
            else:
                self._jm = False  # unsupported joint type: use Drake's Jacobians
                return self._jm
        mask = np.zeros((len(self.bodies), self.n_dof), dtype=bool)
        for k, (j, _, _, _) in enumerate(coords):
            moved = {int(b) for b in plant.GetBodiesKinematicallyAffectedBy([j.index()])}
            for b, body in enumerate(self._body_objs):
                mask[b, k] = int(body.index()) in moved
        self._jm = (coords, mask)
        return self._jm

    def joint_axes(self, Q) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """World axes (T, n, 3), points on them (T, n, 3) and kinds (n,) (True = revolute) of
        every position coordinate at each configuration; None if a joint type is unsupported."""
        jm = self._joint_model()
        if jm is False:
            return None
        coords, _ = jm
        Q = self._Q(Q)
        T = Q.shape[0]
        axes = np.empty((T, self.n_dof, 3))
        origins = np.empty((T, self.n_dof, 3))
        plant, ctx = self.plant, self.plant_context
        frames = [(j.frame_on_parent() if par else j.frame_on_child(), j.frame_on_child())
                  for j, _, _, par in coords]
        for t in range(T):
            plant.SetPositions(ctx, Q[t])
            for k, ((fa, fo), (_, _, ax, _)) in enumerate(zip(frames, coords)):
                Xa = fa.CalcPoseInWorld(ctx)
                axes[t, k] = Xa.rotation().matrix() @ ax
                origins[t, k] = fo.CalcPoseInWorld(ctx).translation()
        revolute = np.array([c[1] == "rot" for c in coords])
        return axes, origins, revolute

    def point_jacobians_batch(self, joint_axes, t_idx, body_idx, points_W) -> np.ndarray:
        """Translational Jacobians (R, 3, n) of world points fixed on bodies, vectorized.

        ``joint_axes`` from `joint_axes(Q)`; row r is the point ``points_W[r]`` on body
        ``body_idx[r]`` at configuration ``t_idx[r]``. Column k is ``a_k x (p - o_k)`` for a
        revolute coordinate and ``a_k`` for a prismatic one, where coordinate k moves the body.
        """
        axes, origins, revolute = joint_axes
        _, mask = self._joint_model()
        a = axes[t_idx]  # (R, n, 3)
        lever = points_W[:, None, :] - origins[t_idx]
        cols = np.where(revolute[None, :, None], np.cross(a, lever), a)
        cols *= mask[body_idx][:, :, None]
        return np.swapaxes(cols, 1, 2)

    def point_jacobians(self, q, body_idx, points_B) -> np.ndarray:
        """Translational Jacobians (world frame, w.r.t. qdot) of points fixed on bodies.

        q : (n,); body_idx : (M,) indices into `bodies`; points_B : (M, 3) points in those body
        frames. Returns (M, 3, n). One Drake call per distinct body, all its points batched.
        """
        q = self._q(q)
        idx = np.asarray(body_idx, dtype=np.int64).reshape(-1)
        pts = np.asarray(points_B, dtype=float).reshape(-1, 3)
        if pts.shape[0] != idx.shape[0]:
            raise ProblemError(
                f"point_jacobians: body_idx has {idx.shape[0]} entries but points_B has "
                f"{pts.shape[0]} rows"
            )
        if idx.size and (idx.min() < 0 or idx.max() >= len(self.bodies)):
            raise ProblemError(
                f"point_jacobians: body indices must be in [0, {len(self.bodies)}); "
                f"got {idx.min()}..{idx.max()}"
            )
        self.plant.SetPositions(self.plant_context, q)
        out = np.empty((idx.shape[0], 3, self.n_dof))
        for b in np.unique(idx):
            rows = np.flatnonzero(idx == b)
            J = self.plant.CalcJacobianTranslationalVelocity(
                self.plant_context,
                JacobianWrtVariable.kQDot,
                self._body_objs[b].body_frame(),
                np.asfortranarray(pts[rows].T),
                self._world,
                self._world,
            )
            out[rows] = J.reshape(rows.size, 3, self.n_dof)
        return out

    def frame_pose(self, q, frame_name: str) -> np.ndarray:
        """X_WF (4, 4) of a named plant frame (body or frame name, e.g. "panda_hand_tcp")."""
        frame = self._frame(frame_name)
        self.plant.SetPositions(self.plant_context, self._q(q))
        return frame.CalcPoseInWorld(self.plant_context).GetAsMatrix4()

    def frame_jacobian(self, q, frame_name: str) -> np.ndarray:
        """Spatial Jacobian (6, n) of a named frame's origin in world: rows 0-2 angular, 3-5
        translational, w.r.t. qdot."""
        frame = self._frame(frame_name)
        self.plant.SetPositions(self.plant_context, self._q(q))
        return self.plant.CalcJacobianSpatialVelocity(
            self.plant_context,
            JacobianWrtVariable.kQDot,
            frame,
            np.zeros(3),
            self._world,
            self._world,
        )

    # ------------------------------------------------------------------ geometry diagram
    @property
    def diagram(self) -> SceneDiagram:
        """The robot and its attached object in a diagram with a SceneGraph (built on first use)."""
        if self._diagram is None:
            self._diagram = self.build_diagram()
        return self._diagram

    @property
    def scene_graph(self) -> SceneGraph:
        return self.diagram.scene_graph

    def build_diagram(
        self,
        extra: Callable[[MultibodyPlant, SceneGraph], None] | None = None,
        *,
        filter_self: bool = True,
    ) -> SceneDiagram:
        """A new diagram with this robot's original collision geometry and the attached object.

        ``extra(plant, scene_graph)`` may register more geometry before Finalize (obstacles).
        With ``filter_self`` the robot's self-collision filter is made to match `self_pairs`
        exactly (group pairs in `checked_group_pairs` allowed, every other robot pair excluded).
        """
        builder = DiagramBuilder()
        plant, sg = AddMultibodyPlantSceneGraph(builder, 0.0)
        self._loader(plant)
        groups: dict[str, list[GeometryId]] = {}
        group_body: dict[str, str] = {}
        hooked: dict[str, tuple[str, list]] = {}
        if self._geometry_hook is not None:
            hooked = self._geometry_hook(plant, sg)
        if extra is not None:
            extra(plant, sg)
        plant.Finalize()
        # Read the body geometry lists only now: pydrake hands out references into the plant's
        # vectors, which registering more geometry on the same body would invalidate.
        taken = {gid.get_value() for _, ids in hooked.values() for gid in ids}
        for name in self.bodies:
            body = plant.GetBodyByName(name)
            groups[name] = [
                g for g in plant.GetCollisionGeometriesForBody(body) if g.get_value() not in taken
            ]
            group_body[name] = name
        for group, (body_name, ids) in hooked.items():
            groups[group] = list(ids)
            group_body[group] = body_name
        diagram = builder.Build()
        context = diagram.CreateDefaultContext()
        plant_context = plant.GetMyMutableContextFromRoot(context)
        sg_context = sg.GetMyMutableContextFromRoot(context)
        if filter_self:
            _apply_self_filter(sg, sg_context, groups, self.checked_group_pairs)
        return SceneDiagram(
            diagram=diagram,
            plant=plant,
            scene_graph=sg,
            context=context,
            plant_context=plant_context,
            sg_context=sg_context,
            group_geometries=groups,
            group_body=group_body,
            bodies=[plant.GetBodyByName(b) for b in self.bodies],
        )

    def __repr__(self) -> str:
        return (
            f"RobotModel({self.name!r}, n_dof={self.n_dof}, bodies={len(self.bodies)}, "
            f"pieces={len(self.pieces)}, self_pairs={len(self.self_pairs)})"
        )


def _apply_self_filter(
    sg, sg_context, groups: dict[str, list], checked: set[frozenset[str]]
) -> None:
    """Make SceneGraph's robot self-collision filter equal to the model's group-pair list."""
    names = [g for g, ids in groups.items() if ids]
    decl = CollisionFilterDeclaration()
    for g in names:
        decl.ExcludeWithin(GeometrySet(groups[g]))
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            sa, sb = GeometrySet(groups[a]), GeometrySet(groups[b])
            if frozenset((a, b)) in checked:
                decl.AllowBetween(sa, sb)
            else:
                decl.ExcludeBetween(sa, sb)
    sg.collision_filter_manager(sg_context).Apply(decl)


def rigid(X) -> RigidTransform:
    """A Drake RigidTransform from a 4x4 array."""
    return RigidTransform(np.asarray(X, dtype=float))
