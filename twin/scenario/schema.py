"""The scenario schema: frozen dataclasses that check themselves (see `twin.fields`).

A scenario names the reference, the controller, the plant, the conveyor, the parcels and the
faults. The allowed controller, plant and reference kinds come from `twin.registry`.
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass
from typing import Any

from twin.errors import ScenarioError
from twin.fields import Checked, key, spec
from twin.flow.config import FlowConfig
from twin.models import DYNAMICS, KINDS
from twin.registry import CELLS, CONTROLLERS, PLANTS, REFERENCES, Registry

SPAN = 1e4  # largest coordinate or extent a scenario may name [m]: squares over a run stay finite
MAX_STEPS = 1_000_000  # longest run [control steps]
MAX_CELLS_ALL = 10_000  # largest grid with a body per cell (rollers = "all": 100 × 100 builds in ~20 s)
_NAME = re.compile(r"[\w][\w .+-]*")
NAME_BYTES = 200  # a name's UTF-8 bytes: its run folder adds at most "-feedforward-kinematic" within 255


# the reference keys each kind reads; a key given for a kind that ignores it is refused (it would do nothing)
_HEADING_KEYS = {"heading", "theta"}
REFERENCE_KEYS = {
    "figure8": {"kind", "points", "center", "size", "laps"} | _HEADING_KEYS,
    "circle": {"kind", "points", "center", "size", "laps"} | _HEADING_KEYS,
    "lane_change": {"kind", "points", "center", "size", "shifts"} | _HEADING_KEYS,
    "route": {"kind", "points", "center", "size", "turn_radius", "waypoints"} | _HEADING_KEYS,
    "csv": {"kind", "path"} | _HEADING_KEYS,
}
HEADINGS = ("auto", "tangent", "fixed", "csv")


@dataclass(frozen=True)
class ReferenceConfig(Checked):
    """Which path the parcel must follow; shapes are scaled into `size` around `center` [m]."""

    SECTION = "reference"
    kind: str = spec("figure8", choices=REFERENCES.names, doc="reference shape")
    points: int = spec(800, lo=2, hi=MAX_STEPS, doc="run length in control steps (csv: the file's time span sets it)")
    path: str = spec("", doc="CSV file with header t,x,y[,theta] (kind = csv)")
    center: tuple[float, ...] = spec((0.0, 0.0), length=2, lo=-SPAN, hi=SPAN, doc="shape centre [m]")
    size: tuple[float, ...] = spec(
        (20.0, 10.0), length=2, lo=0.0, lo_open=True, hi=SPAN, doc="shape extent (width, height) [m]"
    )
    laps: float = spec(1.0, lo=0.0, lo_open=True, hi=100.0, doc="laps of figure8/circle over the run")
    shifts: int = spec(1, lo=1, hi=1000, doc="lane_change: lateral shifts of size[1] along the run")
    heading: str = spec(
        "auto",
        choices=HEADINGS,
        doc="tangent: along the path; fixed: theta; csv: the file's theta column; auto: csv's column if any, "
        "fixed for lane_change, else tangent",
    )
    theta: float = spec(0.0, lo=-1e3, hi=1e3, doc="the constant heading for heading = fixed [rad]")
    turn_radius: float = spec(2.0, lo=0.0, lo_open=True, hi=SPAN, doc="route fillet radius [m]")
    waypoints: tuple[tuple[float, ...], ...] = spec(
        (),
        item_length=2,
        lo=-SPAN,
        hi=SPAN,
        max_length=10_000,
        doc="route corners [[x, y], ...]; empty: a U route filling size",
    )

    @property
    def fixed_heading(self) -> bool:
        """Whether the heading is the constant `theta` (heading = fixed, or auto on a lane change)."""
        return self.heading == "fixed" or (self.heading == "auto" and self.kind == "lane_change")

    def check(self, where: str) -> None:
        if self.theta != 0.0 and not self.fixed_heading:
            raise ScenarioError(
                f"{key(where, 'theta')} = {self.theta:g}: has no effect with heading = {self.heading!r} "
                f"on kind = {self.kind!r}; allowed: with heading = 'fixed'"
            )
        if self.kind == "lane_change" and self.points < 5 * (2 * self.shifts + 1):
            raise ScenarioError(
                f"{key(where, 'points')} = {self.points}: too few for {self.shifts} shift(s); "
                f"allowed: at least 5 points per straight and shift, ≥ {5 * (2 * self.shifts + 1)}"
            )
        if self.heading == "csv" and self.kind != "csv":
            raise ScenarioError(
                f"{key(where, 'heading')} = 'csv': kind = {self.kind!r} has no theta column; "
                "allowed: csv only with kind = csv (tangent, fixed or auto otherwise)"
            )
        if self.kind == "csv" and not self.path:
            raise ScenarioError(f"{key(where, 'path')}: missing; kind = csv needs a CSV file with header t,x,y[,theta]")
        if self.waypoints and len(self.waypoints) < 2:
            raise ScenarioError(
                f"{key(where, 'waypoints')}: {len(self.waypoints)} point(s); allowed: at least 2 [[x, y], ...]"
            )
        for i in range(1, len(self.waypoints)):
            if math.dist(self.waypoints[i - 1], self.waypoints[i]) < 1e-9:
                raise ScenarioError(
                    f"{key(where, 'waypoints')}[{i}] = {list(self.waypoints[i])}: repeats the point before it; "
                    "allowed: consecutive waypoints that differ"
                )


@dataclass(frozen=True)
class _ControllerShared(Checked):
    """The controller settings every kind shares (Table I); each kind's own table is added below."""

    SECTION = "controller"
    kind: str = spec("lmpc", choices=CONTROLLERS.names, doc="controller")
    ts: float = spec(0.05, lo=0.0, lo_open=True, hi=1.0, doc="control period Ts [s]")
    horizon: int = spec(5, lo=1, hi=100, doc="prediction horizon Hp [steps]")
    v_max: float = spec(10.0, lo=0.0, lo_open=True, hi=1e3, doc="speed bound [m/s]")
    omega_max: float = spec(4.0, lo=0.0, lo_open=True, hi=1e3, doc="turn-rate bound [rad/s]")
    time_budget_ms: float = spec(
        0.0, lo=0.0, hi=1e6, doc="a solve slower than this counts as failed and falls back [ms]; 0: no budget"
    )
    model: str = spec(
        "unicycle", choices=KINDS, doc="unicycle: input (v, ω) (the paper's); holonomic: the twist (v_x, v_y, ω)"
    )
    dynamics: str = spec(
        "kinematic",
        choices=DYNAMICS,
        doc="kinematic: the parcel moves as commanded; friction: its twist is a state the rollers drag at ≤ μ g",
    )
    tolerance: tuple[float, ...] = spec(
        (),
        max_length=2,
        lo=1e-9,
        hi=1e3,
        doc="[position m, heading rad] errors weighed alike (Bryson: Q = diag(1/p², 1/p², 1/h²)) by the MPCs; "
        "empty: each kind's q",
    )

    def check(self, where: str) -> None:
        feedforward = getattr(self, "feedforward", None)
        if (
            self.kind == "feedforward"
            and self.model == "holonomic"
            and feedforward is not None
            and feedforward.lateral != type(feedforward)().lateral
        ):
            raise ScenarioError(
                f"{key(where, 'feedforward.lateral')} = {feedforward.lateral:g}: has no effect with "
                "model = 'holonomic' (its lateral gain is kp[1]); allowed: with model = 'unicycle'"
            )
        if self.kind == "feedforward" and feedforward is not None:
            for i, (p, d) in enumerate(zip(feedforward.kp, feedforward.kd, strict=True)):
                if not (d < 1.0 and p * self.ts + 2.0 * d < 2.0):
                    raise ScenarioError(
                        f"{key(where, 'feedforward')}.kp[{i}] = {p:g}, kd[{i}] = {d:g}: an unstable loop at "
                        f"ts = {self.ts:g} s; allowed: kd < 1 and kp·ts + 2·kd < 2"
                    )
        nmpc = getattr(self, "nmpc", None)
        if nmpc is not None and nmpc.solver == "fatrop" and (self.model, self.dynamics) != ("unicycle", "kinematic"):
            raise ScenarioError(
                f"{key(where, 'nmpc.solver')} = 'fatrop': its structure detection covers the paper's unicycle "
                f"only, not model = {self.model!r} with dynamics = {self.dynamics!r}; allowed: sqpmethod or ipopt"
            )
        if not self.tolerance:
            return
        if len(self.tolerance) != 2:
            raise ScenarioError(
                f"{key(where, 'tolerance')} = {list(self.tolerance)}: allowed: [position m, heading rad] or []"
            )
        for name, entry in CONTROLLERS.items():
            table = getattr(self, name, None)
            if table is not None and hasattr(table, "q") and table.q != entry.table().q:
                raise ScenarioError(
                    f"{key(where, 'tolerance')} and {key(where, name + '.q')} are both set; "
                    "allowed: one of them (tolerance = [] to weigh with q)"
                )

    @property
    def q(self) -> tuple[float, ...]:
        """The state-error weights (x, y, θ) of the selected kind: from `tolerance` when it is set."""
        if self.tolerance:
            pos, heading = self.tolerance
            return (pos**-2, pos**-2, heading**-2)
        return self.table.q

    @property
    def table(self) -> Any:
        """The table of the selected kind, e.g. `controller.lmpc` when kind = "lmpc"."""
        return getattr(self, self.kind)


