"""The conveyor as a generated MuJoCo model, built with MjSpec: the cells of its kind, the parcels, their contacts.

The cell kind (`setup.cell`) builds each cell; this module lays them out, a row of the layout (or
a chunk of pool slots) per small spec attached to the main one, since `add_body` slows down as one
spec grows. Physics choices (checked in tests against the analytic motion of a box on a uniform
field): dt = 2 ms, implicitfast (the PID damping terms are integrated implicitly), Newton solver,
elliptic friction cones, condim 3, friction 1.0. Collisions are explicit parcel–cell pairs only
(cell geoms have contype = conaffinity = 0), so there is no broad phase over the surface, and
idle cells are allowed to sleep.
"""

from __future__ import annotations

import copy
import hashlib
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.cells.base import CellBuild, CellKind, Layout
from twin.conveyor.faults import RollerFaults
from twin.conveyor.outline import outward_normals
from twin.conveyor.parcels import ParcelShape
from twin.palette import ROLLER, SURFACE, parcel_rgba

if TYPE_CHECKING:
    from twin.setup import Setup


def _row_spec(kind: CellKind, cells: list[CellBuild], *, sleep: bool) -> mujoco.MjSpec:
    """A row of cells with their joints and actuators, to be attached to the main spec."""
    spec = mujoco.MjSpec()
    for cell in cells:
        kind.add_cell(spec, cell, sleep=sleep)
    return spec


def _grid_rows(kind: CellKind, layout: Layout, faults: RollerFaults) -> list[tuple[str, list[CellBuild]]]:
    """Every cell of the layout, a row at a time, with its faults built in: the full model."""
    direction = kind.drives(layout).direction
    rows = []
    for prefix, named in layout.named_rows():
        cells = []
        for name, cell in named:
            x, y = layout.centers[cell]
            dead = bool(faults.dead[cell])
            cells.append(
                CellBuild(
                    name,
                    (float(x), float(y), kind.mount_height),
                    direction=0.0 if np.isnan(direction[cell]) else float(direction[cell]),
                    dead=dead,
                    seized=dead and faults.dead_mode == "stuck",
                    stuck=not np.isnan(faults.stuck_angle[cell]),
                )
            )
        rows.append((prefix, cells))
    return rows


def cell_names(layout: Layout) -> list[str]:
    """The model's name of every cell of the full model, by cell index (its bodies, joints, actuators add suffixes)."""
    names = [""] * len(layout.centers)
    for prefix, named in layout.named_rows():
        for name, cell in named:
            names[cell] = prefix + name
    return names


def parked_position(slot: int, layout: Layout) -> tuple[float, float, float]:
    """Where a pooled cell body waits while it stands at no cell: in a row well below the surface."""
    return float(layout.half_extent[0] + 1.0 + 0.1 * slot), 0.0, -5.0


_SLOT_CHUNK = 64  # slots per attached spec: add_body slows down as one spec grows


def _pool_rows(layout: Layout, size: int) -> list[tuple[str, list[CellBuild]]]:
    """`size` healthy slots, parked, named by `slot_name`; the plant places them and applies cell faults."""
    return [
        (
            f"p{a // _SLOT_CHUNK}s",
            [CellBuild(str(i), parked_position(i, layout)) for i in range(a, min(a + _SLOT_CHUNK, size))],
        )
        for a in range(0, size, _SLOT_CHUNK)
    ]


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
        assert shape.half_size is not None  # a box: no mesh, its half-edges
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=list(shape.half_size), **common)
    else:
        assert shape.faces is not None  # a mesh: its vertices and triangles
        spec.add_mesh(
            name=f"{name}_mesh",
            uservert=shape.vertices.ravel().tolist(),
            userface=shape.faces.ravel().astype(int).tolist(),
        )
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"{name}_mesh", **common)


CARRIER_HALF_THICKNESS = 0.005  # of a surface plant's parcel carrier [m]


def _add_carriers(spec: mujoco.MjSpec, parcels: int, half: float, layout: Layout) -> None:
    """A carrier per parcel slot for the surface plant: a thin square box (half side `half`), parked below the floor.

    A mocap body, so the plant places it under its parcel each control step, its top face level
    with the cells' tops; it touches its own parcel only (an explicit pair), whatever lies above it.
    """
    for j in range(parcels):
        x, y, z = parked_position(j, layout)
        body = spec.worldbody.add_body(name=f"carrier{j}", mocap=True, pos=[x, y, z])
        body.add_geom(
            name=f"carrier{j}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[half, half, CARRIER_HALF_THICKNESS],
            pos=[0.0, 0.0, -CARRIER_HALF_THICKNESS],
            contype=0,
            conaffinity=0,
            rgba=[*ROLLER, 0.0],  # drawn as the cells, not as a plate
        )


