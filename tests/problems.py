"""Named tiny geometry used by several test files."""

from __future__ import annotations

import itertools

import numpy as np

from ccdrake.geometry import ConvexObject


def box(lo, hi, rotation=None, name=""):
    """Box [lo, hi] as a ConvexObject, optionally rotated about its centre."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array(list(itertools.product(*zip(lo, hi, strict=True))))
    if rotation is not None:
        mid = 0.5 * (lo + hi)
        corners = (corners - mid) @ np.asarray(rotation).T + mid
    return ConvexObject.from_points(corners, name=name)
