"""Cell-level external control: every cell's steering angle and surface speed as a client wrote them.

A cell-level PLC program does what the allocation does in `twin run`: it decides each cell's
setpoints itself. The twin drives the cells at exactly what was last written (`CellSetpoints`, handed
to the plant instead of an allocation). A write since the last control step is fresh; without one
the previous setpoints are held and counted, and after `watchdog` steps without a fresh write every
cell stops (its speed set to zero, angles held) until the client writes speeds again, as the drives'
watchdogs would: a write of angles alone after a trip steers the stopped cells, it does not restart them.

The parcel twist in the trace (and the one the kinematic plant, which has no cells, moves each parcel
at) is the twist the written setpoints carry the parcel at with ideal cells: the least-squares field of
the cells under its footprint over the axes each grips (`twin.plant.carriers.carried_twist`), so a
run's slip is the same "commanded minus achieved" as under the allocation.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from twin.conveyor.allocation import cells_under
from twin.episode import Command, Observation
from twin.planar import twist_to_body, twist_to_world
from twin.plant.base import CellSetpoints
from twin.plant.carriers import carried_twist, cell_grip

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape
    from twin.setup import Setup

SPEED_MAX = 10.0  # [m/s] the speed a client may write when conveyor.roller_speed_max sets none


class CellCommands:
    """The setpoints of every cell last written, whether they are fresh, and what the watchdog counted."""

    def __init__(self, setup: Setup, watchdog: int) -> None:
        layout, drives = setup.layout, setup.cell.drives(setup.layout)
        self.layout, self.touch, self.watchdog = layout, setup.cell.top_half, watchdog
        n = len(layout.centers)
        self.steers = np.isnan(drives.direction)  # (n,) the cells whose steering angle a client sets
        self.angle = np.where(self.steers, 0.0, drives.direction)
        self.speed = np.zeros(n)
        self.speed_max = setup.scenario.conveyor.roller_speed_max or SPEED_MAX
        self.grip = cell_grip(drives, np.zeros(n, dtype=bool))  # ideal cells: the kind's grip, no faults
        self.fresh = False  # written since the last control step
        self.unrefreshed = 0  # control steps since the last fresh write
        self.held = 0  # steps run on stale setpoints while a parcel was on the surface
        self.trips = 0  # times the watchdog stopped the cells

    @property
    def count(self) -> int:
        return len(self.speed)

    def write_angle(self, values: list[float]) -> None:
        """A client wrote every cell's steering angle [rad] (checked by the address space: length, finite)."""
        self.angle = np.where(self.steers, np.asarray(values, dtype=float), self.angle)
        self.fresh = True

    def write_speed(self, values: list[float]) -> None:
        """A client wrote every cell's signed surface speed [m/s] (checked: length, within ± speed_max)."""
        self.speed = np.asarray(values, dtype=float)
        self.fresh = True

    @property
    def stopped(self) -> bool:
        """Whether the watchdog holds every cell stopped."""
        return self.unrefreshed > self.watchdog

    def command(self, obs: Observation, shapes: Sequence[ParcelShape], twists: np.ndarray) -> Command:
        """The step's setpoints (held when stale, stopped when expired) and the twists they carry the parcels at.

        `shapes` every parcel's by id (`Setup.parcel_shapes`); `twists` (slots, 3) the parcel-frame twists.
        """
        self.unrefreshed = 0 if self.fresh else self.unrefreshed + 1
        self.held += int(not self.fresh and len(obs.active) > 0)
        if self.unrefreshed == self.watchdog + 1:  # the watchdog trips: the speeds are gone, not just paused
            self.trips += 1
            self.speed = np.zeros(self.count)
        self.fresh = False
        cells = CellSetpoints(self.angle.copy(), self.speed.copy())
        u = np.zeros((len(obs.true), 3))
        for j, pid in zip(obs.active.tolist(), obs.ids, strict=True):
            u[j] = self.carried(cells, obs.true[j], shapes[pid], twists[j])
        return Command(u, cells=cells)

    def carried(self, cells: CellSetpoints, pose: np.ndarray, shape: ParcelShape, twist: np.ndarray) -> np.ndarray:
        """The parcel-frame twist ideal cells at `cells` carry a parcel of `shape` at `pose` (own `twist`) at."""
        under = cells_under(self.layout, [shape], pose[None], self.touch)
        if not len(under):
            return np.zeros(3)
        offsets = self.layout.centers[under] - pose[:2]
        own = twist_to_world(twist, pose[2])
        field = carried_twist(offsets, cells.angle[None, under], cells.speed[None, under], self.grip[under], own)
        return twist_to_body(field[0], pose[2])