def with_tables(name: str, shared: type, registry: Registry, doc: str) -> type:
    """The config class `name`: the `shared` settings plus one table per entry of `registry` that has one.

    An entry's table is the key of its name (`[controller.lmpc]`, `[conveyor.<cell kind>]`), so a
    new kind brings its keys with its registry row and this schema stays as it is.
    """
    tables = [(n, entry.table, spec(entry.table(), doc=entry.doc)) for n, entry in registry.items() if entry.table]
    made = dataclasses.make_dataclass(name, tables, bases=(shared,), frozen=True, namespace={"__module__": __name__})
    made.__doc__ = doc
    return made


ControllerConfig = with_tables(
    "ControllerConfig",
    _ControllerShared,
    CONTROLLERS,
    "The shared controller settings plus one table per registered controller kind.",
)


@dataclass(frozen=True)
class PlantConfig(Checked):
    """What the controller drives: the kinematic model with noise (Eq. 7) or the MuJoCo contact twin."""

    SECTION = "plant"
    kind: str = spec("kinematic", choices=PLANTS.names, doc="plant")
    noise_variance: float = spec(
        0.0011, lo=0.0, hi=1.0, doc="σ² of the scalar disturbance w (Eq. 7, kinematic plant); 0 disables"
    )
    dynamics: str = spec(
        "kinematic",
        choices=DYNAMICS,
        doc="kinematic plant: moves as commanded, or (friction) dragged toward the command at ≤ μ g",
    )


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
    rows: int = spec(20, lo=1, hi=400, doc="roller rows (along y)")
    cols: int = spec(20, lo=1, hi=400, doc="roller columns (along x)")
    pitch: float = spec(0.1, lo=0.0, lo_open=True, hi=10.0, doc="distance between roller centres [m]")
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
        doc="pool: roller bodies only where parcels are, placed as they move; all: a body per cell (the reference)",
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

    def check(self, where: str) -> None:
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
        if self.rollers == "all" and self.rows * self.cols > MAX_CELLS_ALL:
            raise ScenarioError(
                f"{key(where, 'rows')} × {key(where, 'cols')} = {self.rows * self.cols} cells with "
                f"{key(where, 'rollers')} = 'all': allowed: at most {MAX_CELLS_ALL} (the pool has no such limit)"
            )


