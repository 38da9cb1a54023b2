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

import copy
import hashlib
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.conveyor.faults import RollerFaults
from twin.conveyor.layout import GridLayout
from twin.conveyor.parcels import ParcelShape
from twin.palette import ROLLER, SURFACE, parcel_rgba
from twin.scenario.schema import ConveyorConfig

if TYPE_CHECKING:
    from twin.setup import Setup

BRAKE = 1e3  # joint damping of a seized joint [N m s/rad]: a parcel's friction barely moves it
_QUAT_Z_TO_Y = (np.sqrt(0.5), -np.sqrt(0.5), 0.0, 0.0)  # rotates a capsule's z axis onto y


def roller_name(row: int, col: int) -> str:
    """The name of the roller of cell (row, col) in the model (its bodies, joints and actuators add suffixes)."""
    return f"r{row}c{col}"


@dataclass(frozen=True)
class _Roller:
    """One roller to build: its name inside the attached row, position, and (full grid only) its faults."""

    name: str
    x: float
    y: float
    z: float
    dead: bool = False
    seized: bool = False  # a dead spin that brakes (dead_mode = stuck)
    stuck_steer: bool = False


def _row_spec(cfg: ConveyorConfig, rollers: list[_Roller], *, sleep: bool) -> mujoco.MjSpec:
    """A row of rollers with their joints and actuators, to be attached to the main spec."""
    spec = mujoco.MjSpec()
    r, half_len = cfg.roller_radius, 0.5 * cfg.roller_length
    geom_type = mujoco.mjtGeom.mjGEOM_CAPSULE if cfg.roller_shape == "capsule" else mujoco.mjtGeom.mjGEOM_CYLINDER
    # a capsule's length includes its caps: keep the overall length equal to roller_length
    size = [r, max(half_len - r, 1e-4), 0.0] if cfg.roller_shape == "capsule" else [r, half_len, 0.0]
    m = cfg.roller_mass
    i_axis = 0.5 * m * r**2
    i_cross = m * (3 * r**2 + cfg.roller_length**2) / 12
    for roller in rollers:
        name = roller.name
        # a dead roller's spin motor gives no torque, and a seized one is braked; stuck steering is braked
        steer = spec.worldbody.add_body(name=f"{name}_steer", pos=[roller.x, roller.y, roller.z])
        if sleep:
            steer.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        steer.explicitinertial = True
        steer.mass, steer.ipos, steer.inertia = 0.05 * m, [0, 0, 0], [1e-5, 1e-5, 1e-5]
        steer.add_joint(
            name=f"{name}_steer",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 0, 1],
            armature=cfg.armature,
            damping=BRAKE if roller.stuck_steer else cfg.damping,
        )
        roll = steer.add_body(name=f"{name}_roll")
        roll.explicitinertial = True
        roll.mass, roll.ipos, roll.inertia = m, [0, 0, 0], [i_cross, i_axis, i_cross]
        roll.add_joint(
            name=f"{name}_spin",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 1, 0],
            armature=cfg.armature,
            damping=BRAKE if roller.seized else cfg.damping,
        )
        roll.add_geom(
            name=name,
            type=geom_type,
            size=size,
            quat=list(_QUAT_Z_TO_Y),
            contype=0,
            conaffinity=0,
            friction=[cfg.friction, 0.005, 0.0001],
            rgba=[*ROLLER, 1.0],
            mass=0.0,
        )
        stuck = roller.stuck_steer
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
        spin_act = spec.add_actuator(name=f"{name}_spin", target=f"{name}_spin", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        kv = 0.0 if roller.dead else cfg.spin_kv
        spin_act.set_to_pid(kp=0.0, kv=kv, ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_VEL))
        spin_act.forcelimited, spin_act.forcerange = True, [-cfg.spin_torque, cfg.spin_torque]
    return spec


def _grid_rows(cfg: ConveyorConfig, layout: GridLayout, faults: RollerFaults) -> list[tuple[str, list[_Roller]]]:
    """Every cell of the grid, a row at a time (prefix r{row}, names c{col}): the full-grid model."""
    rows = []
    for row in range(cfg.rows):
        rollers = []
        for col in range(cfg.cols):
            cell = row * cfg.cols + col
            x, y = layout.centers[cell]
            dead = bool(faults.dead[cell])
            rollers.append(
                _Roller(
                    f"c{col}",
                    float(x),
                    float(y),
                    cfg.roller_radius,
                    dead=dead,
                    seized=dead and faults.dead_mode == "stuck",
                    stuck_steer=not np.isnan(faults.stuck_angle[cell]),
                )
            )
        rows.append((f"r{row}", rollers))
    return rows


