"""The measurement the controllers see: the plant's pose (with optional noise) and twist, with optional delay."""

from __future__ import annotations

from collections import deque

import numpy as np

from twin.scenario.schema import FaultsConfig


class PoseSensor:
    """Gaussian noise σ = faults.pose_noise per pose component, then a delay of faults.pose_delay steps.

    The parcel's twist (what a tracking camera's velocity estimate gives; the friction-aware
    controllers read it) is delayed with the pose, without noise of its own. Until the delay has
    filled, the oldest measurement (the initial state) is repeated. The noise has its own random
    stream, so switching it on does not change the plant's disturbance draws.
    """

    def __init__(self, faults: FaultsConfig, seed: int) -> None:
        self._sigma = np.array(faults.pose_noise)
        self._noisy = bool(self._sigma.any())
        self._rng = np.random.default_rng([seed, 1])
        self._queue: deque[np.ndarray] = deque(maxlen=faults.pose_delay + 1)

    def measure(self, poses: np.ndarray, twists: np.ndarray) -> np.ndarray:
        """What the controllers receive this step: (N, 6) pose and parcel-frame twist (v_x, v_y, ω)."""
        measured = np.concatenate([poses, twists], axis=1, dtype=float)
        if self._noisy:
            measured[:, :3] += self._sigma * self._rng.standard_normal(poses.shape)
        self._queue.append(measured)
        return self._queue[0]

    def restart(self, j: int, measurement: np.ndarray) -> None:
        """Parcel slot j holds a new parcel: every queued measurement of it becomes `measurement` (6,)."""
        for queued in self._queue:
            queued[j] = measurement
