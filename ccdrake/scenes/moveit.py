"""MoveIt scenes: a moveit_msgs/PlanningScene plus a MotionPlanRequest (YAML) -> Scene.

This is the format of MotionBenchMaker (Chamzas et al., RA-L 2022). What is read:

- ``world.collision_objects``: SolidPrimitive boxes (``dimensions`` full extents x, y, z),
  spheres (``[radius]``), cylinders (``[height, radius]`` along local z) and inline meshes
  (``vertices`` / ``triangles``, written once to an OBJ file in the cache keyed by content).
  Each primitive pose is composed with the object's ``pose`` when the message has one, and with
  the object's header frame (the world, a fixed frame, the robot base).
- ``robot_state.attached_collision_objects`` of the scene and of the request's ``start_state``:
  one shape on a Franka link, posed in that link's frame or in the world (or another link)
  frame, the latter converted with the link pose at the start state; ``touch_links`` kept.
- The request's ``start_state.joint_state`` (over the scene's ``robot_state``): panda_joint1..7
  in that order, ``panda_finger_joint1`` -> ``finger_opening``; and
  ``goal_constraints``: one set of joint constraints on all seven arm joints -> a joint goal
  (its positions); anything else -> a GoalRegion (`ccdrake.goals`: position constraints with
  their region primitives, poses and rotated ``target_point_offset``, orientation constraints
  with absolute x/y/z tolerances, joint constraints with tolerance_below/above; several sets
  are alternatives).

Fields that do not change the geometry (allowed collision matrix, workspace, planner id, ...) are
ignored. Anything that would (octomaps, planes, cones, REMOVE/MOVE operations) is rejected with a
ProblemError naming the file, the key and the value.
"""

from __future__ import annotations

import hashlib
import logging
import math
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ccdrake.cache import entry_is_valid, entry_lock, write_entry
from ccdrake.errors import ProblemError
from ccdrake.scenes.checks import check_scene_states
from ccdrake.scenes.fields import check_keys as _check_keys
from ccdrake.scenes.fields import fail as _fail
from ccdrake.scenes.fields import is_number as _is_number
from ccdrake.scenes.fields import show as _show
from ccdrake.scenes.model import (
    AttachedObject,
    Box,
    Cylinder,
    GoalRegion,
    GoalSet,
    JointConstraint,
    MeshShape,
    Obstacle,
    OrientationConstraint,
    PositionConstraint,
    RegionPrimitive,
    Scene,
    Sphere,
)
from ccdrake.scenes.yaml_io import (
    FRANKA_FINGER_MAX,
    FRANKA_LINKS,
    make_pose,
    quaternion_to_matrix,
    read_yaml,
    unit_quaternion,
)

logger = logging.getLogger(__name__)

ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
FINGER_JOINTS = ("panda_finger_joint1", "panda_finger_joint2")
#: Frame names taken as the world (planning) frame.
WORLD_FRAMES = ("", "world", "/world")
#: Frame of the robot base (the Scene's world: the Franka stands at the origin).
BASE_FRAME = "panda_link0"
#: Sub-folder of the ccdrake cache where inline meshes are written as OBJ files.
MESH_CACHE = "moveit_meshes"
#: SolidPrimitive type codes (moveit_msgs / shape_msgs).
_PRIMITIVE_CODES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
ENV_MBM_DIR = "CCDRAKE_MBM_DIR"

#: The fields of each message this loader reads (moveit_msgs, shape_msgs, geometry_msgs,
#: sensor_msgs, std_msgs; MoveIt 1 and MoveIt 2 names). A key outside its message's fields is
#: an error naming the file and the key: a misspelt ``wrold`` or ``collision_object`` would
#: otherwise plan with no obstacles. Fields that do not change the geometry are accepted and
#: ignored (see the module doc).
MESSAGE_FIELDS: dict[str, tuple[str, ...]] = {
    "PlanningScene": ("name", "robot_state", "robot_model_name", "fixed_frame_transforms",
                      "allowed_collision_matrix", "link_padding", "link_scale", "object_colors",
                      "world", "is_diff"),
    "RobotState": ("joint_state", "multi_dof_joint_state", "attached_collision_objects",
                   "is_diff"),
    "JointState": ("header", "name", "position", "velocity", "effort"),
    "MultiDOFJointState": ("header", "joint_names", "transforms", "twist", "wrench"),
    "Header": ("seq", "stamp", "frame_id"),
    "Transform": ("translation", "rotation"),
    "TransformStamped": ("header", "child_frame_id", "transform"),
    "PlanningSceneWorld": ("collision_objects", "octomap"),
    "OctomapWithPose": ("header", "origin", "octomap"),
    "Octomap": ("header", "binary", "id", "resolution", "data"),
    "CollisionObject": ("header", "pose", "id", "type", "primitives", "primitive_poses", "meshes",
                        "mesh_poses", "planes", "plane_poses", "subframe_names", "subframe_poses",
                        "operation"),
    "SolidPrimitive": ("type", "dimensions", "polygon"),
    "Mesh": ("triangles", "vertices"),
    "MeshTriangle": ("vertex_indices",),
    "Pose": ("position", "orientation"),
    "AttachedCollisionObject": ("link_name", "object", "touch_links", "detach_posture", "weight"),
    "MotionPlanRequest": ("workspace_parameters", "start_state", "goal_constraints",
                          "path_constraints", "trajectory_constraints", "reference_trajectories",
                          "pipeline_id", "planner_id", "group_name", "num_planning_attempts",
                          "allowed_planning_time", "max_velocity_scaling_factor",
                          "max_acceleration_scaling_factor", "cartesian_speed_end_effector_link",
                          "cartesian_speed_limited_link", "max_cartesian_speed"),
    "Constraints": ("name", "joint_constraints", "position_constraints",
                    "orientation_constraints", "visibility_constraints"),
    "JointConstraint": ("joint_name", "position", "tolerance_above", "tolerance_below", "weight"),
    "PositionConstraint": ("header", "link_name", "target_point_offset", "constraint_region",
                           "weight"),
    "BoundingVolume": ("primitives", "primitive_poses", "meshes", "mesh_poses"),
    "OrientationConstraint": ("header", "orientation", "link_name", "absolute_x_axis_tolerance",
                              "absolute_y_axis_tolerance", "absolute_z_axis_tolerance",
                              "parameterization", "weight"),
}
#: Top-level keys of a ccdrake scene YAML that are no PlanningScene field: a file with them is
#: a ccdrake scene passed where MoveIt messages were expected.
_CCDRAKE_SCENE_KEYS = ("robot", "obstacles", "start", "goal", "attached", "safe_distance")


