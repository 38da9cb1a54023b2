"""Which rollers are faulty in a scenario: the seeded draw of dead rollers and the stuck steering list."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from twin.scenario import Scenario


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
        for row, col in faults.dead_rollers:
            dead[row * cfg.cols + col] = True
    elif faults.dead_rollers > 0:
        rng = np.random.default_rng([scenario.seed, 2])
        dead[rng.choice(n, size=round(faults.dead_rollers * n), replace=False)] = True
    stuck = np.full(n, np.nan)
    for row, col, angle in faults.stuck_steering:
        stuck[int(row) * cfg.cols + int(col)] = angle
    return RollerFaults(dead=dead, stuck_angle=stuck, dead_mode=faults.dead_mode, known=faults.known)
