"""Tracking: every parcel follows its own reference from its first pose to the end of the longest one."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from twin.models import ParcelModel
    from twin.sensor import PoseSensor
    from twin.setup import Setup
    from twin.status import Outcome


class TrackingTask:
    """The paper's task (Sec. IV-A): each parcel on its reference window; the episode ends with the references."""

    log = None  # no flow log

    def __init__(self, setup: Setup) -> None:
        self.setup = setup
        self.references = setup.references
        self.slots = len(setup.references)
        self.horizon = setup.scenario.controller.horizon
        self.steps = setup.steps
        self._active = np.arange(self.slots)

    def begin(self, k: int, sensor: PoseSensor) -> Outcome | None:
        return None

    def measured(self, k: int, measurement: np.ndarray) -> None:
        return None

    def active(self) -> np.ndarray:
        return self._active

    def parcel_id(self, j: int) -> int:
        return j

    def parcel_model(self, pid: int) -> ParcelModel:
        return self.setup.parcel_model(pid)

    def window(self, k: int, j: int) -> tuple[np.ndarray, np.ndarray]:
        return self.references[j].window(k, self.horizon)

    def stepped(self, k: int) -> None:
        return None

    def finished(self, k: int) -> bool:
        return k + 1 >= self.steps

    def metrics(self) -> dict[str, Any]:
        return {}

    def warnings(self, outcome: Outcome) -> list[str]:
        return []
