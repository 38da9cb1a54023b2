"""The plane's maths, once: angles wrapped, vectors turned between a parcel's frame and the world's, rigid fields.

A leaf module (numpy only): the plants, the allocation, the references, the flows and the outputs
all turn vectors by a heading θ, and each does it here. Poses are (x, y, θ); twists are parcel-frame
(v_x, v_y, ω); world velocities (ẋ, ẏ, ω).
"""

from __future__ import annotations

import math
from typing import overload

import numpy as np


@overload
def wrap_angle(angle: float) -> float: ...
@overload
def wrap_angle(angle: np.ndarray) -> np.ndarray: ...
@overload
def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float: ...
def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Wrap to (−π, π]: heading errors are always compared on this interval."""
    wrapped = np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2.0 * np.pi)
    return float(wrapped) if np.ndim(wrapped) == 0 else wrapped


def wrap_scalar(angle: float) -> float:
    """`wrap_angle` for one float without numpy's per-call overhead (the controllers' hot path)."""
    r = math.remainder(angle, 2.0 * math.pi)
    return math.pi if r == -math.pi else r


def to_world(vectors: np.ndarray, theta: np.ndarray | float) -> np.ndarray:
    """R(θ) v: parcel-frame vectors (..., 2) of parcels at headings θ (...) in the world frame."""
    v = np.asarray(vectors, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1]], axis=-1)


def to_body(vectors: np.ndarray, theta: np.ndarray | float) -> np.ndarray:
    """R(θ)ᵀ v: world vectors (..., 2) in the frames of parcels at headings θ (...)."""
    v = np.asarray(vectors, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], axis=-1)


def twist_to_world(twist: np.ndarray, theta: np.ndarray | float) -> np.ndarray:
    """World velocities (..., 3) = (ẋ, ẏ, ω) of parcel-frame twists (..., 3) at headings θ."""
    t = np.asarray(twist, dtype=float)
    return np.concatenate([to_world(t[..., :2], theta), t[..., 2:3]], axis=-1)


def twist_to_body(velocity: np.ndarray, theta: np.ndarray | float) -> np.ndarray:
    """Parcel-frame twists (..., 3) = (v_x, v_y, ω) of world velocities (..., 3) at headings θ."""
    v = np.asarray(velocity, dtype=float)
    return np.concatenate([to_body(v[..., :2], theta), v[..., 2:3]], axis=-1)


def rigid_field(points: np.ndarray, pose: np.ndarray, twist: np.ndarray) -> np.ndarray:
    """Velocities (n, 2) [m/s] of `points` (n, 2) moving with a parcel at `pose` (3,) under its twist (3,).

    Paper Eq. 4: v_Q = v_P + ω ẑ × (Q − P), v_P the centre's world velocity. `pose` and `twist` may
    also be one per point (n, 3): the fields of several parcels, each point with its own, at once.
    """
    v_p, omega = to_world(twist[..., :2], pose[..., 2]), twist[..., 2]
    rel = points - pose[..., :2]
    return np.stack([v_p[..., 0] - omega * rel[:, 1], v_p[..., 1] + omega * rel[:, 0]], axis=-1)
