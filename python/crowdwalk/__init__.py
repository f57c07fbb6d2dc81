"""crowdwalk from Python: the lexicographic solver, scenarios and runs, a step-by-step
environment and sweeps (doc/python.md). Arrays in and out are numpy arrays."""

from ._crowdwalk import (  # noqa: F401  (the public names of the extension)
    PERSON_FIELDS,
    ROBOT_FIELDS,
    RUN_FIELDS,
    TRACE_COLUMNS,
    Error,
    Hierarchy,
    LexlsProblem,
    Result,
    Scenario,
    Solver,
    __version__,
    read_lexls,
)
from ._crowdwalk import write_lexls as _write_lexls
from .env import Env  # noqa: F401
from .runs import Run, run  # noqa: F401
from .sweeps import Sweep, read_sweep, sweep  # noqa: F401


def solve(problem, settings=None, x0=None, working_set=None):
    """Solves one hierarchy cold (or from x0/working_set) with a fresh Solver.

    problem: levels as a sequence of (A, lower, upper) or (A, b) (an equality level; None bounds
    are unbounded), a Hierarchy, or a LexlsProblem (read_lexls). Returns a Result: x, violation,
    level_violation_sq, working_set, status, iterations, info."""
    return Solver(settings, warm_start=False).solve(problem, x0=x0, working_set=working_set)


def write_lexls(path, problem, working_set=None, solution_guess=None, solution=None):
    """Writes levels, a Hierarchy or a LexlsProblem in the LexLS text format, atomically."""
    if not isinstance(problem, LexlsProblem) or working_set is not None or solution_guess is not None \
            or solution is not None:
        source = problem.hierarchy if isinstance(problem, LexlsProblem) else problem
        problem = LexlsProblem(source, working_set, solution_guess, solution)
    _write_lexls(path, problem)
