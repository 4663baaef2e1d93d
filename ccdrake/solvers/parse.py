"""A Drake ``MathematicalProgram`` read once into matrices: the one parser of both front ends.

`parse_program` turns quadratic and linear costs, linear (in)equality constraints and bounding
boxes into sparse matrices, and lists everything else (generic costs and constraints, and the
constraints whose description names a "fast" row provider) for the caller to differentiate.
`ccdrake.solvers.drake.program_to_qp` (the ADMM's QP) and `ccdrake.solvers.nlp.ProgramNlp`
(the SQP's model) both start from it. Variables are in ``prog.decision_variables()`` order.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from pydrake.solvers import (
    BoundingBoxConstraint,
    LinearConstraint,
    LinearCost,
    MathematicalProgram,
    QuadraticCost,
)

__all__ = ["LINEAR_KINDS", "ProgramMatrices", "parse_program"]

#: The constraint kinds that become matrix rows, in row order, with their per-kind accessor.
LINEAR_KINDS = ("linear_equality_constraints", "linear_constraints", "bounding_box_constraints")


def _cat(xs, dtype):
    return np.concatenate(xs).astype(dtype) if xs else np.zeros(0, dtype)


@dataclass
class ProgramMatrices:
    """The parsed program (n variables).

    P (n, n) CSR, the sum of the quadratic costs' Q (``1/2 x'Px``); P_psd the same with every
    non-convex cost replaced by its PSD part (eigenvalues clipped at 0), a model Hessian;
    q (n,), const: linear part and constant of the costs. A (m, n) CSR, lo, hi (m,): the rows of
    the linear kinds of `LINEAR_KINDS` with bounding boxes as identity rows, and ``rows`` maps
    ``(kind, i)`` to the slice of binding ``getattr(prog, kind)()[i]``; ``is_box`` (m,) marks the
    bounding-box rows, and lower / upper (n,) intersect the boxes per variable.
    generic_costs: (evaluator, idx); generic_constraints: (name, evaluator, idx, keep, lo, hi)
    with ``keep`` the rows that have a finite bound; fast: (description, idx) of the constraints
    named in ``fast_descriptions``; fast_costs: (description, idx) of the costs named in
    ``fast_cost_descriptions``.
    """

    n: int
    P: sp.csr_matrix
    P_psd: sp.csr_matrix
    q: np.ndarray
    const: float
    A: sp.csr_matrix
    lo: np.ndarray
    hi: np.ndarray
    is_box: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    rows: dict = field(default_factory=dict)
    generic_costs: list = field(default_factory=list)
    generic_constraints: list = field(default_factory=list)
    fast: list = field(default_factory=list)
    fast_costs: list = field(default_factory=list)


def parse_program(prog: MathematicalProgram, fast_descriptions=(),
                  fast_cost_descriptions=()) -> ProgramMatrices:
    """Read ``prog`` into a `ProgramMatrices` (see there); one pass over costs and constraints."""
    n = prog.num_vars()
    fast_descriptions = set(fast_descriptions)
    fast_cost_descriptions = set(fast_cost_descriptions)

    def idx_of(b):
        return np.asarray(prog.FindDecisionVariableIndices(b.variables()), dtype=np.int64)

    q = np.zeros(n)
    const = 0.0
    generic_costs, fast_costs = [], []
    # QuadraticCost bindings grouped by evaluator (eq. 7's T - 1 steps share one), each group's
    # Q, PSD part, b and c read once and its index sets stacked: one vectorised pass per group.
    groups: dict = {}
    for b in prog.GetAllCosts():
        e, idx = b.evaluator(), idx_of(b)
        if isinstance(e, QuadraticCost):
            g = groups.get(id(e))
            if g is None:
                g = groups[id(e)] = (e, [])  # e is kept alive, so its id is not reused
            g[1].append(idx)
        elif isinstance(e, LinearCost):
            np.add.at(q, idx, np.asarray(e.a(), float).ravel())
            const += float(e.b())
        elif e.get_description() in fast_cost_descriptions:
            fast_costs.append((e.get_description(), idx))
        else:
            generic_costs.append((e, idx))
    pr, pc, pv, hv = [], [], [], []
    convex = True
    for e, idxs in groups.values():
        Q = np.asarray(e.Q(), float)
        Q = 0.5 * (Q + Q.T)
        Qh = Q
        if not e.is_convex():
            w, V = np.linalg.eigh(Q)
            Qh = (V * np.maximum(w, 0.0)) @ V.T
            convex = False
        I = np.stack(idxs)  # (B, k)
        B, k = I.shape
        pr.append(np.repeat(I, k, axis=1).ravel()), pc.append(np.tile(I, (1, k)).ravel())
        pv.append(np.tile(Q.ravel(), B)), hv.append(np.tile(Qh.ravel(), B))
        bv = np.asarray(e.b(), float).ravel()
        if bv.any():
            np.add.at(q, I.ravel(), np.tile(bv, B))
        const += B * float(e.c())
    rows_, cols_ = _cat(pr, np.int64), _cat(pc, np.int64)
    P = sp.csr_matrix((_cat(pv, float), (rows_, cols_)), shape=(n, n))
    P.eliminate_zeros()
    if convex:
        P_psd = P
    else:
        P_psd = sp.csr_matrix((_cat(hv, float), (rows_, cols_)), shape=(n, n))
        P_psd.eliminate_zeros()

    ar, ac, av, lo, hi, box = [], [], [], [], [], []
    rows: dict = {}
    lower, upper = np.full(n, -np.inf), np.full(n, np.inf)
    m = 0
    for kind in LINEAR_KINDS:
        for i, b in enumerate(getattr(prog, kind)()):
            e, idx = b.evaluator(), idx_of(b)
            if e.get_description() in fast_descriptions:
                continue
            k = e.num_constraints()
            blo = np.asarray(e.lower_bound(), float).ravel()
            bhi = np.asarray(e.upper_bound(), float).ravel()
            if kind == "bounding_box_constraints":
                r, c, v = np.arange(k), np.arange(k), np.ones(k)
                np.maximum.at(lower, idx, blo)
                np.minimum.at(upper, idx, bhi)
            else:
                S = sp.coo_matrix(e.get_sparse_A())
                r, c, v = S.row, S.col, S.data
            ar.append(r + m), ac.append(idx[c]), av.append(v), lo.append(blo), hi.append(bhi)
            box.append(np.full(k, kind == "bounding_box_constraints"))
            rows[(kind, i)] = slice(m, m + k)
            m += k
    A = sp.csr_matrix((_cat(av, float), (_cat(ar, np.int64), _cat(ac, np.int64))), shape=(m, n))
    generic, fast = [], []
    for b in prog.GetAllConstraints():
        e = b.evaluator()
        desc = e.get_description()
        if desc in fast_descriptions:
            fast.append((desc, idx_of(b)))
        elif not isinstance(e, (BoundingBoxConstraint, LinearConstraint)):
            blo = np.asarray(e.lower_bound(), float).ravel()
            bhi = np.asarray(e.upper_bound(), float).ravel()
            keep = np.isfinite(blo) | np.isfinite(bhi)
            generic.append((desc or type(e).__name__, e, idx_of(b), keep, blo[keep], bhi[keep]))
    return ProgramMatrices(n=n, P=P, P_psd=P_psd, q=q, const=const, A=A, lo=_cat(lo, float),
                           hi=_cat(hi, float), is_box=_cat(box, bool), lower=lower, upper=upper,
                           rows=rows, generic_costs=generic_costs, generic_constraints=generic,
                           fast=fast, fast_costs=fast_costs)
