"""Franka Emika Panda: 7 arm joints, hand and two fingers held at a fixed opening.

The description is the project's own ``models/panda.urdf`` (installed as ``ccdrake.models``). Its collision meshes come from
the example-robot-data wheel (STL, found through its installed file list, never downloaded); Drake
reads OBJ, so they are converted once into ``cache_dir("panda_meshes/<version>")``. At load time the
URDF text is generated from the model file with absolute OBJ paths and with the two prismatic
finger joints replaced by fixed joints at ``scene.finger_opening``, so the plant has exactly the
7 arm positions.

Planner pieces: one convex hull per link (the collision meshes are convex already, so the hull is
the mesh), the hand alone, and each finger as the hull of its four collision boxes. The attached
object is decomposed by `ccdrake.geometry.decompose.decompose_shape` in its link's frame.
"""

from __future__ import annotations

import importlib.metadata
import importlib.resources
import logging
import os
import xml.etree.ElementTree as ET
from functools import cache, lru_cache
from itertools import combinations
from pathlib import Path

import numpy as np
from pydrake.math import RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex

from ccdrake.errors import ProblemError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.robots.attached import attached_hook, attached_pieces, attached_self_pairs
from ccdrake.robots.model import RobotModel, make_piece

log = logging.getLogger(__name__)

ARM_JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
LINKS = [f"panda_link{i}" for i in range(8)]
HAND = "panda_hand"
FINGERS = ["panda_leftfinger", "panda_rightfinger"]
BODIES = LINKS + [HAND] + FINGERS
FINGER_JOINTS = ["panda_finger_joint1", "panda_finger_joint2"]
FINGER_RANGE = (0.0, 0.04)  # m, each finger
MESH_PACKAGE = "package://ccdrake_panda/"
MESH_FILES = [f"link{i}" for i in range(8)] + ["hand", "finger"]

# Body pairs NOT checked for self-collision. Adjacent links (joint-connected or welded) always
# touch; the others cannot meet within the joint limits (sampled: none of them touched in 5000
# uniform configurations; the Panda's MoveIt configuration lists the same pairs). Unlike MoveIt we
# DO check link5 against link7 and the hand: they collide when the wrist folds (q6 near 0), in
# about 7% of uniform samples, up to 6 cm deep.
_L = LINKS
NEVER_COLLIDE: frozenset[frozenset[str]] = frozenset(
    frozenset(p)
    for p in [
        # adjacent along the chain and the welded tool group
        *[(_L[i], _L[i + 1]) for i in range(7)],
        (_L[7], HAND),
        (HAND, FINGERS[0]),
        (HAND, FINGERS[1]),
        (FINGERS[0], FINGERS[1]),
        *[(_L[7], f) for f in FINGERS],
        # out of reach of each other within the joint limits
        (_L[0], _L[2]),
        (_L[0], _L[3]),
        (_L[0], _L[4]),
        (_L[1], _L[3]),
        (_L[1], _L[4]),
        (_L[2], _L[4]),
        (_L[3], _L[5]),
        (_L[3], _L[6]),
        (_L[3], _L[7]),
        (_L[4], _L[6]),
        (_L[4], _L[7]),
        (HAND, _L[3]),
        (HAND, _L[4]),
        (HAND, _L[6]),
        *[(f, _L[k]) for f in FINGERS for k in (3, 4, 6)],
    ]
)


