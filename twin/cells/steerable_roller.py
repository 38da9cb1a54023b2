"""The seed paper's cell: a steerable roller on a square grid (`conveyor.cell = "steerable_roller"`).

Each cell is a body on a steering hinge about z carrying a roller on a spin hinge about its own
axis (local y). At steer angle φ and spin rate s the top of the roller moves at s·r along
(cos φ, sin φ): it can drive any direction. Both joints are driven by MuJoCo's native `pid`
actuators, so the setpoint tracking runs inside `mj_step`:

- steering: input `pos` (angle setpoint) with kp, kv (damping), ki with anti-windup `imax`, and a
  setpoint slew limit `slewmax`;
- spin: input `vel` only (kp = 0; MuJoCo's kp defaults to 1), force kv·(s_set − s). Integral action
  would need the `pos` input, i.e. an angle setpoint integrated every physics step, which is what
  the speed loop avoids: a rolling parcel loads the roller only while it accelerates.

Its hardware keys are the conveyor table's roller keys (`roller_*`, `spin_*`, `steer_*`, `armature`,
`damping`, `friction`), which every scenario already names. MuJoCo is imported where a model is
built or read, not with the module: `prepare()` makes the kind, and a headless run chooses its GL
backend before MuJoCo loads.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import numpy as np

from twin.cells.base import CellBuild, CellDrawing, Drives, Layout
from twin.conveyor.layout import GridLayout
from twin.palette import ROLLER

if TYPE_CHECKING:
    import mujoco

    from twin.cells.rollers import FaultRows, RollerJoints
    from twin.scenario.schema import ConveyorConfig

BRAKE = 1e3  # joint damping of a seized joint [N m s/rad]: a parcel's friction barely moves it
_QUAT_Z_TO_Y = (np.sqrt(0.5), -np.sqrt(0.5), 0.0, 0.0)  # rotates a capsule's z axis onto y


def roller_size(cfg: ConveyorConfig) -> list[float]:
    """The roller geom's size: a capsule's length includes its caps, kept equal to roller_length."""
    r, half_len = cfg.roller_radius, 0.5 * cfg.roller_length
    return [r, max(half_len - r, 1e-4), 0.0] if cfg.roller_shape == "capsule" else [r, half_len, 0.0]


def add_hinge(
    body: mujoco.MjsBody, name: str, axis: tuple[int, int, int], cfg: ConveyorConfig, *, braked: bool
) -> None:
    """A motor's hinge on `body`: the reflected motor inertia and the bearing's damping (`braked`: a fault holds it)."""
    import mujoco

    body.add_joint(
        name=name,
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=list(axis),
        armature=cfg.armature,
        damping=BRAKE if braked else cfg.damping,
    )


def add_roller(cfg: ConveyorConfig, body: mujoco.MjsBody, cell: CellBuild) -> mujoco.MjsBody:
    """The spinning roller under `body`: its body (returned), spin joint and contact geom."""
    import mujoco

    name, m, r = cell.name, cfg.roller_mass, cfg.roller_radius
    geom_type = mujoco.mjtGeom.mjGEOM_CAPSULE if cfg.roller_shape == "capsule" else mujoco.mjtGeom.mjGEOM_CYLINDER
    roll = body.add_body(name=f"{name}_roll")
    roll.explicitinertial = True
    roll.mass, roll.ipos = m, [0, 0, 0]
    roll.inertia = [
        m * (3 * r**2 + cfg.roller_length**2) / 12,
        0.5 * m * r**2,
        m * (3 * r**2 + cfg.roller_length**2) / 12,
    ]
    add_hinge(roll, f"{name}_spin", (0, 1, 0), cfg, braked=cell.seized)
    roll.add_geom(
        name=name,
        type=geom_type,
        size=roller_size(cfg),
        quat=list(_QUAT_Z_TO_Y),
        contype=0,
        conaffinity=0,
        friction=[cfg.friction, 0.005, 0.0001],
        rgba=[*ROLLER, 1.0],
        mass=0.0,
    )
    return roll


def add_spin_actuator(spec: mujoco.MjSpec, cfg: ConveyorConfig, cell: CellBuild) -> None:
    """A velocity loop on the spin joint (a dead roller's motor gives no torque)."""
    import mujoco

    spin_act = spec.add_actuator(
        name=f"{cell.name}_spin", target=f"{cell.name}_spin", trntype=mujoco.mjtTrn.mjTRN_JOINT
    )
    spin_act.set_to_pid(kp=0.0, kv=0.0 if cell.dead else cfg.spin_kv, ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_VEL))
    spin_act.forcelimited, spin_act.forcerange = True, [-cfg.spin_torque, cfg.spin_torque]


