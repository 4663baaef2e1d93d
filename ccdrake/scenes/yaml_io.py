"""The YAML scene format: parse and check a scene file, write one back.

The format is documented in ``README.md, "Scene files"``. Every error names the file, the key (a
dotted path such as ``obstacles[2].pose.quaternion``) and the offending value, so a user can fix
the file without reading code.

Parsing needs only numpy and PyYAML. The two checks that need the robot (joint limits, start and
goal in collision) live in `ccdrake.scenes.checks`; they import ``ccdrake.robots`` and
``ccdrake.validation`` (and so pydrake) lazily.
"""

from __future__ import annotations

import copy
import logging
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ccdrake.errors import ProblemError
from ccdrake.scenes.checks import check_scene_states
from ccdrake.scenes.fields import check_keys, fail, is_number, number, show, string, vector
from ccdrake.scenes.model import (
    AttachedObject,
    AxisConstraint,
    Box,
    Cylinder,
    GoalRegion,
    GoalSet,
    JointConstraint,
    MeshShape,
    Obstacle,
    OrientationConstraint,
    PoseGoal,
    PositionConstraint,
    RegionPrimitive,
    Scene,
    Sphere,
)

logger = logging.getLogger(__name__)

#: A quaternion whose norm differs from 1 by at most this is normalised silently; beyond it the
#: file is rejected (a typo is likelier than an intended scaling).
QUATERNION_NORM_TOL = 1e-3
#: A 4x4 matrix whose rotation block is orthonormal to this tolerance is re-orthonormalised (SVD).
ROTATION_ORTHO_TOL = 1e-3
#: Largest opening of one Franka finger, metres (Franka Hand: 80 mm stroke, 40 mm a finger).
FRANKA_FINGER_MAX = 0.04
#: Mesh file types the decomposition and the validator can read (via trimesh).
MESH_SUFFIXES = (".obj", ".stl", ".ply", ".off", ".glb", ".gltf")
#: Links of the Franka model that an object may be attached to or may touch.
FRANKA_LINKS = tuple(f"panda_link{i}" for i in range(9)) + (
    "panda_hand",
    "panda_hand_tcp",
    "panda_leftfinger",
    "panda_rightfinger",
)

_TOP_KEYS = (
    "name",
    "robot",
    "start",
    "goal",
    "obstacles",
    "attached",
    "safe_distance",
    "finger_opening",
    "car_size",
    "turning_radius",
    "reverse",
    "planner",
    "seed",
)
_POSE_KEYS = ("position", "quaternion", "rpy", "matrix")
_SHAPE_KEYS = {
    "box": ("type", "size"),
    "cylinder": ("type", "radius", "length"),
    "sphere": ("type", "radius"),
    "mesh": ("type", "file", "scale"),
}
_OBSTACLE_KEYS = ("id", "shape", "pose")
_ATTACHED_KEYS = ("id", "shape", "link", "pose", "touch_links")
_POSE_GOAL_KEYS = ("pose", "frame", "position_weight", "orientation_weight")
_REGION_GOAL_KEYS = ("any_of", "target", "position_weight", "orientation_weight", "name")
_GOAL_SET_KEYS = ("position", "orientation", "axes", "joints", "name")


# --------------------------------------------------------------------------------------------
# YAML reading


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """SafeLoader that rejects duplicate keys and reads ``1e-3`` as a float.

    PyYAML follows YAML 1.1, where ``1e-3`` (no dot) is a string; users write it as a number.
    """


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, Any] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping",
                node.start_mark,
                f"found a key that is not a plain value ({type(key).__name__})",
                key_node.start_mark,
            ) from None
        if key in seen:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping",
                node.start_mark,
                f"found duplicate key {key!r}",
                key_node.start_mark,
            )
        seen[key] = True
    return loader.construct_mapping(node, deep=deep)


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def parse_yaml_text(text: str) -> Any:
    """One YAML value as scene files read it (``45e-2`` and ``1e-5`` are numbers; duplicate
    keys are errors): for command-line values such as ``--param`` and ``--set``. Raises
    ``yaml.YAMLError`` on bad syntax (the caller names the option)."""
    return yaml.load(text, Loader=_Loader)