# ---------------------------------------------------------------------------- meshes
def _source_mesh_dir() -> tuple[Path, str]:
    """The example-robot-data panda collision mesh folder and the package version."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        raise ProblemError(
            "the Franka robot needs the example-robot-data package for its collision meshes; "
            "install it (pip install example-robot-data)"
        ) from None
    marker = "panda_description/meshes/collision/link0.stl"
    for f in dist.files or ():
        if str(f).replace("\\", "/").endswith(marker):
            folder = Path(dist.locate_file(f)).parent
            if folder.is_dir():
                return folder, dist.version
    raise ProblemError(
        f"example-robot-data {dist.version} is installed but holds no {marker}; reinstall it"
    )


def _cache_dir(sub: str) -> Path:
    try:
        from ccdrake.cache import cache_dir
    except ImportError:  # pragma: no cover - cache.py is part of the package
        root = Path(os.environ.get("CCDRAKE_CACHE_DIR") or Path.home() / ".cache" / "ccdrake")
        path = root / sub
        path.mkdir(parents=True, exist_ok=True)
        return path
    return cache_dir(sub)


@cache
def panda_mesh_dir() -> Path:
    """Folder of the converted OBJ collision meshes (converted from STL at first use).

    Each file is a verified cache entry (`ccdrake.cache`): trusted only when its stamp matches
    its content, otherwise (truncated, edited, written by an older ccdrake) converted again;
    two processes converting at once take turns on a per-file lock.
    """
    import trimesh

    from ccdrake.cache import entry_is_valid, entry_lock, write_entry

    src, version = _source_mesh_dir()
    out = _cache_dir(f"panda_meshes/example-robot-data-{version}")
    for stem in MESH_FILES:
        target = out / f"{stem}.obj"
        with entry_lock(target):
            if entry_is_valid(target):
                continue
            source = src / f"{stem}.stl"
            if not source.is_file():
                raise ProblemError(
                    f"Franka collision mesh {source} is missing; reinstall example-robot-data"
                )
            mesh = trimesh.load(str(source), force="mesh")
            text = trimesh.exchange.obj.export_obj(
                mesh, include_normals=False, include_texture=False, digits=9
            )
            write_entry(target, text.encode("utf-8"))
            log.info("converted %s -> %s", source, target)
    return out


def _obj_vertices(path: Path) -> np.ndarray:
    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.asarray(rows, dtype=float)


# ---------------------------------------------------------------------------- URDF
def _model_text() -> str:
    return importlib.resources.files("ccdrake.models").joinpath("panda.urdf").read_text()


def _floats(text: str | None, n: int = 3) -> np.ndarray:
    vals = np.zeros(n) if text is None else np.asarray(text.split(), dtype=float)
    if vals.shape != (n,):
        raise ProblemError(f"panda.urdf: expected {n} numbers; got {text!r}")
    return vals


def _rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw (fixed axes x, y, z) as a rotation matrix, by Drake's convention."""
    return RollPitchYaw(np.asarray(rpy, dtype=float)).ToRotationMatrix().matrix()


def _origin(elem) -> np.ndarray:
    X = np.eye(4)
    o = elem.find("origin") if elem is not None else None
    if o is not None:
        X[:3, :3] = _rpy_matrix(_floats(o.get("rpy")))
        X[:3, 3] = _floats(o.get("xyz"))
    return X


def _check_opening(finger_opening: float) -> float:
    w = float(finger_opening)
    lo, hi = FINGER_RANGE
    if not (np.isfinite(w) and lo <= w <= hi):
        raise ProblemError(
            f"finger_opening must be in [{lo}, {hi}] m per finger; got {finger_opening}"
        )
    return w


def panda_urdf(finger_opening: float = 0.04) -> str:
    """URDF text of the Panda with absolute mesh paths and fingers fixed at ``finger_opening``
    (built once per opening and mesh folder: every plan and validator of a process reads it)."""
    w = _check_opening(finger_opening)
    return _panda_urdf(w, panda_mesh_dir())


@lru_cache(maxsize=16)
def _panda_urdf(w: float, mesh_dir: Path) -> str:
    root = ET.fromstring(_model_text())
    for mesh in root.iter("mesh"):
        uri = mesh.get("filename", "")
        if uri.startswith(MESH_PACKAGE):
            mesh.set("filename", (mesh_dir / uri[len(MESH_PACKAGE) :]).as_uri())
    for joint in root.iter("joint"):
        if joint.get("name") in FINGER_JOINTS:
            axis = _floats(joint.find("axis").get("xyz"))
            origin = joint.find("origin")
            xyz = _floats(origin.get("xyz")) + w * axis / np.linalg.norm(axis)
            origin.set("xyz", " ".join(f"{v:.12g}" for v in xyz))
            joint.set("type", "fixed")
            for tag in ("axis", "limit"):
                for child in joint.findall(tag):
                    joint.remove(child)
    ET.register_namespace("drake", "http://drake.mit.edu")
    return ET.tostring(root, encoding="unicode")


