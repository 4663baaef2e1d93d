"""A Drake ``MathematicalProgram`` as an `NlpModel` for the SQP (`ccdrake.solvers.sqp`).

Quadratic and linear costs and linear constraints become exact matrices (parsed once by
`ccdrake.solvers.parse.parse_program`), any other cost or constraint is differentiated with
AutoDiffXd, unless its description names a *fast route*: a constraint route's ``rows(x)`` gives
its rows (the planner's collision constraint: all near pairs as rows, which Drake's fixed-size
view cannot express), a cost route's ``residual(x)`` its Gauss-Newton model. Variables that
the bounds fix (``lower == upper``: the path's start) are eliminated, so the SQP's QPs are over
the free variables only.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.solvers import MathematicalProgram

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.solvers.parse import parse_program

__all__ = ["ProgramNlp", "Rows"]


class Rows:
    """Linearised rows ``lo <= c + J dx <= hi``: c, lo, hi (R,), J sparse (R, n), and optional
    keys (R,) int64 naming each row across calls (dual warm starts). Unpacks as
    ``c, J, lo, hi``."""

    __slots__ = ("c", "J", "lo", "hi", "keys")

    def __init__(self, c, J, lo, hi, keys=None) -> None:
        self.c, self.J, self.lo, self.hi, self.keys = c, J, lo, hi, keys

    def __iter__(self):
        return iter((self.c, self.J, self.lo, self.hi))


class _Bfgs:
    """Damped BFGS model (Powell 1978) of one generic cost binding's Hessian, k x k."""

    def __init__(self, k: int, init: float) -> None:
        self.B = init * np.eye(k)
        self.x = None
        self.g = None
        self.scaled = False

    def update(self, x: np.ndarray, g: np.ndarray) -> None:
        if self.x is not None:
            s_, y_ = x - self.x, g - self.g
            ss = float(s_ @ s_)
            if ss > 1e-24:
                sy = float(s_ @ y_)
                if not self.scaled and sy > 1e-12 * ss:
                    # Shanno-Phua scaling of the initial matrix on the first usable pair.
                    self.B = (float(y_ @ y_) / sy) * np.eye(len(x))
                    self.scaled = True
                Bs = self.B @ s_
                sBs = float(s_ @ Bs)
                if sBs > 1e-300:
                    theta = 1.0 if sy >= 0.2 * sBs else 0.8 * sBs / (sBs - sy)
                    rr = theta * y_ + (1.0 - theta) * Bs
                    self.B = self.B - np.outer(Bs, Bs) / sBs + np.outer(rr, rr) / float(s_ @ rr)
                    self.B = 0.5 * (self.B + self.B.T)
        self.x, self.g = x.copy(), g.copy()


