"""Nonlinear MPC (paper Eq. 6) in CasADi: RK4 multiple shooting, built once, warm-started.

Decision variables are interleaved per stage, w = (x_0, u_0, x_1, u_1, …, x_H), the layout the
structure-exploiting solvers (fatrop) expect. The integral cost of Eq. 6 is evaluated with the
trapezoidal rule on the shooting grid for the state error,

    Ts · Σ_{i=0..H} c_i e_iᵀ Q e_i,   c_0 = c_H = ½, else 1,

and exactly for the input term, since u is held constant over each interval: Ts · Σ u_iᵀ R u_i.
As in the paper, R weighs u itself, not its deviation from the reference; with friction dynamics
Ts (u − ν)ᵀ R_c (u − ν) (`r_change`) also weighs the change each step asks of friction: without it
sqpmethod's solutions rang at half the control rate and a third of the solves on a lane change
failed (R_c = 30: start from rest 13 → 2 failures of 65, conveyor 9 → 0 of 400). Other parcel models
(`twin.models.ParcelModel`) add path constraints per stage, exact where the LMPC uses polygons:
the holonomic speed v_x² + v_y² ≤ v̄², and with friction dynamics the change from the parcel's
twist, |u − ν| ≤ (a_max, α_max) Ts (the translation as a disc for the holonomic model).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from twin.control.base import ControlResult, align_heading, model_state, outcome
from twin.control.lmpc import bind_buffers, input_bounds, input_rows, input_weights
from twin.control.separation import SLACK_MAX, SeparationRows
from twin.models import NX, ParcelModel
from twin.scenario.schema import ControllerConfig

_SQP_OPTIONS: dict[str, Any] = {
    "qpsol": "qrqp",
    # qrqp's own iteration cap: with the friction models' rows a failing QP otherwise ran 1000 iterations,
    # and a failing solve (30 SQP iterations) cost seconds; 200 keeps it near 0.1 s
    "qpsol_options": {
        "print_iter": False,
        "print_header": False,
        "print_info": False,
        "error_on_fail": False,
        "max_iter": 200,
    },
    "print_header": False,
    "print_iteration": False,
    "print_status": False,
    "print_time": False,
    "tol_pr": 1e-10,
    "tol_du": 1e-10,
    "min_step_size": 1e-14,
    "error_on_fail": False,
}
_IPOPT_OPTIONS: dict[str, Any] = {
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.tol": 1e-10,
    "ipopt.warm_start_init_point": "yes",
    "print_time": False,
    "error_on_fail": False,
}
_FATROP_OPTIONS: dict[str, Any] = {
    "structure_detection": "auto",
    "fatrop.print_level": 0,
    "fatrop.tol": 1e-10,
    "print_time": False,
    "error_on_fail": False,
}


KKT_PRIMAL_TOL = 1e-8  # max |g| [m, rad] of an accepted solution
KKT_DUAL_TOL = 1e-6  # max |∇L| of an accepted solution
# a separated solve stops at the levels it is accepted at: its slack's weight (1e8) leaves 1e-10 out of reach
SEPARATED_OPTIONS: dict[str, dict[str, Any]] = {"sqpmethod": {"tol_pr": KKT_PRIMAL_TOL, "tol_du": KKT_DUAL_TOL}}
RESCUE_ITER = 100  # IPOPT's iterations for a separated solve sqpmethod did not finish
MIN_SLOTS = 4  # neighbour slots of the first separated NLP (more: the next power of two, built when needed)


def _sqp_tolerance(model: ParcelModel) -> dict[str, float]:
    """sqpmethod's stopping tolerances beyond the 1e-10 the paper's model's results are recorded at.

    With friction dynamics the KKT acceptance level, 1e-8: the friction ramp's lag term costs the
    last iterations (holonomic friction on `conveyor`: 0.33 → 0.24 ms a step, the same RMS to 1e-9).
    """
    return {"tol_pr": 1e-8, "tol_du": 1e-8} if model.dynamics == "friction" else {}


def _buffered(
    fn: ca.Function, inputs: dict[str, np.ndarray], outputs: dict[str, np.ndarray]
) -> tuple[ca.FunctionBuffer, Callable[[], None]]:
    """fn's buffer interface reading `inputs` and writing `outputs` by name: (buffer, evaluator).

    The caller keeps the buffer (it must outlive the evaluator) and the arrays alive.
    """
    return bind_buffers(fn, [inputs[name] for name in fn.name_in()], [outputs[name] for name in fn.name_out()])


def unicycle_rk4(ts: float, steps: int) -> ca.Function:
    """F(x, u): `steps` classic RK4 steps of Eq. 1 over one interval of `ts` [s]."""
    return ParcelModel().step_function(ts, "rk4", steps)


@dataclass
class _Problem:
    """One compiled NLP and its buffers; `n_slack` slack variables follow the stages' w."""

    solver: ca.Function
    inputs: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]
    buffers: tuple[ca.FunctionBuffer, ...]  # kept alive while the evaluators are used
    evaluate: Callable[[], None]
    kkt: Callable[[], None]
    kkt_out: dict[str, np.ndarray]
    n_slack: int
    rescue: Callable[[], None] | None = None  # a second solver on the same buffers, run when the first fails

    def converged(self) -> bool:
        """Whether the last solve met the KKT acceptance levels (buffered calls report no solver stats)."""
        self.kkt()
        primal, stationarity = self.kkt_out["o0"][0], self.kkt_out["o1"][0]
        finite = np.all(np.isfinite(self.outputs["x"]))
        return bool(primal <= KKT_PRIMAL_TOL and stationarity <= KKT_DUAL_TOL and finite)