def _fields(ctx: str, key: str, msg: Any, message: str) -> Mapping:
    """``msg`` (a mapping, None = empty) whose keys are all fields of ``message``."""
    if msg is None:
        return {}
    _check_keys(ctx, key, msg, MESSAGE_FIELDS[message])
    return msg

def franka_link_poses(q: np.ndarray, finger_opening: float = 0.04) -> dict[str, np.ndarray]:
    """Forward kinematics of the Franka Panda: link name -> (4, 4) X_BL (B = panda_link0),
    from the project's model file through a MultibodyPlant (`ccdrake.robots.franka.link_poses`)."""
    from ccdrake.robots.franka import link_poses

    return link_poses(q, finger_opening)


# --------------------------------------------------------------------------------------------
# message field readers


def _get(ctx: str, key: str, d: Any, name: str, default: Any = None, required: bool = False):
    if not isinstance(d, Mapping):
        raise _fail(ctx, key, "expected a mapping", d)
    if name not in d or d[name] is None:
        if required:
            raise ProblemError(f"{ctx}: key '{key + '.' if key else ''}{name}': missing (required)")
        return default
    return d[name]


def _mapping(ctx: str, key: str, value: Any) -> Mapping:
    """A message field that must be a mapping; None (absent) is an empty one."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise _fail(ctx, key, "expected a mapping", value)
    return value


def _frame_id(ctx: str, key: str, msg: Any) -> str:
    """``msg.header.frame_id`` ("" when absent); ``key`` is the message's key path."""
    header = _fields(ctx, f"{key}.header", _mapping(ctx, f"{key}.header",
                                                   _get(ctx, key, msg, "header")), "Header")
    frame = header.get("frame_id", "")
    if frame is None:
        return ""
    if not isinstance(frame, str):
        raise _fail(ctx, f"{key}.header.frame_id", "expected a frame name (a string)", frame)
    return frame


def _object_id(ctx: str, key: str, value: Any) -> str:
    """A collision object id: a non-empty string (a number is taken as its text), as the YAML
    scene format requires, so the scene round-trips through a result file."""
    if _is_number(value) or isinstance(value, str):
        text = str(value)
        if text.strip():
            return text
    raise _fail(ctx, key, "expected a non-empty object id (a string)", value)


def _list(ctx: str, key: str, value: Any) -> list:
    if value is None:
        return []
    if not isinstance(value, (list, tuple)):
        raise _fail(ctx, key, "expected a list", value)
    return list(value)


def _numbers(ctx: str, key: str, value: Any, n: int | None = None, names=None) -> np.ndarray:
    """A list of numbers, or a mapping with the keys ``names`` (geometry_msgs style)."""
    if isinstance(value, Mapping) and names is not None:
        missing = [k for k in names if k not in value]
        if missing:
            raise _fail(ctx, key, f"expected keys {list(names)} (missing {missing})", value)
        _check_keys(ctx, key, value, tuple(names))
        value = [value[k] for k in names]
    if not isinstance(value, (list, tuple)) or (n is not None and len(value) != n):
        raise _fail(ctx, key, f"expected {n if n is not None else 'a list of'} numbers", value)
    if not all(_is_number(v) for v in value):
        raise _fail(ctx, key, "expected numbers", value)
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise _fail(ctx, key, "expected finite numbers (no NaN or inf)", value)
    return arr


def _msg_pose(ctx: str, key: str, value: Any) -> np.ndarray:
    """geometry_msgs/Pose (position + orientation, lists or x/y/z/w mappings) -> (4, 4)."""
    if value is None:
        return np.eye(4)
    _fields(ctx, key, value, "Pose")
    p = _numbers(ctx, f"{key}.position", _get(ctx, key, value, "position", [0, 0, 0]), 3, "xyz")
    o = _get(ctx, key, value, "orientation", [0, 0, 0, 1])
    if isinstance(o, Mapping):
        o = _numbers(ctx, f"{key}.orientation", o, 4, "xyzw").tolist()
    q = unit_quaternion(ctx, f"{key}.orientation", o)
    return make_pose(quaternion_to_matrix(q), p)


def _msg_transform(ctx: str, key: str, value: Any) -> np.ndarray:
    """geometry_msgs/Transform (translation + rotation) -> (4, 4)."""
    _fields(ctx, key, value, "Transform")
    t = _numbers(
        ctx, f"{key}.translation", _get(ctx, key, value, "translation", [0, 0, 0]), 3, "xyz"
    )
    r = _get(ctx, key, value, "rotation", [0, 0, 0, 1])
    if isinstance(r, Mapping):
        r = _numbers(ctx, f"{key}.rotation", r, 4, "xyzw").tolist()
    return make_pose(quaternion_to_matrix(unit_quaternion(ctx, f"{key}.rotation", r)), t)


