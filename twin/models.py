"""What a controller assumes about a parcel: its kinematics (unicycle or holonomic) and its dynamics.

- ``unicycle`` (the paper's Eqs. 1–3): state (x, y, θ), input (v, ω), ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω.
- ``holonomic``: the same state, input the parcel-frame twist (v_x, v_y, ω),
  ẋ = v_x cos θ − v_y sin θ, ẏ = v_x sin θ + v_y cos θ, θ̇ = ω: the rigid field of the rollers can move
  a parcel sideways as easily as forwards.
- ``friction`` dynamics add the parcel's own twist ν (in the input's components) to the state; the
  input is the commanded surface twist u, which drags the parcel by friction: its twist moves
  toward u at the friction acceleration a until it has reached it, which it must within the step,
  |Δ| = |u − ν| ≤ a·Ts (a = a_max = μ g on the translation, α_max = μ m g r̄ / I_zz on the rotation,
  r̄ the mean distance of the footprint from its centre: uniform pressure). The ramp takes
  τ = |Δ|/a, so over the step the pose advances with the twist u − Δ|Δ| / (2 a Ts): the command
  itself when it changes little (the kinematic model), the mean (ν + u)/2 at the full friction
  acceleration; then ν⁺ = u. Translation and rotation are bounded separately, not by one shared
  friction budget: an approximation on the safe side only while one of them is small.

The rates are written once over whatever array library is passed in (numpy or CasADi).
The twist every plant takes is always (v_x, v_y, ω) in the parcel frame; the unicycle's v_y is 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from twin.planar import wrap_angle

NX = 3  # the pose (x, y, θ)
NU = 2  # the unicycle's input (v, ω)
GRAVITY = 9.81  # [m/s²]
KINDS = ("unicycle", "holonomic")
DYNAMICS = ("kinematic", "friction")
_TWIST_SLICES = {"unicycle": slice(0, 3, 2), "holonomic": slice(0, 3)}  # ParcelModel.twist_slice


def unicycle_rates(theta: Any, v: Any, omega: Any, lib: Any) -> tuple[Any, Any, Any]:
    """(ẋ, ẏ, θ̇) = (v cos θ, v sin θ, ω) [m/s, m/s, rad/s] (Eq. 1), with `lib` = numpy or casadi."""
    return v * lib.cos(theta), v * lib.sin(theta), omega


def twist_rates(theta: Any, vx: Any, vy: Any, omega: Any, lib: Any) -> tuple[Any, Any, Any]:
    """(ẋ, ẏ, θ̇) of a parcel-frame twist (v_x, v_y, ω): the holonomic model's rates."""
    c, s = lib.cos(theta), lib.sin(theta)
    return vx * c - vy * s, vx * s + vy * c, omega


def twist_step(x: np.ndarray, twist: np.ndarray, ts: float) -> np.ndarray:
    """Forward-Euler step of poses (..., 3) under parcel-frame twists (..., 3) (Eq. 2 for v_y = 0)."""
    x = np.asarray(x, dtype=float)
    t = np.asarray(twist, dtype=float)
    return x + ts * np.stack(twist_rates(x[..., 2], t[..., 0], t[..., 1], t[..., 2], np), axis=-1)


def scale_into(v: np.ndarray, limit: float | np.ndarray) -> np.ndarray:
    """Planar vectors (..., 2) scaled down radially to |v| ≤ limit, directions kept: a speed bound as a disc."""
    v = np.asarray(v, dtype=float)
    norm = np.hypot(v[..., 0], v[..., 1])
    return v * np.minimum(1.0, np.asarray(limit) / np.maximum(norm, np.finfo(float).tiny))[..., None]


def held_rollout(pose: np.ndarray, twist: np.ndarray, ts: float, steps: int) -> np.ndarray:
    """Poses (steps+1, 3) of Euler steps under one held twist, in plain floats (numpy per step costs more here)."""
    x, y, th = (float(v) for v in pose[:3])
    vx, vy, omega = (float(v) for v in twist)
    out = [(x, y, th)]
    for _ in range(steps):
        c, s = math.cos(th), math.sin(th)
        x, y, th = x + ts * (vx * c - vy * s), y + ts * (vx * s + vy * c), th + ts * omega
        out.append((x, y, th))
    return np.array(out)


def tracking_error(x_ref: np.ndarray, x: np.ndarray) -> np.ndarray:
    """e = x_ref − x with the heading component wrapped to (−π, π] [m, m, rad]."""
    e = np.asarray(x_ref, dtype=float) - np.asarray(x, dtype=float)
    e[..., 2] = wrap_angle(e[..., 2])
    return e


