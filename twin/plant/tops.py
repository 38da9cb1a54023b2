"""Which static top stands for each cell on the surface plant: one per cell (`AllTops`), or a pool (`PooledTops`).

A top is a geom on the world body, so the pool moves it with `model.geom_pos`; what a cell must
remember while it has no top (its steering angle and spin) lives in `twin.plant.response.CellStates`,
not in the model, so a top that leaves a cell keeps nothing.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.conveyor.mjcf import TOP_HALF_THICKNESS, cell_names, parked_position, slot_name
from twin.plant.roller_bank import CellPool

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape
    from twin.setup import Setup


def top_reach(setup: Setup) -> float:
    """How far outside a footprint a cell's centre can be and its square top still touch the parcel [m].

    The flat face's half diagonal: the sloped sides beyond it lie below the face, reached only as far
    as a parcel sinks into the tops over their slope (a fraction of a millimetre).
    """
    return max(setup.cell.reach, float(np.sqrt(2.0)) * setup.cell.top_half)


class AllTops:
    """rollers = all: cell c's top is geom `cell_names(layout)[c]`, for ever."""

    def __init__(self, model: mujoco.MjModel, setup: Setup) -> None:
        self.geom = np.array([model.geom(name).id for name in cell_names(setup.layout)], dtype=int)
        self.size = self.in_use_max = len(self.geom)

    def bodies(self, cells: np.ndarray) -> np.ndarray:
        """The tops (indices into `geom`) of `cells`."""
        return cells

    def placed(self, cells: np.ndarray) -> np.ndarray:
        """Those of `cells` that have a top: all of them."""
        return cells

    def place(self, data: mujoco.MjData, needed: np.ndarray, t: float, poses: np.ndarray) -> str | None:
        """Nothing to place: every cell has its top."""
        return None

    def bare_cells(self, poses: np.ndarray) -> str | None:
        """Every cell has a top."""
        return None

    def set_shapes(self, shapes: tuple[ParcelShape, ...]) -> None:
        """Nothing depends on the parcels' shapes."""


class PooledTops(CellPool):
    """rollers = pool: `size` tops placed (model.geom_pos) at the cells that need one, parked below the floor else."""

    def __init__(self, model: mujoco.MjModel, setup: Setup, size: int) -> None:
        geom = np.array([model.geom(slot_name(i)).id for i in range(size)], dtype=int)
        super().__init__(model, setup, size, geom, top_reach(setup))
        self.height = setup.cell.top - TOP_HALF_THICKNESS
        # MuJoCo moves a mesh geom to its centroid: where a top stands is its frame plus this offset
        self.offset = model.geom_pos[geom[0]] - parked_position(0, self.layout) if size else np.zeros(3)

    def _save(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        """Park the tops (a cell's state is `CellStates`'), at rest."""
        for slot in slots:
            self.model.geom_pos[self.geom[slot]] = parked_position(int(slot), self.layout) + self.offset
        self.model.geom_surfacevel[self.geom[slots]] = 0.0

    def _restore(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        x, y = self.layout.centers[cells].T
        spot = np.column_stack([x, y, np.full(len(cells), self.height)])
        self.model.geom_pos[self.geom[slots]] = spot + self.offset
