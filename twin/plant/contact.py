"""The contact-level plant: parcels on a MuJoCo roller grid, moved only through friction.

One control step runs its allocation stage (the inverse kinematics: rollers near each parcel and
their setpoints, looking ahead along the MPC horizons), places the pooled roller bodies under and
around the parcels (conveyor.rollers = "pool"; with "all" every cell has its own body), and then
runs Ts/dt physics steps inside MuJoCo, where the per-joint PIDs track the setpoints. The
controllers only ever see the measured poses. What it shares with the surface plant (parcels,
slots, checks, log) is `twin.plant.friction`'s.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from twin.conveyor.mjcf import compiled_model
from twin.plant.friction import FrictionPlant
from twin.plant.roller_bank import FullGrid, PooledGrid, pooled_slots

if TYPE_CHECKING:
    from twin.conveyor.allocation import DriveSet
    from twin.setup import Setup


class ContactPlant(FrictionPlant):
    """N parcels on the generated conveyor; its allocation looks ahead along the horizons it is handed."""

    def __init__(self, setup: Setup, start_poses: np.ndarray | None = None) -> None:
        cfg = setup.scenario.conveyor
        slots = pooled_slots(setup) if cfg.rollers == "pool" else 0
        model = compiled_model(setup, start_poses, pool=slots)
        super().__init__(setup, model)
        reach = 0.0
        if slots:
            pooled = PooledGrid(self.model, setup, slots)
            self.bank: FullGrid | PooledGrid = pooled
            reach = pooled.reach + pooled.guard  # its bodies stand wherever a parcel can touch within the step
        else:
            self.bank = FullGrid(self.model, self.data, setup)
        self.rollers = self.bank.joints
        self._ready(setup, reach=reach)

    @classmethod
    def from_setup(cls, setup: Setup) -> ContactPlant:
        return cls(setup)

    def cell_angles(self) -> np.ndarray:
        return self.bank.cell_angles(self.data)

    def _actuate(self, drive: DriveSet, poses: np.ndarray) -> str | None:
        """Roller bodies where they are needed; the released ones hold their angle, the driven get setpoints."""
        d = self.data
        fault = self.bank.place(d, np.union1d(drive.cells, drive.reach), d.time, poses)
        if fault is not None:
            return fault
        # rollers driven last step and not now hold their angle (those that left the pool are parked)
        released = self._without(self.driven, drive.cells)
        self.rollers.hold(d, self.bank.bodies(self.bank.placed(released)))
        self.rollers.drive(d, self.bank.bodies(drive.cells), drive.angle, drive.spin)
        return None

    def _physics(self) -> None:
        self.rollers.advance(self.model, self.data, self.substeps)

    def achieved(self, drive: DriveSet) -> tuple[np.ndarray, np.ndarray]:
        bodies = self.bank.bodies(drive.cells)
        return self.rollers.angles(self.data, bodies), self.rollers.spins(self.data, bodies)

    def bare_cells(self, poses: np.ndarray) -> str | None:
        return self.bank.bare_cells(poses)

    def shapes_changed(self) -> None:
        self.bank.set_shapes(tuple(self.shapes))

    def metrics(self) -> dict[str, float | int]:
        """The physics' own cost and the roller bodies it used (the log's figures are `twin.outputs.metrics`'s)."""
        return {
            **super().metrics(),
            "roller_bodies": self.bank.size,
            "roller_bodies_used_max": self.bank.in_use_max,
        }
