"""What a flow's section sees after each step: new collisions, the least clearance, the rollers at work."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from twin.cells.base import Layout
from twin.conveyor.allocation import cells_under
from twin.conveyor.parcels import ParcelShape
from twin.flow.geometry import least_distance
from twin.plant.base import StepLog


class FlowWatch:
    """Collisions counted once per new touch (not per step of contact), and the rollers a step used."""

    def __init__(self, layout: Layout) -> None:
        self.layout = layout
        self._touching: set[tuple[int, int]] = set()

    def new_collisions(self, contacts: set[tuple[int, int]], ids: Mapping[int, int]) -> list[tuple[int, int]]:
        """The parcel pairs (a < b) that touch now and did not a step ago; `contacts` are slot pairs."""
        touching = {(min(ids[a], ids[b]), max(ids[a], ids[b])) for a, b in contacts}
        new = sorted(touching - self._touching)
        self._touching = touching
        return new

    def rollers_at_work(self, log: StepLog, shapes: Sequence[ParcelShape], poses: np.ndarray) -> int:
        """Rollers at work this step: those the plant drove (it logs them), else the cells under the footprints."""
        if log.driven:
            return len(log.driven[-1])
        return len(cells_under(self.layout, shapes, poses))


def least_clearance(outlines: Sequence[np.ndarray]) -> float:
    """The least distance between two of the footprints (corners, 2) [m]; NaN for fewer than two."""
    return least_distance(outlines) if len(outlines) >= 2 else math.nan
