"""Compiled (numba) kernels of the ADMM iteration: where profiling showed Python overhead dominate.

One ADMM iteration on the SQP's QPs (n ~ 200-500, nnz(A) ~ 5k) is ~15 numpy calls of a few
microseconds of dispatch each, more than their arithmetic; `admm_steps` runs a whole chunk of
iterations (between two checks) in one compiled call, with the x-update's linear solve done
by the factor that `ccdrake.solvers.kkt.KKTSolver` computed (the explicit inverse, or the
banded Cholesky factor in LAPACK's lower band storage). numba installs from a pip wheel, no
compiler needed; ``cache=True`` keeps the compiled code between processes.
"""

from __future__ import annotations

import numpy as np
from ccdrake._jit import njit  # numba.njit with a per-machine cache (ccdrake._jit)

__all__ = ["admm_steps", "banded_cholesky_solve", "csr_matvec"]


@njit(cache=True, fastmath=False)
def csr_matvec(indptr, indices, data, v, out):  # pragma: no cover - compiled
    """out = M v for a CSR matrix (indptr, indices, data); out is overwritten."""
    n_rows = indptr.shape[0] - 1
    for i in range(n_rows):
        acc = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            acc += data[p] * v[indices[p]]
        out[i] = acc


@njit(cache=True, fastmath=False)
def banded_cholesky_solve(ab, b):  # pragma: no cover - compiled
    """Solve (L L') x = b in place, L in LAPACK lower band storage ab[i - j, j] = L[i, j]."""
    kd = ab.shape[0] - 1
    n = b.shape[0]
    for j in range(n):  # L y = b
        acc = b[j]
        lo = max(0, j - kd)
        for i in range(lo, j):
            acc -= ab[j - i, i] * b[i]
        b[j] = acc / ab[0, j]
    for j in range(n - 1, -1, -1):  # L' x = y
        acc = b[j]
        hi = min(n - 1, j + kd)
        for i in range(j + 1, hi + 1):
            acc -= ab[i - j, j] * b[i]
        b[j] = acc / ab[0, j]


@njit(cache=True, fastmath=False)
def admm_steps(steps, x, z, y, x_prev, y_prev, a_ptr, a_idx, a_val, at_ptr, at_idx, at_val,
               dense, inv, band, rho_v, inv_rho, sigma, alpha, q, lo, hi, w, zt, zr, rhs,
               xt):  # pragma: no cover - compiled
    """Run ``steps`` ADMM iterations in place (the OSQP splitting, see `ccdrake.solvers.admm`).

    A is given as CSR (a_*) and its transpose as CSR (at_*); ``dense`` selects the x-update
    solve: ``inv`` (n, n) explicit inverse, else ``band`` the banded Cholesky factor. x_prev /
    y_prev receive the iterate before the last step (for the infeasibility certificates).
    """
    n = x.shape[0]
    m = z.shape[0]
    beta = 1.0 - alpha
    for k in range(steps):
        if k == steps - 1:
            for i in range(n):
                x_prev[i] = x[i]
            for i in range(m):
                y_prev[i] = y[i]
        for i in range(m):
            w[i] = rho_v[i] * z[i] - y[i]
        csr_matvec(at_ptr, at_idx, at_val, w, rhs)
        for i in range(n):
            rhs[i] += sigma * x[i] - q[i]
        if dense:
            xt[:] = np.dot(inv, rhs)
        else:
            for i in range(n):
                xt[i] = rhs[i]
            banded_cholesky_solve(band, xt)
        csr_matvec(a_ptr, a_idx, a_val, xt, zt)
        for i in range(n):
            x[i] = beta * x[i] + alpha * xt[i]
        for i in range(m):
            zri = beta * z[i] + alpha * zt[i]
            zr[i] = zri
            v = zri + y[i] * inv_rho[i]
            if v < lo[i]:
                v = lo[i]
            elif v > hi[i]:
                v = hi[i]
            z[i] = v
            y[i] += rho_v[i] * (zri - v)


@njit(cache=True, fastmath=False)
def admm_residuals(x, z, y, a_ptr, a_idx, a_val, at_ptr, at_idx, at_val, p_ptr, p_idx, p_val,
                   q, inv_e, inv_cd, ax, px, aty):  # pragma: no cover - compiled
    """The norms `AdmmWorkspace.residuals` needs, in one pass (buffers ax, px, aty reused).

    Returns (sp_res, sp_n, r_prim, n_prim, sd_res, sd_n, r_dual, n_dual_scaled_parts...):
    scaled and unscaled infinity norms of A x - z, A x, z, P x + q + A'y, P x, A'y, q.
    """
    csr_matvec(a_ptr, a_idx, a_val, x, ax)
    csr_matvec(p_ptr, p_idx, p_val, x, px)
    csr_matvec(at_ptr, at_idx, at_val, y, aty)
    sp_res = 0.0
    sp_n = 0.0
    r_prim = 0.0
    n_prim = 0.0
    for i in range(z.shape[0]):
        d = abs(ax[i] - z[i])
        sp_res = max(sp_res, d)
        sp_n = max(sp_n, abs(ax[i]), abs(z[i]))
        r_prim = max(r_prim, d * inv_e[i])
        n_prim = max(n_prim, abs(ax[i]) * inv_e[i], abs(z[i]) * inv_e[i])
    sd_res = 0.0
    sd_n = 0.0
    r_dual = 0.0
    n_dual = 0.0
    for i in range(x.shape[0]):
        g = px[i] + q[i] + aty[i]
        sd_res = max(sd_res, abs(g))
        sd_n = max(sd_n, abs(px[i]), abs(aty[i]), abs(q[i]))
        r_dual = max(r_dual, abs(g) * inv_cd[i])
        n_dual = max(n_dual, abs(px[i]) * inv_cd[i], abs(aty[i]) * inv_cd[i])
    return sp_res, sp_n, r_prim, n_prim, sd_res, sd_n, r_dual, n_dual


@njit(cache=True, fastmath=False)
def infeasibility_hints(x, x_prev, y, y_prev, e, d, u_fin, l_fin, q_u,
                        eps_prim_inf, eps_dual_inf):  # pragma: no cover - compiled
    """Cheap first tests of the certificates: (primal may be infeasible, dual may be).

    Primal: with cert = E (y - y_prev), ``u'cert+ + l'cert- < -eps ||cert||``. Dual: with
    cert = D (x - x_prev), ``q'cert < -eps ||cert||``. Only when a test passes does the caller
    build and check the full certificate.
    """
    norm = 0.0
    s = 0.0
    for i in range(y.shape[0]):
        c = e[i] * (y[i] - y_prev[i])
        norm = max(norm, abs(c))
        s += u_fin[i] * c if c > 0 else l_fin[i] * c
    primal = norm > 1e-30 and s < -eps_prim_inf * norm
    norm = 0.0
    s = 0.0
    for i in range(x.shape[0]):
        c = d[i] * (x[i] - x_prev[i])
        norm = max(norm, abs(c))
        s += q_u[i] * c
    dual = norm > 1e-30 and s < -eps_dual_inf * norm
    return primal, dual