def parked_position(slot: int, layout: GridLayout) -> tuple[float, float, float]:
    """Where a pooled roller waits while it stands at no cell: in a row well below the surface."""
    return float(layout.half_extent[0] + 1.0 + 0.1 * slot), 0.0, -5.0


_SLOT_CHUNK = 64  # slots per attached spec: add_body slows down as one spec grows


def _pool_rows(cfg: ConveyorConfig, layout: GridLayout, size: int) -> list[tuple[str, list[_Roller]]]:
    """`size` healthy slots, parked, named by `slot_name`; the plant places them and applies cell faults."""
    return [
        (
            f"p{a // _SLOT_CHUNK}s",
            [_Roller(str(i), *parked_position(i, layout)) for i in range(a, min(a + _SLOT_CHUNK, size))],
        )
        for a in range(0, size, _SLOT_CHUNK)
    ]


@dataclass(frozen=True)
class ActuatorRows:
    """gainprm and biasprm rows of a roller's steering and spin actuators, healthy and faulty (index 0, 1)."""

    steer_gain: np.ndarray  # (2, n)
    steer_bias: np.ndarray
    spin_gain: np.ndarray
    spin_bias: np.ndarray


def actuator_rows(cfg: ConveyorConfig) -> ActuatorRows:
    """The actuator parameters a full-grid model gives a healthy and a dead, stuck-steering roller.

    A pooled roller takes the rows of its cell's faults, so it behaves exactly as that cell's own
    body would (clamping the force instead would leave the PID's damping in the implicit integrator).
    """
    spec = mujoco.MjSpec()
    rollers = [_Roller("h", 0.0, 0.0, 0.0), _Roller("f", 1.0, 0.0, 0.0, dead=True, stuck_steer=True)]
    spec.attach(_row_spec(cfg, rollers, sleep=False), frame=spec.worldbody.add_frame(), prefix="t")
    m = spec.compile()
    steer = [m.actuator(f"t{n}_steer").id for n in ("h", "f")]
    spin = [m.actuator(f"t{n}_spin").id for n in ("h", "f")]
    return ActuatorRows(
        m.actuator_gainprm[steer].copy(),
        m.actuator_biasprm[steer].copy(),
        m.actuator_gainprm[spin].copy(),
        m.actuator_biasprm[spin].copy(),
    )


def slot_name(slot: int) -> str:
    """The name of pooled roller `slot`, p<chunk>s<slot> (its bodies, joints and actuators add suffixes)."""
    return f"p{slot // _SLOT_CHUNK}s{slot}"


PARK_Z = -3.0  # height at which a flow's parked parcel slots float, held by gravity compensation [m]
OUTFEED_WIDTH = 1.0  # [m]


def _add_parcel(
    spec: mujoco.MjSpec, index: int, shape: ParcelShape, pose: np.ndarray, top: float, *, parked: bool = False
) -> None:
    name = f"parcel{index}"
    z = PARK_Z if parked else top + shape.bottom
    body = spec.worldbody.add_body(
        name=name, pos=[pose[0], pose[1], z], quat=[np.cos(pose[2] / 2), 0.0, 0.0, np.sin(pose[2] / 2)]
    )
    if parked:
        body.gravcomp = 1.0  # compiled in, so the plant can switch it off for a slot it places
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
        "rgba": parcel_rgba(index),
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


