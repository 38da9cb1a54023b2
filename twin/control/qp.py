"""QP backends for the LMPC and the roller allocation: piqp and daqp called directly, any qpsolvers backend.

qpsolvers builds a new backend problem on every call, which costs more than the solve of a
10-variable QP. piqp's dense solver is therefore set up once and only updated afterwards, and
daqp (a dual active-set method) is called through its own binding; every other installed backend
goes through `qpsolvers.solve_problem`. The tests check that all of them return the same solution.

`auto` (the default) picks by structure: piqp for a QP with box bounds only (the paper's unicycle:
~25 µs), daqp once it has general rows (the holonomic speed polygon, the friction rate limits, the
allocation's speed limits), where piqp's interior point pays for every row in every iteration
(measured on the lane change, 15 variables and 40 rows: daqp 9 µs, piqp 82 µs, same optimum).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Protocol

import numpy as np
import qpsolvers

if TYPE_CHECKING:
    import piqp


class QPBackend(Protocol):
    """min ½ xᵀPx + qᵀx s.t. lb ≤ x ≤ ub and G x ≤ h (when given).

    Returns x (None when no solution was found) and the solve time [ms]. `warm_starts` says
    whether `solve` reads `initvals`: the LMPC builds its shifted plan only for a backend that does
    (a backend without the attribute is taken to read them).
    """

    warm_starts: bool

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
    # a few dozen numbers at most: checked as Python floats, at under half of numpy's isfinite().all()
    if x is None or not all(map(math.isfinite, x.tolist())):
        return None
    return np.minimum(np.maximum(x, lb), ub)  # interior-point solutions sit a hair inside or outside the box


class QpsolversBackend:
    """Any installed qpsolvers backend, called through `qpsolvers.solve_problem`."""

    warm_starts = True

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
    """One piqp dense solver, set up on the first call and updated in place while the sizes stay the same.

    An interior-point method: it takes no initial values.
    """

    warm_starts = False

    def __init__(self) -> None:
        import piqp

        self._piqp = piqp
        self._solved = piqp.PIQP_SOLVED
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
        shape = (len(q), 0 if G is None else len(G))
        solver = self._solver
        if solver is None or shape != self._shape:
            solver = self._setup(shape, p_fortran, q, lb, ub, G, h)
        elif G is None:  # the box-only QP (the paper's): no row arguments to build
            solver.update(P=p_fortran, c=q, x_l=lb, x_u=ub)
        else:
            solver.update(P=p_fortran, c=q, x_l=lb, x_u=ub, G=np.asfortranarray(G), h_u=h)
        status = solver.solve()
        elapsed = 1e3 * (time.perf_counter() - start)
        if status != self._solved:
            return None, elapsed
        return _accepted(solver.result.x, lb, ub), elapsed

    def _setup(
        self,
        shape: tuple[int, int],
        p_fortran: np.ndarray,
        q: np.ndarray,
        lb: np.ndarray,
        ub: np.ndarray,
        G: np.ndarray | None,
        h: np.ndarray | None,
    ) -> piqp.DenseSolver:
        """A new solver for these sizes (the first call, or rows added or gone)."""
        rows = {} if G is None else {"G": np.asfortranarray(G), "h_u": h}
        self._solver = solver = self._piqp.DenseSolver()
        solver.settings.verbose = False
        solver.setup(p_fortran, q, x_l=lb, x_u=ub, **rows)
        self._shape = shape
        return solver


class DirectDaqp:
    """daqp through its own binding: G x ≤ h rows after the simple bounds, no setup to keep (nor initial values)."""

    warm_starts = False

    def __init__(self) -> None:
        import daqp

        self._daqp = daqp
        self._sense: np.ndarray | None = None
        self._upper = self._lower = np.zeros(0)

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
        n, m = len(q), 0 if G is None else len(G)
        if self._sense is None or len(self._sense) != n + m:  # buffers kept while the sizes stay
            self._sense = np.zeros(n + m, dtype=np.intc)
            self._upper, self._lower = np.empty(n + m), np.full(n + m, -1e30)
        upper, lower = self._upper, self._lower
        upper[:n], lower[:n] = ub, lb
        if m:
            upper[n:] = h
        rows = np.zeros((0, n)) if G is None else np.ascontiguousarray(G)
        x, _, flag, _ = self._daqp.solve(np.ascontiguousarray(P), q, rows, upper, lower, self._sense)
        elapsed = 1e3 * (time.perf_counter() - start)
        return (_accepted(np.asarray(x), lb, ub) if flag > 0 else None), elapsed  # 1 optimal, 2 soft optimal


class AutoBackend:
    """piqp for a box-only QP, daqp once there are general rows (see the module docstring)."""

    warm_starts = False

    def __init__(self) -> None:
        self._box, self._rows = PersistentPiqp(), DirectDaqp()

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
        backend = self._box if G is None or len(G) == 0 else self._rows
        return backend.solve(P, q, lb, ub, initvals, G, h)


# the backends called without qpsolvers
DIRECT: dict[str, Callable[[], QPBackend]] = {"auto": AutoBackend, "piqp": PersistentPiqp, "daqp": DirectDaqp}


def qp_backends() -> tuple[str, ...]:
    """Every QP backend name a scenario may choose: the direct ones, then qpsolvers' other installed ones."""
    return (*DIRECT, *sorted(set(qpsolvers.available_solvers) - set(DIRECT)))


def make_backend(name: str) -> QPBackend:
    """The direct solver where there is one, qpsolvers for every other backend name."""
    return DIRECT[name]() if name in DIRECT else QpsolversBackend(name)
