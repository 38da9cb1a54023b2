"""Reference implementations of the same OCPs written as a plain user would, for the benchmark's comparisons.

The NMPC peers solve exactly the problem of `NonlinearMPC` (RK4 multiple shooting, trapezoidal
state cost, R on u, box bounds) — one with CasADi's `Opti` + ipopt, one with do-mpc (optional:
`pip install conveyor-twin[bench]`). The LMPC peer solves the paper's Eq. 5 as `LinearMPC` does
(linearised at the previous point, condensed, box bounds), the QP built in numpy every step and
handed to `qpsolvers.solve_qp` with piqp. They answer the Controller protocol, for the paper's
model only (the unicycle with kinematic dynamics).
"""

from __future__ import annotations

import time
from typing import Any

import casadi as ca
import numpy as np
import qpsolvers

from twin.control.base import ControlResult, align_heading
from twin.control.nmpc import unicycle_rk4
from twin.models import NU, NX, ParcelModel
from twin.planar import wrap_angle
from twin.scenario.schema import ControllerConfig

_IPOPT: dict[str, Any] = {"print_level": 0, "sb": "yes", "tol": 1e-10}
PAPER_MODEL = ParcelModel()


def _paper_model_only(model: ParcelModel | None) -> None:
    if model is not None and (model.kind, model.dynamics) != (PAPER_MODEL.kind, PAPER_MODEL.dynamics):
        raise ValueError(f"the peer MPCs implement the paper's unicycle only, not {model}")


class OptiNMPC:
    """Paper Eq. 6 in `casadi.Opti` with ipopt, warm-started from the shifted previous solution."""

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        _paper_model_only(model)
        self.horizon = h = cfg.horizon
        step = unicycle_rk4(cfg.ts, cfg.nmpc.rk4_steps)
        q, r = ca.diag(ca.DM(cfg.nmpc.q)), ca.diag(ca.DM(cfg.nmpc.r))
        opti = ca.Opti()
        self._x, self._u = opti.variable(NX, h + 1), opti.variable(NU, h)
        self._x0, self._ref = opti.parameter(NX), opti.parameter(NX, h + 1)
        cost = ca.MX(0)
        for i in range(h + 1):
            e = self._ref[:, i] - self._x[:, i]
            cost += cfg.ts * (0.5 if i in (0, h) else 1.0) * ca.bilin(q, e, e)
        for i in range(h):
            cost += cfg.ts * ca.bilin(r, self._u[:, i], self._u[:, i])
            opti.subject_to(self._x[:, i + 1] == step(self._x[:, i], self._u[:, i]))
        opti.subject_to(self._x[:, 0] == self._x0)
        opti.subject_to(opti.bounded(-cfg.v_max, self._u[0, :], cfg.v_max))
        opti.subject_to(opti.bounded(-cfg.omega_max, self._u[1, :], cfg.omega_max))
        opti.minimize(cost)
        opti.solver("ipopt", {"expand": True, "print_time": False}, _IPOPT)
        self._opti = opti
        self.reset()

    def reset(self) -> None:
        self._guess: tuple[np.ndarray, np.ndarray] | None = None

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        x0 = align_heading(np.asarray(x)[:NX], ref_states[0, 2])
        opti = self._opti
        opti.set_value(self._x0, x0)
        opti.set_value(self._ref, ref_states.T)
        if self._guess is None:
            opti.set_initial(self._x, ref_states.T)
        else:
            xs, us = self._guess
            opti.set_initial(self._x, np.column_stack([xs[:, 1:], xs[:, -1:]]))
            opti.set_initial(self._u, np.column_stack([us[:, 1:], us[:, -1:]]))
        start = time.perf_counter()
        try:
            sol = opti.solve()
            xs, us = np.asarray(sol.value(self._x)).reshape(NX, -1), np.asarray(sol.value(self._u)).reshape(NU, -1)
            ok = True
        except RuntimeError:
            xs, us = np.tile(x0[:, None], (1, self.horizon + 1)), np.zeros((NU, self.horizon))
            ok = False
        elapsed = 1e3 * (time.perf_counter() - start)
        self._guess = (xs, us) if ok else None
        return ControlResult(
            u=PAPER_MODEL.twist(us[:, 0]),
            predicted=xs.T.copy(),
            ok=ok,
            solver_ms=elapsed,
            status="solved" if ok else "failed",
        )