ConveyorConfig = with_tables(
    "ConveyorConfig",
    _ConveyorShared,
    CELLS,
    "The surface and its cells; defaults are a 2 m × 2 m grid of 50 mm steerable rollers at 0.1 m pitch.",
)


@dataclass(frozen=True)
class ParcelConfig(Checked):
    """A free body moved only by friction: a box, or a mesh whose mass properties trimesh computes."""

    SECTION = "parcel"
    size: tuple[float, ...] = spec((0.3, 0.2, 0.15), length=3, lo=1e-3, hi=100.0, doc="box edges (x, y, z) [m]")
    mass: float = spec(5.0, lo=1e-3, hi=1e4, doc="mass [kg]")
    friction: float = spec(1.0, lo=0.0, lo_open=True, hi=10.0, doc="sliding friction coefficient")
    mesh: str = spec("", doc="STL/OBJ file; when set it replaces the box (size is then unused)")
    mesh_scale: float = spec(1.0, lo=1e-6, hi=1e6, doc="factor from mesh units to metres")
    reference: ReferenceConfig = spec(ReferenceConfig(), doc="this parcel's own path ([[parcels]] only)")


@dataclass(frozen=True)
class FaultsConfig(Checked):
    """Faults a real conveyor has: dead rollers, stuck steering, a noisy and late pose measurement."""

    SECTION = "faults"
    dead_rollers: float | tuple[tuple[int, ...], ...] = spec(
        0.0, lo=0.0, hi=1.0, item_length=2, doc="fraction of rollers dead (drawn with the seed), or [[row, col], ...]"
    )
    dead_mode: str = spec(
        "free", choices=("free", "stuck"), doc="a dead spin motor free-wheels, or its roller is seized (brakes)"
    )
    stuck_steering: tuple[tuple[float, ...], ...] = spec(
        (), item_length=3, doc="[[row, col, angle_rad], ...] rollers whose steering is stuck at an angle (|angle| ≤ π)"
    )
    known: bool = spec(True, doc="the IK knows the faults: skips dead rollers, spins stuck ones along their angle")
    pose_noise: tuple[float, ...] = spec(
        (0.0, 0.0, 0.0), length=3, lo=0.0, hi=1.0, doc="pose measurement noise σ (x, y, θ) [m, m, rad]"
    )
    pose_delay: int = spec(0, lo=0, hi=1000, doc="pose measurement delay [control steps]")

    def check(self, where: str) -> None:
        for i, (row, col, angle) in enumerate(self.stuck_steering):
            if row != int(row) or col != int(col) or row < 0 or col < 0:
                raise ScenarioError(
                    f"{key(where, 'stuck_steering')}[{i}] = [{row:g}, {col:g}, {angle:g}]: "
                    "allowed: whole row and column numbers ≥ 0"
                )
            if abs(angle) > math.pi:
                raise ScenarioError(
                    f"{key(where, 'stuck_steering')}[{i}] = [{row:g}, {col:g}, {angle:g}]: "
                    "angle out of range; allowed: |angle| ≤ π rad"
                )

    @property
    def any(self) -> bool:
        """Whether any fault is injected."""
        return bool(self.dead_rollers) or bool(self.stuck_steering) or any(self.pose_noise) or self.pose_delay > 0