def build_spec(setup: Setup, start_poses: np.ndarray | None = None, *, pool: int = 0) -> mujoco.MjSpec:
    """The conveyor and its parcels (placed at `start_poses` (N, 3), default their references' first poses).

    With `pool` > 0 the model holds that many roller slots, parked, instead of one roller per cell
    (conveyor.rollers = "pool"); the plant places them under the parcels.
    """
    cfg = setup.scenario.conveyor
    layout, faults, shapes = setup.layout, setup.faults, setup.shapes
    start_poses = setup.start_poses if start_poses is None else start_poses
    sleep = cfg.sleep  # pooled bodies sleep too: parked ones cost next to nothing, placed ones are woken
    spec = mujoco.MjSpec()
    spec.modelname = f"conveyor_{cfg.rows}x{cfg.cols}" + (f"_pool{pool}" if pool else "_all")
    opt = spec.option
    opt.timestep = cfg.timestep
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    if sleep:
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
        rgba=[*SURFACE, 1.0],
    )
    spec.worldbody.add_light(
        name="sun", pos=[0, 0, 3.0], dir=[0, 0, -1], type=int(mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    )
    rows = _pool_rows(cfg, layout, pool) if pool else _grid_rows(cfg, layout, faults)
    for prefix, rollers in rows:
        frame = spec.worldbody.add_frame()
        spec.attach(_row_spec(cfg, rollers, sleep=sleep), frame=frame, prefix=prefix)
    roller_names = [prefix + roller.name for prefix, rollers in rows for roller in rollers]
    flow = setup.flow is not None
    for j, shape in enumerate(shapes):
        _add_parcel(spec, j, shape, start_poses[j], 2.0 * cfg.roller_radius, parked=flow)
    if flow:
        _add_outfeed(spec, half, 2.0 * cfg.roller_radius, len(shapes))
    for j in range(len(shapes)):
        for name in roller_names:
            spec.add_pair(
                geomname1=f"parcel{j}",
                geomname2=name,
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
    return spec


def _add_outfeed(spec: mujoco.MjSpec, half: np.ndarray, top: float, parcels: int) -> None:
    """A frictionless slide beyond each edge, level with the rollers' tops, that parcels leave a flow onto.

    It stands for the downstream conveyor running at the flow's speed: a parcel leaving keeps its speed.
    """
    hx, hy, w = float(half[0]), float(half[1]), 0.5 * OUTFEED_WIDTH
    boxes = {
        "east": ([hx + w, 0.0], [w, hy + 2 * w]),
        "west": ([-hx - w, 0.0], [w, hy + 2 * w]),
        "north": ([0.0, hy + w], [hx, w]),
        "south": ([0.0, -hy - w], [hx, w]),
    }
    for edge, (pos, size) in boxes.items():
        spec.worldbody.add_geom(
            name=f"outfeed_{edge}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[*size, 0.01],
            pos=[*pos, top - 0.01],
            contype=0,
            conaffinity=0,
            rgba=[*SURFACE, 0.5],
        )
        for j in range(parcels):
            spec.add_pair(
                geomname1=f"parcel{j}",
                geomname2=f"outfeed_{edge}",
                condim=1,  # frictionless: it neither brakes a leaving parcel nor turns it
            )


_COMPILED: dict[str, mujoco.MjModel] = {}
_CACHE_SIZE = 16


def model_key(setup: Setup, start_poses: np.ndarray, pool: int) -> str:
    """A digest of everything that changes the compiled model.

    That is the conveyor table, the parcels' shapes and start poses, the pool size, and (full grid
    only: the pool applies them at run time) the faults.
    """
    digest = hashlib.sha256()
    digest.update(repr((setup.scenario.conveyor, pool, setup.flow is not None)).encode())
    for shape in setup.shapes:
        for part in (shape.footprint, shape.inertia, shape.half_size, shape.vertices, shape.faces):
            digest.update(b"-" if part is None else np.ascontiguousarray(part).tobytes())
        digest.update(repr((shape.mass, shape.friction, shape.bottom)).encode())
    digest.update(np.ascontiguousarray(start_poses, dtype=float).tobytes())
    if not pool:
        digest.update(setup.faults.dead.tobytes() + setup.faults.stuck_angle.tobytes())
        digest.update(setup.faults.dead_mode.encode())
    return digest.hexdigest()


def compiled_model(setup: Setup, start_poses: np.ndarray | None = None, *, pool: int = 0) -> mujoco.MjModel:
    """The compiled model of `build_spec`, from an in-process cache when the same model was compiled before.

    A copy is returned each time: the plant changes its model (pooled rollers are moved, faults applied).
    """
    start_poses = setup.start_poses if start_poses is None else np.asarray(start_poses, dtype=float)
    key = model_key(setup, start_poses, pool)
    model = _COMPILED.get(key)
    if model is None:
        model = build_spec(setup, start_poses, pool=pool).compile()
        if len(_COMPILED) >= _CACHE_SIZE:
            _COMPILED.pop(next(iter(_COMPILED)))
        _COMPILED[key] = model
    return copy.copy(model)