def _primitive(ctx: str, key: str, prim: Any):
    _fields(ctx, key, prim, "SolidPrimitive")
    kind = _get(ctx, key, prim, "type", required=True)
    if isinstance(kind, int) and not isinstance(kind, bool):
        kind = _PRIMITIVE_CODES.get(kind, kind)
    if isinstance(kind, str):
        kind = kind.lower()
    if kind not in ("box", "sphere", "cylinder"):
        raise _fail(ctx, f"{key}.type", "supported primitive types are box, sphere, cylinder", kind)
    dims = _numbers(ctx, f"{key}.dimensions", _get(ctx, key, prim, "dimensions", required=True))
    need = {"box": 3, "sphere": 1, "cylinder": 2}[kind]
    if dims.shape != (need,):
        layout = {"box": "[x, y, z]", "sphere": "[radius]", "cylinder": "[height, radius]"}[kind]
        raise _fail(
            ctx, f"{key}.dimensions", f"a {kind} needs {need} dimensions {layout}", dims.tolist()
        )
    if np.any(dims <= 0):
        raise _fail(ctx, f"{key}.dimensions", "dimensions must be positive (metres)", dims.tolist())
    if kind == "box":
        return Box(tuple(float(v) for v in dims))
    if kind == "sphere":
        return Sphere(radius=float(dims[0]))
    return Cylinder(radius=float(dims[1]), length=float(dims[0]))


def _mesh(ctx: str, key: str, mesh: Any, cache: Path | None) -> MeshShape:
    """shape_msgs/Mesh -> OBJ file in the cache, named by a hash of its content."""
    _fields(ctx, key, mesh, "Mesh")
    raw_v = _list(ctx, f"{key}.vertices", _get(ctx, key, mesh, "vertices", required=True))
    raw_t = _list(ctx, f"{key}.triangles", _get(ctx, key, mesh, "triangles", required=True))
    if len(raw_v) < 3 or not raw_t:
        raise _fail(
            ctx,
            key,
            "a mesh needs at least 3 vertices and 1 triangle",
            {"vertices": len(raw_v), "triangles": len(raw_t)},
        )
    verts = np.array(
        [_numbers(ctx, f"{key}.vertices[{i}]", v, 3, "xyz") for i, v in enumerate(raw_v)]
    )
    tris = []
    for i, t in enumerate(raw_t):
        if isinstance(t, Mapping):
            _fields(ctx, f"{key}.triangles[{i}]", t, "MeshTriangle")
        idx = t.get("vertex_indices") if isinstance(t, Mapping) else t
        if (
            not isinstance(idx, (list, tuple))
            or len(idx) != 3
            or not all(isinstance(j, int) and not isinstance(j, bool) for j in idx)
        ):
            raise _fail(ctx, f"{key}.triangles[{i}]", "expected 3 integer vertex indices", t)
        tris.append(idx)
    tris_arr = np.asarray(tris, dtype=np.int64)
    bad = np.flatnonzero(np.any((tris_arr < 0) | (tris_arr >= len(verts)), axis=1))
    if bad.size:
        raise _fail(
            ctx,
            f"{key}.triangles[{bad[0]}]",
            f"vertex index out of range 0..{len(verts) - 1}",
            tris[bad[0]],
        )
    digest = hashlib.sha256(
        verts.astype("<f8").tobytes() + tris_arr.astype("<i8").tobytes()
    ).hexdigest()[:20]
    if cache is None:
        from ccdrake.cache import cache_dir

        cache = cache_dir(MESH_CACHE)
    try:
        cache.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ProblemError(
            f"{ctx}: key '{key}': cannot create the mesh cache folder {cache} "
            f"({exc.strerror}); set CCDRAKE_CACHE_DIR to a writable folder"
        ) from exc
    path = cache / f"{digest}.obj"
    # A verified cache entry (ccdrake.cache): a truncated or edited file is written again.
    with entry_lock(path):
        if not entry_is_valid(path):
            lines = ["# written by ccdrake.scenes.moveit from a MoveIt shape_msgs/Mesh"]
            lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in verts.tolist()]
            lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in tris_arr.tolist()]
            try:
                write_entry(path, ("\n".join(lines) + "\n").encode("ascii"))
            except ProblemError as exc:
                raise ProblemError(f"{ctx}: key '{key}': {exc}") from exc
    return MeshShape(path=str(path.resolve()), scale=1.0)


def _object_shapes(
    ctx: str, key: str, obj: Any, cache: Path | None
) -> list[tuple[Any, np.ndarray]]:
    """All (shape, X_object_shape) of a CollisionObject, composed with its ``pose`` if any."""
    _fields(ctx, key, obj, "CollisionObject")
    op = _get(ctx, key, obj, "operation", 0)
    if op not in (0, "ADD", "add", b"\x00"):
        raise _fail(ctx, f"{key}.operation", "only ADD (0) collision objects are supported", op)
    planes = _list(ctx, f"{key}.planes", _get(ctx, key, obj, "planes"))
    if planes:
        raise _fail(
            ctx, f"{key}.planes", "plane collision objects are not supported (unbounded)", planes
        )
    X_obj = _msg_pose(ctx, f"{key}.pose", _get(ctx, key, obj, "pose"))
    out = []
    for kind, pose_key, reader in (
        ("primitives", "primitive_poses", _primitive),
        ("meshes", "mesh_poses", None),
    ):
        shapes = _list(ctx, f"{key}.{kind}", _get(ctx, key, obj, kind))
        poses = _list(ctx, f"{key}.{pose_key}", _get(ctx, key, obj, pose_key))
        if len(shapes) != len(poses):
            raise _fail(
                ctx,
                f"{key}.{pose_key}",
                f"expected one pose per entry of '{kind}' ({len(shapes)})",
                f"{len(poses)} poses",
            )
        for i, (s, p) in enumerate(zip(shapes, poses)):
            shape = (
                reader(ctx, f"{key}.{kind}[{i}]", s)
                if reader
                else _mesh(ctx, f"{key}.{kind}[{i}]", s, cache)
            )
            out.append((shape, X_obj @ _msg_pose(ctx, f"{key}.{pose_key}[{i}]", p)))
    return out


