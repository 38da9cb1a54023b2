"""Celluveyor-style hexagonal modules of three omni-wheels (`conveyor.cell = "omniwheel_hex"`).

Geometry (`twin.conveyor.hex_layout`): modules of side a = `conveyor.hex_side` tiled edge to edge
at a centre pitch of √3·a, three wheels per module on a circle of radius a/2 at 120°, each
driving tangentially so a module can turn a parcel; `rows` × `cols` count modules. Each wheel is
one cell that drives along its own fixed direction and lets the parcel slide along its axle
(`Drives.slides`), which is what the QP allocation fits.

The MuJoCo wheel is one smooth sphere of the wheel's diameter (no ripple: a ring of roller bodies
varies the rolling radius as it turns) on two hinges: a root body turned to the drive direction
with a free hinge about it (the barrel rollers: inertia `roller_inertia`, damping
`roller_damping`), carrying the wheel on a driven hinge about the axle (inertia
`drive_inertia`), a velocity loop in MuJoCo's native pid actuator (kp = 0, kv = `speed_kv`,
force-limited to `torque`). The chain's free angle tilts the axle, scaling the drive by its
cosine, so the joints put it back to 0 after every physics step (`RollerJoints.advance`): the
sphere looks the same at any angle. Anisotropic contact friction instead was not used: MuJoCo
orients a box–sphere contact's tangents by the world axes, not by the wheel (measured: every
wheel's contact with a parcel has its tangents along world y and −x, at 90°, 210° and 330° alike).

Measured (tests/test_omniwheel.py, a 5 kg box on a field of wheels that all drive along x):
pushed along the stopped wheels' axles at 0.3 m/s it slows with an effective resistance
coefficient of ≈ 0.004 (the rollers' damping and the wheels it spins up); with the wheels at
0.3 m/s surface speed it moves along their drive direction at their surface speed to 0.05 %,
while it slides across at the same time. A dead wheel gives no torque (kv = 0), a seized one
brakes its axle only (its barrel rollers still turn); steering faults mean nothing here and are
refused.
"""

from __future__ import annotations

import functools
import math
from typing import TYPE_CHECKING

import numpy as np

from twin.cells.base import CellBuild, CellDrawing, Drives, Layout
from twin.conveyor.hex_layout import HexLayout
from twin.errors import ScenarioError
from twin.palette import ROLLER

if TYPE_CHECKING:
    import mujoco

    from twin.cells.rollers import FaultRows, RollerJoints
    from twin.scenario.schema import ConveyorConfig

BRAKE = 1e3  # axle damping of a seized wheel [N m s/rad], as a seized roller's
DIAMETER_RATIO = 0.52  # the Celluveyor's wheel diameter over its module side
WIDTH_RATIO = 0.4  # a double omni-wheel's width over its diameter (drawing only)
_BODY_MASS = 0.01  # [kg] of each wheel body: the hinges' armature carries the inertia that matters
_BODY_INERTIA = 1e-7  # [kg m²]


class OmniwheelHex:
    """Three omni-wheels at 120° on every module of rows × cols hexagonal modules of side `conveyor.hex_side`."""

    def __init__(self, cfg: ConveyorConfig) -> None:
        self.cfg, self.wheel = cfg, cfg.omniwheel_hex
        diameter = self.wheel.wheel_diameter or DIAMETER_RATIO * cfg.hex_side
        apart = 0.5 * math.sqrt(3.0) * cfg.hex_side  # between the wheel centres of one module
        if diameter >= apart:
            raise ScenarioError(
                f"conveyor.omniwheel_hex.wheel_diameter = {diameter:g}: the wheels of a module would touch; "
                f"allowed: < √3/2 · conveyor.hex_side = {apart:g} m (0: {DIAMETER_RATIO} · hex_side)"
            )
        self.radius = 0.5 * diameter
        self.mount_height = self.radius
        self.top = diameter
        self.reach = self.radius  # a parcel touches a sphere only near its top, within its radius
        self.top_half = WIDTH_RATIO * self.radius  # half the double wheel's width

    @functools.cached_property
    def _modules(self) -> HexLayout:
        return HexLayout.of(self.cfg.rows, self.cfg.cols, self.cfg.hex_side)

    def layout(self) -> HexLayout:
        return self._modules

    def drives(self, layout: Layout) -> Drives:
        """Each wheel along its tangential direction only, sliding along its axle."""
        directions = self._modules.drive_directions(layout.centers)
        return Drives(self.radius, directions, np.ones(len(directions), dtype=bool))

    def add_cell(self, spec: mujoco.MjSpec, cell: CellBuild, *, sleep: bool) -> None:
        """The root turned to the drive direction on the free hinge, the wheel on its driven hinge, the speed loop."""
        import mujoco

        w, name = self.wheel, cell.name
        half = 0.5 * cell.direction
        root = spec.worldbody.add_body(
            name=f"{name}_roll", pos=list(cell.pos), quat=[math.cos(half), 0.0, 0.0, math.sin(half)]
        )
        if sleep:
            root.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        wheel = root.add_body(name=f"{name}_wheel")
        for body in (root, wheel):
            body.explicitinertial = True
            body.mass, body.ipos, body.inertia = _BODY_MASS, [0, 0, 0], [_BODY_INERTIA] * 3
        hinge = mujoco.mjtJoint.mjJNT_HINGE
        root.add_joint(
            name=f"{name}_free", type=hinge, axis=[1, 0, 0], armature=w.roller_inertia, damping=w.roller_damping
        )
        wheel.add_joint(
            name=f"{name}_spin",
            type=hinge,
            axis=[0, 1, 0],
            armature=w.drive_inertia,
            damping=BRAKE if cell.seized else w.drive_damping,
        )
        wheel.add_geom(
            name=name,
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[self.radius, 0.0, 0.0],
            contype=0,
            conaffinity=0,
            friction=[self.cfg.friction, 0.005, 0.0001],
            rgba=[*ROLLER, 1.0],
            mass=0.0,
        )
        act = spec.add_actuator(name=f"{name}_spin", target=f"{name}_spin", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_pid(kp=0.0, kv=0.0 if cell.dead else w.speed_kv, ctrlspec=int(mujoco.mjtCtrlInput.mjINPUT_VEL))
        act.forcelimited, act.forcerange = True, [-w.torque, w.torque]

    @functools.cached_property
    def fault_rows(self) -> FaultRows:
        """A healthy and a dead, seized wheel's parameters, compiled once per kind."""
        from twin.cells.rollers import FaultRows

        return FaultRows.of(self, steers=False)

    def joints(self, model: mujoco.MjModel, names: list[str]) -> RollerJoints:
        from twin.cells.rollers import RollerJoints

        w = self.wheel
        decay = (w.roller_inertia + _BODY_INERTIA) / w.roller_damping if w.roller_damping > 0 else math.inf
        return RollerJoints(
            model,
            names,
            rows=self.fault_rows,
            spin_inertia=_BODY_INERTIA,
            spin_kv=w.speed_kv,
            steers=False,
            passive_decay=decay,
        )

    def drawing(self, layout: Layout) -> CellDrawing:
        """Each wheel a disc across its drive direction (its axis the axle)."""
        centers = np.column_stack([layout.centers, np.full(len(layout.centers), self.radius)])
        angles = self._modules.drive_directions(layout.centers)
        return CellDrawing(centers, angles, "cylinder", self.radius, WIDTH_RATIO * self.radius, self.top)
