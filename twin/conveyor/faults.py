"""Which rollers are faulty in a scenario: the seeded draw of dead rollers and the stuck steering list.

Faults belong to cells (row-major index), whatever body simulates the cell.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from twin.errors import ScenarioError
from twin.scenario.schema import Scenario


@dataclass(frozen=True)
class RollerFaults:
    """Per cell (n,): dead (no drive; stuck or free spin) and the stuck steering angle (NaN: steers)."""

    dead: np.ndarray
    stuck_angle: np.ndarray
    dead_mode: str
    known: bool


def roller_faults(scenario: Scenario) -> RollerFaults:
    """Draw the dead rollers with the scenario seed (its own stream) or take the listed cells."""
    cfg, faults = scenario.conveyor, scenario.faults
    n = cfg.rows * cfg.cols
    dead = np.zeros(n, dtype=bool)
    if isinstance(faults.dead_rollers, tuple):
        for i, (row, col) in enumerate(faults.dead_rollers):
            dead[_cell(cfg.rows, cfg.cols, row, col, f"faults.dead_rollers[{i}]")] = True
    elif faults.dead_rollers > 0:
        rng = np.random.default_rng([scenario.seed, 2])
        dead[rng.choice(n, size=round(faults.dead_rollers * n), replace=False)] = True
    stuck = np.full(n, np.nan)
    for i, (row, col, angle) in enumerate(faults.stuck_steering):
        stuck[_cell(cfg.rows, cfg.cols, row, col, f"faults.stuck_steering[{i}]")] = angle
    return RollerFaults(dead=dead, stuck_angle=stuck, dead_mode=faults.dead_mode, known=faults.known)


def _cell(rows: int, cols: int, row: float, col: float, where: str) -> int:
    """The row-major index of (row, col), refused when it is not a cell of the grid."""
    if not (0 <= row < rows and 0 <= col < cols) or row != int(row) or col != int(col):
        raise ScenarioError(
            f"{where} = [{row:g}, {col:g}]: not a cell of the {rows} x {cols} grid; "
            f"allowed: row 0..{rows - 1}, col 0..{cols - 1}"
        )
    return int(row) * cols + int(col)