class ProgramNlp:
    """A pydrake ``MathematicalProgram`` as an `NlpModel` over its free variables.

    - bounding boxes -> ``lower`` / ``upper`` (intersected); variables they fix are eliminated
      (``full`` / ``reduce`` map between the program's variables, in
      ``prog.decision_variables()`` order, and the model's);
    - linear (in)equality constraints -> rows with a constant Jacobian;
    - quadratic costs exactly (a non-convex one contributes its exact value and gradient, and
      the PSD part of its Hessian, eigenvalues clipped at 0, to the model Hessian); linear costs;
    - a cost whose description is a key of ``fast_costs``: ``fast_costs[desc].residual(x_b) ->
      (r, J)`` with the cost ``0.5 |r|^2`` (Gauss-Newton Hessian ``J'J``), ``x_b`` the values of
      that binding's variables, J (m, len(x_b)) dense or sparse;
    - any other cost by automatic differentiation of its evaluator, with a per-binding damped
      BFGS model Hessian (Powell damping keeps it positive definite; initial matrix
      ``generic_hessian_init * I``, rescaled by y'y / s'y at the first usable pair). The
      update uses every pair of successive evaluation points (accepted or trial);
    - a constraint whose description is a key of ``fast_constraints``:
      ``fast_constraints[desc].rows(x_b) -> Rows`` (or ``(c, J, lo, hi)``), J (R_b, len(x_b));
      R_b may vary between calls. Their rows come first, in the dict's order, then the linear
      rows, then the generic (autodiff) ones (rows with both bounds infinite dropped).

    ``row_blocks`` lists ``(name, start, stop)`` for the rows of the latest `constraints` call.
    """

    def __init__(self, prog: MathematicalProgram,
                 fast_constraints: dict[str, Any] | None = None,
                 fast_costs: dict[str, Any] | None = None,
                 generic_hessian_init: float = 1.0) -> None:
        if not (generic_hessian_init > 0 and np.isfinite(generic_hessian_init)):
            raise SettingsError(f"generic_hessian_init must be a finite float > 0; "
                                f"got {generic_hessian_init!r}")
        fast_constraints = dict(fast_constraints or {})
        fast_costs = dict(fast_costs or {})
        for kind, table, method in (("fast_constraints", fast_constraints, "rows"),
                                    ("fast_costs", fast_costs, "residual")):
            for desc, obj in table.items():
                if not callable(getattr(obj, method, None)):
                    raise ProblemError(f"{kind}[{desc!r}] must have a {method}(x) method; "
                                       f"got {type(obj).__name__}")
        self.prog = prog
        pm = parse_program(prog, fast_descriptions=fast_constraints,
                           fast_cost_descriptions=fast_costs)
        N = pm.n
        fixed = pm.lower == pm.upper
        self.free = np.flatnonzero(~fixed)
        self._fixed = np.flatnonzero(fixed)
        self._x_fixed = pm.lower[fixed].copy()
        self.n = self.free.size
        self.lower, self.upper = pm.lower[self.free], pm.upper[self.free]
        for kind, what, table, found in (
                ("fast_constraints", "constraint", fast_constraints, pm.fast),
                ("fast_costs", "cost", fast_costs, pm.fast_costs)):
            unused = sorted(set(table) - {d for d, _ in found})
            if unused:
                raise ProblemError(f"{kind} keys {unused} match no {what} description of the "
                                   f"program")
        where = {d: idx for d, idx in pm.fast}
        self._fast_cons = [(d, fast_constraints[d], where[d]) for d in fast_constraints]
        self._fast_costs = [(d, fast_costs[d], idx) for d, idx in pm.fast_costs]
        self._generic_cons = pm.generic_constraints
        # Position of every program variable in the model (-1: fixed), to map Jacobian columns.
        self._col = np.full(N, -1, dtype=np.int64)
        self._col[self.free] = np.arange(self.n)
        self._base = np.zeros(N)
        self._base[self._fixed] = self._x_fixed
        lin = np.flatnonzero(~pm.is_box)  # bounding boxes are the variable bounds
        self._A_lin = pm.A[lin].tocsc() if lin.size else sp.csc_matrix((0, N))
        self._A_lin_f = self._columns(self._A_lin, np.arange(N)) if lin.size else \
            sp.csr_matrix((0, self.n))
        self._lo_lin, self._hi_lin = pm.lo[lin], pm.hi[lin]
        # The quadratic part over the free variables: P_ff exactly, and the constant terms the
        # fixed variables contribute (P_fx x_fixed to the gradient, their own value).
        self._P_ff, Pfx_xf, val_xx = self._split_quadratic(pm.P)
        self._Ph_ff = self._P_ff if pm.P_psd is pm.P else self._split_quadratic(pm.P_psd)[0]
        self._q_f, self._q_x, self._const = pm.q[self.free], pm.q[self._fixed], pm.const
        self._g_fixed = Pfx_xf
        self._val_fixed = val_xx
        self._linear = bool(self._q_f.any() or self._q_x.any() or self._const)
        self._generic_costs = [(e, idx, _Bfgs(idx.size, generic_hessian_init))
                               for e, idx in pm.generic_costs]
        self.row_blocks: list[tuple[str, int, int]] = []

    def _split_quadratic(self, P: sp.spmatrix):
        """(P_ff csc (n, n), P_fx x_fixed (n,), 0.5 x_fixed' P_xx x_fixed) of a symmetric P."""
        Pc = P.tocoo()
        ci, cj = self._col[Pc.row], self._col[Pc.col]
        ff = (ci >= 0) & (cj >= 0)
        P_ff = sp.csc_matrix((Pc.data[ff], (ci[ff], cj[ff])), shape=(self.n, self.n))
        fx = (ci >= 0) & (cj < 0)
        g = np.zeros(self.n)
        np.add.at(g, ci[fx], Pc.data[fx] * self._base[Pc.col[fx]])
        xx = (ci < 0) & (cj < 0)
        k = self._fixed.size
        pos = np.full(self._col.size, -1, dtype=np.int64)
        pos[self._fixed] = np.arange(k)
        P_xx = sp.csc_matrix((Pc.data[xx], (pos[Pc.row[xx]], pos[Pc.col[xx]])), shape=(k, k))
        val = 0.5 * float(self._x_fixed @ (P_xx @ self._x_fixed))
        return P_ff, g, val

    # --- variables
    def full(self, x: np.ndarray) -> np.ndarray:
        """The program's variables (N,) for model variables x (n,)."""
        out = self._base.copy()
        out[self.free] = x
        return out

    def reduce(self, x_full: np.ndarray) -> np.ndarray:
        """Model variables (n,) of the program's variables (N,)."""
        return np.asarray(x_full, dtype=float).reshape(-1)[self.free]

    def _columns(self, J, idx: np.ndarray) -> sp.csr_matrix:
        """A binding's Jacobian (k, len(idx)) as rows over the model's variables."""
        k = J.shape[0]
        Jc = sp.coo_matrix(J)
        col = self._col[idx[Jc.col]]
        keep = col >= 0
        return sp.csr_matrix((Jc.data[keep], (Jc.row[keep], col[keep])), shape=(k, self.n))

    # --- NlpModel
    def cost(self, x: np.ndarray) -> tuple[float, np.ndarray, sp.spmatrix]:
        """Total cost of the program at x, its gradient and the PSD model Hessian."""
        Pfx = self._g_fixed
        grad = self._P_ff @ x + Pfx
        val = 0.5 * float(x @ (self._P_ff @ x)) + float(x @ Pfx) + self._val_fixed
        if self._linear:
            grad = grad + self._q_f
            val += float(self._q_f @ x + self._q_x @ self._x_fixed + self._const)
        H = self._Ph_ff
        if not (self._fast_costs or self._generic_costs):
            return val, grad, H
        X = self.full(x)
        for _, route, idx in self._fast_costs:
            r, Jb = route.residual(X[idx])
            r = np.asarray(r, float).ravel()
            if r.size == 0:
                continue
            Jm = self._columns(Jb if sp.issparse(Jb) else np.asarray(Jb, float).reshape(r.size, -1),
                               idx)
            val += 0.5 * float(r @ r)
            grad = grad + Jm.T @ r
            H = H + (Jm.T @ Jm)
        for e, idx, bfgs in self._generic_costs:
            xb = X[idx]
            y = e.Eval(InitializeAutoDiff(xb))
            val += float(np.sum(ExtractValue(y)))
            gb = np.sum(ExtractGradient(y), axis=0)
            gfull = np.zeros(X.size)
            np.add.at(gfull, idx, gb)
            grad = grad + gfull[self.free]
            bfgs.update(xb, gb)
            rows, cols = np.repeat(idx, idx.size), np.tile(idx, idx.size)
            r_, c_ = self._col[rows], self._col[cols]
            keep = (r_ >= 0) & (c_ >= 0)
            H = H + sp.csr_matrix((bfgs.B.ravel()[keep], (r_[keep], c_[keep])),
                                  shape=(self.n, self.n))
        return val, grad, sp.csc_matrix(H)

    def constraints(self, x: np.ndarray) -> Rows:
        """Rows ``lo <= c + J dx <= hi`` at x: fast routes, then linear, then generic."""
        X = self.full(x)
        Js, cs, los, his, keys = [], [], [], [], []
        blocks, m, keyed = [], 0, False
        for name, obj, idx in self._fast_cons:
            out = obj.rows(X[idx])
            cb, Jb, lo, hi = out
            kb = getattr(out, "keys", None) if isinstance(out, Rows) else None
            cb = np.asarray(cb, float).ravel()
            k = cb.size
            Jb = Jb if sp.issparse(Jb) else np.asarray(Jb, float).reshape(k, idx.size)
            if Jb.shape != (k, idx.size):
                raise ProblemError(f"fast constraint {name!r}: J must have shape "
                                   f"{(k, idx.size)}; got {Jb.shape}")
            if idx.size == X.size and np.array_equal(idx, np.arange(X.size)):
                Js.append(sp.csc_matrix(Jb)[:, self.free])  # a binding on every variable
            else:
                Js.append(self._columns(Jb, idx))
            cs.append(cb)
            los.append(np.broadcast_to(np.asarray(lo, float), (k,)).ravel())
            his.append(np.broadcast_to(np.asarray(hi, float), (k,)).ravel())
            keyed = keyed or kb is not None
            keys.append(None if kb is None else np.asarray(kb, np.int64))
            blocks.append((name, m, m + k))
            m += k
        if self._A_lin.shape[0]:
            k = self._A_lin.shape[0]
            Js.append(self._A_lin_f), cs.append(self._A_lin @ X)
            los.append(self._lo_lin), his.append(self._hi_lin), keys.append(None)
            blocks.append(("linear", m, m + k))
            m += k
        for name, e, idx, keep, lo, hi in self._generic_cons:
            y = e.Eval(InitializeAutoDiff(X[idx]))
            cb = ExtractValue(y).ravel()[keep]
            k = cb.size
            Js.append(self._columns(ExtractGradient(y)[keep], idx))
            cs.append(cb), los.append(lo), his.append(hi), keys.append(None)
            blocks.append((name, m, m + k))
            m += k
        self.row_blocks = blocks
        if not Js:
            z = np.zeros(0)
            return Rows(z, sp.csr_matrix((0, self.n)), z, z)
        J = sp.vstack(Js, format="csr") if len(Js) > 1 else sp.csr_matrix(Js[0])
        row_keys = None
        if keyed:  # rows without keys of their own are named by their index
            row_keys = np.concatenate([
                kb if kb is not None else -1 - np.arange(a, b, dtype=np.int64)
                for kb, (_, a, b) in zip(keys, blocks)])
        return Rows(np.concatenate(cs), J, np.concatenate(los), np.concatenate(his), row_keys)
