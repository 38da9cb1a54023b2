"""The plane's maths, once: angles wrapped, vectors turned between a parcel's frame and the world's, rigid fields.

A leaf module (numpy, and one compiled loop): the plants, the allocation, the references, the flows and the outputs
all turn vectors by a heading θ, and each does it here. Poses are (x, y, θ); twists are parcel-frame
(v_x, v_y, ω); world velocities (ẋ, ẏ, ω).
"""

from __future__ import annotations

import math
from typing import overload

import numpy as np

from twin.compiled import arg, jit, warm_with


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


def rigid_field(points: np.ndarray, pose: np.ndarray, twist: np.ndarray, owner: np.ndarray | None = None) -> np.ndarray:
    """Velocities (n, 2) [m/s] of `points` (n, 2) moving with a parcel at `pose` (3,) under its twist (3,).

    Paper Eq. 4: v_Q = v_P + ω ẑ × (Q − P), v_P the centre's world velocity. With `owner` (n,),
    `pose` and `twist` are several parcels' (N, 3) and point i moves with parcel owner[i]: the
    allocation's field of every parcel at once.
    """
    poses, twists = arg(np.atleast_2d(pose)), arg(np.atleast_2d(twist))
    points = arg(points)
    which = np.zeros(len(points), dtype=np.int64) if owner is None else arg(owner, np.int64)
    out = np.empty((len(points), 2))
    _rigid(points, which, poses, twists, out)
    return out


@jit
def turned(theta, x, y):
    """R(θ)(x, y) for one vector, in compiled loops: `to_world`'s arithmetic (c·x − s·y, s·x + c·y)."""
    c, s = np.cos(theta), np.sin(theta)
    return c * x - s * y, s * x + c * y


@jit
def _rigid(points, owner, poses, twists, out):
    """`rigid_field`'s loop: R(θ)(v_x, v_y), then v_P ∓ ω·(Q − P) turned by 90°, as the vectorised arithmetic had it."""
    for i in range(len(points)):
        j = owner[i]
        vx, vy = turned(poses[j, 2], twists[j, 0], twists[j, 1])
        out[i, 0] = vx - twists[j, 2] * (points[i, 1] - poses[j, 1])
        out[i, 1] = vy + twists[j, 2] * (points[i, 0] - poses[j, 0])


warm_with(lambda: _rigid(np.zeros((1, 2)), np.zeros(1, np.int64), np.zeros((1, 3)), np.zeros((1, 3)), np.empty((1, 2))))
