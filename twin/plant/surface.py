"""The surface plant: the contact plant's parcels on static cell tops whose surfaces move as the actuators would.

Between the kinematic plant (no friction, no contacts) and the contact plant (a jointed body with
PIDs per roller): the parcels, their masses, frictions, contacts with one another, tipping, slots
and outfeed are the contact plant's (`twin.plant.friction`), but every cell is one static flat
box top at the cell's contact height whose `geom_surfacevel` is set before each physics step. Its
velocity is the allocation's setpoint passed through the actuator response the contact plant's
own cell shows (`twin.plant.response`: a rate limit and a first-order lag per channel, measured
from one simulated cell of the kind), so a setpoint change is not instantaneous.

A top grips in every direction, a roller only where it cannot roll. Where a cell lets the parcel
pass (an omni-wheel across its drive direction: its passive rollers; a free-wheeling dead roller
along its rolling direction; a dead omni-wheel along both), the top's surface velocity along that
axis is set to the parcel's own velocity there, from the state at the start of each physics step,
so friction has nothing to oppose along it (one physics step late; a rotating parcel's points
differ across a top by at most ω times its half side). A seized cell is a top at rest, a stuck
steering a fixed direction. Left out: the rollers' load (a parcel accelerating on the rollers
slows them in the contact plant, never here), the rollers' curvature and rolling resistance, the
response's overshoot, and the free-wheeling cells' own inertia.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.conveyor.mjcf import compiled_model
from twin.plant.friction import FrictionPlant
from twin.plant.response import CellStates, measured
from twin.plant.roller_bank import motion_guard, pooled_slots
from twin.plant.tops import AllTops, PooledTops, top_reach

if TYPE_CHECKING:
    from twin.conveyor.allocation import DriveSet
    from twin.setup import Setup


class SurfacePlant(FrictionPlant):
    """N parcels on static cell tops; the tops' surface velocities follow the setpoints through the cells' response."""

    def __init__(self, setup: Setup, start_poses: np.ndarray | None = None) -> None:
        """`start_poses` (N, 3): where the parcels start instead of their references' first poses."""
        cfg = setup.scenario.conveyor
        slots = pooled_slots(setup) if cfg.rollers == "pool" else 0
        super().__init__(setup, compiled_model(setup, start_poses, pool=slots, tops=True))
        self.model.flg_surfacevel = 1  # a model compiled with every surface at rest has it off
        self.tops: AllTops | PooledTops = PooledTops(self.model, setup, slots) if slots else AllTops(self.model, setup)
        self.dt = cfg.timestep
        faults, drives = setup.faults, self._drives
        stuck = ~np.isnan(faults.stuck_angle)
        fixed = np.where(stuck, faults.stuck_angle, drives.direction)
        held = np.where(np.isnan(fixed), 0.0, fixed)
        self.response = measured(self.cell, self.dt, key=(cfg, self.dt))
        self.states = CellStates(self.response, held, fixed, faults.dead)
        self._free = self._free_axes(setup, fixed)
        self._live = np.zeros(0, dtype=int)  # the cells whose tops were set in the last step
        # a top's surface velocity is in its geom frame, which MuJoCo turned to the mesh's principal axes
        frame = np.empty(9)
        mujoco.mju_quat2Mat(frame, self.model.geom_quat[self.tops.geom[0]])
        self._to_geom = frame.reshape(3, 3)[:2]  # world (vx, vy) row-vector times this: the geom frame's
        self._surfacevel = self.model.geom_surfacevel  # one view of the model's array, written every physics step
        reach = top_reach(setup) + (motion_guard(setup) if slots else 0.0)
        self._ready(setup, reach=reach)

    @classmethod
    def from_setup(cls, setup: Setup) -> SurfacePlant:
        return cls(setup)

    @staticmethod
    def _free_axes(setup: Setup, fixed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per cell, whether it lets the parcel pass along (n,) and across (n,) its drive direction."""
        faults, drives = setup.faults, setup.cell.drives(setup.layout)
        freewheel = faults.dead & (faults.dead_mode != "stuck")
        across = np.zeros(len(fixed), dtype=bool) if drives.slides is None else drives.slides.copy()
        return freewheel.copy(), across

    def cell_angles(self) -> np.ndarray:
        return self.states.angle_now

    def _actuate(self, drive: DriveSet, poses: np.ndarray) -> str | None:
        """Tops where they are needed; the driven cells aim at their setpoints, the released ones hold and stop."""
        d, t = self.data, self.data.time
        fault = self.tops.place(d, np.union1d(drive.cells, drive.reach), t, poses)
        if fault is not None:
            return fault
        released = np.setdiff1d(self.driven, drive.cells, assume_unique=True)
        self.states.set(released, t, self.states.angle_now[released], np.zeros(len(released)))
        self.states.set(drive.cells, t, drive.angle, drive.spin)
        # the tops set this step: driven, reachable, or slowing down after being driven (if they still have a top)
        live = self.tops.placed(np.union1d(np.union1d(drive.cells, drive.reach), self.driven))
        gone = self.tops.placed(np.setdiff1d(self._live, live, assume_unique=True))  # at rest from now on
        self.model.geom_surfacevel[self.tops.geom[self.tops.bodies(gone)]] = 0.0
        self._live = live
        self._owner = self._owners(live, drive, poses)
        return None

    def _owners(self, cells: np.ndarray, drive: DriveSet, poses: np.ndarray) -> np.ndarray:
        """The parcel (m,) each of `cells` carries: the allocation's owner where it drives one, else the nearest."""
        on = np.flatnonzero(self.active)
        if not on.size:
            return np.zeros(len(cells), dtype=int)
        centres = self.layout.centers[cells]
        gap = np.hypot(*(centres[:, None, :] - poses[None, on, :2]).transpose(2, 0, 1))
        owner = on[np.argmin(gap, axis=1)]
        driven = np.searchsorted(drive.cells, cells)
        mine = (driven < len(drive.cells)) & (drive.cells[np.minimum(driven, len(drive.cells) - 1)] == cells)
        owner[mine] = drive.owner[driven[mine]]
        return owner

    def _physics(self) -> None:
        m, d, cells = self.model, self.data, self._live
        n = self.substeps
        mid = d.time + (np.arange(n) + 0.5) * self.dt  # each physics step moves with its middle's velocity
        angle, _, spin, _ = self.states.at(cells, mid)
        speed = spin * self.radius
        velocity = np.stack([speed * np.cos(angle), speed * np.sin(angle)], axis=-1)  # (n, m, 2)
        geoms = self.tops.geom[self.tops.bodies(cells)]
        along, across = self._free[0][cells], self._free[1][cells]
        free = along | across
        if not free.any():
            rows = np.zeros((n, len(cells), 6))  # the tops' whole surfacevel rows, linear part in their frame
            rows[..., :3] = velocity @ self._to_geom
            view = self._surfacevel
            for k in range(n):
                view[geoms] = rows[k]
                mujoco.mj_step(m, d)
        else:
            self._step_passing(velocity, angle, geoms, free, along, across)
        self.states.angle_now[cells] = self.states.at(cells, np.array([d.time]))[0][0]

    def _step_passing(
        self,
        velocity: np.ndarray,
        angle: np.ndarray,
        geoms: np.ndarray,
        free: np.ndarray,
        along: np.ndarray,
        across: np.ndarray,
    ) -> None:
        """Physics steps where some tops let the parcel pass along an axis: there they move with the parcel."""
        m, d = self.model, self.data
        owner = self._owner[free]
        dof = self.parcels.dof[owner]
        qpos = self.parcels.qpos[owner]
        where = np.stack([qpos, qpos + 1], axis=1)
        centres = self.layout.centers[self._live[free]]
        cos, sin = np.cos(angle[:, free]), np.sin(angle[:, free])  # (k, f) the cells' directions, step by step
        along, across = along[free], across[free]
        view = self._surfacevel
        for k in range(len(velocity)):
            c, s = cos[k], sin[k]
            rel = centres - d.qpos[where]
            spin = d.qvel[dof + 5]  # about the parcel's own z: the vertical while it lies flat
            vx = d.qvel[dof] - spin * rel[:, 1]
            vy = d.qvel[dof + 1] + spin * rel[:, 0]
            par = np.where(along, vx * c + vy * s, 0.0)
            perp = np.where(across, -vx * s + vy * c, 0.0)
            v = velocity[k].copy()
            v[free, 0] += par * c - perp * s
            v[free, 1] += par * s + perp * c
            view[geoms, :3] = v @ self._to_geom
            mujoco.mj_step(m, d)

    def achieved(self, drive: DriveSet) -> tuple[np.ndarray, np.ndarray]:
        angle, _, spin, _ = self.states.at(drive.cells, np.array([self.data.time]))
        return angle[0], spin[0]

    def bare_cells(self, poses: np.ndarray) -> str | None:
        return self.tops.bare_cells(poses)

    def shapes_changed(self) -> None:
        self.tops.set_shapes(tuple(self.shapes))

    def metrics(self) -> dict[str, float | int]:
        """The physics' own cost and the tops it used (`roller_bodies`: static tops here, no bodies)."""
        return {**super().metrics(), "roller_bodies": self.tops.size, "roller_bodies_used_max": self.tops.in_use_max}
