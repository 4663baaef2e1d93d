"""Meshcat drawing of a `Playback` (`ccdrake.viz.playback`): robot, obstacles, the planner's
view of each stage (fixed objects solid, pending wireframe, the leaf objects v^alpha orange),
ghosts, goal markers, and the final path, recorded as a Meshcat animation.

Made to be shown (issue 20): the camera frames the task (the robot's sweep and the obstacles
near it, not the whole floor), Meshcat's grid and axes are hidden, a few faint ghosts, the
growing leaf objects a light translucent orange shown only while they grow; the static page
(`ccdrake.viz.html`) adds the result's name as its title and the stage and alpha as text.

Every robot body's world pose is written into a `MeshcatAnimation` (what `MeshcatVisualizer`
records, done directly so that the robot diagram of `RobotModel.build_diagram` is reused as it
is). Meshcat animates transforms and properties, not geometry, so one mesh is made per (leaf,
alpha) (`ccdrake.geometry.interpolate.interpolated_leaf_object`) and its visibility toggled.
For a car the camera looks straight down; a nonholonomic car plays along its arcs.
"""

from __future__ import annotations

import logging
import re
import time
from dataclasses import dataclass

import numpy as np

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.interpolate import Shaping, interpolated_leaf_object
from ccdrake.viz.playback import PlaybackSettings, make_playback, resample_arcs

log = logging.getLogger(__name__)

ROOT = "/ccdrake"  # every Meshcat path this module writes lives under it

# Colours (r, g, b, a).
ROBOT_GHOST_ALPHA = 0.14
OBSTACLE_RGBA = (0.55, 0.58, 0.62, 1.0)
FIXED_RGBA = (0.25, 0.45, 0.85, 0.55)  # objects of the current environment V_k
PENDING_RGBA = (0.45, 0.45, 0.45, 1.0)  # objects not glued yet (wireframe)
LEAF_RGBA = (1.0, 0.68, 0.3, 0.4)  # the growing leaf objects v^alpha_j: light, see-through
DEFAULT_ROBOT_RGBA = (0.9, 0.9, 0.9, 1.0)


def _rgba(c):
    from pydrake.geometry import Rgba

    return c if isinstance(c, Rgba) else Rgba(*c)


def _clean(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(name)) or "_"


@dataclass(eq=False)
class _RobotGeometry:
    """The robot's geometry of one role, grouped by body (shapes in body frames)."""

    sd: object
    bodies: list  # plant Body objects with geometry
    items: list  # (body index, shape, X_BG RigidTransform, Rgba)


def _robot_geometry(robot, role: str) -> _RobotGeometry:
    from pydrake.geometry import Rgba, Role

    sd = robot.build_diagram(filter_self=False)
    insp = sd.inspector()
    wanted = Role.kIllustration if role == "illustration" else Role.kProximity
    ids = [g for g in insp.GetAllGeometryIds(wanted) if insp.GetFrameId(g) != insp.world_frame_id()]
    if not ids and wanted == Role.kIllustration:
        log.info(
            "the %s robot has no illustration geometry; drawing its collision shapes", robot.name
        )
        wanted = Role.kProximity
        ids = [
            g for g in insp.GetAllGeometryIds(wanted) if insp.GetFrameId(g) != insp.world_frame_id()
        ]
    bodies, index, items = [], {}, []
    default = Rgba(*DEFAULT_ROBOT_RGBA)
    for gid in ids:
        body = sd.plant.GetBodyFromFrameId(insp.GetFrameId(gid))
        key = int(body.index())
        if key not in index:
            index[key] = len(bodies)
            bodies.append(body)
        rgba = default
        if wanted == Role.kIllustration:
            props = insp.GetIllustrationProperties(gid)
            if props is not None and props.HasProperty("phong", "diffuse"):
                rgba = props.GetProperty("phong", "diffuse")
        items.append((index[key], insp.GetShape(gid), insp.GetPoseInFrame(gid), rgba))
    return _RobotGeometry(sd, bodies, items)


def _body_poses(geo: _RobotGeometry, Q: np.ndarray) -> np.ndarray:
    """(F, B, 4, 4) world poses of the geometry-carrying bodies for each configuration."""
    plant, ctx = geo.sd.plant, geo.sd.plant_context
    out = np.empty((Q.shape[0], len(geo.bodies), 4, 4))
    for t in range(Q.shape[0]):
        plant.SetPositions(ctx, Q[t])
        for b, body in enumerate(geo.bodies):
            out[t, b] = plant.EvalBodyPoseInWorld(ctx, body).GetAsMatrix4()
    return out


