"""Checks made before a run starts, so a run never begins on a scenario that cannot work.

Errors (a reference that leaves the surface, a parcel larger than it, a broken mesh) raise a
ScenarioError naming where it happens; a reference faster than the input bounds allow is only a
warning, with the peak speed it needs, since the MPC will saturate but still run.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from twin.errors import ScenarioError
from twin.reference import build_reference
from twin.scenario import Scenario


def preflight(scenario: Scenario) -> list[str]:
    """Raise on scenarios that cannot run; return warnings for ones that will run badly."""
    warnings = []
    ctrl = scenario.controller
    base = Path(scenario.base_dir)
    for j, parcel in enumerate(scenario.parcel_list):
        where = f"parcels[{j}]" if scenario.parcels else "reference"
        ref = build_reference(parcel.reference, ctrl.ts, base)
        v_peak, w_peak = ref.peak_speed()
        if v_peak > ctrl.v_max:
            warnings.append(f"{where}: the reference needs {v_peak:.3g} m/s, above controller.v_max = {ctrl.v_max}")
        if w_peak > ctrl.omega_max:
            warnings.append(
                f"{where}: the reference needs {w_peak:.3g} rad/s, above controller.omega_max = {ctrl.omega_max}"
            )
        if scenario.plant.kind == "contact":
            _check_on_surface(scenario, j, ref.states, base)
    _check_fault_cells(scenario)
    return warnings


def _check_on_surface(scenario: Scenario, j: int, states: np.ndarray, base: Path) -> None:
    from twin.conveyor.parcels import parcel_shape

    cfg = scenario.conveyor
    parcel = scenario.parcel_list[j]
    label = f"parcels[{j}]" if scenario.parcels else "parcel"
    shape = parcel_shape(parcel, base, label)
    half = 0.5 * cfg.pitch * np.array([cfg.cols, cfg.rows])
    extent = np.ptp(shape.footprint, axis=0)
    if np.min(extent) > 2 * np.min(half) or np.max(extent) > 2 * np.max(half):
        raise ScenarioError(
            f"{label}: footprint {extent[0]:.3g} x {extent[1]:.3g} m is larger than the "
            f"{2 * half[0]:.3g} x {2 * half[1]:.3g} m surface (conveyor.rows, conveyor.cols, conveyor.pitch)"
        )
    c, s = np.cos(states[:, 2]), np.sin(states[:, 2])
    fx, fy = shape.footprint[:, 0], shape.footprint[:, 1]
    corners_x = states[:, :1] + c[:, None] * fx - s[:, None] * fy
    corners_y = states[:, 1:2] + s[:, None] * fx + c[:, None] * fy
    out = (np.abs(corners_x) > half[0]).any(axis=1) | (np.abs(corners_y) > half[1]).any(axis=1)
    if out.any():
        k = int(np.argmax(out))
        where = f"parcels[{j}].reference" if scenario.parcels else "reference"
        raise ScenarioError(
            f"{where}: the parcel leaves the surface at t = {k * scenario.controller.ts:.2f} s "
            f"(x = {states[k, 0]:.3f}, y = {states[k, 1]:.3f} m); the surface spans ±{half[0]:.3g} x ±{half[1]:.3g} m"
        )


def _check_fault_cells(scenario: Scenario) -> None:
    cfg, faults = scenario.conveyor, scenario.faults
    cells = (
        [("faults.dead_rollers", i, c[:2]) for i, c in enumerate(faults.dead_rollers)]
        if isinstance(faults.dead_rollers, tuple)
        else []
    )
    cells += [("faults.stuck_steering", i, c[:2]) for i, c in enumerate(faults.stuck_steering)]
    for key, i, (row, col) in cells:
        if not (0 <= row < cfg.rows and 0 <= col < cfg.cols) or row != int(row) or col != int(col):
            raise ScenarioError(
                f"{key}[{i}] = [{row:g}, {col:g}]: not a cell of the {cfg.rows} x {cfg.cols} grid; "
                f"allowed: row 0..{cfg.rows - 1}, col 0..{cfg.cols - 1}"
            )