# --------------------------------------------------------------------------------------------
# the loader


def _read_mapping(path: Path, what: str) -> Mapping:
    data = read_yaml(path)
    if not isinstance(data, Mapping):
        raise ProblemError(f"{path}: expected a {what} mapping at the top level; got {_show(data)}")
    return data


def _joint_state(ctx: str, key: str, js: Any) -> dict[str, float]:
    if js is None:
        return {}
    _fields(ctx, key, js, "JointState")
    names = _list(ctx, f"{key}.name", _get(ctx, key, js, "name"))
    pos = _list(ctx, f"{key}.position", _get(ctx, key, js, "position"))
    if len(names) != len(pos):
        raise _fail(ctx, f"{key}.position", f"expected one position per name ({len(names)})", pos)
    out: dict[str, float] = {}
    for i, (n, p) in enumerate(zip(names, pos)):
        if n not in ARM_JOINTS + FINGER_JOINTS:
            raise _fail(
                ctx,
                f"{key}.name[{i}]",
                f"expected a Panda joint, one of {list(ARM_JOINTS + FINGER_JOINTS)}",
                n,
            )
        if not _is_number(p) or not math.isfinite(float(p)):
            raise _fail(ctx, f"{key}.position[{i}]", f"expected a finite number for {n}", p)
        out[n] = float(p)
    return out


def _base_pose(ctx: str, scene_msg: Mapping) -> np.ndarray:
    """X_WB, the robot base in the world, from the virtual joint of ``robot_state``."""
    state = _mapping(ctx, "robot_state", scene_msg.get("robot_state"))
    mdj = _fields(ctx, "robot_state.multi_dof_joint_state",
                  _mapping(ctx, "robot_state.multi_dof_joint_state",
                           state.get("multi_dof_joint_state")), "MultiDOFJointState")
    if not mdj:
        return np.eye(4)
    transforms = _list(ctx, "robot_state.multi_dof_joint_state.transforms", mdj.get("transforms"))
    if len(transforms) > 1:
        raise _fail(
            ctx,
            "robot_state.multi_dof_joint_state.transforms",
            "expected at most one (the virtual joint)",
            transforms,
        )
    if not transforms:
        return np.eye(4)
    return _msg_transform(ctx, "robot_state.multi_dof_joint_state.transforms[0]", transforms[0])


def _fixed_frames(ctx: str, scene_msg: Mapping) -> dict[str, np.ndarray]:
    """Frame name -> X_WF for the world frames and ``fixed_frame_transforms``."""
    frames = {f: np.eye(4) for f in WORLD_FRAMES}
    for i, t in enumerate(
        _list(ctx, "fixed_frame_transforms", scene_msg.get("fixed_frame_transforms"))
    ):
        key = f"fixed_frame_transforms[{i}]"
        _fields(ctx, key, t, "TransformStamped")
        child = _get(ctx, key, t, "child_frame_id", required=True)
        parent = _frame_id(ctx, key, t)
        if parent not in frames:
            raise _fail(
                ctx,
                f"{key}.header.frame_id",
                f"parent frame must be one of {sorted(frames)}",
                parent,
            )
        frames[str(child)] = frames[parent] @ _msg_transform(
            ctx, f"{key}.transform", _get(ctx, key, t, "transform", {})
        )
    return frames


def _frame_in_base(ctx, key, frame, frames, X_WB, link_poses) -> np.ndarray:
    """X_BF for a header frame: a world/fixed frame, or a Franka link at the start state."""
    if frame in frames:
        return np.linalg.inv(X_WB) @ frames[frame]
    if frame in link_poses:
        return link_poses[frame]
    raise _fail(
        ctx,
        key,
        f"unknown frame; expected a world frame {list(WORLD_FRAMES)}, a fixed frame "
        "or a Franka link",
        frame,
    )


