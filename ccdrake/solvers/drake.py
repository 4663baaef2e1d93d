"""Our solvers as Drake ``SolverInterface``s: `AdmmSolver` (convex QPs) and `SqpSolver` (NLPs).

A program is read once by `ccdrake.solvers.parse.parse_program`; `program_to_qp` gives the
ADMM its QP and `ccdrake.solvers.nlp.ProgramNlp` gives the SQP its model. Status maps from our
enums to Drake's ``SolutionResult`` live here, once per solver.

Results. pydrake 1.51 cannot fill a fresh ``MathematicalProgramResult`` from Python
(``set_x_val`` on one aborts the process), so the returned result is produced by ClpSolver on a
tiny *carrier* LP over the same decision variables (``x == x_ours``, constant cost = our
objective): it then carries the decision-variable index, ``GetSolution`` returns our x exactly
and ``get_optimal_cost`` our objective; we overwrite the solution result with our status. Its
``get_solver_id()`` stays CLP's and ``get_solver_details`` is CLP's: ours (`AdmmDetails`,
`ccdrake.solvers.sqp.SqpResult`) come from ``last_details`` of the solver or, without shared
state, from `solve_qp_program` / `solve_nlp_program`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.sparse as sp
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
from ccdrake.solvers.admm import (
    ADMMSettings,
    AdmmWorkspace,
    NotPositiveDefinite,
    dump_problem,
    non_convex_result,
)
from ccdrake.solvers.nlp import ProgramNlp
from ccdrake.solvers.parse import parse_program
from ccdrake.solvers.qp import QPProblem, QPResult, QPStatus
from ccdrake.solvers.sqp import NlpModel, Sqp, SqpResult, SQPSettings, SqpStatus

__all__ = [
    "AdmmDetails",
    "AdmmSolver",
    "PythonSolver",
    "SqpSolver",
    "carrier_result",
    "explain_unsupported",
    "program_to_qp",
    "solve_nlp_program",
    "solve_qp_program",
]


class PythonSolver(SolverInterface):
    """A pure-Python solver registered under ``SOLVER_ID``: always available and enabled.

    Subclasses set ``SOLVER_ID`` and implement ``Solve`` and
    ``ExplainUnsatisfiedProgramAttributes``; ``AreProgramAttributesSatisfied`` follows from it,
    so a rejection always comes with a reason (Drake's pattern).
    """

    SOLVER_ID: SolverId

    @classmethod
    def id(cls) -> SolverId:
        """The SolverId under which options are read."""
        return cls.SOLVER_ID

    def available(self) -> bool:
        return True

    def enabled(self) -> bool:
        return True

    def solver_id(self) -> SolverId:
        return self.SOLVER_ID

    def AreProgramAttributesSatisfied(self, prog) -> bool:
        return self.ExplainUnsatisfiedProgramAttributes(prog) == ""

    #: Drake common options copied into our settings fields when not set for our id.
    COMMON_OPTIONS: dict[str, str] = {"kPrintToConsole": "verbose"}

    def settings_for(self, solver_options: SolverOptions | None):
        """The constructor's settings with the options given for ``id()`` applied (their
        ``from_options`` raises SettingsError on unknown keys), and Drake's common options
        mapped by `COMMON_OPTIONS`."""
        if solver_options is None:
            return self.settings
        opts = dict(solver_options.options.get(self.SOLVER_ID.name(), {}))
        common = solver_options.options.get("Drake", {})
        for drake_name, field_name in self.COMMON_OPTIONS.items():
            value = common.get(drake_name)
            if value:
                opts.setdefault(field_name, True if drake_name == "kPrintToConsole" else value)
        return type(self.settings).from_options(opts, self.settings) if opts else self.settings


# ---------------------------------------------------------------------------- ADMM
_ADMM_ID = SolverId("ADMM")

_QP_STATUS_TO_DRAKE = {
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
    ``1/2 x'Qx + b'x + c`` adds Q to P, b to q and c to the constant; bounding boxes are
    identity rows. Rows per binding: ``(kind, i)`` -> slice, see `ProgramMatrices`.
    """
    pm = parse_program(prog)
    problem = QPProblem(P=pm.P.tocsc(), q=pm.q, A=pm.A.tocsc(), l=pm.lo, u=pm.hi)
    return problem, pm.const, pm.rows


