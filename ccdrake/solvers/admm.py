r"""ADMM solver for the convex QPs of the SQP loop, with a Drake ``SolverInterface`` front end.

Problem (see :mod:`ccdrake.solvers.qp`)::

    minimize 1/2 x'Px + q'x   subject to   l <= A x <= u.

Iteration (the OSQP splitting, Stellato et al. 2020, Alg. 1, in the reduced form)
---------------------------------------------------------------------------------
With per-row step sizes ``R = diag(rho_i)``, regularisation ``sigma`` and relaxation ``alpha``,
one iteration from ``(x_k, z_k, y_k)`` is::

    (P + sigma I + A' R A) xt = sigma x_k - q + A' (R z_k - y_k)        (x-update, exact)
    zt      = A xt
    x_{k+1} = alpha xt + (1 - alpha) x_k
    zr      = alpha zt + (1 - alpha) z_k                                 (relaxation)
    z_{k+1} = Pi_[l, u](zr + R^{-1} y_k)                                 (z-update, projection)
    y_{k+1} = y_k + R (zr - z_{k+1})                                     (dual update)

Residuals ``r_prim = ||A x - z||_inf``, ``r_dual = ||P x + q + A'y||_inf``; converged when
``r_prim <= eps_abs + eps_rel max(||Ax||, ||z||)`` and
``r_dual <= eps_abs + eps_rel max(||Px||, ||A'y||, ||q||)``.
Infeasibility from the successive differences ``dy = y_{k+1} - y_k`` (primal: ``||A'dy|| <=
eps ||dy||`` and ``u'dy+ + l'dy- < -eps ||dy||``) and ``dx`` (dual: ``||P dx|| <= eps ||dx||``,
``q'dx < -eps ||dx||`` and ``A dx`` in the recession cone of [l, u]). The step size is adapted
every ``adaptive_rho_interval`` iterations (a fixed count keeps runs deterministic) by
``rho <- rho sqrt((r_prim / scale_prim) / (r_dual / scale_dual))``. Equality rows get
``1e3 rho``, free rows ``1e-6`` (as OSQP). Ruiz equilibration ``P <- c D P D, A <- E A D`` is
applied first and undone on output; an optional polish step solves the equality QP on the
guessed active set.

Why a banded factorization and not SubADMM
------------------------------------------
The paper solves these QPs with SubADMM (Lee, Lee, Lee, ICRA 2023), which splits the x-update
per subsystem (waypoint) and couples subsystems through extra consensus variables. Here the
QP variables are T waypoints x n joints stacked waypoint-major, P is block tridiagonal
(smoothness sum ||X_{t+1} - X_t||^2), each collision row touches one waypoint and bounds are
identity rows, so ``K = P + sigma I + A'RA`` is banded with bandwidth n (2n - 1 with full
coupling blocks). A banded Cholesky (``scipy.linalg.cholesky_banded``) of K costs O(T n^3),
is cached until rho changes, and each x-update is then one O(T n^2) banded solve. This
keeps the x-update *exact*, so the iteration count is OSQP's (SubADMM's extra splitting adds
consensus iterations), and the per-iteration work is the same order as the per-waypoint solves
SubADMM parallelises. When K is not banded (a dense row, a general QP) the solver falls back
to a sparse LU
(``scipy.sparse.linalg.splu``). Non-convexity (P not PSD) shows up as a failed Cholesky.

Drake front end
---------------
`AdmmSolver` subclasses ``pydrake.solvers.SolverInterface`` so a ``MathematicalProgram`` with
quadratic/linear costs, linear (in)equality constraints and bounding boxes can be solved with
``solver.Solve(prog, initial_guess, solver_options)``. pydrake 1.51 cannot fill a fresh
``MathematicalProgramResult`` from Python (``set_x_val`` on one aborts the process), so the
returned result is produced by ClpSolver on a tiny *carrier* LP over the same decision variables
(``x == x_admm``, constant cost = our objective): it then carries the decision-variable index,
``GetSolution`` returns our x exactly and ``get_optimal_cost`` our objective; we overwrite the
solution result with our status. Its ``get_solver_id()`` stays CLP's and ``get_solver_details``
is CLP's: ours (`AdmmDetails`: iterations, residuals, duals per row, certificates, timings) come
from `AdmmSolver.last_details` or, without shared state, from `solve_program`.
"""

from __future__ import annotations

import dataclasses
import logging
import os
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from pydrake.solvers import (
    ClpSolver,
    MathematicalProgram,
    MathematicalProgramResult,
    SolutionResult,
    SolverId,
    SolverInterface,
    SolverOptions,
)


from ccdrake.errors import ProblemError, SettingsError
from ccdrake.solvers.qp import QPProblem, QPResult, QPStatus

__all__ = [
    "ADMMSettings",
    "AdmmDetails",
    "AdmmSolver",
    "AdmmWorkspace",
    "explain_unsupported",
    "program_to_qp",
    "solve_problem",
    "solve_program",
    "solve_qp",
]

logger = logging.getLogger(__name__)

_RHO_MIN = 1e-6
_RHO_MAX = 1e6
_RHO_EQ_FACTOR = 1e3
_INF = 1e20  # bounds beyond this are treated as infinite (as OSQP_INFTY)
_LINEAR_SOLVERS = ("auto", "banded", "lu")


