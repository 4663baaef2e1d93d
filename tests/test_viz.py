"""Meshcat playback, static HTML export and the interpolated leaf objects of the viewer."""

from __future__ import annotations

import base64
import dataclasses
import json
import logging
import re

import numpy as np
import pytest

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry import ConvexObject, ExponentialShaping
from ccdrake.result import PlanStatus, Result, StageRecord
from ccdrake.scenes import scene_to_dict
from ccdrake.scenes.model import Box, Obstacle, Scene
from ccdrake.geometry.interpolate import interpolated_leaf_object, sphere_directions
from ccdrake.viz import (
    PlaybackSettings,
    animate,
    export_html,
    external_references,
    make_playback,
    resample,
    view_result,
)

try:
    import msgpack
except ImportError:  # pip vendors it; only this test's decoding of Meshcat commands needs it
    from pip._vendor import msgpack

START = np.array([0.0, -0.5, 0.0, -2.2, 0.0, 1.8, 0.785])
GOAL = np.array([0.8, -0.3, 0.0, -2.0, 0.0, 1.9, 0.785])
FAST = PlaybackSettings(fps=20.0, stage_duration=0.5, hold=0.25, ghosts=2, n_rays=162)


def _pose(p) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    return X


def _box(center, half) -> ConvexObject:
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return ConvexObject.from_points(corners * np.asarray(half) + np.asarray(center), "box")


def _scene() -> Scene:
    """The Franka among two boxes: a plate and a post overlapping it (a parent and its leaf)."""
    return Scene(
        robot="franka",
        start=START,
        goal=GOAL,
        obstacles=(
            Obstacle("plate", Box((0.4, 0.6, 0.04)), _pose((0.55, 0.0, 0.1))),
            Obstacle("post", Box((0.06, 0.06, 0.3)), _pose((0.55, 0.0, 0.23))),
        ),
    )


def _objects(scene: Scene) -> list[ConvexObject]:
    return [
        _box(ob.pose[:3, 3], np.asarray(ob.shape.size) / 2).transformed(
            np.eye(3), np.zeros(3), ob.id
        )
        for ob in scene.obstacles
    ]


def _stages(path: np.ndarray) -> list[StageRecord]:
    def rec(kind, k, alpha, pairs, shift):
        return StageRecord(
            kind, k, alpha, 1, pairs, "solved", 3, 0.01, 0.0, 1.0, path=(path + shift).tolist()
        )

    return [
        rec("initial", None, 0.0, [], 0.3),
        rec("interpolate", 0, 0.5, [[0, 1]], 0.2),
        rec("interpolate", 0, 1.0, [[0, 1]], 0.1),
        StageRecord("final", None, 1.0, 2, [], "solved", 1, 0.01, 0.0, 1.0, path=None),
        rec("refine", None, 1.0, [], 0.0),
    ]


def _commands(html: str) -> list[dict]:
    """The Meshcat commands inlined in a StaticHtml page (base64 msgpack data URIs)."""
    blobs = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html)
    return [msgpack.unpackb(base64.b64decode(b), raw=False, strict_map_key=False) for b in blobs]


def _animation(html: str) -> tuple[dict[str, dict[str, list]], dict]:
    """{path: {track name: keys}} and the options of the page's set_animation command."""
    anims = [c for c in _commands(html) if c.get("type") == "set_animation"]
    assert len(anims) == 1
    tracks = {
        a["path"]: {t["name"]: t["keys"] for t in a["clip"]["tracks"]}
        for a in anims[0]["animations"]
    }
    return tracks, anims[0]["options"]


@pytest.fixture(scope="module")
def meshcat():
    from pydrake.geometry import Meshcat

    return Meshcat()


@pytest.fixture(scope="module")
def robot():
    from ccdrake.robots import build_robot

    return build_robot(_scene())


# ---------------------------------------------------------------------------- interpolated objects
def _g(parent, leaf, alpha, x, f):
    s1, s2 = parent.signed_distance(x), leaf.signed_distance(x)
    sa = (1 - alpha) * f.value(s1) + alpha * f.value(s2)
    return sa, s2