def build_spec(
    setup: Setup, start_poses: np.ndarray | None = None, *, pool: int = 0, carrier: float = 0.0
) -> mujoco.MjSpec:
    """The conveyor and its parcels (placed at `start_poses` (N, 3), default their references' first poses).

    With `pool` > 0 the model holds that many roller slots, parked, instead of one roller per cell
    (conveyor.rollers = "pool"); the plant places them under the parcels. With `carrier` > 0 there
    are no cell bodies: each parcel has a carrier of that half side instead (the surface plant).
    """
    cfg, kind = setup.scenario.conveyor, setup.cell
    layout, faults, shapes = setup.layout, setup.faults, setup.shapes
    start_poses = setup.start_poses if start_poses is None else start_poses
    # pooled bodies sleep too: parked ones cost next to nothing, placed ones are woken; a carrier never
    # wakes a parcel resting on it, and has nothing to sleep itself
    sleep = cfg.sleep and not carrier
    spec = mujoco.MjSpec()
    kind_name = "" if cfg.cell == "steerable_roller" else f"{cfg.cell}_"  # the paper's rollers keep their names
    spec.modelname = f"conveyor_{kind_name}{cfg.rows}x{cfg.cols}" + (f"_pool{pool}" if pool else "_all")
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
    roller_names: list[str] = []  # with carriers, each parcel touches its own carrier instead
    if carrier:
        _add_carriers(spec, len(shapes), carrier, layout)
    else:
        rows = _pool_rows(layout, pool) if pool else _grid_rows(kind, layout, faults)
        for prefix, cells in rows:
            frame = spec.worldbody.add_frame()
            spec.attach(_row_spec(kind, cells, sleep=sleep), frame=frame, prefix=prefix)
        roller_names = [prefix + cell.name for prefix, cells in rows for cell in cells]
    flow = setup.flow is not None
    for j, shape in enumerate(shapes):
        _add_parcel(spec, j, shape, start_poses[j], kind.top, parked=flow)
    if flow:
        assert setup.flow is not None  # a flow's section says where parcels leave
        openings = setup.flow.section.openings
        if openings is None:
            _add_outfeed(spec, half, kind.top, len(shapes))
        else:
            _add_chutes(spec, openings, kind.top, len(shapes))
    for j in range(len(shapes)):
        for name in [f"carrier{j}"] if carrier else roller_names:
            spec.add_pair(
                geomname1=f"parcel{j}",
                geomname2=name,
                condim=3,
                friction=pair_friction(min(cfg.friction, shapes[j].friction)),
            )
        for k in range(j):
            spec.add_pair(
                geomname1=f"parcel{k}",
                geomname2=f"parcel{j}",
                condim=3,
                friction=pair_friction(min(shapes[j].friction, shapes[k].friction)),
            )
    return spec


def pair_friction(mu: float) -> list[float]:
    """A parcel contact pair's friction: sliding `mu` both ways, MuJoCo's default torsional and rolling ones."""
    return [mu, mu, 0.005, 0.0001, 0.0001]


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


def _add_chutes(spec: mujoco.MjSpec, openings: np.ndarray, top: float, parcels: int) -> None:
    """A frictionless slide beyond each open edge (k, 2, 2) of an outline (its infeed and exits), as `_add_outfeed`."""
    w = 0.5 * OUTFEED_WIDTH
    for i, (a, b) in enumerate(openings):
        d = b - a
        length = float(np.hypot(*d))
        normal = outward_normals(openings[i])[0]  # the edge a → b of the counter-clockwise outline: out to its right
        centre = 0.5 * (a + b) + w * normal
        phi = float(np.arctan2(d[1], d[0]))
        spec.worldbody.add_geom(
            name=f"outfeed_{i}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.5 * length, w, 0.01],
            pos=[float(centre[0]), float(centre[1]), top - 0.01],
            quat=[np.cos(0.5 * phi), 0.0, 0.0, np.sin(0.5 * phi)],
            contype=0,
            conaffinity=0,
            rgba=[*SURFACE, 0.5],
        )
        for j in range(parcels):
            spec.add_pair(geomname1=f"parcel{j}", geomname2=f"outfeed_{i}", condim=1)


_COMPILED: dict[str, mujoco.MjModel] = {}
_CACHE_SIZE = 16


def model_key(setup: Setup, start_poses: np.ndarray, pool: int, carrier: float = 0.0) -> str:
    """A digest of everything that changes the compiled model.

    That is the conveyor table, the parcels' shapes and start poses, the pool size, a flow's open
    edges on an outline, and (full grid only: the pool applies them at run time) the faults.
    """
    digest = hashlib.sha256()
    digest.update(repr((setup.scenario.conveyor, pool, setup.flow is not None)).encode())
    if carrier:  # the surface plant's model (the contact plant's keys stay as they were)
        digest.update(f"carrier {carrier!r}".encode())
    if setup.flow is not None and setup.flow.section.openings is not None:  # an outline's chutes, where parcels go
        digest.update(np.ascontiguousarray(setup.flow.section.openings).tobytes())
    for shape in setup.shapes:
        for part in (shape.footprint, shape.inertia, shape.half_size, shape.vertices, shape.faces):
            digest.update(b"-" if part is None else np.ascontiguousarray(part).tobytes())
        digest.update(repr((shape.mass, shape.friction, shape.bottom)).encode())
    digest.update(np.ascontiguousarray(start_poses, dtype=float).tobytes())
    if not pool:
        digest.update(setup.faults.dead.tobytes() + setup.faults.stuck_angle.tobytes())
        digest.update(setup.faults.dead_mode.encode())
    return digest.hexdigest()


def compiled_model(
    setup: Setup, start_poses: np.ndarray | None = None, *, pool: int = 0, carrier: float = 0.0
) -> mujoco.MjModel:
    """The compiled model of `build_spec`, from an in-process cache when the same model was compiled before.

    A copy is returned each time: the plant changes its model (pooled rollers are moved, faults applied).
    """
    start_poses = setup.start_poses if start_poses is None else np.asarray(start_poses, dtype=float)
    key = model_key(setup, start_poses, pool, carrier)
    model = _COMPILED.get(key)
    if model is None:
        model = build_spec(setup, start_poses, pool=pool, carrier=carrier).compile()
        if len(_COMPILED) >= _CACHE_SIZE:
            _COMPILED.pop(next(iter(_COMPILED)))
        _COMPILED[key] = model
    return copy.copy(model)
