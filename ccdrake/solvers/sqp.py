r"""Trust-region SQP with an l1 exact penalty (TrajOpt style) over an `NlpModel`.

Used by the planner to solve each subproblem (eq. 8 of the paper) of the continuation
(Algorithm 2): the paper solves the subproblem "by SQP, linearizing the problem", each QP by
an ADMM. The scheme is TrajOpt's (Schulman et al., "Motion planning with sequential convex
optimization and convex collision checking", IJRR 2014, Alg. 1), with the changes below that
made it converge on face-against-face contacts at millimetre clearances.

Subproblem at an iterate x (one "trial")
----------------------------------------
With the cost model ``f + g'dx + 1/2 dx'H dx`` (H PSD) and the constraints linearised as
``lo <= c + J dx <= hi``, solve the convex QP in ``(dx, s)``::

    minimize    1/2 dx'H dx + g'dx + mu * sum(s)
    subject to  lo - c <= J dx + s_lo - s_hi <= hi - c        (one row per constraint)
                max(lower - x, -r) <= dx <= min(upper - x, r)  (trust region and bounds)
                s >= 0

with an elastic slack on the side of each row that is violated at x (``elastic="violated"``;
rows met at x stay hard, and dx = 0 meets them) or on every finite side (``"all"``, TrajOpt's
hinge on every row): either way the QP is feasible. At its solution ``mu * sum(s)`` is the l1
violation of the linearised constraints, so the QP minimises the model of the merit ::

    phi(x) = f(x) + mu * sum_i [max(lo_i - c_i(x), 0) + max(c_i(x) - hi_i, 0)].

The model Hessian is the cost's only (constraint curvature is ignored, as in TrajOpt).
``ratio = (phi(x) - phi(x + dx)) / (phi(x) - model(dx))``: accept when ``ratio >=
accept_ratio`` (grow r when ``ratio >= grow_ratio`` and the step reached the trust region),
else shrink r and re-solve at the same x. Variable bounds are hard.

What ends an inner loop (fixed mu), and why
-------------------------------------------
* **stationary**: the predicted merit reduction is below ``cost_rtol * max(1, |f|)`` (relative
  to the COST f, not to the merit: with mu in the thousands the merit is dominated by the
  penalty term and a merit-relative test stops while the violation is still large) and the
  step did not reach the trust region. A step that reached it is always tried: an earlier
  version "expanded" r instead, which cycled with the rejection that followed (expand, reject,
  shrink, expand) until the iteration limit.
* **small change / small step** after an accepted step inside the trust region.
* **collapsed**: r below ``min_trust_radius``. With penalty steering, a collapse while infeasible
  ends the solve (TRUST_REGION_COLLAPSED): mu already grew where the model asked for it, so the
  collapse shows a model that disagrees with the problem, which a larger mu only repeats.
* **feasible** (``stop_when_feasible``): the first accepted iterate with violation <=
  ``constraint_tol`` ends the solve. The planner sets it for intermediate stages of the
  continuation, which only need a path from which the next stage can start; the final stage
  refines the cost to ``cost_rtol``.

Then: feasible -> CONVERGED (TRUST_REGION_COLLAPSED if it ended by collapse); else mu grows by
``penalty_growth`` up to ``max_penalty``, beyond which the status is INFEASIBLE.

Penalty steering. mu starts at ``penalty`` (cost units per metre of violation), usually far
below the constraints' multipliers, and the classic rule (grow mu only when an inner loop ends
infeasible) spends a whole inner loop per factor of 10. With ``steer_penalty``, a QP step that
stayed inside the trust region yet kept more than ``steer_fraction`` of the linearised
violation shows that the model prefers paying mu to moving: mu grows at once and the QP is
re-solved at the same x (only its linear term changes), as in the steering rules of Byrd,
Nocedal and Waltz (2008). A linearisation that cannot be made feasible (a row whose gradient
vanishes) then reaches ``max_penalty`` within a few QPs and ends INFEASIBLE quickly.

QP backends and the banded structure
------------------------------------
``qp_solver="admm"`` uses `ccdrake.solvers.backends` over `ccdrake.solvers.admm.AdmmWorkspace`:
re-solves at the same x only update the bound vectors and the penalty (no refactorisation)
and continue from the previous iterate. The QP variables are ordered so that each slack sits
right after the last variable its row touches ("interleaved"): for the path problem
(waypoint-major variables, each collision row on one or two neighbouring waypoints,
smoothness coupling neighbours) ``K = P + sigma I + A'RA`` stays banded. ``"osqp"`` and
``"clarabel"`` call Drake's solvers on the same matrices (for cross-checks).
"""

from __future__ import annotations

import dataclasses
import enum
import logging
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np
import scipy.sparse as sp

from ccdrake.errors import ProblemError, SettingsError, SolverNotFound
from ccdrake.settings import check_fields  # reliability hook
from ccdrake.solvers.admm import ADMMSettings
from ccdrake.solvers.backends import QP_SOLVERS, make_backend
from ccdrake.solvers.nlp import Rows
from ccdrake.solvers.qp import QPProblem

__all__ = [
    "QP_SOLVERS",
    "NlpModel",
    "SQPSettings",
    "Sqp",
    "SqpResult",
    "SqpStatus",
]

