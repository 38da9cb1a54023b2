"""The classical baseline the paper's conclusions ask for: reference feed-forward plus PD feedback.

The reference's own twist (v_x, v_y, ω)_ref, pre-computed from the path, is applied as it is, and
a PD law on the pose error in the parcel frame, e = Rᵀ(θ)(p_ref − p) and e_θ = θ_ref − θ, corrects
what it leaves:

- unicycle (Kanayama et al. 1990, with D terms): v = v_ref cos e_θ + k_x e_x + d_x ė_x,
  ω = ω_ref + k_lat v_ref e_y + k_θ sin e_θ + d_θ ė_θ — a unicycle cannot push sideways, so the
  lateral error steers it (k_lat = `lateral` in 1/m²; the lateral loop's natural frequency is
  v_ref √k_lat, so it scales with the speed);
- holonomic: (v_x, v_y) = R(e_θ) (v_x, v_y)_ref + k ⊙ e + d ⊙ ė, ω = ω_ref + k_θ e_θ + d_θ ė_θ.

The error rate ė is the change of e over the last step. The same bounds as the MPCs hold: the
speed is scaled into v_max, ω clipped to omega_max, and with friction dynamics the change from the
parcel's measured twist is clipped to what friction allows in one step. The "prediction" handed to
the plant's lookahead is the model rolled out under the held command.
"""

from __future__ import annotations

import math

import numpy as np

from twin.control.base import ControlResult, model_state
from twin.models import NX, ParcelModel, held_rollout, scale_into
from twin.planar import wrap_scalar
from twin.scenario.schema import ControllerConfig


class FeedforwardController:
    """Reference-twist feed-forward plus PD on the parcel-frame pose error (gains: `[controller.feedforward]`)."""

    def __init__(self, cfg: ControllerConfig, model: ParcelModel | None = None) -> None:
        self.model = model or ParcelModel()
        self.horizon = cfg.horizon
        self._ts = cfg.ts
        self._kp = np.array(cfg.feedforward.kp)
        self._kd = np.array(cfg.feedforward.kd)
        self._lateral = cfg.feedforward.lateral
        self._v_max, self._omega_max = cfg.v_max, cfg.omega_max
        self.reset()

    def reset(self) -> None:
        self._error: np.ndarray | None = None
        self._u = np.zeros(3)

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        x = np.asarray(x, dtype=float)
        pose, ref, ff = x[:NX], ref_states[0], ref_inputs[0]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        dx, dy = ref[0] - pose[0], ref[1] - pose[1]
        error = np.array([c * dx + s * dy, -s * dx + c * dy, wrap_scalar(ref[2] - pose[2])])
        rate = np.zeros(3) if self._error is None else (error - self._error) / self._ts
        if self._error is not None:  # the heading error's change, not a jump of 2π where it wraps
            rate[2] = wrap_scalar(error[2] - self._error[2]) / self._ts
        self._error = error
        kp, kd = self._kp, self._kd
        if self.model.kind == "unicycle":
            v = ff[0] * math.cos(error[2]) + kp[0] * error[0] + kd[0] * rate[0]
            omega = ff[2] + self._lateral * ff[0] * error[1] + kp[2] * math.sin(error[2]) + kd[2] * rate[2]
            u = np.array([v, 0.0, omega])
        else:
            ce, se = math.cos(error[2]), math.sin(error[2])
            u = np.array([ce * ff[0] - se * ff[1], se * ff[0] + ce * ff[1], ff[2]]) + kp * error + kd * rate
        u = self._bounded(u, model_state(self.model, x, self.model.inputs(self._u)))
        self._u = u
        return ControlResult(
            u=u, predicted=held_rollout(pose, u, self._ts, self.horizon), ok=True, solver_ms=0.0, status="solved"
        )

    def _bounded(self, u: np.ndarray, state: np.ndarray) -> np.ndarray:
        """u within the speed and turn-rate bounds and, with friction dynamics, the one-step change friction allows."""
        u[:2] = scale_into(u[:2], self._v_max)
        u[2] = min(max(u[2], -self._omega_max), self._omega_max)
        if self.model.dynamics == "friction":
            now = self.model.twist(state[NX:])
            lim = self.model.rate_limits(self._ts)
            u[:2] = now[:2] + scale_into(u[:2] - now[:2], lim[0])
            u[2] = now[2] + min(max(u[2] - now[2], -lim[-1]), lim[-1])
        return u
