"""Playback of planning results: ``view_result`` (the ``ccdrake view`` command) for a saved
`Result`, in Drake's Meshcat or as a self-contained HTML file.

``playback`` is the data (a timeline of segments, testable without a viewer), ``meshcat`` draws
it (`animate`), ``html`` writes the static page (`export_html`). With the stages of a run and
the decomposition V_tot the animation first replays the continuation of Algorithm 2 (the leaf
objects v^alpha_j = v^l_j ∩ v^alpha_{sigma(j) -> j}, eqs. 3 and 12), then the final path.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

from ccdrake.errors import ProblemError
from ccdrake.geometry.interpolate import ExponentialShaping, LinearShaping, Shaping
from ccdrake.viz.html import export_html, external_references
from ccdrake.viz.meshcat import ROOT, animate
from ccdrake.viz.playback import (
    Playback,
    PlaybackSettings,
    Segment,
    make_playback,
    resample,
    resample_arcs,
)

log = logging.getLogger(__name__)

__all__ = ["ROOT", "Playback", "PlaybackSettings", "Segment", "animate", "export_html",
           "external_references", "make_playback", "resample", "resample_arcs", "view_result"]


def _shaping_from_settings(settings: dict) -> Shaping | None:
    """The shaping function f of a run, from its recorded `PlanSettings.as_dict` (keys
    ``shaping``, "exponential" or "linear", and ``eta``, 1/m); None when not recorded."""
    kind = settings.get("shaping")
    if kind == "linear":
        return LinearShaping()
    if kind in (None, "exponential") and settings.get("eta") is not None:
        return ExponentialShaping(eta=float(settings["eta"]))
    if kind not in (None, "exponential"):
        log.warning("unknown shaping %r in the result's settings: using the default", kind)
    return None


def _decomposition_for(result, scene):
    """The decomposition the run used (its recorded settings), or None if it cannot be matched."""
    from ccdrake.geometry.decompose import DecompositionSettings, decompose_scene

    recorded = (result.settings or {}).get("decomposition")
    ds = DecompositionSettings.from_dict(recorded) if isinstance(recorded, dict) else None
    objects = decompose_scene(scene, ds)
    expected = result.n_objects or (result.sequence or {}).get("n_objects") or 0
    if expected and len(objects) != expected:
        log.warning(
            "the decomposition has %d objects but the result was planned with %d: "
            "showing the path without the continuation",
            len(objects),
            expected,
        )
        return None
    return objects


def result_title(result, scene, where: str = "") -> str:
    """The page title of a result: its scene's name (and seed), else the file's stem, and
    its status: "tool-extraction seed 3: solved"."""
    name = scene.name or (Path(where).stem if where and where != "view_result" else "result")
    seed = getattr(scene, "seed", None)
    if seed is not None and f"seed{seed}" not in name.replace(" ", ""):
        name = f"{name} seed {seed}"
    return f"{name}: {result.status.value}"


def view_result(
    result_or_path,
    *,
    html=None,
    wait: bool = True,
    show_interpolation: bool = True,
    settings: PlaybackSettings | None = None,
    meshcat=None,
    on_url=None,
):
    """Show a saved result: a `Result` or the path of its JSON (`Result.save`).

    Rebuilds the scene, the robot and, when the result has stages and ``show_interpolation``,
    the decomposition (with ``result.settings["decomposition"]`` if recorded). With ``html``
    writes the animation there and returns its Path; otherwise draws it in Meshcat (``meshcat``
    or a new server), logs the URL (and passes it to ``on_url``, e.g. to print it) and, with
    ``wait``, blocks until Ctrl-C; returns the Meshcat.
    """
    from ccdrake.result import Result

    if isinstance(result_or_path, Result):
        result = result_or_path
    elif isinstance(result_or_path, (str, Path)):
        result = Result.load(result_or_path)
    else:
        raise ProblemError(
            f"view_result needs a Result or the path of a result JSON; got "
            f"{type(result_or_path).__name__}"
        )
    where = str(result_or_path) if isinstance(result_or_path, (str, Path)) else "view_result"
    if result.path is None:
        raise ProblemError(f"{where}: key 'path': the result ({result.status.value}) has no "
                           "path to show")
    import numpy as np

    bad = np.argwhere(~np.isfinite(np.asarray(result.path, dtype=float)))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise ProblemError(f"{where}: key 'path[{i}][{j}]': the path has {len(bad)} non-finite "
                           "entry(ies) (null in the file); nothing to show")
    scene = result.scene_object()
    from ccdrake.robots import build_robot

    robot = build_robot(scene)
    stages = result.stages or None
    objects = None
    if show_interpolation and stages and any(s.kind == "interpolate" for s in stages):
        objects = _decomposition_for(result, scene)
        if objects is None:
            stages = None
    options = {
        "robot": robot,
        "stages": stages,
        "objects": objects,
        "show_interpolation": show_interpolation,
        "shaping": _shaping_from_settings(result.settings or {}),
        "settings": settings,
    }
    if html is not None:
        return export_html(scene, result.path, html, title=result_title(result, scene, where),
                           **options)
    if meshcat is None:
        from pydrake.geometry import StartMeshcat

        meshcat = StartMeshcat()
    animate(scene, result.path, meshcat=meshcat, **options)
    log.info("meshcat is showing the result at %s", meshcat.web_url())
    if on_url is not None:
        on_url(meshcat.web_url())
    if wait:
        log.info("press Ctrl-C to stop")
        try:
            while True:
                time.sleep(0.5)
        except KeyboardInterrupt:
            log.info("stopped")
    return meshcat


__all__ = [
    "Playback",
    "PlaybackSettings",
    "Segment",
    "animate",
    "export_html",
    "external_references",
    "interpolated_leaf_object",
    "make_playback",
    "resample",
    "resample_arcs",
    "sphere_directions",
    "view_result",
]
