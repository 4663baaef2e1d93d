"""Built-in generator ``maze``: a nonholonomic car drives through a perfect maze (paper Sec. V.C).

``load("maze", seed=N, cells=8, cell=0.45, wall=0.05, car=(0.30, 0.15), turning_radius=0.25,
walls="runs")``
builds an ``cells x cells`` grid maze with one path between any two cells (a random spanning
tree of the cell grid grown by randomized depth-first search from the start cell, the
"recursive backtracker": long winding corridors, few junctions),
walls as boxes, the car starting at the centre of the first cell (south-west corner) and ending
at the centre of the last (north-east corner), both headings +x. Seeds 0..19 are the benchmark.

Layout (metres; the maze's south-west outer corner at the origin, x east, y north):

- Cell (i, j) spans ``[i c, (i + 1) c] x [j c, (j + 1) c]`` with c = ``cell``; walls stand on the
  grid lines, ``wall`` thick, ``height`` tall (z from ``floor`` up; the car's box spans
  ``z in [-h/2, h/2]`` about its centre at z = 0, so it stands on ``floor = -h/2``).
- The corridors are ``cell - wall`` wide (0.40 m by default); the car sweeps
  ``sqrt((R + w/2)^2 + (l/2)^2) - (R - w/2)`` = 0.18 m in a turn of radius R = 0.25 m, and a
  U-turn across two cells needs ``2 sqrt((R + w/2)^2 + (l/2)^2)`` = 0.72 m of the 0.85 m there
  and 0.36 m of the 0.40 m corridor height: a few centimetres to spare, as in the paper's figure.
- ``ends_along_x`` (default True): the start cell opens only to the east and the goal cell only
  to the west, so the given +x headings point along the corridor at both ends; otherwise the car
  might have to turn round inside a 0.40 m dead-end cell (a many-cusp manoeuvre, impossible
  for a Dubins car), which is not what the benchmark measures.

Walls as boxes, two styles (``walls``). ``"runs"`` (the default), chosen for Algorithm 1: every
maximal straight run of wall segments on one grid line is ONE box, extended by ``wall / 2`` beyond its end nodes so that boxes meeting at a node
overlap by a ``wall x wall`` square (robustly, not just touching). At a grid node at most one
horizontal and one vertical run meet, so two boxes intersect exactly where their runs share a
node. The outer boundary is four boxes forming a 4-cycle. In a perfect maze the inner walls are
a forest in which each tree meets the boundary exactly once (the walls are a spanning tree of
the dual grid, whose outer node is the boundary), so the intersection graph is the boundary
cycle with trees hung on it: Algorithm 1 keeps the four boundary boxes in V_init and glues the
inner walls back in leaf sets from the boundary inwards - the "enlarged free space" of the
paper is the empty box. No three boxes share a point, so the paper's condition and the nerve
condition (`ccdrake.sequence`) give the same sequence.

``"cells"``: one box per cell side, ``cell + wall`` long and centred on the side, as people model
mazes by hand: the boxes that meet at a grid node (two to four) all contain the node's
``wall x wall`` square, so they overlap pairwise there and the intersection graph has a clique
at every junction. The paper's condition keeps most walls in V_init (no box of a triangle meets
exactly one other); the nerve condition sees a simplex at every node (one common square), keeps
the ``4 cells`` boundary boxes (a genuine loop) and glues every inner wall back, a tree's tips
first: one leaf set per cell side along the longest chain of sides from the boundary, where
``"runs"`` needs one per box.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.scenes.model import Box, Obstacle, Scene
from ccdrake.scenes.registry import register_generator

log = logging.getLogger(__name__)

NAME = "maze"
#: Largest maze side the generator builds (a 40 x 40 maze already has 3760 waypoints).
MAX_CELLS = 40

__all__ = [
    "WALL_STYLES",
    "MazeLayout",
    "generate",
    "maze_layout",
    "maze_scene",
    "planner_block",
    "route",
]


@dataclass(frozen=True)
class MazeLayout:
    """A perfect maze on an n x n cell grid.

    n : cells per side. open_east : (n, n) bool, cell (i, j) open to (i + 1, j) (last column
    False). open_north : (n, n) bool, cell (i, j) open to (i, j + 1) (last row False).
    walls : tuple of ((i0, j0), (i1, j1)) grid-node segments, i0 <= i1, j0 <= j1, one per box:
    with ``wall_style`` "runs" the maximal runs, the four boundary runs first (south, north,
    west, east); with "cells" every cell side, the 4 n boundary sides first (south, north,
    west, east, each in increasing order), then the inner horizontal, then the inner vertical.
    wall_style : "runs" or "cells" (module docstring).
    """

    n: int
    open_east: np.ndarray
    open_north: np.ndarray
    walls: tuple
    wall_style: str = "runs"

    def neighbours(self, i: int, j: int) -> list[tuple[int, int]]:
        out = []
        if i + 1 < self.n and self.open_east[i, j]:
            out.append((i + 1, j))
        if i > 0 and self.open_east[i - 1, j]:
            out.append((i - 1, j))
        if j + 1 < self.n and self.open_north[i, j]:
            out.append((i, j + 1))
        if j > 0 and self.open_north[i, j - 1]:
            out.append((i, j - 1))
        return out


def _check_int(name, v, lo):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
        raise ProblemError(f"maze: {name} must be an integer >= {lo}; got {v!r}")
    return int(v)


def _check_pos(name, v):
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not (
        math.isfinite(v) and v > 0
    ):
        raise ProblemError(f"maze: {name} must be a finite number > 0 (m); got {v!r}")
    return float(v)


#: Accepted values of the ``walls`` parameter (module docstring).
WALL_STYLES = ("runs", "cells")


def _check_walls(walls) -> str:
    if not isinstance(walls, str) or walls not in WALL_STYLES:
        raise ProblemError(
            f"maze: walls must be one of {', '.join(map(repr, WALL_STYLES))}; got {walls!r}"
        )
    return walls


def maze_layout(
    n: int, rng: np.random.Generator, ends_along_x: bool = True, walls: str = "runs"
) -> MazeLayout:
    """A perfect maze by randomized depth-first search from cell (0, 0); ``walls`` picks how
    its walls are cut into boxes (the maze itself depends on ``rng`` only)."""
    n = _check_int("cells", n, 2)
    walls = _check_walls(walls)
    open_east = np.zeros((n, n), dtype=bool)
    open_north = np.zeros((n, n), dtype=bool)
    forbidden = set()
    if ends_along_x:
        forbidden = {((0, 0), (0, 1)), ((n - 1, n - 2), (n - 1, n - 1))}
    seen = np.zeros((n, n), dtype=bool)
    start = (0, 0)
    stack = [start]
    seen[start] = True
    if ends_along_x:  # carve the start's only door first
        open_east[0, 0] = True
        seen[1, 0] = True
        stack.append((1, 0))
    while stack:
        i, j = stack[-1]
        cand = []
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            a, b = i + di, j + dj
            if 0 <= a < n and 0 <= b < n and not seen[a, b]:
                edge = tuple(sorted(((i, j), (a, b))))
                if edge not in forbidden:
                    cand.append((a, b))
        if not cand:
            stack.pop()
            continue
        a, b = cand[int(rng.integers(len(cand)))]
        if a != i:
            open_east[min(a, i), j] = True
        else:
            open_north[i, min(b, j)] = True
        seen[a, b] = True
        stack.append((a, b))
    if not seen.all():  # pragma: no cover - the grid minus two corner edges is connected
        raise ProblemError("maze: the depth-first search did not reach every cell")
    cut = _wall_runs if walls == "runs" else _wall_cells
    return MazeLayout(n, open_east, open_north, tuple(cut(n, open_east, open_north)), walls)


def _wall_runs(n, open_east, open_north):
    """Maximal straight runs of wall segments, as ((i0, j0), (i1, j1)) node pairs."""
    runs = [((0, 0), (n, 0)), ((0, n), (n, n)), ((0, 0), (0, n)), ((n, 0), (n, n))]
    # Horizontal inner lines y = j (between rows j-1 and j): segment i present when cell (i, j-1)
    # is not open north.
    for j in range(1, n):
        present = ~open_north[:, j - 1]
        runs += [((a, j), (b, j)) for a, b in _runs_of(present)]
    # Vertical inner lines x = i: segment j present when cell (i-1, j) is not open east.
    for i in range(1, n):
        present = ~open_east[i - 1, :]
        runs += [((i, a), (i, b)) for a, b in _runs_of(present)]
    return runs


def _wall_cells(n, open_east, open_north):
    """Every wall segment (cell side) on its own, as ((i0, j0), (i1, j1)) node pairs."""
    cells = [((i, 0), (i + 1, 0)) for i in range(n)] + [((i, n), (i + 1, n)) for i in range(n)]
    cells += [((0, j), (0, j + 1)) for j in range(n)] + [((n, j), (n, j + 1)) for j in range(n)]
    for j in range(1, n):
        cells += [((i, j), (i + 1, j)) for i in np.flatnonzero(~open_north[:, j - 1]).tolist()]
    for i in range(1, n):
        cells += [((i, j), (i, j + 1)) for j in np.flatnonzero(~open_east[i - 1, :]).tolist()]
    return cells


def _runs_of(present: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True in a 1-D mask, as (first node, last node) (segment k spans k..k+1)."""
    out = []
    k, m = 0, present.size
    while k < m:
        if present[k]:
            a = k
            while k < m and present[k]:
                k += 1
            out.append((a, k))
        else:
            k += 1
    return out