def from_moveit(
    scene_yaml: str | Path,
    request_yaml: str | Path,
    *,
    name: str | None = None,
    safe_distance: float = 0.005,
    check_states: bool = False,
    mesh_cache: str | Path | None = None,
) -> Scene:
    """A Scene from a moveit_msgs/PlanningScene YAML and a MotionPlanRequest YAML.

    Parameters
    ----------
    scene_yaml, request_yaml : the two files (e.g. MotionBenchMaker ``sceneNNNN.yaml`` and
        ``requestNNNN.yaml``).
    name : scene name (default ``<folder>/<scene file stem>``).
    safe_distance : d_hat of eq. (7) for this problem, m (MoveIt files carry none).
    check_states : also check start and goal against joint limits and for collision with the
        project's validator (raises ProblemError). Off by default: MoveIt data were validated
        with another robot model, so callers count disagreements (``state_problems``) instead.
    mesh_cache : folder for inline meshes (default: ``<ccdrake cache>/moveit_meshes``).

    The robot base (panda_link0) is the Scene's world frame; objects given in the world frame
    are moved by the inverse virtual-joint transform when the base is not at the world origin.
    """
    scene_path, request_path = Path(scene_yaml).expanduser(), Path(request_yaml).expanduser()
    sctx, rctx = str(scene_path), str(request_path)
    if not (_is_number(safe_distance) and math.isfinite(safe_distance) and safe_distance >= 0):
        raise ProblemError(
            f"from_moveit: safe_distance must be a finite number >= 0 (m); got {safe_distance!r}"
        )
    scene_msg = _read_mapping(scene_path, "moveit_msgs/PlanningScene")
    request = _read_mapping(request_path, "moveit_msgs/MotionPlanRequest")
    for ctx, msg, what in ((sctx, scene_msg, "PlanningScene"),
                           (rctx, request, "MotionPlanRequest")):
        _not_a_ccdrake_scene(ctx, msg, what)
        _fields(ctx, "", msg, what)
    for k in ("path_constraints", "trajectory_constraints"):
        if request.get(k) and any(request[k].values() if isinstance(request[k], Mapping)
                                  else [True]):
            raise _fail(rctx, k, "path and trajectory constraints are not supported (the "
                        "planner would ignore them)", request[k])
    cache = Path(mesh_cache) if mesh_cache is not None else None

    model = scene_msg.get("robot_model_name")
    if model not in (None, "") and "panda" not in str(model).lower():
        raise _fail(sctx, "robot_model_name", "only the Franka Panda (panda) is supported", model)
    group = request.get("group_name")
    if group not in (None, "", "panda_arm", "panda_manipulator"):
        raise _fail(rctx, "group_name", "expected the panda_arm group", group)

    robot_state, start_msg, start, finger = _start_state(sctx, rctx, scene_msg, request)
    X_WB = _base_pose(sctx, scene_msg)
    # World-like frames; panda_link0 is handled as a link (X_BB = I).
    frames_base = dict(_fixed_frames(sctx, scene_msg))
    link_poses = franka_link_poses(start, finger)
    obstacles, seen = _world_obstacles(sctx, scene_msg, frames_base, X_WB, link_poses, cache)
    attached = _attached_object(sctx, rctx, robot_state, start_msg, seen, frames_base, X_WB,
                                link_poses, cache)
    goal = _goal(rctx, request, frames_base, X_WB, link_poses)
    scene = Scene(
        robot="franka",
        start=start,
        goal=goal,
        obstacles=tuple(obstacles),
        attached=attached,
        safe_distance=safe_distance,
        finger_opening=finger,
        name=name if name is not None else f"{scene_path.parent.name}/{scene_path.stem}",
        source=str(scene_path.resolve()),
    )
    if check_states:
        check_scene_states(scene)
    return scene


def _not_a_ccdrake_scene(ctx: str, msg: Mapping, what: str) -> None:
    """A ccdrake scene YAML where a MoveIt message was expected: say so, not 'unknown key'."""
    ours = [k for k in _CCDRAKE_SCENE_KEYS if k in msg]
    if len(ours) >= 2:
        raise ProblemError(
            f"{ctx}: a ccdrake scene YAML (keys {ours}), not a moveit_msgs/{what}: plan it "
            "without --request (`ccdrake plan SCENE.yaml`); --request takes a MoveIt "
            "PlanningScene plus a MotionPlanRequest"
        )


def _start_state(sctx: str, rctx: str, scene_msg, request):
    """(robot_state, start_state messages, arm start (7,), finger opening) from the scene's
    robot state, overridden joint by joint by the request's start state."""
    robot_state = _fields(sctx, "robot_state",
                          _mapping(sctx, "robot_state", scene_msg.get("robot_state")), "RobotState")
    joints = _joint_state(sctx, "robot_state.joint_state", robot_state.get("joint_state"))
    start_msg = _fields(rctx, "start_state",
                        _mapping(rctx, "start_state", request.get("start_state")), "RobotState")
    _fields(rctx, "start_state.multi_dof_joint_state",
            _mapping(rctx, "start_state.multi_dof_joint_state",
                     start_msg.get("multi_dof_joint_state")), "MultiDOFJointState")
    joints.update(_joint_state(rctx, "start_state.joint_state", start_msg.get("joint_state")))
    missing = [j for j in ARM_JOINTS if j not in joints]
    if missing:
        raise ProblemError(f"{rctx}: key 'start_state.joint_state.name': missing joints {missing}")
    start = np.array([joints[j] for j in ARM_JOINTS])
    finger = joints.get("panda_finger_joint1", joints.get("panda_finger_joint2", FRANKA_FINGER_MAX))
    if not 0.0 <= finger <= FRANKA_FINGER_MAX:
        clamped = min(max(finger, 0.0), FRANKA_FINGER_MAX)
        logger.info("%s: finger joint %.4g m outside [0, %.2g]; clamped to %.4g "
                    "(as MoveIt's enforceBounds)", rctx, finger, FRANKA_FINGER_MAX, clamped)
        finger = clamped
    return robot_state, start_msg, start, finger


def _world_obstacles(sctx: str, scene_msg, frames_base, X_WB, link_poses, cache):
    """The world's collision objects as Obstacles in the base frame (one per primitive or
    mesh, ids ``oid/k`` when an object has several), and a map id -> key for duplicates."""
    world = _fields(sctx, "world", _mapping(sctx, "world", scene_msg.get("world")),
                    "PlanningSceneWorld")
    octo = _fields(sctx, "world.octomap", _mapping(sctx, "world.octomap", world.get("octomap")),
                   "OctomapWithPose")
    octomap = _fields(sctx, "world.octomap.octomap",
                      _mapping(sctx, "world.octomap.octomap", octo.get("octomap")), "Octomap")
    if octomap.get("data"):
        raise _fail(sctx, "world.octomap",
                    "octomaps are not supported; convert them to boxes or meshes", "<octomap data>")
    obstacles: list[Obstacle] = []
    seen: dict[str, str] = {}
    for i, obj in enumerate(_list(sctx, "world.collision_objects", world.get("collision_objects"))):
        key = f"world.collision_objects[{i}]"
        oid = _object_id(sctx, f"{key}.id", _get(sctx, key, obj, "id", required=True))
        frame = _frame_id(sctx, key, obj)
        X_BF = _frame_in_base(sctx, f"{key}.header.frame_id", frame, frames_base, X_WB, link_poses)
        parts = _object_shapes(sctx, key, obj, cache)
        if not parts:
            raise _fail(sctx, key, "a collision object needs at least one primitive or mesh", oid)
        for k, (shape, X_FS) in enumerate(parts):
            pid = oid if len(parts) == 1 else f"{oid}/{k}"
            if pid in seen:
                raise _fail(sctx, f"{key}.id", f"duplicate object id (also {seen[pid]})", oid)
            seen[pid] = key
            obstacles.append(_built(sctx, key, Obstacle, id=pid, shape=shape, pose=X_BF @ X_FS))
    return obstacles, seen


