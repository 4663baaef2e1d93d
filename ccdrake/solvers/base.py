"""The small part every Python solver of ours shares as a Drake ``SolverInterface``."""

from __future__ import annotations

from pydrake.solvers import SolverId, SolverInterface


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