def _draw_robot(meshcat, geo: _RobotGeometry, prefix: str, alpha: float | None = None) -> list[str]:
    """Set the robot's shapes under ``prefix/<body>/<k>``; returns the body paths."""
    from pydrake.geometry import Rgba

    paths = [f"{prefix}/{_clean(b.name())}" for b in geo.bodies]
    for k, (b, shape, X_BG, rgba) in enumerate(geo.items):
        if alpha is not None:
            rgba = Rgba(rgba.r(), rgba.g(), rgba.b(), alpha)
        p = f"{paths[b]}/{k}"
        meshcat.SetObject(p, shape, rgba)
        meshcat.SetTransform(p, X_BG)
    return paths


def _draw_obstacles(meshcat, scene, role: str) -> np.ndarray:
    """Set the scene's obstacles under ROOT/obstacles; returns points bounding them (k, 3)."""
    from pydrake.math import RigidTransform

    from ccdrake.robots.shapes import drake_shapes

    pts = [np.zeros((1, 3))]
    rgba = _rgba(OBSTACLE_RGBA)
    for ob in scene.obstacles:
        shapes = drake_shapes(ob.shape, ob.id, resolve=scene.resolve)
        base = f"{ROOT}/obstacles/{_clean(ob.id)}"
        if role == "illustration" and shapes.visual is not None:
            meshcat.SetObject(f"{base}/visual", shapes.visual, rgba)
            meshcat.SetTransform(f"{base}/visual", RigidTransform(np.asarray(ob.pose)))
        else:
            for k, piece in enumerate(shapes.pieces):
                meshcat.SetObject(f"{base}/{k}", piece.shape, rgba)
                meshcat.SetTransform(f"{base}/{k}", RigidTransform(ob.pose @ piece.X_OG))
        for piece in shapes.pieces:
            X = ob.pose @ piece.X_OG
            pts.append(piece.points @ X[:3, :3].T + X[:3, 3])
    return np.vstack(pts)


def _draw_convex(meshcat, path: str, obj: ConvexObject, rgba, wireframe: bool = False) -> None:
    meshcat.SetTriangleMesh(
        path,
        np.asfortranarray(obj.vertices.T, dtype=float),
        np.asfortranarray(obj.faces.T, dtype=np.int32),
        _rgba(rgba),
        wireframe=wireframe,
    )


def _draw_triad(meshcat, path: str, X: np.ndarray, length: float = 0.08,
                radius: float = 0.003, alpha: float = 1.0) -> None:
    """A frame marker: red, green, blue cylinders along the x, y, z axes of X (4, 4)."""
    from pydrake.geometry import Cylinder, Rgba
    from pydrake.math import RigidTransform, RotationMatrix

    turns = (RotationMatrix.MakeYRotation(np.pi / 2), RotationMatrix.MakeXRotation(-np.pi / 2),
             RotationMatrix())
    for k, (name, R) in enumerate(zip("xyz", turns)):
        rgba = np.zeros(4)
        rgba[k], rgba[3] = 1.0, alpha
        axis = np.zeros(3)
        axis[k] = length / 2
        meshcat.SetObject(f"{path}/{name}", Cylinder(radius, length), Rgba(*rgba))
        meshcat.SetTransform(f"{path}/{name}",
                             RigidTransform(np.asarray(X)) @ RigidTransform(R, axis))


def _draw_goal_markers(meshcat, scene, robot, pb) -> None:
    """Goal markers: the reference (target) pose as a frame, a goal region's primitives
    (translucent green), and the pose the path ends in (the found final pose) as a fainter
    frame of the same frame (issue 8)."""
    from pydrake.geometry import Box as DBox
    from pydrake.geometry import Cylinder as DCylinder
    from pydrake.geometry import Rgba
    from pydrake.geometry import Sphere as DSphere
    from pydrake.math import RigidTransform

    from ccdrake.goals import region_target
    from ccdrake.scenes.model import GoalRegion

    goal = scene.goal
    target = region_target(goal)
    final_q = np.asarray(pb.q[-1]) if pb.n_frames else None  # the last frame: the path's end
    if target is not None:
        _draw_triad(meshcat, f"{ROOT}/goal/reference", target.pose)
        if final_q is not None:
            _draw_triad(meshcat, f"{ROOT}/goal/found", robot.frame_pose(final_q, target.frame),
                        length=0.06, alpha=0.5)
    if isinstance(goal, GoalRegion):
        for a, gs in enumerate(goal.alternatives):
            for i, pc in enumerate(gs.position):
                for j, r in enumerate(pc.regions):
                    shape = (DBox(*r.dims) if r.kind == "box" else DSphere(r.dims[0])
                             if r.kind == "sphere" else DCylinder(r.dims[1], r.dims[0]))
                    path = f"{ROOT}/goal/region_{a}_{i}_{j}"
                    meshcat.SetObject(path, shape, Rgba(0.1, 0.8, 0.2, 0.35))
                    meshcat.SetTransform(path, RigidTransform(r.pose))