def _attached_object(sctx: str, rctx: str, robot_state, start_msg, seen, frames_base, X_WB,
                     link_poses, cache):
    """The one attached object (the scene's robot state, then the request's start state,
    which wins by id), or None; its id must not also be a world object's."""
    entries: dict[str, tuple] = {}
    for ctx, root_key, state in ((sctx, "robot_state", robot_state),
                                 (rctx, "start_state", start_msg)):
        acos = _list(ctx, f"{root_key}.attached_collision_objects",
                     state.get("attached_collision_objects"))
        for i, aco in enumerate(acos):
            okey = f"{root_key}.attached_collision_objects[{i}].object"
            _fields(ctx, f"{root_key}.attached_collision_objects[{i}]", aco,
                    "AttachedCollisionObject")
            obj = _get(ctx, f"{root_key}.attached_collision_objects[{i}]", aco, "object",
                       required=True)
            aid = _object_id(ctx, f"{okey}.id", _get(ctx, okey, obj, "id", required=True))
            entries[aid] = (ctx, root_key, i, aco)
    if len(entries) > 1:
        raise ProblemError(
            f"{rctx}: key 'start_state.attached_collision_objects': the scene model holds one "
            f"attached object; got {sorted(entries)} (from the scene and the request)"
        )
    if not entries:
        return None
    ctx, root_key, i, aco = next(iter(entries.values()))
    key = f"{root_key}.attached_collision_objects[{i}]"
    attached = _attached(ctx, key, aco, frames_base, X_WB, link_poses, cache)
    if attached.id in seen:
        raise _fail(ctx, f"{key}.object.id", "also a world object id", attached.id)
    return attached


def _built(ctx: str, key: str, cls, **kw):
    """``cls(**kw)`` (a scene-model object), its ProblemError (a pose that overflowed to inf
    after composing frames, ...) prefixed with the file and the key."""
    try:
        return cls(**kw)
    except ProblemError as exc:
        raise ProblemError(f"{ctx}: key '{key}': {exc}") from exc


def _attached(ctx, key, aco, frames, X_WB, link_poses, cache) -> AttachedObject:
    link = _get(ctx, key, aco, "link_name", required=True)
    if link not in FRANKA_LINKS:
        raise _fail(
            ctx, f"{key}.link_name", f"expected a Franka link, one of {list(FRANKA_LINKS)}", link
        )
    touch = _list(ctx, f"{key}.touch_links", aco.get("touch_links"))
    for j, t in enumerate(touch):
        if t not in FRANKA_LINKS:
            raise _fail(ctx, f"{key}.touch_links[{j}]", "expected a Franka link", t)
    obj = aco["object"]
    okey = f"{key}.object"
    parts = _object_shapes(ctx, okey, obj, cache)
    if len(parts) != 1:
        raise _fail(
            ctx,
            okey,
            "an attached object must have exactly one primitive or mesh",
            f"{len(parts)} shapes",
        )
    shape, X_FS = parts[0]
    frame = _frame_id(ctx, okey, obj)
    if frame == link:
        X_LS = X_FS
    elif frame == "":
        raise _fail(
            ctx,
            f"{okey}.header.frame_id",
            f"set it to the link ({link!r}) or a world frame, so the pose is unambiguous",
            frame,
        )
    else:
        X_BF = _frame_in_base(ctx, f"{okey}.header.frame_id", frame, frames, X_WB, link_poses)
        X_LS = np.linalg.inv(link_poses[link]) @ X_BF @ X_FS
    return _built(
        ctx,
        key,
        AttachedObject,
        id=_object_id(ctx, f"{okey}.id", obj["id"]),
        shape=shape,
        link=link,
        pose=X_LS,
        touch_links=tuple(str(t) for t in touch),
    )


def _goal(ctx, request, frames, X_WB, link_poses):
    """``goal_constraints`` -> a joint goal (one set of joint constraints on all seven arm
    joints: its positions, which satisfy any tolerance) or a GoalRegion (anything else: position,
    orientation and partial joint constraints, several sets as alternatives)."""
    goals = _list(ctx, "goal_constraints", request.get("goal_constraints"))
    if not goals:
        raise ProblemError(
            f"{ctx}: key 'goal_constraints': missing or empty (one goal is required)"
        )
    sets = [_goal_set(ctx, f"goal_constraints[{i}]", g, frames, X_WB, link_poses)
            for i, g in enumerate(goals)]
    if len(sets) == 1 and not (sets[0].position or sets[0].orientation):
        joints = sets[0].joints
        if sorted(j.index for j in joints) == list(range(len(ARM_JOINTS))):
            target = {j.index: j.position for j in joints}
            return np.array([target[i] for i in range(len(ARM_JOINTS))])
    return GoalRegion(tuple(sets), name="goal_constraints")


def _tolerance(ctx, key, c, name) -> float:
    v = _get(ctx, key, c, name, 0.0)
    if not _is_number(v) or not math.isfinite(float(v)) or float(v) < 0:
        raise _fail(ctx, f"{key}.{name}", "expected a finite number >= 0", v)
    return float(v)