@pytest.mark.parametrize("alpha", [0.0, 0.3, 0.7])
def test_interpolated_object_lies_on_the_boundary_inside_the_leaf(alpha):
    f = ExponentialShaping(eta=20.0)
    parent = _box([0.0, 0.0, 0.0], [0.3, 0.3, 0.02])
    R = np.array([[np.cos(0.5), -np.sin(0.5), 0], [np.sin(0.5), np.cos(0.5), 0], [0, 0, 1]])
    leaf = _box([0.0, 0.0, 0.0], [0.04, 0.05, 0.2]).transformed(R, [0.05, 0.0, 0.19])
    obj = interpolated_leaf_object(parent, leaf, alpha, shaping=f, n_rays=400, tol=1e-6)
    assert obj is not None
    sa, s2 = _g(parent, leaf, alpha, obj.vertices, f)
    g = np.maximum(sa, s2)
    assert np.all(np.abs(g) < 1e-4)  # every hull vertex is on the boundary of the set...
    assert np.all((np.abs(sa) < 1e-4) | (np.abs(s2) < 1e-9))  # ...on SDF^alpha = 0 or on the leaf
    assert np.all(leaf.contains(obj.vertices, tol=1e-9))  # contained in the leaf
    # Independent volume: Monte Carlo over the leaf's bounding box, against the hull's volume.
    rng = np.random.default_rng(0)
    lo, hi = leaf.bounds
    x = lo + (hi - lo) * rng.random((60_000, 3))
    sa, s2 = _g(parent, leaf, alpha, x, f)
    mc = np.mean(np.maximum(sa, s2) <= 0) * np.prod(hi - lo)
    assert obj.volume == pytest.approx(mc, rel=0.05)


def test_interpolated_object_grows_with_alpha_and_ends_as_the_leaf():
    parent = _box([0, 0, 0], [0.3, 0.3, 0.02])
    leaf = _box([0.02, 0.0, 0.16], [0.05, 0.05, 0.15])  # overlaps the parent by 1 cm
    vols = [
        interpolated_leaf_object(parent, leaf, a, n_rays=300).volume
        for a in (0, 0.25, 0.5, 0.75, 1)
    ]
    assert np.all(np.diff(vols) > 0)
    overlap = 0.1 * 0.1 * 0.01
    assert vols[0] == pytest.approx(overlap, rel=0.02)  # alpha = 0: parent ∩ leaf
    assert vols[-1] == pytest.approx(leaf.volume, rel=0.02)  # alpha = 1: the leaf's own hull


def test_touching_and_disjoint_leaves(caplog):
    parent = _box([0, 0, 0], [0.3, 0.3, 0.02])
    touching = _box([0.0, 0.0, 0.17], [0.05, 0.05, 0.15])  # rests on the parent's top face
    # With f(s) + f(-s) >= 0 (f convex, f(0) = 0), nothing of the leaf is glued up to alpha = 1/2.
    assert interpolated_leaf_object(parent, touching, 0.5) is None
    grown = interpolated_leaf_object(parent, touching, 0.9)
    assert grown is not None and 0 < grown.volume < touching.volume
    assert grown.bounds[0, 2] == pytest.approx(0.02, abs=1e-6)  # it starts at the contact face
    far = _box([0.0, 0.0, 1.0], [0.05, 0.05, 0.05])
    with caplog.at_level(logging.WARNING, logger="ccdrake.viz"):
        assert interpolated_leaf_object(parent, far, 0.5) is None
    assert "does not intersect" in caplog.text
    with pytest.raises(SettingsError, match="alpha must be in"):
        interpolated_leaf_object(parent, touching, 1.5)
    with pytest.raises(ProblemError, match="two ConvexObjects"):
        interpolated_leaf_object(parent, np.zeros((8, 3)), 0.5)


def test_sphere_directions_are_unit_and_spread():
    d = sphere_directions(200)
    assert d.shape == (200, 3)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
    assert np.linalg.norm(d.mean(axis=0)) < 0.01  # no side favoured


# ---------------------------------------------------------------------------- timeline
def test_resample_is_constant_speed_with_exact_ends():
    P = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 3.0]])
    Q = resample(P, 9)
    assert np.allclose(Q[0], P[0]) and np.allclose(Q[-1], P[-1])
    steps = np.linalg.norm(np.diff(Q, axis=0), axis=1)
    assert np.allclose(steps, 0.5)
    assert np.allclose(resample(P[:1], 4), np.repeat(P[:1], 4, axis=0))