def carrier_result(prog: MathematicalProgram, x: np.ndarray, cost: float,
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


def solve_qp_program(prog: MathematicalProgram, initial_guess: np.ndarray | None = None,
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
        except NotPositiveDefinite as exc:
            ws = None
            qres = non_convex_result(problem, str(exc))
    if ws is not None:
        if workspace_cache is not None:
            workspace_cache.update(key=key, ws=ws)
        if initial_guess is not None:
            ws.warm_start(np.asarray(initial_guess, dtype=float).reshape(-1))
        qres = ws.solve()
    if qres.status is not QPStatus.SOLVED and settings.dump_failed_qp_to:
        qres.extras["dump_path"] = dump_problem(problem, settings.dump_failed_qp_to, qres.status)
    t2 = time.perf_counter()
    drake_status = _QP_STATUS_TO_DRAKE[qres.status]
    cost = qres.obj_val + const if np.isfinite(qres.obj_val) else qres.obj_val
    out = carrier_result(prog, qres.x, cost, drake_status, result)
    details = AdmmDetails(result=qres, problem=problem, rows=rows, drake_status=drake_status,
                          extract_time=t1 - t0, carrier_time=time.perf_counter() - t2)
    return out, details


def _same_pattern(M1: sp.csc_matrix, M2: sp.csc_matrix) -> bool:
    return (M1.shape == M2.shape and np.array_equal(M1.indptr, M2.indptr)
            and np.array_equal(M1.indices, M2.indices))


class AdmmSolver(PythonSolver):
    """Drake ``SolverInterface`` over `solve_qp_program` (see the module docstring on results).

    ``Solve(prog, initial_guess=None, solver_options=None[, result])`` returns (or fills) a
    ``MathematicalProgramResult``; options set for ``AdmmSolver.id()`` in ``solver_options``
    override fields of the constructor's settings (unknown keys raise SettingsError).
    `last_details` holds the `AdmmDetails` of the latest solve. With ``reuse_workspace`` the
    factorization and the iterate are kept across solves of same-shaped programs (SQP).
    """

    SOLVER_ID = _ADMM_ID
    COMMON_OPTIONS = {"kPrintToConsole": "verbose",
                      "kStandaloneReproductionFileName": "dump_failed_qp_to"}

    def __init__(self, settings: ADMMSettings | None = None, reuse_workspace: bool = True) -> None:
        SolverInterface.__init__(self)
        if settings is not None and not isinstance(settings, ADMMSettings):
            raise SettingsError(f"settings must be an ADMMSettings; got {type(settings).__name__}")
        self.settings = settings or ADMMSettings()
        self.reuse_workspace = reuse_workspace
        self._cache: dict = {}
        self.last_details: AdmmDetails | None = None


    def ExplainUnsatisfiedProgramAttributes(self, prog: MathematicalProgram) -> str:
        return explain_unsupported(prog)

    def Solve(self, prog, initial_guess=None, solver_options=None, result=None):
        settings = self.settings_for(solver_options)
        cache = self._cache if self.reuse_workspace else None
        out, details = solve_qp_program(prog, initial_guess, settings, cache, result)
        self.last_details = details
        return out if result is None else None

    def reset(self) -> None:
        """Forget the cached workspace (next solve sets up and cold starts)."""
        self._cache.clear()


# ---------------------------------------------------------------------------- SQP
_SQP_ID = SolverId("SQP")

_SQP_STATUS_TO_DRAKE = {
    SqpStatus.CONVERGED: SolutionResult.kSolutionFound,
    SqpStatus.INFEASIBLE: SolutionResult.kInfeasibleConstraints,
    SqpStatus.ITERATION_LIMIT: SolutionResult.kIterationLimit,
    SqpStatus.TRUST_REGION_COLLAPSED: SolutionResult.kSolverSpecificError,
    SqpStatus.QP_FAILURE: SolutionResult.kSolverSpecificError,
    SqpStatus.STOPPED: SolutionResult.kIterationLimit,
}


class SqpSolver(PythonSolver):
    """l1 exact-penalty trust-region SQP (`ccdrake.solvers.sqp`), as a Drake solver.

    ``Solve(prog, initial_guess=None, solver_options=None[, result])`` wraps ``prog`` in a
    `ProgramNlp` (with the constructor's fast routes: ``fast_constraints`` description ->
    object with ``rows(x)``, ``fast_costs`` description -> object with ``residual(x)``), runs
    the SQP from the initial guess and returns (or fills) a ``MathematicalProgramResult`` built
    as `AdmmSolver` does (a carrier LP result holding our x and cost: its solver id and details
    stay CLP's); our `SqpResult` is `last_details` (its ``x`` is over the model's free
    variables; ``GetSolution`` gives every variable). ``callback(info)`` is called after every
    QP (`Sqp.solve`); returning True stops the solve. Options set for ``SqpSolver.id()`` in
    ``solver_options`` override settings fields (``"admm.<field>"`` for the nested ADMM).
    `solve_model` runs on any `NlpModel` directly.
    """

    SOLVER_ID = _SQP_ID

    def __init__(self, settings: SQPSettings | None = None,
                 fast_constraints: dict[str, Any] | None = None,
                 fast_costs: dict[str, Any] | None = None,
                 callback=None) -> None:
        SolverInterface.__init__(self)
        if settings is not None and not isinstance(settings, SQPSettings):
            raise SettingsError(f"settings must be an SQPSettings; got {type(settings).__name__}")
        self.settings = settings or SQPSettings()
        self.fast_constraints = fast_constraints
        self.fast_costs = fast_costs
        self.callback = callback
        self.last_details: SqpResult | None = None
        self._sqp = Sqp(self.settings)

    # -- SolverInterface ----------------------------------------------------------------------

    def ExplainUnsatisfiedProgramAttributes(self, prog: MathematicalProgram) -> str:
        vtypes = {str(v.get_type()) for v in prog.decision_variables()}
        bad = sorted(vtypes - {"Type.CONTINUOUS"})
        return f"SqpSolver needs continuous variables; got {bad}" if bad else ""

    def Solve(self, prog, initial_guess=None, solver_options=None, result=None):
        settings = self.settings_for(solver_options)
        out, _details = self._solve_program(prog, initial_guess, settings, result)
        return out if result is None else None

    def _solve_program(self, prog, x0, settings, result=None):
        why = self.ExplainUnsatisfiedProgramAttributes(prog)
        if why:
            raise ProblemError(why)
        model = ProgramNlp(prog, self.fast_constraints, self.fast_costs)
        if x0 is None:
            x0 = prog.GetInitialGuess(prog.decision_variables())
        x0 = np.asarray(x0, dtype=np.float64).reshape(-1)
        if x0.size != prog.num_vars():
            raise ProblemError(f"initial_guess must have .size = {prog.num_vars()}. "
                               f"Got .size = {x0.size} instead.")
        x0 = np.where(np.isnan(x0), 0.0, x0)
        details = self.solve_model(model, model.reduce(x0), callback=self.callback,
                                   settings=settings)
        out = carrier_result(prog, model.full(details.x), details.cost,
                             _SQP_STATUS_TO_DRAKE[details.status], result)
        return out, details

    def solve_model(self, model: NlpModel, x0, callback=None,
                    settings: SQPSettings | None = None) -> SqpResult:
        """`Sqp.solve` on a model (an `NlpModel`); the result is also `last_details`."""
        res = self._sqp.solve(model, x0, callback=callback,
                              settings=settings or self.settings)
        self.last_details = res
        return res


def solve_nlp_program(prog: MathematicalProgram, x0=None, settings: SQPSettings | None = None,
                      fast_constraints: dict[str, Any] | None = None,
                      result: MathematicalProgramResult | None = None,
                      fast_costs: dict[str, Any] | None = None,
                      ) -> tuple[MathematicalProgramResult, SqpResult]:
    """Solve ``prog`` by SQP from ``x0`` (default: the program's initial guess, NaN -> 0).

    Returns (Drake result holding x, the total cost and our status mapped to a
    SolutionResult, `SqpResult`). See `SqpSolver` for how the Drake result is built.
    """
    solver = SqpSolver(settings, fast_constraints, fast_costs)
    return solver._solve_program(prog, x0, solver.settings, result)
