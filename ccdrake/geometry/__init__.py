"""Pure numpy geometry: convex polytopes, exact SDF, SDF interpolation, intersection.

No pydrake import anywhere below this package. Sign convention: positive outside, negative inside.
"""

from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.interpolate import (
    ExponentialShaping,
    LinearShaping,
    Shaping,
    interpolated_sdf,
)
from ccdrake.geometry.intersect import intersects, polytope_distance

__all__ = [
    "ConvexObject",
    "ExponentialShaping",
    "LinearShaping",
    "Shaping",
    "interpolated_sdf",
    "intersects",
    "polytope_distance",
]
