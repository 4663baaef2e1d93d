"""Built-in generator ``dish-rack``: the paper's Section V.A task (placing a dish in a drying rack).

Seeds 0..59 are the benchmark set: 20 racks x 3 dishes, ``seed = 3 * rack + dish``.

* **Racks** (`RackLayout`, drawn per rack from its own ``numpy.random.Generator``): two rows of
  thin tines standing on a base, the slot between two neighbouring tines of both rows holding
  the dish upright. They vary in tine count (4-7 per row), tine thickness (3-8 mm), tine shape
  (cylinders or square bars, each in a small socket box), tine height, lean (0-3 degrees), rack
  yaw and place, and base (a plate, two rails, or wires). Every fifth rack (``rack % 5 == 4``) has each tine row as ONE
  non-convex comb mesh (a bar with teeth, `dish_meshes.comb_mesh`) that goes through CoACD.
  The slot pitch leaves 2-6 mm of play on each side of the dish at its reference pose
  (``play`` drawn per seed).
* **Dishes** (``seed % 3``): 0 a round plate (cylinder), 1 a square plate (box), 2 a deep
  (soup) plate as a non-convex mesh (`dish_meshes.deep_plate_mesh`, decomposed by CoACD). The
  dish is the scene's attached object on ``panda_hand``, the fingers pinching its rim (their
  opening is half the rim's thickness; the fingers are touch links).
* **Start**: the dish held flat (its plane horizontal) above the rack, a little towards the
  robot and to one side, collision-free.
* **Goal** (`GoalRegion`): the dish centre within ``position_tolerance`` (2 cm) of the slot
  centre and its plane within ``angle_tolerance`` (5 degrees) of vertical, checked by the
  validator (`ccdrake.goals`); the final configuration is free. Its ``target`` is the paper's
  reference pose (hand pose with the dish centred in the slot, plane along the slot), a cost
  weighted in position and orientation; the scene's ``planner`` block adds the Cartesian path
  length of the held dish (at the grasp point, ``panda_hand_tcp``). ``goal="pose"``
  (``--param goal=pose``) replaces it by a MoveIt pose goal on ``panda_hand`` at the reference
  pose (the tool-centre point in a 1 cm box, absolute orientation tolerances of 0.05 rad;
  issue 17), ``goal="joint"`` by the reference configuration as a joint goal.

Meshes are written to the ccdrake cache by `dish_meshes.cached_obj` (deterministic from the
parameters, atomic); nothing downloads. The reference configuration (IK, tracked from the start)
is available as `reference_configuration`; the straight joint-space line to it drives the dish
through the tines (a test checks every seed).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.scenes.ik import track_hand_ik
from ccdrake.scenes.model import (
    AttachedObject,
    AxisConstraint,
    Box,
    Cylinder,
    GoalRegion,
    GoalSet,
    MeshShape,
    Obstacle,
    PoseGoal,
    PositionConstraint,
    RegionPrimitive,
    Scene,
)
from ccdrake.scenes.registry import register_generator
from ccdrake.scenes.tool_extraction import FINGERS, HAND, NOMINAL_Q
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)

NAME = "dish-rack"
N_RACKS = 20
DISHES = ("round_plate", "square_plate", "deep_plate")
#: panda_hand origin to the fingertip centre (panda_hand_tcp), m.
TCP_OFFSET = 0.1034
#: Height of the socket each primitive tine stands in, m (below the dish's lowest point).
SOCKET_HEIGHT = 0.005


@dataclass(frozen=True)
class DishRackParams:
    """Everything the dish-rack seeds draw from. Metres and radians; pairs are uniform ranges.

    plate_radius, plate_thickness : the round plate (default 0.11, 0.014).
    square_side, square_thickness : the square plate (default 0.19, 0.014).
    deep_radius, deep_depth, deep_wall, deep_rim, deep_bottom : the deep plate's outer radius,
        depth, material thickness, flat rim width and flat bottom radius (default 0.10, 0.035,
        0.006, 0.02, 0.055).
    grip_depth : how far the fingertips (TCP) reach in from the rim (default 0.012).
    play : free gap on each side of the dish at its reference pose (default (0.002, 0.006)).
    tine_thickness : tine diameter or bar side (default (0.003, 0.008)).
    tine_count : tines per row, inclusive (default (4, 7)).
    tine_height : tine height as a fraction of the dish's half height (default (0.55, 0.9)).
    row_spread : tine rows at +-this fraction of the dish's half width (default (0.45, 0.7)).
    lean : tine lean about the rows' axis (default (0.0, 3 degrees)).
    yaw : rack rotation about world z (default (-0.35, 0.35)).
    rack_x, rack_y : rack centre on the table (default (0.50, 0.60), (-0.12, 0.12)).
    lift : gap under the dish at the reference pose (default (0.01, 0.02)).
    start_back, start_side, start_up : start dish centre relative to the slot centre: towards
        the robot, sideways (either way), and height of the dish's lowest point above the tine
        tops (default (0.0, 0.08), (0.0, 0.10), (0.05, 0.12)).
    mesh_every : racks with ``rack % mesh_every == mesh_every - 1`` use comb meshes (default 5).
    position_tolerance : placement: dish centre to slot centre (default 0.02).
    angle_tolerance : placement: dish plane to vertical (default 5 degrees).
    reference_position_weight, reference_orientation_weight : the reference-pose cost, 1/m^2 and
        1/rad^2 (default 100, 10).
    path_length_weight : the Cartesian path-length term of the held dish (default 10).
    safe_distance : the scene's d_hat; below the smallest play (default 0.001).
    max_redraws : draws tried per seed before giving up (default 20).
    """

    plate_radius: float = 0.11
    plate_thickness: float = 0.014
    square_side: float = 0.19
    square_thickness: float = 0.014
    deep_radius: float = 0.10
    deep_depth: float = 0.035
    deep_wall: float = 0.006
    deep_rim: float = 0.02
    deep_bottom: float = 0.055
    grip_depth: float = 0.012
    play: tuple[float, float] = (0.002, 0.006)
    tine_thickness: tuple[float, float] = (0.003, 0.008)
    tine_count: tuple[int, int] = (4, 7)
    tine_height: tuple[float, float] = (0.55, 0.9)
    row_spread: tuple[float, float] = (0.45, 0.7)
    lean: tuple[float, float] = (0.0, math.radians(3.0))
    yaw: tuple[float, float] = (-0.35, 0.35)
    rack_x: tuple[float, float] = (0.50, 0.60)
    rack_y: tuple[float, float] = (-0.12, 0.12)
    lift: tuple[float, float] = (0.01, 0.02)
    start_back: tuple[float, float] = (0.0, 0.08)
    start_side: tuple[float, float] = (0.0, 0.10)
    start_up: tuple[float, float] = (0.05, 0.12)
    mesh_every: int = 5
    position_tolerance: float = 0.02
    angle_tolerance: float = math.radians(5.0)
    reference_position_weight: float = 100.0
    reference_orientation_weight: float = 10.0
    path_length_weight: float = 10.0
    safe_distance: float = 0.001
    max_redraws: int = 20

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, tuple):
                if len(v) != 2 or not all(math.isfinite(float(x)) for x in v) or v[0] > v[1]:
                    raise SettingsError(f"DishRackParams.{f.name} must be a (low, high) pair; "
                                        f"got {v!r}")
            elif isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise SettingsError(f"DishRackParams.{f.name} must be a number; got {v!r}")
        if not 0 <= self.safe_distance < self.play[0]:
            raise SettingsError("DishRackParams.safe_distance must be >= 0 and below the smallest "
                                f"play ({self.play[0]} m); got {self.safe_distance!r}")
        if self.tine_count[0] < 2:
            raise SettingsError(f"DishRackParams.tine_count must start at >= 2; got "
                                f"{self.tine_count!r}")


@dataclass(frozen=True)
class RackLayout:
    """One seed's draw (units as in `DishRackParams`)."""

    seed: int
    rack: int
    dish: str
    attempt: int
    play: float
    tine_thickness: float
    tine_count: int
    tine_shape: str  # "cylinder", "bar" or "comb" (mesh)
    tine_height: float  # fraction
    row_spread: float  # fraction
    lean: float
    yaw: float
    rack_x: float
    rack_y: float
    base: str  # "plate", "rails", "wires"
    lift: float
    slot: int  # slot index (between tine slot and slot + 1)
    start_back: float
    start_side: float
    start_up: float


