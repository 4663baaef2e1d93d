"""Meshes -> convex pieces: loading (trimesh), CoACD (Wei et al., SIGGRAPH 2022) and its disk cache.

A mesh that is already convex is its own hull; any other mesh is decomposed by CoACD into convex
hulls, which approximate the mesh (within CoACD's concavity threshold) but need not contain it.
CoACD runs in seconds to minutes, so its result is cached on disk under ``cache_dir`` (default
``ccdrake.cache.cache_dir("decompositions")``), keyed by a SHA-256 of the mesh content (vertex and
face bytes after loading and scaling), the CoACD parameters and the CoACD version. An entry is
trusted only when its stamp matches (`ccdrake.cache.read_entry`), and one process at a time
builds it (`ccdrake.cache.entry_lock`). CoACD is imported through `import_coacd`, which loads
the system C++ runtime first (loading coacd before pydrake breaks pydrake, docs/architecture.md).
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import io
import json
import logging
import os
import re
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.primitives import offset_polytope, positive
from ccdrake.io import atomic_write_text, check_mesh_file

if TYPE_CHECKING:  # pragma: no cover
    import trimesh

    from ccdrake.geometry.decompose import DecompositionSettings

logger = logging.getLogger(__name__)

__all__ = ["coacd_parameters", "decompose_mesh", "import_coacd", "load_mesh", "write_obj"]

_CACHE_FORMAT = "ccdrake-decomposition-v1"
_CACHE_SUB = "decompositions"


def import_coacd():
    """Import coacd, after making the system C++ runtime global.

    The coacd wheel links its own copy of libstdc++ statically; its GNU-unique symbols (type
    information) then win for the whole process if it loads first, and a later pydrake fails with
    ``std::bad_cast`` (seen with coacd 1.0.14 and drake 1.51.1: decompose, then build a plant).
    Loading the system ``libstdc++.so.6`` with RTLD_GLOBAL first keeps one C++ runtime.
    """
    import ctypes

    try:
        ctypes.CDLL("libstdc++.so.6", mode=ctypes.RTLD_GLOBAL)
    except OSError:  # not a glibc system: no such clash to avoid
        logger.debug("no system libstdc++.so.6 to preload before coacd")
    import coacd as module

    return module


@functools.lru_cache(maxsize=1)
def coacd_parameters() -> frozenset[str]:
    coacd = import_coacd()
    return frozenset(inspect.signature(coacd.run_coacd).parameters)


# ---------------------------------------------------------------------------- meshes
def load_mesh(path_or_mesh, scale: float = 1.0, *, allow_open: bool = False,
              source: str | None = None) -> trimesh.Trimesh:
    """Load, scale and validate a triangle mesh; returns a fresh, outward-oriented Trimesh.

    ``path_or_mesh`` is a file path (anything trimesh reads; loaded with ``force="mesh"``, so a
    multi-object file is concatenated) or a ``trimesh.Trimesh``. Duplicate vertices are merged
    without regard to texture coordinates (UV seams would otherwise open a closed mesh).

    Raises ProblemError naming the file and the defect: missing or unreadable file, no triangles,
    non-finite vertices, not watertight (unless ``allow_open``), inconsistent face winding, or
    degenerate (fewer than 4 affinely independent vertices, or zero enclosed volume).
    """
    import trimesh

    if isinstance(path_or_mesh, trimesh.Trimesh):
        where = source or str(path_or_mesh.metadata.get("file_name") or "<trimesh.Trimesh>")
        raw = path_or_mesh
    elif isinstance(path_or_mesh, (str, os.PathLike)):
        path = Path(path_or_mesh).expanduser()
        where = source or str(path)
        if path.is_dir():
            raise ProblemError(f"mesh file {where}: is a folder, not a mesh file")
        if not path.is_file():
            raise ProblemError(f"mesh file {where}: not found")
        check_mesh_file(path, where)
        try:
            raw = trimesh.load(str(path), force="mesh")
        except Exception as exc:  # trimesh raises many types for bad files
            raise ProblemError(
                f"mesh file {where}: not a mesh (trimesh cannot read it: "
                f"{type(exc).__name__}: {exc})"
            ) from exc
        if not isinstance(raw, trimesh.Trimesh):
            raise ProblemError(
                f"mesh file {where}: not a mesh, it holds no triangle mesh (trimesh returned "
                f"{type(raw).__name__})"
            )
    else:
        raise ProblemError(
            f"expected a mesh file path or a trimesh.Trimesh; got {type(path_or_mesh).__name__}"
        )
    s = positive(scale, f"mesh {where}: scale")
    vertices = np.asarray(raw.vertices, dtype=float) * s
    faces = np.asarray(raw.faces, dtype=np.int64)
    if faces.size == 0 or vertices.size == 0:
        raise ProblemError(f"mesh file {where}: empty (no triangles), not a mesh")
    if not np.all(np.isfinite(vertices)):
        raise ProblemError(f"mesh file {where}: has non-finite vertex coordinates")
    mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=True)
    if len(mesh.faces) == 0:
        raise ProblemError(f"mesh file {where}: empty (all triangles degenerate)")
    _check_solid_rank(mesh.vertices, where)
    if not mesh.is_watertight:
        _, counts = np.unique(mesh.edges_sorted, axis=0, return_counts=True)
        boundary, shared = int(np.sum(counts == 1)), int(np.sum(counts > 2))
        if not allow_open:
            raise ProblemError(
                f"mesh file {where}: not watertight ({boundary} boundary edge(s), {shared} "
                f"edge(s) shared by more than two triangles); repair it (e.g. "
                f"trimesh.repair.fill_holes) or set DecompositionSettings(allow_open=True)"
            )
        logger.warning("mesh %s is open (%d boundary edges); CoACD preprocessing will remesh it",
                       where, boundary)
        return mesh
    if not mesh.is_winding_consistent:
        raise ProblemError(
            f"mesh file {where}: inconsistent face winding (neighbouring triangles disagree on "
            f"the outside); fix it (e.g. trimesh.repair.fix_winding)"
        )
    with np.errstate(invalid="ignore", divide="ignore"):  # trimesh divides by a zero volume
        volume = float(mesh.volume)
    extent = float(np.ptp(mesh.vertices, axis=0).max())
    if abs(volume) <= 1e-9 * extent**3:
        raise ProblemError(
            f"mesh file {where}: degenerate, it encloses zero volume ({volume:.3g} m^3 for an "
            f"extent of {extent:.3g} m)"
        )
    if volume < 0:
        logger.debug("mesh %s is oriented inward; flipping its faces", where)
        mesh.invert()
    return mesh


def _check_solid_rank(vertices: np.ndarray, where: str) -> None:
    v = np.asarray(vertices, dtype=float)
    if v.shape[0] < 4:
        raise ProblemError(
            f"mesh file {where}: degenerate, {v.shape[0]} distinct vertices (a solid needs at "
            f"least 4 affinely independent points)"
        )
    sv = np.linalg.svd(v - v.mean(axis=0), compute_uv=False)
    rank = int(np.sum(sv > 1e-9 * max(sv[0], 1e-300)))
    if rank < 3:
        raise ProblemError(
            f"mesh file {where}: degenerate, its vertices span {rank} dimension(s) (a solid needs "
            f"at least 4 affinely independent points)"
        )


def _is_convex(mesh: trimesh.Trimesh, rtol: float) -> bool:
    from scipy.spatial import ConvexHull

    hull_volume = float(ConvexHull(mesh.vertices).volume)
    return hull_volume - float(mesh.volume) <= rtol * hull_volume


def _cache_key(vertices: np.ndarray, faces: np.ndarray, kwargs: dict[str, Any]) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        coacd_version = version("coacd")
    except PackageNotFoundError:  # pragma: no cover - coacd imported without metadata
        coacd_version = "unknown"
    h = hashlib.sha256()
    header = {"format": _CACHE_FORMAT, "coacd": coacd_version, "params": kwargs,
              "nv": int(vertices.shape[0]), "nf": int(faces.shape[0])}
    h.update(json.dumps(header, sort_keys=True).encode())
    h.update(np.ascontiguousarray(vertices, dtype="<f8").tobytes())
    h.update(np.ascontiguousarray(faces, dtype="<i8").tobytes())
    return h.hexdigest()


def _cache_load(file: Path, key: str) -> list[np.ndarray] | None:
    """Pieces of a verified cache entry (`ccdrake.cache.read_entry`), or None (a miss)."""
    from ccdrake.cache import read_entry

    data = read_entry(file)
    if data is None:
        return None
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            if str(npz["key"]) != key:
                logger.warning("cache file %s holds another key; recomputing", file)
                return None
            points, counts = np.asarray(npz["points"], float), np.asarray(npz["counts"], int)
        if counts.sum() != points.shape[0] or points.ndim != 2 or points.shape[1] != 3 \
                or not np.all(np.isfinite(points)):
            raise ValueError("inconsistent arrays")
        return np.split(points, np.cumsum(counts)[:-1])
    except Exception as exc:  # a foreign file is a cache miss, never an error
        logger.warning("unreadable cache file %s (%s); recomputing", file, exc)
        return None


def _cache_store(file: Path, key: str, parts: list[np.ndarray]) -> None:
    """Write the pieces as a verified entry (data then stamp, both atomic)."""
    from ccdrake.cache import write_entry

    points = np.vstack(parts) if parts else np.zeros((0, 3))
    counts = np.array([len(p) for p in parts], dtype=np.int64)
    buf = io.BytesIO()
    np.savez(buf, key=np.array(key), points=points, counts=counts)
    try:
        write_entry(file, buf.getvalue())
    except ProblemError as exc:  # a cache is an optimisation, never a failure
        logger.warning("%s; continuing without the cache", exc)


def _run_coacd(mesh: trimesh.Trimesh, settings: DecompositionSettings, where: str
               ) -> list[np.ndarray]:
    coacd = import_coacd()

    kwargs = settings.coacd_kwargs()
    coacd.set_log_level("info" if settings.verbose else "error")
    t0 = time.perf_counter()
    parts = coacd.run_coacd(coacd.Mesh(np.asarray(mesh.vertices, float),
                                       np.asarray(mesh.faces, np.int32)), **kwargs)
    logger.info("CoACD: %s -> %d pieces in %.2f s", where, len(parts), time.perf_counter() - t0)
    return [np.asarray(v, dtype=float).reshape(-1, 3) for v, _ in parts]


def decompose_mesh(path_or_mesh, settings: DecompositionSettings | None = None,
                   cache_dir: str | os.PathLike | None = None, *, use_cache: bool = True,
                   scale: float = 1.0, name: str | None = None,
                   max_faces: int | None = None) -> list[ConvexObject]:
    """Convex pieces of a mesh (in the mesh's own frame, metres after ``scale``).

    A convex mesh (hull volume within ``settings.convex_rtol`` of its volume) is one piece, its
    hull, without CoACD. Otherwise CoACD's hulls, cached in ``cache_dir`` (default
    ``ccdrake.cache.cache_dir("decompositions")``) unless ``use_cache`` is False. Pieces are
    named ``name`` (default: the file stem) when there is one, else ``name#0``, ``name#1``...

    Raises ProblemError for an unusable mesh (see `load_mesh`), naming the file and the defect.
    """
    if settings is None:
        from ccdrake.geometry.decompose import DecompositionSettings  # (it imports this module)

        settings = DecompositionSettings()
    if isinstance(path_or_mesh, (str, os.PathLike)):
        where = str(Path(path_or_mesh).expanduser())
        base = name or Path(path_or_mesh).stem
    else:
        where = None
        base = name or "mesh"
    mesh = load_mesh(path_or_mesh, scale, allow_open=settings.allow_open, source=where)
    where = where or "<trimesh.Trimesh>"
    if max_faces is not None and len(mesh.faces) > max_faces:  # before CoACD and pair tests
        raise ProblemError(f"mesh file {where}: {len(mesh.faces)} triangles, more than "
                           f"decomposition.max_faces = {max_faces}; simplify the mesh (e.g. "
                           "trimesh's simplify_quadric_decimation) or raise that setting")
    if mesh.is_watertight and _is_convex(mesh, settings.convex_rtol):
        logger.debug("mesh %s is convex: one piece, no CoACD", where)
        return [ConvexObject.from_points(mesh.vertices, base, source=where)]

    parts: list[np.ndarray] | None = None
    file = None
    if use_cache:
        from ccdrake.cache import cache_dir as default_cache_dir

        key = _cache_key(mesh.vertices, mesh.faces, settings.coacd_kwargs())
        try:
            if cache_dir is None:
                folder = default_cache_dir(_CACHE_SUB)
            else:
                folder = Path(cache_dir).expanduser()
                folder.mkdir(parents=True, exist_ok=True)
            file = folder / f"{key}.npz"
        except (OSError, ProblemError) as exc:  # a cache is an optimisation, never a failure
            logger.warning("cannot use the cache folder (%s); continuing without", exc)
    if file is not None:
        from ccdrake.cache import entry_lock

        # One builder per entry across processes; a second one waits, then reads it.
        with entry_lock(file):
            parts = _cache_load(file, key)
            if parts is not None:
                logger.info("decomposition of %s read from cache %s", where, file)
            else:
                parts = _run_coacd(mesh, settings, where)
                _cache_store(file, key, parts)
    if parts is None:
        parts = _run_coacd(mesh, settings, where)

    objects = []
    for k, pts in enumerate(parts):
        piece = base if len(parts) == 1 else f"{base}#{k}"
        try:
            obj = ConvexObject.from_points(pts, piece, source=f"{where} piece {k}")
        except ProblemError as exc:  # a flat sliver has no volume: dropping it loses nothing solid
            logger.warning("dropping degenerate CoACD piece %d of %s: %s", k, where, exc)
            continue
        objects.append(offset_polytope(obj, settings.piece_margin) if settings.piece_margin
                       else obj)
    if not objects:
        raise ProblemError(f"mesh file {where}: CoACD returned no solid piece")
    return objects


def write_obj(objects, out_dir: str | os.PathLike) -> list[Path]:
    """Write each convex object as ``<out_dir>/<index>_<name>.obj`` (triangles, outward CCW).

    Returns the paths in the order of ``objects``. Coordinates are written with 17 significant
    digits, so reading a file back gives the same vertices.
    """
    out = Path(out_dir).expanduser()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ProblemError(f"cannot create output folder {out} ({exc.strerror})") from exc
    objects = list(objects)
    width = max(3, len(str(max(len(objects) - 1, 0))))
    paths = []
    for i, obj in enumerate(objects):
        if not isinstance(obj, ConvexObject):
            raise ProblemError(f"write_obj expects ConvexObjects; item {i} is {type(obj).__name__}")
        label = re.sub(r"[^A-Za-z0-9_.-]+", "_", obj.name).strip("._") or "piece"
        path = out / f"{i:0{width}d}_{label}.obj"
        lines = [f"# ccdrake convex piece {i}: {obj.name}", f"o {label}"]
        lines += ["v %.17g %.17g %.17g" % tuple(v) for v in obj.vertices]
        lines += ["f %d %d %d" % tuple(f + 1) for f in obj.faces]
        atomic_write_text(path, "\n".join(lines) + "\n", what="OBJ file", mkdir=False)
        paths.append(path)
    return paths
