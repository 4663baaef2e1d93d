"""The playback of a run as data (no Meshcat): a timeline of segments over the stages.

`make_playback` turns a path, or a `Result`'s stages (each with its recorded environment), into
a `Playback`: one `Segment` per stage of the continuation (which objects are fixed, pending and
being glued at which alpha, the stage's path resampled at constant speed, its ghosts), then the
final path. `ccdrake.viz.meshcat` draws it; tests check it without a viewer.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from dataclasses import dataclass, field

import numpy as np

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.settings import check_fields

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PlaybackSettings:
    """How `animate` lays out and draws the animation.

    fps : frames per second of the recording, 1/s (default 30).
    speed : joint-space speed of the final path when ``duration`` is None, rad/s (metres per
        second for the car's x, y), Euclidean norm over the joints (default 0.6).
    min_duration : shortest playing time of the final path, s (default 2.0).
    hold : pause at the start and at the end of the final path, s (default 0.5).
    stage_duration : time given to each stage of the continuation, s (default 1.0).
    max_continuation : the whole continuation phase is shortened to at most this, s
        (default 40.0); each stage gets at least 2 frames.
    ghosts : robot copies drawn along each stage's path, evenly spaced in joint-space arc
        length (its start, middle and end with 3), 0 to disable (default 3: more overlap
        into a blur).
    role : robot and obstacle geometry drawn: "illustration" (visual shapes, the robot's and the
        attached object's visual geometry) or "proximity" (the exact collision shapes the
        validator checks) (default "illustration").
    n_rays : rays cast to find the boundary of an interpolated leaf object, >= 20 (default 642).
    ray_tol : bisection tolerance along each ray, m (default 1e-5).
    """

    fps: float = 30.0
    speed: float = 0.6
    min_duration: float = 2.0
    hold: float = 0.5
    stage_duration: float = 1.0
    max_continuation: float = 40.0
    ghosts: int = 3
    role: str = "illustration"
    n_rays: int = 642
    ray_tol: float = 1e-5

    _CHOICES = {"role": ("illustration", "proximity")}

    def __post_init__(self) -> None:
        check_fields(self)  # types (ccdrake.settings); ranges below
        for name in ("fps", "speed", "stage_duration", "max_continuation", "ray_tol"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise SettingsError(
                    f"PlaybackSettings.{name} must be a finite number > 0; got {v!r}"
                )
        for name in ("min_duration", "hold"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise SettingsError(
                    f"PlaybackSettings.{name} must be a finite number >= 0 (s); got {v!r}"
                )
        if not (isinstance(self.ghosts, int) and 0 <= self.ghosts <= 50):
            raise SettingsError(
                f"PlaybackSettings.ghosts must be an int in [0, 50]; got {self.ghosts!r}"
            )
        if self.role not in ("illustration", "proximity"):
            raise SettingsError(
                f"PlaybackSettings.role must be 'illustration' or 'proximity'; got {self.role!r}"
            )
        if not (isinstance(self.n_rays, int) and self.n_rays >= 20):
            raise SettingsError(
                f"PlaybackSettings.n_rays must be an int >= 20; got {self.n_rays!r}"
            )

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True, eq=False)
class Segment:
    """A stretch of the animation: frames ``[first, first + n_frames)``.

    kind : "stage" (one stage of the continuation) or "path" (the final path).
    label : readable description ("stage 4/12: leaf set 2, alpha 0.40").
    stage : index into the stages given to `animate` (None for the final path).
    alpha : the stage's schedule parameter, `StageRecord.alpha` (NaN for the final path).
    fixed : objects drawn as the fixed environment (indices into ``objects``).
    pending : objects not glued yet (drawn as wireframe).
    interpolated : (parent, leaf) pairs whose growing leaf object is drawn.
    alphas : the alpha of each of those pairs (`StageRecord.alphas`; the planner's "front"
        schedule gives each leaf its own), else ``alpha`` for all.
    ghosts : (G, n) configurations of the ghost robots, or an empty (0, n) array.
    """

    kind: str
    label: str
    first: int
    n_frames: int
    stage: int | None = None
    alpha: float = float("nan")
    fixed: tuple[int, ...] = ()
    pending: tuple[int, ...] = ()
    interpolated: tuple[tuple[int, int], ...] = ()
    alphas: tuple[float, ...] = ()
    ghosts: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))


@dataclass(frozen=True, eq=False)
class Playback:
    """The whole animation, before it is written to Meshcat.

    fps : frames per second. q : (F, n) robot configuration of each frame. segments : in order,
    covering frames 0..F-1 without gaps.
    """

    fps: float
    q: np.ndarray
    segments: tuple[Segment, ...]

    @property
    def n_frames(self) -> int:
        return int(self.q.shape[0])

    @property
    def duration(self) -> float:
        """Playing time, s (the last frame is shown at (F - 1) / fps)."""
        return (self.n_frames - 1) / self.fps

    def summary(self) -> str:
        lines = [f"{self.n_frames} frames at {self.fps:g} fps ({self.duration:.1f} s):"]
        for s in self.segments:
            lines.append(f"  {s.first / self.fps:6.2f} s  {s.label}")
        return "\n".join(lines)


def _as_path(path, n: int, what: str) -> np.ndarray:
    P = np.asarray(path, dtype=float)
    if P.ndim == 1 and P.shape[0] == n:
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] != n or P.shape[0] < 1 or not np.all(np.isfinite(P)):
        raise ProblemError(
            f"{what} must be a finite (T, {n}) array of configurations with T >= 1; "
            f"got shape {np.shape(path)}"
        )
    return P


def resample(path: np.ndarray, n_samples: int) -> np.ndarray:
    """``n_samples`` configurations along a piecewise-linear joint path, evenly spaced in
    joint-space arc length (constant speed), first and last waypoints included. (n_samples, n)."""
    P = np.asarray(path, dtype=float)
    if n_samples < 1:
        raise ProblemError(f"resample needs n_samples >= 1; got {n_samples}")
    if P.shape[0] == 1 or n_samples == 1:
        return np.repeat(P[:1], n_samples, axis=0)
    seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if cum[-1] <= 0.0:
        return np.repeat(P[:1], n_samples, axis=0)
    s = np.linspace(0.0, cum[-1], n_samples)
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, P.shape[0] - 2)
    w = np.where(seg[i] > 0, (s - cum[i]) / np.where(seg[i] > 0, seg[i], 1.0), 0.0)
    return P[i] + w[:, None] * (P[i + 1] - P[i])


def resample_arcs(path: np.ndarray, n_samples: int) -> np.ndarray:
    """``n_samples`` car configurations along the arcs of a (T, 3) nonholonomic path, evenly
    spaced in driven distance (plus a little heading, so turns on the spot still play);
    first and last waypoints included. (n_samples, 3)."""
    from ccdrake.nonholonomic import resample as arc_resample

    P = np.asarray(path, dtype=float)
    if n_samples < 1:
        raise ProblemError(f"resample_arcs needs n_samples >= 1; got {n_samples}")
    if P.shape[0] == 1 or n_samples == 1:
        return np.repeat(P[:1], n_samples, axis=0)
    return arc_resample(P, max(n_samples, 2), heading_weight=0.05)[:n_samples]


def _stage_sets(stages, n_objects: int | None):
    """Per stage: (fixed, pending, interpolated pairs): the recorded environment of the stage
    (`StageRecord.fixed`), or for results without it, derived from the stage list alone.

    A leaf of an interpolate stage is "current" there, "pending" before its first stage and
    "fixed" after its leaf set's stages; every object that is never a leaf is fixed throughout.
    Stages of kind "initial" have every leaf pending; "final" and "refine" have all fixed.
    """
    pairs_of = []
    for i, st in enumerate(stages):
        pairs = []
        if st.kind == "interpolate":
            for item in st.interpolated or ():
                if len(item) != 2:
                    raise ProblemError(
                        f"stage {i}: each interpolated entry must be [parent, leaf]; got {item!r}"
                    )
                p, q = int(item[0]), int(item[1])
                if n_objects is not None and not (0 <= p < n_objects and 0 <= q < n_objects):
                    raise ProblemError(
                        f"stage {i}: interpolated pair [{p}, {q}] is out of range for "
                        f"{n_objects} objects (was the decomposition built with other settings?)"
                    )
                pairs.append((p, q))
        pairs_of.append(tuple(pairs))
    all_leaves = {q for pairs in pairs_of for _, q in pairs}
    everything = set(range(n_objects)) if n_objects is not None else set()
    out = []
    seen: set[int] = set()
    for st, pairs in zip(stages, pairs_of):
        current = {q for _, q in pairs}
        if st.kind == "initial":
            pending = set(all_leaves)
        elif st.kind == "interpolate":
            pending = all_leaves - seen - current
        else:
            pending = set()
        fixed = everything - current - pending
        if getattr(st, "fixed", None) is not None:  # recorded with the stage (its Environment)
            fixed = {int(i) for i in st.fixed}
            pending = everything - fixed - current
        out.append((tuple(sorted(fixed)), tuple(sorted(pending)), pairs))
        seen |= current
    return out


def _pair_alphas(stage, pairs, index: int) -> tuple[float, ...]:
    """The alpha of each interpolated pair of a stage: ``stage.alphas`` when recorded (one per
    pair, or one for all), else ``stage.alpha``."""
    alphas = getattr(stage, "alphas", None)
    if not pairs:
        return ()
    if alphas is None or len(alphas) == 0:
        return (float(stage.alpha),) * len(pairs)
    if len(alphas) == 1:
        return (float(alphas[0]),) * len(pairs)
    if len(alphas) != len(pairs):
        raise ProblemError(
            f"stage {index}: {len(alphas)} alphas for {len(pairs)} interpolated pairs; "
            "expected one per pair"
        )
    return tuple(float(a) for a in alphas)


def make_playback(
    path,
    *,
    n_dof: int,
    stages=None,
    n_objects: int | None = None,
    duration: float | None = None,
    show_interpolation: bool = True,
    settings: PlaybackSettings | None = None,
    arcs: bool = False,
) -> Playback:
    """Lay out the animation: the continuation segments (when stages are given and
    ``show_interpolation``), then hold, the final path at constant joint-space speed, hold.

    ``duration`` (s) is the playing time of the final path (default: its joint-space length
    over ``settings.speed``, at least ``settings.min_duration``). ``arcs``: the paths are a
    nonholonomic car's (T, 3) and play along their arcs (`resample_arcs`).
    """
    st = settings or PlaybackSettings()
    resample_path = resample_arcs if arcs else resample
    P = _as_path(path, n_dof, "path")
    fps = float(st.fps)
    qs: list[np.ndarray] = []
    segments: list[Segment] = []
    frame = 0
    shown = (
        [(i, s) for i, s in enumerate(stages or ()) if getattr(s, "path", None) is not None]
        if show_interpolation
        else []
    )
    if shown:
        sets = _stage_sets([s for _, s in shown], n_objects)
        per = min(st.stage_duration, st.max_continuation / len(shown))
        n_stage = max(2, round(per * fps))
        for j, ((i, s), (fixed, pending, pairs)) in enumerate(zip(shown, sets)):
            SP = _as_path(s.path, n_dof, f"stage {i} path")
            ghosts = resample(SP, st.ghosts) if st.ghosts else np.zeros((0, n_dof))
            alphas = _pair_alphas(s, pairs, i)
            where = f"leaf set {s.leaf_set + 1}, " if s.leaf_set is not None else ""
            if alphas and not np.allclose(alphas, s.alpha):
                what = f"tau {s.alpha:.2f}, alpha {min(alphas):.3f}..{max(alphas):.3f}"
            else:
                what = f"alpha {s.alpha:.2f}"
            label = f"stage {j + 1}/{len(shown)}: {s.kind}, {where}{what}"
            segments.append(
                Segment(
                    "stage",
                    label,
                    frame,
                    n_stage,
                    i,
                    float(s.alpha),
                    fixed,
                    pending,
                    pairs,
                    alphas,
                    ghosts,
                )
            )
            qs.append(resample_path(SP, n_stage))
            frame += n_stage
    length = float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum()) if P.shape[0] > 1 else 0.0
    if duration is None:
        play = max(st.min_duration, length / st.speed)
    else:
        if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
            raise SettingsError(
                f"duration must be a finite number of seconds > 0; got {duration!r}"
            )
        play = float(duration)
    n_hold = round(st.hold * fps)
    n_play = max(2, round(play * fps) + 1)
    n_final = n_hold + n_play + n_hold
    qs.append(np.repeat(P[:1], n_hold, axis=0))
    qs.append(resample_path(P, n_play))
    qs.append(np.repeat(P[-1:], n_hold, axis=0))
    segments.append(
        Segment(
            "path",
            f"final path ({P.shape[0]} waypoints, joint-space length {length:.2f})",
            frame,
            n_final,
            fixed=tuple(range(n_objects or 0)),
        )
    )
    return Playback(fps, np.vstack(qs), tuple(segments))