def sample_layout(seed: int, attempt: int = 0, params: DishRackParams | None = None
                  ) -> RackLayout:
    """The layout of ``seed`` (its ``attempt``-th redraw of the start): the rack's own stream
    (shared by the three dishes of a rack) plus the seed's stream for play and start."""
    p = params or DishRackParams()
    rack, dish = divmod(int(seed), 3)
    rr = np.random.default_rng([rack, 11])
    count = int(rr.integers(p.tine_count[0], p.tine_count[1] + 1))
    mesh = p.mesh_every > 0 and rack % p.mesh_every == p.mesh_every - 1
    shape = "comb" if mesh else ("cylinder" if rr.uniform() < 0.5 else "bar")
    u = {k: float(rr.uniform(*getattr(p, k))) for k in
         ("tine_thickness", "tine_height", "row_spread", "lean", "yaw", "rack_x", "rack_y")}
    base = ("plate", "rails", "wires")[int(rr.integers(0, 3))]
    slot = int(rr.integers(max(0, count // 2 - 1), max(1, count // 2)))
    sr = np.random.default_rng([int(seed), int(attempt), 13])
    side = float(sr.uniform(*p.start_side)) * (1.0 if sr.uniform() < 0.5 else -1.0)
    return RackLayout(seed=int(seed), rack=rack, dish=DISHES[dish], attempt=int(attempt),
                      play=float(sr.uniform(*p.play)), tine_count=count, tine_shape=shape,
                      base=base, slot=min(slot, count - 2), lift=float(sr.uniform(*p.lift)),
                      start_back=float(sr.uniform(*p.start_back)), start_side=side,
                      start_up=float(sr.uniform(*p.start_up)), **u)


# ---------------------------------------------------------------------------- the dish
@dataclass(frozen=True)
class DishGeometry:
    """The dish in its own frame O (normal O-z): shape, half width (rim radius), thickness along
    the normal, centre (bounding-box centre, O frame), grasp height (O-z of the rim pinched)
    and the finger opening pinching it."""

    shape: object
    half_width: float
    thickness: float
    centre: np.ndarray
    grip_z: float
    finger_opening: float


def dish_geometry(kind: str, p: DishRackParams) -> DishGeometry:
    if kind == "round_plate":
        t = p.plate_thickness
        return DishGeometry(Cylinder(p.plate_radius, t), p.plate_radius, t, np.zeros(3), 0.0,
                            t / 2)
    if kind == "square_plate":
        t = p.square_thickness
        return DishGeometry(Box((p.square_side, p.square_side, t)), p.square_side / 2, t,
                            np.zeros(3), 0.0, t / 2)
    if kind == "deep_plate":
        from ccdrake.scenes.dish_meshes import cached_obj, deep_plate_mesh

        V, F = deep_plate_mesh(p.deep_radius, p.deep_depth, p.deep_wall, p.deep_rim,
                               p.deep_bottom, segments=32)
        path = cached_obj(V, F, "deep_plate")
        return DishGeometry(MeshShape(str(path)), p.deep_radius, p.deep_depth,
                            np.array([0.0, 0.0, p.deep_depth / 2]), p.deep_depth - p.deep_wall / 2,
                            p.deep_wall / 2)
    raise ProblemError(f"unknown dish kind {kind!r}; expected one of {DISHES}")


#: O axes in the hand frame H: O-x = H-x, O-y = -H-z (the rim at +O-y faces the palm),
#: O-z = H-y (the fingers close along the dish normal).
R_HO = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def hand_from_dish(geo: DishGeometry, p: DishRackParams) -> np.ndarray:
    """X_HO: the dish frame in the hand frame, the fingertips ``grip_depth`` inside the rim."""
    X = np.eye(4)
    X[:3, :3] = R_HO
    # The hand origin in O: (0, half_width - grip_depth + TCP_OFFSET, grip_z).
    p_OH = np.array([0.0, geo.half_width - p.grip_depth + TCP_OFFSET, geo.grip_z])
    X[:3, 3] = -R_HO @ p_OH
    return X


# ---------------------------------------------------------------------------- the rack
def _frame(R: np.ndarray, t) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = t
    return X


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass(frozen=True)
class RackGeometry:
    """Obstacles plus the frames the scene needs: X_WK (rack frame: origin on the table under the
    rack centre, K-x the stacking direction, K-z up), the slot centre (world), the slot's dish
    normal and up directions (world), the tine tops' height (world z)."""

    obstacles: tuple[Obstacle, ...]
    X_WK: np.ndarray
    slot_centre: np.ndarray
    slot_normal: np.ndarray
    slot_up: np.ndarray
    tine_top: float


def rack_geometry(lay: RackLayout, geo: DishGeometry, p: DishRackParams) -> RackGeometry:
    e = 0.001  # touching objects overlap this much (a connected intersection graph)
    w, n = lay.tine_thickness, lay.tine_count
    beta = lay.lean
    pitch = (geo.thickness + w + 2 * lay.play) / math.cos(beta)  # horizontal spacing
    half_h = geo.half_width  # the dish's half height when upright (radius or half side)
    y_row = lay.row_spread * half_h
    # Tine height above the base top: a fraction of the height of the fingertips (which sit
    # grip_depth inside the rim) less 15 mm, so fingers and hand pass over the tines.
    H = lay.tine_height * (lay.lift + 2 * half_h - p.grip_depth - 0.015)
    L = (n - 1) * pitch + 0.06  # base length along K-x
    Wd = 2 * y_row + 0.05
    X_WK = _frame(_rz(math.pi / 2 + lay.yaw), (lay.rack_x, lay.rack_y, 0.0))
    obs: list[Obstacle] = []

    def box(oid, size, centre, R=None):
        R = np.eye(3) if R is None else R
        obs.append(Obstacle(oid, Box(tuple(float(v) for v in size)),
                            X_WK @ _frame(R, centre)))

    if lay.base == "plate":
        zb = 0.012
        box("base", (L, Wd, zb), (0.0, 0.0, zb / 2))
    elif lay.base == "rails":
        zb = 0.015
        for k, y in enumerate((-y_row, y_row)):
            box(f"rail_{k}", (L, 0.02, zb), (0.0, y, zb / 2))
        for k, x in enumerate((-L / 2 + 0.01, L / 2 - 0.01)):
            box(f"crossbar_{k}", (0.02, Wd, 0.008), (x, 0.0, zb - 0.004 + e))
    else:  # wires lying on the table (tines on the outer two), two cross wires on them
        r = 0.004
        zb = 2 * r
        for k, y in enumerate((-y_row, 0.0, y_row)):
            obs.append(Obstacle(f"wire_{k}", Cylinder(r, L), X_WK @ _frame(_ry(math.pi / 2),
                                                                        (0.0, y, r))))
        R_y = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # axis along K-y
        for k, x in enumerate((-L / 2 + 0.01, L / 2 - 0.01)):
            obs.append(Obstacle(f"crosswire_{k}", Cylinder(r, Wd),
                                X_WK @ _frame(R_y, (x, 0.0, 3 * r - e))))
    xs = (np.arange(n) - (n - 1) / 2) * pitch
    shear = math.tan(beta)
    if lay.tine_shape == "comb":
        from ccdrake.scenes.dish_meshes import cached_obj, comb_mesh

        V, F = comb_mesh(n, pitch, w, H + e, 0.005, w, shear)
        path = cached_obj(V, F, "comb")
        for k, y in enumerate((-y_row, y_row)):
            obs.append(Obstacle(f"comb_{k}", MeshShape(str(path)),
                                X_WK @ _frame(np.eye(3), (0.0, y, zb - e))))
    else:
        R_t = _ry(beta)  # lean towards +K-x
        for k, y in enumerate((-y_row, y_row)):
            for i, x in enumerate(xs):
                # A socket under every tine: the tine's parent in the intersection graph, so
                # Algorithm 1 grows each tine from its small socket, not from the whole base.
                box(f"socket_{k}_{i}", (w + 0.006, w + 0.006, SOCKET_HEIGHT + e),
                    (x, y, zb - e + (SOCKET_HEIGHT + e) / 2))
                # The tine starts inside its socket (touching it, not the base: a tree).
                z0, h = zb + SOCKET_HEIGHT / 2, H - SOCKET_HEIGHT / 2
                c = (x + math.sin(beta) * h / 2, y, z0 + math.cos(beta) * h / 2)
                if lay.tine_shape == "cylinder":
                    obs.append(Obstacle(f"tine_{k}_{i}", Cylinder(w / 2, h),
                                        X_WK @ _frame(R_t, c)))
                else:
                    box(f"tine_{k}_{i}", (w, w, h), c, R_t)
    # Slot between tines slot and slot + 1; the dish centre at its height, on the leaning
    # mid-plane.
    z_c = zb + lay.lift + half_h
    z_foot = zb - e if lay.tine_shape == "comb" else zb + SOCKET_HEIGHT / 2  # tine axes here
    x_mid = 0.5 * (xs[lay.slot] + xs[lay.slot + 1]) + shear * (z_c - z_foot)
    R_WK = X_WK[:3, :3]
    centre = X_WK[:3, 3] + R_WK @ np.array([x_mid, 0.0, z_c])
    normal = R_WK @ (_ry(beta) @ np.array([1.0, 0.0, 0.0]))
    up = R_WK @ (_ry(beta) @ np.array([0.0, 0.0, 1.0]))
    table = Obstacle("table", Box((0.8, 1.2, 0.04)), _frame(np.eye(3), (0.6, 0.0, -0.02 + e)))
    return RackGeometry((table, *obs), X_WK, centre, normal, up,
                        float(zb + math.cos(beta) * H))


# ---------------------------------------------------------------------------- poses
def _nominal_hand_x() -> np.ndarray:
    from ccdrake.scenes.ik import HAND as _H
    from ccdrake.scenes.ik import _ik_plant

    plant = _ik_plant()
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, np.asarray(NOMINAL_Q))
    return plant.GetFrameByName(_H).CalcPoseInWorld(ctx).rotation().matrix()[:, 0]


def reference_dish_pose(rg: RackGeometry, geo: DishGeometry) -> np.ndarray:
    """X_WO at the reference: the dish centre at the slot centre, its normal along the slot's
    (the sign that keeps the hand's x axis near its direction at `NOMINAL_Q`, away from the
    wrist's joint limit), its rim (O-y) up."""
    oy = rg.slot_up
    oz = rg.slot_normal
    if float(np.cross(oy, oz) @ _nominal_hand_x()) < 0:
        oz = -oz
    ox = np.cross(oy, oz)
    R = np.column_stack([ox, oy, oz])
    return _frame(R, rg.slot_centre - R @ geo.centre)


def start_dish_pose(lay: RackLayout, rg: RackGeometry, geo: DishGeometry,
                    flip: bool = False) -> np.ndarray:
    """X_WO at the start: flat (normal up), the hand pointing sideways (across the line from the
    robot base to the rack; towards the base's side unless ``flip``), the dish ``start_back``
    towards the robot and ``start_side`` beside the slot centre, its lowest point ``start_up``
    above the tine tops."""
    c = rg.slot_centre
    d = np.array([c[0], c[1], 0.0])
    d /= np.linalg.norm(d)  # horizontal, from the robot base towards the rack
    side = np.cross([0.0, 0.0, 1.0], d)
    point = side if float(c @ side) > 0 else -side
    if flip:
        point = -point
    oz = np.array([0.0, 0.0, 1.0])
    oy = -point  # H-z = -O-y: the hand points along ``point``
    ox = np.cross(oy, oz)
    R = np.column_stack([ox, oy, oz])
    low = rg.tine_top + lay.start_up  # the dish's lowest point
    centre = c - lay.start_back * d + lay.start_side * side
    centre[2] = low + geo.thickness / 2
    return _frame(R, centre - R @ geo.centre)


def _goal(lay: RackLayout, rg: RackGeometry, geo: DishGeometry, X_HO: np.ndarray,
          X_WH_ref: np.ndarray, p: DishRackParams) -> GoalRegion:
    centre_H = X_HO[:3, :3] @ geo.centre + X_HO[:3, 3]  # the dish centre, hand frame
    sphere = RegionPrimitive("sphere", (p.position_tolerance,), _frame(np.eye(3), rg.slot_centre))
    placed = GoalSet(
        position=(PositionConstraint(HAND, (sphere,), centre_H),),
        axes=(AxisConstraint(HAND, X_HO[:3, 2], np.array([0.0, 0.0, 1.0]), p.angle_tolerance),),
        name="dish placed: centre within the position tolerance of the slot centre, plane "
             "within the angle tolerance of vertical",
    )
    target = PoseGoal(X_WH_ref, frame=HAND, position_weight=p.reference_position_weight,
                      orientation_weight=p.reference_orientation_weight)
    return GoalRegion((placed,), target=target, position_weight=0.0, orientation_weight=0.0,
                      name="dish-rack placement")


#: Goal kinds of `dish_rack_scene`: the paper's placement region with its reference-pose cost;
#: a MoveIt-style pose goal on panda_hand at the reference pose (issue 17: the tool-centre point
#: in a 1 cm box, absolute orientation tolerances of 0.05 rad); the reference configuration
#: (IK tracked from the start) as a joint goal.
GOAL_KINDS = ("placement", "pose", "joint")


def _scene(lay: RackLayout, p: DishRackParams, start, goal: str = "placement") -> Scene:
    geo = dish_geometry(lay.dish, p)
    rg = rack_geometry(lay, geo, p)
    X_HO = hand_from_dish(geo, p)
    X_WH_ref = reference_dish_pose(rg, geo) @ np.linalg.inv(X_HO)
    planner = {"path_length_weight": p.path_length_weight, "path_length_frame": "panda_hand_tcp",
               "decomposition": {"max_convex_hull": 10}}
    if goal == "pose":
        from ccdrake.scenes.pose_goal import pose_goal_region

        region = pose_goal_region(X_WH_ref, link=HAND, offset=(0.0, 0.0, TCP_OFFSET),
                                  name="dish-rack pose goal (MoveIt style)")
    elif goal == "joint":
        region = _reference_q(X_WH_ref, start)
    else:
        region = _goal(lay, rg, geo, X_HO, X_WH_ref, p)
    return Scene(
        robot="franka", start=np.asarray(start, dtype=float),
        goal=region, obstacles=rg.obstacles,
        attached=AttachedObject(lay.dish, geo.shape, HAND, X_HO, touch_links=FINGERS),
        safe_distance=p.safe_distance, finger_opening=geo.finger_opening, planner=planner,
        name=NAME, source=f"generator:{NAME}", seed=lay.seed,
    )


@lru_cache(maxsize=128)
def _draw(seed: int, params: DishRackParams):
    """(layout, start) of ``seed``: the first attempt whose start validates."""
    from ccdrake.validation import check_state

    why = []
    for attempt in range(int(params.max_redraws)):
        lay = sample_layout(seed, attempt, params)
        geo = dish_geometry(lay.dish, params)
        rg = rack_geometry(lay, geo, params)
        start = None
        for flip in (False, True):
            X_WH = start_dish_pose(lay, rg, geo, flip) @ np.linalg.inv(hand_from_dish(geo, params))
            try:
                start = track_hand_ik(X_WH, NOMINAL_Q, what=f"start of {NAME} seed {seed}")
                break
            except ProblemError as exc:
                why.append(f"attempt {attempt}{' flipped' if flip else ''}: {exc}")
        if start is None:
            continue
        scene = _scene(lay, params, start)
        chk = check_state(scene, start)
        if not chk.valid:
            why.append(f"attempt {attempt}: start {chk.summary()}")
            continue
        return lay, tuple(float(v) for v in start)
    raise ProblemError(f"generator {NAME!r}: no valid start for seed {seed} in "
                       f"{params.max_redraws} draws: " + " | ".join(why[-3:]))


def dish_rack_scene(seed: int | None = 0, params: DishRackParams | None = None,
                    goal: str = "placement") -> Scene:
    """The dish-rack scene of ``seed`` (None means 0); see the module docstring. ``goal`` is
    one of `GOAL_KINDS`: "placement" (default, the paper's region), "pose" (a MoveIt pose
    goal at the reference pose) or "joint" (the reference configuration)."""
    if goal not in GOAL_KINDS:
        raise ProblemError(f"generator {NAME!r}: parameter goal must be one of {GOAL_KINDS}; "
                           f"got {goal!r}")
    if seed is None:
        seed = 0
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ProblemError(f"generator {NAME!r}: seed must be a non-negative integer or None; "
                           f"got {seed!r}")
    p = params or DishRackParams()
    if not isinstance(p, DishRackParams):
        raise ProblemError(f"params must be a DishRackParams or None; got {type(p).__name__}")
    lay, start = _draw(int(seed), p)
    return _scene(lay, p, start, goal)


def layout_of(seed: int, params: DishRackParams | None = None) -> RackLayout:
    """The layout `dish_rack_scene` used for ``seed`` (after any redraws)."""
    return _draw(int(seed), params or DishRackParams())[0]


def _reference_q(X_WH_ref, start) -> np.ndarray:
    try:
        return track_hand_ik(X_WH_ref, start, what="dish-rack reference pose")
    except ProblemError:
        return track_hand_ik(X_WH_ref, NOMINAL_Q, what="dish-rack reference pose")


def reference_configuration(scene: Scene, params: DishRackParams | None = None) -> np.ndarray:
    """Joint positions (7,) at the reference pose, by IK tracked from the scene's start (or,
    when that branch runs into a joint limit, from `NOMINAL_Q`)."""
    if not isinstance(scene.goal, GoalRegion) or scene.goal.target is None:
        raise ProblemError("reference_configuration needs a dish-rack scene (a GoalRegion with a "
                           "target pose)")
    return _reference_q(scene.goal.target.pose, scene.start)


def generate(seed: int | None = None, goal: str = "placement") -> Scene:
    """Registry entry point: ``load("dish-rack", seed=k)``; ``--param goal=pose`` gives the
    MoveIt-style pose goal, ``goal=joint`` the reference configuration (`GOAL_KINDS`)."""
    return dish_rack_scene(seed, goal=goal)


register_generator(NAME, generate)

__all__ = ["DISHES", "GOAL_KINDS", "NAME", "N_RACKS", "DishGeometry", "DishRackParams", "RackGeometry",
           "RackLayout", "dish_geometry", "dish_rack_scene", "generate", "hand_from_dish",
           "layout_of", "rack_geometry", "reference_configuration", "reference_dish_pose",
           "sample_layout", "start_dish_pose"]