def route(layout: MazeLayout) -> list[tuple[int, int]]:
    """The unique cell path from (0, 0) to (n - 1, n - 1) (breadth-first search)."""
    n = layout.n
    prev = {(0, 0): None}
    queue = [(0, 0)]
    for c in queue:
        for nb in layout.neighbours(*c):
            if nb not in prev:
                prev[nb] = c
                queue.append(nb)
    path, c = [], (n - 1, n - 1)
    while c is not None:
        path.append(c)
        c = prev[c]
    return path[::-1]


def maze_scene(
    seed: int | None = None,
    *,
    cells: int = 8,
    cell: float = 0.45,
    wall: float = 0.05,
    car=(0.30, 0.15),
    turning_radius: float | None = 0.25,
    reverse: bool = True,
    height: float = 0.3,
    car_height: float = 0.1,
    safe_distance: float = 0.005,
    ends_along_x: bool = True,
    walls: str = "runs",
    planner: dict | None = None,
) -> Scene:
    """The maze scene of ``seed`` (None means 0); parameters as in the module docstring.

    walls : "runs" (one box per straight run of wall) or "cells" (one box per cell side,
    ``cell + wall`` long, overlapping its neighbours at the nodes); the same maze either way.
    cells : cells per side. cell : cell pitch, m. wall : wall thickness, m. car : (length,
    width), m. turning_radius : m, None for the holonomic car. reverse : Reeds-Shepp (True) or
    Dubins (False). height : wall height, m. car_height : m. safe_distance : d_hat, m.
    planner : the scene's ``planner`` block (settings overrides); None gives `planner_block`.
    """
    seed = 0 if seed is None else _check_int("seed", seed, 0)
    n = _check_int("cells", cells, 3 if ends_along_x else 2)  # 2 x 2 has no one-door ends
    if n > MAX_CELLS:  # T grows as cells^2 (WAYPOINTS_PER_CELL): bound it before generating
        raise ProblemError(f"maze: cells must be <= {MAX_CELLS} (T = {WAYPOINTS_PER_CELL} "
                           f"cells^2 waypoints); got {cells!r}")
    walls = _check_walls(walls)
    c = _check_pos("cell", cell)
    w = _check_pos("wall", wall)
    h = _check_pos("height", height)
    ch = _check_pos("car_height", car_height)
    try:
        length, width = (float(v) for v in car)
    except (TypeError, ValueError):
        raise ProblemError(f"maze: car must be (length, width) in m; got {car!r}") from None
    _check_pos("car length", length)
    _check_pos("car width", width)
    if turning_radius is not None:
        turning_radius = _check_pos("turning_radius", turning_radius)
    if not isinstance(reverse, (bool, np.bool_)):
        raise ProblemError(f"maze: reverse must be true or false; got {reverse!r}")
    if w >= c:
        raise ProblemError(f"maze: wall ({w} m) must be thinner than the cell ({c} m)")
    if max(length, width) >= c - w:
        raise ProblemError(
            f"maze: the car ({length} x {width} m) does not fit a {c - w:.3f} m corridor"
        )
    rng = np.random.default_rng(seed)
    layout = maze_layout(n, rng, ends_along_x=bool(ends_along_x), walls=walls)
    floor = -ch / 2
    obstacles = []
    for k, ((i0, j0), (i1, j1)) in enumerate(layout.walls):
        x0, x1 = i0 * c - w / 2, i1 * c + w / 2
        y0, y1 = j0 * c - w / 2, j1 * c + w / 2
        if walls == "cells":
            name = f"h{i0}_{j0}" if j0 == j1 else f"v{i0}_{j0}"
        else:
            name = ("south", "north", "west", "east")[k] if k < 4 else f"w{k:02d}"
        obstacles.append(
            Obstacle(
                id=f"wall_{name}",
                shape=Box((x1 - x0, y1 - y0, h)),
                pose=_translation(0.5 * (x0 + x1), 0.5 * (y0 + y1), floor + h / 2),
            )
        )
    start = np.array([0.5 * c, 0.5 * c, 0.0])
    goal = np.array([(n - 0.5) * c, (n - 0.5) * c, 0.0])
    if planner is None:
        planner = planner_block(n)
    elif not isinstance(planner, dict):
        raise ProblemError(f"maze: planner must be a mapping of settings or None; got {planner!r}")
    return Scene(
        robot="car",
        start=start,
        goal=goal,
        obstacles=tuple(obstacles),
        planner=dict(planner),
        safe_distance=float(safe_distance),
        car_size=(length, width, ch),
        turning_radius=turning_radius,
        reverse=bool(reverse),
        name=f"maze-{n}x{n}-seed{seed}" if walls == "runs" else f"maze-{n}x{n}-cells-seed{seed}",
        source=NAME,
        seed=seed,
    )