def read_yaml(path: str | Path) -> Any:
    """Parse a YAML file; syntax errors and duplicate keys raise ProblemError naming the file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ProblemError(f"{path}: cannot read the file ({exc.strerror})") from exc
    except UnicodeDecodeError as exc:
        raise ProblemError(f"{path}: not a YAML text file (byte {exc.start} is not UTF-8 "
                           "text: a binary file?)") from None
    if "\x00" in text:
        raise ProblemError(f"{path}: not a YAML text file (it holds NUL bytes: a binary file?)")
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        raise ProblemError(f"{path}: not valid YAML: {exc}") from exc


# --------------------------------------------------------------------------------------------
# Rotations (numpy only; conventions as Drake's RollPitchYaw and Eigen quaternions)


def quaternion_to_matrix(q: np.ndarray) -> np.ndarray:
    """(4,) unit quaternion [x, y, z, w] -> (3, 3) rotation matrix."""
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quaternion(R: np.ndarray) -> np.ndarray:
    """(3, 3) rotation matrix -> (4,) unit quaternion [x, y, z, w] with w >= 0 (Shepperd)."""
    R = np.asarray(R, dtype=float)
    tr = np.trace(R)
    diag = np.diag(R)
    i = int(np.argmax(np.r_[tr, diag]))
    if i == 0:
        s = 2.0 * math.sqrt(1.0 + tr)
        q = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1], 0.25 * s * s])
    else:
        a = i - 1
        b, c = (a + 1) % 3, (a + 2) % 3
        s = 2.0 * math.sqrt(1.0 + R[a, a] - R[b, b] - R[c, c])
        q = np.empty(4)
        q[a] = 0.25 * s * s
        q[b] = R[b, a] + R[a, b]
        q[c] = R[c, a] + R[a, c]
        q[3] = R[c, b] - R[b, c]
    q = q / np.linalg.norm(q)
    return -q if q[3] < 0 else q


def rpy_to_matrix(rpy: np.ndarray) -> np.ndarray:
    """(3,) roll, pitch, yaw (rad) -> R = Rz(yaw) Ry(pitch) Rx(roll), as URDF and Drake."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def make_pose(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(3, 3) rotation and (3,) translation -> (4, 4) homogeneous transform."""
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = p
    return X


# Checked field readers (`ccdrake.scenes.fields`). ``ctx`` is the file (or source) name; ``key``
# the dotted key path.
_show, _fail, _check_keys, _is_number = show, fail, check_keys, is_number
_number, _vector, _string = number, vector, string


def unit_quaternion(ctx: str, key: str, value: Any) -> np.ndarray:
    """Check a quaternion [x, y, z, w]: reject zero norm and norms off 1 by more than the
    tolerance, normalise the rest."""
    q = _vector(ctx, key, value, 4)
    norm = float(np.linalg.norm(q))
    if norm < 1e-9:
        raise _fail(ctx, key, "quaternion [x, y, z, w] has zero norm", value)
    if abs(norm - 1.0) > QUATERNION_NORM_TOL:
        raise _fail(
            ctx,
            key,
            f"quaternion [x, y, z, w] is not unit (norm {norm:.6g}, tolerance "
            f"{QUATERNION_NORM_TOL}); normalise it in the file",
            value,
        )
    return q / norm


def _rotation_matrix(ctx: str, key: str, R: np.ndarray, value: Any) -> np.ndarray:
    err = float(np.max(np.abs(R @ R.T - np.eye(3))))
    if err > ROTATION_ORTHO_TOL or np.linalg.det(R) <= 0:
        raise _fail(
            ctx, key, f"rotation block is not a proper rotation (|R R^T - I| = {err:.3g})", value
        )
    U, _, Vt = np.linalg.svd(R)
    return U @ Vt