def roller_drawing(cfg: ConveyorConfig, layout: Layout, angles: np.ndarray) -> CellDrawing:
    """Every cell's roller at its axis height, turned to `angles` (n,) [rad]."""
    size = roller_size(cfg)
    centers = np.column_stack([layout.centers, np.full(len(layout.centers), cfg.roller_radius)])
    return CellDrawing(centers, angles, cfg.roller_shape, float(size[0]), float(size[1]), 2.0 * cfg.roller_radius)


class SteerableRoller:
    """Steering plus spin at every cell of a rows × cols grid at `pitch`."""

    def __init__(self, cfg: ConveyorConfig) -> None:
        self.cfg = cfg
        self.mount_height = cfg.roller_radius
        self.top = 2.0 * cfg.roller_radius
        self.reach = float(np.hypot(0.5 * cfg.roller_length, cfg.roller_radius))
        self.top_half = 0.5 * cfg.roller_length  # the line it touches along, at any steering angle

    def layout(self) -> GridLayout:
        return GridLayout.of(self.cfg)

    def drives(self, layout: Layout) -> Drives:
        """Any direction at every cell."""
        return Drives(self.cfg.roller_radius, np.full(len(layout.centers), np.nan))

    def add_cell(self, spec: mujoco.MjSpec, cell: CellBuild, *, sleep: bool) -> None:
        """A steering body with its hinge and PID, the roller under it, its spin PID (a stuck one is braked)."""
        import mujoco

        cfg, name = self.cfg, cell.name
        steer = spec.worldbody.add_body(name=f"{name}_steer", pos=list(cell.pos))
        if sleep:
            steer.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        steer.explicitinertial = True
        steer.mass, steer.ipos, steer.inertia = 0.05 * cfg.roller_mass, [0, 0, 0], [1e-5, 1e-5, 1e-5]
        add_hinge(steer, f"{name}_steer", (0, 0, 1), cfg, braked=cell.stuck)
        add_roller(cfg, steer, cell)
        stuck = cell.stuck
        steer_act = spec.add_actuator(name=f"{name}_steer", target=f"{name}_steer", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        steer_act.set_to_pid(
            kp=0.0 if stuck else cfg.steer_kp,
            kv=0.0 if stuck else cfg.steer_kv,
            ki=0.0 if stuck else cfg.steer_ki,
            imax=cfg.steer_imax,
            slewmax=cfg.steer_slewmax,
            ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_POS),
        )
        steer_act.forcelimited, steer_act.forcerange = True, [-cfg.steer_torque, cfg.steer_torque]
        add_spin_actuator(spec, cfg, cell)

    @functools.cached_property
    def fault_rows(self) -> FaultRows:
        """A healthy and a faulty roller's parameters, compiled once per kind (every plant of a setup shares them)."""
        from twin.cells.rollers import FaultRows

        return FaultRows.of(self, steers=True)

    def joints(self, model: mujoco.MjModel, names: list[str]) -> RollerJoints:
        from twin.cells.rollers import RollerJoints

        cfg = self.cfg
        inertia = 0.5 * cfg.roller_mass * cfg.roller_radius**2
        return RollerJoints(model, names, rows=self.fault_rows, spin_inertia=inertia, spin_kv=cfg.spin_kv)

    def drawing(self, layout: Layout) -> CellDrawing:
        """Every roller across y at rest (steering angle 0)."""
        return roller_drawing(self.cfg, layout, np.zeros(len(layout.centers)))
