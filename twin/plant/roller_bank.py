"""Which MuJoCo body simulates each grid cell: one body per cell (`FullGrid`), or a pool (`PooledGrid`).

The contact plant asks the bank for the bodies of the cells it drives and reads back their
angles and spins; with the pool, it first tells the bank which cells need a roller this step.
A cell without a roller keeps its state: the steering angle it holds, its spin decaying to rest
(free-wheeling dead rollers slowly, healthy ones within milliseconds) and its PID's internal state.
"""

from __future__ import annotations

import mujoco
import numpy as np

from twin.conveyor.faults import RollerFaults
from twin.conveyor.layout import GridLayout
from twin.conveyor.mjcf import BRAKE, actuator_rows, parked_position, slot_name
from twin.conveyor.pool import PoolExhausted, RollerPool
from twin.plant.mjstate import RollerJoints
from twin.scenario.schema import ConveyorConfig


class FullGrid:
    """rollers = all: the body of cell c is roller c, for ever."""

    def __init__(self, model: mujoco.MjModel, cfg: ConveyorConfig) -> None:
        self.joints = RollerJoints.of_grid(model, cfg.rows, cfg.cols)
        self.size = len(self.joints.names)

    def bodies(self, cells: np.ndarray) -> np.ndarray:
        return cells

    def cell_angles(self, data: mujoco.MjData) -> np.ndarray:
        """The steering angle of every cell [rad]."""
        return self.joints.angles(data)

    def place(self, data: mujoco.MjData, needed: np.ndarray, t: float) -> str | None:
        """Nothing to place: every cell has its roller."""
        return None

    def missing(self, cells: np.ndarray) -> np.ndarray:
        return np.zeros(0, dtype=int)

    @property
    def in_use(self) -> int:
        return self.size