def _goal_set(ctx, key, g, frames, X_WB, link_poses) -> GoalSet:
    """One moveit_msgs/Constraints message -> GoalSet (all of its constraints must hold)."""
    if not isinstance(g, Mapping):
        raise _fail(ctx, key, "expected a moveit_msgs/Constraints mapping", g)
    _fields(ctx, key, g, "Constraints")
    joints: list[JointConstraint] = []
    seen: set[str] = set()
    for i, c in enumerate(_list(ctx, f"{key}.joint_constraints", g.get("joint_constraints"))):
        k = f"{key}.joint_constraints[{i}]"
        _fields(ctx, k, c, "JointConstraint")
        jn = _get(ctx, k, c, "joint_name", required=True)
        pos = _get(ctx, k, c, "position", required=True)
        if jn in FINGER_JOINTS:
            continue
        if jn not in ARM_JOINTS:
            raise _fail(ctx, f"{k}.joint_name", f"expected a Panda joint, one of {list(ARM_JOINTS)}", jn)
        if jn in seen:
            raise _fail(ctx, f"{k}.joint_name", "joint constrained twice", jn)
        seen.add(jn)
        if not _is_number(pos) or not math.isfinite(float(pos)):
            raise _fail(ctx, f"{k}.position", f"expected a finite number for {jn}", pos)
        joints.append(JointConstraint(ARM_JOINTS.index(jn), float(pos),
                                      below=_tolerance(ctx, k, c, "tolerance_below"),
                                      above=_tolerance(ctx, k, c, "tolerance_above"), name=jn))
    position = []
    for i, pc in enumerate(_list(ctx, f"{key}.position_constraints", g.get("position_constraints"))):
        position.append(_position_constraint(ctx, f"{key}.position_constraints[{i}]", pc, frames,
                                             X_WB, link_poses))
    orientation = []
    for i, oc in enumerate(_list(ctx, f"{key}.orientation_constraints",
                                 g.get("orientation_constraints"))):
        orientation.append(_orientation_constraint(ctx, f"{key}.orientation_constraints[{i}]", oc,
                                                   frames, X_WB, link_poses))
    for other in ("visibility_constraints",):
        if _list(ctx, f"{key}.{other}", g.get(other)):
            raise _fail(ctx, f"{key}.{other}", "visibility constraints are not supported",
                        "<constraints>")
    if not (joints or position or orientation):
        raise ProblemError(
            f"{ctx}: key '{key}': expected joint_constraints, position_constraints or "
            f"orientation_constraints; got keys {sorted(g)}"
        )
    return GoalSet(position=tuple(position), orientation=tuple(orientation), joints=tuple(joints),
                   name=key)


def _link(ctx, key, c) -> str:
    link = _get(ctx, key, c, "link_name", required=True)
    if link not in FRANKA_LINKS:
        raise _fail(ctx, f"{key}.link_name", f"expected a Franka link, one of {list(FRANKA_LINKS)}",
                    link)
    return link


def _position_constraint(ctx, key, pc, frames, X_WB, link_poses) -> PositionConstraint:
    """MoveIt semantics: the point ``target_point_offset`` of the link (in the link frame, so
    rotated with the link) lies inside one of the region's primitives (each at its pose in the
    constraint's header frame)."""
    _fields(ctx, key, pc, "PositionConstraint")
    link = _link(ctx, key, pc)
    offset = _numbers(ctx, f"{key}.target_point_offset",
                      _get(ctx, key, pc, "target_point_offset", [0, 0, 0]), 3, "xyz")
    region = _fields(ctx, f"{key}.constraint_region",
                     _mapping(ctx, f"{key}.constraint_region",
                              _get(ctx, key, pc, "constraint_region")), "BoundingVolume")
    if _list(ctx, f"{key}.constraint_region.meshes", region.get("meshes")):
        raise _fail(ctx, f"{key}.constraint_region.meshes",
                    "mesh regions are not supported; use box, sphere or cylinder primitives",
                    "<meshes>")
    prims = _list(ctx, f"{key}.constraint_region.primitives", region.get("primitives"))
    cposes = _list(ctx, f"{key}.constraint_region.primitive_poses", region.get("primitive_poses"))
    if not prims or len(prims) != len(cposes):
        raise _fail(ctx, f"{key}.constraint_region",
                    "expected primitives and as many primitive_poses (one pose each)",
                    f"{len(prims)} primitives, {len(cposes)} poses")
    frame = _frame_id(ctx, key, pc)
    X_BF = _frame_in_base(ctx, f"{key}.header.frame_id", frame, frames, X_WB, link_poses)
    regions = []
    for j, (prim, pose) in enumerate(zip(prims, cposes)):
        shape = _primitive(ctx, f"{key}.constraint_region.primitives[{j}]", prim)
        X = X_BF @ _msg_pose(ctx, f"{key}.constraint_region.primitive_poses[{j}]", pose)
        if isinstance(shape, Box):
            regions.append(RegionPrimitive("box", shape.size, X))
        elif isinstance(shape, Sphere):
            regions.append(RegionPrimitive("sphere", (shape.radius,), X))
        else:
            regions.append(RegionPrimitive("cylinder", (shape.length, shape.radius), X))
    return _built(ctx, key, PositionConstraint, link=link, regions=tuple(regions), offset=offset)