def parse_pose(ctx: str, key: str, value: Any) -> np.ndarray:
    """A pose mapping -> (4, 4). Forms: {position, quaternion} | {position, rpy} | {matrix}."""
    if value is None:
        return np.eye(4)
    d = _check_keys(ctx, key, value, _POSE_KEYS)
    if "matrix" in d:
        if len(d) > 1:
            raise _fail(
                ctx, f"{key}.matrix", "a 4x4 matrix excludes position/quaternion/rpy", sorted(d)
            )
        m = d["matrix"]
        if not isinstance(m, (list, tuple)) or len(m) != 4:
            raise _fail(ctx, f"{key}.matrix", "expected 4 rows of 4 numbers", m)
        rows = [_vector(ctx, f"{key}.matrix[{i}]", row, 4) for i, row in enumerate(m)]
        X = np.array(rows)
        if not np.allclose(X[3], [0, 0, 0, 1], atol=1e-9):
            raise _fail(ctx, f"{key}.matrix[3]", "last row must be [0, 0, 0, 1]", m[3])
        X[:3, :3] = _rotation_matrix(ctx, f"{key}.matrix", X[:3, :3], m)
        return X
    if "quaternion" in d and "rpy" in d:
        raise _fail(ctx, f"{key}.rpy", "give either quaternion or rpy, not both", d["rpy"])
    p = _vector(ctx, f"{key}.position", d.get("position", [0.0, 0.0, 0.0]), 3)
    if "quaternion" in d:
        R = quaternion_to_matrix(unit_quaternion(ctx, f"{key}.quaternion", d["quaternion"]))
    elif "rpy" in d:
        R = rpy_to_matrix(_vector(ctx, f"{key}.rpy", d["rpy"], 3))
    else:
        R = np.eye(3)
    return make_pose(R, p)


def parse_shape(ctx: str, key: str, value: Any, base_dir: Path | None):
    """A shape mapping (``type:`` box | cylinder | sphere | mesh) -> model shape."""
    if not isinstance(value, Mapping):
        raise _fail(ctx, key, f"expected a mapping with 'type' one of {list(_SHAPE_KEYS)}", value)
    kind = value.get("type")
    if not isinstance(kind, str) or kind not in _SHAPE_KEYS:
        raise _fail(ctx, f"{key}.type", f"expected one of {list(_SHAPE_KEYS)}", kind)
    allowed = _SHAPE_KEYS[kind]
    required = tuple(k for k in allowed if k != "scale")
    d = _check_keys(ctx, key, value, allowed, required)
    if kind == "box":
        return Box(
            tuple(float(v) for v in _vector(ctx, f"{key}.size", d["size"], 3, positive=True))
        )
    if kind == "cylinder":
        return Cylinder(
            radius=_number(ctx, f"{key}.radius", d["radius"], positive=True),
            length=_number(ctx, f"{key}.length", d["length"], positive=True),
        )
    if kind == "sphere":
        return Sphere(radius=_number(ctx, f"{key}.radius", d["radius"], positive=True))
    file = _string(ctx, f"{key}.file", d["file"])
    path = Path(file).expanduser()
    if not path.is_absolute():
        if base_dir is None:
            raise _fail(
                ctx,
                f"{key}.file",
                "a relative mesh path needs a scene file to resolve against",
                file,
            )
        path = base_dir / path
    path = path.resolve()
    if path.suffix.lower() not in MESH_SUFFIXES:
        raise _fail(
            ctx, f"{key}.file", f"mesh file type must be one of {list(MESH_SUFFIXES)}", file
        )
    if path.is_dir():
        raise _fail(ctx, f"{key}.file", f"{path} is a folder, not a mesh file", file)
    if not path.is_file():
        raise _fail(ctx, f"{key}.file", f"mesh file not found (looked for {path})", file)
    scale = _number(ctx, f"{key}.scale", d.get("scale", 1.0), positive=True)
    return MeshShape(path=str(path), scale=scale)


def _string_list(ctx: str, key: str, value: Any) -> tuple[str, ...]:
    if not isinstance(value, (list, tuple)):
        raise _fail(ctx, key, "expected a list of strings", value)
    return tuple(_string(ctx, f"{key}[{i}]", v) for i, v in enumerate(value))


# --------------------------------------------------------------------------------------------
# dict <-> Scene


