"""Solvers behind Drake's SolverInterface: our ADMM QP solver and the SQP that uses it.

Both subclass `pydrake.solvers.SolverInterface`, so any Drake MathematicalProgram of the right
form can be handed to them, and Drake's OSQP, Clarabel and SNOPT can be swapped in for checks.
"""

from ccdrake.solvers.admm import (
    ADMMSettings,
    AdmmDetails,
    AdmmSolver,
    AdmmWorkspace,
    explain_unsupported,
    program_to_qp,
    solve_problem,
    solve_program,
    solve_qp,
)
from ccdrake.solvers.qp import QPProblem, QPResult, QPStatus
from ccdrake.solvers.sqp import NlpModel, ProgramNlp, SqpResult, SqpSolver, SQPSettings, SqpStatus

__all__ = [
    "ADMMSettings",
    "AdmmDetails",
    "AdmmSolver",
    "AdmmWorkspace",
    "NlpModel",
    "ProgramNlp",
    "QPProblem",
    "QPResult",
    "QPStatus",
    "SQPSettings",
    "SqpResult",
    "SqpSolver",
    "SqpStatus",
    "explain_unsupported",
    "program_to_qp",
    "solve_problem",
    "solve_program",
    "solve_qp",
]