@dataclass(frozen=True)
class Scenario(Checked):
    """One fully validated experiment; file paths inside it are absolute."""

    name: str = spec("scenario", doc="label used in outputs (letters, digits, space, . _ + -; at most 100)")
    seed: int = spec(0, lo=0, hi=2**63 - 1, doc="seed of every random draw")
    description: str = spec("", doc="free text")
    reference: ReferenceConfig = spec(ReferenceConfig())
    controller: ControllerConfig = spec(ControllerConfig())
    plant: PlantConfig = spec(PlantConfig())
    conveyor: ConveyorConfig = spec(ConveyorConfig())
    parcel: ParcelConfig = spec(ParcelConfig())
    parcels: tuple[ParcelConfig, ...] = spec(
        (), max_length=64, doc="several parcels, each with its own [parcels.reference]"
    )
    faults: FaultsConfig = spec(FaultsConfig())
    flow: FlowConfig = spec(FlowConfig(), doc="a stream of parcels instead of [parcel]/[[parcels]] and [reference]")

    def check(self, where: str) -> None:
        if self.flow.on:
            conveyor = self.conveyor
            half = (0.5 * conveyor.pitch * conveyor.cols, 0.5 * conveyor.pitch * conveyor.rows)
            self.flow.check_on_section(half, conveyor.pitch)
            if self.flow.speed > self.controller.v_max:
                raise ScenarioError(
                    f"flow.speed = {self.flow.speed:g}: above controller.v_max = {self.controller.v_max:g}, the "
                    "plans would ask more than the controllers may command; allowed: ≤ controller.v_max"
                )
            if self.controller.model != "holonomic":
                raise ScenarioError(
                    f"controller.model = {self.controller.model!r}: a flow's plans move parcels sideways at a set "
                    "heading; allowed: 'holonomic' with [flow]"
                )
        too_long = len(self.name) > 100 or len(self.name.encode()) > NAME_BYTES
        if not _NAME.fullmatch(self.name) or self.name in (".", "..") or too_long:
            raise ScenarioError(
                f"name = {self.name!r}: allowed: letters, digits, spaces and . _ + - "
                f"(no path separators), starting with a letter or digit, at most 100 characters and "
                f"{NAME_BYTES} bytes in UTF-8 (run folders are named after it, and a folder name holds 255 bytes)"
            )
        if self.plant.kind == "contact" and self.plant.dynamics != "kinematic":
            raise ScenarioError(
                f"plant.dynamics = {self.plant.dynamics!r}: has no effect on the contact plant (its friction is "
                "MuJoCo's); allowed: with plant.kind = 'kinematic' (twin compare: add --plant kinematic)"
            )
        if self.plant.kind == "contact":
            ts, dt = self.controller.ts, self.conveyor.timestep
            n = round(ts / dt)
            if n < 1 or abs(n * dt - ts) > 1e-9 * ts:
                raise ScenarioError(
                    f"conveyor.timestep = {dt}: must divide controller.ts = {ts} exactly; "
                    f"allowed: e.g. {ts / max(n, 1):g}"
                )

    @property
    def substeps(self) -> int:
        """Physics steps per control step, Ts / dt (checked to be whole for the contact plant)."""
        return round(self.controller.ts / self.conveyor.timestep)

    @property
    def parcel_list(self) -> tuple[ParcelConfig, ...]:
        """Every parcel with its reference: the [[parcels]] entries, or [parcel] following [reference]."""
        if self.parcels:
            return self.parcels
        return (dataclasses.replace(self.parcel, reference=self.reference),)

    def parcel_label(self, j: int) -> str:
        """How messages name parcel j: `parcel` alone, or `parcels[j]`."""
        return f"parcels[{j}]" if self.parcels else "parcel"

    def reference_label(self, j: int) -> str:
        """How messages name parcel j's reference table."""
        return f"parcels[{j}].reference" if self.parcels else "reference"

    def to_dict(self) -> dict[str, Any]:
        """Plain nested tables (JSON-ready) that `from_dict` turns back into this scenario."""
        data = dataclasses.asdict(self)
        if self.flow.on:
            for table in ("parcel", "parcels", "reference"):
                data.pop(table)
            return data
        data.pop("flow")
        if self.parcels:
            data.pop("parcel")
            data.pop("reference")
        else:
            data.pop("parcels")
            data["parcel"].pop("reference")  # the single parcel follows [reference]
        return data
