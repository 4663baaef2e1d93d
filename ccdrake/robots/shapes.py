"""Scene shapes as Drake geometry, in their ORIGINAL form (for the validator and the viewer).

Box, Cylinder and Sphere map to the Drake primitives of the same name. A mesh maps to one Drake
``Convex`` when it is convex; otherwise Drake would silently use its convex hull, so a non-convex
mesh becomes a "triangle soup": one thin Drake ``Convex`` prism per triangle, extruded INWARD by
`PRISM_THICKNESS` (inside the solid, so it adds no volume outside), plus the closed surface kept
as `SolidMesh` for an inside test (a robot part wholly inside the mesh touches no triangle).

Cost: Drake's SceneGraph registration time grows about quadratically with the number of
geometries (benchmarks/README.md), so a non-convex mesh should have at most a few thousand
triangles; it is paid once per scene.

No planner geometry (``ccdrake.geometry``) is used here: the validator must stay independent.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.geometry import Box as DrakeBox
from pydrake.geometry import Convex as DrakeConvex
from pydrake.geometry import Cylinder as DrakeCylinder
from pydrake.geometry import Mesh as DrakeMesh
from pydrake.geometry import Sphere as DrakeSphere

from ccdrake.errors import ProblemError
from ccdrake.scenes.model import Box, Cylinder, MeshShape, Sphere

log = logging.getLogger(__name__)

PRISM_THICKNESS = 1e-4  # m: inward extrusion of each triangle of a non-convex mesh
SOUP_WARN = 2000  # triangles of a non-convex mesh above which building warns of its cost
#: Triangles of a non-convex mesh above which it is refused: registration would take many
#: minutes (quadratic growth: about 30 s at 4000, so about 3 min at 10,000).
SOUP_MAX = 10_000
_CONVEX_RTOL = 1e-6  # relative volume gap below which a closed mesh counts as convex


@dataclass(frozen=True, eq=False)
class SolidMesh:
    """A closed triangle mesh in its own frame, for inside tests: vertices (V, 3), faces (F, 3)."""

    name: str
    vertices: np.ndarray
    faces: np.ndarray

    @property
    def triangles(self) -> np.ndarray:
        return self.vertices[self.faces]


@dataclass(frozen=True, eq=False)
class DrakePiece:
    """One Drake shape of a scene shape: ``shape`` placed at ``X_OG`` (4x4) in the object frame.

    ``points`` (k, 3): points in the object frame whose convex hull contains the piece (for
    motion bounds); ``probe`` (3,): a point strictly inside the piece (for inside tests).
    """

    name: str
    shape: object
    X_OG: np.ndarray
    points: np.ndarray
    probe: np.ndarray


@dataclass(frozen=True, eq=False)
class DrakeShapes:
    """A scene shape as Drake pieces, plus the solid mesh when the pieces are a triangle soup."""

    pieces: list[DrakePiece]
    solid: SolidMesh | None
    visual: object  # a Drake shape for illustration (the mesh itself for meshes)


def load_trimesh(path: Path, scale: float, what: str):
    """The mesh file as a processed trimesh (scaled), or ProblemError naming the file."""
    import trimesh

    from ccdrake.cache import in_cache
    from ccdrake.io import check_mesh_file

    hint = " (a ccdrake cache file: delete it to have it rebuilt)" if in_cache(path) else ""
    if not Path(path).is_file():
        raise ProblemError(f"{what}: mesh file {path} not found{hint}")
    check_mesh_file(path, what)
    try:
        mesh = trimesh.load(str(path), force="mesh")
    except Exception as exc:  # trimesh raises many types on bad files
        raise ProblemError(
            f"{what}: {path} is not a mesh (trimesh cannot read it: {type(exc).__name__}: "
            f"{exc}){hint}"
        ) from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ProblemError(f"{what}: {path} is not a mesh (it holds no triangles){hint}")
    if not (np.isfinite(scale) and scale > 0):
        raise ProblemError(f"{what}: mesh scale must be > 0; got {scale}")
    mesh = trimesh.Trimesh(
        np.asarray(mesh.vertices, float) * scale, np.asarray(mesh.faces), process=True
    )
    if mesh.is_watertight and mesh.volume < 0:
        mesh.invert()
    return mesh


def _box_corners(half: np.ndarray) -> np.ndarray:
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    return signs * half


def drake_shapes(shape, name: str, resolve=lambda p: Path(p)) -> DrakeShapes:
    """Drake pieces of a scene-model shape (Box, Cylinder, Sphere, MeshShape), object frame.

    ``resolve`` maps a mesh path to a file (``Scene.resolve``).
    """
    eye = np.eye(4)
    if isinstance(shape, Box):
        size = np.asarray(shape.size, dtype=float)
        if size.shape != (3,) or not np.all(size > 0):
            raise ProblemError(f"{name}: box size must be 3 positive lengths; got {shape.size}")
        s = DrakeBox(*size)
        return DrakeShapes([DrakePiece(name, s, eye, _box_corners(size / 2), np.zeros(3))], None, s)
    if isinstance(shape, Cylinder):
        r, h = float(shape.radius), float(shape.length)
        if not (r > 0 and h > 0):
            raise ProblemError(f"{name}: cylinder radius and length must be > 0; got {r}, {h}")
        s = DrakeCylinder(r, h)
        return DrakeShapes(
            [DrakePiece(name, s, eye, _box_corners(np.array([r, r, h / 2])), np.zeros(3))], None, s
        )
    if isinstance(shape, Sphere):
        r = float(shape.radius)
        if not r > 0:
            raise ProblemError(f"{name}: sphere radius must be > 0; got {r}")
        s = DrakeSphere(r)
        return DrakeShapes(
            [DrakePiece(name, s, eye, _box_corners(np.full(3, r)), np.zeros(3))], None, s
        )
    if isinstance(shape, MeshShape):
        path = Path(resolve(shape.path))
        mesh = load_trimesh(path, float(shape.scale), name)
        visual = (
            DrakeMesh(str(path), float(shape.scale))
            if path.suffix.lower() in (".obj", ".gltf", ".vtk")
            else None
        )
        verts = np.asarray(mesh.vertices, dtype=float)
        convex = mesh.is_watertight and _is_convex(mesh)
        if convex:
            s = DrakeConvex(np.ascontiguousarray(verts.T), name)
            probe = verts.mean(axis=0)
            return DrakeShapes([DrakePiece(name, s, eye, verts, probe)], None, visual or s)
        faces = np.asarray(mesh.faces)
        tris = verts[faces]
        normals = np.asarray(mesh.face_normals, dtype=float)
        area2 = np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)
        keep = area2 > 1e-12 * max(float(np.ptp(verts, axis=0).max()), 1e-12) ** 2
        tris, normals = tris[keep], normals[keep]
        if tris.shape[0] > SOUP_MAX:
            raise ProblemError(
                f"{name}: the non-convex mesh {path} has {tris.shape[0]} triangles; the "
                f"validator checks each triangle as one Drake geometry, and registering them "
                f"grows quadratically (about 30 s for 4000), so at most {SOUP_MAX} are "
                f"accepted: simplify the mesh (e.g. trimesh's simplify_quadric_decimation) or "
                f"split it into convex parts"
            )
        if tris.shape[0] > SOUP_WARN:
            log.warning(
                "non-convex mesh %s has %d triangles: SceneGraph registration grows about "
                "quadratically (about 2 s for 1000, 30 s for 4000 here); simplify the mesh",
                name,
                tris.shape[0],
            )
        pieces = []
        for k in range(tris.shape[0]):
            prism = np.vstack([tris[k], tris[k] - PRISM_THICKNESS * normals[k]])
            pieces.append(
                DrakePiece(
                    f"{name}#tri{k}",
                    DrakeConvex(np.ascontiguousarray(prism.T), f"{name}#tri{k}"),
                    eye,
                    prism,
                    prism.mean(axis=0),
                )
            )
        solid = None
        if mesh.is_watertight:
            solid = SolidMesh(name, verts, np.asarray(mesh.faces, dtype=np.int64))
        else:
            log.warning(
                "mesh %s (%s) is not closed: no inside test, only its triangles are checked",
                name,
                path,
            )
        log.debug("mesh %s is not convex: %d triangle prisms", name, len(pieces))
        return DrakeShapes(
            pieces, solid, visual or DrakeConvex(np.ascontiguousarray(verts.T), name)
        )
    raise ProblemError(
        f"{name}: expected a Box, Cylinder, Sphere or MeshShape; got {type(shape).__name__}"
    )


def _is_convex(mesh) -> bool:
    hull = mesh.convex_hull
    return bool(
        abs(hull.volume - mesh.volume) <= _CONVEX_RTOL * max(abs(hull.volume), 1e-300) + 1e-15
    )


def winding_inside(points: np.ndarray, triangles: np.ndarray, chunk: int = 4096) -> np.ndarray:
    """(N,) bool: points inside a closed triangle mesh, by the generalized winding number.

    The winding number is the sum of the signed solid angles of the triangles seen from the point
    (Van Oosterom and Strackee's formula), divided by 4 pi: 1 inside, 0 outside a closed,
    outward-oriented mesh. points (N, 3); triangles (F, 3, 3).
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    tri = np.asarray(triangles, dtype=float)
    out = np.zeros(pts.shape[0], dtype=bool)
    per = max(1, chunk * 64 // max(tri.shape[0], 1))
    for s in range(0, pts.shape[0], per):
        a = tri[None, :, 0, :] - pts[s : s + per, None, :]
        b = tri[None, :, 1, :] - pts[s : s + per, None, :]
        c = tri[None, :, 2, :] - pts[s : s + per, None, :]
        la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
        det = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
        den = (
            la * lb * lc
            + np.einsum("ijk,ijk->ij", a, b) * lc
            + np.einsum("ijk,ijk->ij", b, c) * la
            + np.einsum("ijk,ijk->ij", c, a) * lb
        )
        w = 2.0 * np.arctan2(det, den).sum(axis=1) / (4.0 * np.pi)
        out[s : s + per] = w > 0.5
    return out