logger = logging.getLogger(__name__)

_SLACK_ORDERS = ("interleaved", "last")
_ELASTIC = ("violated", "all")
_HIT = 0.99  # a step with |dx|_inf >= _HIT * r "reached" the trust region


# --------------------------------------------------------------------------------------------
# The problem interface.
# --------------------------------------------------------------------------------------------


@runtime_checkable
class NlpModel(Protocol):
    """A nonlinear program in the matrix form the SQP iterates on.

    Attributes
    ----------
    n : int
        Number of variables.
    lower, upper : (n,) float arrays
        Variable bounds (``-inf`` / ``+inf`` allowed; ``lower == upper`` fixes a variable).
        They are enforced exactly: the start is clipped into them and every step keeps them.

    Methods
    -------
    cost(x) -> (value, grad, hess)
        ``value`` float, ``grad`` (n,), ``hess`` scipy.sparse (n, n) symmetric PSD model
        Hessian (exact for quadratic costs, a quasi-Newton model otherwise). Returning the
        same object on every call is allowed (and cheaper).
    constraints(x) -> Rows or (c, J, lo, hi)
        Linearisation at x: after a step dx the rows mean ``lo <= c + J dx <= hi``; ``c``,
        ``lo``, ``hi`` (R,), ``J`` scipy.sparse (R, n). R may change between calls (collision
        rows come and go); rows with ``lo == hi`` are equalities, ``+-inf`` a missing side.
        A `ccdrake.solvers.nlp.Rows` may carry ``keys`` ((R,) int64 identifying each row
        across calls), which lets the SQP warm-start the duals of a new linearisation.
    """

    n: int
    lower: np.ndarray
    upper: np.ndarray

    def cost(self, x: np.ndarray) -> tuple[float, np.ndarray, sp.spmatrix]: ...

    def constraints(self, x: np.ndarray
                    ) -> tuple[np.ndarray, sp.spmatrix, np.ndarray, np.ndarray]: ...


# --------------------------------------------------------------------------------------------
# Settings, status, result.
# --------------------------------------------------------------------------------------------


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


