"""QP backends for the LMPC: a persistent piqp solver (the default), and any qpsolvers backend.

qpsolvers builds a new backend problem on every call, which costs more than the solve of a
10-variable QP. For the default backend the same piqp dense solver is therefore set up once and
only updated afterwards (called directly, not through qpsolvers); every other installed backend
goes through `qpsolvers.solve_problem`. The tests check that all of them return the same solution.
"""

from __future__ import annotations

import time
from typing import Protocol

import numpy as np
import qpsolvers


class QPBackend(Protocol):
    """min ½ xᵀPx + qᵀx s.t. lb ≤ x ≤ ub and G x ≤ h (when given).

    Returns x (None when no solution was found) and the solve time [ms].
    """

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        lb: np.ndarray,
        ub: np.ndarray,
        initvals: np.ndarray | None,
        G: np.ndarray | None = None,
        h: np.ndarray | None = None,
    ) -> tuple[np.ndarray | None, float]: ...


def _accepted(x: np.ndarray | None, lb: np.ndarray, ub: np.ndarray) -> np.ndarray | None:
    if x is None or not np.all(np.isfinite(x)):
        return None
    return np.clip(x, lb, ub)  # interior-point solutions sit a hair inside or outside the box


class QpsolversBackend:
    """Any installed qpsolvers backend, called through `qpsolvers.solve_problem`."""

    def __init__(self, name: str) -> None:
        self.name = name

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        lb: np.ndarray,
        ub: np.ndarray,
        initvals: np.ndarray | None,
        G: np.ndarray | None = None,
        h: np.ndarray | None = None,
    ) -> tuple[np.ndarray | None, float]:
        problem = qpsolvers.Problem(P=P, q=q, G=G, h=h, lb=lb, ub=ub)
        start = time.perf_counter()
        try:
            solution = qpsolvers.solve_problem(problem, solver=self.name, initvals=initvals)
        except (qpsolvers.QPError, ValueError, ArithmeticError):
            return None, 1e3 * (time.perf_counter() - start)
        elapsed = 1e3 * (time.perf_counter() - start)
        return (_accepted(solution.x, lb, ub) if solution.found else None), elapsed


class PersistentPiqp:
    """One piqp dense solver, set up on the first call and updated in place while the sizes stay the same."""

    def __init__(self) -> None:
        import piqp

        self._piqp = piqp
        self._solver: piqp.DenseSolver | None = None
        self._shape: tuple[int, int] = (0, 0)  # (variables, inequality rows) the solver was set up for

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        lb: np.ndarray,
        ub: np.ndarray,
        initvals: np.ndarray | None,
        G: np.ndarray | None = None,
        h: np.ndarray | None = None,
    ) -> tuple[np.ndarray | None, float]:
        start = time.perf_counter()
        p_fortran = P.T if P.flags.c_contiguous else np.asfortranarray(P)  # P is symmetric: its transpose is P
        rows = {} if G is None else {"G": np.asfortranarray(G), "h_u": h}
        shape = (len(q), 0 if G is None else len(G))
        if self._solver is None or shape != self._shape:
            self._solver = self._piqp.DenseSolver()
            self._solver.settings.verbose = False
            self._solver.setup(p_fortran, q, x_l=lb, x_u=ub, **rows)
            self._shape = shape
        else:
            self._solver.update(P=p_fortran, c=q, x_l=lb, x_u=ub, **rows)
        status = self._solver.solve()
        elapsed = 1e3 * (time.perf_counter() - start)
        if status != self._piqp.PIQP_SOLVED:
            return None, elapsed
        return _accepted(self._solver.result.x, lb, ub), elapsed


PERSISTENT = {"piqp": PersistentPiqp}  # backends kept alive between solves; the rest go through qpsolvers


def qp_backends() -> tuple[str, ...]:
    """Every QP backend name a scenario may choose: the persistent ones, then qpsolvers' installed ones."""
    return (*PERSISTENT, *sorted(set(qpsolvers.available_solvers) - set(PERSISTENT)))


def make_backend(name: str) -> QPBackend:
    """The persistent solver where there is one, qpsolvers for every other backend name."""
    return PERSISTENT[name]() if name in PERSISTENT else QpsolversBackend(name)
