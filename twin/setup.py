"""Preparing a run: `prepare(scenario) → Setup`, everything a run needs, built once and checked.

Loading a scenario only validates values; this stage reads the files it names (CSV references,
meshes), builds the references, parcel shapes, cell kind and its layout, faults, and runs the checks that
need them: a reference that takes a parcel off the surface (on an outline, `conveyor.outline`: one
whose footprint leaves the polygon, on every plant), a parcel larger than the surface and fault cells
outside the grid or the outline are refused (ScenarioError naming where), a reference faster than the
input bounds is a warning with the peak speed it needs (the MPC saturates but still runs).
The loop, the plants, the MJCF builder, `twin plot` and the sweep validation all take a Setup.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from twin.cells.base import CellKind, Layout
from twin.compiled import warm_up
from twin.conveyor.faults import RollerFaults, roller_faults
from twin.conveyor.outline import footprint_clearance
from twin.conveyor.outlined import outline_of, surface_layout
from twin.conveyor.parcels import ParcelShape, parcel_shape
from twin.errors import ScenarioError
from twin.flow.geometry import footprints_at, overlapping
from twin.flow.setup import FlowSetup, prepare_flow
from twin.models import ParcelModel
from twin.reference import Reference, build_reference
from twin.registry import CELLS, MUJOCO_PLANTS
from twin.scenario.schema import ReferenceConfig, Scenario


@dataclass(frozen=True)
class Setup:
    """A scenario with its references, parcel shapes, cell kind, its layout, faults and warnings, one per parcel."""

    scenario: Scenario
    references: tuple[Reference, ...]
    shapes: tuple[ParcelShape, ...]
    cell: CellKind  # conveyor.cell: what every cell's hardware is
    layout: Layout
    faults: RollerFaults
    warnings: tuple[str, ...]
    flow: FlowSetup | None = None  # a flow's arrivals and slots ([flow]); the references then hold parked slots

    def parcel_model(self, j: int) -> ParcelModel:
        """What parcel j's controller predicts with: the scenario's model and dynamics, its friction limits."""
        ctrl = self.scenario.controller
        return ParcelModel(ctrl.model, ctrl.dynamics, *self.friction_limits(j))

    def friction_limits(self, j: int) -> tuple[float, float]:
        """(a_max [m/s²], α_max [rad/s²]) of parcel j on these rollers."""
        return self.shapes[j].friction_limits(self.scenario.conveyor.friction)

    @property
    def outline(self) -> np.ndarray | None:
        """The surface's outline (v, 2) [m], counter-clockwise (conveyor.outline); None: the layout's rectangle."""
        return outline_of(self.layout)

    @property
    def parcel_shapes(self) -> Sequence[ParcelShape]:
        """Every parcel of the run by id: a flow's stream (a served rate order grows it), else the slots' parcels."""
        return self.flow.shapes if self.flow is not None else self.shapes

    @property
    def start_poses(self) -> np.ndarray:
        """(N, 3) first reference pose of every parcel, where it starts (paper Sec. IV-A)."""
        return np.array([ref.states[0] for ref in self.references])

    @property
    def steps(self) -> int:
        """Control steps of the run: the longest reference (a flow: the longest it may last)."""
        return self.flow.steps if self.flow else max(ref.steps for ref in self.references)


def _file_version(path: str) -> int:
    try:
        return Path(path).stat().st_mtime_ns
    except OSError:
        return -1


@functools.lru_cache(maxsize=64)
def _cached_reference(cfg: ReferenceConfig, ts: float, where: str, _version: int) -> Reference:
    ref = build_reference(cfg, ts, where)
    ref.states.flags.writeable = ref.twist.flags.writeable = False  # shared between runs
    return ref


def reference_for(cfg: ReferenceConfig, ts: float, where: str = "reference") -> Reference:
    """The reference of a table, built once per table, period and file version (sweeps share them)."""
    return _cached_reference(cfg, ts, where, _file_version(cfg.path) if cfg.kind == "csv" else 0)


def cell_kind(scenario: Scenario) -> CellKind:
    """The scenario's cell kind (`conveyor.cell`), built from its `[conveyor]` table: where its cells are."""
    return CELLS.load(scenario.conveyor.cell)(scenario.conveyor)


def prepare(scenario: Scenario) -> Setup:
    """Build and check everything the run of `scenario` needs; raise ScenarioError if it cannot run."""
    setup = _checked(scenario)
    warm_up()  # the compiled loops, once the input is known good and before any run's clock starts
    return setup