@dataclass(frozen=True)
class SQPSettings:
    """Settings of the trust-region SQP; the field docs are the list of defaults.

    Lengths are in variable units (rad for joints, m for a point robot); the constraint
    tolerance is in constraint units (m for signed distances).
    """

    max_iter: int = 200
    """Maximum number of QP solves (trial steps, accepted or not), >= 1. Default 200."""
    trust_radius: float = 0.1
    """Initial trust-region half width r of the box |dx|_inf <= r (> 0, variable units);
    also the value r is reset to (at least) when the penalty grows. Default 0.1."""
    min_trust_radius: float = 1e-4
    """r below this ends the inner loop as collapsed (> 0, <= trust_radius). Default 1e-4."""
    max_trust_radius: float = 1.0
    """Largest r (>= trust_radius). Default 1.0."""
    shrink: float = 0.25
    """Factor on r after a rejected step, in (0, 1). Default 0.25."""
    grow: float = 2.0
    """Factor on r after a very good step that reached the trust region (>= 1). Default 2."""
    accept_ratio: float = 0.25
    """eta: accept a step when actual / predicted merit reduction >= eta, in (0, 1).
    Default 0.25 (TrajOpt's improve_ratio_threshold)."""
    grow_ratio: float = 0.75
    """Grow r when the ratio is at least this, in [accept_ratio, 1]. Default 0.75."""
    penalty: float = 10.0
    """Initial l1 penalty weight mu on constraint violations (> 0, cost units per constraint
    unit). Default 10 (TrajOpt's initial merit coefficient)."""
    penalty_growth: float = 10.0
    """Factor on mu when an inner loop ends infeasible (> 1). Default 10."""
    max_penalty: float = 1e6
    """Largest mu (>= penalty); an inner loop ending infeasible at this mu gives INFEASIBLE.
    Default 1e6."""
    constraint_tol: float = 1e-4
    """Largest constraint violation (inf-norm, constraint units: m) counted as feasible (> 0).
    Default 1e-4."""
    step_tol: float = 1e-6
    """An accepted step with |dx|_inf below this (inside the trust region) ends the inner loop
    (>= 0, variable units). Default 1e-6."""
    cost_rtol: float = 1e-6
    """A predicted or actual merit change below ``cost_rtol * max(1, |f|)`` (f: the cost) ends
    the inner loop (>= 0). Default 1e-6."""
    qp_solver: str = "admm"
    """QP backend: "admm" (ours, `AdmmWorkspace`), "osqp" or "clarabel" (through Drake).
    Unknown names raise SolverNotFound. Default "admm"."""
    admm: ADMMSettings = field(default_factory=lambda: ADMMSettings(polish=True))
    """Settings of the ADMM backend; with "osqp" its eps_abs / eps_rel / max_iter are passed
    to OSQP. Default ``ADMMSettings(polish=True)``: polishing makes the step exact on the
    guessed active set, so the predicted merit reduction (which weighs the linearised
    violation by mu) is not swamped by the ADMM's primal residual near convergence."""
    slack_order: str = "interleaved"
    """Placement of the slack variables among the QP variables: "interleaved" (each right
    after the last variable its row touches, keeps the KKT matrix banded) or "last" (all after
    dx). Default "interleaved"."""
    elastic: str = "violated"
    """Which rows get elastic slacks: "violated" (only the side of a row violated at x; rows
    met at x stay hard, which keeps the QP feasible since dx = 0 meets them, and leaves the
    QP without slacks near convergence, much easier for ADMM) or "all" (every finite side,
    TrajOpt's hinge on every row). Default "violated"."""
    verbose: bool = False
    """Log one line per trial at INFO level (otherwise DEBUG). Default False."""
    qp_margin: float = 0.0
    """Hard linearised inequality rows are tightened by up to this much (constraint units), so
    that an inexact QP solution (ADMM stops at its tolerance) does not land a hair outside the
    constraint and have its step rejected by the merit test for a violation the model never
    predicted. Rows closer than the margin to their bound at x are tightened only to x's own
    value, so dx = 0 stays feasible. It biases the solution inwards by up to the margin, so
    the default keeps the SQP exact; the planner sets 2e-5 m. >= 0. Default 0."""
    steer_penalty: bool = True
    """Grow mu inside the inner loop when a QP step inside the trust region keeps more than
    ``steer_fraction`` of the linearised violation (see the module docstring). Default True."""
    steer_fraction: float = 0.1
    """See ``steer_penalty``, in (0, 1). Default 0.1."""
    warm_duals: bool = False
    """Start the QP of a new linearisation from the duals the previous QP gave rows with the
    same key (`Rows.keys`, when the model gives them): the collision rows of
    neighbouring iterates are mostly the same contacts. Default False (measured no gain on the
    planner's families, benchmarks/README.md)."""
    stop_when_feasible: bool = False
    """End as CONVERGED at the first accepted iterate whose violation is within
    ``constraint_tol`` (the planner's intermediate stages). Default False."""
    dump_qps_to: str | os.PathLike | None = None
    """Folder where every QP is written as ``sqp_qp_<solve>_<trial>.npz`` with
    `QPProblem.save` (None disables). Default None."""

    def __post_init__(self) -> None:
        check_fields(self)  # ccdrake.settings: every field against its type (reliability hook)

        def need(ok: bool, name: str, what: str) -> None:
            if not ok:
                raise SettingsError(
                    f"SQPSettings.{name} must be {what}; got {getattr(self, name)!r}")

        def pos(name: str) -> None:
            v = getattr(self, name)
            need(isinstance(v, (int, float, np.number)) and not isinstance(v, bool)
                 and np.isfinite(v) and v > 0, name, "a finite number > 0")

        def nonneg(name: str) -> None:
            v = getattr(self, name)
            need(isinstance(v, (int, float, np.number)) and not isinstance(v, bool)
                 and np.isfinite(v) and v >= 0, name, "a finite number >= 0")

        need(_is_int(self.max_iter) and self.max_iter >= 1, "max_iter", "an int >= 1")
        for name in ("trust_radius", "min_trust_radius", "max_trust_radius", "penalty",
                     "max_penalty", "constraint_tol", "shrink", "grow", "penalty_growth",
                     "accept_ratio", "grow_ratio"):
            pos(name)
        nonneg("step_tol")
        nonneg("cost_rtol")
        nonneg("qp_margin")
        need(self.min_trust_radius <= self.trust_radius, "min_trust_radius",
             f"<= trust_radius = {self.trust_radius}")
        need(self.max_trust_radius >= self.trust_radius, "max_trust_radius",
             f">= trust_radius = {self.trust_radius}")
        need(self.shrink < 1.0, "shrink", "in (0, 1)")
        need(self.grow >= 1.0, "grow", ">= 1")
        need(self.accept_ratio < 1.0, "accept_ratio", "in (0, 1)")
        need(self.accept_ratio <= self.grow_ratio <= 1.0, "grow_ratio",
             f"in [accept_ratio = {self.accept_ratio}, 1]")
        need(self.penalty_growth > 1.0, "penalty_growth", "> 1")
        need(self.max_penalty >= self.penalty, "max_penalty", f">= penalty = {self.penalty}")
        if not isinstance(self.qp_solver, str) or self.qp_solver not in QP_SOLVERS:
            raise SolverNotFound(
                f"SQPSettings.qp_solver must be one of {list(QP_SOLVERS)}; got {self.qp_solver!r}")
        need(isinstance(self.admm, ADMMSettings), "admm", "an ADMMSettings")
        need(self.slack_order in _SLACK_ORDERS, "slack_order", f"one of {list(_SLACK_ORDERS)}")
        need(self.elastic in _ELASTIC, "elastic", f"one of {list(_ELASTIC)}")
        need(isinstance(self.verbose, (bool, np.bool_)), "verbose", "a bool")
        need(isinstance(self.steer_penalty, (bool, np.bool_)), "steer_penalty", "a bool")
        need(isinstance(self.warm_duals, (bool, np.bool_)), "warm_duals", "a bool")
        need(isinstance(self.stop_when_feasible, (bool, np.bool_)), "stop_when_feasible",
             "a bool")
        need(0.0 < self.steer_fraction < 1.0, "steer_fraction", "in (0, 1)")
        need(self.dump_qps_to is None or isinstance(self.dump_qps_to, (str, os.PathLike)),
             "dump_qps_to", "None or a folder path")

    def as_dict(self) -> dict[str, Any]:
        """All fields as a plain dict (nested ADMM settings as a dict), for benchmark logs."""
        d = dataclasses.asdict(self)
        if d["dump_qps_to"] is not None:
            d["dump_qps_to"] = os.fspath(d["dump_qps_to"])
        return d

    @classmethod
    def from_options(cls, options: dict[str, Any],
                     base: SQPSettings | None = None) -> SQPSettings:
        """``base`` with fields replaced from ``options``; ``"admm.<field>"`` keys set fields of
        the nested ADMMSettings. Unknown keys raise SettingsError."""
        base = base or cls()
        names = {f.name for f in dataclasses.fields(cls)} - {"admm"}
        admm_opts = {k[5:]: v for k, v in options.items() if k.startswith("admm.")}
        own = {k: v for k, v in options.items() if not k.startswith("admm.")}
        unknown = sorted(set(own) - names)
        if unknown:
            raise SettingsError(f"Unrecognized SQP settings {unknown}; expected keys among "
                                f"{sorted(names)} or 'admm.<ADMMSettings field>'")
        fixed = {}
        for k, v in own.items():
            if isinstance(getattr(base, k), bool) and _is_int(v):
                v = bool(v)
            elif isinstance(getattr(base, k), float) and _is_int(v):
                v = float(v)
            fixed[k] = v
        if admm_opts:
            fixed["admm"] = ADMMSettings.from_options(admm_opts, base.admm)
        return dataclasses.replace(base, **fixed)