def task_points(robot_points: np.ndarray, obstacle_points: list[np.ndarray],
                margin: float = 0.15) -> np.ndarray:
    """What the camera should frame: every robot point of the animation, and the obstacle
    points within ``margin`` (m) of the box the robot sweeps (the rack it reaches into, not
    the far end of a large table or floor)."""
    R = np.asarray(robot_points, dtype=float).reshape(-1, 3)
    lo, hi = R.min(axis=0) - margin, R.max(axis=0) + margin
    near = [p[np.all((p >= lo) & (p <= hi), axis=1)] for p in obstacle_points if len(p)]
    return np.vstack([R, *near])


def camera_pose(points: np.ndarray, top_down: bool = False, fov_deg: float = 75.0
                ) -> tuple[np.ndarray, np.ndarray]:
    """(camera position, target) in the world that frame ``points``: from above for planar
    scenes (a slight tilt toward -y fixes the camera's up direction), else from the front
    right and a little above; the distance fits the points' bounding sphere in Meshcat's
    default vertical field of view (75 degrees)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    target = 0.5 * (lo + hi)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 0.15)
    view = np.array([0.0, -0.02, 1.0]) if top_down else np.array([1.3, -1.0, 0.75])
    distance = 1.1 * radius / np.sin(np.radians(fov_deg) / 2)
    return target + view / np.linalg.norm(view) * distance, target


def _set_camera(meshcat, points: np.ndarray, top_down: bool = False) -> None:
    """Point Meshcat's camera at ``points`` (`camera_pose`)."""
    eye, target = camera_pose(points, top_down)
    meshcat.SetCameraPose(eye, target)


def _hide_helpers(meshcat) -> None:
    """No grid lines or axes across the picture (Meshcat draws both by default)."""
    for path in ("/Grid", "/Axes"):
        meshcat.SetProperty(path, "visible", False)


class _Visibility:
    """Keyframes of the boolean "visible" property: one key at frame 0, then one per change."""

    def __init__(self, animation) -> None:
        self.animation = animation
        self.state: dict[str, bool] = {}

    def set(self, frame: int, path: str, visible: bool) -> None:
        v = bool(visible)
        if path not in self.state or self.state[path] != v:
            self.animation.SetProperty(frame, path, "visible", v)
            self.state[path] = v

    def finish(self, last_frame: int) -> None:
        """Repeat every value at the last frame: each path's clip must last the whole animation,
        or a looping viewer would restart the shorter clips early and lose sync."""
        for path, visible in self.state.items():
            self.animation.SetProperty(last_frame, path, "visible", visible)


def animate(
    scene,
    path,
    *,
    meshcat=None,
    robot=None,
    stages=None,
    objects=None,
    loop: bool = True,
    duration: float | None = None,
    show_interpolation: bool = True,
    shaping: Shaping | None = None,
    settings: PlaybackSettings | None = None,
):
    """Draw ``scene`` in Meshcat and play ``path`` ((T, n) joint path) as an animation.

    meshcat : a `pydrake.geometry.Meshcat` to draw into (its ``/ccdrake`` subtree is replaced);
        None starts a new one (a local server on a free port).
    robot : a built `RobotModel` of the scene (default: `build_robot(scene)`).
    stages, objects : `Result.stages` and the decomposition V_tot (`decompose_scene(scene)`):
        with both and ``show_interpolation``, the continuation of Algorithm 2 is replayed first
        (see the module docstring). Stages without a path are skipped.
    loop : repeat the animation forever (else play it once and stop on the last frame).
    duration : playing time of the final path, s (default from ``settings.speed``).
    shaping : the shaping function f of eq. (2) the planner used (default ExponentialShaping()).
    settings : `PlaybackSettings`.

    Returns the Meshcat. The laid-out `Playback` is logged at INFO level.
    """
    return animate_playback(scene, path, meshcat=meshcat, robot=robot, stages=stages,
                            objects=objects, loop=loop, duration=duration,
                            show_interpolation=show_interpolation, shaping=shaping,
                            settings=settings)[0]


