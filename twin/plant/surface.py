"""The surface plant: the contact plant's parcels, each on a flat carrier moving as the cells under it would move it.

Between the kinematic plant (no friction, no contacts) and the contact plant (a jointed body with
PIDs per roller): the parcels, their masses, frictions, contacts with one another, tipping, slots
and outfeed are the contact plant's (`twin.plant.friction`), but no cell is in the physics. Each
cell's steering and spin follow the allocation's setpoints through the response the contact
plant's own cell shows (`twin.plant.response`, measured from one simulated cell of the kind: the
spin a rate limit and a first-order lag, the steering a torque-limited servo), so a setpoint
change is not instantaneous; and each parcel rests on its own carrier — a thin static-looking
box under it (a mocap body placed under the parcel each control step, touching only that parcel)
whose surface velocity (`geom_surfacevel`: a linear and an angular part, a rigid field) is, for
every FIELD_HOLD physics steps, the twist the cells under the parcel move it at
(`twin.plant.carriers`: where they agree, their field; where they do not, the least-squares fit
of their velocities on the axes each cell grips).

Why a carrier, not a top per cell: a parcel on the cells' own tops had a dozen contacts whose
collision and constraint cost (46 µs a physics step on `conveyor`) matched the contact plant's
pooled, sleeping rollers (50 µs), so the tier was no faster; a carrier is one box–box pair, four
contacts, a few µs, whatever the grid. Left out with it: how unevenly the cells bear a parcel (in
the fit every cell under it counts the same, and the cells centred beneath it share its weight
evenly, which slows their steering as their contacts' friction does the contact plant's; a parcel
partly over an edge is carried whole, where the contact plant holds it by the part still on the
cells), the load on the spins (a parcel accelerating on the rollers slows them in the contact
plant, never here), the rollers' curvature and rolling resistance, and the free-wheeling cells' inertia.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.compiled import jit, warm_with
from twin.conveyor.mjcf import compiled_model, parked_position
from twin.models import GRAVITY
from twin.plant.carriers import carried_twists, cell_grip
from twin.plant.friction import FrictionPlant
from twin.plant.response import CellStates, measured
from twin.plant.roller_bank import motion_guard

if TYPE_CHECKING:
    from twin.conveyor.allocation import DriveSet
    from twin.setup import Setup


# physics steps a carrier's field is held for, at the stretch's mean state: at 2 ms, 10 ms, against the steering's
# 20 ms lag (conveyor, before the steering's drag: 1.29 mm RMS against 1.27 with the field set every step)
FIELD_HOLD = 5


def carrier_half(setup: Setup) -> float:
    """Half side of a parcel's carrier [m]: the largest parcel at any heading, wherever it moves within a step."""
    shapes = setup.shapes if setup.flow is None else (*setup.shapes, *setup.flow.shapes)
    return max(shape.radius for shape in shapes) + motion_guard(setup)


@jit
def _bear(owner, under, bearing, weight, sticking, inertia, friction):
    """`SurfacePlant._bearing_loads`, compiled (in numpy, 21 µs a control step): each entry's share, summed per cell."""
    n = weight.shape[1]
    beneath, count = np.zeros(n, np.int64), np.zeros(n, np.int64)
    for e in range(len(owner)):
        beneath[owner[e]] += bearing[e]
    for e in range(len(owner)):
        count[owner[e]] += bearing[e] or beneath[owner[e]] == 0  # none centred beneath: all it touches
    normal = np.zeros(len(inertia))
    for e in range(len(owner)):
        j = owner[e]
        if bearing[e] or beneath[j] == 0:
            each = 1.0 / count[j]
            share = weight[0, j] * each
            normal[under[e]] += share
            friction[under[e]] += weight[1, j] * each
            inertia[under[e]] += share * sticking[j]
    for i in range(len(inertia)):
        if normal[i] > 0.0:
            inertia[i] /= normal[i]


