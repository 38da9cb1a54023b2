"""The paper's simulation model (Eq. 7): the Euler step plus E·w, one scalar w ~ N(0, σ²) per step."""

from __future__ import annotations

import numpy as np

from twin.unicycle import euler_step

E = np.array([1.0, 1.0, 0.1])  # disturbance direction of Eq. 7


class KinematicPlant:
    """N independent unicycles; each gets its own draw of w every step (σ² is a variance)."""

    def __init__(self, initial_poses: np.ndarray, *, ts: float, noise_variance: float, seed: int) -> None:
        self._x = np.array(initial_poses, dtype=float).reshape(-1, 3)
        self._ts = ts
        self._sigma = float(np.sqrt(noise_variance))
        self._rng = np.random.default_rng(seed)
        self.status = "ok"

    def observe(self) -> np.ndarray:
        return self._x.copy()

    def step(self, u: np.ndarray, predicted: list[np.ndarray]) -> None:
        self._x = euler_step(self._x, np.asarray(u, dtype=float).reshape(-1, 2), self._ts)
        if self._sigma > 0.0:
            self._x += self._sigma * self._rng.standard_normal((len(self._x), 1)) * E

    def metrics(self) -> dict[str, float | str]:
        return {}
