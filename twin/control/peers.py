"""Reference NMPC implementations of the same OCP in other tools, for the benchmark's comparisons.

Both solve exactly the problem of `NonlinearMPC` (RK4 multiple shooting, trapezoidal state cost,
R on u, box bounds) — one with CasADi's `Opti` + ipopt as a plain user would write it, one with
do-mpc (optional: `pip install conveyor-twin[bench]`). They answer the Controller protocol, for the
paper's model only (the unicycle with kinematic dynamics).
"""

from __future__ import annotations

import time
from typing import Any

import casadi as ca
import numpy as np

from twin.control.base import ControlResult, align_heading
from twin.control.nmpc import unicycle_rk4
from twin.models import NU, NX, ParcelModel
from twin.scenario.schema import ControllerConfig

_IPOPT: dict[str, Any] = {"print_level": 0, "sb": "yes", "tol": 1e-10}
PAPER_MODEL = ParcelModel()


def _paper_model_only(model: ParcelModel | None) -> None:
    if model is not None and (model.kind, model.dynamics) != (PAPER_MODEL.kind, PAPER_MODEL.dynamics):
        raise ValueError(f"the peer NMPCs implement the paper's unicycle only, not {model}")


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
