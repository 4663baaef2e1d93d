"""Built-in generator ``tool-extraction-hard``: long tools in millimetre slots, several leaf sets.

The hard end of the paper's Section V.B task, modelled on problems built outside this project
(a Panda holding a 0.30-0.40 m bar as an attached object in a slot with 1-2 mm above and below
it, a back wall and a post, goal: the ready pose), where the planner used to spend 20-50x the
time of the easy ``tool-extraction`` scenes. Seeds 0..29 are the benchmark set.

Two layouts, chosen per seed (`HardExtractionParams.vertical_every`):

* **horizontal slot** (most seeds): the bar lies flat, pointing sideways (world +-y) into a slot
  between a ``lower`` block standing on the table and a thin ``upper`` plate cantilevered from
  a ``back_wall`` that stands on the lower block; two ``post``s stand on the table beside the
  slot's mouth. The intersection graph is the tree table - lower - back_wall - upper, table -
  posts, so Algorithm 1 keeps ``lower`` in V_init and glues two leaf sets: {table, back_wall},
  then {upper, post_0, post_1}. The upper plate therefore grows from the back wall over the
  bar, from the deep end of the slot to its mouth.
* **vertical slot**: the bar hangs down between two dividers standing on a base plate (as in
  ``tool-extraction``, with much less play and a longer bar), two side slots, a ``lid`` lying
  on the two dividers of one side slot (a cycle: base - divider_2 - lid - divider_3, which
  Algorithm 1 keeps in V_init with the base), and a ``post`` on the table: leaf sets {table},
  then {divider_0, divider_1, post}.

The start holds the bar centred in its slot, ``insertion`` deep; the goal is the Panda's ready
pose (`NOMINAL_Q`), so the path must draw the bar straight out over 0.15-0.3 m of millimetre
clearance before it may turn. The straight line in joint space drags the bar through the slot's
walls (a test checks every seed). Each seed draws its layout from its own
``numpy.random.Generator``; a draw whose start or goal the validator rejects (a rare unlucky
reach) is redrawn from the next stream, so seeds stay deterministic.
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
from ccdrake.scenes.model import AttachedObject, Box, Obstacle, Scene
from ccdrake.scenes.registry import register_generator
from ccdrake.scenes.tool_extraction import FINGERS, HAND, NOMINAL_Q
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)

NAME = "tool-extraction-hard"

#: Hand orientation in the slot frame S for each layout (columns: hand x, y, z in S).
#: Horizontal: hand z along S-x (into the slot), hand x up (the bar's thin side vertical).
R_SH_HORIZONTAL = np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])
#: Vertical: hand z straight down, hand x across the slot (as in ``tool-extraction``).
R_SH_VERTICAL = np.diag([1.0, -1.0, -1.0])

_RANGES = ("tool_length", "clearance_per_side", "insertion_fraction", "plate_thickness",
           "slot_height", "hand_y", "rack_x", "rack_yaw", "post_offset")


@dataclass(frozen=True)
class HardExtractionParams:
    """Ranges the hard seeds draw from. Metres and radians; ``(low, high)`` pairs are uniform.

    tool_length : the bar's length (default (0.30, 0.45)).
    tool_thickness : the bar's thin side, across the slot (default 0.010).
    finger_opening : each finger; the bar's width between the pads is twice this (default 0.012).
    grip_offset : hand-frame z of the bar's near end (default 0.09).
    clearance_per_side : free gap on each side of the centred bar (default (0.001, 0.002)).
    insertion_fraction : how much of the bar's free length (``tool_length - 0.05``) is inside
        the slot at the start (default (0.55, 0.85)).
    plate_thickness : thickness of the thin upper plate / dividers (default (0.004, 0.008)).
    slot_height : height of the horizontal slot's floor above the table (default (0.10, 0.22)).
    hand_y : world y of the hand at the start of a horizontal seed (default (-0.20, -0.05)).
    rack_x : world x of the slot's middle (default (0.47, 0.58)).
    rack_yaw : extra rotation of the slot about world z (default (-0.15, 0.15)).
    post_offset : lateral distance of the posts' inner faces from the hand's side (default
        (0.03, 0.08)).
    rack_width : the slot's lateral extent (default 0.25).
    back_wall_thickness : (default 0.01).
    overlap : how far touching objects reach into each other (default 0.001).
    vertical_every : every this many seeds (seed % n == n - 1) uses the vertical layout; 0 never
        (default 3).
    safe_distance : the scene's d_hat (default 0.0005; it must stay below the smallest
        clearance per side).
    max_redraws : layouts tried per seed before giving up (default 20).
    """

    tool_length: tuple[float, float] = (0.30, 0.45)
    tool_thickness: float = 0.010
    finger_opening: float = 0.012
    grip_offset: float = 0.09
    clearance_per_side: tuple[float, float] = (0.001, 0.002)
    insertion_fraction: tuple[float, float] = (0.55, 0.85)
    plate_thickness: tuple[float, float] = (0.004, 0.008)
    slot_height: tuple[float, float] = (0.10, 0.22)
    hand_y: tuple[float, float] = (-0.20, -0.05)
    rack_x: tuple[float, float] = (0.47, 0.58)
    rack_yaw: tuple[float, float] = (-0.15, 0.15)
    post_offset: tuple[float, float] = (0.03, 0.08)
    rack_width: float = 0.25
    back_wall_thickness: float = 0.01
    overlap: float = 0.001
    vertical_every: int = 3
    safe_distance: float = 0.0005
    max_redraws: int = 20

    def __post_init__(self) -> None:
        check_fields(self)  # every field against its type (ccdrake.settings)
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name in _RANGES:
                try:
                    lo, hi = (float(x) for x in v)
                except (TypeError, ValueError):
                    raise SettingsError(
                        f"HardExtractionParams.{f.name} must be a (low, high) pair; got {v!r}"
                    ) from None
                if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                    raise SettingsError(
                        f"HardExtractionParams.{f.name} must be finite with low <= high; got {v!r}"
                    )
                object.__setattr__(self, f.name, (lo, hi))
            elif isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise SettingsError(f"HardExtractionParams.{f.name} must be a number; got {v!r}")
        if not 0 <= self.safe_distance < self.clearance_per_side[0]:
            raise SettingsError(
                "HardExtractionParams.safe_distance must be >= 0 and below the smallest "
                f"clearance per side ({self.clearance_per_side[0]} m); got {self.safe_distance!r}"
            )
        if self.tool_length[0] <= 0.1:
            raise SettingsError(
                f"HardExtractionParams.tool_length must exceed 0.1 m; got {self.tool_length!r}"
            )
        if not (0 < self.insertion_fraction[0] and self.insertion_fraction[1] < 1):
            raise SettingsError("HardExtractionParams.insertion_fraction must lie in (0, 1); "
                                f"got {self.insertion_fraction!r}")
        if int(self.vertical_every) != self.vertical_every or self.vertical_every < 0:
            raise SettingsError("HardExtractionParams.vertical_every must be an int >= 0; "
                                f"got {self.vertical_every!r}")


@dataclass(frozen=True)
class HardLayout:
    """One seed's draw (units as in `HardExtractionParams`); ``X_WS`` places the slot frame S."""

    seed: int
    attempt: int
    vertical: bool
    tool_length: float
    clearance_per_side: float
    insertion: float
    plate_thickness: float
    slot_height: float
    hand_y: float
    rack_x: float
    rack_yaw: float
    post_offset: float