def _orientation_constraint(ctx, key, oc, frames, X_WB, link_poses) -> OrientationConstraint:
    _fields(ctx, key, oc, "OrientationConstraint")
    link = _link(ctx, key, oc)
    o = _get(ctx, key, oc, "orientation", required=True)
    if isinstance(o, Mapping):
        o = _numbers(ctx, f"{key}.orientation", o, 4, "xyzw").tolist()
    oframe = _frame_id(ctx, key, oc)
    X_BO = _frame_in_base(ctx, f"{key}.header.frame_id", oframe, frames, X_WB, link_poses)
    R = X_BO[:3, :3] @ quaternion_to_matrix(unit_quaternion(ctx, f"{key}.orientation", o))
    tol = [_tolerance(ctx, key, oc, f"absolute_{a}_axis_tolerance") for a in "xyz"]
    par = _get(ctx, key, oc, "parameterization", 0)
    kinds = {0: "xyz_euler", 1: "rotation_vector", "XYZ_EULER_ANGLES": "xyz_euler",
             "ROTATION_VECTOR": "rotation_vector"}
    if isinstance(par, bool) or par not in kinds:
        raise _fail(ctx, f"{key}.parameterization",
                    "expected 0 (XYZ_EULER_ANGLES) or 1 (ROTATION_VECTOR)", par)
    return _built(ctx, key, OrientationConstraint, link=link, rotation=R, tolerance=np.array(tol),
                  parameterization=kinds[par])


# --------------------------------------------------------------------------------------------
# MotionBenchMaker folders


_PAIR = re.compile(r"^scene(\d+)\.ya?ml$")


def default_mbm_dir() -> Path | None:
    """MotionBenchMaker ``panda`` folder: ``$CCDRAKE_MBM_DIR``, else ``../shared/benchmarks/
    motionbenchmaker/panda`` beside the repository; None when neither exists."""
    env = os.environ.get(ENV_MBM_DIR, "").strip()
    if env:
        return Path(env).expanduser()
    repo = Path(__file__).resolve().parents[2]
    candidate = repo.parent / "shared" / "benchmarks" / "motionbenchmaker" / "panda"
    return candidate if candidate.is_dir() else None


def _family_dirs(root: Path) -> list[Path]:
    if any(_PAIR.match(p.name) for p in root.iterdir()):
        return [root]
    if (root / "panda").is_dir():
        root = root / "panda"
    return sorted(
        p for p in root.iterdir() if p.is_dir() and any(_PAIR.match(c.name) for c in p.iterdir())
    )


def load_motionbenchmaker(
    root: str | Path, family: str | None = None, **kwargs
) -> list[tuple[str, Scene]]:
    """All (name, Scene) of a MotionBenchMaker folder, sorted by family then problem number.

    root : the ``panda`` folder (holding ``<family>_panda/`` folders), its parent, or one
        family folder. family : e.g. ``"box"`` or ``"box_panda"`` to load one family only.
    kwargs : passed to :func:`from_moveit` (``safe_distance``, ``check_states``, ...).
    Names are ``<family folder>/<NNNN>``, e.g. ``"box_panda/0001"``.
    """
    root = Path(root).expanduser()
    if not root.is_dir():
        raise ProblemError(f"MotionBenchMaker folder not found: {root}")
    dirs = _family_dirs(root)
    if family is not None:
        wanted = {family, f"{family}_panda"}
        chosen = [d for d in dirs if d.name in wanted]
        if not chosen:
            raise ProblemError(
                f"{root}: no MotionBenchMaker family {family!r}; families: {[d.name for d in dirs]}"
            )
        dirs = chosen
    if not dirs:
        raise ProblemError(
            f"{root}: no sceneNNNN.yaml files found (expected <family>_panda/ folders)"
        )
    out = []
    for d in dirs:
        for scene_file in sorted(d.iterdir()):
            m = _PAIR.match(scene_file.name)
            if not m:
                continue
            request = next(
                (
                    d / f"request{m.group(1)}{s}"
                    for s in (".yaml", ".yml")
                    if (d / f"request{m.group(1)}{s}").is_file()
                ),
                None,
            )
            if request is None:
                raise ProblemError(f"{scene_file}: no matching request{m.group(1)}.yaml beside it")
            name = f"{d.name}/{m.group(1)}"
            out.append((name, from_moveit(scene_file, request, name=name, **kwargs)))
    return out


def find_motionbenchmaker_problem(root: str | Path, problem: str | int) -> tuple[Path, Path, str]:
    """(scene file, request file, name) of one problem of a MotionBenchMaker folder.

    ``problem`` is a number (``3``, ``0003``) when ``root`` holds one family (or is a family
    folder), or ``FAMILY/N`` (``box_panda/3``, ``box/3``). ProblemError names what exists.
    """
    root = Path(root).expanduser()
    if not root.is_dir():
        raise ProblemError(f"MotionBenchMaker folder not found: {root}")
    text = str(problem).strip()
    fam, _, num = text.rpartition("/")
    if not num.isdigit():
        raise ProblemError(f"--problem: expected N or FAMILY/N with N a number; got {text!r}")
    dirs = _family_dirs(root)
    if fam:
        dirs = [d for d in dirs if d.name in (fam, f"{fam}_panda")]
    if len(dirs) != 1:
        names = [d.name for d in _family_dirs(root)]
        what = f"no family {fam!r}" if fam else "several families"
        raise ProblemError(f"{root}: {what}; give --problem FAMILY/N with FAMILY one of {names}")
    d = dirs[0]
    n = int(num)
    for width in (4, len(num)):
        for ext in (".yaml", ".yml"):
            s, r = d / f"scene{n:0{width}d}{ext}", d / f"request{n:0{width}d}{ext}"
            if s.is_file() and r.is_file():
                return s, r, f"{d.name}/{n:0{width}d}"
    found = sorted(int(m.group(1)) for p in d.iterdir() if (m := _PAIR.match(p.name)))
    raise ProblemError(f"{d}: no scene/request pair number {n}; numbers: "
                       f"{found[0]}..{found[-1]}" if found else f"{d}: no problems")