def _checked(scenario: Scenario) -> Setup:
    """`prepare`'s work: the references, shapes, cells, faults and flow of `scenario`, every check made."""
    ctrl = scenario.controller
    cell = cell_kind(scenario)
    layout = surface_layout(cell, scenario.conveyor)
    faults = roller_faults(scenario, layout, cell.drives(layout).direction)
    if scenario.flow.on:
        flow = prepare_flow(scenario, layout.half_extent, outline_of(layout))
        parked = [flow.parked_pose(j) for j in range(flow.slots)]
        parked_refs = tuple(Reference(ctrl.ts, pose[None], np.zeros((1, 3))) for pose in parked)
        cfg = scenario.flow
        expected = cfg.rate * cfg.duration / 3600.0
        notes = _plant_warnings(scenario) + (
            ()
            if flow.arrivals
            else (
                f"flow: no parcel arrives in {cfg.duration:g} s at {cfg.rate:g} per hour (expected {expected:.2g}); "
                "raise flow.rate or flow.duration",
            )
        )
        return Setup(scenario, parked_refs, (flow.placeholder,) * flow.slots, cell, layout, faults, notes, flow)
    references: list[Reference] = []
    shapes: list[ParcelShape] = []
    warnings: list[str] = list(_plant_warnings(scenario))
    for j, parcel in enumerate(scenario.parcel_list):
        where = scenario.reference_label(j)
        ref = reference_for(parcel.reference, ctrl.ts, where)
        shape = parcel_shape(parcel, scenario.parcel_label(j))
        v_peak, w_peak = ref.peak_speed()
        if v_peak > ctrl.v_max:
            warnings.append(f"{where}: the reference needs {v_peak:.3g} m/s, above controller.v_max = {ctrl.v_max}")
        if w_peak > ctrl.omega_max:
            warnings.append(
                f"{where}: the reference needs {w_peak:.3g} rad/s, above controller.omega_max = {ctrl.omega_max}"
            )
        warnings += _model_warnings(scenario, where, ref, shape)
        outline = outline_of(layout)
        if outline is not None:  # an outline is the surface on every plant
            _check_in_outline(scenario, j, outline, shape, ref)
        elif scenario.plant.kind in MUJOCO_PLANTS:
            _check_on_surface(scenario, j, layout, shape, ref)
        references.append(ref)
        shapes.append(shape)
    _check_apart(scenario, references, shapes)
    return Setup(scenario, tuple(references), tuple(shapes), cell, layout, faults, tuple(warnings))


def _plant_warnings(scenario: Scenario) -> tuple[str, ...]:
    """Roller settings the chosen plant ignores: a warning, not a refusal, since `twin compare` runs both plants."""
    if scenario.plant.kind == "kinematic" and scenario.conveyor.allocation == "qp":
        return (
            "conveyor.allocation = 'qp': the kinematic plant has no rollers, so it moves the parcel as commanded "
            "and the allocation has no effect (plant.kind = 'contact' uses it)",
        )
    return ()


def _model_warnings(scenario: Scenario, where: str, ref: Reference, shape: ParcelShape) -> list[str]:
    """What the model or the rollers cannot give the reference: they run, but track it as well as they can."""
    out = []
    lateral = float(np.max(np.abs(ref.twist[:, 1])))
    if scenario.controller.model == "unicycle" and lateral > 1e-3:
        out.append(
            f"{where}: the heading leaves the path's tangent (up to {lateral:.3g} m/s sideways), which a unicycle "
            "cannot follow; controller.model = 'holonomic' can"
        )
    limit = scenario.conveyor.roller_speed_max
    if scenario.conveyor.allocation == "qp" and limit > 0.0:
        rim = np.hypot(ref.twist[:, 0], ref.twist[:, 1]) + np.abs(ref.twist[:, 2]) * shape.radius
        if rim.max() > limit:
            out.append(
                f"{where}: its rollers must reach {rim.max():.3g} m/s, above conveyor.roller_speed_max = {limit:g}; "
                "the allocation reports the shortfall (allocation_residual)"
            )
    return out


def _check_apart(scenario: Scenario, references: list[Reference], shapes: list[ParcelShape]) -> None:
    """Parcels must not start inside one another (a contact solver cannot separate two bodies in one place)."""
    outlines = [footprints_at(shape.footprint, ref.states[0]) for shape, ref in zip(shapes, references, strict=True)]
    for j in range(len(outlines)):
        for k in range(j):
            if overlapping(outlines[k], outlines[j])[0]:
                where = [references[i].states[0, :2].round(3).tolist() for i in (k, j)]
                raise ScenarioError(
                    f"parcels[{k}] and parcels[{j}]: their footprints overlap at the start ({where[0]} and "
                    f"{where[1]} m); allowed: references that start them apart"
                )


def _check_on_surface(scenario: Scenario, j: int, layout: Layout, shape: ParcelShape, ref: Reference) -> None:
    label = scenario.parcel_label(j)
    half = layout.half_extent
    extent = np.ptp(shape.footprint, axis=0)
    if np.min(extent) > 2 * np.min(half) or np.max(extent) > 2 * np.max(half):
        raise ScenarioError(
            f"{label}: footprint {extent[0]:.3g} x {extent[1]:.3g} m is larger than the "
            f"{2 * half[0]:.3g} x {2 * half[1]:.3g} m surface "
            "(conveyor.rows, conveyor.cols and the cells' spacing: conveyor.pitch, or hex_side for hexagonal modules)"
        )
    corners = footprints_at(shape.footprint, ref.states)  # (steps, corners, 2)
    out = (np.abs(corners) > half).any(axis=(1, 2))
    if out.any():
        k = int(np.argmax(out))
        raise ScenarioError(
            f"{scenario.reference_label(j)}: the parcel leaves the surface at t = {k * scenario.controller.ts:.2f} s "
            f"(x = {ref.states[k, 0]:.3f}, y = {ref.states[k, 1]:.3f} m); "
            f"the surface spans ±{half[0]:.3g} x ±{half[1]:.3g} m"
        )


def _check_in_outline(scenario: Scenario, j: int, outline: np.ndarray, shape: ParcelShape, ref: Reference) -> None:
    """The parcel's footprint along its reference must stay inside conveyor.outline (touching it is allowed)."""
    clearance = footprint_clearance(outline, footprints_at(shape.footprint, ref.states))
    out = clearance < -1e-9
    if out.any():
        k = int(np.argmax(out))
        raise ScenarioError(
            f"{scenario.reference_label(j)}: the parcel's footprint leaves conveyor.outline at "
            f"t = {k * scenario.controller.ts:.2f} s (x = {ref.states[k, 0]:.3f}, y = {ref.states[k, 1]:.3f} m, "
            f"by {-clearance[k] * 1e3:.1f} mm); allowed: a reference whose footprint stays inside the outline"
        )