def sample_layout(seed: int, attempt: int = 0, params: HardExtractionParams | None = None
                  ) -> HardLayout:
    """The layout of ``seed`` (its ``attempt``-th redraw): deterministic, one stream per pair."""
    p = params or HardExtractionParams()
    rng = np.random.default_rng([int(seed), int(attempt), 7])
    d = {name: float(rng.uniform(*getattr(p, name))) for name in _RANGES}
    free = d["tool_length"] - 0.05
    insertion = d.pop("insertion_fraction") * free
    n = int(p.vertical_every)
    vertical = n > 0 and seed % n == n - 1
    return HardLayout(seed=int(seed), attempt=int(attempt), vertical=vertical,
                      insertion=insertion, **d)


def _box(oid: str, X_WS: np.ndarray, lo, hi) -> Obstacle:
    """An axis-aligned box of the S frame spanning ``lo``..``hi`` (3,), placed in the world."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    X = np.eye(4)
    X[:3, 3] = (lo + hi) / 2
    return Obstacle(oid, Box(tuple(float(v) for v in hi - lo)), X_WS @ X)


def _frame(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    X = np.eye(4)
    X[:2, :2] = [[c, -s], [s, c]]
    X[:3, 3] = (x, y, z)
    return X


def _table(x0: float, x1: float, y0: float, y1: float) -> Obstacle:
    X = np.eye(4)
    X[:3, 3] = ((x0 + x1) / 2, (y0 + y1) / 2, -0.02)
    return Obstacle("table", Box((x1 - x0, y1 - y0, 0.04)), X)


def horizontal_scene_parts(lay: HardLayout, p: HardExtractionParams):
    """(obstacles, X_WH at the start) of a horizontal-slot layout (see the module docstring)."""
    t, e, W = p.tool_thickness, p.overlap, p.rack_width
    c = lay.clearance_per_side
    g = t + 2 * c  # slot height
    h, tp, tw = lay.slot_height, lay.plate_thickness, p.back_wall_thickness
    L, ins = lay.tool_length, lay.insertion
    D = ins + tw + 0.01  # the bar's far end stops 1 cm before the back wall
    # S: origin on the table below the middle of the slot's mouth; x into the slot; z up.
    # World: the slot points along +y, turned by rack_yaw; the mouth sits so that the hand
    # starts at y = hand_y.
    yaw = math.pi / 2 + lay.rack_yaw
    mouth = L - ins + p.grip_offset  # S-x distance from the hand origin to the mouth
    X_WS = _frame(lay.rack_x, 0.0, yaw)
    # Shift S so that the hand (at S-x = -mouth) lands at world y = hand_y.
    hand_W = X_WS[:3, :3] @ np.array([-mouth, 0.0, 0.0])
    X_WS[1, 3] = lay.hand_y - hand_W[1]
    X_WS[0, 3] = lay.rack_x - hand_W[0]
    top = h + g + tp
    half_post = 0.015
    post_y = 0.105 + lay.post_offset + half_post  # hand half-width ~ 0.105 m along S-y
    obstacles = [
        _box("lower", X_WS, (0.0, -W / 2, -e), (D, W / 2, h)),
        _box("back_wall", X_WS, (D - tw, -W / 2, h - e), (D, W / 2, top + 0.03)),
        _box("upper", X_WS, (0.0, -W / 2, h + g), (D - tw + e, W / 2, top)),
    ]
    for k, sgn in enumerate((-1.0, 1.0)):
        yc = sgn * post_y
        obstacles.append(_box(f"post_{k}", X_WS, (-0.06 - half_post, yc - half_post, -e),
                              (-0.06 + half_post, yc + half_post, top + 0.08)))
    corners = np.array([[x, y, 0.0] for x in (-0.2, D + 0.05) for y in (-post_y - 0.05,
                                                                     post_y + 0.05)])
    cw = corners @ X_WS[:3, :3].T + X_WS[:3, 3]
    obstacles.insert(0, _table(max(0.25, cw[:, 0].min()), cw[:, 0].max(), cw[:, 1].min(),
                               cw[:, 1].max()))
    X_SH = np.eye(4)
    X_SH[:3, :3] = R_SH_HORIZONTAL
    X_SH[:3, 3] = (-mouth, 0.0, h + g / 2)
    return tuple(obstacles), X_WS @ X_SH


def vertical_scene_parts(lay: HardLayout, p: HardExtractionParams):
    """(obstacles, X_WH at the start) of a vertical-slot layout (see the module docstring)."""
    t, e, W = p.tool_thickness, p.overlap, p.rack_width
    c = lay.clearance_per_side
    half = (t + 2 * c) / 2  # half the slot width (S-x)
    tp = max(lay.plate_thickness, 0.006)  # dividers stand on their own
    base_t = 0.02
    H = lay.insertion + 0.03  # dividers' height above the base: the bar ends 3 cm above it
    side = 0.04
    X_WS = _frame(lay.rack_x, lay.hand_y + 0.15, math.pi / 2 + lay.rack_yaw)
    faces = {"divider_0": -(half + tp + side), "divider_1": -half, "divider_2": half,
             "divider_3": half + tp + side}
    obstacles = []
    for name, f in faces.items():
        x0, x1 = (f - tp, f) if f < 0 else (f, f + tp)
        obstacles.append(_box(name, X_WS, (x0, -W / 2, base_t - e), (x1, W / 2, base_t + H)))
    span = half + 2 * tp + side + 0.02
    obstacles.insert(0, _box("rack_base", X_WS, (-span, -W / 2 - 0.02, -e),
                             (span, W / 2 + 0.02, base_t)))
    # The lid rests on divider_2 and divider_3 (closing the side slot between them): a cycle.
    x_lid0, x_lid1 = half, half + 2 * tp + side
    obstacles.append(_box("lid", X_WS, (x_lid0, -W / 2, base_t + H - e),
                          (x_lid1, W / 2, base_t + H + 0.006)))
    # A post on the table beyond the far side slot, where a sideways swing would pass.
    px = -(span + 0.02 + lay.post_offset)
    obstacles.append(_box("post", X_WS, (px - 0.03, -0.015, -e), (px, 0.015, base_t + H + 0.12)))
    corners = np.array([[x, y, 0.0] for x in (px - 0.08, span + 0.08)
                        for y in (-W / 2 - 0.06, W / 2 + 0.06)])
    cw = corners @ X_WS[:3, :3].T + X_WS[:3, 3]
    obstacles.insert(0, _table(max(0.25, cw[:, 0].min()), cw[:, 0].max(), cw[:, 1].min(),
                               cw[:, 1].max()))
    X_SH = np.eye(4)
    X_SH[:3, :3] = R_SH_VERTICAL
    far_end = p.grip_offset + lay.tool_length
    X_SH[:3, 3] = (0.0, 0.0, base_t + H - lay.insertion + far_end)
    return tuple(obstacles), X_WS @ X_SH


def _tool(lay: HardLayout, p: HardExtractionParams) -> AttachedObject:
    X_LO = np.eye(4)
    X_LO[2, 3] = p.grip_offset + lay.tool_length / 2
    size = (p.tool_thickness, 2 * p.finger_opening, lay.tool_length)
    return AttachedObject("tool", Box(size), HAND, X_LO, touch_links=FINGERS)


def _scene(lay: HardLayout, p: HardExtractionParams, start, goal) -> Scene:
    parts = vertical_scene_parts if lay.vertical else horizontal_scene_parts
    obstacles, _ = parts(lay, p)
    return Scene(
        robot="franka", start=np.asarray(start), goal=np.asarray(goal), obstacles=obstacles,
        attached=_tool(lay, p), safe_distance=p.safe_distance, finger_opening=p.finger_opening,
        name=NAME, source=f"generator:{NAME}", seed=lay.seed,
    )


@lru_cache(maxsize=64)
def _draw(seed: int, params: HardExtractionParams):
    """(layout, start, goal) of ``seed``: the first attempt whose start and goal validate."""
    from ccdrake.validation import check_state

    why = []
    for attempt in range(int(params.max_redraws)):
        lay = sample_layout(seed, attempt, params)
        parts = vertical_scene_parts if lay.vertical else horizontal_scene_parts
        _, X_WH = parts(lay, params)
        try:
            start = track_hand_ik(X_WH, NOMINAL_Q, what=f"start of {NAME} seed {seed}")
        except ProblemError as exc:
            why.append(f"attempt {attempt}: {exc}")
            continue
        goal = np.array(NOMINAL_Q)
        scene = _scene(lay, params, start, goal)
        bad = [f"{what}: {chk.summary()}" for what, q in (("start", start), ("goal", goal))
               if not (chk := check_state(scene, q)).valid]
        if bad:
            why.append(f"attempt {attempt}: " + "; ".join(bad))
            continue
        return lay, tuple(start.tolist()), tuple(goal.tolist())
    raise ProblemError(f"generator {NAME!r}: no valid layout for seed {seed} in "
                       f"{params.max_redraws} draws: " + " | ".join(why[-3:]))


def tool_extraction_hard_scene(seed: int | None = 0,
                               params: HardExtractionParams | None = None) -> Scene:
    """The hard tool-extraction scene of ``seed`` (None means 0); see the module docstring."""
    if seed is None:
        seed = 0
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ProblemError(f"generator {NAME!r}: seed must be a non-negative integer or None; "
                           f"got {seed!r}")
    p = params or HardExtractionParams()
    if not isinstance(p, HardExtractionParams):
        raise ProblemError(f"params must be a HardExtractionParams or None; got {type(p).__name__}")
    lay, start, goal = _draw(int(seed), p)
    return _scene(lay, p, start, goal)


def layout_of(seed: int, params: HardExtractionParams | None = None) -> HardLayout:
    """The layout `tool_extraction_hard_scene` used for ``seed`` (after any redraws)."""
    return _draw(int(seed), params or HardExtractionParams())[0]


def generate(seed: int | None = None) -> Scene:
    """Registry entry point: ``load("tool-extraction-hard", seed=k)``."""
    return tool_extraction_hard_scene(seed)


register_generator(NAME, generate)

__all__ = ["NAME", "HardExtractionParams", "HardLayout", "generate", "layout_of",
           "sample_layout", "tool_extraction_hard_scene"]
