"""The roller pool's bookkeeping: which pooled roller body (slot) stands at which grid cell.

Only cells a parcel can touch or is about to be driven over need a simulated roller; the rest of
the grid is state without a body. `RollerPool.place(needed)` keeps every slot whose cell is still
needed where it is, frees the others and gives the free ones to the newly needed cells. A cell
keeps its state (steering angle, spin, the PID's internal state) while it has no roller: the
plant saves it when a slot leaves and restores it when a slot arrives. Pure numpy, no MuJoCo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

PARKED = -1  # the cell of a slot that stands at no cell


@dataclass(frozen=True)
class Placement:
    """What one `place` call changed: slots freed from their cells, and slots given new cells."""

    released: np.ndarray  # (r,) slots whose cell is no longer needed (their former cells: `released_cells`)
    released_cells: np.ndarray  # (r,)
    arrived: np.ndarray  # (a,) slots placed at new cells …
    arrived_cells: np.ndarray  # (a,) … these


class PoolExhausted(Exception):
    """More cells need a roller than the pool holds."""


class RollerPool:
    """`size` slots over a grid of `cells` cells; slot → cell and cell → slot maps."""

    def __init__(self, size: int, cells: int) -> None:
        self.size, self.cells = size, cells
        self.cell_of = np.full(size, PARKED, dtype=np.int64)  # slot → cell
        self.slot_of = np.full(cells, PARKED, dtype=np.int64)  # cell → slot

    @property
    def occupied(self) -> np.ndarray:
        """The cells that have a roller now, sorted."""
        return np.sort(self.cell_of[self.cell_of != PARKED])

    def place(self, needed: np.ndarray) -> Placement:
        """Give every cell of `needed` a slot, keeping the slots already there; raise PoolExhausted if short."""
        needed = np.unique(needed)
        if len(needed) > self.size:
            raise PoolExhausted(f"{len(needed)} cells need a roller, the pool holds {self.size}")
        busy = self.cell_of != PARKED
        keep = np.zeros(self.size, dtype=bool)
        keep[busy] = np.isin(self.cell_of[busy], needed)
        released = np.flatnonzero(busy & ~keep)
        released_cells = self.cell_of[released].copy()
        self.slot_of[released_cells] = PARKED
        self.cell_of[released] = PARKED
        new_cells = needed[self.slot_of[needed] == PARKED]
        free = np.flatnonzero(self.cell_of == PARKED)[: len(new_cells)]
        self.cell_of[free] = new_cells
        self.slot_of[new_cells] = free
        return Placement(released, released_cells, free, new_cells)

    def slots(self, cells: np.ndarray) -> np.ndarray:
        """The slots of `cells` (every one of them must have a roller)."""
        slots = self.slot_of[cells]
        if np.any(slots == PARKED):
            missing = np.asarray(cells)[slots == PARKED]
            raise PoolExhausted(f"cells {missing[:5].tolist()} have no roller")
        return slots


def pool_size(radii: list[float], *, pitch: float, reach: float, lookahead_length: float, cells: int) -> int:
    """Slots enough for every parcel's footprint disc grown by `reach` and stretched by its lookahead [m].

    Per parcel: the cells whose centres fall in a stadium of radius (parcel radius + reach) and
    length `lookahead_length`, with half a cell diagonal of rounding all round (a cell counts when
    its centre is in); the total is capped at the grid's cell count.
    """
    total = 0
    for radius in radii:
        r = radius + reach + pitch / math.sqrt(2.0)
        area = math.pi * r * r + 2.0 * r * lookahead_length
        total += math.ceil(area / (pitch * pitch))
    return max(1, min(total, cells))