@dataclass(frozen=True)
class ADMMSettings:
    """Settings of the ADMM QP solver; the field docs are the list of defaults.

    Tolerances are in the units of the QP (absolute ones in the units of the residual rows).
    """

    rho: float = 0.1
    """Initial ADMM step size for inequality rows (dimensionless, > 0). Default 0.1."""
    sigma: float = 1e-6
    """Proximal regularisation of x (> 0); keeps K positive definite. Default 1e-6."""
    alpha: float = 1.6
    """Over-relaxation parameter in (0, 2). Default 1.6."""
    eps_abs: float = 1e-5
    """Absolute tolerance on the primal and dual residuals (>= 0). Default 1e-5 (OSQP: 1e-3;
    tighter because SQP steps need accurate QP solutions)."""
    eps_rel: float = 1e-5
    """Relative tolerance (>= 0, eps_abs + eps_rel > 0). Default 1e-5."""
    eps_prim_inf: float = 1e-5
    """Tolerance of the primal-infeasibility certificate (> 0). Default 1e-5."""
    eps_dual_inf: float = 1e-5
    """Tolerance of the dual-infeasibility certificate (> 0). Default 1e-5."""
    max_iter: int = 4000
    """Maximum number of ADMM iterations (>= 1). Default 4000."""
    adaptive_rho: bool = True
    """Adapt rho from the residual ratio. Default True."""
    adaptive_rho_interval: int = 25
    """Iterations between rho updates (>= 1); fixed so that runs are deterministic
    (OSQP's default adapts on a time basis). Default 25."""
    adaptive_rho_tolerance: float = 5.0
    """Refactor only when the new rho differs by more than this factor (>= 1). Default 5."""
    check_every: int = 5
    """Iterations between termination / infeasibility checks (>= 1). Default 5."""
    scaling: int = 10
    """Ruiz equilibration iterations (>= 0, 0 disables). Default 10."""
    polish: bool = False
    """Polish the solution by solving the equality QP on the guessed active set. Default False."""
    polish_delta: float = 1e-6
    """Regularisation of the polishing KKT system (> 0). Default 1e-6."""
    polish_refine_iter: int = 3
    """Iterative-refinement steps of polishing (>= 0). Default 3."""
    linear_solver: str = "auto"
    """x-update solver: "banded" (banded Cholesky), "lu" (sparse LU) or "auto" (banded when the
    bandwidth of K is at most ``max_bandwidth_fraction * n``). Default "auto"."""
    max_bandwidth_fraction: float = 0.25
    """For "auto": largest bandwidth, as a fraction of n, that still uses the banded Cholesky
    (in (0, 1]). Default 0.25."""
    verbose: bool = False
    """Log one line per check at INFO level (otherwise DEBUG). Default False."""
    dump_failed_qp_to: str | None = None
    """Directory (or ``.npz`` path) where a QP that did not reach SOLVED is written with
    `QPProblem.save` (None disables). Default None."""

    def __post_init__(self) -> None:
        def need(ok: bool, name: str, what: str) -> None:
            if not ok:
                got = getattr(self, name)
                raise SettingsError(f"ADMMSettings.{name} must be {what}; got {got!r}")

        need(self.rho > 0 and np.isfinite(self.rho), "rho", "a finite float > 0")
        need(self.sigma > 0 and np.isfinite(self.sigma), "sigma", "a finite float > 0")
        need(0.0 < self.alpha < 2.0, "alpha", "in (0, 2)")
        need(self.eps_abs >= 0, "eps_abs", ">= 0")
        need(self.eps_rel >= 0, "eps_rel", ">= 0")
        if self.eps_abs + self.eps_rel <= 0:
            raise SettingsError("ADMMSettings.eps_abs + eps_rel must be > 0; got both 0")
        need(self.eps_prim_inf > 0, "eps_prim_inf", "> 0")
        need(self.eps_dual_inf > 0, "eps_dual_inf", "> 0")
        for name in ("max_iter", "adaptive_rho_interval", "check_every"):
            v = getattr(self, name)
            need(isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 1, name,
                 "an int >= 1")
        for name in ("scaling", "polish_refine_iter"):
            v = getattr(self, name)
            need(isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 0, name,
                 "an int >= 0")
        need(self.adaptive_rho_tolerance >= 1.0, "adaptive_rho_tolerance", ">= 1")
        need(self.polish_delta > 0, "polish_delta", "> 0")
        need(self.linear_solver in _LINEAR_SOLVERS, "linear_solver", f"one of {_LINEAR_SOLVERS}")
        need(0.0 < self.max_bandwidth_fraction <= 1.0, "max_bandwidth_fraction", "in (0, 1]")

    def as_dict(self) -> dict[str, Any]:
        """All fields as a plain dict (for benchmark logs)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_options(cls, options: dict[str, Any],
                     base: ADMMSettings | None = None) -> ADMMSettings:
        """``base`` with the fields in ``options`` replaced; unknown keys raise SettingsError."""
        base = base or cls()
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(options) - names)
        if unknown:
            raise SettingsError(
                f"Unrecognized ADMM settings {unknown}; expected keys among {sorted(names)}"
            )
        fixed = {}
        for k, v in options.items():
            default = getattr(base, k)
            if isinstance(default, bool) and isinstance(v, (int, np.integer)):
                v = bool(v)
            fixed[k] = v
        return dataclasses.replace(base, **fixed)


# --------------------------------------------------------------------------------------------
# Scaling (Ruiz equilibration of the KKT matrix [P A'; A 0]).
# --------------------------------------------------------------------------------------------


@dataclass
class _Scaling:
    D: np.ndarray  # (n,) variable scaling
    E: np.ndarray  # (m,) row scaling
    c: float  # cost scaling


def _col_inf_norm(M: sp.csc_matrix) -> np.ndarray:
    """Infinity norm of each column of a CSC matrix, (n,)."""
    out = np.zeros(M.shape[1])
    if M.nnz:
        nonempty = np.diff(M.indptr) > 0
        out[nonempty] = np.maximum.reduceat(np.abs(M.data), M.indptr[:-1][nonempty])
    return out


def _row_inf_norm(M: sp.csc_matrix) -> np.ndarray:
    """Infinity norm of each row of a CSC matrix, (m,)."""
    out = np.zeros(M.shape[0])
    if M.nnz:
        np.maximum.at(out, M.indices, np.abs(M.data))
    return out


def _limit(v: np.ndarray, lo: float = 1e-4, hi: float = 1e4) -> np.ndarray:
    """Scaling factor guard as in OSQP: tiny norms map to 1, huge ones are clipped."""
    v = np.where(v < lo, 1.0, v)
    return np.minimum(v, hi)


def _ruiz(P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, iters: int):
    """Return scaled (P, q, A) and the `_Scaling` after ``iters`` Ruiz steps.

    Each step divides every column of ``[P A'; A 0]`` by the square root of its infinity norm
    (D for variables, E for rows), then rescales the cost by ``c`` so that the mean column norm
    of P and ||q||_inf are about 1. Entries are scaled in place on the CSC data arrays.
    """
    n, m = P.shape[0], A.shape[0]
    D, E, c = np.ones(n), np.ones(m), 1.0
    Ps, qs, As = P.copy(), q.copy(), A.copy()
    p_cols = np.repeat(np.arange(n), np.diff(Ps.indptr))
    a_cols = np.repeat(np.arange(n), np.diff(As.indptr))
    for _ in range(iters):
        d = 1.0 / np.sqrt(_limit(np.maximum(_col_inf_norm(Ps), _col_inf_norm(As))))
        e = 1.0 / np.sqrt(_limit(_row_inf_norm(As))) if m else np.zeros(0)
        Ps.data *= d[Ps.indices] * d[p_cols]
        As.data *= e[As.indices] * d[a_cols]
        qs *= d
        D, E = D * d, E * e
        mean_p = float(np.mean(_col_inf_norm(Ps))) if n else 1.0
        gamma = 1.0 / float(_limit(np.array([max(mean_p, np.max(np.abs(qs), initial=0.0))]))[0])
        Ps.data *= gamma
        qs *= gamma
        c *= gamma
    return Ps, qs, As, _Scaling(D=D, E=E, c=c)


# --------------------------------------------------------------------------------------------
# Linear system of the x-update.
# --------------------------------------------------------------------------------------------


def bandwidth(M: sp.spmatrix) -> int:
    """Largest ``|i - j|`` over the stored nonzeros of ``M`` (0 for diagonal or empty)."""
    C = sp.coo_matrix(M)
    return int(np.max(np.abs(C.row - C.col), initial=0))


class _NotPositiveDefinite(Exception):
    """K = P + sigma I + A'RA failed to factor: P is not PSD."""


class _KKTSolver:
    """Factorization of ``K = P + sigma I + A' diag(rho) A`` (banded Cholesky or sparse LU)."""

    def __init__(self, P: sp.csc_matrix, A: sp.csc_matrix, sigma: float, rho_vec: np.ndarray,
                 kind: str, max_bandwidth_fraction: float) -> None:
        n = P.shape[0]
        K = sp.csc_matrix(P + sigma * sp.eye(n, format="csc") + A.T @ sp.diags(rho_vec) @ A)
        self.bandwidth = bandwidth(K)
        if kind == "auto":
            kind = "banded" if self.bandwidth <= max(1, max_bandwidth_fraction * n) else "lu"
        self.kind = kind
        if kind == "banded":
            Kl = sp.coo_matrix(sp.tril(K))
            ab = np.zeros((self.bandwidth + 1, n))
            ab[Kl.row - Kl.col, Kl.col] = Kl.data
            try:
                self._chol = sla.cholesky_banded(ab, lower=True, check_finite=False)
            except np.linalg.LinAlgError as exc:
                raise _NotPositiveDefinite(str(exc)) from exc
        else:
            try:
                self._lu = spla.splu(K)
            except RuntimeError as exc:  # exactly singular
                raise _NotPositiveDefinite(str(exc)) from exc
            if not np.all(np.isfinite(self._lu.U.diagonal())):
                raise _NotPositiveDefinite("LU of K has non-finite pivots")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        if self.kind == "banded":
            return sla.cho_solve_banded((self._chol, True), rhs, check_finite=False)
        return self._lu.solve(rhs)


# --------------------------------------------------------------------------------------------
# Workspace: setup once, update vectors / matrix values, warm start, solve.
# --------------------------------------------------------------------------------------------


class AdmmWorkspace:
    """Set up once, then `solve` repeatedly (OSQP's lifecycle).

    `update` changes q, l, u (no refactorization unless the equality pattern changes) or the
    values of P / A on the same sparsity pattern (refactorization, rescaling); `warm_start`
    sets the starting iterate. A solve starts from the iterate left by the previous solve.
    """

    def __init__(self, problem: QPProblem, settings: ADMMSettings | None = None) -> None:
        t0 = time.perf_counter()
        self.settings = settings or ADMMSettings()
        if not isinstance(self.settings, ADMMSettings):
            got = type(self.settings).__name__
            raise SettingsError(f"settings must be an ADMMSettings; got {got}")
        self.problem = problem
        self._setup_matrices()
        self._set_vectors()
        n, m = problem.n, problem.m
        self.x = np.zeros(n)
        self.z = np.zeros(m)
        self.y = np.zeros(m)
        self.rho = self.settings.rho
        self._rho_vec = self._make_rho_vec(self.rho)
        self._factor()
        self.setup_time = time.perf_counter() - t0
        self.factorizations = 1

    # -- setup helpers --------------------------------------------------------------------
    def _setup_matrices(self) -> None:
        pb, s = self.problem, self.settings
        if s.scaling > 0:
            P, q, A, self.scale = _ruiz(pb.P, pb.q, pb.A, s.scaling)
        else:
            P, A = pb.P.copy(), pb.A.copy()
            self.scale = _Scaling(np.ones(pb.n), np.ones(pb.m), 1.0)
        self.P, self.A = sp.csc_matrix(P), sp.csc_matrix(A)
        self.AT = sp.csr_matrix(self.A.T)

    def _set_vectors(self) -> None:
        pb, sc = self.problem, self.scale
        self.q = sc.c * sc.D * pb.q
        l, u = pb.l.copy(), pb.u.copy()
        l[l < -_INF] = -np.inf
        u[u > _INF] = np.inf
        self.l, self.u = sc.E * l, sc.E * u

    def _make_rho_vec(self, rho: float) -> np.ndarray:
        rv = np.full(self.problem.m, rho)
        free = np.isinf(self.l) & np.isinf(self.u)
        eq = (self.u - self.l) < 1e-4 * np.maximum(1.0, np.abs(self.u))
        rv[free] = _RHO_MIN
        rv[eq & ~free] = _RHO_EQ_FACTOR * rho
        return rv

    def _factor(self) -> None:
        s = self.settings
        self._kkt = _KKTSolver(self.P, self.A, s.sigma, self._rho_vec, s.linear_solver,
                               s.max_bandwidth_fraction)

    @property
    def linear_solver(self) -> str:
        """"banded" or "lu": the factorization in use."""
        return self._kkt.kind

    # -- public lifecycle -------------------------------------------------------------------
    def update(self, q=None, l=None, u=None, P=None, A=None) -> None:
        """Replace problem data; matrices must keep their shape (and, for speed, pattern).

        Vectors alone reuse the factorization (unless the set of equality rows changes).
        """
        pb = self.problem
        newP = pb.P if P is None else P
        newA = pb.A if A is None else A
        self.problem = QPProblem(
            P=newP, q=pb.q if q is None else q, A=newA,
            l=pb.l if l is None else l, u=pb.u if u is None else u,
        )
        if self.problem.A.shape != pb.A.shape:
            raise ProblemError(
                f"update() keeps the shape of A: expected {pb.A.shape}, got {self.problem.A.shape}"
            )
        if P is not None or A is not None:
            xs, ys = self.unscaled_iterate()
            self._setup_matrices()
            self._set_vectors()
            self._rho_vec = self._make_rho_vec(self.rho)
            self._factor()
            self.factorizations += 1
            self.warm_start(xs, ys)
            return
        self._set_vectors()
        rv = self._make_rho_vec(self.rho)
        if not np.array_equal(rv, self._rho_vec):
            self._rho_vec = rv
            self._factor()
            self.factorizations += 1

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        """Start the next solve from ``x`` (n,) and/or ``y`` (m,) (unscaled; z = A x)."""
        sc = self.scale
        if x is not None:
            x = np.asarray(x, dtype=float).reshape(-1)
            if x.size != self.problem.n or not np.all(np.isfinite(x)):
                raise ProblemError(f"warm-start x must be finite with .size = {self.problem.n}. "
                                   f"Got .size = {x.size} instead.")
            self.x = x / sc.D
            self.z = self.A @ self.x
        if y is not None:
            y = np.asarray(y, dtype=float).reshape(-1)
            if y.size != self.problem.m or not np.all(np.isfinite(y)):
                raise ProblemError(f"warm-start y must be finite with .size = {self.problem.m}. "
                                   f"Got .size = {y.size} instead.")
            self.y = sc.c * y / sc.E

    def cold_start(self) -> None:
        """Reset the iterate to zero."""
        self.x[:] = 0.0
        self.z[:] = 0.0
        self.y[:] = 0.0

    def unscaled_iterate(self) -> tuple[np.ndarray, np.ndarray]:
        """Current (x, y) in the units of the problem."""
        sc = self.scale
        return sc.D * self.x, sc.E * self.y / sc.c

    # -- ADMM steps (scaled space) --------------------------------------------------------
    def update_x(self, x: np.ndarray, z: np.ndarray, y: np.ndarray):
        """Solve the x-update; return (xt, zt) = (K^{-1} rhs, A xt)."""
        rhs = self.settings.sigma * x - self.q + self.AT @ (self._rho_vec * z - y)
        xt = self._kkt.solve(rhs)
        return xt, self.A @ xt

    def update_z(self, zr: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Project the relaxed z plus the scaled dual on [l, u]."""
        return np.clip(zr + y / self._rho_vec, self.l, self.u)

    def update_y(self, y: np.ndarray, zr: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Dual ascent step."""
        return y + self._rho_vec * (zr - z)

    def residuals(self, x, z, y):
        """Unscaled (r_prim, r_dual, eps_prim, eps_dual) and the scaled normalisers for rho."""
        s, sc = self.settings, self.scale
        Ax = self.A @ x
        Px = self.P @ x
        ATy = self.AT @ y
        # Unscale: A x -> E^-1 (A x), z -> E^-1 z, P x -> D^-1 Px / c, A'y -> D^-1 A'y / c.
        ax_u, z_u = Ax / sc.E, z / sc.E
        r_prim = float(np.max(np.abs(ax_u - z_u), initial=0.0))
        px_u, aty_u, q_u = Px / (sc.c * sc.D), ATy / (sc.c * sc.D), self.q / (sc.c * sc.D)
        r_dual = float(np.max(np.abs(px_u + q_u + aty_u), initial=0.0))
        n_prim = max(np.max(np.abs(ax_u), initial=0.0), np.max(np.abs(z_u), initial=0.0))
        n_dual = max(np.max(np.abs(px_u), initial=0.0), np.max(np.abs(aty_u), initial=0.0),
                     np.max(np.abs(q_u), initial=0.0))
        eps_prim = s.eps_abs + s.eps_rel * n_prim
        eps_dual = s.eps_abs + s.eps_rel * n_dual
        # Scaled quantities for rho adaptation (OSQP adapts in the scaled space).
        sp_res = np.max(np.abs(Ax - z), initial=0.0)
        sd_res = np.max(np.abs(Px + self.q + ATy), initial=0.0)
        sp_n = max(np.max(np.abs(Ax), initial=0.0), np.max(np.abs(z), initial=0.0))
        sd_n = max(np.max(np.abs(Px), initial=0.0), np.max(np.abs(ATy), initial=0.0),
                   np.max(np.abs(self.q), initial=0.0))
        return r_prim, r_dual, eps_prim, eps_dual, (sp_res, sd_res, sp_n, sd_n)

    def is_primal_infeasible(self, dy: np.ndarray) -> np.ndarray | None:
        """Unscaled certificate y (m,) if ``dy`` (scaled) proves ``l <= Ax <= u`` empty."""
        if dy.size == 0:
            return None
        pb, sc = self.problem, self.scale
        cert = sc.E * dy  # unscaled up to the positive factor 1/c
        norm = np.max(np.abs(cert))
        if norm <= 1e-30:
            return None
        eps = self.settings.eps_prim_inf * norm
        # Components pushing on an infinite bound must vanish.
        pos, neg = np.maximum(cert, 0.0), np.minimum(cert, 0.0)
        if np.any(pos[np.isinf(pb.u)] > eps) or np.any(neg[np.isinf(pb.l)] < -eps):
            return None
        if np.max(np.abs(pb.A.T @ cert), initial=0.0) > eps:
            return None
        u_fin = np.where(np.isinf(pb.u), 0.0, pb.u)
        l_fin = np.where(np.isinf(pb.l), 0.0, pb.l)
        if u_fin @ pos + l_fin @ neg < -eps:
            return cert / norm
        return None

    def is_dual_infeasible(self, dx: np.ndarray) -> np.ndarray | None:
        """Unscaled certificate dx (n,) if ``dx`` (scaled) is a descent ray of the QP."""
        pb, sc = self.problem, self.scale
        cert = sc.D * dx
        norm = np.max(np.abs(cert), initial=0.0)
        if norm <= 1e-30:
            return None
        eps = self.settings.eps_dual_inf * norm
        if pb.q @ cert > -eps:
            return None
        if np.max(np.abs(pb.P @ cert), initial=0.0) > eps:
            return None
        if pb.m:
            Adx = pb.A @ cert
            up_ok = np.isinf(pb.u) | (Adx <= eps)
            lo_ok = np.isinf(pb.l) | (Adx >= -eps)
            if not np.all(up_ok & lo_ok):
                return None
        return cert / norm

    def adapt_rho(self, norms) -> bool:
        """Update rho from the residual ratio; refactor and return True if it changed enough."""
        s = self.settings
        sp_res, sd_res, sp_n, sd_n = norms
        ratio_p = sp_res / (sp_n + 1e-30)
        ratio_d = sd_res / (sd_n + 1e-30)
        new = self.rho * np.sqrt(ratio_p / (ratio_d + 1e-30))
        new = float(np.clip(new, _RHO_MIN, _RHO_MAX))
        if new > self.rho * s.adaptive_rho_tolerance or new < self.rho / s.adaptive_rho_tolerance:
            self.rho = new
            self._rho_vec = self._make_rho_vec(new)
            self._factor()
            self.factorizations += 1
            return True
        return False

    # -- main loop -------------------------------------------------------------------------
    def solve(self) -> QPResult:
        """Run ADMM from the current iterate; return a `QPResult` (unscaled)."""
        s = self.settings
        t0 = time.perf_counter()
        log = logger.info if s.verbose else logger.debug
        x, z, y = self.x, self.z, self.y
        status = QPStatus.MAX_ITER
        prim_cert = dual_cert = None
        r_prim = r_dual = np.inf
        eps_p = eps_d = 0.0
        rho_updates = 0
        k = 0
        x_prev, y_prev = x, y
        for k in range(1, s.max_iter + 1):
            check = (k % s.check_every == 0) or k == s.max_iter
            if check:
                x_prev, y_prev = x, y
            xt, zt = self.update_x(x, z, y)
            x = s.alpha * xt + (1.0 - s.alpha) * x
            zr = s.alpha * zt + (1.0 - s.alpha) * z
            z = self.update_z(zr, y)
            y = self.update_y(y, zr, z)
            adapt = s.adaptive_rho and k % s.adaptive_rho_interval == 0
            if not (check or adapt):
                continue
            r_prim, r_dual, eps_p, eps_d, norms = self.residuals(x, z, y)
            if check:
                log("admm iter %d: r_prim %.3e r_dual %.3e rho %.3e", k, r_prim, r_dual, self.rho)
                if r_prim <= eps_p and r_dual <= eps_d:
                    status = QPStatus.SOLVED
                    break
                prim_cert = self.is_primal_infeasible(y - y_prev)
                if prim_cert is not None:
                    status = QPStatus.PRIMAL_INFEASIBLE
                    break
                dual_cert = self.is_dual_infeasible(x - x_prev)
                if dual_cert is not None:
                    status = QPStatus.DUAL_INFEASIBLE
                    break
            if adapt and self.adapt_rho(norms):
                rho_updates += 1
        if status is QPStatus.MAX_ITER and r_prim <= 10 * eps_p and r_dual <= 10 * eps_d:
            status = QPStatus.SOLVED_INACCURATE
        self.x, self.z, self.y = x, z, y
        return self._result(status, k, r_prim, r_dual, prim_cert, dual_cert, rho_updates, t0)

    def _result(self, status, k, r_prim, r_dual, prim_cert, dual_cert, rho_updates, t0):
        pb, sc = self.problem, self.scale
        x_u, y_u = self.unscaled_iterate()
        z_u = self.z / sc.E
        polished = False
        if status is QPStatus.PRIMAL_INFEASIBLE:
            # Keep the ray in the iterate out of the next warm start.
            self.y = np.zeros_like(self.y)
        if status is QPStatus.DUAL_INFEASIBLE:
            self.x = np.zeros_like(self.x)
            self.z = np.zeros_like(self.z)
        if self.settings.polish and status in (QPStatus.SOLVED, QPStatus.SOLVED_INACCURATE):
            pol = _polish(pb, x_u, y_u, z_u, self.settings)
            if pol is not None:
                x_p, y_p = pol
                rp, rd = pb.primal_residual(x_p), pb.dual_residual(x_p, y_p)
                if rp <= max(r_prim, 1e-9) * 1.0001 and rd <= max(r_dual, 1e-9) * 1.0001:
                    x_u, y_u, r_prim, r_dual, polished = x_p, y_p, rp, rd, True
                    z_u = np.clip(pb.A @ x_u, pb.l, pb.u)
                    status = QPStatus.SOLVED
        obj = pb.objective(x_u)
        if status is QPStatus.PRIMAL_INFEASIBLE:
            obj = np.inf
        elif status is QPStatus.DUAL_INFEASIBLE:
            obj = -np.inf
        return QPResult(
            x=x_u, y=y_u, z=z_u, status=status, iterations=k, obj_val=obj,
            prim_res=float(r_prim), dual_res=float(r_dual), rho=self.rho,
            prim_inf_cert=prim_cert, dual_inf_cert=dual_cert,
            setup_time=self.setup_time, solve_time=time.perf_counter() - t0,
            polished=polished, linear_solver=self.linear_solver, rho_updates=rho_updates,
        )


def _polish(pb: QPProblem, x, y, z, s: ADMMSettings):
    """Solve the equality QP on the active set guessed from (z, y); None if it fails."""
    lower = (z - pb.l < -y) & np.isfinite(pb.l)
    upper = (pb.u - z < y) & np.isfinite(pb.u)
    upper &= ~lower
    act = np.flatnonzero(lower | upper)
    b = np.where(lower[act], pb.l[act], pb.u[act])
    Aa = pb.A[act]
    n, na = pb.n, act.size
    d = s.polish_delta
    K = sp.bmat([[pb.P + d * sp.eye(n), Aa.T], [Aa, -d * sp.eye(na)]], format="csc")
    Kexact = sp.bmat([[pb.P, Aa.T], [Aa, None]], format="csc") if na else sp.csc_matrix(pb.P)
    rhs = np.concatenate([-pb.q, b])
    try:
        lu = spla.splu(K)
    except RuntimeError:
        return None
    sol = lu.solve(rhs)
    for _ in range(s.polish_refine_iter):
        sol = sol + lu.solve(rhs - Kexact @ sol)
    if not np.all(np.isfinite(sol)):
        return None
    x_p = sol[:n]
    y_p = np.zeros(pb.m)
    y_p[act] = sol[n:]
    # The guessed signs must be right for the polished point to be optimal.
    if np.any(y_p[act][lower[act]] > 1e-9) or np.any(y_p[act][upper[act]] < -1e-9):
        return None
    return x_p, y_p


def _dump(problem: QPProblem, target: str, status: QPStatus) -> str:
    """Write ``problem`` under ``target`` (dir or .npz path); return the file name."""
    if target.endswith(".npz"):
        path = target
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    else:
        os.makedirs(target, exist_ok=True)
        stamp = time.strftime("%Y%m%d-%H%M%S")
        path = os.path.join(target, f"failed_qp_{stamp}_{os.getpid()}_{id(problem):x}.npz")
    problem.save(path)
    logger.warning("ADMM status %s: QP written to %s", status.value, path)
    return path


def solve_qp(P, q, A=None, l=None, u=None, settings: ADMMSettings | None = None,
             warm_start: tuple[np.ndarray | None, np.ndarray | None] | np.ndarray | None = None,
             ) -> QPResult:
    """Solve ``min 1/2 x'Px + q'x  s.t.  l <= A x <= u`` by ADMM.

    Parameters
    ----------
    P : (n, n) sparse or dense, symmetric PSD (full, not one triangle).
    q : (n,)
    A : (m, n) sparse or dense, or None.
    l, u : (m,) with ``+-inf`` allowed (None means -inf / +inf).
    settings : ADMMSettings, default ``ADMMSettings()``.
    warm_start : x (n,) or a pair (x, y), either may be None.

    Returns
    -------
    QPResult ; misuse (shapes, NaN) raises ProblemError, outcomes come back as ``status``.
    """
    settings = settings or ADMMSettings()
    problem = QPProblem(P=P, q=q, A=A, l=l, u=u)
    return solve_problem(problem, settings, warm_start)


def solve_problem(problem: QPProblem, settings: ADMMSettings | None = None,
                  warm_start=None) -> QPResult:
    """`solve_qp` on a ready `QPProblem`."""
    settings = settings or ADMMSettings()
    try:
        ws = AdmmWorkspace(problem, settings)
    except _NotPositiveDefinite as exc:
        res = _non_convex_result(problem, str(exc))
    else:
        if warm_start is not None:
            if isinstance(warm_start, tuple):
                ws.warm_start(*warm_start)
            else:
                ws.warm_start(warm_start)
        res = ws.solve()
    if res.status is not QPStatus.SOLVED and settings.dump_failed_qp_to:
        res.extras["dump_path"] = _dump(problem, settings.dump_failed_qp_to, res.status)
    return res


def _non_convex_result(problem: QPProblem, why: str) -> QPResult:
    logger.warning("ADMM: K is not positive definite (%s): P is not PSD", why)
    return QPResult(
        x=np.zeros(problem.n), y=np.zeros(problem.m), z=np.zeros(problem.m),
        status=QPStatus.NON_CONVEX, iterations=0, obj_val=np.nan, prim_res=np.inf,
        dual_res=np.inf, rho=np.nan, extras={"reason": why},
    )


# --------------------------------------------------------------------------------------------
# Drake front end.
# --------------------------------------------------------------------------------------------

_SOLVER_ID = SolverId("ADMM")

_STATUS_TO_DRAKE = {
    QPStatus.SOLVED: SolutionResult.kSolutionFound,
    QPStatus.SOLVED_INACCURATE: SolutionResult.kIterationLimit,
    QPStatus.PRIMAL_INFEASIBLE: SolutionResult.kInfeasibleConstraints,
    QPStatus.DUAL_INFEASIBLE: SolutionResult.kUnbounded,
    QPStatus.MAX_ITER: SolutionResult.kIterationLimit,
    QPStatus.NON_CONVEX: SolutionResult.kInvalidInput,
}

_CONSTRAINT_KINDS = (
    "linear_equality_constraints", "linear_constraints", "bounding_box_constraints",
)

_UNSUPPORTED = (
    "generic_costs", "l2norm_costs", "generic_constraints", "quadratic_constraints",
    "lorentz_cone_constraints", "rotated_lorentz_cone_constraints",
    "positive_semidefinite_constraints", "linear_matrix_inequality_constraints",
    "exponential_cone_constraints", "linear_complementarity_constraints",
)


@dataclass
class AdmmDetails:
    """Our typed solver details for a program solve (Drake's Details pattern).

    ``result`` is the QP result (duals ``y`` in OSQP sign, one per row of ``problem.A``);
    ``rows`` maps ``(kind, i)`` to the slice of rows of binding ``getattr(prog, kind)()[i]``,
    kind in "linear_equality_constraints", "linear_constraints", "bounding_box_constraints";
    ``drake_status`` the SolutionResult written on the returned MathematicalProgramResult.
    """

    result: QPResult
    problem: QPProblem
    rows: dict[tuple[str, int], slice] = field(default_factory=dict)
    drake_status: Any = None
    extract_time: float = 0.0
    carrier_time: float = 0.0

    @property
    def status(self) -> QPStatus:
        return self.result.status


def explain_unsupported(prog: MathematicalProgram) -> str:
    """Empty string when ``prog`` is a convex QP the ADMM can take, else the reason."""
    reasons = []
    for name in _UNSUPPORTED:
        k = len(getattr(prog, name)())
        if k:
            reasons.append(f"{k} {name.replace('_', ' ')}")
    nonconvex = [str(b) for b in prog.quadratic_costs() if not b.evaluator().is_convex()]
    if nonconvex and prog.num_vars() <= 2000:
        pb = program_to_qp(prog)[0]
        if pb.n and np.linalg.eigvalsh(pb.P.toarray()).min() < -1e-9 * (1 + abs(pb.P).max()):
            reasons.append("a non-convex total quadratic cost")
    vtypes = {str(v.get_type()) for v in prog.decision_variables()}
    if vtypes - {"Type.CONTINUOUS"}:
        reasons.append(f"non-continuous variables {sorted(vtypes - {'Type.CONTINUOUS'})}")
    if not reasons:
        return ""
    return ("AdmmSolver solves convex QPs (quadratic and linear costs, linear constraints, "
            "bounding boxes); this program has " + ", ".join(reasons) + ".")


def program_to_qp(prog: MathematicalProgram,
                  ) -> tuple[QPProblem, float, dict[tuple[str, int], slice]]:
    """Extract ``(QPProblem, constant cost, rows per binding)`` from a Drake program.

    Variables are ordered as ``prog.decision_variables()``; a QuadraticCost
    ``1/2 x'Qx + b'x + c`` adds Q to P, b to q and c to the constant.
    """
    n = prog.num_vars()
    pr, pc, pv = [], [], []
    q = np.zeros(n)
    const = 0.0
    for b in prog.quadratic_costs():
        e = b.evaluator()
        idx = np.asarray(prog.FindDecisionVariableIndices(b.variables()), dtype=int)
        Q = np.asarray(e.Q())
        qi, qj = np.nonzero(Q)
        pr.append(idx[qi]), pc.append(idx[qj]), pv.append(Q[qi, qj])
        np.add.at(q, idx, np.asarray(e.b()).ravel())
        const += float(e.c())
    for b in prog.linear_costs():
        e = b.evaluator()
        idx = np.asarray(prog.FindDecisionVariableIndices(b.variables()), dtype=int)
        np.add.at(q, idx, np.asarray(e.a()).ravel())
        const += float(e.b())
    cat = (lambda xs, dt: np.concatenate(xs).astype(dt) if xs else np.zeros(0, dt))
    P = sp.csc_matrix((cat(pv, float), (cat(pr, int), cat(pc, int))), shape=(n, n))

    ar, ac, av, lo, hi = [], [], [], [], []
    rows: dict[tuple[str, int], slice] = {}
    m = 0
    for kind in _CONSTRAINT_KINDS:
        for i, b in enumerate(getattr(prog, kind)()):
            e = b.evaluator()
            idx = np.asarray(prog.FindDecisionVariableIndices(b.variables()), dtype=int)
            k = e.num_constraints()
            if kind == "bounding_box_constraints":
                r, c, v = np.arange(k), np.arange(k), np.ones(k)
            else:
                S = sp.coo_matrix(e.get_sparse_A())
                r, c, v = S.row, S.col, S.data
            ar.append(r + m), ac.append(idx[c]), av.append(v)
            lo.append(np.asarray(e.lower_bound(), dtype=float).ravel())
            hi.append(np.asarray(e.upper_bound(), dtype=float).ravel())
            rows[(kind, i)] = slice(m, m + k)
            m += k
    A = sp.csc_matrix((cat(av, float), (cat(ar, int), cat(ac, int))), shape=(m, n))
    problem = QPProblem(P=P, q=q, A=A, l=cat(lo, float), u=cat(hi, float))
    return problem, const, rows


def _carrier_result(prog: MathematicalProgram, x: np.ndarray, cost: float,
                    status: SolutionResult, result: MathematicalProgramResult | None):
    """A MathematicalProgramResult over ``prog``'s variables holding ``x`` and ``cost``.

    ClpSolver on ``x == x_admm`` with a constant cost: exact, and fast (~0.3 ms at n = 3).
    """
    carrier = MathematicalProgram()
    v = prog.decision_variables()
    carrier.AddDecisionVariables(v)
    n = v.size
    finite_x = np.where(np.isfinite(x), x, 0.0)
    carrier.AddBoundingBoxConstraint(finite_x, finite_x, v)
    if not np.isnan(cost):  # +-inf works: Drake's convention for infeasible / unbounded
        carrier.AddLinearCost(np.zeros(n), float(cost), v)
    out = MathematicalProgramResult() if result is None else result
    ClpSolver().Solve(carrier, None, None, out)
    if out.get_solution_result() != SolutionResult.kSolutionFound:
        raise RuntimeError(f"carrier LP failed: {out.get_solution_result()}")
    out.set_x_val(finite_x)
    out.set_solution_result(status)
    return out


def solve_program(prog: MathematicalProgram, initial_guess: np.ndarray | None = None,
                  settings: ADMMSettings | None = None,
                  workspace_cache: dict | None = None,
                  result: MathematicalProgramResult | None = None,
                  ) -> tuple[MathematicalProgramResult, AdmmDetails]:
    """Solve a convex-QP ``MathematicalProgram``; return (Drake result, `AdmmDetails`).

    ``workspace_cache`` (a dict owned by the caller) lets successive calls on programs with
    the same shape reuse the `AdmmWorkspace` (vectors updated without refactorization, warm
    start from the previous iterate); `AdmmSolver` passes its own.
    Raises ProblemError when ``prog`` is not a convex QP (see `explain_unsupported`).
    """
    settings = settings or ADMMSettings()
    why = explain_unsupported(prog)
    if why:
        raise ProblemError(why)
    t0 = time.perf_counter()
    problem, const, rows = program_to_qp(prog)
    if initial_guess is None:
        guess = prog.GetInitialGuess(prog.decision_variables())
        initial_guess = guess if np.all(np.isfinite(guess)) else None
    t1 = time.perf_counter()
    ws = None
    key = (problem.n, problem.m, settings)
    if workspace_cache is not None and workspace_cache.get("key") == key:
        ws = workspace_cache["ws"]
        old = ws.problem
        same_pattern = (_same_pattern(old.P, problem.P) and _same_pattern(old.A, problem.A))
        if not same_pattern:
            ws = None
        else:
            same_values = (np.array_equal(old.P.data, problem.P.data)
                           and np.array_equal(old.A.data, problem.A.data))
            if same_values:
                ws.update(q=problem.q, l=problem.l, u=problem.u)
            else:
                ws.update(q=problem.q, l=problem.l, u=problem.u, P=problem.P, A=problem.A)
    if ws is None:
        try:
            ws = AdmmWorkspace(problem, settings)
        except _NotPositiveDefinite as exc:
            ws = None
            qres = _non_convex_result(problem, str(exc))
    if ws is not None:
        if workspace_cache is not None:
            workspace_cache.update(key=key, ws=ws)
        if initial_guess is not None:
            ws.warm_start(np.asarray(initial_guess, dtype=float).reshape(-1))
        qres = ws.solve()
    if qres.status is not QPStatus.SOLVED and settings.dump_failed_qp_to:
        qres.extras["dump_path"] = _dump(problem, settings.dump_failed_qp_to, qres.status)
    t2 = time.perf_counter()
    drake_status = _STATUS_TO_DRAKE[qres.status]
    cost = qres.obj_val + const if np.isfinite(qres.obj_val) else qres.obj_val
    out = _carrier_result(prog, qres.x, cost, drake_status, result)
    details = AdmmDetails(result=qres, problem=problem, rows=rows, drake_status=drake_status,
                          extract_time=t1 - t0, carrier_time=time.perf_counter() - t2)
    return out, details


def _same_pattern(M1: sp.csc_matrix, M2: sp.csc_matrix) -> bool:
    return (M1.shape == M2.shape and np.array_equal(M1.indptr, M2.indptr)
            and np.array_equal(M1.indices, M2.indices))


class AdmmSolver(SolverInterface):
    """Drake ``SolverInterface`` over `solve_program` (see the module docstring on results).

    ``Solve(prog, initial_guess=None, solver_options=None[, result])`` returns (or fills) a
    ``MathematicalProgramResult``; options set for ``AdmmSolver.id()`` in ``solver_options``
    override fields of the constructor's settings (unknown keys raise SettingsError).
    `last_details` holds the `AdmmDetails` of the latest solve. With ``reuse_workspace`` the
    factorization and the iterate are kept across solves of same-shaped programs (SQP).
    """

    def __init__(self, settings: ADMMSettings | None = None, reuse_workspace: bool = True) -> None:
        SolverInterface.__init__(self)
        if settings is not None and not isinstance(settings, ADMMSettings):
            raise SettingsError(f"settings must be an ADMMSettings; got {type(settings).__name__}")
        self.settings = settings or ADMMSettings()
        self.reuse_workspace = reuse_workspace
        self._cache: dict = {}
        self.last_details: AdmmDetails | None = None

    @staticmethod
    def id() -> SolverId:
        """The SolverId under which options are read ("ADMM")."""
        return _SOLVER_ID

    def available(self) -> bool:
        return True

    def enabled(self) -> bool:
        return True

    def solver_id(self) -> SolverId:
        return _SOLVER_ID

    def AreProgramAttributesSatisfied(self, prog: MathematicalProgram) -> bool:
        return explain_unsupported(prog) == ""

    def ExplainUnsatisfiedProgramAttributes(self, prog: MathematicalProgram) -> str:
        return explain_unsupported(prog)

    def settings_for(self, solver_options: SolverOptions | None) -> ADMMSettings:
        """Constructor settings with the options given for ``AdmmSolver.id()`` applied."""
        if solver_options is None:
            return self.settings
        opts = dict(solver_options.options.get(_SOLVER_ID.name(), {}))
        common = solver_options.options.get("Drake", {})
        if common.get("kPrintToConsole"):
            opts.setdefault("verbose", True)
        repro = common.get("kStandaloneReproductionFileName")
        if repro:
            opts.setdefault("dump_failed_qp_to", repro)
        return ADMMSettings.from_options(opts, self.settings) if opts else self.settings

    def Solve(self, prog, initial_guess=None, solver_options=None, result=None):
        settings = self.settings_for(solver_options)
        cache = self._cache if self.reuse_workspace else None
        out, details = solve_program(prog, initial_guess, settings, cache, result)
        self.last_details = details
        return out if result is None else None

    def reset(self) -> None:
        """Forget the cached workspace (next solve sets up and cold starts)."""
        self._cache.clear()
