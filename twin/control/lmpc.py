"""Linear MPC (paper Eq. 5) as a condensed QP solved through qpsolvers.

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
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import qpsolvers

from twin.control.base import ControlResult, align_heading
from twin.scenario import ControllerConfig
from twin.unicycle import NU, NX, euler_step, linearize


@dataclass(frozen=True)
class CondensedQP:
    """min ½ ũᵀPũ + qᵀũ s.t. lb ≤ ũ ≤ ub, plus what maps ũ back to inputs and predicted states."""

    P: np.ndarray
    q: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    u_nominal: np.ndarray  # ū (H, 2): u = ũ + ū
    x_nominal: np.ndarray  # x̄ (H+1, 3): x = δ + x̄
    phi_delta0_w: np.ndarray  # Φ δ0 + w (3H,): predicted δ(1..H) at ũ = 0
    gamma: np.ndarray  # Γ (3H, 2H)
    delta0: np.ndarray  # δ(0) (3,)

    def predict(self, u_tilde: np.ndarray) -> np.ndarray:
        """Predicted states (H+1, 3) of the linear model under ũ (2H,)."""
        deltas = (self.phi_delta0_w + self.gamma @ u_tilde).reshape(-1, NX)
        return self.x_nominal + np.vstack([self.delta0, deltas])

    def cost(self, u_tilde: np.ndarray) -> float:
        """The objective without its constant part (for comparing solutions)."""
        return float(0.5 * u_tilde @ self.P @ u_tilde + self.q @ u_tilde)


class LinearMPC:
    """Paper Eq. 5 with a selectable formulation; the constant blocks are built once."""

    def __init__(self, cfg: ControllerConfig) -> None:
        self.horizon = cfg.horizon
        self.ts = cfg.ts
        self.formulation = cfg.lmpc.formulation
        self.solver = cfg.lmpc.solver
        h = self.horizon
        self._q_bar = np.kron(np.eye(h), np.diag(cfg.lmpc.q))
        r = cfg.lmpc.r_delta if self.formulation == "delta_u" else cfg.lmpc.r
        self._r_bar = np.kron(np.eye(h), np.diag(r))
        self._u_max = np.tile([cfg.v_max, cfg.omega_max], h)
        # Δu = D u − E u_prev, with D the block first-difference matrix
        self._diff = np.eye(NU * h) - np.eye(NU * h, k=-NU)
        self._p_delta = self._diff.T @ self._r_bar @ self._diff
        self.reset()

    def reset(self) -> None:
        self._u_prev = np.zeros(NU)
        self._x_prev: np.ndarray | None = None
        self._plan: np.ndarray | None = None

    def build_qp(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> CondensedQP:
        """The condensed QP for measured pose `x` (3,) and the reference window (H+1, 3), (H, 2)."""
        h, ts = self.horizon, self.ts
        x0 = align_heading(x, ref_states[0, 2])
        if self.formulation == "paper":
            x_lin = x0 if self._x_prev is None else align_heading(self._x_prev, ref_states[0, 2])
            a1, b1 = linearize(x_lin, self._u_prev, ts)
            a = np.broadcast_to(a1, (h, NX, NX))
            b = np.broadcast_to(b1, (h, NX, NU))
            c = np.broadcast_to(euler_step(x_lin, self._u_prev, ts) - x_lin, (h, NX))
            x_nom = np.broadcast_to(x_lin, (h + 1, NX))
            u_nom = np.broadcast_to(self._u_prev, (h, NU))
        else:
            a, b = linearize(ref_states[:-1], ref_inputs, ts)
            c = euler_step(ref_states[:-1], ref_inputs, ts) - ref_states[1:]
            x_nom, u_nom = ref_states, ref_inputs
        delta0 = x0 - x_nom[0]
        phi_w = np.empty((h, NX))
        gamma = np.zeros((h, NX, h, NU))
        prev = delta0
        for i in range(h):
            prev = a[i] @ prev + c[i]
            phi_w[i] = prev
            if i:
                gamma[i, :, :i] = np.einsum("ab,bjc->ajc", a[i], gamma[i - 1, :, :i])
            gamma[i, :, i] = b[i]
        gamma = gamma.reshape(h * NX, h * NU)
        phi_w = phi_w.reshape(-1)
        # cost Σ ‖δ(i) − d(i)‖²_Q: targets d = x_R − x̄ (zero when x̄ is the reference)
        residual = phi_w - (ref_states[1:] - x_nom[1:]).reshape(-1)
        gq = gamma.T @ self._q_bar
        p = gq @ gamma
        q = gq @ residual
        u_flat = np.ascontiguousarray(u_nom).reshape(-1)
        if self.formulation == "delta_u":
            p = p + self._p_delta
            shift = self._diff @ u_flat
            shift[:NU] -= self._u_prev
            q = q + self._diff.T @ self._r_bar @ shift
        else:
            p = p + self._r_bar
        return CondensedQP(
            P=p,
            q=q,
            lb=-self._u_max - u_flat,
            ub=self._u_max - u_flat,
            u_nominal=np.array(u_nom),
            x_nominal=np.array(x_nom),
            phi_delta0_w=phi_w,
            gamma=gamma,
            delta0=delta0,
        )

    def solve_qp(self, qp: CondensedQP, initvals: np.ndarray | None = None) -> tuple[np.ndarray | None, float]:
        """ũ* (2H,) or None when the backend finds no solution, and the solve time [ms]."""
        problem = qpsolvers.Problem(P=qp.P, q=qp.q, lb=qp.lb, ub=qp.ub)
        start = time.perf_counter()
        try:
            solution = qpsolvers.solve_problem(problem, solver=self.solver, initvals=initvals)
        except (qpsolvers.QPError, ValueError, ArithmeticError):
            return None, 1e3 * (time.perf_counter() - start)
        elapsed = 1e3 * (time.perf_counter() - start)
        if not solution.found or solution.x is None or not np.all(np.isfinite(solution.x)):
            return None, elapsed
        return np.clip(solution.x, qp.lb, qp.ub), elapsed

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        qp = self.build_qp(x, ref_states, ref_inputs)
        u_nom = qp.u_nominal.reshape(-1)
        warm = None if self._plan is None else np.concatenate([self._plan[NU:], self._plan[-NU:]]) - u_nom
        u_tilde, solver_ms = self.solve_qp(qp, warm)
        ok = u_tilde is not None
        if ok:
            status = "solved"
        elif self._plan is not None:
            status = "fallback: shifted previous plan"
            u_tilde = np.clip(warm, qp.lb, qp.ub)
        else:
            status = "fallback: stop"
            u_tilde = np.clip(-u_nom, qp.lb, qp.ub)
        plan = u_tilde + u_nom
        self._plan = plan
        self._x_prev = np.array(x, dtype=float)
        self._u_prev = plan[:NU].copy()
        return ControlResult(
            u=plan[:NU].copy(), predicted=qp.predict(u_tilde), ok=ok, solver_ms=solver_ms, status=status
        )
