"""One exception tree for misuse (bad input, unknown settings).

Outcomes of a planning problem itself (start in collision, infeasible, limits hit) are not
exceptions: they come back as a status on the result, as OMPL's PlannerStatus does.
"""

from __future__ import annotations


class CcdrakeError(Exception):
    """Base class of every error ccdrake raises on purpose."""


class ProblemError(CcdrakeError, ValueError):
    """Bad input data: wrong shape, NaN, degenerate geometry, missing file, bad scene key."""


class SettingsError(CcdrakeError, ValueError):
    """A settings value out of range, or an unknown settings key."""


class SolverNotFound(CcdrakeError, LookupError):
    """A solver name that is not known or whose backend is not installed."""
