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
from typing import Any

import casadi as ca
import numpy as np

from twin.control.base import ControlResult, align_heading, model_state, outcome
from twin.control.lmpc import bind_buffers, input_bounds, input_rows, input_weights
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


class NonlinearMPC:
    """Paper Eq. 6 solved by `cfg.nmpc.solver`; the NLP and its derivatives are generated once."""

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        self.model = model = model or ParcelModel()
        nx, nu = model.nx, model.nu
        self.horizon = h = cfg.horizon
        self._budget = cfg.time_budget_ms
        self.solver_name = cfg.nmpc.solver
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
                upper.append(bound)
                equality.append(False)
            g.append(xs[i + 1] - step(xs[i], us[i]))  # gap-closing form fatrop detects
            upper += [0.0] * nx
            equality += [True] * nx
        w = []
        for i in range(h):
            w += [xs[i], us[i]]
        w.append(xs[h])
        nlp = {"x": ca.vertcat(*w), "p": ca.vertcat(x_init, ca.vec(x_ref)), "f": cost, "g": ca.vertcat(*g)}
        opts: dict[str, Any] = {
            "sqpmethod": {**_SQP_OPTIONS, "max_iter": cfg.nmpc.max_iter, **_sqp_tolerance(model)},
            "ipopt": {**_IPOPT_OPTIONS, "ipopt.max_iter": cfg.nmpc.max_iter},
            "fatrop": {**_FATROP_OPTIONS, "fatrop.max_iter": cfg.nmpc.max_iter, "equality": equality},
        }[self.solver_name]
        self._solver = ca.nlpsol("nmpc", self.solver_name, nlp, opts)
        stage = nx + nu
        self._stage = stage
        self._n_w = stage * h + nx
        self._u_index = np.concatenate([np.arange(stage * i + nx, stage * i + stage) for i in range(h)])
        self._x_index = np.concatenate([np.arange(stage * i, stage * i + nx) for i in range(h + 1)])
        # The solver is called through CasADi's buffer interface: a plain call converts every
        # argument to DM and costs ~40 µs, more than a warm-started SQP solve itself.
        self._in = {name: np.zeros(self._solver.nnz_in(name)) for name in self._solver.name_in()}
        self._out = {name: np.zeros(self._solver.nnz_out(name)) for name in self._solver.name_out()}
        self._in["lbx"][:], self._in["ubx"][:] = -np.inf, np.inf
        u_max = np.tile(input_bounds(model, cfg), h)
        self._in["lbx"][self._u_index] = -u_max
        self._in["ubx"][self._u_index] = u_max
        is_eq = np.array(equality)
        self._in["ubg"][:] = upper
        self._in["lbg"][:] = np.where(is_eq, 0.0, -np.inf)
        self._buffer, self._eval = _buffered(self._solver, self._in, self._out)
        # buffered calls report no solver stats, so convergence is checked on the KKT conditions
        w_sym, p_sym = nlp["x"], nlp["p"]
        lam_g, lam_x = ca.SX.sym("lam_g", nlp["g"].numel()), ca.SX.sym("lam_x", w_sym.numel())
        grad_l = ca.gradient(cost + ca.dot(lam_g, nlp["g"]), w_sym) + lam_x
        excess = nlp["g"] - ca.DM(upper)  # > 0: a violated row
        violation = ca.if_else(ca.DM(is_eq), ca.fabs(excess), ca.fmax(excess, 0))
        kkt = ca.Function("nmpc_kkt", [w_sym, p_sym, lam_g, lam_x], [ca.mmax(violation), ca.mmax(ca.fabs(grad_l))])
        self._kkt_out = {"o0": np.zeros(1), "o1": np.zeros(1)}
        self._kkt_buffer, self._kkt = _buffered(
            kkt,
            {"i0": self._out["x"], "i1": self._in["p"], "i2": self._out["lam_g"], "i3": self._out["lam_x"]},
            self._kkt_out,
        )
        self._u_prev = np.zeros(nu)
        self.reset()

    def reset(self) -> None:
        self._w: np.ndarray | None = None
        self._u_prev = np.zeros(self.model.nu)
        self._in["lam_g0"][:] = 0.0
        self._in["lam_x0"][:] = 0.0

    def solve(self, x: np.ndarray, ref_states: np.ndarray) -> tuple[np.ndarray, float, bool, float]:
        """Solve once from measurement `x` against ref_states (H+1, 3): (w*, cost, converged, solve ms)."""
        nx = self.model.nx
        x0 = align_heading(model_state(self.model, x, self._u_prev), ref_states[0, 2])
        w0 = self._in["x0"]
        if self._w is None:
            w0[:] = 0.0
            w0[self._x_index] = np.hstack([ref_states, np.zeros((len(ref_states), nx - NX))]).reshape(-1)
            w0[:nx] = x0
        else:
            w0[:] = self._shifted(self._w)
        p = self._in["p"]
        p[:nx] = x0
        p[nx:] = ref_states.reshape(-1)
        start = time.perf_counter()
        self._eval()
        elapsed = 1e3 * (time.perf_counter() - start)
        self._kkt()
        primal, stationarity = self._kkt_out["o0"][0], self._kkt_out["o1"][0]
        w, cost = self._out["x"].copy(), float(self._out["f"][0])
        ok = bool(primal <= KKT_PRIMAL_TOL and stationarity <= KKT_DUAL_TOL and np.all(np.isfinite(w)))
        if ok:
            self._in["lam_g0"][:] = self._out["lam_g"]
            self._in["lam_x0"][:] = self._out["lam_x"]
        return w, cost, ok, elapsed

    def _shifted(self, w: np.ndarray) -> np.ndarray:
        """Drop the first stage and repeat the last input and state: the usual MPC warm start."""
        return np.concatenate([w[self._stage :], w[-self._stage :]])

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        w, _, solved, solver_ms = self.solve(x, ref_states)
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
