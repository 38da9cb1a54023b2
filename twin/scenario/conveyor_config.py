"""The `[conveyor]` table: the surface, its cells and their physics, and one table per cell kind."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from twin.conveyor.outline import outline_vertices
from twin.errors import ScenarioError

if TYPE_CHECKING:
    from twin.cells.tables import OmniwheelHexConfig
from twin.fields import Checked, key, spec
from twin.registry import CELLS
from twin.scenario.limits import MAX_CELLS_ALL
from twin.scenario.tables import with_tables

HEX_SIDE = 0.1  # [m] the default hexagonal module side (conveyor.hex_side)


@dataclass(frozen=True)
class _ConveyorShared(Checked):
    """The conveyor settings of every cell kind (the steerable roller's keys among them, as scenarios name them)."""

    SECTION = "conveyor"
    # the live registry, so a kind registered later (a plug-in, a test) is accepted and listed
    cell: str = spec(
        "steerable_roller",
        choices=CELLS,
        doc="cell kind, the hardware of every cell (twin.registry.CELLS); steerable_roller reads the roller, "
        "spin and steer keys, a kind with keys of its own reads [conveyor.<kind>]",
    )
    rows: int = spec(20, lo=1, hi=400, doc="roller rows (along y); omniwheel_hex: rows of modules")
    cols: int = spec(20, lo=1, hi=400, doc="roller columns (along x); omniwheel_hex: modules per row")
    pitch: float = spec(0.1, lo=0.0, lo_open=True, hi=10.0, doc="distance between roller centres [m]")
    hex_side: float = spec(
        HEX_SIDE,
        lo=0.0,
        lo_open=True,
        hi=10.0,
        doc="omniwheel_hex only: side a of a hexagonal module [m] (centre pitch √3·a, rows in offset rows)",
    )
    roller_radius: float = spec(0.025, lo=0.0, lo_open=True, hi=1.0, doc="roller radius [m] (diameter ≤ pitch)")
    roller_length: float = spec(0.06, lo=0.0, lo_open=True, hi=10.0, doc="roller length along its axis [m] (≤ pitch)")
    roller_shape: str = spec("capsule", choices=("capsule", "cylinder"), doc="roller collision shape")
    roller_mass: float = spec(0.3, lo=1e-3, hi=100.0, doc="mass of one roller [kg]")
    friction: float = spec(1.0, lo=0.0, lo_open=True, hi=10.0, doc="roller sliding friction coefficient")
    timestep: float = spec(0.002, lo=1e-5, hi=0.05, doc="physics step dt [s]; must divide Ts exactly")
    armature: float = spec(1e-3, lo=0.0, hi=10.0, doc="reflected motor inertia on each joint [kg m²]")
    damping: float = spec(1e-4, lo=0.0, hi=100.0, doc="joint viscous damping (bearing friction) [N m s/rad]")
    spin_kv: float = spec(1.0, lo=0.0, lo_open=True, hi=1e4, doc="spin speed-loop gain [N m s/rad]")
    spin_torque: float = spec(1.0, lo=0.0, lo_open=True, hi=1e4, doc="spin motor torque limit [N m]")
    steer_kp: float = spec(10.0, lo=0.0, lo_open=True, hi=1e4, doc="steering angle gain [N m/rad]")
    steer_kv: float = spec(0.2, lo=0.0, hi=1e4, doc="steering damping gain [N m s/rad]")
    steer_ki: float = spec(
        0.0, lo=0.0, hi=1e4, doc="steering integral gain [N m/(rad s)]; 0: off (no steady load to reject)"
    )
    steer_imax: float = spec(
        0.2, lo=0.0, hi=1e4, doc="steering anti-windup limit on the integral state [rad s]; 0: none"
    )
    steer_slewmax: float = spec(20.0, lo=0.0, hi=1e4, doc="steering setpoint rate limit [rad/s]; 0: none")
    steer_torque: float = spec(0.5, lo=0.0, lo_open=True, hi=1e4, doc="steering motor torque limit [N m]")
    drive_margin: float = spec(0.05, lo=0.0, hi=10.0, doc="rollers this far outside a footprint are driven too [m]")
    lookahead: bool = spec(True, doc="also drive rollers under the MPC's predicted footprints")
    sleep: bool = spec(True, doc="let idle rollers sleep (MuJoCo island sleeping; rollers = all)")
    rollers: str = spec(
        "pool",
        choices=("pool", "all"),
        doc="pool: roller bodies only where parcels are, placed as they move; all: a body per cell (the reference); "
        "the surface plant has no cell bodies",
    )
    pool_size: int = spec(
        0, lo=0, hi=100_000, doc="roller bodies in the pool; 0: from the parcels' sizes and the horizon"
    )
    allocation: str = spec(
        "rigid",
        choices=("rigid", "qp"),
        doc="rigid: each roller at the parcel's rigid field; qp: the velocities that best deliver the twist "
        "within speed limits and known faults",
    )
    roller_speed_max: float = spec(
        0.0, lo=0.0, hi=1e3, doc="largest roller surface speed [m/s] (allocation = qp); 0: no limit"
    )
    outline: tuple[tuple[float, ...], ...] = spec(
        (),
        item_length=2,
        lo=-1e4,
        hi=1e4,
        max_length=256,
        doc="the surface's outline [[x, y], ...] [m], a simple polygon in either winding, within the rows × cols "
        "rectangle (centred on the origin): only cells wholly inside it are built; empty: the rectangle",
    )

    def check(self, where: str) -> None:
        if self.hex_side != HEX_SIDE and self.cell != "omniwheel_hex":
            raise ScenarioError(
                f"{key(where, 'hex_side')} = {self.hex_side:g}: has no effect with {key(where, 'cell')} = "
                f"{self.cell!r}; allowed: with cell = 'omniwheel_hex' (or its default {HEX_SIDE:g})"
            )
        if self.outline:
            outline_vertices(self.outline, key(where, "outline"))
        if self.roller_speed_max > 0.0 and self.allocation == "rigid":
            raise ScenarioError(
                f"{key(where, 'roller_speed_max')} = {self.roller_speed_max:g}: has no effect with "
                f"{key(where, 'allocation')} = 'rigid'; allowed: with allocation = 'qp'"
            )
        if self.pool_size > 0 and self.rollers == "all":
            raise ScenarioError(
                f"{key(where, 'pool_size')} = {self.pool_size}: has no effect with {key(where, 'rollers')} = 'all' "
                "(a body per cell); allowed: with rollers = 'pool', or 0"
            )
        if self.roller_length > self.pitch:
            raise ScenarioError(
                f"{key(where, 'roller_length')} = {self.roller_length}: longer than the pitch; "
                f"allowed: ≤ pitch ({self.pitch})"
            )
        if 2.0 * self.roller_radius > self.pitch:
            raise ScenarioError(
                f"{key(where, 'roller_radius')} = {self.roller_radius}: the diameter exceeds the pitch; "
                f"allowed: ≤ pitch / 2 ({self.pitch / 2:g})"
            )
        per_module = 3 if self.cell == "omniwheel_hex" else 1  # its modules carry three wheels
        cells = self.rows * self.cols * per_module
        if self.rollers == "all" and cells > MAX_CELLS_ALL:
            modules = f" modules, {cells}" if per_module > 1 else ""
            raise ScenarioError(
                f"{key(where, 'rows')} × {key(where, 'cols')} = {self.rows * self.cols}{modules} cells with "
                f"{key(where, 'rollers')} = 'all': allowed: at most {MAX_CELLS_ALL} (the pool has no such limit)"
            )


if TYPE_CHECKING:  # the type checker's view of what with_tables builds (tests/test_scenario.py keeps them equal)

    @dataclass(frozen=True)
    class ConveyorConfig(_ConveyorShared):
        """The surface and its cells (the steerable roller has no table of its own)."""

        omniwheel_hex: OmniwheelHexConfig = spec(OmniwheelHexConfig())

else:
    ConveyorConfig = with_tables(
        "ConveyorConfig",
        _ConveyorShared,
        CELLS,
        "The surface and its cells; defaults are a 2 m × 2 m grid of 50 mm steerable rollers at 0.1 m pitch.",
    )