def test_playback_layout_and_stage_sets():
    P = np.linspace(START, GOAL, 6)
    pb = make_playback(P, n_dof=7, duration=1.0, settings=FAST)
    assert pb.n_frames == 5 + 21 + 5  # hold 0.25 s, 1 s at 20 fps (both ends), hold
    assert np.allclose(pb.q[0], START) and np.allclose(pb.q[-1], GOAL)
    pb = make_playback(P, n_dof=7, stages=_stages(P), n_objects=2, duration=1.0, settings=FAST)
    stage = [s for s in pb.segments if s.kind == "stage"]
    assert [s.stage for s in stage] == [0, 1, 2, 4]  # the stage without a path is left out
    assert pb.n_frames == 4 * 10 + 31
    assert stage[0].pending == (1,) and stage[0].fixed == (0,)
    assert stage[1].interpolated == ((0, 1),) and stage[1].fixed == (0,) and stage[1].pending == ()
    assert stage[3].fixed == (0, 1)
    assert stage[1].ghosts.shape == (2, 7)
    assert sum(s.n_frames for s in pb.segments) == pb.n_frames
    assert "alpha 0.50" in pb.summary()
    with pytest.raises(ProblemError, match="out of range for 1 objects"):
        make_playback(P, n_dof=7, stages=_stages(P), n_objects=1, settings=FAST)
    with pytest.raises(ProblemError, match=r"\(T, 7\)"):
        make_playback(P[:, :3], n_dof=7)


def test_per_leaf_alphas_of_the_front_schedule():
    P = np.linspace(START, GOAL, 4)
    st = dataclasses.replace(_stages(P)[1], alpha=0.5, alphas=[0.93])  # tau 0.5, its leaf at 0.93
    pb = make_playback(P, n_dof=7, stages=[st], n_objects=2, settings=FAST)
    seg = pb.segments[0]
    assert seg.alphas == (0.93,) and "tau 0.50, alpha 0.930" in seg.label
    two = dataclasses.replace(st, interpolated=[[0, 1], [0, 1]], alphas=[0.2, 0.3, 0.4])
    with pytest.raises(ProblemError, match="3 alphas for 2 interpolated pairs"):
        make_playback(P, n_dof=7, stages=[two], n_objects=2, settings=FAST)


def test_shaping_is_read_from_the_plan_settings():
    from ccdrake.geometry import LinearShaping
    from ccdrake.viz import _shaping_from_settings

    f = _shaping_from_settings({"shaping": "exponential", "eta": 35.0})
    assert isinstance(f, ExponentialShaping) and f.eta == 35.0
    assert isinstance(_shaping_from_settings({"shaping": "linear", "eta": 20.0}), LinearShaping)
    assert _shaping_from_settings({}) is None


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"fps": 0}, "fps"),
        ({"role": "visual"}, "role"),
        ({"ghosts": -1}, "ghosts"),
        ({"n_rays": 5}, "n_rays"),
        ({"hold": float("nan")}, "hold"),
    ],
)
def test_playback_settings_are_checked(kw, match):
    with pytest.raises(SettingsError, match=match):
        PlaybackSettings(**kw)


# ---------------------------------------------------------------------------- meshcat
def test_animate_records_one_frame_per_sample(meshcat, robot):
    scene = _scene()
    P = np.linspace(START, GOAL, 8)
    settings = dataclasses.replace(FAST, role="proximity")
    mc = animate(scene, P, meshcat=meshcat, robot=robot, duration=1.5, settings=settings)
    assert mc is meshcat
    tracks, options = _animation(mc.StaticHtml())
    n = make_playback(P, n_dof=7, duration=1.5, settings=settings).n_frames
    assert n == 5 + 31 + 5
    hand = tracks["/ccdrake/robot/panda_hand"]
    assert len(hand[".position"]) == n and len(hand[".quaternion"]) == n
    assert [k["time"] for k in hand[".position"]] == list(range(n))
    assert options["loopMode"] == 2201 and options["play"]  # THREE.LoopRepeat, autoplay
    # The hand's recorded poses are the robot's own forward kinematics at the ends of the path.
    X0, X1 = robot.frame_pose(START, "panda_hand"), robot.frame_pose(GOAL, "panda_hand")
    assert np.allclose(hand[".position"][0]["value"], X0[:3, 3], atol=1e-9)
    assert np.allclose(hand[".position"][-1]["value"], X1[:3, 3], atol=1e-9)
    assert meshcat.HasPath("/ccdrake/obstacles/plate") and meshcat.HasPath(
        "/ccdrake/obstacles/post"
    )
    # Once, not looping:
    animate(scene, P, meshcat=meshcat, robot=robot, loop=False, duration=1.5, settings=settings)
    assert _animation(meshcat.StaticHtml())[1]["loopMode"] == 2200


