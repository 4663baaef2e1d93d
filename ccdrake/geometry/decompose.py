"""Obstacles -> convex objects: the decomposition V_tot = {v_1, ..., v_nt} of the paper (Sec. II).

The front door of decomposition: `DecompositionSettings`, `decompose_shape` (one scene shape at a
pose) and `decompose_scene` (every obstacle of a scene). Primitives become one polytope each
(`ccdrake.geometry.primitives`: a box exactly, cylinders and spheres by containing polytopes,
`containment_error`); meshes go through `ccdrake.geometry.meshes` (their own hull when convex,
else CoACD with a verified disk cache).

No pydrake import here. Poses are 4x4 homogeneous transforms X_WO (world from object), metres.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import numbers
import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.meshes import coacd_parameters, decompose_mesh, load_mesh, write_obj
from ccdrake.geometry.primitives import (
    MAX_SPHERE_SUBDIVISIONS,
    box_polytope,
    cylinder_containment_error,
    cylinder_polytope,
    offset_polytope,
    placed,
    sphere_containment_error,
    sphere_polytope,
)
from ccdrake.settings import check_fields

if TYPE_CHECKING:  # pragma: no cover
    from ccdrake.scenes.model import Scene, Shape

logger = logging.getLogger(__name__)

__all__ = [
    "DecompositionSettings",
    "box_polytope",
    "containment_error",
    "cylinder_polytope",
    "decompose_mesh",
    "decompose_scene",
    "decompose_shape",
    "load_mesh",
    "offset_polytope",
    "sphere_polytope",
    "write_obj",
]


# Fields passed to coacd.run_coacd, in its signature order.
_COACD_FIELDS = (
    "threshold",
    "max_convex_hull",
    "preprocess_mode",
    "preprocess_resolution",
    "resolution",
    "mcts_nodes",
    "mcts_iterations",
    "mcts_max_depth",
    "pca",
    "merge",
    "decimate",
    "max_ch_vertex",
    "extrude",
    "extrude_margin",
    "apx_mode",
    "seed",
    "real_metric",
)


@dataclass(frozen=True)
class DecompositionSettings:
    """How obstacles become convex objects. Vary with ``dataclasses.replace``.

    The first block mirrors ``coacd.run_coacd`` (coacd 1.0.x) with its defaults; CoACD's
    README orders them by importance, ``threshold`` first.

    Attributes
    ----------
    threshold : float, default 0.05
        CoACD concavity threshold at which cutting stops, in (0, 1], relative to the mesh's
        bounding-box size (metres when ``real_metric``). Larger: fewer, coarser pieces.
    max_convex_hull : int, default -1
        Most pieces CoACD may return (only with ``merge``); -1 for no limit. A limit can leave
        pieces more concave than ``threshold``.
    preprocess_mode : {"auto", "on", "off"}, default "auto"
        CoACD's manifold remeshing: "auto" remeshes only a non-manifold input.
    preprocess_resolution : int, default 50
        Voxel resolution of that remeshing (CoACD suggests 20 to 100).
    resolution : int, default 2000
        Surface samples for CoACD's Hausdorff concavity measure (1e3 to 1e4).
    mcts_nodes : int, default 20
        Children per node of CoACD's Monte-Carlo tree search of cutting planes.
    mcts_iterations : int, default 150
        Iterations of that search.
    mcts_max_depth : int, default 3
        Depth of that search (cuts looked ahead).
    pca : bool, default False
        Align the mesh with its principal axes before cutting.
    merge : bool, default True
        Merge neighbouring pieces whose union stays within ``threshold``.
    decimate : bool, default False
        Limit each hull to ``max_ch_vertex`` vertices.
    max_ch_vertex : int, default 256
        Vertex limit per hull when ``decimate``.
    extrude : bool, default False
        Push neighbouring hulls apart along their shared faces by ``extrude_margin``.
    extrude_margin : float, default 0.01
        That margin, in CoACD's normalized units, >= 0.
    apx_mode : {"ch", "box"}, default "ch"
        Piece shape: convex hulls, or boxes (CoACD advises doubling ``threshold`` for boxes).
    seed : int, default 0
        CoACD's random seed; with it CoACD is deterministic (unsigned 32-bit).
    real_metric : bool, default False
        Read ``threshold`` in metres instead of normalized units (coacd >= 1.0.9 only).

    The rest are ccdrake's own.

    cylinder_facets : int, default 16
        Side faces of the prism circumscribing a cylinder, >= 3. Outward error
        ``radius * (1 / cos(pi / facets) - 1)``: 1.96 % of the radius at 16.
    sphere_subdivisions : int, default 2
        Subdivisions of the icosphere circumscribing a sphere, 0 to 4 (12, 42, 162, 642, 2562
        vertices). Outward error 25.8, 7.05, 1.81, 0.455, 0.114 % of the radius.
    piece_margin : float, default 0.0
        Metres by which every face plane of a CoACD piece is pushed outward (an exact offset of
        the halfspaces). CoACD's pieces can miss each other by micrometres (seen with small
        ``mcts_*`` and ``resolution``), which disconnects the intersection graph of Algorithm 1;
        a margin of a few times that gap closes it, at the price of a thicker obstacle.
    convex_rtol : float, default 1e-6
        A mesh whose hull volume exceeds its own volume by at most this fraction of the hull
        volume is taken as convex: one polytope, no CoACD.
    allow_open : bool, default False
        Accept a mesh that is not watertight and hand it to CoACD's manifold preprocessing
        (set ``preprocess_mode`` "auto" or "on"). Off by default: an open mesh has no inside, so
        the pieces may not match what the file's author meant.
    verbose : bool, default False
        Let CoACD print its progress log (otherwise only its errors).
    max_faces : int, default 10000
        Most triangles a scene's mesh obstacle may have, checked when the mesh is read for
        planning, before CoACD and the pair tests (whose work and memory grow with faces x
        vertices: an 81,920-face sphere needed a 25 GiB array). Simplify the mesh, or raise it.
    """

    threshold: float = 0.05
    max_convex_hull: int = -1
    preprocess_mode: str = "auto"
    preprocess_resolution: int = 50
    resolution: int = 2000
    mcts_nodes: int = 20
    mcts_iterations: int = 150
    mcts_max_depth: int = 3
    pca: bool = False
    merge: bool = True
    decimate: bool = False
    max_ch_vertex: int = 256
    extrude: bool = False
    extrude_margin: float = 0.01
    apx_mode: str = "ch"
    seed: int = 0
    real_metric: bool = False
    cylinder_facets: int = 16
    sphere_subdivisions: int = 2
    piece_margin: float = 0.0
    convex_rtol: float = 1e-6
    allow_open: bool = False
    verbose: bool = False
    max_faces: int = 10000

    _LABEL = "decomposition"  # "unknown decomposition setting ..."

    def __post_init__(self) -> None:
        check_fields(self)  # types (ccdrake.settings); ranges below
        _check_real("threshold", self.threshold, low=0.0, low_open=True, high=1.0)
        _check_int("max_convex_hull", self.max_convex_hull, low=-1)
        if self.max_convex_hull == 0:
            raise SettingsError("max_convex_hull must be -1 (no limit) or >= 1; got 0")
        _check_choice("preprocess_mode", self.preprocess_mode, ("auto", "on", "off"))
        _check_int("preprocess_resolution", self.preprocess_resolution, low=1)
        _check_int("resolution", self.resolution, low=1)
        _check_int("mcts_nodes", self.mcts_nodes, low=1)
        _check_int("mcts_iterations", self.mcts_iterations, low=1)
        _check_int("mcts_max_depth", self.mcts_max_depth, low=1)
        for flag in ("pca", "merge", "decimate", "extrude", "real_metric", "allow_open", "verbose"):
            _check_bool(flag, getattr(self, flag))
        _check_int("max_ch_vertex", self.max_ch_vertex, low=4)
        _check_real("extrude_margin", self.extrude_margin, low=0.0)
        _check_choice("apx_mode", self.apx_mode, ("ch", "box"))
        _check_int("seed", self.seed, low=0, high=2**32 - 1)
        _check_int("cylinder_facets", self.cylinder_facets, low=3)
        _check_int("sphere_subdivisions", self.sphere_subdivisions, low=0,
                   high=MAX_SPHERE_SUBDIVISIONS)
        _check_real("piece_margin", self.piece_margin, low=0.0)
        _check_real("convex_rtol", self.convex_rtol, low=0.0, high=1.0)
        _check_int("max_faces", self.max_faces, low=4)
        # Plain Python values (numpy scalars pass the checks): JSON-able logs and cache keys.
        for f in dataclasses.fields(self):
            kind = type(f.default)
            if kind in (bool, int, float):
                object.__setattr__(self, f.name, kind(getattr(self, f.name)))

    @classmethod
    def from_dict(cls, values: dict[str, Any], source: str = "decomposition settings",
                  prefix: str = "") -> DecompositionSettings:
        """Settings from a mapping (a YAML block); an unknown key, a wrong type or an
        out-of-range value raises SettingsError naming ``source``, the key and the value."""
        from ccdrake.settings import settings_from_dict

        return settings_from_dict(cls, values, source=source, prefix=prefix)

    def as_dict(self) -> dict[str, Any]:
        """All fields as plain values (for benchmark logs and cache keys)."""
        return dataclasses.asdict(self)

    def coacd_kwargs(self) -> dict[str, Any]:
        """Keyword arguments for the installed ``coacd.run_coacd``.

        ``real_metric`` is left out when it is False and the installed CoACD predates it; when it
        is True there, SettingsError.
        """
        kwargs = {name: getattr(self, name) for name in _COACD_FIELDS}
        if "real_metric" not in coacd_parameters():
            if self.real_metric:
                raise SettingsError(
                    "real_metric=True needs coacd >= 1.0.9; the installed coacd.run_coacd has "
                    "no real_metric parameter"
                )
            del kwargs["real_metric"]
        return kwargs


# ---------------------------------------------------------------------------- settings checks
def _check_int(name: str, value, low: int | None = None, high: int | None = None) -> None:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise SettingsError(f"{name} must be an integer; got {value!r}")
    if (low is not None and value < low) or (high is not None and value > high):
        rng = f"[{low if low is not None else '-inf'}, {high if high is not None else 'inf'}]"
        raise SettingsError(f"{name} must be in {rng}; got {value}")


def _check_real(name: str, value, low=None, high=None, low_open: bool = False) -> None:
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise SettingsError(f"{name} must be a finite number; got {value!r}")
    if low is not None and (value < low or (low_open and value == low)):
        raise SettingsError(f"{name} must be {'>' if low_open else '>='} {low}; got {value}")
    if high is not None and value > high:
        raise SettingsError(f"{name} must be <= {high}; got {value}")


def _check_bool(name: str, value) -> None:
    if not isinstance(value, (bool, np.bool_)):
        raise SettingsError(f"{name} must be True or False; got {value!r}")


def _check_choice(name: str, value, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise SettingsError(f"{name} must be one of {list(choices)}; got {value!r}")


def containment_error(shape: Shape, settings: DecompositionSettings | None = None) -> float:
    """One-sided Hausdorff distance (metres) from a primitive's polytope to the true shape.

    Every polytope point is within this distance of the shape, and the bound is attained (at the
    vertices). 0 for a box. A mesh has no a-priori bound (CoACD's hulls approximate, they do not
    contain): ProblemError.
    """
    from ccdrake.scenes.model import Box, Cylinder, MeshShape, Sphere

    settings = settings or DecompositionSettings()
    if isinstance(shape, Box):
        return 0.0
    if isinstance(shape, Cylinder):
        return cylinder_containment_error(shape.radius, settings.cylinder_facets)
    if isinstance(shape, Sphere):
        return sphere_containment_error(shape.radius, settings.sphere_subdivisions)
    if isinstance(shape, MeshShape):
        raise ProblemError(
            f"mesh {shape.path}: no a-priori containment bound for a mesh decomposition "
            f"(CoACD hulls approximate the mesh within its concavity threshold)"
        )
    raise ProblemError(
        "containment_error expects a Box, Cylinder, Sphere or MeshShape; got "
        f"{type(shape).__name__}"
    )


# ---------------------------------------------------------------------------- scene model
def decompose_shape(shape: Shape, pose=None, settings: DecompositionSettings | None = None, *,
                    name: str = "", cache_dir: str | os.PathLike | None = None,
                    use_cache: bool = True) -> list[ConvexObject]:
    """Convex objects of one scene-model shape placed at ``pose`` (4x4 X_WO; None = identity).

    Box, Cylinder, Sphere: one polytope each (exact, circumscribed prism, circumscribed
    icosphere). MeshShape (its ``path`` taken as given, ``scale`` applied): `decompose_mesh`.
    Objects are named ``name`` when there is one, else ``name#k``.
    """
    from ccdrake.scenes.model import Box, Cylinder, MeshShape, Sphere

    settings = settings or DecompositionSettings()
    if isinstance(shape, Box):
        return [box_polytope(shape.size, pose, name=name)]
    if isinstance(shape, Cylinder):
        return [cylinder_polytope(shape.radius, shape.length, settings.cylinder_facets, pose,
                                  name=name)]
    if isinstance(shape, Sphere):
        return [sphere_polytope(shape.radius, settings.sphere_subdivisions, pose, name=name)]
    if isinstance(shape, MeshShape):
        pieces = decompose_mesh(shape.path, settings, cache_dir, use_cache=use_cache,
                                scale=shape.scale, name=name or Path(shape.path).stem,
                                max_faces=settings.max_faces)
        return [placed(p, pose, p.name, f"mesh {shape.path}") for p in pieces]
    raise ProblemError(
        f"obstacle {name!r}: expected a Box, Cylinder, Sphere or MeshShape; got "
        f"{type(shape).__name__}"
    )


def decompose_scene(scene: Scene, settings: DecompositionSettings | None = None, *,
                    cache_dir: str | os.PathLike | None = None,
                    use_cache: bool = True) -> list[ConvexObject]:
    """V_tot of a scene: the convex objects of all its obstacles, world frame, in obstacle order.

    Mesh paths are resolved against the scene file's folder (``Scene.resolve``).
    """
    from ccdrake.scenes.model import MeshShape

    objects: list[ConvexObject] = []
    for obstacle in scene.obstacles:
        shape = obstacle.shape
        if isinstance(shape, MeshShape):
            shape = dataclasses.replace(shape, path=str(scene.resolve(shape.path)))
        objects += decompose_shape(shape, obstacle.pose, settings, name=obstacle.id,
                                   cache_dir=cache_dir, use_cache=use_cache)
    return objects