def animate_playback(scene, path, *, meshcat=None, robot=None, stages=None, objects=None,
                     loop: bool = True, duration: float | None = None,
                     show_interpolation: bool = True, shaping: Shaping | None = None,
                     settings: PlaybackSettings | None = None):
    """`animate`, returning (the Meshcat, the `Playback` it recorded): the static page needs
    the segments' times and labels for its text."""
    from pydrake.geometry import Meshcat, MeshcatAnimation

    from ccdrake.robots import build_robot

    st = settings or PlaybackSettings()
    if not isinstance(st, PlaybackSettings):
        raise SettingsError(f"settings must be a PlaybackSettings; got {type(st).__name__}")
    robot = robot if robot is not None else build_robot(scene)
    if robot.n_dof != scene.n_dof:
        raise ProblemError(
            f"robot has {robot.n_dof} positions but the scene's {scene.robot} needs {scene.n_dof}"
        )
    objects = _checked_objects(objects, stages, show_interpolation)
    arcs = bool(getattr(scene, "nonholonomic", False))
    pb = make_playback(
        path,
        n_dof=robot.n_dof,
        stages=stages,
        n_objects=len(objects) if objects is not None else None,
        duration=duration,
        show_interpolation=show_interpolation,
        settings=st,
        arcs=arcs,
    )
    log.info("%s", pb.summary())
    mc = meshcat if meshcat is not None else Meshcat()
    mc.Delete(ROOT)
    _hide_helpers(mc)

    # Static geometry.
    geo = _robot_geometry(robot, st.role)
    body_paths = _draw_robot(mc, geo, f"{ROOT}/robot")
    obstacle_pts = [_draw_obstacles(mc, scene, st.role)]
    _draw_goal_markers(mc, scene, robot, pb)  # issue 8: reference pose, region, found pose
    stage_segs = [s for s in pb.segments if s.kind == "stage"]
    n_ghosts = st.ghosts if stage_segs else 0
    ghost_paths = [
        _draw_robot(mc, geo, f"{ROOT}/ghosts/{g}", alpha=ROBOT_GHOST_ALPHA) for g in range(n_ghosts)
    ]
    trace = _draw_trace(mc, scene, path) if arcs else None
    use_objects = objects is not None and bool(stage_segs)
    interp_paths = _draw_objects(mc, objects, stage_segs, shaping, st) if use_objects else {}

    anim = MeshcatAnimation(pb.fps)
    robot_pts = _animate_bodies(anim, geo, pb, body_paths, ghost_paths, stage_segs)
    _animate_visibility(mc, anim, pb, objects if use_objects else None, interp_paths, trace,
                        n_ghosts, hide_obstacles=objects is not None)
    anim.set_autoplay(True)
    if loop:
        anim.set_loop_mode(MeshcatAnimation.LoopMode.kLoopRepeat)
        anim.set_repetitions(1_000_000)
    else:
        anim.set_loop_mode(MeshcatAnimation.LoopMode.kLoopOnce)
        anim.set_repetitions(1)
        anim.set_clamp_when_finished(True)
    top_down = scene.robot == "car"
    # A planar car: frame the whole maze; an arm: the task (its sweep and what it reaches).
    pts = (np.vstack([robot_pts, *obstacle_pts]) if top_down
           else task_points(robot_pts, obstacle_pts))
    _set_camera(mc, pts, top_down=top_down)
    mc.SetAnimation(anim)
    return mc, pb


def _checked_objects(objects, stages, show_interpolation: bool):
    """The decomposition as a list when the continuation is to be replayed with it, else None."""
    if not (show_interpolation and stages):
        return None
    if objects is None:
        log.info("no decomposition given: the continuation plays without its objects")
        return None
    objects = list(objects)
    bad = [i for i, o in enumerate(objects) if not isinstance(o, ConvexObject)]
    if bad:
        raise ProblemError(
            f"objects must be ConvexObjects (the decomposition); item {bad[0]} is "
            f"{type(objects[bad[0]]).__name__}"
        )
    return objects


