"""The parcel as a unicycle: state (x, y, θ), input (v, ω) — paper Eqs. 1–3.

The rates f(x, u) are written once (`unicycle_rates`) over whatever array library is passed in,
and serve numpy (the kinematic plant, the tests) and CasADi (the MPCs' symbolic models) alike.
The numpy functions accept a single state (3,) / input (2,) or a batch (n, 3) / (n, 2).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

NX = 3
NU = 2


def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Wrap to (−π, π]: heading errors are always compared on this interval."""
    wrapped = np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2.0 * np.pi)
    return float(wrapped) if np.ndim(wrapped) == 0 else wrapped


def wrap_scalar(angle: float) -> float:
    """`wrap_angle` for one float without numpy's per-call overhead (the controllers' hot path)."""
    r = math.remainder(angle, 2.0 * math.pi)
    return math.pi if r == -math.pi else r


def unicycle_rates(theta: Any, v: Any, omega: Any, lib: Any) -> tuple[Any, Any, Any]:
    """(ẋ, ẏ, θ̇) = (v cos θ, v sin θ, ω) [m/s, m/s, rad/s] (Eq. 1), with `lib` = numpy or casadi."""
    return v * lib.cos(theta), v * lib.sin(theta), omega


def dynamics(x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Continuous-time f(x, u) on numpy arrays (..., 3), (..., 2)."""
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    return np.stack(unicycle_rates(x[..., 2], u[..., 0], u[..., 1], np), axis=-1)


def symbolic_dynamics(x: Any, u: Any) -> Any:
    """Continuous-time f(x, u) on CasADi column vectors (3,), (2,)."""
    import casadi as ca

    return ca.vertcat(*unicycle_rates(x[2], u[0], u[1], ca))


def euler_step(x: np.ndarray, u: np.ndarray, ts: float) -> np.ndarray:
    """Forward-Euler discretisation x(k+1) = x(k) + Ts f(x(k), u(k)) (Eq. 2)."""
    return np.asarray(x, dtype=float) + ts * dynamics(x, u)


def linearize(x: np.ndarray, u: np.ndarray, ts: float) -> tuple[np.ndarray, np.ndarray]:
    """Jacobians A = ∂F/∂x, B = ∂F/∂u of the Euler step at (x, u) (Eq. 3).

    Returns A (..., 3, 3) and B (..., 3, 2).
    """
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    theta, v = x[..., 2], u[..., 0]
    c, s = np.cos(theta), np.sin(theta)
    batch = theta.shape
    a = np.zeros((*batch, NX, NX))
    a[..., 0, 0] = a[..., 1, 1] = a[..., 2, 2] = 1.0
    a[..., 0, 2] = -v * ts * s
    a[..., 1, 2] = v * ts * c
    b = np.zeros((*batch, NX, NU))
    b[..., 0, 0] = ts * c
    b[..., 1, 0] = ts * s
    b[..., 2, 1] = ts
    return a, b


def tracking_error(x_ref: np.ndarray, x: np.ndarray) -> np.ndarray:
    """e = x_ref − x with the heading component wrapped to (−π, π] [m, m, rad]."""
    e = np.asarray(x_ref, dtype=float) - np.asarray(x, dtype=float)
    e[..., 2] = wrap_angle(e[..., 2])
    return e
