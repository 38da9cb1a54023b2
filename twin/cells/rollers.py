"""The run-time joints of cells built as rollers on hinges: a spin hinge, and a steering hinge where the cell steers.

A roller cell named `c` has a root body (`c_steer` when it steers, else the roller `c_roll`), a spin joint and
actuator `c_spin` and, when it steers, a steering joint and actuator `c_steer`, whose PID state
lives in `data.act`; an omni-wheel's root carries a free hinge `c_free` about its drive direction
(its passive rollers), whose angle is put back to 0 after every physics step (see `advance`).
`RollerJoints` reads and drives them by index; the roller pool saves a cell's state when its body
leaves and restores it (and the cell's faults) when a body arrives. A roller
that only spins holds the direction it was placed at: its body is turned, not a joint.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.cells.base import CellBuild

if TYPE_CHECKING:
    from twin.cells.base import CellKind


@dataclass(frozen=True)
class FaultRows:
    """A healthy and a faulty cell's actuator and joint parameters (index 0, 1), as the kind builds them.

    A pooled body takes the rows of its cell's faults, so it behaves exactly as that cell's own
    body would (clamping the force instead would leave the PID's damping in the implicit integrator).
    """

    spin_gain: np.ndarray  # (2, p) gainprm
    spin_bias: np.ndarray
    spin_damping: np.ndarray  # (2,) healthy, seized
    steer_gain: np.ndarray | None  # None: the cell does not steer
    steer_bias: np.ndarray | None
    steer_damping: np.ndarray | None  # (2,) healthy, stuck

    @classmethod
    def of(cls, kind: CellKind, *, steers: bool) -> FaultRows:
        """Compile one healthy and one dead, seized, stuck cell of `kind` and read their rows."""
        spec = mujoco.MjSpec()
        row = mujoco.MjSpec()
        kind.add_cell(row, CellBuild("h", (0.0, 0.0, 0.0)), sleep=False)
        kind.add_cell(row, CellBuild("f", (1.0, 0.0, 0.0), dead=True, seized=True, stuck=True), sleep=False)
        spec.attach(row, frame=spec.worldbody.add_frame(), prefix="t")
        m = spec.compile()

        def read(joint: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            act = [m.actuator(f"t{n}_{joint}").id for n in ("h", "f")]
            dof = [m.jnt_dofadr[m.joint(f"t{n}_{joint}").id] for n in ("h", "f")]
            return m.actuator_gainprm[act].copy(), m.actuator_biasprm[act].copy(), m.dof_damping[dof].copy()

        steer = read("steer") if steers else (None, None, None)
        return cls(*read("spin"), *steer)


class RollerJoints:
    """Spin (and steering) joints and actuators of the roller bodies `names` (cells, or pool slots), by index."""

    def __init__(
        self,
        model: mujoco.MjModel,
        names: list[str],
        *,
        rows: FaultRows,
        spin_inertia: float,
        spin_kv: float,
        steers: bool = True,
        passive_decay: float | None = None,
    ) -> None:
        """`rows` the kind's fault rows, `spin_inertia` a roller's about its axle [kg m²], `spin_kv` its speed loop.

        `passive_decay` [s]: the cells have a free hinge `<name>_free` whose spin comes to rest with this time
        constant while pooled (an omni-wheel's passive rollers); None: they have none.
        """
        self.names, self.rows, self.steers = names, rows, steers
        self.passive_decay = passive_decay
        spin = np.array([model.joint(f"{nm}_spin").id for nm in names], dtype=int)
        self.spin_qpos, self.spin_dof = model.jnt_qposadr[spin], model.jnt_dofadr[spin]
        self.spin_actuator = np.array([model.actuator(f"{nm}_spin").id for nm in names], dtype=int)
        # with multi-input actuators nu != nactuator: controls are addressed through actuator_ctrladr
        self.spin_ctrl = model.actuator_ctrladr[self.spin_actuator]
        root = "steer" if self.steers else "roll"
        self.body = np.array([model.body(f"{nm}_{root}").id for nm in names], dtype=int)
        # a roller that only spins drives along the direction its body is turned to about z
        quat = model.body_quat[self.body]
        self.direction = None if steers else 2.0 * np.arctan2(quat[:, 3], quat[:, 0])
        self.geom = np.array([model.geom(nm).id for nm in names], dtype=int)
        self._inertia = spin_inertia + (model.dof_armature[self.spin_dof[0]] if len(names) else 0.0)
        self._spin_kv = spin_kv
        self.steer_actnum = 0
        if self.steers:
            steer = np.array([model.joint(f"{nm}_steer").id for nm in names], dtype=int)
            self.steer_qpos, self.steer_dof = model.jnt_qposadr[steer], model.jnt_dofadr[steer]
            self.steer_actuator = np.array([model.actuator(f"{nm}_steer").id for nm in names], dtype=int)
            self.steer_ctrl = model.actuator_ctrladr[self.steer_actuator]
            # the steering PID's own state (integrator, slew-limited setpoint) lives in data.act
            self.steer_actnum = int(model.actuator_actnum[self.steer_actuator[0]]) if len(names) else 0
            self.steer_act = model.actuator_actadr[self.steer_actuator][:, None] + np.arange(self.steer_actnum)
        self.passive_dof = self.passive_qpos = np.zeros(0, dtype=int)
        if passive_decay is not None:
            free = np.array([model.joint(f"{nm}_free").id for nm in names], dtype=int)
            self.passive_qpos, self.passive_dof = model.jnt_qposadr[free], model.jnt_dofadr[free]
        # held direction, spin angle, spin rate, steering PID state, passive rollers' rate
        self.state_size = 3 + self.steer_actnum + (passive_decay is not None)

    def advance(self, model: mujoco.MjModel, data: mujoco.MjData, nstep: int) -> None:
        """`nstep` physics steps; the free hinges' angles go back to 0 after each.

        The driven hinge is the free hinge's child, so a free angle α tilts the axle and scales the
        drive by cos α; a smooth sphere looks the same at any α, so zeroing it changes no contact and
        keeps the axle level (within one step's roll, v·dt/r).
        """
        if not len(self.passive_qpos):
            mujoco.mj_step(model, data, nstep=nstep)
            return
        for _ in range(nstep):
            mujoco.mj_step(model, data)
            data.qpos[self.passive_qpos] = 0.0

    def angles(self, data: mujoco.MjData, bodies: np.ndarray | slice = slice(None)) -> np.ndarray:
        """Achieved drive directions [rad] of `bodies`."""
        if self.steers:
            return data.qpos[self.steer_qpos[bodies]]
        assert self.direction is not None  # a roller that only spins has one
        return self.direction[bodies]

    def spins(self, data: mujoco.MjData, bodies: np.ndarray) -> np.ndarray:
        """Achieved spin rates [rad/s] of `bodies`."""
        return data.qvel[self.spin_dof[bodies]]

    def drive(self, data: mujoco.MjData, bodies: np.ndarray, angle: np.ndarray, spin: np.ndarray) -> None:
        """Set the setpoints of `bodies` and wake the ones asleep (-0.0 wakes a tree and changes nothing else)."""
        dofs = [self.spin_dof[bodies]]
        if self.steers:
            data.ctrl[self.steer_ctrl[bodies]] = angle
            dofs.insert(0, self.steer_dof[bodies])
        data.ctrl[self.spin_ctrl[bodies]] = spin
        for dof in dofs:
            still = dof[data.qvel[dof] == 0.0]
            data.qvel[still] = -0.0

    def hold(self, data: mujoco.MjData, bodies: np.ndarray) -> None:
        """Stop the spin of `bodies` and hold their current steering angle."""
        data.ctrl[self.spin_ctrl[bodies]] = 0.0
        if self.steers:
            data.ctrl[self.steer_ctrl[bodies]] = data.qpos[self.steer_qpos[bodies]]

    def set_angles(self, data: mujoco.MjData, bodies: np.ndarray, angles: np.ndarray) -> None:
        """Turn the steering of `bodies` to `angles` [rad] (a roller that only spins keeps its direction)."""
        if self.steers:
            data.qpos[self.steer_qpos[bodies]] = angles

    def rest_state(self, held: np.ndarray) -> np.ndarray:
        """(n, state_size) n idle cells holding directions `held` (n,) [rad], at rest."""
        state = np.zeros((len(held), self.state_size))
        state[:, 0] = held
        return state

    def idle_decay(self, dead: np.ndarray, seized: np.ndarray) -> np.ndarray:
        """(n,) time constant [s] of an idle cell's spin: its inertia over its bearing and motor damping."""
        damping = np.where(seized, self.rows.spin_damping[1], self.rows.spin_damping[0])
        return self._inertia / (damping + np.where(dead, 0.0, self._spin_kv))

    def save(self, data: mujoco.MjData, bodies: np.ndarray) -> np.ndarray:
        """(b, state_size) the state of `bodies` leaving their cells; their velocities and controls go to 0."""
        state = np.empty((len(bodies), self.state_size))
        state[:, 0] = self.angles(data, bodies)
        state[:, 1] = data.qpos[self.spin_qpos[bodies]]
        state[:, 2] = data.qvel[self.spin_dof[bodies]]
        if self.steers:
            state[:, 3 : 3 + self.steer_actnum] = data.act[self.steer_act[bodies]]
            data.qvel[self.steer_dof[bodies]] = 0.0
            data.ctrl[self.steer_ctrl[bodies]] = 0.0
        if len(self.passive_dof):
            state[:, -1] = data.qvel[self.passive_dof[bodies]]
            data.qvel[self.passive_dof[bodies]] = 0.0
        data.qvel[self.spin_dof[bodies]] = 0.0
        data.ctrl[self.spin_ctrl[bodies]] = 0.0
        return state

    def restore(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        bodies: np.ndarray,
        state: np.ndarray,
        idle: np.ndarray,
        decay: np.ndarray,
    ) -> None:
        """Give `bodies` their cells' `state` after `idle` (b,) [s] without a body, the spin decaying by `decay` [s]."""
        angle, spin = state[:, 0], state[:, 2]
        fade = np.exp(-idle / decay)
        data.qpos[self.spin_qpos[bodies]] = state[:, 1] + spin * decay * (1.0 - fade)
        data.qvel[self.spin_dof[bodies]] = spin * fade
        data.ctrl[self.spin_ctrl[bodies]] = 0.0
        if len(self.passive_dof):
            assert self.passive_decay is not None  # the cells have free hinges
            data.qpos[self.passive_qpos[bodies]] = 0.0
            data.qvel[self.passive_dof[bodies]] = state[:, -1] * np.exp(-idle / self.passive_decay)
        if self.steers:
            data.qpos[self.steer_qpos[bodies]] = angle
            data.qvel[self.steer_dof[bodies]] = -0.0  # -0.0 wakes a parked roller that fell asleep
            data.act[self.steer_act[bodies]] = state[:, 3 : 3 + self.steer_actnum]
            data.ctrl[self.steer_ctrl[bodies]] = angle  # an idle cell holds its angle
        else:
            assert self.direction is not None  # a roller that only spins has one
            self.direction[bodies] = angle
            model.body_quat[self.body[bodies]] = np.column_stack(
                [np.cos(0.5 * angle), np.zeros(len(angle)), np.zeros(len(angle)), np.sin(0.5 * angle)]
            )
            rate = data.qvel[self.spin_dof[bodies]]
            data.qvel[self.spin_dof[bodies]] = np.where(rate == 0.0, -0.0, rate)  # -0.0 wakes it

    def set_faults(
        self, model: mujoco.MjModel, bodies: np.ndarray, dead: np.ndarray, seized: np.ndarray, stuck: np.ndarray
    ) -> None:
        """Give `bodies` the faults (b,) of their cells: no drive torque, a braked spin or steering."""
        rows, dead, stuck = self.rows, dead.astype(int), stuck.astype(int)
        model.actuator_gainprm[self.spin_actuator[bodies]] = rows.spin_gain[dead]
        model.actuator_biasprm[self.spin_actuator[bodies]] = rows.spin_bias[dead]
        model.dof_damping[self.spin_dof[bodies]] = rows.spin_damping[seized.astype(int)]
        if self.steers:
            # the kind compiled its steering rows (FaultRows.of(steers=True))
            assert rows.steer_gain is not None and rows.steer_bias is not None and rows.steer_damping is not None
            model.actuator_gainprm[self.steer_actuator[bodies]] = rows.steer_gain[stuck]
            model.actuator_biasprm[self.steer_actuator[bodies]] = rows.steer_bias[stuck]
            model.dof_damping[self.steer_dof[bodies]] = rows.steer_damping[stuck]