def test_animate_shows_the_continuation(meshcat, robot):
    scene = _scene()
    P = np.linspace(START, GOAL, 8)
    mc = animate(
        scene,
        P,
        meshcat=meshcat,
        robot=robot,
        stages=_stages(P),
        objects=_objects(scene),
        duration=1.0,
        settings=FAST,
    )
    html = mc.StaticHtml()
    tracks, _ = _animation(html)
    pb = make_playback(P, n_dof=7, stages=_stages(P), n_objects=2, duration=1.0, settings=FAST)
    last = pb.n_frames - 1
    meshes = sorted(
        {
            c["path"].split("/")[3]
            for c in _commands(html)
            if c.get("type") == "set_object" and c["path"].startswith("/ccdrake/interp/")
        }
    )
    assert meshes == ["0", "1"]  # leaf 1 at alpha 0.5 and at alpha 1

    def shown(path):  # frames at which a path turns visible / invisible
        return [(k["time"], k["value"]) for k in tracks[path][".visible"]]

    # Each leaf mesh is visible during its own stage only; every clip ends on the last frame.
    assert shown("/ccdrake/interp/0") == [(0, False), (10, True), (20, False), (last, False)]
    assert shown("/ccdrake/interp/1") == [(0, False), (20, True), (30, False), (last, False)]
    assert shown("/ccdrake/pending/1") == [(0, True), (10, False), (last, False)]
    assert shown("/ccdrake/obstacles") == [(0, False), (40, True), (last, True)]
    assert shown("/ccdrake/ghosts/0") == [(0, True), (40, False), (last, False)]
    ghost = tracks["/ccdrake/ghosts/1/panda_hand"][".position"]
    assert ghost[-1]["time"] == last


# ---------------------------------------------------------------------------- static HTML
def test_export_html_is_self_contained(tmp_path):
    P = np.linspace(START, GOAL, 5)
    out = export_html(_scene(), P, tmp_path / "sub" / "anim.html", duration=1.0, settings=FAST)
    html = out.read_text()
    assert out.stat().st_size > 100_000
    assert "MeshCat.Viewer" in html  # the viewer's scripts are inline
    assert external_references(html) == []
    assert not re.search(r"<script[^>]*\bsrc\s*=", html, re.IGNORECASE)
    assert "localhost" not in html.split("<script")[0]
    with pytest.raises(ProblemError, match="makes its own Meshcat"):
        export_html(_scene(), P, tmp_path / "x.html", meshcat=object())


def test_external_references_finds_network_scripts():
    page = (
        '<html><script src="http://localhost:7000/meshcat.js"></script><link href="//cdn.x/a.css">'
    )
    assert len(external_references(page)) == 2
    assert external_references('<script>var u = "https://example.org";</script>') == []


# ---------------------------------------------------------------------------- results
def _result(scene, P, **kw) -> Result:
    return Result(status=PlanStatus.SOLVED, path=P, scene=scene_to_dict(scene), **kw)


def test_view_result_writes_html_from_a_result_json(tmp_path):
    scene = _scene()
    P = np.linspace(START, GOAL, 6)
    res = _result(
        scene,
        P,
        stages=_stages(P),
        n_objects=2,
        settings={"decomposition": {"cylinder_facets": 12}},
    )
    src = res.save(tmp_path / "result.json")
    out = view_result(src, html=tmp_path / "view.html", settings=FAST)
    html = out.read_text()
    assert out == tmp_path / "view.html" and len(html) > 100_000
    tracks, _ = _animation(html)
    assert any(p.startswith("/ccdrake/interp/") for p in tracks)  # the continuation is there
    # Without interpolation: only the final path.
    out2 = view_result(src, html=tmp_path / "plain.html", show_interpolation=False, settings=FAST)
    tracks2, _ = _animation(out2.read_text())
    assert not any(p.startswith("/ccdrake/ghosts") for p in tracks2)
    n = make_playback(P, n_dof=7, settings=FAST).n_frames
    assert len(tracks2["/ccdrake/robot/panda_link7"][".position"]) == n


def test_view_result_checks_its_input(tmp_path, meshcat, caplog):
    scene = _scene()
    P = np.linspace(START, GOAL, 4)
    with pytest.raises(ProblemError, match="no path to show"):
        view_result(Result(status=PlanStatus.INFEASIBLE, path=None, scene=scene_to_dict(scene)))
    with pytest.raises(ProblemError, match="needs a Result or the path"):
        view_result(42)
    with pytest.raises(ProblemError, match="cannot read the result file"):
        view_result(tmp_path / "missing.json")
    # A result planned over another decomposition: shown without its continuation.
    res = _result(scene, P, stages=_stages(P), n_objects=5)
    with caplog.at_level(logging.WARNING, logger="ccdrake.viz"):
        mc = view_result(res, wait=False, meshcat=meshcat, settings=FAST)
    assert mc is meshcat and "planned with 5" in caplog.text
    tracks, _ = _animation(meshcat.StaticHtml())
    assert not any(p.startswith("/ccdrake/interp") for p in tracks)