@dataclass(frozen=True)
class ParcelModel:
    """The model one controller predicts with: kind, dynamics, and the friction limits of its parcel."""

    kind: str = "unicycle"
    dynamics: str = "kinematic"
    accel_max: float = math.inf  # μ g [m/s²] (friction dynamics)
    alpha_max: float = math.inf  # [rad/s²] (friction dynamics)

    def __post_init__(self) -> None:
        if self.kind not in KINDS or self.dynamics not in DYNAMICS:
            raise ValueError(
                f"ParcelModel({self.kind!r}, {self.dynamics!r}): allowed kinds {KINDS}, dynamics {DYNAMICS}"
            )

    @property
    def nu(self) -> int:
        """Input size: (v, ω) or (v_x, v_y, ω)."""
        return 2 if self.kind == "unicycle" else 3

    @property
    def nx(self) -> int:
        """State size: the pose, plus the parcel's twist with friction dynamics."""
        return NX + (self.nu if self.dynamics == "friction" else 0)

    @property
    def twist_index(self) -> list[int]:
        """Which twist components (v_x, v_y, ω) the inputs are."""
        return [0, 2] if self.kind == "unicycle" else [0, 1, 2]

    @property
    def twist_slice(self) -> slice:
        """`twist_index` as a slice: a view where the list gathers, several times cheaper on a controller step."""
        return _TWIST_SLICES[self.kind]

    def inputs(self, twist: np.ndarray) -> np.ndarray:
        """The model's inputs (..., nu) of parcel-frame twists (..., 3) (a unicycle drops v_y), a new array."""
        return np.asarray(twist)[..., self.twist_slice].copy()

    def twist(self, u: np.ndarray) -> np.ndarray:
        """The parcel-frame twist (3,) of an input (nu,): what every plant takes."""
        out = np.zeros(3)
        out[self.twist_slice] = u
        return out

    def rate_limits(self, ts: float) -> np.ndarray:
        """Largest change of each input over one step that friction allows (nu,) [m/s, rad/s]."""
        lim = [self.accel_max * ts] * (self.nu - 1) + [self.alpha_max * ts]
        return np.array(lim)

    def pose_rates(self, x: Any, u: Any, lib: Any) -> Any:
        """(ẋ, ẏ, θ̇) of the pose x under inputs u (CasADi or numpy column)."""
        if self.kind == "unicycle":
            return unicycle_rates(x[2], u[0], u[1], lib)
        return twist_rates(x[2], u[0], u[1], u[2], lib)

    def step_function(self, ts: float, method: str = "euler", substeps: int = 1, *, limits_input: bool = False) -> Any:
        """CasADi F(x, u) → x⁺ over one control step: Euler (the paper's Eq. 2) or `substeps` RK4 steps.

        With friction dynamics the pose moves under the twist the friction ramp gives on average
        over the step, and the twist becomes the command (see the module docstring). With
        `limits_input` it is F(x, u, limits), the rate limits (nu,) an input in place of
        `rate_limits(ts)`: one function then serves every parcel's.
        """
        import casadi as ca

        x, u = ca.SX.sym("x", self.nx), ca.SX.sym("u", self.nu)
        limits = ca.SX.sym("limits", self.nu) if limits_input else None
        pose = x[:NX]
        drive = self._ramp_mean(x[NX:], u, ts, ca, limits) if self.dynamics == "friction" else u

        def f(p: Any) -> Any:
            return ca.vertcat(*self.pose_rates(p, drive, ca))

        if method == "euler":
            nxt = pose + ts * f(pose)
        else:
            h = ts / substeps
            nxt = pose
            for _ in range(substeps):
                k1 = f(nxt)
                k2 = f(nxt + h / 2 * k1)
                k3 = f(nxt + h / 2 * k2)
                k4 = f(nxt + h * k3)
                nxt = nxt + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if self.dynamics == "friction":
            nxt = ca.vertcat(nxt, u)
        return ca.Function("F", [x, u] if limits is None else [x, u, limits], [nxt])

    def _ramp_mean(self, nu: Any, u: Any, ts: float, lib: Any, limits: Any = None) -> Any:
        """The mean twist u − Δ|Δ|/(2 a Ts) over a step in which friction ramps the parcel from ν to u.

        Written once over `lib` (CasADi for the controllers, numpy for the estimator's prediction);
        `limits` replace `rate_limits(ts)` (see `step_function`).
        """
        change = u - nu
        lim = self.rate_limits(ts) if limits is None else limits
        lin, ang = lim[0], lim[-1]
        tiny = 1e-12  # keeps |Δ| differentiable at Δ = 0
        if self.kind == "holonomic":
            size = lib.sqrt(change[0] ** 2 + change[1] ** 2 + tiny)
            lag = [change[0] * size / (2 * lin), change[1] * size / (2 * lin)]
        else:
            lag = [change[0] * lib.sqrt(change[0] ** 2 + tiny) / (2 * lin)]
        lag.append(change[-1] * lib.sqrt(change[-1] ** 2 + tiny) / (2 * ang))
        stack = getattr(lib, "vertcat", None)
        return u - (stack(*lag) if stack is not None else np.array(lag))

    def pose_step(self, pose: np.ndarray, nu: np.ndarray, u: np.ndarray, ts: float) -> tuple[np.ndarray, np.ndarray]:
        """One Euler step of the pose (3,) in numpy, and its Jacobian ∂pose⁺/∂pose (3, 3): the estimator's model.

        `nu` and `u` are model inputs (nu,): the parcel's twist at the start of the step (friction
        dynamics; unused by the kinematic model) and the command. The same step as
        `step_function(ts, "euler")`, so the filter predicts what the LMPC does.
        """
        drive = self._ramp_mean(nu, u, ts, np) if self.dynamics == "friction" else u
        rates = np.array(self.pose_rates(pose, drive, np), dtype=float)
        jac = np.eye(NX)
        jac[0, 2], jac[1, 2] = -ts * rates[1], ts * rates[0]  # ∂(ẋ, ẏ)/∂θ is the velocity turned by 90°
        return np.asarray(pose, dtype=float)[:NX] + ts * rates, jac

    def state(self, pose: np.ndarray, twist: np.ndarray) -> np.ndarray:
        """The model state (nx,) from a pose (3,) and the parcel's measured twist (3,)."""
        if self.dynamics == "kinematic":
            return np.asarray(pose, dtype=float)[:NX].copy()
        return np.concatenate([np.asarray(pose, dtype=float)[:NX], self.inputs(twist)])