class NonlinearMPC:
    """Paper Eq. 6 solved by `cfg.nmpc.solver`; the NLP and its derivatives are generated once.

    With `flow.coordination = "mpc"` a second NLP is built on the first separated solve: the same
    stages plus, per neighbour slot, one row per stage n_kᵀ p_k ≥ bound_k − s (the LMPC's rows,
    `twin.control.separation`) and a slack s ≥ 0 costing ½ weight s², all given as parameters, so
    the rows change every step without a rebuild. Its slots come in powers of two (at least 4);
    unused slots get rows that always hold.
    """

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        self.model = model = model or ParcelModel()
        nx, nu = model.nx, model.nu
        self.horizon = h = cfg.horizon
        self._budget = cfg.time_budget_ms
        self.solver_name = cfg.nmpc.solver
        self.slack = 0.0  # the largest slack of the last separated solve [m] (flow.coordination = "mpc")
        step = model.step_function(cfg.ts, "rk4", cfg.nmpc.rk4_steps)
        q = ca.diag(ca.DM(cfg.q))
        r = ca.diag(ca.DM(input_weights(model, cfg.nmpc.r)))
        r_change = ca.diag(ca.DM(input_weights(model, cfg.nmpc.r_change)))
        xs = [ca.SX.sym(f"x{i}", nx) for i in range(h + 1)]
        us = [ca.SX.sym(f"u{i}", nu) for i in range(h)]
        x_init = ca.SX.sym("x_init", nx)
        x_ref = ca.SX.sym("x_ref", NX, h + 1)
        cost = ca.SX(0)
        for i in range(h + 1):
            e = x_ref[:, i] - xs[i][:NX]
            weight = 0.5 if i in (0, h) else 1.0
            cost += cfg.ts * weight * ca.bilin(q, e, e)
        # per stage: the path rows, then the gap to the next state (the order fatrop's structure detection reads)
        g, upper, equality = [xs[0] - x_init], [0.0] * nx, [True] * nx
        for i in range(h):
            cost += cfg.ts * ca.bilin(r, us[i], us[i])
            if model.dynamics == "friction":
                change = us[i] - xs[i][NX:]
                cost += cfg.ts * ca.bilin(r_change, change, change)
            for expr, bound in input_rows(model, cfg, us[i], xs[i], exact=True):
                g.append(expr)
                upper.append(float(bound))  # numbers: no `limits` were given
                equality.append(False)
            g.append(xs[i + 1] - step(xs[i], us[i]))  # gap-closing form fatrop detects
            upper += [0.0] * nx
            equality += [True] * nx
        w = []
        for i in range(h):
            w += [xs[i], us[i]]
        w.append(xs[h])
        self._xs, self._cost, self._g, self._upper, self._equality = xs, cost, g, upper, equality
        self._w_sym, self._p_sym = ca.vertcat(*w), ca.vertcat(x_init, ca.vec(x_ref))
        self._opts: dict[str, Any] = {
            "sqpmethod": {**_SQP_OPTIONS, "max_iter": cfg.nmpc.max_iter, **_sqp_tolerance(model)},
            "ipopt": {**_IPOPT_OPTIONS, "ipopt.max_iter": cfg.nmpc.max_iter},
            "fatrop": {**_FATROP_OPTIONS, "fatrop.max_iter": cfg.nmpc.max_iter, "equality": equality},
        }[self.solver_name]
        stage = nx + nu
        self._stage = stage
        self._n_w = stage * h + nx
        self._n_g = len(upper)
        self._u_index = np.concatenate([np.arange(stage * i + nx, stage * i + stage) for i in range(h)])
        self._x_index = np.concatenate([np.arange(stage * i, stage * i + nx) for i in range(h + 1)])
        self._u_max = np.tile(input_bounds(model, cfg), h)
        self._plain = self._build(0)
        self._separated: dict[int, _Problem] = {}  # neighbour slots -> the NLP with that many
        self._lam_g = np.zeros(self._n_g)  # the stages' multipliers of the last converged solve (warm start)
        self._lam_x = np.zeros(self._n_w)
        self._u_prev = np.zeros(nu)
        self.reset()

    def _build(self, slots: int) -> _Problem:
        """The NLP with `slots` neighbour slots (0: paper Eq. 6 alone), compiled, with its buffers."""
        h, cost, g, upper, equality = self.horizon, self._cost, list(self._g), list(self._upper), list(self._equality)
        w, p = self._w_sym, self._p_sym
        if slots:
            s = ca.SX.sym("s", slots)
            normals, bounds, weight = ca.SX.sym("n", 2, slots * h), ca.SX.sym("b", slots * h), ca.SX.sym("weight")
            cost = cost + 0.5 * weight * ca.sumsqr(s)
            for k in range(slots):
                for i in range(h):
                    col = k * h + i
                    g.append(bounds[col] - ca.dot(normals[:, col], self._xs[i + 1][:2]) - s[k])
                    upper.append(0.0)
                    equality.append(False)
            w, p = ca.vertcat(w, s), ca.vertcat(p, ca.vec(normals), bounds, weight)
        nlp = {"x": w, "p": p, "f": cost, "g": ca.vertcat(*g)}
        opts = {**self._opts, **(SEPARATED_OPTIONS.get(self.solver_name, {}) if slots else {})}
        solver = ca.nlpsol(f"nmpc{slots or ''}", self.solver_name, nlp, opts)
        # The solver is called through CasADi's buffer interface: a plain call converts every
        # argument to DM and costs ~40 µs, more than a warm-started SQP solve itself.
        inputs = {name: np.zeros(solver.nnz_in(name)) for name in solver.name_in()}
        outputs = {name: np.zeros(solver.nnz_out(name)) for name in solver.name_out()}
        inputs["lbx"][:], inputs["ubx"][:] = -np.inf, np.inf
        inputs["lbx"][self._u_index] = -self._u_max
        inputs["ubx"][self._u_index] = self._u_max
        inputs["lbx"][self._n_w :], inputs["ubx"][self._n_w :] = 0.0, SLACK_MAX
        is_eq = np.array(equality)
        inputs["ubg"][:] = upper
        inputs["lbg"][:] = np.where(is_eq, 0.0, -np.inf)
        buffer, evaluate = _buffered(solver, inputs, outputs)
        # buffered calls report no solver stats, so convergence is checked on the KKT conditions
        lam_g, lam_x = ca.SX.sym("lam_g", nlp["g"].numel()), ca.SX.sym("lam_x", w.numel())
        grad_l = ca.gradient(cost + ca.dot(lam_g, nlp["g"]), w) + lam_x
        excess = nlp["g"] - ca.DM(upper)  # > 0: a violated row
        violation = ca.if_else(ca.DM(is_eq), ca.fabs(excess), ca.fmax(excess, 0))
        kkt = ca.Function("nmpc_kkt", [w, p, lam_g, lam_x], [ca.mmax(violation), ca.mmax(ca.fabs(grad_l))])
        kkt_out = {"o0": np.zeros(1), "o1": np.zeros(1)}
        kkt_buffer, kkt_eval = _buffered(
            kkt, {"i0": outputs["x"], "i1": inputs["p"], "i2": outputs["lam_g"], "i3": outputs["lam_x"]}, kkt_out
        )
        buffers: tuple[ca.FunctionBuffer, ...] = (buffer, kkt_buffer)
        rescue = None
        if slots and self.solver_name == "sqpmethod":
            ipopt = ca.nlpsol(f"nmpc{slots}_rescue", "ipopt", nlp, {**_IPOPT_OPTIONS, "ipopt.max_iter": RESCUE_ITER})
            rescue_buffer, rescue = _buffered(ipopt, inputs, outputs)
            buffers += (rescue_buffer,)
        return _Problem(solver, inputs, outputs, buffers, evaluate, kkt_eval, kkt_out, slots, rescue)

    def reset(self) -> None:
        self._w: np.ndarray | None = None
        self._u_prev = np.zeros(self.model.nu)
        self._lam_g[:] = 0.0
        self._lam_x[:] = 0.0
        for problem in (self._plain, *self._separated.values()):
            problem.inputs["lam_g0"][:] = 0.0
            problem.inputs["lam_x0"][:] = 0.0

    def solve(self, x: np.ndarray, ref_states: np.ndarray) -> tuple[np.ndarray, float, bool, float]:
        """Solve once from measurement `x` against ref_states (H+1, 3): (w*, cost, converged, solve ms)."""
        return self._solve(self._plain, x, ref_states)

    def _solve(self, problem: _Problem, x: np.ndarray, ref_states: np.ndarray) -> tuple[np.ndarray, float, bool, float]:
        """`solve` on `problem`, whose parameters beyond the stages' (the separation rows) are already set."""
        nx, n_w, n_g = self.model.nx, self._n_w, self._n_g
        inputs, outputs = problem.inputs, problem.outputs
        x0 = align_heading(model_state(self.model, x, self._u_prev), ref_states[0, 2])
        w0 = inputs["x0"]
        if self._w is None:
            w0[:] = 0.0
            w0[self._x_index] = np.hstack([ref_states, np.zeros((len(ref_states), nx - NX))]).reshape(-1)
            w0[:nx] = x0
        else:
            w0[:n_w] = self._shifted(self._w)
            w0[n_w:] = 0.0
        inputs["lam_g0"][:n_g] = self._lam_g
        inputs["lam_x0"][:n_w] = self._lam_x
        p = inputs["p"]
        p[:nx] = x0
        p[nx : nx + ref_states.size] = ref_states.reshape(-1)
        start = time.perf_counter()
        problem.evaluate()
        elapsed = 1e3 * (time.perf_counter() - start)
        ok = problem.converged()
        if not ok and problem.rescue is not None:  # the same NLP from the same start, by IPOPT
            problem.rescue()
            elapsed = 1e3 * (time.perf_counter() - start)
            ok = problem.converged()
        w, cost = outputs["x"][:n_w].copy(), float(outputs["f"][0])
        if ok:
            self._lam_g[:] = outputs["lam_g"][:n_g]
            self._lam_x[:] = outputs["lam_x"][:n_w]
            inputs["lam_g0"][n_g:] = outputs["lam_g"][n_g:]
            inputs["lam_x0"][n_w:] = outputs["lam_x"][n_w:]
        return w, cost, ok, elapsed

    def _shifted(self, w: np.ndarray) -> np.ndarray:
        """Drop the first stage and repeat the last input and state: the usual MPC warm start."""
        return np.concatenate([w[self._stage :], w[-self._stage :]])

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        w, _, solved, solver_ms = self.solve(x, ref_states)
        return self._finish(x, w, solved, solver_ms)

    def step_separated(
        self, x: np.ndarray, ref_states: np.ndarray, ref_twist: np.ndarray, rows: SeparationRows, weight: float
    ) -> ControlResult:
        """`step` with separation rows (flow.coordination = "mpc"): one slack per neighbour, weighed by `weight`.

        The rows bound the predicted centres x_k[:2] of stages 1..H; the NLP with enough neighbour
        slots is built on first use (about 10 ms) and kept.
        """
        self.slack = 0.0
        if not len(rows.bounds):
            return self.step(x, ref_states, ref_twist)
        slots = max(MIN_SLOTS, 1 << (rows.n_groups - 1).bit_length())
        problem = self._separated.get(slots)
        if problem is None:
            problem = self._separated[slots] = self._build(slots)
        h, nx = self.horizon, self.model.nx
        normals = np.zeros((slots, h, 2))
        bounds = np.full((slots, h), -SLACK_MAX)  # an unused slot's rows always hold
        cols = rows.groups * h + rows.stages - 1
        normals.reshape(-1, 2)[cols] = rows.normals
        bounds.reshape(-1)[cols] = rows.bounds
        p = problem.inputs["p"]
        first = nx + NX * (h + 1)
        p[first : first + 2 * slots * h] = normals.reshape(-1)  # column k·H + i of the (2, slots·H) matrix
        p[first + 2 * slots * h : -1] = bounds.reshape(-1)
        p[-1] = weight
        w, _, solved, solver_ms = self._solve(problem, x, ref_states)
        if solved:
            self.slack = float(np.max(problem.outputs["x"][self._n_w :]))
        return self._finish(x, w, solved, solver_ms)

    def _finish(self, x: np.ndarray, w: np.ndarray, solved: bool, solver_ms: float) -> ControlResult:
        """The plan of a solve w (or its fallback), remembered for the next step, with its prediction."""
        ok, status = outcome(solved, solver_ms, self._budget, has_plan=self._w is not None)
        if not ok and self._w is not None:
            w = self._shifted(self._w)
        elif not ok:  # stop where the parcel is
            w = np.zeros(self._n_w)
            still = np.zeros(self.model.nx)  # at the measured pose, not moving
            still[:NX] = np.asarray(x, dtype=float)[:NX]
            w[self._x_index] = np.tile(still, self.horizon + 1)
        self._w = w
        u = w[self._u_index[: self.model.nu]].copy()
        self._u_prev = u
        predicted = w[self._x_index].reshape(-1, self.model.nx)[:, :NX]
        return ControlResult(u=self.model.twist(u), predicted=predicted, ok=ok, solver_ms=solver_ms, status=status)
