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

Speed on the SQP's QPs (n ~ 90-430)
-----------------------------------
At these sizes Python overhead, not arithmetic, is the cost, so: K is assembled from a
precomputed pattern (`KKTPattern`: one ``bincount`` per refactorization); "auto" uses the
banded Cholesky (LAPACK ``dpbtrf``) when K is banded, else LU (or the explicit inverse for
n <= ``dense_max_n``); between checks the iterations run as one compiled call
(`ccdrake.solvers.kernels.admm_steps`, with its own banded substitution), so only checks,
rho updates and polishing go through Python (LU falls back to the fused numpy loop); Ruiz
stops once equilibrated. With ``polish`` the polish is also tried at checks once the residuals are
within ``early_polish_factor`` of the tolerances and the guessed active set is stable, and its
point is accepted only if it meets the same termination test (its duals are projected on the
normal cone of [l, u], so the test is the ADMM one, with exact complementarity).
"""

from __future__ import annotations

import dataclasses
import logging
import os
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.settings import check_fields  # reliability hook
from ccdrake.solvers.kernels import admm_residuals, admm_steps, infeasibility_hints
from ccdrake.solvers.kkt import (
    LINEAR_SOLVERS,
    KKTPattern,
    KKTSolver,
    MatVec,
    NotPositiveDefinite,
    Scaling,
    choose_linear_solver,
    ruiz,
)
from ccdrake.solvers.qp import QPProblem, QPResult, QPStatus

__all__ = ["ADMMSettings", "AdmmWorkspace", "NotPositiveDefinite", "solve_problem", "solve_qp"]

logger = logging.getLogger(__name__)

_RHO_MIN = 1e-6
_RHO_MAX = 1e6
_RHO_EQ_FACTOR = 1e3
_INF = 1e20  # bounds beyond this are treated as infinite (as OSQP_INFTY)
_POLISHABLE = (QPStatus.SOLVED, QPStatus.SOLVED_INACCURATE, QPStatus.MAX_ITER)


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
    early_polish_factor: float = 100.0
    """With ``polish``: at a check where both residuals are within this factor of their
    tolerances and the guessed active set is the same as at the previous check (and was not
    tried yet), polish; stop as SOLVED when the polished point meets the tolerances. This ends
    most SQP QPs long before the ADMM iterate itself converges. 0 disables (polish only at
    the end, as OSQP). (>= 0, dimensionless.) Default 100."""
    polish_delta: float = 1e-6
    """Regularisation of the polishing KKT system (> 0). Default 1e-6."""
    polish_refine_iter: int = 3
    """Iterative-refinement steps of polishing (>= 0). Default 3."""
    linear_solver: str = "auto"
    """x-update solver: "banded" (banded Cholesky, LAPACK pbtrf/pbtrs), "dense" (explicit
    inverse of K from the banded factor, one matrix-vector product per iteration), "lu"
    (sparse LU) or "auto": "dense" when n <= ``dense_max_n``, else "banded" when the bandwidth
    of K is at most ``max_bandwidth_fraction * n``, else "lu". Default "auto"."""
    dense_max_n: int = 0
    """For "auto": largest n that uses the dense inverse (>= 0). With the compiled iteration
    (`ccdrake.solvers.kernels`) the banded substitution costs O(n * bandwidth) per x-update
    against O(n^2) for the inverse, and the inverse's O(n^3) refactorisation after every rho
    update dominated the QP time of whole plans, so the inverse is off by default.
    Default 0."""
    max_bandwidth_fraction: float = 0.25
    """For "auto": largest bandwidth, as a fraction of n, that still uses the banded Cholesky
    (in (0, 1]). Default 0.25."""
    verbose: bool = False
    """Log one line per check at INFO level (otherwise DEBUG). Default False."""
    dump_failed_qp_to: str | None = None
    """Directory (or ``.npz`` path) where a QP that did not reach SOLVED is written with
    `QPProblem.save` (None disables). Default None."""

    def __post_init__(self) -> None:
        check_fields(self)  # ccdrake.settings: every field against its type (reliability hook)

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
        need(self.linear_solver in LINEAR_SOLVERS, "linear_solver", f"one of {LINEAR_SOLVERS}")
        need(0.0 < self.max_bandwidth_fraction <= 1.0, "max_bandwidth_fraction", "in (0, 1]")
        need(self.early_polish_factor >= 0 and np.isfinite(self.early_polish_factor),
             "early_polish_factor", "a finite float >= 0")
        need(isinstance(self.dense_max_n, (int, np.integer)) and not isinstance(
            self.dense_max_n, bool) and self.dense_max_n >= 0, "dense_max_n", "an int >= 0")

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
# Workspace: setup once, update vectors / matrix values, warm start, solve.
# --------------------------------------------------------------------------------------------


class _Buffers:
    """Preallocated work vectors of one ADMM solve (m rows, n variables)."""

    def __init__(self, n: int, m: int) -> None:
        self.w, self.zt, self.zr, self.tm = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
        self.rhs, self.tn, self.xt = np.empty(n), np.empty(n), np.empty(n)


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
            P, _, A, self.scale = ruiz(pb.P, pb.q, pb.A, s.scaling)
        else:
            P, A = pb.P.copy(), pb.A.copy()
            self.scale = Scaling(np.ones(pb.n), np.ones(pb.m), 1.0)
        self.P, self.A = sp.csc_matrix(P), sp.csc_matrix(A)
        self._Pmv = MatVec.transposed(self.P)  # P symmetric: P' v = P v
        self._Amv = MatVec.of(self.A)
        self._ATmv = MatVec.transposed(self.A)
        self._pattern = KKTPattern(self.P, self.A)
        self._kind = choose_linear_solver(s.linear_solver, self._pattern, s)
        sc = self.scale
        self._inv_E = 1.0 / sc.E
        self._inv_cD = 1.0 / (sc.c * sc.D)
        # Unscaled A (CSR and its transpose) for the infeasibility certificates.
        self._buf = (np.empty(pb.m), np.empty(pb.n), np.empty(pb.n))
        self._A_u = MatVec.of(pb.A)
        self._AT_u = MatVec.transposed(pb.A)
        self._P_u = MatVec.transposed(pb.P)

    def _set_vectors(self) -> None:
        pb, sc = self.problem, self.scale
        self.q = sc.c * sc.D * pb.q
        l, u = pb.l.copy(), pb.u.copy()
        l[l < -_INF] = -np.inf
        u[u > _INF] = np.inf
        self.l, self.u = sc.E * l, sc.E * u
        self._u_inf, self._l_inf = np.isinf(pb.u), np.isinf(pb.l)
        self._u_fin = np.where(self._u_inf, 0.0, pb.u)
        self._l_fin = np.where(self._l_inf, 0.0, pb.l)
        self._q_u_norm = float(np.max(np.abs(pb.q), initial=0.0))

    def _make_rho_vec(self, rho: float) -> np.ndarray:
        rv = np.full(self.problem.m, rho)
        free = np.isinf(self.l) & np.isinf(self.u)
        eq = (self.u - self.l) < 1e-4 * np.maximum(1.0, np.abs(self.u))
        rv[free] = _RHO_MIN
        rv[eq & ~free] = _RHO_EQ_FACTOR * rho
        return rv

    def _factor(self) -> None:
        data = self._pattern.values(self.settings.sigma, self._rho_vec)
        self._kkt = KKTSolver(self._pattern, data, self._kind)
        self._inv_rho_vec = 1.0 / self._rho_vec

    @property
    def linear_solver(self) -> str:
        """"banded", "dense" or "lu": the factorization in use."""
        return self._kkt.kind

    @property
    def bandwidth(self) -> int:
        """Bandwidth of K = P + sigma I + A'RA (largest |i - j| of its pattern)."""
        return self._pattern.bandwidth

    # -- public lifecycle -------------------------------------------------------------------
    def update(self, q=None, l=None, u=None, P=None, A=None) -> None:
        """Replace problem data; matrices must keep their shape (and, for speed, pattern).

        Vectors alone reuse the factorization (unless the set of equality rows changes).
        """
        pb = self.problem
        if P is None and A is None:
            self.problem = pb.with_vectors(q=q, l=l, u=u)
            self._set_vectors()
            rv = self._make_rho_vec(self.rho)
            if not np.array_equal(rv, self._rho_vec):
                self._rho_vec = rv
                self._factor()
                self.factorizations += 1
            return
        self.problem = QPProblem(
            P=pb.P if P is None else P, q=pb.q if q is None else q, A=pb.A if A is None else A,
            l=pb.l if l is None else l, u=pb.u if u is None else u,
        )
        if self.problem.A.shape != pb.A.shape:
            self.problem = pb
            raise ProblemError(
                f"update() keeps the shape of A: expected {pb.A.shape}, got {A.shape}"
            )
        xs, ys = self.unscaled_iterate()
        self._setup_matrices()
        self._set_vectors()
        self._rho_vec = self._make_rho_vec(self.rho)
        self._factor()
        self.factorizations += 1
        self.warm_start(xs, ys)

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        """Start the next solve from ``x`` (n,) and/or ``y`` (m,) (unscaled; z = A x)."""
        sc = self.scale
        if x is not None:
            x = np.asarray(x, dtype=float).reshape(-1)
            if x.size != self.problem.n or not np.all(np.isfinite(x)):
                raise ProblemError(f"warm-start x must be finite with .size = {self.problem.n}. "
                                   f"Got .size = {x.size} instead.")
            self.x = x / sc.D
            self.z = self._Amv(self.x)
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

    # -- ADMM steps (scaled space; `solve` runs the same steps fused and in place) --------
    def update_x(self, x: np.ndarray, z: np.ndarray, y: np.ndarray):
        """Solve the x-update; return (xt, zt) = (K^{-1} rhs, A xt)."""
        rhs = self.settings.sigma * x - self.q + self._ATmv(self._rho_vec * z - y)
        xt = self._kkt.solve(rhs)
        return xt, self._Amv(xt)

    def update_z(self, zr: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Project the relaxed z plus the scaled dual on [l, u]."""
        return np.clip(zr + y * self._inv_rho_vec, self.l, self.u)

    def update_y(self, y: np.ndarray, zr: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Dual ascent step."""
        return y + self._rho_vec * (zr - z)

    def residuals(self, x, z, y):
        """Unscaled (r_prim, r_dual, eps_prim, eps_dual) and the scaled normalisers for rho."""
        s = self.settings
        if self._buf is not None:  # compiled, one pass
            a, at, pm = self._Amv, self._ATmv, self._Pmv
            ax, px, aty = self._buf
            sp_res, sp_n, r_prim, n_prim, sd_res, sd_n, r_dual, n_dual = admm_residuals(
                x, z, y, a.indptr, a.indices, a.data, at.indptr, at.indices, at.data,
                pm.indptr, pm.indices, pm.data, self.q, self._inv_E, self._inv_cD, ax, px, aty)
            n_dual = max(n_dual, self._q_u_norm)
            return (r_prim, r_dual, s.eps_abs + s.eps_rel * n_prim,
                    s.eps_abs + s.eps_rel * n_dual, (sp_res, sd_res, sp_n, sd_n))
        Ax, Px, ATy = self._Amv(x), self._Pmv(x), self._ATmv(y)
        d = Ax - z
        sp_res = _amax(d)
        sp_n = max(_amax(Ax), _amax(z))
        d *= self._inv_E
        r_prim = _amax(d)
        n_prim = max(_amax(Ax * self._inv_E), _amax(z * self._inv_E))
        g = Px + self.q
        g += ATy
        sd_res = _amax(g)
        sd_n = max(_amax(Px), _amax(ATy), _amax(self.q))
        g *= self._inv_cD
        r_dual = _amax(g)
        Px *= self._inv_cD
        ATy *= self._inv_cD
        n_dual = max(_amax(Px), _amax(ATy), self._q_u_norm)
        eps_prim = s.eps_abs + s.eps_rel * n_prim
        eps_dual = s.eps_abs + s.eps_rel * n_dual
        return r_prim, r_dual, eps_prim, eps_dual, (sp_res, sd_res, sp_n, sd_n)

    def is_primal_infeasible(self, dy: np.ndarray) -> np.ndarray | None:
        """Unscaled certificate y (m,) if ``dy`` (scaled) proves ``l <= Ax <= u`` empty."""
        if dy.size == 0:
            return None
        cert = self.scale.E * dy  # unscaled up to the positive factor 1/c
        norm = _amax(cert)
        if norm <= 1e-30:
            return None
        eps = self.settings.eps_prim_inf * norm
        pos, neg = np.maximum(cert, 0.0), np.minimum(cert, 0.0)
        if self._u_fin @ pos + self._l_fin @ neg >= -eps:  # cheapest test first
            return None
        # Components pushing on an infinite bound must vanish.
        if np.any(pos[self._u_inf] > eps) or np.any(neg[self._l_inf] < -eps):
            return None
        if _amax(self._AT_u(cert)) > eps:
            return None
        return cert / norm

    def is_dual_infeasible(self, dx: np.ndarray) -> np.ndarray | None:
        """Unscaled certificate dx (n,) if ``dx`` (scaled) is a descent ray of the QP."""
        pb = self.problem
        cert = self.scale.D * dx
        norm = _amax(cert)
        if norm <= 1e-30:
            return None
        eps = self.settings.eps_dual_inf * norm
        if pb.q @ cert > -eps:
            return None
        if _amax(self._P_u(cert)) > eps:
            return None
        if pb.m:
            Adx = self._A_u(cert)
            if np.any(~self._u_inf & (Adx > eps)) or np.any(~self._l_inf & (Adx < -eps)):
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
        """Run ADMM from the current iterate; return a `QPResult` (unscaled).

        The steps of `update_x`, `update_z` and `update_y` run fused on preallocated buffers
        (one ``csr_matvec`` each for A' w and A xt, one factor solve, ~15 in-place ufuncs);
        residuals, infeasibility and rho are checked every ``check_every`` /
        ``adaptive_rho_interval`` iterations, and with ``polish`` an early polish is tried at
        checks once the residuals are within ``early_polish_factor`` of the tolerances.
        """
        s = self.settings
        t0 = time.perf_counter()
        log = logger.info if s.verbose else logger.debug
        n, m = self.problem.n, self.problem.m
        x, z, y = self.x.copy(), self.z.copy(), self.y.copy()
        x_prev, y_prev = np.empty(n), np.empty(m)
        bufs = _Buffers(n, m)
        w, zt, zr, rhs, xt = bufs.w, bufs.zt, bufs.zr, bufs.rhs, bufs.xt
        sigma, alpha = s.sigma, s.alpha
        q, lo, hi = self.q, self.l, self.u
        dense = self._kkt.kind == "dense"
        status = QPStatus.MAX_ITER
        prim_cert = dual_cert = None
        r_prim = r_dual = np.inf
        eps_p = eps_d = 0.0
        rho_updates = 0
        polished = None
        tried: set[bytes] = set()
        last_key = b""
        compiled = self._kkt.kind in ("dense", "banded")
        if compiled:
            a_mv, at_mv = self._Amv, self._ATmv
            band = self._kkt._chol if self._kkt.kind == "banded" else np.zeros((1, 1))
            inv = self._kkt._inv if dense else np.zeros((1, 1))
        k = 0
        while k < s.max_iter:
            # Iterations up to the next check or rho update run as one compiled chunk.
            nxt = min(s.max_iter, (k // s.check_every + 1) * s.check_every)
            if s.adaptive_rho:
                nxt = min(nxt, (k // s.adaptive_rho_interval + 1) * s.adaptive_rho_interval)
            check = nxt % s.check_every == 0 or nxt == s.max_iter
            rho_v, inv_rho = self._rho_vec, self._inv_rho_vec
            if compiled:
                if self._kkt.kind == "banded":
                    band = self._kkt._chol
                else:
                    inv = self._kkt._inv
                admm_steps(nxt - k, x, z, y, x_prev, y_prev, a_mv.indptr, a_mv.indices,
                           a_mv.data, at_mv.indptr, at_mv.indices, at_mv.data, dense, inv, band,
                           rho_v, inv_rho, sigma, alpha, q, lo, hi, w, zt, zr, rhs, xt)
                k = nxt
            else:
                k += 1
                if k == nxt:
                    x_prev[:] = x
                    y_prev[:] = y
                self._numpy_step(x, z, y, rho_v, inv_rho, bufs)
                if k < nxt:
                    continue
            adapt = s.adaptive_rho and k % s.adaptive_rho_interval == 0
            r_prim, r_dual, eps_p, eps_d, norms = self.residuals(x, z, y)
            if check:
                log("admm iter %d: r_prim %.3e r_dual %.3e rho %.3e", k, r_prim, r_dual, self.rho)
                if r_prim <= eps_p and r_dual <= eps_d:
                    status = QPStatus.SOLVED
                    break
                if (s.polish and s.early_polish_factor > 0
                        and r_prim <= s.early_polish_factor * eps_p
                        and r_dual <= s.early_polish_factor * eps_d):
                    guess = self._active_guess(z, y)
                    if guess[2] == last_key and guess[2] not in tried:
                        tried.add(guess[2])
                        polished = self._try_polish(guess)
                        if polished is not None:
                            status = QPStatus.SOLVED
                            break
                    last_key = guess[2]
                infeasible, prim_cert, dual_cert = self._infeasibility(x, x_prev, y, y_prev)
                if infeasible is not None:
                    status = infeasible
                    break
            if adapt and self.adapt_rho(norms):
                rho_updates += 1
        if status is QPStatus.MAX_ITER and r_prim <= 10 * eps_p and r_dual <= 10 * eps_d:
            status = QPStatus.SOLVED_INACCURATE
        self.x, self.z, self.y = x, z, y
        if polished is None and s.polish and status in _POLISHABLE:
            polished = self._try_polish(self._active_guess(z, y), no_worse=(r_prim, r_dual))
            if polished is not None:
                status = QPStatus.SOLVED
        return self._result(status, k, r_prim, r_dual, prim_cert, dual_cert, rho_updates, t0,
                            polished)

    def _numpy_step(self, x, z, y, rho_v, inv_rho, b: "_Buffers") -> None:
        """One ADMM iteration in numpy, in place (the reference for the compiled chunks)."""
        s = self.settings
        alpha, beta = s.alpha, 1.0 - s.alpha
        # x-update: (P + sigma I + A'RA) xt = sigma x - q + A'(R z - y).
        np.multiply(rho_v, z, out=b.w)
        b.w -= y
        self._ATmv(b.w, b.rhs)
        np.multiply(x, s.sigma, out=b.tn)
        b.rhs += b.tn
        b.rhs -= self.q
        xt = self._kkt.solve(b.rhs)
        self._Amv(xt, b.zt)
        # Relaxation.
        x *= beta
        xt *= alpha
        x += xt
        np.multiply(z, beta, out=b.zr)
        b.zt *= alpha
        b.zr += b.zt
        # z-update (projection) and dual update.
        np.multiply(y, inv_rho, out=z)
        z += b.zr
        np.clip(z, self.l, self.u, out=z)
        np.subtract(b.zr, z, out=b.tm)
        b.tm *= rho_v
        y += b.tm

    def _infeasibility(self, x, x_prev, y, y_prev):
        """(PRIMAL_/DUAL_INFEASIBLE or None, primal certificate, dual certificate) from the
        iterate differences since the last check (OSQP's tests; cheap hints first)."""
        s, sc = self.settings, self.scale
        maybe_p, maybe_d = infeasibility_hints(
            x, x_prev, y, y_prev, sc.E, sc.D, self._u_fin, self._l_fin, self.problem.q,
            s.eps_prim_inf, s.eps_dual_inf)
        prim_cert = dual_cert = None
        if maybe_p:
            prim_cert = self.is_primal_infeasible(y - y_prev)
            if prim_cert is not None:
                return QPStatus.PRIMAL_INFEASIBLE, prim_cert, None
        if maybe_d:
            dual_cert = self.is_dual_infeasible(x - x_prev)
            if dual_cert is not None:
                return QPStatus.DUAL_INFEASIBLE, None, dual_cert
        return None, prim_cert, dual_cert

    def _active_guess(self, z: np.ndarray, y: np.ndarray):
        """Rows guessed active at their lower / upper bound from the scaled (z, y), as OSQP's
        polish does, and a hashable key of the guess."""
        lower = (z - self.l < -y) & np.isfinite(self.l)
        upper = (self.u - z < y) & np.isfinite(self.u) & ~lower
        return lower, upper, np.packbits(lower).tobytes() + np.packbits(upper).tobytes()

    def _try_polish(self, guess, no_worse=None):
        """Polish on ``guess`` (from `_active_guess`); see `_polish`.

        Returns ``(x, y, z, r_prim, r_dual)`` unscaled when the polished point meets the
        termination tolerances (and, with ``no_worse``, has residuals no larger than the
        ADMM iterate's), else None.
        """
        out = _polish(self, guess[0], guess[1])
        if out is None:
            return None
        x_p, y_p, z_p, rp, rd, eps_p, eps_d = out
        if rp > eps_p or rd > eps_d:
            return None
        if no_worse is not None and (rp > max(no_worse[0], 1e-9) * 1.0001
                                     or rd > max(no_worse[1], 1e-9) * 1.0001):
            return None
        return x_p, y_p, z_p, rp, rd

    def _result(self, status, k, r_prim, r_dual, prim_cert, dual_cert, rho_updates, t0,
                polished=None):
        pb, sc = self.problem, self.scale
        x_u, y_u = self.unscaled_iterate()
        z_u = self.z / sc.E
        if status is QPStatus.PRIMAL_INFEASIBLE:
            # Keep the ray in the iterate out of the next warm start.
            self.y = np.zeros_like(self.y)
        if status is QPStatus.DUAL_INFEASIBLE:
            self.x = np.zeros_like(self.x)
            self.z = np.zeros_like(self.z)
        if polished is not None:
            x_u, y_u, z_u, r_prim, r_dual = polished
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
            polished=polished is not None, linear_solver=self.linear_solver,
            rho_updates=rho_updates,
        )


def _amax(v: np.ndarray) -> float:
    """``||v||_inf`` (0 for an empty vector) without ``np.max``'s keyword overhead."""
    return float(np.abs(v).max()) if v.size else 0.0


def _polish(ws: AdmmWorkspace, lower: np.ndarray, upper: np.ndarray):
    """Solve the equality QP on the guessed active set (OSQP's polish), in scaled space.

    With ``b`` the active bounds, the regularised KKT system ``[P + dI, Aa'; Aa, -dI]`` is
    reduced to ``(P + dI + Aa'Aa / d) x = ...`` (``ya = (Aa x - b) / d``), which lives on K's
    pattern, so it is assembled by `KKTPattern.values` and factored banded like K; iterative
    refinement against the unregularised system removes the effect of ``d``. Duals of the
    wrong sign are set to 0, so that ``y`` lies in the normal cone of ``[l, u]`` at ``z``
    (the active bound on active rows, the projection of A x elsewhere): the returned residuals
    are then exactly the termination test of the ADMM iterate. Returns
    ``(x, y, z, r_prim, r_dual, eps_prim, eps_dual)`` unscaled, or None on a failed solve.
    """
    s, sc, pb = ws.settings, ws.scale, ws.problem
    d = s.polish_delta
    act = lower | upper
    b = np.where(lower, ws.l, np.where(upper, ws.u, 0.0))
    r_act = act / d
    try:
        kkt = KKTSolver(ws._pattern, ws._pattern.values(d, r_act),
                         "lu" if ws._kkt.kind == "lu" else "banded")
    except NotPositiveDefinite:
        return None
    amv, atmv, pmv = ws._Amv, ws._ATmv, ws._Pmv
    # Residuals of the exact system  P x + q + A'ya = 0,  Aa x = b  (ya zero off the set).
    x = np.zeros(pb.n)
    ya = np.zeros(pb.m)
    for _ in range(1 + s.polish_refine_iter):
        r1 = -(pmv(x) + ws.q + atmv(ya))
        r2 = np.where(act, b - amv(x), 0.0)
        dx = kkt.solve_exact(r1 + atmv(r2 * r_act))
        dya = np.where(act, (amv(dx) - r2) / d, 0.0)
        x += dx
        ya += dya
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(ya))):
        return None
    signed = ws.l != ws.u  # equality rows take duals of either sign
    ya = np.where(lower & signed, np.minimum(ya, 0.0),
                  np.where(upper & signed, np.maximum(ya, 0.0), ya))
    x_u = sc.D * x
    y_u = sc.E * ya / sc.c
    Ax = ws._A_u(x_u)
    z_u = np.where(act, b / sc.E, np.clip(Ax, pb.l, pb.u))
    rp = _amax(Ax - z_u)
    Px, ATy = ws._P_u(x_u), ws._AT_u(y_u)
    rd = _amax(Px + pb.q + ATy)
    eps_p = s.eps_abs + s.eps_rel * max(_amax(Ax), _amax(z_u))
    eps_d = s.eps_abs + s.eps_rel * max(_amax(Px), _amax(ATy), ws._q_u_norm)
    return x_u, y_u, z_u, rp, rd, eps_p, eps_d


def dump_problem(problem: QPProblem, target: str, status: QPStatus) -> str:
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
    except NotPositiveDefinite as exc:
        res = non_convex_result(problem, str(exc))
    else:
        if warm_start is not None:
            if isinstance(warm_start, tuple):
                ws.warm_start(*warm_start)
            else:
                ws.warm_start(warm_start)
        res = ws.solve()
    if res.status is not QPStatus.SOLVED and settings.dump_failed_qp_to:
        res.extras["dump_path"] = dump_problem(problem, settings.dump_failed_qp_to, res.status)
    return res


def non_convex_result(problem: QPProblem, why: str) -> QPResult:
    logger.warning("ADMM: K is not positive definite (%s): P is not PSD", why)
    return QPResult(
        x=np.zeros(problem.n), y=np.zeros(problem.m), z=np.zeros(problem.m),
        status=QPStatus.NON_CONVEX, iterations=0, obj_val=np.nan, prim_res=np.inf,
        dual_res=np.inf, rho=np.nan, extras={"reason": why},
    )
