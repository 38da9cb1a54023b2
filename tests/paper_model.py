"""The paper's unicycle written out plainly (Eq. 1–3): the textbook reference the MPCs are checked against."""

from __future__ import annotations

import numpy as np

from twin.models import NU, NX, unicycle_rates


def dynamics(x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Continuous-time unicycle f(x, u) on numpy arrays (..., 3), (..., 2)."""
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    return np.stack(unicycle_rates(x[..., 2], u[..., 0], u[..., 1], np), axis=-1)


def euler_step(x: np.ndarray, u: np.ndarray, ts: float) -> np.ndarray:
    """Forward-Euler discretisation of the unicycle x(k+1) = x(k) + Ts f(x(k), u(k)) (Eq. 2)."""
    return np.asarray(x, dtype=float) + ts * dynamics(x, u)


def linearize(x: np.ndarray, u: np.ndarray, ts: float) -> tuple[np.ndarray, np.ndarray]:
    """Jacobians A = ∂F/∂x, B = ∂F/∂u of the unicycle's Euler step at (x, u) (Eq. 3).

    Returns A (..., 3, 3) and B (..., 3, 2): the textbook recursion the tests check the MPC against.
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
