"""The paper's simulation model (Eq. 7): the Euler step plus E·w, one scalar w ~ N(0, σ²) per step."""

from __future__ import annotations

import numpy as np

from twin.errors import TwinError
from twin.plant.base import ParcelGeometry, Scene, StepLog, planar_body_pose
from twin.unicycle import euler_step

E = np.array([1.0, 1.0, 0.1])  # disturbance direction of Eq. 7


class KinematicPlant:
    """N independent unicycles; each gets its own draw of w every step (σ² is a variance)."""

    def __init__(
        self,
        initial_poses: np.ndarray,
        *,
        ts: float,
        noise_variance: float,
        seed: int,
        parcel_sizes: list[tuple[float, ...]] | None = None,
    ) -> None:
        self._x = np.array(initial_poses, dtype=float).reshape(-1, 3)
        self._sizes = parcel_sizes or [(0.3, 0.2, 0.15)] * len(self._x)
        self._half_heights = np.array([0.5 * size[2] for size in self._sizes])
        self.log = StepLog()
        self._ts = ts
        self._sigma = float(np.sqrt(noise_variance))
        self._rng = np.random.default_rng(seed)
        self.status = "ok"

    def observe(self) -> np.ndarray:
        return self._x.copy()

    def step(self, u: np.ndarray, predicted: list[np.ndarray]) -> None:
        pose = planar_body_pose(self._x)
        pose[:, 2] = self._half_heights  # resting on the plane z = 0
        self._x = euler_step(self._x, np.asarray(u, dtype=float).reshape(-1, 2), self._ts)
        if self._sigma > 0.0:
            self._x += self._sigma * self._rng.standard_normal((len(self._x), 1)) * E
        self.log.body_pose.append(pose)  # logged once the step is complete

    def metrics(self) -> dict[str, float | str]:
        return {}

    def enable_camera(self, fps: float) -> None:
        raise TwinError("--render: camera frames need the contact plant (--plant contact)")

    def scene(self) -> Scene:
        return Scene(parcels=[ParcelGeometry(half_size=0.5 * np.array(size)) for size in self._sizes])
