"""The parcel as a unicycle: state (x, y, θ), input (v, ω) — paper Eqs. 1–3.

Every function accepts a single state (3,) / input (2,) or a batch (n, 3) / (n, 2).
"""

from __future__ import annotations

import math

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


def dynamics(x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Continuous-time f(x, u) = (v cos θ, v sin θ, ω) [m/s, m/s, rad/s] (Eq. 1)."""
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    theta, v, omega = x[..., 2], u[..., 0], u[..., 1]
    return np.stack([v * np.cos(theta), v * np.sin(theta), omega], axis=-1)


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
