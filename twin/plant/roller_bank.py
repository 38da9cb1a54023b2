"""Which MuJoCo body simulates each cell: one body per cell (`FullGrid`), or a pool (`PooledGrid`).

The contact plant asks the bank for the bodies of the cells it drives and reads back their
directions and spins through the cell kind's joints; with the pool, it first tells the bank which
cells need a body this step. A cell without a body keeps its state (the kind's joints save and
restore it): the direction it holds, its spin decaying to rest (free-wheeling dead rollers slowly,
healthy ones within milliseconds) and its PID's internal state. `CellPool` is the bookkeeping any
pool of cell stand-ins shares.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.conveyor.allocation import cells_under
from twin.conveyor.mjcf import cell_names, parked_position, slot_name
from twin.conveyor.pool import PoolExhausted, RollerPool, pool_size
from twin.planar import wrap_angle

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape
    from twin.setup import Setup

GUARD_PITCHES = 0.5  # extra band of pooled rollers around what a step can reach [pitches]


def motion_guard(setup: Setup) -> float:
    """How far a parcel's footprint can move in one control step at the bounds, plus half a pitch [m]."""
    s = setup.scenario
    radius = max(shape.radius for shape in setup.shapes)
    speed = s.controller.v_max + s.controller.omega_max * radius
    return speed * s.controller.ts + GUARD_PITCHES * setup.layout.pitch


def pooled_slots(setup: Setup) -> int:
    """The pool size: conveyor.pool_size, or enough for every parcel's reach and lookahead."""
    s = setup.scenario
    cfg = s.conveyor
    if cfg.pool_size:
        return min(cfg.pool_size, len(setup.layout.centers))
    ctrl = s.controller
    reach = max(cfg.drive_margin, setup.cell.reach + motion_guard(setup))
    return pool_size(
        [shape.radius for shape in setup.shapes],
        pitch=setup.layout.pitch,
        reach=reach,
        lookahead_length=ctrl.v_max * ctrl.ts * ctrl.horizon if cfg.lookahead else 0.0,
        cells=len(setup.layout.centers),
    )


class FullGrid:
    """rollers = all: the body of cell c is roller c, for ever."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, setup: Setup) -> None:
        self.joints = setup.cell.joints(model, cell_names(setup.layout))
        self.size = self.in_use_max = len(self.joints.names)
        stuck = np.flatnonzero(~np.isnan(setup.faults.stuck_angle))
        self.joints.set_angles(data, stuck, setup.faults.stuck_angle[stuck])  # seized at their angle

    def bodies(self, cells: np.ndarray) -> np.ndarray:
        return cells

    def cell_angles(self, data: mujoco.MjData) -> np.ndarray:
        """The drive direction of every cell [rad]."""
        return self.joints.angles(data)

    def place(self, data: mujoco.MjData, needed: np.ndarray, t: float, poses: np.ndarray) -> str | None:
        """Nothing to place: every cell has its roller."""
        return None

    def placed(self, cells: np.ndarray) -> np.ndarray:
        """Those of `cells` that have a roller: all of them."""
        return cells

    def bare_cells(self, poses: np.ndarray) -> str | None:
        """Every cell has a roller."""
        return None

    def set_shapes(self, shapes: tuple[ParcelShape, ...]) -> None:
        """Nothing depends on the parcels' shapes."""


