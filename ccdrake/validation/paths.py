"""Paths as the validator reads them: checked input, linear and car-arc interpolation, the
car's kinematic checks and joint-limit excess."""

from __future__ import annotations

import numpy as np

from ccdrake.errors import ProblemError
from ccdrake.validation.results import ValidationSettings, Violation


def _interp(path: np.ndarray, u: np.ndarray) -> np.ndarray:
    T = path.shape[0]
    i = np.minimum(np.floor(u).astype(np.int64), T - 2)
    s = (u - i)[:, None]
    return path[i] + s * (path[i + 1] - path[i])


def arc_motion(path: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Car configurations (m, 3) at path parameters u along the arcs between (T, 3) waypoints.

    Built independently of the planner's formulas: the arc of a step is the rotation by
    ``dtheta`` about the centre c that maps the pose at q_t to the slip-free end point
    ``p_t + l u_phi`` (c solves ``(I - Rot(dtheta)) c = p' - Rot(dtheta) p_t``); a straight
    segment when ``|dtheta| < 1e-9``. The residual slip ``s n_phi`` is added in proportion to
    the fraction of the step, so the motion ends at q_{t+1}.
    """
    T = path.shape[0]
    i = np.minimum(np.floor(u).astype(np.int64), T - 2)
    lam = np.clip(u - i, 0.0, 1.0)
    p0, p1 = path[i, :2], path[i + 1, :2]
    th0 = path[i, 2]
    dth = _wrap(path[i + 1, 2] - th0)
    phi = th0 + 0.5 * dth
    e_u = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    e_n = np.stack([-np.sin(phi), np.cos(phi)], axis=1)
    d = p1 - p0
    lon = np.einsum("ij,ij->i", d, e_u)
    lat = np.einsum("ij,ij->i", d, e_n)
    end = p0 + lon[:, None] * e_u
    straight = np.abs(dth) < 1e-9
    out = np.empty((u.shape[0], 3))
    out[:, 2] = th0 + lam * dth
    # Straight steps.
    out[:, :2] = p0 + lam[:, None] * (end - p0)
    k = np.flatnonzero(~straight)
    if k.size:
        c, s = np.cos(dth[k]), np.sin(dth[k])
        # Rot(dth) p0 and the centre from the 2x2 system (I - Rot) c = end - Rot p0.
        rp = np.stack([c * p0[k, 0] - s * p0[k, 1], s * p0[k, 0] + c * p0[k, 1]], axis=1)
        rhs = end[k] - rp
        a11, a12, a21, a22 = 1 - c, s, -s, 1 - c
        det = a11 * a22 - a12 * a21
        cx = (a22 * rhs[:, 0] - a12 * rhs[:, 1]) / det
        cy = (-a21 * rhs[:, 0] + a11 * rhs[:, 1]) / det
        r = p0[k] - np.stack([cx, cy], axis=1)
        ca, sa = np.cos(lam[k] * dth[k]), np.sin(lam[k] * dth[k])
        out[k, 0] = cx + ca * r[:, 0] - sa * r[:, 1]
        out[k, 1] = cy + sa * r[:, 0] + ca * r[:, 1]
    out[:, :2] += (lam * lat)[:, None] * e_n
    return out


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles to [-pi, pi): the turn of a step is the wrapped heading difference (the heading
    is an angle; a path may store it unwrapped or not)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _car_kinematics(P: np.ndarray, R: float, reverse: bool, st: ValidationSettings):
    """Per-step kinematic violations of a car path (in step order), max |slip| (m) and max
    curvature times R."""
    T = P.shape[0]
    d = np.diff(P[:, :2], axis=0)
    dth = _wrap(np.diff(P[:, 2]))
    phi = P[:-1, 2] + 0.5 * dth
    lon = np.cos(phi) * d[:, 0] + np.sin(phi) * d[:, 1]
    slip = np.abs(-np.sin(phi) * d[:, 0] + np.cos(phi) * d[:, 1])
    need = 2.0 * R * np.abs(np.sin(0.5 * dth))
    excess = need - np.abs(lon)
    with np.errstate(divide="ignore", invalid="ignore"):  # steps under 1 mm: no curvature
        ratio = np.where((need > 0) & (np.hypot(d[:, 0], d[:, 1]) >= 1e-3), need / np.abs(lon), 0.0)
    checks = [
        ("slip", slip, slip > st.slip_tolerance),
        ("curvature", excess, excess > st.curvature_tolerance),
        ("turn", np.abs(dth), np.abs(dth) >= np.pi - 1e-9),
    ]
    if not reverse:
        checks.append(("reverse", -lon, -lon > st.slip_tolerance))
    out = []
    for kind, amount, bad in checks:
        for t in np.flatnonzero(bad):
            out.append(Violation(kind, t / (T - 1), int(t), ("car",), float(amount[t]),
                                 P[t].copy()))
    out.sort(key=lambda v: (v.waypoint, v.kind))
    return out, float(slip.max(initial=0.0)), float(ratio.max(initial=0.0))


def _limit_excess(Q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    return np.maximum(np.maximum(lower - Q, Q - upper), 0.0)


def _as_path(path, n: int) -> np.ndarray:
    where = "validate"
    if hasattr(path, "path") and not isinstance(path, np.ndarray):
        where = getattr(path, "source", "") or "validate: the result"
        path = path.path
    if path is None:
        raise ProblemError(f"{where}: key 'path': the result has no path")
    try:
        P = np.asarray(path, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ProblemError(
            f"{where}: path must be a (T, {n}) array of numbers; got {type(path).__name__} "
            f"({exc})"
        ) from None
    if P.ndim == 1 and P.shape[0] == n:
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] != n or P.shape[0] < 1:
        raise ProblemError(
            f"{where}: path must be a (T, {n}) array with T >= 1; got shape {np.shape(P)}"
        )
    bad = np.argwhere(~np.isfinite(P))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise ProblemError(
            f"{where}: key 'path[{i}][{j}]': path has non-finite entries ({bad.shape[0]}; "
            f"this one is {P[i, j]})"
        )
    return P