#: Waypoints per cell of the maze: T = ceil(WAYPOINTS_PER_CELL * cells^2), from the size of the
#: problem only (a route visits at most every cell). 8 x 8 gives 150 (the route's steps are then
#: 10-15 cm, where the arc between waypoints and the swept hull of its chord differ by ~5 mm at
#: the turning radius, the safe distance).
WAYPOINTS_PER_CELL = 2.35


def planner_block(cells: int) -> dict:
    """The planner settings a maze scene carries (its ``planner:`` block), and why:

    * ``waypoints``: see `WAYPOINTS_PER_CELL` (``max_waypoints`` follows it).
    * ``sqp.qp_solver: clarabel``: on the QPs with the kinematic equality rows (the slip of
      every step) our ADMM needed 1000-20000 iterations where the interior-point solver needs
      10-15 (measured on a 4 x 4 maze; benchmarks/README.md), and its inexact steps stalled the
      SQP.
    * ``stage_sqp.max_iter: 30``: squeezing a U-turn round a wall end as the wall reaches its full
      length takes the SQP more than the default 15 QPs; with 15, seeds 3 and 12 of 0..19
      failed (the wall cut through the path), with 30 all 20 validated (benchmarks/README.md).
    * ``sqp.constraint_tol`` and ``feasibility_tol`` 5e-5 m: the slip and curvature rows
      converge linearly (their curvature is not in the QP model); half the validator's 1e-4 m
      kinematic tolerance, and far below the 5 mm safe distance for the collision rows.
    """
    T = int(math.ceil(WAYPOINTS_PER_CELL * cells * cells))
    return {
        "waypoints": T,
        "max_waypoints": max(T, 96),
        "feasibility_tol": 5e-5,
        "sqp": {"qp_solver": "clarabel", "constraint_tol": 5e-5},  # stage and final SQP
        "stage_sqp": {"max_iter": 30},
    }


def _translation(x, y, z) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = (x, y, z)
    return X


#: The registry calls this: ``load("maze", seed=N, cells=8, ...)``.
generate = maze_scene

register_generator(NAME, generate)
