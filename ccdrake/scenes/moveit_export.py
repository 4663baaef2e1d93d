"""Write a Scene as a MoveIt PlanningScene + MotionPlanRequest pair (MotionBenchMaker layout).

`export_moveit(scene, goal_q, out_dir, index)` writes ``sceneNNNN.yaml`` and ``requestNNNN.yaml``
that `ccdrake.scenes.from_moveit` reads back: obstacles as primitives (box, sphere, cylinder) or
inline meshes (vertices scaled, triangles), the attached object on its link (header frame the
link), the start state, and a goal of joint constraints on the seven arm joints at ``goal_q``
(zero tolerances). This is the paper's Table II protocol: the final configuration our planner
found for a pose or placement goal becomes the joint goal every other planner is given.

MoveIt files carry no safe distance; pass ``safe_distance=scene.safe_distance`` to
`from_moveit` when reading them back.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from ccdrake.errors import ProblemError
from ccdrake.io import atomic_write_text
from ccdrake.scenes.model import Box, Cylinder, MeshShape, Scene, Sphere
from ccdrake.scenes.yaml_io import matrix_to_quaternion

ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
FINGER_JOINTS = ("panda_finger_joint1", "panda_finger_joint2")


def _pose(X: np.ndarray) -> dict:
    X = np.asarray(X, dtype=float)
    return {"position": [float(v) for v in X[:3, 3]],
            "orientation": [float(v) for v in matrix_to_quaternion(X[:3, :3])]}


def _shape_entry(scene: Scene, shape, X: np.ndarray) -> tuple[str, dict, dict]:
    """(kind, shape message, pose message) of one model shape."""
    if isinstance(shape, Box):
        return "primitives", {"type": "box", "dimensions": [float(v) for v in shape.size]}, _pose(X)
    if isinstance(shape, Sphere):
        return "primitives", {"type": "sphere", "dimensions": [float(shape.radius)]}, _pose(X)
    if isinstance(shape, Cylinder):
        return "primitives", {"type": "cylinder",
                              "dimensions": [float(shape.length), float(shape.radius)]}, _pose(X)
    if isinstance(shape, MeshShape):
        import trimesh

        path = scene.resolve(shape.path)
        mesh = trimesh.load(str(path), force="mesh", process=False)
        V = np.asarray(mesh.vertices, dtype=float) * float(shape.scale)
        F = np.asarray(mesh.faces, dtype=np.int64)
        msg = {"vertices": [[float(a), float(b), float(c)] for a, b, c in V],
               "triangles": [{"vertex_indices": [int(a), int(b), int(c)]} for a, b, c in F]}
        return "meshes", msg, _pose(X)
    raise ProblemError(f"export_moveit: unsupported shape {type(shape).__name__}")


def _collision_object(scene: Scene, oid: str, shape, X: np.ndarray, frame: str) -> dict:
    kind, msg, pose = _shape_entry(scene, shape, X)
    pose_key = "primitive_poses" if kind == "primitives" else "mesh_poses"
    return {"id": oid, "header": {"frame_id": frame}, "operation": 0, kind: [msg],
            pose_key: [pose]}


def _write(path: Path, data: dict) -> None:
    """Atomically (`ccdrake.io`), with the usual permissions (0666 less the umask: 0644)."""
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
    atomic_write_text(path, text, what="MoveIt file", mkdir=False)


def export_moveit(scene: Scene, goal_q, out_dir: str | Path, index: int = 1) -> tuple[Path, Path]:
    """Write ``out_dir/sceneNNNN.yaml`` and ``requestNNNN.yaml`` (NNNN = ``index``, 4 digits).

    ``goal_q`` (7,) is the joint goal of the request (for example a result's final
    configuration). Only the Franka is supported (MoveIt's panda_arm group). Returns the paths.
    """
    if scene.robot != "franka":
        raise ProblemError(f"export_moveit: only Franka scenes can be written as MoveIt files; "
                           f"scene {scene.name!r} is a {scene.robot}")
    q = np.asarray(goal_q, dtype=float).reshape(-1)
    if q.shape != (7,) or not np.all(np.isfinite(q)):
        raise ProblemError(f"export_moveit: goal_q must be 7 finite joint angles; got {goal_q!r}")
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or index < 0:
        raise ProblemError(f"export_moveit: index must be an integer >= 0; got {index!r}")
    out = Path(out_dir).expanduser()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ProblemError(f"cannot create output folder {out} ({exc.strerror})") from exc
    f = float(scene.finger_opening)
    joints = {"name": list(ARM_JOINTS + FINGER_JOINTS),
              "position": [float(v) for v in scene.start] + [f, f]}
    state = {"joint_state": joints,
             "multi_dof_joint_state": {"joint_names": ["virtual_joint"],
                                       "transforms": [{"translation": [0.0, 0.0, 0.0],
                                                       "rotation": [0.0, 0.0, 0.0, 1.0]}]}}
    attached = []
    if scene.attached is not None:
        a = scene.attached
        attached.append({"link_name": a.link, "touch_links": list(a.touch_links),
                         "object": _collision_object(scene, a.id, a.shape, a.pose, a.link)})
    msg_scene = {
        "name": scene.name or "ccdrake",
        "robot_model_name": "panda",
        "robot_state": {**state, "attached_collision_objects": attached},
        "world": {"collision_objects": [_collision_object(scene, o.id, o.shape, o.pose, "world")
                                        for o in scene.obstacles]},
        "is_diff": False,
    }
    request = {
        "group_name": "panda_arm",
        "start_state": {"joint_state": joints},
        "goal_constraints": [{"joint_constraints": [
            {"joint_name": j, "position": float(v), "tolerance_above": 0.0,
             "tolerance_below": 0.0, "weight": 1.0} for j, v in zip(ARM_JOINTS, q)]}],
        "allowed_planning_time": 60.0,
        "num_planning_attempts": 1,
    }
    sp, rp = out / f"scene{index:04d}.yaml", out / f"request{index:04d}.yaml"
    _write(sp, msg_scene)
    _write(rp, request)
    return sp, rp


__all__ = ["export_moveit"]