def scene_from_dict(
    d: Mapping, source: str = "<dict>", base_dir: str | Path | None = None, seed: int | None = None
) -> Scene:
    """Build a Scene from a scene mapping (the parsed YAML), checking every key.

    Parameters
    ----------
    d : the mapping, as in README.md, "Scene files" (or as written by :func:`scene_to_dict`).
    source : file path or label used in error messages and stored as ``Scene.source``.
    base_dir : folder relative mesh paths resolve against (default: the folder of ``source``
        when it is an existing file).
    seed : stored on the scene when the mapping has no ``seed`` key.

    Raises ProblemError naming ``source``, the key path and the value on any bad entry. Joint
    limits and collisions are not checked here (no robot model needed): see
    :func:`check_scene_states`.
    """
    ctx = str(source)
    if base_dir is None and Path(ctx).is_file():
        base_dir = Path(ctx).resolve().parent
    base = Path(base_dir) if base_dir is not None else None
    d = _check_keys(ctx, "", d, _TOP_KEYS, required=("robot", "start", "goal"))

    robot = d["robot"]
    if robot not in ("franka", "car"):
        raise _fail(ctx, "robot", "expected 'franka' or 'car'", robot)
    n = 7 if robot == "franka" else 3
    start = _vector(ctx, "start", d["start"], n)
    goal = _parse_goal(ctx, d["goal"], n)

    obstacles = []
    seen: dict[str, int] = {}
    raw_obstacles = d.get("obstacles") or []
    if not isinstance(raw_obstacles, (list, tuple)):
        raise _fail(ctx, "obstacles", "expected a list of obstacles", raw_obstacles)
    for i, raw in enumerate(raw_obstacles):
        key = f"obstacles[{i}]"
        o = _check_keys(ctx, key, raw, _OBSTACLE_KEYS, required=("id", "shape"))
        oid = o["id"]
        if isinstance(oid, (int, float)) and not isinstance(oid, bool):
            oid = str(oid)
        oid = _string(ctx, f"{key}.id", oid)
        if oid in seen:
            raise _fail(
                ctx, f"{key}.id", f"duplicate obstacle id (also obstacles[{seen[oid]}])", oid
            )
        seen[oid] = i
        shape = parse_shape(ctx, f"{key}.shape", o["shape"], base)
        obstacles.append(
            Obstacle(id=oid, shape=shape, pose=parse_pose(ctx, f"{key}.pose", o.get("pose")))
        )

    attached = None
    if d.get("attached") is not None:
        attached = _parse_attached(ctx, d["attached"], robot, base, set(seen))

    safe_distance = _number(ctx, "safe_distance", d.get("safe_distance", 0.005), nonneg=True)
    finger = _number(ctx, "finger_opening", d.get("finger_opening", 0.04), nonneg=True)
    if robot == "franka" and finger > FRANKA_FINGER_MAX:
        raise _fail(
            ctx, "finger_opening", f"a Franka finger opens at most {FRANKA_FINGER_MAX} m", finger
        )
    car_size = tuple(
        float(v)
        for v in _vector(ctx, "car_size", d.get("car_size", [0.4, 0.2, 0.1]), 3, positive=True)
    )
    turning_radius = d.get("turning_radius")
    if turning_radius is not None:
        if robot != "car":
            raise _fail(ctx, "turning_radius", "only a car has a turning radius (robot: car)",
                        turning_radius)
        turning_radius = _number(ctx, "turning_radius", turning_radius, positive=True)
    reverse = d.get("reverse", True)
    if not isinstance(reverse, bool):
        raise _fail(ctx, "reverse", "expected true (Reeds-Shepp car) or false (Dubins car)",
                    reverse)
    if "reverse" in d and robot != "car":
        raise _fail(ctx, "reverse", "only a car has this key (robot: car)", reverse)
    planner = d.get("planner") or {}
    if not isinstance(planner, Mapping) or not all(isinstance(k, str) for k in planner):
        raise _fail(ctx, "planner", "expected a mapping of settings names to values", planner)
    name = d.get("name", "")
    if not isinstance(name, str):
        raise _fail(ctx, "name", "expected a string", name)
    file_seed = d.get("seed", seed)
    if file_seed is not None and (
        not isinstance(file_seed, (int, np.integer)) or isinstance(file_seed, bool)
    ):
        raise _fail(ctx, "seed", "expected an integer or null", file_seed)
    if not name and Path(ctx).suffix in (".yaml", ".yml"):
        name = Path(ctx).stem
    return Scene(
        robot=robot,
        start=start,
        goal=goal,
        obstacles=tuple(obstacles),
        attached=attached,
        safe_distance=safe_distance,
        finger_opening=finger,
        car_size=car_size,
        turning_radius=turning_radius,
        reverse=reverse,
        planner=copy.deepcopy(dict(planner)),
        name=name,
        source=ctx,
        seed=None if file_seed is None else int(file_seed),
    )


def _parse_goal(ctx: str, value: Any, n: int):
    if isinstance(value, (list, tuple)):
        return _vector(ctx, "goal", value, n)
    if not isinstance(value, Mapping):
        raise _fail(
            ctx, "goal", f"expected a list of {n} joint values or a pose-goal mapping", value
        )
    if "any_of" in value:
        return _parse_region_goal(ctx, value, n)
    return _parse_pose_goal(ctx, "goal", value)