def _draw_trace(mc, scene, path) -> str:
    """The car's final path as a line on the floor, along its arcs; returns its Meshcat path."""
    from pydrake.geometry import Rgba

    P = np.asarray(path, dtype=float)
    pts = resample_arcs(P, max(2, 20 * P.shape[0]))
    z = -0.5 * float(scene.car_size[2]) + 1e-3
    trace = f"{ROOT}/trace"
    mc.SetLine(trace, np.asfortranarray(np.column_stack([pts[:, :2], np.full(len(pts), z)]).T),
               2.0, Rgba(0.9, 0.2, 0.2, 1.0))
    return trace


def _draw_objects(mc, objects, stage_segs, shaping, st) -> dict[tuple[int, int, float], str | None]:
    """Every convex object twice (fixed, and pending as wireframe) and every interpolated leaf
    object the stages show (eq. 2 at their alphas); returns (parent, leaf, alpha) -> path (None
    where the interpolated object is empty)."""
    for i, obj in enumerate(objects):
        _draw_convex(mc, f"{ROOT}/pieces/{i}", obj, FIXED_RGBA)
        _draw_convex(mc, f"{ROOT}/pending/{i}", obj, PENDING_RGBA, wireframe=True)
    t0 = time.perf_counter()
    interp_paths: dict[tuple[int, int, float], str | None] = {}
    for seg in stage_segs:
        for (parent, leaf), a in zip(seg.interpolated, seg.alphas):
            key = (parent, leaf, round(a, 9))
            if key in interp_paths:
                continue
            mesh = interpolated_leaf_object(objects[parent], objects[leaf], min(max(a, 0.0), 1.0),
                                            shaping=shaping, n_rays=st.n_rays, tol=st.ray_tol)
            p = None
            if mesh is not None:
                p = f"{ROOT}/interp/{len(interp_paths)}"
                _draw_convex(mc, p, mesh, LEAF_RGBA)
            interp_paths[key] = p
    log.info("%d interpolated leaf objects in %.2f s", len(interp_paths), time.perf_counter() - t0)
    return interp_paths


def _animate_bodies(anim, geo, pb, body_paths, ghost_paths, stage_segs) -> np.ndarray:
    """Every body's pose at every frame, and the ghosts of each stage; returns the body
    origins (for the camera)."""
    from pydrake.math import RigidTransform

    poses = _body_poses(geo, pb.q)
    for f in range(pb.n_frames):
        for b, bp in enumerate(body_paths):
            anim.SetTransform(f, bp, RigidTransform(poses[f, b]))
    # Ghosts: fixed during each stage (keys at its first and last frame), hidden on the path;
    # their last pose is repeated at the last frame so that their clips span the animation.
    last = pb.n_frames - 1
    for seg in stage_segs if ghost_paths else ():
        gp = _body_poses(geo, seg.ghosts)
        end = last if seg is stage_segs[-1] else seg.first + seg.n_frames - 1
        for g, paths in enumerate(ghost_paths):
            for b, bp in enumerate(paths):
                X = RigidTransform(gp[g, b])
                anim.SetTransform(seg.first, bp, X)
                anim.SetTransform(end, bp, X)
    return poses[:, :, :3, 3].reshape(-1, 3)


def _animate_visibility(mc, anim, pb, objects, interp_paths, trace, n_ghosts,
                        hide_obstacles: bool) -> None:
    """What is visible in each segment: during a stage its fixed, pending and interpolated
    objects and the ghosts (the obstacles hidden when objects replace them); on the final path
    the obstacles and the trace. The first segment's state is also the still scene."""
    vis = _Visibility(anim)
    first_state: dict[str, bool] = {}
    for seg in pb.segments:
        on_stage = seg.kind == "stage"
        state = {f"{ROOT}/obstacles": not (on_stage and hide_obstacles)}
        if trace is not None:
            state[trace] = not on_stage
        for g in range(n_ghosts):
            state[f"{ROOT}/ghosts/{g}"] = on_stage
        if objects is not None:
            fixed, pending = set(seg.fixed), set(seg.pending)
            for i in range(len(objects)):
                state[f"{ROOT}/pieces/{i}"] = on_stage and i in fixed
                state[f"{ROOT}/pending/{i}"] = on_stage and i in pending
            current = ({(p, q, round(a, 9)) for (p, q), a in zip(seg.interpolated, seg.alphas)}
                       if on_stage else set())
            for key, p in interp_paths.items():
                if p is not None:
                    state[p] = key in current
        for p, v in state.items():
            vis.set(seg.first, p, v)
            first_state.setdefault(p, v)
    vis.finish(pb.n_frames - 1)
    for p, v in first_state.items():  # the still scene before playback starts
        mc.SetProperty(p, "visible", v)