# ---------------------------------------------------------------------------- the car from above
def test_nonholonomic_car_plays_along_its_arcs_from_above(meshcat):
    from ccdrake.nonholonomic import arc_points
    from ccdrake.scenes.maze import maze_scene
    from ccdrake.viz import resample_arcs

    scene = maze_scene(0, cells=3)
    # A quarter turn of radius 0.5 in two waypoints: frames must follow the arc, not the chord.
    a = np.linspace(0.0, np.pi / 2, 2)
    P = np.column_stack([0.225 + 0.5 * np.sin(a), 0.225 + 0.5 * (1 - np.cos(a)), a])
    Q = resample_arcs(P, 11)
    np.testing.assert_allclose(np.hypot(Q[:, 0] - 0.225, Q[:, 1] - 0.725), 0.5, atol=1e-9)
    pb = make_playback(P, n_dof=3, duration=1.0, settings=FAST, arcs=True)
    on_arc = np.hypot(pb.q[:, 0] - 0.225, pb.q[:, 1] - 0.725)
    np.testing.assert_allclose(on_arc, 0.5, atol=1e-9)
    assert np.allclose(arc_points(P, [0.5])[0], resample_arcs(P, 3)[1])
    animate(scene, P, meshcat=meshcat, duration=1.0, settings=FAST)
    html = meshcat.StaticHtml()
    cmds = _commands(html)
    assert any(c.get("type") == "set_object" and c.get("path") == "/ccdrake/trace" for c in cmds)
    # The camera looks down: it sits (almost) straight above the scene's centre.
    cam = [c["value"] for c in cmds if c.get("path") == "/Cameras/default/rotated/<object>"
           and c.get("property") == "position"]
    x, up, minus_y = cam[-1]  # three.js is y-up: (x, z, -y) in Drake's frame
    centre = 0.5 * 3 * 0.45
    assert x == pytest.approx(centre) and abs(-minus_y - centre) < 0.05 * up and up > 1.0


# ---------------------------------------------------------------------------- a page to show
def test_playback_page_is_made_to_be_shown(tmp_path):
    """Issue 20: the result's name as the title, the stage and alpha as text, no grid or axes,
    the camera on the task, a few light ghosts and see-through growing objects."""
    from ccdrake.viz import meshcat as vm

    scene = dataclasses.replace(_scene(), name="two-boxes")
    P = np.linspace(START, GOAL, 6)
    res = _result(scene, P, stages=_stages(P), n_objects=2)
    src = res.save(tmp_path / "result.json")
    html = view_result(src, html=tmp_path / "view.html", settings=FAST).read_text()
    assert "<title>two-boxes: solved</title>" in html and "Drake MeshCat" not in html
    segments = json.loads(re.search(r"const segments = (\[.*?\]);", html).group(1))
    labels = [label for _, label in segments]
    assert labels[1] == "stage 2/4: interpolate, leaf set 1, alpha 0.50"
    assert labels[-1].startswith("final path (6 waypoints")
    assert [t for t, _ in segments] == sorted(t for t, _ in segments) and segments[0][0] == 0
    assert "Open Controls &rarr; Animations" in html
    props = {(c["path"], c["property"]): c["value"] for c in _commands(html)
             if c.get("type") == "set_property"}
    assert props[("/Grid", "visible")] is False and props[("/Axes", "visible")] is False
    assert PlaybackSettings().ghosts == 3 and vm.ROBOT_GHOST_ALPHA <= 0.15
    assert vm.LEAF_RGBA[3] <= 0.5  # the growing hull no longer hides what it grows over


def test_camera_frames_the_task_not_the_floor():
    from ccdrake.viz.meshcat import camera_pose, task_points

    robot = np.array([[0.3, -0.1, 0.2], [0.6, 0.2, 0.6]])
    floor = np.array([[x, y, 0.0] for x in (-5, 5) for y in (-5, 5)])  # a 10 m floor's corners
    rack = np.array([[0.55, 0.0, 0.1], [0.7, 0.1, 0.25]])
    pts = task_points(robot, [floor, rack])
    assert len(pts) == 4 and not np.any(np.abs(pts) >= 5)
    eye, target = camera_pose(pts)
    np.testing.assert_allclose(target, 0.5 * (pts.min(axis=0) + pts.max(axis=0)))
    assert np.linalg.norm(eye - target) < 2.0  # a 10 m floor would put it 15 m away
    assert eye[0] > target[0] and eye[1] < target[1] and eye[2] > target[2]  # front right, above