class DoMpcNMPC:
    """The same OCP in do-mpc: a discrete model with the RK4 step, lterm/mterm giving the trapezoid."""

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        import do_mpc

        _paper_model_only(model)
        self.horizon = h = cfg.horizon
        step = unicycle_rk4(cfg.ts, cfg.nmpc.rk4_steps)
        ocp = do_mpc.model.Model("discrete")  # do-mpc's model, not the ParcelModel argument
        xs = ocp.set_variable("_x", "x", (NX, 1))
        us = ocp.set_variable("_u", "u", (NU, 1))
        ref = ocp.set_variable("_tvp", "ref", (NX, 1))
        ocp.set_rhs("x", step(xs, us))
        q, r = ca.diag(ca.DM(cfg.nmpc.q)), ca.diag(ca.DM(cfg.nmpc.r))
        ocp.setup()
        xs, us, ref = ocp.x["x"], ocp.u["u"], ocp.tvp["ref"]  # do-mpc wants its own symbols here
        e = ref - xs
        mpc = do_mpc.controller.MPC(ocp)
        mpc.settings.n_horizon = h
        mpc.settings.t_step = cfg.ts
        mpc.settings.store_full_solution = False
        mpc.settings.nlpsol_opts = {f"ipopt.{k}": v for k, v in _IPOPT.items()} | {"print_time": False}
        # stage k carries Ts(e'Qe + u'Ru); the terminal ½Ts e'Qe completes the trapezoid (e_0 is fixed)
        mpc.set_objective(
            lterm=cfg.ts * (ca.bilin(q, e, e) + ca.bilin(r, us, us)), mterm=0.5 * cfg.ts * ca.bilin(q, e, e)
        )
        mpc.set_rterm(u=np.zeros(NU))
        mpc.bounds["lower", "_u", "u"] = np.array([-cfg.v_max, -cfg.omega_max])
        mpc.bounds["upper", "_u", "u"] = np.array([cfg.v_max, cfg.omega_max])
        template = mpc.get_tvp_template()
        self._window = np.zeros((h + 1, NX))

        def tvp(_t: float):
            for k in range(h + 1):
                template["_tvp", k, "ref"] = self._window[k]
            return template

        mpc.set_tvp_fun(tvp)
        mpc.setup()
        self._mpc = mpc
        self.reset()

    def reset(self) -> None:
        self._started = False

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        x0 = align_heading(np.asarray(x)[:NX], ref_states[0, 2])
        self._window[:] = ref_states
        if not self._started:
            self._mpc.x0 = x0
            self._mpc.set_initial_guess()
            self._started = True
        start = time.perf_counter()
        u = np.asarray(self._mpc.make_step(x0)).reshape(-1)
        elapsed = 1e3 * (time.perf_counter() - start)
        ok = bool(self._mpc.solver_stats["success"])
        predicted = (
            np.asarray(self._mpc.opt_x_num["_x", :, 0, 0]).reshape(-1, NX) if ok else np.tile(x0, (self.horizon + 1, 1))
        )
        return ControlResult(
            u=PAPER_MODEL.twist(u),
            predicted=predicted[: self.horizon + 1],
            ok=ok,
            solver_ms=elapsed,
            status="solved" if ok else "failed",
        )


class PlainLMPC:
    """Paper Eq. 5 the straightforward way: linearise, condense in numpy and call `qpsolvers.solve_qp` each step.

    Linearised at the previous measurement and input (the paper's formulation, as `LinearMPC`'s
    default), so both reach the same optimum; nothing is kept between steps but those two.
    """

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        _paper_model_only(model)
        self.horizon, self.ts = cfg.horizon, cfg.ts
        self._qbar = np.kron(np.eye(self.horizon), np.diag(cfg.lmpc.q))
        self._rbar = np.kron(np.eye(self.horizon), np.diag(cfg.lmpc.r))
        self._umax = np.tile([cfg.v_max, cfg.omega_max], self.horizon)
        self.reset()

    def reset(self) -> None:
        self._x_prev: np.ndarray | None = None
        self._u_prev = np.zeros(NU)

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        h, ts = self.horizon, self.ts
        theta_ref = float(ref_states[0, 2])
        x0 = align_heading(np.asarray(x[:3], dtype=float), theta_ref)
        at = x0 if self._x_prev is None else align_heading(self._x_prev[:3], theta_ref)
        v, w = self._u_prev
        c, s = np.cos(at[2]), np.sin(at[2])
        a = np.array([[1.0, 0.0, -ts * v * s], [0.0, 1.0, ts * v * c], [0.0, 0.0, 1.0]])
        b = ts * np.array([[c, 0.0], [s, 0.0], [0.0, 1.0]])
        drift = ts * np.array([v * c, v * s, w])
        free = np.zeros((h, NX))  # the poses under the previous input held
        gamma = np.zeros((NX * h, NU * h))  # how each input change moves each predicted pose
        d = x0 - at
        for i in range(h):
            d = a @ d + drift
            free[i] = at + d
            for j in range(i + 1):
                gamma[NX * i : NX * i + NX, NU * j : NU * j + NU] = np.linalg.matrix_power(a, i - j) @ b
        error = (free - ref_states[1:]).reshape(-1)
        hessian = 2.0 * (gamma.T @ self._qbar @ gamma + self._rbar)
        gradient = 2.0 * gamma.T @ self._qbar @ error
        nominal = np.tile(self._u_prev, h)
        started = time.perf_counter()
        solution = qpsolvers.solve_qp(
            hessian, gradient, lb=-self._umax - nominal, ub=self._umax - nominal, solver="piqp"
        )
        solver_ms = 1e3 * (time.perf_counter() - started)
        ok = solution is not None and bool(np.all(np.isfinite(solution)))
        du = solution if solution is not None and ok else -nominal  # no solution: stop
        u = du[:NU] + self._u_prev
        predicted = np.vstack([x0, free + (gamma @ du).reshape(h, NX)])
        predicted[:, 2] = theta_ref + wrap_angle(predicted[:, 2] - theta_ref)
        self._x_prev, self._u_prev = np.array(x, dtype=float), u
        return ControlResult(np.array([u[0], 0.0, u[1]]), predicted, ok, solver_ms, "solved" if ok else "no solution")