def _parse_pose_goal(ctx: str, key: str, value: Any) -> PoseGoal:
    d = _check_keys(ctx, key, value, _POSE_GOAL_KEYS, required=("pose",))
    kwargs = {}
    if "frame" in d:
        kwargs["frame"] = _string(ctx, f"{key}.frame", d["frame"])
    for w in ("position_weight", "orientation_weight"):
        if w in d:
            kwargs[w] = _number(ctx, f"{key}.{w}", d[w], nonneg=True)
    return PoseGoal(pose=parse_pose(ctx, f"{key}.pose", d["pose"]), **kwargs)


def _model(ctx: str, key: str, build):
    """Run a model constructor, re-raising its ProblemError with the file and key."""
    try:
        return build()
    except ProblemError as exc:
        raise ProblemError(f"{ctx}: key '{key}': {exc}") from None


def _entries(ctx: str, key: str, value: Any) -> list:
    if value is None:
        return []
    if not isinstance(value, (list, tuple)):
        raise _fail(ctx, key, "expected a list", value)
    return list(value)


def _parse_goal_set(ctx: str, key: str, value: Any, n: int) -> GoalSet:
    d = _check_keys(ctx, key, value, _GOAL_SET_KEYS)
    pos, ori, axes, joints = [], [], [], []
    for i, e in enumerate(_entries(ctx, f"{key}.position", d.get("position"))):
        k = f"{key}.position[{i}]"
        e = _check_keys(ctx, k, e, ("link", "offset", "regions"), required=("link", "regions"))
        regions = []
        for j, r in enumerate(_entries(ctx, f"{k}.regions", e["regions"])):
            rk = f"{k}.regions[{j}]"
            r = _check_keys(ctx, rk, r, ("kind", "dims", "pose"), required=("kind", "dims"))
            dims = _entries(ctx, f"{rk}.dims", r["dims"])
            if not all(_is_number(v) for v in dims):
                raise _fail(ctx, f"{rk}.dims", "expected numbers", dims)
            regions.append(_model(ctx, rk, lambda r=r, dims=dims, rk=rk: RegionPrimitive(
                _string(ctx, f"{rk}.kind", r["kind"]), tuple(float(v) for v in dims),
                parse_pose(ctx, f"{rk}.pose", r.get("pose")))))
        offset = _vector(ctx, f"{k}.offset", e.get("offset", [0, 0, 0]), 3)
        pos.append(_model(ctx, k, lambda e=e, regions=regions, offset=offset, k=k: PositionConstraint(
            _string(ctx, f"{k}.link", e["link"]), tuple(regions), offset)))
    for i, e in enumerate(_entries(ctx, f"{key}.orientation", d.get("orientation"))):
        k = f"{key}.orientation[{i}]"
        e = _check_keys(ctx, k, e, ("link", "quaternion", "tolerance", "parameterization"),
                        required=("link", "quaternion", "tolerance"))
        R = quaternion_to_matrix(unit_quaternion(ctx, f"{k}.quaternion", e["quaternion"]))
        tol = _vector(ctx, f"{k}.tolerance", e["tolerance"], 3)
        ori.append(_model(ctx, k, lambda e=e, R=R, tol=tol, k=k: OrientationConstraint(
            _string(ctx, f"{k}.link", e["link"]), R, tol,
            e.get("parameterization", "xyz_euler"))))
    for i, e in enumerate(_entries(ctx, f"{key}.axes", d.get("axes"))):
        k = f"{key}.axes[{i}]"
        e = _check_keys(ctx, k, e, ("link", "axis", "normal", "max_angle"),
                        required=("link", "axis", "normal", "max_angle"))
        axes.append(_model(ctx, k, lambda e=e, k=k: AxisConstraint(
            _string(ctx, f"{k}.link", e["link"]), _vector(ctx, f"{k}.axis", e["axis"], 3),
            _vector(ctx, f"{k}.normal", e["normal"], 3),
            _number(ctx, f"{k}.max_angle", e["max_angle"], nonneg=True))))
    for i, e in enumerate(_entries(ctx, f"{key}.joints", d.get("joints"))):
        k = f"{key}.joints[{i}]"
        e = _check_keys(ctx, k, e, ("index", "name", "position", "below", "above"),
                        required=("index", "position"))
        idx = e["index"]
        if isinstance(idx, bool) or not isinstance(idx, int) or not 0 <= idx < n:
            raise _fail(ctx, f"{k}.index", f"expected a joint index in [0, {n})", idx)
        joints.append(_model(ctx, k, lambda e=e, k=k, idx=idx: JointConstraint(
            idx, _number(ctx, f"{k}.position", e["position"]),
            _number(ctx, f"{k}.below", e.get("below", 0.0), nonneg=True),
            _number(ctx, f"{k}.above", e.get("above", 0.0), nonneg=True),
            str(e.get("name", "")))))
    name = str(d.get("name", ""))
    return _model(ctx, key, lambda: GoalSet(tuple(pos), tuple(ori), tuple(axes), tuple(joints),
                                           name))


