"""The conveyor as a generated MuJoCo model, built with MjSpec.

Each grid cell is a steerable roller: a body on a steering hinge about z carrying a roller on a
spin hinge about its own axis (local y). At steer angle φ and spin rate s the top of the roller
moves at s·r along (cos φ, sin φ). Both joints are driven by MuJoCo's native `pid` actuators, so
the setpoint tracking runs inside `mj_step`:

- steering: input `pos` (angle setpoint) with kp, kv (damping), ki with anti-windup `imax`, and a
  setpoint slew limit `slewmax`;
- spin: input `vel` only (kp = 0; MuJoCo's kp defaults to 1), force kv·(s_set − s). Integral action
  would need the `pos` input, i.e. an angle setpoint integrated every physics step, which is what
  the speed loop avoids: a rolling parcel loads the roller only while it accelerates.

Physics choices (checked in tests against the analytic motion of a box on a uniform field):
dt = 2 ms, implicitfast (the PID damping terms are integrated implicitly), Newton solver,
elliptic friction cones, condim 3, friction 1.0. Collisions are explicit parcel–roller pairs
only (roller geoms have contype = conaffinity = 0), so there is no broad phase over the grid,
and idle rollers are allowed to sleep. Rows are built in small specs and attached, since
`add_body` slows down as one spec grows.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from twin.conveyor.faults import RollerFaults, roller_faults
from twin.conveyor.parcels import ParcelShape, parcel_shape
from twin.scenario import ConveyorConfig, Scenario

ROLLER_RGBA = (0.55, 0.57, 0.6, 1.0)
PARCEL_RGBA = ((0.78, 0.6, 0.38, 1.0), (0.35, 0.55, 0.8, 1.0), (0.5, 0.75, 0.45, 1.0), (0.8, 0.45, 0.45, 1.0))
_BRAKE = 1e3  # joint damping of a seized joint [N m s/rad]: a parcel's friction barely moves it
_QUAT_Z_TO_Y = (np.sqrt(0.5), -np.sqrt(0.5), 0.0, 0.0)  # rotates a capsule's z axis onto y


@dataclass(frozen=True)
class GridLayout:
    """Where the rollers are: cell centres (n, 2) [m], row-major, surface centred on the origin."""

    rows: int
    cols: int
    pitch: float
    centers: np.ndarray

    @classmethod
    def of(cls, cfg: ConveyorConfig) -> GridLayout:
        xs = (np.arange(cfg.cols) - 0.5 * (cfg.cols - 1)) * cfg.pitch
        ys = (np.arange(cfg.rows) - 0.5 * (cfg.rows - 1)) * cfg.pitch
        gx, gy = np.meshgrid(xs, ys)
        return cls(cfg.rows, cfg.cols, cfg.pitch, np.column_stack([gx.ravel(), gy.ravel()]))

    @property
    def half_extent(self) -> np.ndarray:
        """Half width and half height of the surface covered by cells [m]."""
        return 0.5 * self.pitch * np.array([self.cols, self.rows])

    def cells_near(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Indices of the cells whose centres lie in the axis-aligned box [lo, hi] (no scan of the grid)."""
        c0, r0 = np.floor((lo + self.half_extent) / self.pitch - 0.5).astype(int)
        c1, r1 = np.ceil((hi + self.half_extent) / self.pitch - 0.5).astype(int)
        c0, c1 = max(c0, 0), min(c1, self.cols - 1)
        r0, r1 = max(r0, 0), min(r1, self.rows - 1)
        if c0 > c1 or r0 > r1:
            return np.zeros(0, dtype=int)
        rr, cc = np.meshgrid(np.arange(r0, r1 + 1), np.arange(c0, c1 + 1), indexing="ij")
        return (rr * self.cols + cc).ravel()


def roller_name(row: int, col: int) -> str:
    return f"r{row}c{col}"


