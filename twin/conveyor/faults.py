"""Which cells are faulty in a scenario: the seeded draw of dead cells and the stuck steering list.

Faults belong to cells (the layout's index), whatever body simulates the cell.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import ScenarioError

if TYPE_CHECKING:
    from twin.cells.base import Layout
    from twin.scenario.schema import Scenario


@dataclass(frozen=True)
class RollerFaults:
    """Per cell (n,): dead (no drive; stuck or free spin) and the stuck steering angle (NaN: steers)."""

    dead: np.ndarray
    stuck_angle: np.ndarray
    dead_mode: str
    known: bool


def roller_faults(scenario: Scenario, layout: Layout, direction: np.ndarray | None = None) -> RollerFaults:
    """Draw the dead cells with the scenario seed (its own stream) or take the listed cells.

    `direction` (n,) the cells' fixed drive directions (NaN where a cell steers, the kind's `Drives`):
    a stuck steering is refused at a cell that has no steering.
    """
    faults = scenario.faults
    n = len(layout.centers)
    dead = np.zeros(n, dtype=bool)
    if isinstance(faults.dead_rollers, tuple):
        for i, (row, col) in enumerate(faults.dead_rollers):
            dead[layout.index(row, col, f"faults.dead_rollers[{i}]")] = True
    elif faults.dead_rollers > 0:
        rng = np.random.default_rng([scenario.seed, 2])
        dead[rng.choice(n, size=round(faults.dead_rollers * n), replace=False)] = True
    stuck = np.full(n, np.nan)
    for i, (stuck_row, stuck_col, angle) in enumerate(faults.stuck_steering):
        where = f"faults.stuck_steering[{i}]"
        cell = layout.index(stuck_row, stuck_col, where)
        if direction is not None and not np.isnan(direction[cell]):
            raise ScenarioError(
                f"{where} = [{stuck_row:g}, {stuck_col:g}, {angle:g}]: conveyor.cell = {scenario.conveyor.cell!r} "
                "has no steering to be stuck; allowed: [] (faults.dead_rollers and dead_mode apply)"
            )
        stuck[cell] = angle
    return RollerFaults(dead=dead, stuck_angle=stuck, dead_mode=faults.dead_mode, known=faults.known)
