"""Write a Scene as a MoveIt PlanningScene + MotionPlanRequest pair (MotionBenchMaker layout).

`export_moveit(scene, goal_q, out_dir, index)` writes ``sceneNNNN.yaml`` and ``requestNNNN.yaml``
that `ccdrake.scenes.from_moveit` reads back: obstacles as primitives (box, sphere, cylinder) or
inline meshes (vertices scaled, triangles), the attached object on its link (header frame the
link), the start state, and a goal of joint constraints on the seven arm joints at ``goal_q``
(zero tolerances). This is the paper's Table II protocol: the final configuration our planner
found for a pose or placement goal becomes the joint goal every other planner is given. With
``goal="pose"`` the goal is instead the MoveIt pose goal of the hand at ``goal_q`` (issue 17).

MoveIt files carry no safe distance; pass ``safe_distance=scene.safe_distance`` to
`from_moveit` when reading them back.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from ccdrake.errors import ProblemError
from ccdrake.io import atomic_write_text
from ccdrake.scenes.model import Box, Cylinder, GoalSet, JointConstraint, MeshShape, Scene, Sphere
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


def _goal_set(q: np.ndarray, goal: str) -> GoalSet:
    if goal == "pose":
        from ccdrake.scenes.pose_goal import hand_pose, pose_goal_set

        return pose_goal_set(hand_pose(q), name="pose goal")
    return GoalSet(joints=tuple(JointConstraint(i, float(v), name=j)
                                for i, (j, v) in enumerate(zip(ARM_JOINTS, q))))


def _write(path: Path, data: dict) -> None:
    """Atomically (`ccdrake.io`), with the usual permissions (0666 less the umask: 0644)."""
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
    atomic_write_text(path, text, what="MoveIt file", mkdir=False)


def _vec3(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def goal_set_message(goal_set: GoalSet) -> dict:
    """A `GoalSet` as a moveit_msgs/Constraints mapping (world frame), as `from_moveit` reads
    it: position constraints with their region primitives and poses, orientation constraints
    with absolute tolerances and their parameterization, joint constraints."""
    kinds = {"box": "box", "sphere": "sphere", "cylinder": "cylinder"}
    pos = [{"link_name": pc.link, "header": {"frame_id": "world"},
            "target_point_offset": _vec3(pc.offset),
            "constraint_region": {
                "primitives": [{"type": kinds[r.kind], "dimensions": [float(v) for v in r.dims]}
                               for r in pc.regions],
                "primitive_poses": [_pose(r.pose) for r in pc.regions]},
            "weight": 1.0} for pc in goal_set.position]
    ori = [{"link_name": oc.link, "header": {"frame_id": "world"},
            "orientation": dict(zip("xyzw", (float(v) for v in
                                              matrix_to_quaternion(oc.rotation)))),
            "absolute_x_axis_tolerance": float(oc.tolerance[0]),
            "absolute_y_axis_tolerance": float(oc.tolerance[1]),
            "absolute_z_axis_tolerance": float(oc.tolerance[2]),
            "parameterization": 0 if oc.parameterization == "xyz_euler" else 1,
            "weight": 1.0} for oc in goal_set.orientation]
    if goal_set.axes:
        raise ProblemError("export_moveit: axis constraints have no MoveIt message")
    joints = [{"joint_name": ARM_JOINTS[jc.index], "position": float(jc.position),
               "tolerance_above": float(jc.above), "tolerance_below": float(jc.below),
               "weight": 1.0} for jc in goal_set.joints]
    out = {}
    if joints:
        out["joint_constraints"] = joints
    if pos:
        out["position_constraints"] = pos
    if ori:
        out["orientation_constraints"] = ori
    return out


def export_moveit(scene: Scene, goal_q, out_dir: str | Path, index: int = 1, *,
                  goal: str = "joint") -> tuple[Path, Path]:
    """Write ``out_dir/sceneNNNN.yaml`` and ``requestNNNN.yaml`` (NNNN = ``index``, 4 digits).

    ``goal_q`` (7,) is the goal of the request (for example a result's final configuration):
    with ``goal="joint"`` as joint constraints (zero tolerances, Table II); with
    ``goal="pose"`` as the MoveIt pose goal of ``panda_hand`` there (`scenes.pose_goal`: the
    tool-centre point in a 1 cm box, absolute orientation tolerances of 0.05 rad), the request
    most MoveIt users send. Only the Franka is supported (MoveIt's panda_arm group). Returns
    the paths.
    """
    if goal not in ("joint", "pose"):
        raise ProblemError(f"export_moveit: goal must be 'joint' or 'pose'; got {goal!r}")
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
        "goal_constraints": [goal_set_message(_goal_set(q, goal))],
        "allowed_planning_time": 60.0,
        "num_planning_attempts": 1,
    }
    sp, rp = out / f"scene{index:04d}.yaml", out / f"request{index:04d}.yaml"
    _write(sp, msg_scene)
    _write(rp, request)
    return sp, rp


__all__ = ["export_moveit", "goal_set_message"]