def _row_spec(cfg: ConveyorConfig, row: int, layout: GridLayout, faults: RollerFaults) -> mujoco.MjSpec:
    """One row of rollers with their joints and actuators, to be attached to the main spec."""
    spec = mujoco.MjSpec()
    r, half_len = cfg.roller_radius, 0.5 * cfg.roller_length
    geom_type = mujoco.mjtGeom.mjGEOM_CAPSULE if cfg.roller_shape == "capsule" else mujoco.mjtGeom.mjGEOM_CYLINDER
    # a capsule's length includes its caps: keep the overall length equal to roller_length
    size = [r, max(half_len - r, 1e-4), 0.0] if cfg.roller_shape == "capsule" else [r, half_len, 0.0]
    m = cfg.roller_mass
    i_axis = 0.5 * m * r**2
    i_cross = m * (3 * r**2 + cfg.roller_length**2) / 12
    for col in range(cfg.cols):
        name = f"c{col}"  # attached with prefix r{row}: the full name is roller_name(row, col)
        cell = row * cfg.cols + col
        x, y = layout.centers[cell]
        # a dead roller's spin motor gives no torque, and a stuck one is braked; stuck steering is braked
        dead, stuck_steer = bool(faults.dead[cell]), not np.isnan(faults.stuck_angle[cell])
        spin_damping = _BRAKE if dead and faults.dead_mode == "stuck" else cfg.damping
        steer = spec.worldbody.add_body(name=f"{name}_steer", pos=[x, y, r])
        if cfg.sleep:
            steer.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        steer.explicitinertial = True
        steer.mass, steer.ipos, steer.inertia = 0.05 * m, [0, 0, 0], [1e-5, 1e-5, 1e-5]
        steer.add_joint(
            name=f"{name}_steer",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 0, 1],
            armature=cfg.armature,
            damping=_BRAKE if stuck_steer else cfg.damping,
        )
        roll = steer.add_body(name=f"{name}_roll")
        roll.explicitinertial = True
        roll.mass, roll.ipos, roll.inertia = m, [0, 0, 0], [i_cross, i_axis, i_cross]
        roll.add_joint(
            name=f"{name}_spin",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 1, 0],
            armature=cfg.armature,
            damping=spin_damping,
        )
        roll.add_geom(
            name=name,
            type=geom_type,
            size=size,
            quat=list(_QUAT_Z_TO_Y),
            contype=0,
            conaffinity=0,
            friction=[cfg.friction, 0.005, 0.0001],
            rgba=list(ROLLER_RGBA),
            mass=0.0,
        )
        steer_act = spec.add_actuator(name=f"{name}_steer", target=f"{name}_steer", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        steer_act.set_to_pid(
            kp=0.0 if stuck_steer else cfg.steer_kp,
            kv=0.0 if stuck_steer else cfg.steer_kv,
            ki=0.0 if stuck_steer else cfg.steer_ki,
            imax=cfg.steer_imax,
            slewmax=cfg.steer_slewmax,
            ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_POS),
        )
        steer_act.forcelimited, steer_act.forcerange = True, [-cfg.steer_torque, cfg.steer_torque]
        spin_act = spec.add_actuator(name=f"{name}_spin", target=f"{name}_spin", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        spin_act.set_to_pid(kp=0.0, kv=0.0 if dead else cfg.spin_kv, ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_VEL))
        spin_act.forcelimited, spin_act.forcerange = True, [-cfg.spin_torque, cfg.spin_torque]
    return spec


def _add_parcel(spec: mujoco.MjSpec, index: int, shape: ParcelShape, pose: np.ndarray, top: float) -> None:
    name = f"parcel{index}"
    body = spec.worldbody.add_body(
        name=name, pos=[pose[0], pose[1], top + shape.bottom], quat=[np.cos(pose[2] / 2), 0.0, 0.0, np.sin(pose[2] / 2)]
    )
    body.add_freejoint(name=name)
    body.explicitinertial = True
    body.mass, body.ipos = shape.mass, [0.0, 0.0, 0.0]
    body.fullinertia = [
        shape.inertia[0, 0],
        shape.inertia[1, 1],
        shape.inertia[2, 2],
        shape.inertia[0, 1],
        shape.inertia[0, 2],
        shape.inertia[1, 2],
    ]
    common = {
        "name": name,
        "contype": 0,
        "conaffinity": 0,
        "mass": 0.0,
        "rgba": list(PARCEL_RGBA[index % 4]),
        "friction": [shape.friction, 0.005, 0.0001],
    }
    if shape.vertices is None:
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=list(shape.half_size), **common)
    else:
        spec.add_mesh(
            name=f"{name}_mesh",
            uservert=shape.vertices.ravel().tolist(),
            userface=shape.faces.ravel().astype(int).tolist(),
        )
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"{name}_mesh", **common)


def build_spec(scenario: Scenario, start_poses: np.ndarray) -> tuple[mujoco.MjSpec, GridLayout, list[ParcelShape]]:
    """The conveyor and its parcels (placed at `start_poses` (N, 3)) as an MjSpec, plus the grid layout."""
    cfg = scenario.conveyor
    layout = GridLayout.of(cfg)
    faults = roller_faults(scenario)
    spec = mujoco.MjSpec()
    spec.modelname = f"conveyor_{cfg.rows}x{cfg.cols}"
    opt = spec.option
    opt.timestep = cfg.timestep
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    if cfg.sleep:
        opt.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    half = layout.half_extent
    spec.worldbody.add_geom(
        name="surface",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[half[0], half[1], 0.002],
        pos=[0, 0, -0.002],
        contype=0,
        conaffinity=0,
        rgba=[0.2, 0.22, 0.25, 1.0],
    )
    spec.worldbody.add_light(
        name="sun", pos=[0, 0, 3.0], dir=[0, 0, -1], type=int(mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    )
    for row in range(cfg.rows):
        frame = spec.worldbody.add_frame()
        spec.attach(_row_spec(cfg, row, layout, faults), frame=frame, prefix=f"r{row}")
    where = "parcels" if scenario.parcels else "parcel"
    shapes = []
    for j, parcel in enumerate(scenario.parcel_list):
        label = f"{where}[{j}]" if scenario.parcels else where
        shape = parcel_shape(parcel, Path(scenario.base_dir), label)
        shapes.append(shape)
        _add_parcel(spec, j, shape, start_poses[j], 2.0 * cfg.roller_radius)
    for j in range(len(shapes)):
        for cell in range(len(layout.centers)):
            row, col = divmod(cell, cfg.cols)
            spec.add_pair(
                geomname1=f"parcel{j}",
                geomname2=roller_name(row, col),
                condim=3,
                friction=[min(cfg.friction, shapes[j].friction)] * 2 + [0.005, 0.0001, 0.0001],
            )
        for k in range(j):
            spec.add_pair(
                geomname1=f"parcel{k}",
                geomname2=f"parcel{j}",
                condim=3,
                friction=[min(shapes[j].friction, shapes[k].friction)] * 2 + [0.005, 0.0001, 0.0001],
            )
    return spec, layout, shapes
