"""What both MuJoCo plants share: free parcels moved by friction on driven cells, their slots, checks and log.

`FrictionPlant` holds everything a parcel-level MuJoCo plant does whatever stands under the
parcels: the allocation stage (rollers near each parcel and their setpoints, looking ahead along
the MPC horizons), reading poses and twists, a flow's slots (place, park, contacts), the
off-surface and tipping checks, the step log and the physics cost. A subclass says how the
setpoints reach the parcels: the contact plant's jointed roller bodies with PIDs inside
`mj_step` (`twin.plant.contact`), or the surface plant's carriers with a modelled actuator
response (`twin.plant.surface`).
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.compiled import arg, jit, warm_with
from twin.conveyor.allocation import DriveSet, RollerAllocation
from twin.planar import turned, twist_to_body, wrap_angle
from twin.plant.base import CellSetpoints, Scene, StepLog, left_surface, off_surface
from twin.plant.camera import Camera
from twin.plant.mjstate import ParcelBodies, physics_fault, warning_counts
from twin.plant.parcel_slots import ParcelSlots
from twin.status import OK, Outcome, RunStatus

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape
    from twin.setup import Setup

MAX_TILT_DEG = 30.0  # a parcel tilted further has tipped over
log = logging.getLogger("twin")
# MuJoCo's own warnings go to our log, not to MUJOCO_LOG.TXT in the current folder: the plant reads
# the warning counters itself and stops a run that diverges
mujoco.set_mju_user_warning(lambda message: log.debug("MuJoCo: %s", message))


@jit
def _record(u, poses, velocities, cmd_angle, cmd_spin, angle, spin, healthy, radius, slip, commanded, achieved, errors):
    """A finished step's log in one loop (in numpy, ~20 calls a control step): slip, cell velocities, tracking errors.

    slip (N,): |R(θ)(u_x, u_y) − v| per parcel; commanded and achieved (m, 2): the top-of-cell velocities
    (spin·r)(cos φ, sin φ) of the setpoints and of what the cells reached; errors (2,): the RMS spin
    error [m/s] and steering error [rad] (wrapped as `wrap_angle` does) of the healthy cells (a faulty
    one cannot follow by definition), 0 and NaN when there are none.
    """
    for j in range(len(u)):
        wx, wy = turned(poses[j, 2], u[j, 0], u[j, 1])
        slip[j] = np.hypot(wx - velocities[j, 0], wy - velocities[j, 1])
    spin_sq, steer_sq, count = 0.0, 0.0, 0
    for i in range(len(angle)):
        commanded[i, 0] = cmd_spin[i] * radius * np.cos(cmd_angle[i])
        commanded[i, 1] = cmd_spin[i] * radius * np.sin(cmd_angle[i])
        achieved[i, 0] = spin[i] * radius * np.cos(angle[i])
        achieved[i, 1] = spin[i] * radius * np.sin(angle[i])
        if healthy[i]:
            spin_err = (cmd_spin[i] - spin[i]) * radius
            steer_err = np.pi - np.mod(np.pi - (cmd_angle[i] - angle[i]), 2.0 * np.pi)
            spin_sq, steer_sq, count = spin_sq + spin_err * spin_err, steer_sq + steer_err * steer_err, count + 1
    errors[0] = np.sqrt(spin_sq / count) if count else 0.0
    errors[1] = np.sqrt(steer_sq / count) if count else np.nan


warm_with(
    lambda: _record(
        np.zeros((1, 3)),
        np.zeros((1, 3)),
        np.zeros((1, 3)),
        np.zeros(1),
        np.zeros(1),
        np.zeros(1),
        np.zeros(1),
        np.ones(1, np.bool_),
        1.0,
        np.empty(1),
        np.empty((1, 2)),
        np.empty((1, 2)),
        np.empty(2),
    )
)


class FrictionPlant:
    """N parcel bodies on driven cells of a compiled `model`; subclasses drive the cells (`_actuate`, `_physics`)."""

    lookahead = True

    def __init__(self, setup: Setup, model: mujoco.MjModel) -> None:
        """`model` holds the parcels parcel0 … parcel{N−1}; the subclass sets up its cells, then calls `_ready`."""
        cfg = setup.scenario.conveyor
        self._ts = setup.scenario.controller.ts
        self.substeps = setup.scenario.substeps
        self.layout, self.shapes = setup.layout, list(setup.shapes)
        self.outline = setup.outline  # the surface's polygon (conveyor.outline), None: the rectangle
        self.open_edges = setup.flow is not None  # a flow's parcels leave across the edges by design
        # the parcels on the surface: a flow's slots start parked
        self.active = np.full(len(self.shapes), not self.open_edges)
        faults = setup.faults
        self._healthy = ~faults.dead & np.isnan(faults.stuck_angle)
        self.model = model
        self.data = mujoco.MjData(self.model)
        self.parcels = ParcelBodies(self.model, len(self.shapes))
        self.slots = ParcelSlots(self.model, self.data, self.parcels, self.shapes, cfg.friction, setup.cell.top)
        self.cell = setup.cell  # the cells' hardware: their tops, drives and drawing
        self._drives = self.cell.drives(self.layout)
        self.radius = self._drives.radius
        self.driven = np.zeros(0, dtype=int)
        self._marked = np.zeros(len(self.layout.centers), dtype=bool)  # scratch for `_without`, all False between calls
        self._predicted: list[np.ndarray] = []
        self.outcome: Outcome = OK
        self.log = StepLog(actuated=True)
        self._physics_s = 0.0
        self._physics_steps = 0
        self._warnings = warning_counts(self.data)
        self._camera: Camera | None = None
        self._frame_every = 0
        self._read: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # `_state`'s, until the state changes
        self._read_at = 0.0  # the simulated time they were read at [s]

    def _ready(self, setup: Setup, *, reach: float, touch: float = 0.0) -> None:
        """Once the subclass set up its cells: the allocation stage, the state computed, the horizons at rest.

        `reach` [m]: the allocation also reports the cells this close to a current footprint (a pool's);
        `touch` (≤ `reach`) [m]: and per parcel those this close (DriveSet.touching).
        """
        cfg = setup.scenario.conveyor
        self.allocation = RollerAllocation.of(
            self.layout,
            tuple(self.shapes),
            setup.faults,
            self._drives,
            margin=cfg.drive_margin,
            lookahead=cfg.lookahead,
            reach=reach,
            method=cfg.allocation,
            speed_max=cfg.roller_speed_max,
            touch=touch,
        )
        mujoco.mj_forward(self.model, self.data)
        self._read = None
        self._predicted = [pose[None] for pose in self.observe()]
        self._warnings = warning_counts(self.data)

    def observe(self) -> np.ndarray:
        return self._state()[0].copy()

    def twists(self) -> np.ndarray:
        """Parcel-frame (v_x, v_y, ω) of every parcel, from MuJoCo's velocities."""
        poses, velocities, _ = self._state()
        return twist_to_body(velocities, poses[:, 2])

    def _state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The parcels' poses and world velocities (N, 3) and tilts (N,) [deg], read from MuJoCo once per state.

        A control step reads them four times (the sensor, the allocation, the log, the carriers);
        they change only in the physics (which moves the clock too) and where a slot is placed or
        parked, which forget them.
        """
        if self._read is None or self._read_at != self.data.time:
            self._read = self.parcels.state(self.data)
            self._read_at = self.data.time
        return self._read

    def expect(self, predicted: Sequence[np.ndarray]) -> None:
        """The MPC horizons (H+1, 3) per parcel: rollers under them are pre-steered in the next step."""
        self._predicted = list(predicted)

    def scene(self) -> Scene:
        """The surface read back from the compiled model, every cell (pooled or not) drawn where it is."""
        parcels = [self.slots.geometry(j) for j in range(len(self.shapes))]
        surface = self.model.geom("surface").size[:2].copy()
        return Scene(parcels=parcels, surface_half=surface, cells=self.cell.drawing(self.layout))

    def cell_angles(self) -> np.ndarray:
        """The drive direction of every cell now [rad] (the allocation turns setpoints nearest to them)."""
        raise NotImplementedError

    def _actuate(self, drive: DriveSet, poses: np.ndarray) -> str | None:
        """Hand this step's setpoints to the cells (parcels at `poses`); why the step cannot run, or None."""
        raise NotImplementedError

    def _physics(self) -> None:
        """Run the step's `substeps` physics steps."""
        raise NotImplementedError

    def achieved(self, drive: DriveSet) -> tuple[np.ndarray, np.ndarray]:
        """Drive directions [rad] and spin rates [rad/s] the cells of `drive` reached by the end of the step."""
        raise NotImplementedError

    def bare_cells(self, poses: np.ndarray) -> str | None:
        """Why a parcel at `poses` touches a cell the model does not simulate now (a pool outrun), or None."""
        return None

    def step(self, u: np.ndarray, cells: CellSetpoints | None = None) -> None:
        d = self.data
        u = np.asarray(u, dtype=float)
        poses = self.observe()
        start_pose = self.parcels.body_poses(d)
        drive = self._allocate(poses, u)
        if cells is not None:
            drive = self._as_written(drive, cells)
        fault = self._actuate(drive, poses)
        if fault is not None:
            self.outcome = Outcome(RunStatus.PLANT_FAULT, fault)
            return
        self.driven = drive.cells
        start = time.perf_counter()
        self._physics()
        self._read = None  # the physics moved the parcels
        self._physics_s += time.perf_counter() - start
        self._physics_steps += self.substeps
        self._measure(u, drive, start_pose)
        step = len(self.log.body_pose) - 1
        if self._camera is not None and step % self._frame_every == 0:
            self.log.frames.append((step, self._camera.render(d)))

    def _as_written(self, drive: DriveSet, cells: CellSetpoints) -> DriveSet:
        """The allocation's cells (near the parcels, where a pool needs bodies) at the setpoints a client wrote.

        A written angle is a direction: a cell turns the short way to it (modulo 2π) from where it
        stands, as a steering drive given an absolute angle does. A cell that cannot steer drives along
        its own direction; a fault acts in the physics, as it does on any setpoint. No allocation
        residual: nothing was allocated.
        """
        direction = self._drives.direction[drive.cells]
        now = self.cell_angles()[drive.cells]
        toward = now + wrap_angle(cells.angle[drive.cells] - now)
        angle = np.where(np.isnan(direction), toward, direction)
        spin = cells.speed[drive.cells] / self.radius
        return dataclasses.replace(drive, angle=angle, spin=spin, residual=None, solve_ms=0.0)

    def _without(self, cells: np.ndarray, others: np.ndarray) -> np.ndarray:
        """`cells` not among `others`, in their order (np.setdiff1d's answer, a tenth of its 65 µs)."""
        self._marked[others] = True
        kept = cells[~self._marked[cells]]
        self._marked[others] = False
        return kept

    def enable_camera(self, fps: float) -> None:
        """Render a frame every 1/fps simulated seconds (rounded to whole control steps)."""
        self._frame_every = max(1, round(1.0 / (fps * self._ts)))
        self._camera = Camera(self.model, extent=float(np.max(self.layout.half_extent)))

    def _measure(self, u: np.ndarray, drive: DriveSet, start_pose: np.ndarray) -> None:
        """Log the finished step (all StepLog lists grow together) and check for faults."""
        poses, vel, tilt = self._state()
        log = self.log
        log.body_pose.append(start_pose)
        if drive.residual is not None:
            log.residual.append(drive.residual)
            log.allocation_ms.append(drive.solve_ms / len(self.shapes))
        angle, spin = self.achieved(drive)
        n = len(angle)
        slip, commanded, achieved, errors = np.empty(len(u)), np.empty((n, 2)), np.empty((n, 2)), np.empty(2)
        _record(
            arg(u),
            poses,
            vel,
            arg(drive.angle),
            arg(drive.spin),
            arg(angle),
            arg(spin),
            self._healthy[drive.cells],
            float(self.radius),
            slip,
            commanded,
            achieved,
            errors,
        )
        log.slip.append(slip)
        log.driven.append(drive.cells)
        log.roller_angle.append(angle)
        log.roller_spin.append(spin)
        log.commanded.append(commanded)
        log.achieved.append(achieved)
        log.roller_error.append(float(errors[0]))
        log.steer_error.append(float(errors[1]))
        log.tilt_max_deg.append(float(tilt.max()))
        self.outcome = self._check(poses, tilt)

    def _allocate(self, poses: np.ndarray, u: np.ndarray) -> DriveSet:
        """The allocation for the parcels on the surface (a flow's parked slots take no rollers)."""
        angles = self.cell_angles()
        if not self.open_edges:  # a fixed set of parcels, all on the surface
            return self.allocation(poses, u, self._predicted, angles)
        on = np.flatnonzero(self.active)
        if not on.size:  # nothing on the surface: every roller idles
            none = np.zeros(0, dtype=int)
            residual = None if self.allocation.qp is None else np.zeros(len(self.shapes))
            return DriveSet(none, none, np.zeros(0), np.zeros(0), none, residual)
        allocation = dataclasses.replace(self.allocation, shapes=tuple(self.shapes[j] for j in on))
        drive = allocation(poses[on], u[on], [self._predicted[j] for j in on], angles)
        if drive.touching.size:  # the slots the loads are on
            drive = dataclasses.replace(drive, touched_by=on[drive.touched_by])
        if drive.residual is None:
            return drive
        residual = np.zeros(len(self.shapes))
        residual[on] = drive.residual
        return dataclasses.replace(drive, owner=on[drive.owner], residual=residual)

    def place(self, j: int, shape: ParcelShape, pose: np.ndarray, twist: np.ndarray, limits: np.ndarray) -> None:
        """Put parcel slot j (a box) on the cells at `pose` moving with parcel-frame `twist` (a flow's arrival)."""
        self.slots.place(j, shape, pose, twist)
        self._read = None
        self.active[j] = True
        self.shapes_changed()

    def shapes_changed(self) -> None:
        """A flow put a new parcel in a slot (`self.shapes` is current): what depends on the shapes follows."""

    def park(self, j: int, pose: np.ndarray) -> None:
        """Take slot j off the surface to `pose`, at rest, floating without contacts (held by gravity compensation)."""
        self.slots.park(j, pose)
        self._read = None
        self.active[j] = False

    def parcel_contacts(self, slots: np.ndarray) -> set[tuple[int, int]]:
        """Pairs of `slots` whose parcels touch now, from MuJoCo's contacts."""
        return self.slots.contacts(slots)

    def _check(self, poses: np.ndarray, tilt: np.ndarray) -> Outcome:
        fault = physics_fault(self.data, self._warnings)
        if fault is None:
            fault = self.bare_cells(poses)
        if fault is None:  # the first parcel on the surface that left it (a flow's leave by design) or tipped
            half = self.layout.half_extent
            off = np.zeros(len(poses), dtype=bool) if self.open_edges else off_surface(poses, half, self.outline)
            for j in np.flatnonzero(self.active & (off | (tilt > MAX_TILT_DEG)))[:1].tolist():
                fault = left_surface(j, poses[j], half, self.outline) if off[j] else None
                fault = fault or f"parcel {j} tipped over ({tilt[j]:.0f}° tilt)"
        return OK if fault is None else Outcome(RunStatus.PLANT_FAULT, fault)

    def physics_seconds(self) -> tuple[float, int]:
        """Wall time spent inside mj_step so far [s] and the number of physics steps it covered."""
        return self._physics_s, self._physics_steps

    def metrics(self) -> dict[str, float | int]:
        """The physics' own cost and the cells of the grid (the log's figures are `twin.outputs.metrics`'s)."""
        return {
            "physics_us_per_step": 1e6 * self._physics_s / max(self._physics_steps, 1),
            "physics_steps": self._physics_steps,
            "rollers": len(self.layout.centers),
        }