class CellPool:
    """`size` pooled bodies or geoms placed at the cells that need one; the subclass moves them (`_save`, `_restore`).

    The bookkeeping every pool shares: which slot stands at which cell, which cells a parcel can
    reach, whether a parcel outran the pool's guard band, and no slot moved while a parcel touches it.
    """

    def __init__(self, model: mujoco.MjModel, setup: Setup, size: int, geom: np.ndarray, reach: float) -> None:
        """`geom` (size,) each slot's contact geom; `reach` [m]: how far outside a footprint a cell can touch it."""
        layout = setup.layout
        self.model, self.layout, self.size, self.shapes = model, layout, size, setup.shapes
        self.geom = geom
        self.reach, self.guard = reach, motion_guard(setup)
        self._radii = np.array([shape.radius for shape in setup.shapes])
        self._placed_for = setup.start_poses
        self._needed = np.zeros(0, dtype=int)  # the cells placed for last step (sorted)
        self.pool = RollerPool(size, len(layout.centers))
        self.in_use_max = 0

    def set_shapes(self, shapes: tuple[ParcelShape, ...]) -> None:
        """The parcels' shapes changed (a flow placed one in a slot)."""
        self.shapes = shapes
        self._radii = np.array([shape.radius for shape in shapes])

    @property
    def in_use(self) -> int:
        return int(np.count_nonzero(self.pool.cell_of >= 0))

    def bodies(self, cells: np.ndarray) -> np.ndarray:
        return self.pool.slots(cells)

    def missing(self, cells: np.ndarray) -> np.ndarray:
        """Those of `cells` that have no roller now."""
        return np.asarray(cells)[self.pool.slot_of[cells] < 0]

    def placed(self, cells: np.ndarray) -> np.ndarray:
        """Those of `cells` that have a roller now."""
        return np.asarray(cells)[self.pool.slot_of[cells] >= 0]

    def place(self, data: mujoco.MjData, needed: np.ndarray, t: float, poses: np.ndarray) -> str | None:
        """Put a roller at every cell of `needed` for parcels at `poses` (moving only rollers nothing touches).

        Returns why not, if it cannot.
        """
        self._placed_for = poses
        if len(needed) == len(self._needed) and np.array_equal(needed, self._needed):
            return None  # the same cells as last step: nothing moves
        try:
            placement = self.pool.place(needed)
        except PoolExhausted as exc:
            return f"roller pool exhausted: {exc}; set conveyor.pool_size higher"
        self._needed = needed
        if len(placement.released):
            touching = np.isin(data.contact.geom[: data.ncon], self.geom[placement.released]).any()
            if touching:
                return "a pooled roller was to be moved while a parcel touched it (the guard band is too small)"
            self._save(data, placement.released, placement.released_cells, t)
        if len(placement.arrived):
            self._restore(data, placement.arrived, placement.arrived_cells, t)
        self.in_use_max = max(self.in_use_max, self.in_use)
        return None

    def reachable(self, poses: np.ndarray, reach: float) -> np.ndarray:
        """The cells whose roller could touch a parcel at `poses` (N, 3) grown by `reach` [m]."""
        return cells_under(self.layout, self.shapes, poses, reach)

    def bare_cells(self, poses: np.ndarray) -> str | None:
        """Whether a parcel at `poses` can touch a cell without a roller: only if it moved past the guard band."""
        moved = np.hypot(*(poses[:, :2] - self._placed_for[:, :2]).T)
        turned = np.abs(wrap_angle(poses[:, 2] - self._placed_for[:, 2])) * self._radii
        if np.all(moved + turned <= self.guard):
            return None  # every cell it can touch was within reach + guard of where the rollers were placed
        bare = self.missing(self.reachable(poses, self.reach))
        if len(bare):
            return f"a parcel reached {len(bare)} cell(s) without a roller (faster than the pool's guard band)"
        return None

    def _save(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        """Slots leave `cells` at time `t`: keep what the cells must remember, park the slots."""
        raise NotImplementedError

    def _restore(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        """Slots take over `cells` at time `t`."""
        raise NotImplementedError


class PooledGrid(CellPool):
    """rollers = pool: `size` roller bodies placed (model.body_pos) at the cells that need one."""

    def __init__(self, model: mujoco.MjModel, setup: Setup, size: int) -> None:
        layout, faults = setup.layout, setup.faults
        joints = setup.cell.joints(model, [slot_name(i) for i in range(size)])
        super().__init__(model, setup, size, joints.geom, setup.cell.reach)
        self.joints = joints
        self.mount_height = setup.cell.mount_height
        stuck = ~np.isnan(faults.stuck_angle)
        # each cell's state while it has no body (the direction it holds, its spin, its PID state)
        direction = setup.cell.drives(layout).direction
        held = np.where(stuck, faults.stuck_angle, np.where(np.isnan(direction), 0.0, direction))
        self.state = self.joints.rest_state(held)
        self.released_at = np.zeros(len(layout.centers))
        # a cell's faults become its body's: no motor torque, braked joints
        self._dead, self._stuck = faults.dead, stuck
        self._seized = faults.dead & (faults.dead_mode == "stuck")
        self.spin_decay = self.joints.idle_decay(self._dead, self._seized)  # time constant [s] of an idle cell's spin
        for slot in range(size):
            model.body_pos[self.joints.body[slot]] = parked_position(slot, layout)

    def cell_angles(self, data: mujoco.MjData) -> np.ndarray:
        """The drive direction of every cell [rad]: live where a body stands, held elsewhere."""
        angles = self.state[:, 0].copy()
        busy = self.pool.cell_of >= 0
        angles[self.pool.cell_of[busy]] = self.joints.angles(data, np.flatnonzero(busy))
        return angles

    def _save(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        self.state[cells] = self.joints.save(data, slots)
        self.released_at[cells] = t
        for slot in slots:
            self.model.body_pos[self.joints.body[slot]] = parked_position(int(slot), self.layout)

    def _restore(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        """A slot takes over a cell: its held direction, its spin decayed since it was left, its PID state, faults."""
        j, m = self.joints, self.model
        x, y = self.layout.centers[cells].T
        m.body_pos[j.body[slots]] = np.column_stack([x, y, np.full(len(cells), self.mount_height)])
        j.restore(m, data, slots, self.state[cells], t - self.released_at[cells], self.spin_decay[cells])
        j.set_faults(m, slots, self._dead[cells], self._seized[cells], self._stuck[cells])
