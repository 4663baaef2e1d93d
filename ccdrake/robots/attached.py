"""An object welded to a robot link (the grasped tool): planner pieces and Drake geometry.

For the planner the object is decomposed into convex pieces in the link frame
(`ccdrake.geometry.decompose.decompose_shape` at pose X_LO). It collides with the world and with
every robot body except its own link and its ``touch_links``. For the validator and the viewer
its ORIGINAL shape is registered on the link body (`ccdrake.robots.shapes.drake_shapes`).
"""

from __future__ import annotations

import dataclasses
import logging

import numpy as np
from pydrake.geometry import ProximityProperties

from ccdrake.errors import ProblemError
from ccdrake.robots.model import CollisionPiece, make_piece, rigid
from ccdrake.robots.shapes import drake_shapes
from ccdrake.scenes.model import AttachedObject, MeshShape

log = logging.getLogger(__name__)


def attached_group(attached: AttachedObject) -> str:
    """The self-collision group name of an attached object."""
    return f"attached:{attached.id}"


def _check_links(attached: AttachedObject, bodies: list[str]) -> None:
    if attached.link not in bodies:
        raise ProblemError(
            f"attached object {attached.id!r}: link {attached.link!r} is not a robot body; "
            f"known: {bodies}"
        )
    bad = [t for t in attached.touch_links if t not in bodies]
    if bad:
        raise ProblemError(
            f"attached object {attached.id!r}: touch_links {bad} are not robot bodies; "
            f"known: {bodies}"
        )


def _resolved(scene, shape):
    if isinstance(shape, MeshShape) and scene is not None:
        return dataclasses.replace(shape, path=str(scene.resolve(shape.path)))
    return shape


def attached_pieces(
    scene, attached: AttachedObject, bodies: list[str], settings=None
) -> list[CollisionPiece]:
    """Convex pieces of the attached object in its link's frame."""
    from ccdrake.geometry.decompose import decompose_shape

    _check_links(attached, bodies)
    shapes = decompose_shape(
        _resolved(scene, attached.shape), attached.pose, settings, name=attached.id
    )
    group = attached_group(attached)
    index = bodies.index(attached.link)
    return [
        make_piece(f"{group}:{k}", attached.link, index, s, group) for k, s in enumerate(shapes)
    ]


def attached_self_pairs(
    pieces: list[CollisionPiece], first: int, attached: AttachedObject, bodies: list[str]
) -> list[tuple[int, int]]:
    """Pairs (robot piece, attached piece) checked for self-collision."""
    skip = {attached.link, *attached.touch_links}
    robot = [i for i in range(first) if pieces[i].body not in skip]
    return [(i, j) for j in range(first, len(pieces)) for i in robot]


def attached_hook(scene, attached: AttachedObject):
    """A geometry hook registering the object's original shape on its link (collision + visual)."""

    def hook(plant, scene_graph) -> dict:
        body = plant.GetBodyByName(attached.link)
        shapes = drake_shapes(
            _resolved(scene, attached.shape),
            attached_group(attached),
            resolve=scene.resolve if scene is not None else (lambda p: p),
        )
        ids = []
        for piece in shapes.pieces:
            X = rigid(np.asarray(attached.pose) @ piece.X_OG)
            ids.append(
                plant.RegisterCollisionGeometry(
                    body, X, piece.shape, piece.name, ProximityProperties()
                )
            )
        plant.RegisterVisualGeometry(
            body,
            rigid(attached.pose),
            shapes.visual,
            f"{attached_group(attached)}:visual",
            np.array([0.85, 0.45, 0.1, 1.0]),
        )
        return {attached_group(attached): (attached.link, ids)}

    return hook
