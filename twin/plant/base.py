"""The protocol every plant answers, so a scenario runs unchanged on any of them."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Plant(Protocol):
    """Advances N parcels by one control period under commands u (N, 2); measures poses (N, 3)."""

    status: str  # "ok", or why the run must stop

    def observe(self) -> np.ndarray:
        """Measured poses (N, 3) = (x [m], y [m], θ [rad])."""

    def step(self, u: np.ndarray, predicted: list[np.ndarray]) -> None:
        """Apply u (N, 2) for one control period; `predicted` are the MPC horizons (H+1, 3) per parcel."""

    def metrics(self) -> dict[str, float | str]:
        """Plant-specific figures for metrics.json (empty for a plant with nothing to add)."""
