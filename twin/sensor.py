"""The pose measurement the controllers see: the plant's pose with optional noise and delay."""

from __future__ import annotations

from collections import deque

import numpy as np

from twin.scenario.schema import FaultsConfig


class PoseSensor:
    """Gaussian noise σ = faults.pose_noise per component, then a delay of faults.pose_delay steps.

    Until the delay has filled, the oldest measurement (the initial pose) is repeated. The noise has
    its own random stream, so switching it on does not change the plant's disturbance draws.
    """

    def __init__(self, faults: FaultsConfig, seed: int) -> None:
        self._sigma = np.array(faults.pose_noise)
        self._rng = np.random.default_rng([seed, 1])
        self._queue: deque[np.ndarray] = deque(maxlen=faults.pose_delay + 1)

    def measure(self, poses: np.ndarray) -> np.ndarray:
        """The pose (N, 3) the controllers receive this step."""
        measured = np.array(poses, dtype=float)
        if self._sigma.any():
            measured += self._sigma * self._rng.standard_normal(measured.shape)
        self._queue.append(measured)
        return self._queue[0]