def _parse_region_goal(ctx: str, value: Any, n: int) -> GoalRegion:
    d = _check_keys(ctx, "goal", value, _REGION_GOAL_KEYS, required=("any_of",))
    alts = _entries(ctx, "goal.any_of", d["any_of"])
    if not alts:
        raise _fail(ctx, "goal.any_of", "expected at least one goal set", d["any_of"])
    sets = tuple(_parse_goal_set(ctx, f"goal.any_of[{i}]", a, n) for i, a in enumerate(alts))
    target = None
    if d.get("target") is not None:
        target = _parse_pose_goal(ctx, "goal.target", d["target"])
    kw = {w: _number(ctx, f"goal.{w}", d[w], nonneg=True)
          for w in ("position_weight", "orientation_weight") if w in d}
    return _model(ctx, "goal", lambda: GoalRegion(sets, target, name=str(d.get("name", "")),
                                                  **kw))


def _pose_goal_to_dict(g: PoseGoal) -> dict:
    return {"pose": pose_to_dict(g.pose), "frame": g.frame,
            "position_weight": float(g.position_weight),
            "orientation_weight": float(g.orientation_weight)}


def goal_region_to_dict(g: GoalRegion) -> dict:
    """GoalRegion -> the ``goal: {any_of: [...]}`` mapping that `scene_from_dict` reads."""
    def goal_set(s: GoalSet) -> dict:
        return {
            "name": s.name,
            "position": [{"link": p.link, "offset": [float(v) for v in p.offset],
                          "regions": [{"kind": r.kind, "dims": [float(v) for v in r.dims],
                                       "pose": pose_to_dict(r.pose)} for r in p.regions]}
                         for p in s.position],
            "orientation": [{"link": o.link,
                             "quaternion": [float(v) for v in matrix_to_quaternion(o.rotation)],
                             "tolerance": [float(v) for v in o.tolerance],
                             "parameterization": o.parameterization} for o in s.orientation],
            "axes": [{"link": a.link, "axis": [float(v) for v in a.axis],
                      "normal": [float(v) for v in a.normal], "max_angle": float(a.max_angle)}
                     for a in s.axes],
            "joints": [{"index": j.index, "name": j.name, "position": j.position,
                        "below": j.below, "above": j.above} for j in s.joints],
        }

    return {"any_of": [goal_set(s) for s in g.alternatives],
            "target": None if g.target is None else _pose_goal_to_dict(g.target),
            "position_weight": float(g.position_weight),
            "orientation_weight": float(g.orientation_weight), "name": g.name}


def _parse_attached(ctx: str, value: Any, robot: str, base: Path | None, obstacle_ids: set[str]):
    d = _check_keys(ctx, "attached", value, _ATTACHED_KEYS, required=("shape",))
    aid = _string(ctx, "attached.id", d.get("id", "attached"))
    if aid in obstacle_ids:
        raise _fail(ctx, "attached.id", "the attached object's id is also an obstacle id", aid)
    link = _string(ctx, "attached.link", d.get("link", "panda_hand"))
    touch = _string_list(ctx, "attached.touch_links", d.get("touch_links", []))
    if robot == "franka":
        if link not in FRANKA_LINKS:
            raise _fail(
                ctx, "attached.link", f"expected a Franka link, one of {list(FRANKA_LINKS)}", link
            )
        for i, t in enumerate(touch):
            if t not in FRANKA_LINKS:
                raise _fail(ctx, f"attached.touch_links[{i}]", "expected a Franka link", t)
    return AttachedObject(
        id=aid,
        shape=parse_shape(ctx, "attached.shape", d["shape"], base),
        link=link,
        pose=parse_pose(ctx, "attached.pose", d.get("pose")),
        touch_links=touch,
    )


