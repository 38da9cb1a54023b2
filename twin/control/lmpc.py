"""Linear MPC (paper Eq. 5) as a condensed QP, solved by a persistent piqp (default) or any qpsolvers backend.

All three formulations share one error model, a linear time-varying system in deviations
δ = x − x̄ from a nominal trajectory x̄ with inputs ũ = u − ū:

    δ(i+1) = A_i δ(i) + B_i ũ(i) + c_i,        c_i = F(x̄_i, ū_i) − x̄_{i+1}

- ``paper``: x̄ ≡ x_r, ū ≡ u_r, the pose and input of the previous iteration (the first step uses
  the current pose and u = 0), one (A_r, B_r) for the whole horizon, targets x_R(i) − x_r, R on
  u − u_r. The paper's Eq. 3 leaves out the drift c = Ts f(x_r, u_r); without it the model would
  predict a standing parcel at ũ = 0, so it is kept here.
- ``tracking``: x̄ = x_R, ū = u_R along the reference (the error model usual in unicycle MPC),
  targets 0, R on u − u_R.
- ``delta_u``: the tracking model with R replaced by a penalty on Δu (paper Sec. V).

The bounds G u ≤ b of Eq. 5 are box bounds on u itself (|v| ≤ v̄, |ω| ≤ ω̄), shifted into ũ.

The condensing (linearization, Γ, P, q) is written once as a CasADi expression and evaluated per
step through CasADi's buffer interface, which costs well under a microsecond: in plain numpy the
same build took ~50 µs, more than the solve (tests check it against the textbook recursion).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from twin.control.base import ControlResult, align_heading, outcome
from twin.control.qp import QPBackend, make_backend
from twin.models import NU, NX, symbolic_dynamics
from twin.scenario.schema import ControllerConfig


@dataclass(frozen=True)
class CondensedQP:
    """min ½ ũᵀPũ + qᵀũ s.t. lb ≤ ũ ≤ ub, plus what maps ũ back to inputs and predicted states."""

    P: np.ndarray
    q: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    u_nominal: np.ndarray  # ū (2H,): u = ũ + ū
    free: np.ndarray  # predicted states (H+1, 3) at ũ = 0
    gamma: np.ndarray  # (3(H+1), 2H): predicted states = free + gamma ũ

    def predict(self, u_tilde: np.ndarray) -> np.ndarray:
        """Predicted states (H+1, 3) of the linear model under ũ (2H,)."""
        return self.free + (self.gamma @ u_tilde).reshape(-1, NX)


def condensing_function(cfg: ControllerConfig) -> ca.Function:
    """qp(x0, x_lin, u_prev, x_ref, u_ref) → (P, q, lb, ub, ū, free, Γ) for `cfg.lmpc.formulation`.

    x0 is the measured pose (heading already next to θ_ref), (x_lin, u_prev) the previous pose and
    input, x_ref (3, H+1) and u_ref (2, H) the reference window, all column-major.
    """
    h, ts, form = cfg.horizon, cfg.ts, cfg.lmpc.formulation
    x0, x_lin, u_prev = ca.SX.sym("x0", NX), ca.SX.sym("x_lin", NX), ca.SX.sym("u_prev", NU)
    x_ref, u_ref = ca.SX.sym("x_ref", NX, h + 1), ca.SX.sym("u_ref", NU, h)
    xs, us = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
    f = xs + ts * symbolic_dynamics(xs, us)  # the Euler step (Eq. 2)
    jac = ca.Function("euler_jacobians", [xs, us], [f, ca.jacobian(f, xs), ca.jacobian(f, us)])
    u_tilde = ca.SX.sym("u_tilde", NU * h)
    if form == "paper":
        x_nom = ca.repmat(x_lin, 1, h + 1)
        u_nom = ca.repmat(u_prev, 1, h)
        f_r, a_r, b_r = jac(x_lin, u_prev)
        stages = [(a_r, b_r, f_r - x_lin)] * h
    else:
        x_nom, u_nom = x_ref, u_ref
        stages = []
        for i in range(h):
            f_i, a_i, b_i = jac(x_ref[:, i], u_ref[:, i])
            stages.append((a_i, b_i, f_i - x_ref[:, i + 1]))
    delta = x0 - x_nom[:, 0]
    predicted = [x0]
    cost = 0
    q = ca.diag(ca.DM(cfg.lmpc.q))
    for i, (a_i, b_i, c_i) in enumerate(stages):
        delta = a_i @ delta + b_i @ u_tilde[NU * i : NU * (i + 1)] + c_i
        x_i = x_nom[:, i + 1] + delta
        predicted.append(x_i)
        err = x_i - x_ref[:, i + 1]
        cost += ca.bilin(q, err, err)
    u_abs = ca.vec(u_nom) + u_tilde
    if form == "delta_u":
        du = u_abs - ca.vertcat(u_prev, u_abs[: NU * (h - 1)])
        cost += ca.bilin(ca.diag(ca.repmat(ca.DM(cfg.lmpc.r_delta), h, 1)), du, du)
    else:
        cost += ca.bilin(ca.diag(ca.repmat(ca.DM(cfg.lmpc.r), h, 1)), u_tilde, u_tilde)
    hess, grad = ca.hessian(cost, u_tilde)
    zero = ca.DM.zeros(NU * h)
    grad0 = ca.substitute(grad, u_tilde, zero)
    pred = ca.vertcat(*predicted)
    pred0 = ca.substitute(pred, u_tilde, zero)
    gamma = ca.jacobian(pred, u_tilde)  # exact: the prediction is affine in ũ
    u_max = ca.DM(np.tile([cfg.v_max, cfg.omega_max], h))
    u_flat = ca.vec(u_nom)
    outputs = [
        ca.densify(hess),
        ca.densify(grad0),
        -u_max - u_flat,
        u_max - u_flat,
        ca.densify(u_flat),
        ca.densify(pred0),
        ca.densify(gamma),
    ]
    names = ["P", "q", "lb", "ub", "u_nom", "free", "gamma_t"]
    return ca.Function(
        "lmpc_qp", [x0, x_lin, u_prev, x_ref, u_ref], outputs, ["x0", "x_lin", "u_prev", "x_ref", "u_ref"], names
    )


class LinearMPC:
    """Paper Eq. 5 with a selectable formulation; the QP expression is generated once."""

    def __init__(self, cfg: ControllerConfig, *, backend: QPBackend | None = None) -> None:
        """`backend` replaces the one `cfg.lmpc.solver` names (tests use a failing one)."""
        self.horizon = h = cfg.horizon
        self._budget = cfg.time_budget_ms
        self.formulation = cfg.lmpc.formulation
        self.solver = cfg.lmpc.solver
        self._backend = backend or make_backend(self.solver)
        self._fn = condensing_function(cfg)
        # persistent buffers the CasADi buffer interface reads and writes in place; CasADi is
        # column-major, so a C-ordered (cols, rows) array holds a (rows, cols) matrix: Γ arrives as Γᵀ
        self._x0, self._x_lin, self._u_prev_buf = np.zeros(NX), np.zeros(NX), np.zeros(NU)
        self._x_ref, self._u_ref = np.zeros((h + 1, NX)), np.zeros((h, NU))  # C order = CasADi's (3, H+1)
        n = NU * h
        self._out = [
            np.zeros((n, n)),
            np.zeros(n),
            np.zeros(n),
            np.zeros(n),
            np.zeros(n),
            np.zeros((h + 1, NX)),
            np.zeros((n, NX * (h + 1))),
        ]
        self._buffer, self._eval = self._fn.buffer()
        for i, arr in enumerate((self._x0, self._x_lin, self._u_prev_buf, self._x_ref, self._u_ref)):
            self._buffer.set_arg(i, memoryview(arr))
        for i, arr in enumerate(self._out):
            self._buffer.set_res(i, memoryview(arr))
        self.reset()

    def reset(self) -> None:
        self._u_prev = np.zeros(NU)
        self._x_prev: np.ndarray | None = None
        self._plan: np.ndarray | None = None

    def build_qp(
        self,
        x: np.ndarray,
        ref_states: np.ndarray,
        ref_inputs: np.ndarray,
        *,
        previous: tuple[np.ndarray, np.ndarray] | None = None,
        copy: bool = True,
    ) -> CondensedQP:
        """The condensed QP for measured pose `x` (3,) and the reference window (H+1, 3), (H, 2).

        `previous` = (pose, input) of the previous step, where the paper formulation linearises and
        Δu starts (default: what this controller saw and applied last). With `copy=False` the QP's
        arrays are the controller's buffers, valid until the next build.
        """
        x_prev, u_prev = previous if previous is not None else (self._x_prev, self._u_prev)
        theta_ref = float(ref_states[0, 2])
        self._x0[:] = align_heading(x, theta_ref)
        self._x_lin[:] = self._x0 if x_prev is None else align_heading(x_prev, theta_ref)
        self._u_prev_buf[:] = u_prev
        self._x_ref[:] = ref_states
        self._u_ref[:] = ref_inputs
        self._eval()
        p, q, lb, ub, u_nom, free, gamma_t = (arr.copy() for arr in self._out) if copy else self._out
        return CondensedQP(P=p, q=q, lb=lb, ub=ub, u_nominal=u_nom, free=free, gamma=gamma_t.T)

    def solve_qp(self, qp: CondensedQP, initvals: np.ndarray | None = None) -> tuple[np.ndarray | None, float]:
        """ũ* (2H,) or None when the backend finds no solution, and the solve time [ms]."""
        return self._backend.solve(qp.P, qp.q, qp.lb, qp.ub, initvals)

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        qp = self.build_qp(x, ref_states, ref_inputs, copy=False)  # used up within this step
        u_nom = qp.u_nominal
        warm = None if self._plan is None else np.concatenate([self._plan[NU:], self._plan[-NU:]]) - u_nom
        u_tilde, solver_ms = self.solve_qp(qp, warm)
        ok, status = outcome(u_tilde is not None, solver_ms, self._budget, has_plan=warm is not None)
        if not ok:
            u_tilde = np.clip(-u_nom if warm is None else warm, qp.lb, qp.ub)
        plan = u_tilde + u_nom
        self._plan = plan
        self._x_prev = np.array(x, dtype=float)
        self._u_prev = plan[:NU].copy()
        return ControlResult(
            u=plan[:NU].copy(), predicted=qp.predict(u_tilde), ok=ok, solver_ms=solver_ms, status=status
        )
