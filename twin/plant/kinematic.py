"""The paper's simulation model (Eq. 7): the Euler step plus E·w, one scalar w ~ N(0, σ²) per step."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from twin.errors import TwinError
from twin.models import euler_step
from twin.plant.base import ParcelGeometry, Scene, StepLog, planar_body_pose
from twin.status import OK, Outcome

if TYPE_CHECKING:
    from twin.setup import Setup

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
        geometry: list[ParcelGeometry] | None = None,
        heights: np.ndarray | None = None,
    ) -> None:
        self._x = np.array(initial_poses, dtype=float).reshape(-1, 3)
        n = len(self._x)
        self._geometry = geometry or [ParcelGeometry(half_size=np.array([0.15, 0.1, 0.075]))] * n
        self._heights = np.full(n, 0.075) if heights is None else np.asarray(heights, dtype=float)
        self.log = StepLog()
        self._ts = ts
        self._sigma = float(np.sqrt(noise_variance))
        self._rng = np.random.default_rng(seed)
        self.outcome: Outcome = OK

    @classmethod
    def from_setup(cls, setup: Setup) -> KinematicPlant:
        """The scenario's parcels at their start poses, with its noise and seed."""
        s = setup.scenario
        return cls(
            setup.start_poses,
            ts=s.controller.ts,
            noise_variance=s.plant.noise_variance,
            seed=s.seed,
            geometry=[ParcelGeometry(shape.half_size, shape.vertices, shape.faces) for shape in setup.shapes],
            heights=np.array([shape.bottom for shape in setup.shapes]),
        )

    def observe(self) -> np.ndarray:
        return self._x.copy()

    def step(self, u: np.ndarray) -> None:
        pose = planar_body_pose(self._x)
        pose[:, 2] = self._heights  # resting on the plane z = 0
        self._x = euler_step(self._x, np.asarray(u, dtype=float).reshape(-1, 2), self._ts)
        if self._sigma > 0.0:
            self._x += self._sigma * self._rng.standard_normal((len(self._x), 1)) * E
        self.log.body_pose.append(pose)  # logged once the step is complete

    def metrics(self) -> dict[str, float | int]:
        return {}

    def enable_camera(self, fps: float) -> None:
        raise TwinError("--render: camera frames need the contact plant (--plant contact)")

    def scene(self) -> Scene:
        return Scene(parcels=list(self._geometry))