class SqpStatus(enum.Enum):
    """Outcome of an SQP solve."""

    CONVERGED = "converged"
    """Feasible (violation <= constraint_tol) and the step or the merit change became small."""
    INFEASIBLE = "infeasible"
    """The inner loop converged with violation > constraint_tol at the largest penalty."""
    ITERATION_LIMIT = "iteration_limit"
    """max_iter QP solves were used before convergence."""
    TRUST_REGION_COLLAPSED = "trust_region_collapsed"
    """r fell below min_trust_radius without an acceptable step (the model disagrees with the
    problem: wrong gradients, nonsmooth constraints, inaccurate QP solves); x may be feasible
    (see `SqpResult.feasible`)."""
    QP_FAILURE = "qp_failure"
    """The QP backend failed (non-convex Hessian, infeasible or unbounded QP, solver error)."""
    STOPPED = "stopped"
    """The callback returned True."""

    @property
    def success(self) -> bool:
        """True for CONVERGED only."""
        return self is SqpStatus.CONVERGED


@dataclass
class SqpResult:
    """Result of `SqpSolver.solve_model` (also `SqpSolver.last_details` after ``Solve``).

    ``x`` (n,) final iterate (inside the bounds); ``cost`` the model's cost at x;
    ``violation`` the largest constraint violation at x (constraint units);
    ``iterations`` QP solves; ``n_evals`` model evaluations (each is one ``cost`` plus one
    ``constraints`` call); ``penalty`` / ``trust_radius`` the final mu and r; ``history`` one
    dict per QP solve (keys: iter, merit, cost, violation, step_norm, trust_radius, penalty,
    qp_status, qp_iterations, qp_time, eval_time, accepted, n_rows, predicted, actual, ratio,
    build_time, event); ``timings`` seconds spent in qp (backend incl. its setup), build (our
    QP assembly), cost, constraints and total; ``message`` a human-readable reason;
    ``linear_solver`` the ADMM factorisation used last ("banded" / "lu") or the backend name;
    ``constraint_tol`` the feasibility tolerance used (for `feasible`).
    """

    x: np.ndarray
    status: SqpStatus
    cost: float
    violation: float
    iterations: int
    n_evals: int
    history: list[dict[str, Any]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    penalty: float = np.nan
    trust_radius: float = np.nan
    message: str = ""
    linear_solver: str = ""
    constraint_tol: float = np.nan

    @property
    def success(self) -> bool:
        """True when ``status`` is CONVERGED."""
        return self.status.success

    @property
    def feasible(self) -> bool:
        """True when the final violation is within ``constraint_tol`` (the one used)."""
        return bool(self.violation <= self.constraint_tol)


# --------------------------------------------------------------------------------------------
# Model evaluation.
# --------------------------------------------------------------------------------------------


@dataclass
class _Point:
    """The model evaluated at x (cost, gradient, Hessian, linearised rows, violation)."""

    x: np.ndarray
    f: float
    g: np.ndarray
    H: sp.spmatrix
    c: np.ndarray
    J: sp.csr_matrix
    lo: np.ndarray
    hi: np.ndarray
    viol_l1: float
    viol_max: float
    keys: np.ndarray | None = None


def _violation(c: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[float, float]:
    """(l1, inf) norms of the violation of ``lo <= c <= hi``."""
    if c.size == 0:
        return 0.0, 0.0
    with np.errstate(invalid="ignore"):
        v = np.maximum(lo - c, 0.0) + np.maximum(c - hi, 0.0)
    return float(v.sum()), float(v.max())


def _evaluate(model: NlpModel, x: np.ndarray, timings: dict[str, float]) -> _Point | None:
    """Evaluate and validate ``model`` at ``x``; None when a value is not finite."""
    n = x.size
    t0 = time.perf_counter()
    f, g, H = model.cost(x)
    t1 = time.perf_counter()
    rows = model.constraints(x)
    c, J, lo, hi = rows
    t2 = time.perf_counter()
    timings["cost"] += t1 - t0
    timings["constraints"] += t2 - t1
    f = float(f)
    g = np.asarray(g, dtype=np.float64).reshape(-1)
    if g.size != n:
        raise ProblemError(f"NlpModel.cost must return a gradient of .size = {n}. "
                           f"Got .size = {g.size} instead.")
    if not sp.issparse(H):
        H = sp.csr_matrix(np.asarray(H, dtype=np.float64))
    if H.shape != (n, n):
        raise ProblemError(f"NlpModel.cost must return a Hessian of shape {(n, n)}; "
                           f"got shape {H.shape}")
    c = np.asarray(c, dtype=np.float64).reshape(-1)
    R = c.size
    J = sp.csr_matrix(J) if sp.issparse(J) else sp.csr_matrix(np.asarray(J, dtype=np.float64)
                                                             .reshape(R, n))
    lo = np.asarray(lo, dtype=np.float64).reshape(-1)
    hi = np.asarray(hi, dtype=np.float64).reshape(-1)
    if J.shape != (R, n) or lo.size != R or hi.size != R:
        raise ProblemError(
            f"NlpModel.constraints must return c (R,), J (R, {n}), lo (R,), hi (R,) with one R; "
            f"got c {c.shape}, J {J.shape}, lo {lo.shape}, hi {hi.shape}")
    if np.any(lo > hi) or np.any(np.isnan(lo)) or np.any(np.isnan(hi)):
        i = int(np.flatnonzero(~(lo <= hi))[0])
        raise ProblemError(f"NlpModel.constraints must return lo <= hi (no NaN); got "
                           f"lo[{i}] = {lo[i]}, hi[{i}] = {hi[i]}")
    if not (np.isfinite(f) and np.all(np.isfinite(g)) and np.all(np.isfinite(c))
            and np.all(np.isfinite(J.data)) and np.all(np.isfinite(H.data))):
        return None
    l1, mx = _violation(c, lo, hi)
    keys = rows.keys if isinstance(rows, Rows) else None
    keys = None if keys is None or np.shape(keys) != (R,) else np.asarray(keys, dtype=np.int64)
    return _Point(x=x, f=f, g=g, H=H, c=c, J=J, lo=lo, hi=hi, viol_l1=l1, viol_max=mx, keys=keys)


# --------------------------------------------------------------------------------------------
# QP assembly.
# --------------------------------------------------------------------------------------------


class _Linearization:
    """The elastic QP of one iterate, built once and re-used by the trials at that iterate.

    QP variables are ``[dx (n); s_lo (nlo); s_hi (nhi)]`` in "natural" order, placed at
    positions ``pos`` of the QP vector. Rows: R constraint rows, n trust-region/bound rows,
    ns slack rows ``s >= 0``. Only the bound rows' limits and the slack cost change between
    trials at the same iterate.
    """

    def __init__(self, pt: _Point, slack_order: str, elastic: str, margin: float = 0.0) -> None:
        n = pt.x.size
        J = pt.J
        R = J.shape[0]
        if elastic == "all":
            rows_lo = np.flatnonzero(np.isfinite(pt.lo))
            rows_hi = np.flatnonzero(np.isfinite(pt.hi))
        else:  # only the side violated at x; rows met at x are hard (dx = 0 satisfies them)
            rows_lo = np.flatnonzero(pt.c < pt.lo)
            rows_hi = np.flatnonzero(pt.c > pt.hi)
        nlo, nhi = rows_lo.size, rows_hi.size
        ns = nlo + nhi
        N = n + ns
        if slack_order == "interleaved" and ns:
            nonempty = np.diff(J.indptr) > 0
            last = np.full(R, n, dtype=np.int64)  # empty rows: slacks at the end
            if J.nnz:
                last[nonempty] = np.maximum.reduceat(J.indices, J.indptr[:-1][nonempty])
            keys = np.concatenate([2 * np.arange(n), 2 * last[rows_lo] + 1,
                                   2 * last[rows_hi] + 1])
            order = np.argsort(keys, kind="stable")
            pos = np.empty(N, dtype=np.int64)
            pos[order] = np.arange(N)
        else:
            pos = np.arange(N)
        Jc = J.tocoo()
        pdx, pslo, pshi = pos[:n], pos[n:n + nlo], pos[n + nlo:]
        m = R + n + ns
        arow = np.concatenate([Jc.row, rows_lo, rows_hi, R + np.arange(n + ns)])
        acol = np.concatenate([pdx[Jc.col], pslo, pshi, pdx, pos[n:]])
        aval = np.concatenate([Jc.data, np.ones(nlo), -np.ones(nhi), np.ones(n + ns)])
        self.A = sp.csc_matrix((aval, (arow, acol)), shape=(m, N))
        Hc = pt.H.tocoo()
        self.P = sp.csc_matrix((Hc.data, (pdx[Hc.row], pdx[Hc.col])), shape=(N, N))
        self.l = np.empty(m)
        self.u = np.empty(m)
        self.l[:R] = pt.lo - pt.c
        self.u[:R] = pt.hi - pt.c
        if margin > 0:  # tighten hard one-sided rows, keeping dx = 0 feasible (see qp_margin)
            one_lo = np.isfinite(pt.lo) & ~np.isfinite(pt.hi)
            one_hi = np.isfinite(pt.hi) & ~np.isfinite(pt.lo)
            self.l[:R] += np.where(one_lo, np.clip(pt.c - pt.lo, 0.0, margin), 0.0)
            self.u[:R] -= np.where(one_hi, np.clip(pt.hi - pt.c, 0.0, margin), 0.0)
        self.l[R + n:] = 0.0
        self.u[R + n:] = np.inf
        self.q = np.zeros(N)
        self.q[pdx] = pt.g
        # Feasible primal start: dx = 0, slacks at the current violation.
        self.start = np.zeros(N)
        self.start[pslo] = np.maximum(pt.lo[rows_lo] - pt.c[rows_lo], 0.0)
        self.start[pshi] = np.maximum(pt.c[rows_hi] - pt.hi[rows_hi], 0.0)
        self.n, self.R, self.N, self.ns = n, R, N, ns
        self.pos_dx, self.pos_s = pdx, pos[n:]

    def problem(self, box_lo: np.ndarray, box_hi: np.ndarray, mu: float) -> QPProblem:
        """The QP for a trust-region box ``[box_lo, box_hi]`` on dx and penalty ``mu``."""
        R, n = self.R, self.n
        self.l[R:R + n] = box_lo
        self.u[R:R + n] = box_hi
        self.q[self.pos_s] = mu
        return QPProblem(P=self.P, q=self.q, A=self.A, l=self.l, u=self.u)


# --------------------------------------------------------------------------------------------
# The solver.
# --------------------------------------------------------------------------------------------


def _mapped_duals(duals, keys: np.ndarray, lin: _Linearization) -> np.ndarray | None:
    """Duals (lin's QP rows) for a new linearisation: the previous QP's dual of the row with the
    same key, 0 for new rows and for the trust-region and slack rows."""
    old_keys, old_y = duals
    if old_keys.size == 0 or keys.size == 0:
        return None
    order = np.argsort(old_keys, kind="stable")
    sk = old_keys[order]
    pos = np.clip(np.searchsorted(sk, keys), 0, sk.size - 1)
    hit = sk[pos] == keys
    y = np.zeros(lin.A.shape[0])
    y[:lin.R][hit] = old_y[order[pos[hit]]]
    return y


def _checked_start(model: NlpModel, x0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(lower, upper, x0) as flat float arrays; ProblemError on a wrong size or non-finite x0."""
    n = int(model.n)
    lower = np.asarray(model.lower, dtype=np.float64).reshape(-1)
    upper = np.asarray(model.upper, dtype=np.float64).reshape(-1)
    x0 = np.asarray(x0, dtype=np.float64).reshape(-1)
    if lower.size != n or upper.size != n:
        raise ProblemError(f"NlpModel.lower/upper must have .size = {n}; "
                           f"got {lower.size} and {upper.size}")
    if x0.size != n or not np.all(np.isfinite(x0)):
        raise ProblemError(f"x0 must be finite with .size = {n}. Got .size = {x0.size} "
                           f"(finite: {bool(np.all(np.isfinite(x0)))}) instead.")
    return lower, upper, x0


def _end_of_inner_loop(inner_end: str, violation: float, mu: float, r: float, s: SQPSettings):
    """What an ended inner loop (fixed mu) means: (status or None, message, mu, r, event).

    Feasible: done (CONVERGED, or TRUST_REGION_COLLAPSED). Infeasible at the largest penalty,
    or collapsed while steering: stop, since with steering mu already grows whenever the model
    prefers violation, so a collapse means the model itself is wrong (a kink, a new contact) and
    a larger mu only repeats it. Otherwise: grow mu, reset the radius, go on.
    """
    collapsed = inner_end == "collapsed"
    if violation <= s.constraint_tol:
        status = SqpStatus.TRUST_REGION_COLLAPSED if collapsed else SqpStatus.CONVERGED
        return status, f"feasible, inner loop ended: {inner_end}", mu, r, inner_end
    if mu >= s.max_penalty or (collapsed and s.steer_penalty):
        status = SqpStatus.TRUST_REGION_COLLAPSED if collapsed else SqpStatus.INFEASIBLE
        message = (f"violation {violation:.3e} > {s.constraint_tol:g} at the "
                   f"largest penalty {mu:g} (inner loop ended: {inner_end})")
        return status, message, mu, r, inner_end
    return (None, "", min(mu * s.penalty_growth, s.max_penalty), max(r, s.trust_radius),
            inner_end + "+penalty")


class Sqp:
    """The SQP of the module docstring; keeps its QP backend (and its ADMM workspace) across
    solves. ``Sqp(settings).solve(model, x0)`` -> `SqpResult`."""

    def __init__(self, settings: SQPSettings | None = None) -> None:
        if settings is not None and not isinstance(settings, SQPSettings):
            raise SettingsError(f"settings must be an SQPSettings; got {type(settings).__name__}")
        self.settings = settings or SQPSettings()
        self._backend = None
        self._backend_key = None
        self._n_solves = 0

    def _get_backend(self, settings: SQPSettings):
        key = (settings.qp_solver, settings.admm)
        if self._backend is None or self._backend_key != key:
            self._backend = make_backend(settings)
            self._backend_key = key
        return self._backend

    def solve(self, model: NlpModel, x0, callback: Callable[[dict], Any] | None = None,
              settings: SQPSettings | None = None) -> SqpResult:
        """Minimise ``model`` from ``x0`` (n,); return an `SqpResult`.

        ``callback(info)`` is called after every QP solve with the history entry plus ``"x"``
        (the current iterate); returning True stops with status STOPPED. ``settings``
        overrides the constructor's for this call. Bad model output raises ProblemError.
        """
        s = settings or self.settings
        st = _Loop.start(model, x0, s)
        backend = self._get_backend(s)
        self._n_solves += 1
        if s.dump_qps_to is not None:
            os.makedirs(s.dump_qps_to, exist_ok=True)
        while st.status is None:
            if st.k >= s.max_iter:
                st.finish(SqpStatus.ITERATION_LIMIT, f"{s.max_iter} QP solves")
                break
            problem, box, y0 = st.qp(s)  # the elastic QP of the trust region at x (same x: reused)
            if s.dump_qps_to is not None:
                problem.save(os.path.join(s.dump_qps_to,
                                          f"sqp_qp_{self._n_solves:03d}_{st.k:04d}.npz"))
            out = backend.solve(problem, st.lin.start, st.same, y0)
            entry = st.after_qp(out, s)
            if out.failed:
                st.finish(SqpStatus.QP_FAILURE, f"QP backend {s.qp_solver!r} returned {out.status}")
                st.record(entry, event="qp_failure")
                break
            dx = np.clip(out.x[st.lin.pos_dx], *box)
            pred = st.predict(entry, dx)
            if st.steer(entry, pred, s):  # the model keeps paying mu: grow mu, re-solve here
                continue
            inner_end = st.trial(entry, dx, pred, s)  # accept or shrink (Alg. 1 of TrajOpt)
            st.record(entry)
            if inner_end:
                status, message, st.mu, st.r, entry["event"] = _end_of_inner_loop(
                    inner_end, st.pt.viol_max, st.mu, st.r, s)
                if status is not None:
                    st.finish(status, message)
            st.log_entry(entry, out)
            if (callback is not None and st.status is None
                    and callback({**entry, "x": st.x.copy()})):
                st.finish(SqpStatus.STOPPED, "stopped by the callback")
        return st.result(s)


@dataclass
class _Loop:
    """The state of one `Sqp.solve`: the iterate and its evaluation, the penalty mu and trust
    radius r, the QP of the current linearisation, counters, history and timings."""

    model: NlpModel
    lower: np.ndarray
    upper: np.ndarray
    x: np.ndarray
    pt: _Point
    mu: float
    r: float
    log: Callable
    t_start: float
    timings: dict
    k: int = 0  # QP solves
    n_evals: int = 1
    status: SqpStatus | None = None
    message: str = ""
    lin: _Linearization | None = None  # the QP of the current linearisation (None: rebuild)
    same: bool = False  # QP matrices unchanged since the previous QP (a retry at the same x)
    duals: tuple | None = None  # (row keys, constraint-row duals) of the latest QP
    linear_solver: str = ""
    history: list = field(default_factory=list)
    build_time: float = 0.0  # of the latest QP

    @classmethod
    def start(cls, model: NlpModel, x0, s: SQPSettings) -> _Loop:
        t_start = time.perf_counter()
        lower, upper, x0 = _checked_start(model, x0)
        timings = {"qp": 0.0, "build": 0.0, "cost": 0.0, "constraints": 0.0, "total": 0.0}
        crossed = np.flatnonzero(lower > upper)
        x = np.clip(x0, lower, upper) if crossed.size == 0 else x0.copy()
        pt = _evaluate(model, x, timings)
        if pt is None:
            raise ProblemError("the model returned a non-finite cost, gradient, Hessian or "
                               "constraint value at the initial point")
        st = cls(model, lower, upper, x, pt, float(s.penalty), float(s.trust_radius),
                 logger.info if s.verbose else logger.debug, t_start, timings)
        if crossed.size:
            i = int(crossed[0])
            st.finish(SqpStatus.INFEASIBLE, f"variable bounds cross: lower[{i}] = {lower[i]} > "
                                            f"upper[{i}] = {upper[i]}")
        return st

    def finish(self, status: SqpStatus, message: str) -> None:
        self.status, self.message = status, message

    def qp(self, s: SQPSettings):
        """The QP at x for the current r and mu: (QPProblem, (box_lo, box_hi), dual start)."""
        tb = time.perf_counter()
        y0 = None
        if self.lin is None:
            self.lin = _Linearization(self.pt, s.slack_order, s.elastic, s.qp_margin)
            self.same = False
            if s.warm_duals and self.duals is not None and self.pt.keys is not None:
                y0 = _mapped_duals(self.duals, self.pt.keys, self.lin)
        box_lo = np.maximum(self.lower - self.x, -self.r)
        box_hi = np.minimum(self.upper - self.x, self.r)
        problem = self.lin.problem(box_lo, box_hi, self.mu)
        self.build_time = time.perf_counter() - tb
        self.timings["build"] += self.build_time
        return problem, (box_lo, box_hi), y0

    def after_qp(self, out, s: SQPSettings) -> dict:
        """Book-keeping after a QP solve; the history entry of this trial."""
        self.same = True
        if out.y is not None and self.pt.keys is not None:
            self.duals = (self.pt.keys, out.y[:self.lin.R].copy())
        self.k += 1
        self.timings["qp"] += out.time
        self.linear_solver = out.linear_solver or self.linear_solver
        return {"iter": self.k, "trust_radius": self.r, "penalty": self.mu,
                "qp_status": out.status, "qp_iterations": out.iterations, "qp_time": out.time,
                "build_time": self.build_time, "n_rows": self.lin.R, "eval_time": 0.0,
                "accepted": False, "predicted": np.nan, "actual": np.nan, "ratio": np.nan,
                "step_norm": 0.0, "event": ""}

    def record(self, entry: dict, event: str | None = None) -> None:
        pt = self.pt
        entry.update(merit=pt.f + self.mu * pt.viol_l1, cost=pt.f, violation=pt.viol_max)
        if event is not None:
            entry["event"] = event
        self.history.append(entry)

    def predict(self, entry: dict, dx: np.ndarray):
        """The model's view of step dx: (linearised violation l1, merit at x, predicted merit
        reduction, |dx|_inf, whether it reached the trust region)."""
        pt = self.pt
        step = float(np.max(np.abs(dx), initial=0.0))
        model_viol, _ = _violation(pt.c + pt.J @ dx, pt.lo, pt.hi)
        phi0 = pt.f + self.mu * pt.viol_l1
        model_phi = pt.f + float(pt.g @ dx + 0.5 * dx @ (pt.H @ dx)) + self.mu * model_viol
        entry.update(predicted=phi0 - model_phi, step_norm=step)
        return model_viol, phi0, phi0 - model_phi, step, step >= _HIT * self.r

    def steer(self, entry: dict, pred, s: SQPSettings) -> bool:
        """Penalty steering (module docstring): a QP step inside the trust region that keeps
        most of the linearised violation grows mu at once; True when it did."""
        model_viol, _, _, _, hit = pred
        if (s.steer_penalty and not hit and self.pt.viol_max > s.constraint_tol
                and model_viol > s.steer_fraction * self.pt.viol_l1 and self.mu < s.max_penalty):
            self.mu = min(self.mu * s.penalty_growth, s.max_penalty)
            self.record(entry, event="steer")
            self.log("sqp %3d: steer mu -> %.0e (model keeps %.2e of %.2e)", self.k, self.mu,
                     model_viol, self.pt.viol_l1)
            return True
        return False

    def trial(self, entry: dict, dx: np.ndarray, pred, s: SQPSettings) -> str:
        """Evaluate x + dx and accept it (ratio test) or shrink r; the reason an inner loop
        ends ("" while it goes on)."""
        pt = self.pt
        _, phi0, pred, step, hit = pred
        ftol = s.cost_rtol * max(1.0, abs(pt.f))
        if pred <= ftol and not hit:
            return "stationary"
        if pred <= 1e-14 * max(1.0, abs(phi0)):
            return "stationary"  # no predicted progress even at the trust region
        te = time.perf_counter()
        trial = _evaluate(self.model, self.x + dx, self.timings)
        entry["eval_time"] = time.perf_counter() - te
        self.n_evals += 1
        phi1 = trial.f + self.mu * trial.viol_l1 if trial is not None else np.inf
        actual = phi0 - phi1
        ratio = actual / pred
        entry.update(actual=actual, ratio=ratio)
        if ratio < s.accept_ratio:
            self.r *= s.shrink
            return "collapsed" if self.r < s.min_trust_radius else ""
        entry["accepted"] = True
        self.x, self.pt, self.lin = trial.x, trial, None
        if ratio >= s.grow_ratio and hit:
            self.r = min(self.r * s.grow, s.max_trust_radius)
        if s.stop_when_feasible and self.pt.viol_max <= s.constraint_tol:
            return "feasible"
        if not hit and (step <= s.step_tol or abs(actual) <= ftol):
            return "small_step" if step <= s.step_tol else "small_change"
        return ""

    def log_entry(self, entry: dict, out) -> None:
        self.log("sqp %3d: merit %.6e cost %.6e viol %.2e step %.2e r %.2e mu %.0e ratio %.3f "
                 "qp %s/%d %s", self.k, entry["merit"], entry["cost"], entry["violation"],
                 entry["step_norm"], entry["trust_radius"], entry["penalty"], entry["ratio"],
                 out.status, out.iterations, entry["event"])

    def result(self, s: SQPSettings) -> SqpResult:
        self.timings["total"] = time.perf_counter() - self.t_start
        res = SqpResult(x=self.x, status=self.status, cost=self.pt.f, violation=self.pt.viol_max,
                        iterations=self.k, n_evals=self.n_evals, history=self.history,
                        timings=self.timings, penalty=self.mu, trust_radius=self.r,
                        message=self.message, linear_solver=self.linear_solver,
                        constraint_tol=s.constraint_tol)
        self.log("sqp: %s after %d QPs (%s): cost %.6e violation %.2e", self.status.value,
                 self.k, self.message, res.cost, res.violation)
        return res
