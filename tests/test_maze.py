"""The ``maze`` generator (paper Sec. V.C): a perfect maze, walls as boxes glued by Algorithm 1."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from ccdrake.errors import ProblemError
from ccdrake.geometry.decompose import decompose_scene
from ccdrake.scenes import load, scene_from_dict, scene_to_dict
from ccdrake.scenes.maze import maze_layout, maze_scene, route
from ccdrake.sequence import homotopy_invariants, leaf_sequence, nerve_betti


def _cell_edges(layout):
    n = layout.n
    edges = [((i, j), (i + 1, j)) for i in range(n) for j in range(n) if layout.open_east[i, j]]
    edges += [((i, j), (i, j + 1)) for i in range(n) for j in range(n) if layout.open_north[i, j]]
    return edges


@pytest.mark.parametrize("seed", [0, 1, 7])
@pytest.mark.parametrize("n", [3, 8])
def test_layout_is_a_perfect_maze(seed, n):
    lay = maze_layout(n, np.random.default_rng(seed))
    edges = _cell_edges(lay)
    assert len(edges) == n * n - 1  # a spanning tree: connected with n^2 - 1 doors
    seen, stack = {(0, 0)}, [(0, 0)]
    while stack:
        for nb in lay.neighbours(*stack.pop()):
            if nb not in seen:
                seen.add(nb)
                stack.append(nb)
    assert len(seen) == n * n
    # The ends open along +x only.
    assert lay.neighbours(0, 0) == [(1, 0)]
    assert lay.neighbours(n - 1, n - 1) == [(n - 2, n - 1)]
    r = route(lay)
    assert r[0] == (0, 0) and r[-1] == (n - 1, n - 1) and len(set(r)) == len(r)


def test_deterministic_per_seed_and_seeds_differ():
    a, b, c = maze_scene(4), maze_scene(4), maze_scene(5)
    assert scene_to_dict(a) == scene_to_dict(b)
    assert scene_to_dict(a)["obstacles"] != scene_to_dict(c)["obstacles"]


@pytest.mark.parametrize("seed", [0, 3])
def test_walls_are_the_boundary_cycle_plus_trees(seed):
    scene = maze_scene(seed)
    objects = decompose_scene(scene)
    assert len(objects) == len(scene.obstacles)
    seq = leaf_sequence(objects)
    names = [o.name for o in objects]
    assert sorted(names[i] for i in seq.initial) == sorted(
        ["wall_south", "wall_north", "wall_west", "wall_east"])
    # One connected component with one independent cycle (the boundary), and every inner wall
    # is glued back as a leaf.
    assert homotopy_invariants(range(len(objects)), seq.edges) == (1, 1)
    assert sum(len(s) for s in seq.leaf_sets) == len(objects) - 4
    # Boxes overlap where they join (by a wall x wall square), not merely touch.
    assert leaf_sequence(objects, tol=0.0).edges == seq.edges


@pytest.mark.parametrize("seed", [0, 3])
def test_cell_walls_overlap_at_the_nodes_and_the_nerve_keeps_the_boundary(seed):
    """walls=cells: one box per cell side, cell + wall long; the same maze (the same occupied
    space) as the runs. Boxes meeting at a node share its wall x wall square: the paper's
    condition keeps most walls, the nerve condition the 4 n boundary boxes (the one loop)."""
    n, c, w = 8, 0.45, 0.05
    runs, cells = maze_scene(seed), maze_scene(seed, walls="cells")
    assert cells.name == f"maze-8x8-cells-seed{seed}" and runs.name == f"maze-8x8-seed{seed}"
    assert len(cells.obstacles) == 2 * n * (n + 1) - (n * n - 1)  # sides minus the doors
    assert all(sorted(o.shape.size)[1:] == pytest.approx([0.3, c + w]) for o in cells.obstacles)
    a, b = decompose_scene(runs), decompose_scene(cells)
    pts = np.random.default_rng(seed).uniform([-0.1, -0.1, -0.05], [n * c + 0.1] * 2 + [0.2],
                                              (20000, 3))
    inside = [np.min([o.signed_distance(pts) for o in objs], axis=0) <= 0 for objs in (a, b)]
    assert np.array_equal(*inside) and inside[0].any()  # the same walls, cut differently
    paper = leaf_sequence(b, leaf_condition="paper", tol=1e-6)
    assert len(paper.initial) > n * n / 2
    seq = leaf_sequence(b, tol=1e-6)
    names = [o.name for o in b]
    boundary = [f"wall_h{i}_0" for i in range(n)] + [f"wall_h{i}_{n}" for i in range(n)] + [
        f"wall_v0_{j}" for j in range(n)] + [f"wall_v{n}_{j}" for j in range(n)]
    assert sorted(names[i] for i in seq.initial) == sorted(boundary)
    assert nerve_betti(b, seq.initial, tol=1e-6) == nerve_betti(b, tol=1e-6) == (1, 1, 0)
    # runs: no three boxes share a point, so both conditions agree
    assert leaf_sequence(a, tol=1e-6).leaf_sets == leaf_sequence(
        a, tol=1e-6, leaf_condition="paper").leaf_sets


def test_planner_sequences_with_its_leaf_condition():
    """PlanSettings.leaf_condition reaches Algorithm 1 (the plan stops at once: only the set-up
    runs): on a 3 x 3 maze of cell walls the nerve keeps the 12 boundary boxes, the paper 15 of
    the 16."""
    from ccdrake.planner import PlanSettings, plan

    scene = maze_scene(0, cells=3, walls="cells")
    for cond, kept in (("nerve", 12), ("paper", 15)):
        r = plan(scene, PlanSettings(time_limit=1e-3, leaf_condition=cond))
        assert r.sequence["leaf_condition"] == cond and r.n_initial == kept
        assert r.n_objects == len(scene.obstacles) == 16


def test_scene_and_its_round_trip():
    scene = load("maze", seed=2, cells=4, reverse=False, turning_radius=0.3)
    assert scene.robot == "car" and scene.nonholonomic and not scene.reverse
    assert scene.turning_radius == 0.3 and scene.car_size == (0.30, 0.15, 0.1)
    np.testing.assert_allclose(scene.start, [0.225, 0.225, 0.0])
    np.testing.assert_allclose(scene.goal, [3.5 * 0.45, 3.5 * 0.45, 0.0])
    d = scene_to_dict(scene)
    assert d["turning_radius"] == 0.3 and d["reverse"] is False
    back = scene_from_dict(d, source="round-trip")
    assert back.turning_radius == 0.3 and back.reverse is False
    assert scene_to_dict(back) == d


def test_start_and_goal_are_free():
    from ccdrake.validation import ValidationSettings, check_state

    scene = maze_scene(11, cells=8)
    for q in (scene.start, scene.goal):
        st = check_state(scene, q, settings=ValidationSettings(max_distance=0.2))
        # The car's tail is 0.2 - 0.15 = 0.05 m from the end wall behind it.
        assert st.valid and st.min_clearance == pytest.approx(0.05, abs=1e-9), st.summary()


def test_bad_parameters_raise():
    with pytest.raises(ProblemError, match="cells"):
        load("maze", seed=0, cells=1)
    with pytest.raises(ProblemError, match="does not fit"):
        load("maze", seed=0, car=(0.5, 0.2))
    with pytest.raises(ProblemError, match="bad parameters.*colour"):
        load("maze", seed=0, colour="red")
    with pytest.raises(ProblemError, match="only generators"):
        load("car_gap", cells=3)
    with pytest.raises(ProblemError, match="walls must be one of 'runs', 'cells'; got 'bricks'"):
        load("maze", seed=0, walls="bricks")
    with pytest.raises(ProblemError, match="walls must be one of .*; got 3"):
        load("maze", seed=0, walls=3)


def test_cli_passes_generator_params(tmp_path, monkeypatch):
    from ccdrake.cli import main, parse_params

    assert parse_params(["cells=3", "car=[0.3, 0.15]", "reverse=false"]) == {
        "cells": 3, "car": [0.3, 0.15], "reverse": False}
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path / "cache"))
    # A malformed parameter is an input error (exit 2) naming it.
    assert main(["plan", "maze", "--param", "cells"]) == 2
    assert parse_params(["walls=cells"]) == {"walls": "cells"}
    assert main(["plan", "maze", "--param", "walls=bricks"]) == 2


# ---------------------------------------------------------------------------- end to end
def _plan_and_check(scene, **settings):
    from ccdrake.planner import PlanSettings, plan
    from ccdrake.validation import validate

    r = plan(scene, PlanSettings(**settings))
    assert r.success, r.summary() + "\n" + r.message
    v = validate(scene, r.path)  # the independent check, along the arcs
    assert v.valid and v.max_slip <= 1e-4 and v.max_curvature_ratio <= 1.0 + 1e-2
    assert r.n_initial == 4  # the boundary cycle
    return r


def test_small_maze_end_to_end_from_the_cli(tmp_path, monkeypatch):
    from ccdrake.cli import main
    from ccdrake.result import Result
    from ccdrake.validation import validate

    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path / "cache"))
    out = tmp_path / "maze.json"
    assert main(["plan", "maze", "--seed", "1", "--param", "cells=3", "--out", str(out),
                 "--quiet"]) == 0
    r = Result.load(out)
    scene = r.scene_object()
    assert scene.turning_radius == 0.25 and len(scene.obstacles) == len(maze_scene(1, cells=3).obstacles)
    assert r.success and r.n_initial == 4 and any(s.kind == "interpolate" for s in r.stages)
    v = validate(scene, r.path)  # the independent check, along the arcs
    assert v.valid and v.max_slip <= 1e-4 and v.max_curvature_ratio <= 1.0 + 1e-2


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 5])
def test_8x8_maze_end_to_end(seed, tmp_path, monkeypatch):
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path))
    _plan_and_check(maze_scene(seed))


@pytest.mark.slow
def test_small_cell_wall_maze_end_to_end(tmp_path, monkeypatch):
    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path))
    from ccdrake.planner import PlanSettings, plan
    from ccdrake.validation import validate

    scene = maze_scene(1, cells=3, walls="cells")
    r = plan(scene, PlanSettings())
    assert r.success, r.summary() + "\n" + r.message
    v = validate(scene, r.path)  # the independent check, along the arcs
    assert v.valid and v.max_slip <= 1e-4 and v.max_curvature_ratio <= 1.0 + 1e-2
    assert r.n_initial == 12  # the boundary ring


@pytest.mark.slow
def test_maze_playback_from_above(tmp_path, monkeypatch):
    from ccdrake.viz import view_result

    monkeypatch.setenv("CCDRAKE_CACHE_DIR", str(tmp_path))
    r = _plan_and_check(maze_scene(1, cells=3))
    from test_viz import _commands  # the page's Meshcat commands (base64 msgpack)

    out = view_result(r, html=tmp_path / "maze.html")
    cmds = _commands(out.read_text())
    paths = {c.get("path") for c in cmds}
    assert "/ccdrake/trace" in paths
    assert any(p and p.startswith("/ccdrake/interp/") for p in paths)  # walls growing in


if __name__ == "__main__":  # pragma: no cover
    sys.exit(pytest.main([__file__, "-q"]))


def test_planner_block_is_valid_settings():
    from ccdrake.planner import PlanSettings

    for n in (3, 8, 10):
        st = PlanSettings.from_dict(maze_scene(0, cells=n).planner)
        assert st.waypoints >= 2.35 * n * n and st.stage_sqp.qp_solver == "clarabel"