def _plain(value: Any) -> Any:
    """numpy scalars/arrays and tuples -> plain Python, for YAML and JSON."""
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def pose_to_dict(X: np.ndarray) -> dict:
    """(4, 4) -> {position, quaternion} (quaternion [x, y, z, w], w >= 0)."""
    X = np.asarray(X, dtype=float)
    return {
        "position": [float(v) for v in X[:3, 3]],
        "quaternion": [float(v) for v in matrix_to_quaternion(X[:3, :3])],
    }


def shape_to_dict(shape, scene: Scene | None = None) -> dict:
    """Model shape -> shape mapping; mesh paths become absolute (resolved against the scene)."""
    if isinstance(shape, Box):
        return {"type": "box", "size": [float(v) for v in shape.size]}
    if isinstance(shape, Cylinder):
        return {"type": "cylinder", "radius": float(shape.radius), "length": float(shape.length)}
    if isinstance(shape, Sphere):
        return {"type": "sphere", "radius": float(shape.radius)}
    if isinstance(shape, MeshShape):
        path = scene.resolve(shape.path) if scene is not None else Path(shape.path).expanduser()
        return {"type": "mesh", "file": str(Path(path).resolve()), "scale": float(shape.scale)}
    raise ProblemError(
        f"unknown shape type {type(shape).__name__}; expected Box, Cylinder, Sphere or MeshShape"
    )


def scene_to_dict(scene: Scene) -> dict:
    """Scene -> plain mapping in the YAML scene format (JSON-serialisable).

    Complete: every field is written, mesh files by absolute path, poses as position plus
    quaternion. ``scene_from_dict(scene_to_dict(s))`` equals ``s`` up to float rounding (~1e-16).
    """
    if isinstance(scene.goal, PoseGoal):
        goal: Any = _pose_goal_to_dict(scene.goal)
    elif isinstance(scene.goal, GoalRegion):
        goal = goal_region_to_dict(scene.goal)
    else:
        goal = [float(v) for v in scene.goal]
    out: dict[str, Any] = {
        "name": scene.name,
        "robot": scene.robot,
        "start": [float(v) for v in scene.start],
        "goal": goal,
        "safe_distance": float(scene.safe_distance),
        "finger_opening": float(scene.finger_opening),
        "car_size": [float(v) for v in scene.car_size],
        **(
            {"turning_radius": scene.turning_radius, "reverse": bool(scene.reverse)}
            if scene.robot == "car"
            else {}
        ),
        "obstacles": [
            {"id": o.id, "shape": shape_to_dict(o.shape, scene), "pose": pose_to_dict(o.pose)}
            for o in scene.obstacles
        ],
    }
    if scene.attached is not None:
        a = scene.attached
        out["attached"] = {
            "id": a.id,
            "shape": shape_to_dict(a.shape, scene),
            "link": a.link,
            "pose": pose_to_dict(a.pose),
            "touch_links": list(a.touch_links),
        }
    out["planner"] = _plain(copy.deepcopy(dict(scene.planner)))
    out["seed"] = scene.seed
    return out


def load_yaml(path: str | Path, *, seed: int | None = None, check_states: bool = False) -> Scene:
    """Read and check a YAML scene file (see README.md, "Scene files").

    ``check_states`` also raises when the start or goal is outside the robot's joint limits or
    in collision (needs ccdrake.robots / ccdrake.validation, hence pydrake). Off by default: a
    start or goal in collision is an outcome, which ``plan`` returns as the status
    INVALID_START / INVALID_GOAL with the touching bodies in its message.
    """
    path = Path(path).expanduser()
    data = read_yaml(path)
    source = str(path.resolve())
    if data is None:
        raise ProblemError(f"{source}: the file is empty; expected a scene mapping")
    scene = scene_from_dict(data, source=source, base_dir=path.resolve().parent, seed=seed)
    if check_states:
        check_scene_states(scene)
    return scene


def dump(scene: Scene, path: str | Path) -> Path:
    """Write ``scene`` as a YAML scene file that :func:`load_yaml` reads back. Returns the path."""
    path = Path(path).expanduser()
    text = yaml.safe_dump(scene_to_dict(scene), sort_keys=False, default_flow_style=None, width=100)
    from ccdrake.io import atomic_write_text

    return atomic_write_text(path, text, what="scene file", mkdir=False)
