"""A planar car: one box body on a Drake ``PlanarJoint`` (x m, y m, theta rad) in the xy plane.

The body frame is the box centre (the box spans ``z in [-h/2, h/2]``); ``scene.car_size`` is
(length along body x, width along body y, height). Joint limits on x and y are the obstacles'
bounding box in the xy plane (and the start and goal, with a margin); theta is limited to
+/- 2 pi. A scene without obstacles gets +/- `DEFAULT_EXTENT` m.
"""

from __future__ import annotations

import logging

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import ProximityProperties
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import PlanarJoint, SpatialInertia

from ccdrake.errors import ProblemError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.robots.attached import attached_hook, attached_pieces, attached_self_pairs
from ccdrake.robots.model import RobotModel, make_piece
from ccdrake.robots.shapes import load_trimesh
from ccdrake.scenes.model import Box, Cylinder, MeshShape, Sphere

log = logging.getLogger(__name__)

BODY = "car"
JOINT = "car_planar"
DEFAULT_EXTENT = 10.0  # m: half-width of the xy limits when the scene has no obstacles
MARGIN = 0.5  # m: added around the obstacles' bounds (and the start and goal)
THETA_LIMIT = 2 * np.pi  # rad


def _corners(half) -> np.ndarray:
    h = np.asarray(half, dtype=float)
    return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h


def _shape_points(shape, scene) -> np.ndarray:
    """Points in the object frame whose hull contains the shape."""
    if isinstance(shape, Box):
        return _corners(np.asarray(shape.size, dtype=float) / 2)
    if isinstance(shape, Cylinder):
        return _corners([shape.radius, shape.radius, shape.length / 2])
    if isinstance(shape, Sphere):
        return _corners([shape.radius] * 3)
    if isinstance(shape, MeshShape):
        path = scene.resolve(shape.path) if scene is not None else shape.path
        return np.asarray(
            load_trimesh(path, float(shape.scale), f"obstacle mesh {shape.path}").vertices
        )
    raise ProblemError(f"expected a Box, Cylinder, Sphere or MeshShape; got {type(shape).__name__}")


def car_limits(scene) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) for (x, y, theta) from the scene's obstacles, start and goal."""
    pts = []
    for ob in getattr(scene, "obstacles", ()):
        P = _shape_points(ob.shape, scene)
        pts.append(P @ ob.pose[:3, :3].T + ob.pose[:3, 3])
    if pts:
        allp = np.vstack(pts)[:, :2]
        lo, hi = allp.min(axis=0) - MARGIN, allp.max(axis=0) + MARGIN
    else:
        lo, hi = np.full(2, -DEFAULT_EXTENT), np.full(2, DEFAULT_EXTENT)
    for q in (getattr(scene, "start", None), getattr(scene, "goal", None)):
        if isinstance(q, np.ndarray) and q.shape == (3,):
            lo = np.minimum(lo, q[:2] - MARGIN)
            hi = np.maximum(hi, q[:2] + MARGIN)
    return np.r_[lo, -THETA_LIMIT], np.r_[hi, THETA_LIMIT]


def build_car(scene=None, *, size=None, decomposition=None) -> RobotModel:
    """The car `RobotModel` of a scene (its car_size, obstacles for limits, attached object)."""
    size = np.asarray(
        size if size is not None else getattr(scene, "car_size", (0.4, 0.2, 0.1)), dtype=float
    )
    if size.shape != (3,) or not np.all(np.isfinite(size)) or not np.all(size > 0):
        raise ProblemError(f"car_size must be 3 positive lengths (m); got {size.tolist()}")
    lower, upper = car_limits(scene)

    def load(plant: MultibodyPlant) -> None:
        instance = plant.AddModelInstance("car")
        body = plant.AddRigidBody(BODY, instance, SpatialInertia.SolidBoxWithMass(1.0, *size))
        joint = plant.AddJoint(PlanarJoint(JOINT, plant.world_frame(), body.body_frame()))
        joint.set_position_limits(lower, upper)
        if plant.geometry_source_is_registered():
            plant.RegisterCollisionGeometry(
                body, RigidTransform(), DrakeBox(*size), "car_box", ProximityProperties()
            )
            plant.RegisterVisualGeometry(
                body,
                RigidTransform(),
                DrakeBox(*size),
                "car_visual",
                np.array([0.2, 0.4, 0.9, 1.0]),
            )

    plant = MultibodyPlant(0.0)
    load(plant)
    plant.Finalize()
    shape = ConvexObject.from_points(_corners(size / 2), BODY, source="car box")
    pieces = [make_piece(BODY, BODY, 0, shape)]
    pairs: list[tuple[int, int]] = []
    hook = None
    attached = getattr(scene, "attached", None)
    if attached is not None:
        pieces += attached_pieces(scene, attached, [BODY], decomposition)
        pairs += attached_self_pairs(pieces, 1, attached, [BODY])
        hook = attached_hook(scene, attached)
    model = RobotModel(
        name="car",
        plant=plant,
        joint_names=[f"{JOINT}_x", f"{JOINT}_y", f"{JOINT}_theta"],
        bodies=[BODY],
        pieces=pieces,
        self_pairs=np.asarray(pairs, dtype=np.int64).reshape(-1, 2),
        loader=load,
        geometry_hook=hook,
    )
    model.plane_normal = np.array([0.0, 0.0, 1.0])  # it moves in the world xy-plane only
    return model