warm_with(
    lambda: _bear(
        np.zeros(1, np.int64),
        np.zeros(1, np.int64),
        np.ones(1, np.bool_),
        np.ones((2, 1)),
        np.ones(1),
        *np.zeros((2, 1)),
    )
)


class SurfacePlant(FrictionPlant):
    """N parcels on their carriers; each carrier's surface moves at the twist the cells under its parcel deliver."""

    def __init__(self, setup: Setup, start_poses: np.ndarray | None = None) -> None:
        """`start_poses` (N, 3): where the parcels start instead of their references' first poses."""
        cfg = setup.scenario.conveyor
        super().__init__(setup, compiled_model(setup, start_poses, carrier=carrier_half(setup)))
        self.model.flg_surfacevel = 1  # a model compiled with every surface at rest has it off
        n = len(self.shapes)
        self._carrier = np.array([self.model.geom(f"carrier{j}").id for j in range(n)], dtype=int)
        self._mocap = np.array([self.model.body(f"carrier{j}").mocapid[0] for j in range(n)], dtype=int)
        self._parked = np.array([parked_position(j, self.layout) for j in range(n)])
        self._top = setup.cell.top
        self._touch = setup.cell.top_half
        self.dt = cfg.timestep
        count = -(-self.substeps // FIELD_HOLD)  # stretches of at most FIELD_HOLD physics steps, near equal
        lengths = np.array([len(part) for part in np.array_split(np.arange(self.substeps), count)], dtype=np.int64)
        self._stretch_lengths = lengths
        self._stretch_mids = (np.cumsum(lengths) - 0.5 * lengths) * self.dt  # after the step's start [s]
        self._times = np.zeros(count + 1)  # the stretches' middles and the step's end [s]
        faults, drives = setup.faults, self._drives
        stuck = ~np.isnan(faults.stuck_angle)
        fixed = np.where(stuck, faults.stuck_angle, drives.direction)
        held = np.where(np.isnan(fixed), 0.0, fixed)
        self.response = measured(self.cell, self.dt, key=(cfg, self.dt), friction=cfg.friction)
        self._friction = cfg.friction
        self._sticking = np.zeros(n)  # the added inertia share of a hinge under each slot's parcel
        self.shapes_changed()  # and each one's weight and friction load μ·m·g [N] (2, n)
        self._loads = (np.zeros(0), np.zeros(0))  # the near cells' added inertia shares and friction loads
        self.states = CellStates(self.response, held, fixed, faults.dead)
        self._grip = cell_grip(drives, faults.dead & (faults.dead_mode != "stuck"))
        self._near = np.zeros(0, dtype=int)  # the cells driven, near a parcel or slowing down this step
        self._on = np.zeros(0, dtype=int)  # the parcels on the surface this step
        self._index = np.zeros(n, dtype=int)  # each one's place among them
        # the cells under them: positions in `_near`, the parcel each is under, offset from its centre [m]
        self._under, self._owner, self._offsets = np.zeros(0, dtype=int), np.zeros(0, dtype=int), np.zeros((0, 2))
        self._end = (np.zeros(0), np.zeros(0))  # their directions [rad] and spins [rad/s] at the end of the step
        self._ready(setup, reach=setup.cell.reach, touch=self._touch)

    @classmethod
    def from_setup(cls, setup: Setup) -> SurfacePlant:
        return cls(setup)

    def shapes_changed(self) -> None:
        weight = np.array([shape.mass for shape in self.shapes]) * GRAVITY
        mu = np.array([min(self._friction, shape.friction) for shape in self.shapes])
        self._weight = np.stack([weight, mu * weight])
        if self.response.drag is not None:  # how much each slot's parcel makes a hinge under it stick
            self._sticking = self.response.drag.share(self.model.body_invweight0[self.parcels.body, 0])

    def cell_angles(self) -> np.ndarray:
        return self.states.angle_now

    def _actuate(self, drive: DriveSet, poses: np.ndarray) -> str | None:
        """The driven cells aim at their setpoints, the released ones hold and stop; carriers go under their parcels."""
        t = self.data.time
        released = self._without(self.driven, drive.cells)
        self.states.set(
            np.concatenate([released, drive.cells]),
            t,
            np.concatenate([self.states.angle_now[released], drive.angle]),
            np.concatenate([np.zeros(len(released)), drive.spin]),
        )
        near = np.unique(np.concatenate([drive.cells, drive.reach, released]))
        self.states.rest(self._without(self._near, near))  # far from every parcel now: at rest
        self._near = near
        on = self._on = np.flatnonzero(self.active)
        self._index[on] = np.arange(len(on))  # a slot's place among those on the surface
        # the cells each parcel rests on (the allocation's footprint test, grown by the cells' top half)
        self._under, self._owner = np.searchsorted(near, drive.touching), drive.touched_by
        self._offsets = self.layout.centers[drive.touching] - poses[self._owner, :2]
        if self.response.drag is not None:
            self._loads = self._bearing_loads(drive.bearing, len(near))
        mocap = self.data.mocap_pos
        mocap[self._mocap] = self._parked
        mocap[self._mocap[on], :2] = poses[on, :2]
        mocap[self._mocap[on], 2] = self._top
        return None

    def _bearing_loads(self, bearing: np.ndarray, near: int) -> tuple[np.ndarray, np.ndarray]:
        """What the `near` cells carry: their hinges' added inertia shares and friction loads μ·N [N].

        A parcel's weight is borne evenly by the cells centred beneath its footprint (a roller's
        contacts are near its centre), or by all it touches where none is; shares of two parcels
        add, and a cell under two has the mean of their added inertias, weighted by what each bears.
        """
        inertia, friction = np.zeros(near), np.zeros(near)
        _bear(self._owner, self._under, bearing, self._weight, self._sticking, inertia, friction)
        return inertia, friction

    def _physics(self) -> None:
        """The step's physics in stretches of FIELD_HOLD steps, each carrier's field set for a stretch's mean state.

        The steering servos advance every physics step; a stretch takes their mean direction over it
        (the trapezoid of the step-by-step angles) and the spins at its middle.
        """
        m, d, lengths = self.model, self.data, self._stretch_lengths
        end = d.time
        for _ in range(self.substeps):  # the time MuJoCo's steps will have summed to
            end += self.dt
        times = self._times
        times[:-1] = d.time + self._stretch_mids
        times[-1] = end
        spin, angle = self.states.advance(self._near, times, self.dt, lengths, self._loads)
        rows = np.zeros((len(lengths), len(self._carrier), 6))  # the carriers' surfacevel rows: linear, angular
        on = self._on
        if len(on):
            vel = self._state()[1][on]  # world (v_x, v_y, ω) of each parcel on the surface at its centre
            loaded = self._under
            speed = spin[:-1, loaded] * self.radius
            grip = self._grip[self._near[loaded]]
            twist = carried_twists(self._offsets, self._index[self._owner], angle[:, loaded], speed, grip, vel)
            rows[:, on, :2], rows[:, on, 5] = twist[..., :2], twist[..., 2]
        view = m.geom_surfacevel
        for k, length in enumerate(lengths.tolist()):
            view[self._carrier] = rows[k]
            mujoco.mj_step(m, d, nstep=length)
        self._end = self.states.angle_now[self._near], spin[-1]

    def achieved(self, drive: DriveSet) -> tuple[np.ndarray, np.ndarray]:
        at = np.searchsorted(self._near, drive.cells)  # the driven cells are among those near (sorted)
        return self._end[0][at], self._end[1][at]

    def metrics(self) -> dict[str, float | int]:
        """The physics' own cost (`roller_bodies`: none here; `carriers`: one per parcel slot)."""
        return {**super().metrics(), "roller_bodies": 0, "roller_bodies_used_max": 0, "carriers": len(self._carrier)}