def _link_points(root, mesh_dir: Path) -> dict[str, np.ndarray]:
    """Points (body frame) whose hull is each link's collision geometry, read from the URDF."""
    out: dict[str, np.ndarray] = {}
    for link in root.iter("link"):
        pts = []
        for col in link.findall("collision"):
            X = _origin(col)
            geom = col.find("geometry")
            box, mesh = geom.find("box"), geom.find("mesh")
            if box is not None:
                half = _floats(box.get("size")) / 2
                local = (
                    np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
                    * half
                )
            elif mesh is not None:
                local = _obj_vertices(mesh_dir / mesh.get("filename")[len(MESH_PACKAGE) :])
            else:  # pragma: no cover - the model file uses boxes and meshes only
                raise ProblemError(
                    f"panda.urdf: unsupported collision geometry in {link.get('name')}"
                )
            pts.append(local @ X[:3, :3].T + X[:3, 3])
        if pts:
            out[link.get("name")] = np.vstack(pts)
    return out


# ---------------------------------------------------------------------------- build
def _loader(urdf: str):
    def load(plant: MultibodyPlant) -> None:
        Parser(plant).AddModelsFromString(urdf, "urdf")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("panda_link0"))

    return load


@lru_cache(maxsize=4)
def _link_hulls() -> dict[str, ConvexObject]:
    mesh_dir = panda_mesh_dir()
    points = _link_points(ET.fromstring(_model_text()), mesh_dir)
    return {
        name: ConvexObject.from_points(p, name, source=f"panda.urdf link {name}")
        for name, p in points.items()
    }


def build_franka(
    scene=None, *, finger_opening: float | None = None, decomposition=None
) -> RobotModel:
    """The Panda `RobotModel` for a scene (its finger opening and attached object).

    ``scene`` may be None for the bare arm; ``finger_opening`` overrides the scene's;
    ``decomposition`` (DecompositionSettings) is used for the attached object's pieces.
    """
    w = _check_opening(
        finger_opening if finger_opening is not None else getattr(scene, "finger_opening", 0.04)
    )
    urdf = panda_urdf(w)
    loader = _loader(urdf)
    plant = MultibodyPlant(0.0)
    loader(plant)
    plant.Finalize()
    if plant.num_positions() != 7:  # pragma: no cover - guards the finger-joint rewrite
        raise ProblemError(f"the Panda plant has {plant.num_positions()} positions; expected 7")

    hulls = _link_hulls()
    pieces = [make_piece(b, b, i, hulls[b]) for i, b in enumerate(BODIES)]
    pairs = [
        (i, j)
        for i, j in combinations(range(len(pieces)), 2)
        if frozenset((pieces[i].group, pieces[j].group)) not in NEVER_COLLIDE
    ]
    attached = getattr(scene, "attached", None)
    hook = None
    if attached is not None:
        extra = attached_pieces(scene, attached, BODIES, decomposition)
        first = len(pieces)
        pieces += extra
        pairs += attached_self_pairs(pieces, first, attached, BODIES)
        hook = attached_hook(scene, attached)
    return RobotModel(
        name="franka",
        plant=plant,
        joint_names=ARM_JOINTS,
        bodies=BODIES,
        pieces=pieces,
        self_pairs=np.asarray(pairs, dtype=np.int64).reshape(-1, 2),
        loader=loader,
        geometry_hook=hook,
        finger_opening=w,
    )


def link_poses(q, finger_opening: float = 0.04) -> dict[str, np.ndarray]:
    """Forward kinematics of the arm's plant: link name -> (4, 4) X_BL (B = panda_link0, the
    world of the plant). q : (7,) arm joint angles, rad; finger_opening : per finger, m. The
    MoveIt loader uses it to place objects given in link frames."""
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (7,):
        raise ProblemError(f"Franka forward kinematics needs 7 joint angles; got shape {q.shape}")
    robot = build_franka(finger_opening=finger_opening)
    plant = robot.plant
    names = [plant.get_body(BodyIndex(i)).name() for i in range(plant.num_bodies())]
    return {n: robot.frame_pose(q, n) for n in names if n.startswith("panda_")}

__all__ = ["ARM_JOINTS", "BODIES", "NEVER_COLLIDE", "build_franka", "link_poses", "panda_mesh_dir",
           "panda_urdf"]