class PooledGrid:
    """rollers = pool: `size` roller bodies placed (model.body_pos) at the cells that need one."""

    def __init__(
        self, model: mujoco.MjModel, cfg: ConveyorConfig, layout: GridLayout, faults: RollerFaults, size: int
    ) -> None:
        self.model, self.layout, self.size = model, layout, size
        self.joints = RollerJoints(model, [slot_name(i) for i in range(size)])
        self.pool = RollerPool(size, len(layout.centers))
        self.in_use_max = 0
        n = len(layout.centers)
        stuck = ~np.isnan(faults.stuck_angle)
        # each cell's state while it has no roller (the angle it holds, its spin, its PID state)
        self.angle = np.where(stuck, faults.stuck_angle, 0.0)
        self.spin_angle = np.zeros(n)
        self.spin = np.zeros(n)
        self.act = np.zeros((n, self.joints.steer_actnum))
        self.released_at = np.zeros(n)
        # a cell's faults become its roller's: no motor torque, braked joints
        self._dead, self._stuck = faults.dead, stuck
        self._seized = faults.dead & (faults.dead_mode == "stuck")
        self._cfg = cfg
        self._rows = actuator_rows(cfg)
        dof = model.dof_armature[self.joints.spin_dof[0]] if size else 0.0
        inertia = 0.5 * cfg.roller_mass * cfg.roller_radius**2 + dof
        friction = np.where(self._seized, BRAKE, cfg.damping) + np.where(self._dead, 0.0, cfg.spin_kv)
        self.spin_decay = inertia / friction  # time constant [s] of an idle cell's spin
        for slot in range(size):
            model.body_pos[self.joints.steer_body[slot]] = parked_position(slot, layout)

    @property
    def in_use(self) -> int:
        return int(np.count_nonzero(self.pool.cell_of >= 0))

    def bodies(self, cells: np.ndarray) -> np.ndarray:
        return self.pool.slots(cells)

    def missing(self, cells: np.ndarray) -> np.ndarray:
        """Those of `cells` that have no roller now."""
        return np.asarray(cells)[self.pool.slot_of[cells] < 0]

    def cell_angles(self, data: mujoco.MjData) -> np.ndarray:
        """The steering angle of every cell [rad]: live where a roller stands, held elsewhere."""
        angles = self.angle.copy()
        busy = self.pool.cell_of >= 0
        angles[self.pool.cell_of[busy]] = self.joints.angles(data, np.flatnonzero(busy))
        return angles

    def place(self, data: mujoco.MjData, needed: np.ndarray, t: float) -> str | None:
        """Put a roller at every cell of `needed` (moving only rollers nothing touches); why not, if it cannot."""
        try:
            placement = self.pool.place(needed)
        except PoolExhausted as exc:
            return f"roller pool exhausted: {exc}; set conveyor.pool_size higher"
        if len(placement.released):
            touching = np.isin(data.contact.geom[: data.ncon], self.joints.geom[placement.released]).any()
            if touching:
                return "a pooled roller was to be moved while a parcel touched it (the guard band is too small)"
            self._save(data, placement.released, placement.released_cells, t)
        if len(placement.arrived):
            self._restore(data, placement.arrived, placement.arrived_cells, t)
        self.in_use_max = max(self.in_use_max, self.in_use)
        return None

    def _save(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        j = self.joints
        self.angle[cells] = data.qpos[j.steer_qpos[slots]]
        self.spin_angle[cells] = data.qpos[j.spin_qpos[slots]]
        self.spin[cells] = data.qvel[j.spin_dof[slots]]
        self.act[cells] = data.act[j.steer_act[slots]]
        self.released_at[cells] = t
        for slot in slots:
            self.model.body_pos[j.steer_body[slot]] = parked_position(int(slot), self.layout)
        data.qvel[j.steer_dof[slots]] = data.qvel[j.spin_dof[slots]] = 0.0
        data.ctrl[j.steer_ctrl[slots]] = data.ctrl[j.spin_ctrl[slots]] = 0.0

    def _restore(self, data: mujoco.MjData, slots: np.ndarray, cells: np.ndarray, t: float) -> None:
        """A slot takes over a cell: its held angle, its spin decayed since it was left, its PID state, its faults."""
        j, m, cfg = self.joints, self.model, self._cfg
        x, y = self.layout.centers[cells].T
        m.body_pos[j.steer_body[slots]] = np.column_stack([x, y, np.full(len(cells), cfg.roller_radius)])
        tau = self.spin_decay[cells]
        idle = t - self.released_at[cells]
        fade = np.exp(-idle / tau)
        data.qpos[j.steer_qpos[slots]] = self.angle[cells]
        data.qpos[j.spin_qpos[slots]] = self.spin_angle[cells] + self.spin[cells] * tau * (1.0 - fade)
        data.qvel[j.steer_dof[slots]] = -0.0  # -0.0 wakes a parked roller that fell asleep
        data.qvel[j.spin_dof[slots]] = self.spin[cells] * fade
        data.act[j.steer_act[slots]] = self.act[cells]
        data.ctrl[j.steer_ctrl[slots]] = self.angle[cells]  # an idle cell holds its angle
        data.ctrl[j.spin_ctrl[slots]] = 0.0
        rows, dead, stuck = self._rows, self._dead[cells].astype(int), self._stuck[cells].astype(int)
        m.actuator_gainprm[j.spin_actuator[slots]] = rows.spin_gain[dead]
        m.actuator_biasprm[j.spin_actuator[slots]] = rows.spin_bias[dead]
        m.actuator_gainprm[j.steer_actuator[slots]] = rows.steer_gain[stuck]
        m.actuator_biasprm[j.steer_actuator[slots]] = rows.steer_bias[stuck]
        m.dof_damping[j.spin_dof[slots]] = np.where(self._seized[cells], BRAKE, cfg.damping)
        m.dof_damping[j.steer_dof[slots]] = np.where(self._stuck[cells], BRAKE, cfg.damping)
