"""Scenarios: TOML files (or built-in names) validated into frozen dataclasses.

A scenario names the reference, the controller and the plant. `--set section.key=value` overrides
are applied to the raw tables before validation, so an override is checked exactly like a file value.
"""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from twin.config import build, spec
from twin.errors import ScenarioError

NMPC_SOLVERS = ("sqpmethod", "ipopt", "fatrop")
PATH_KEYS = ("path", "mesh")  # string values that name files


@dataclass(frozen=True)
class ReferenceConfig:
    """Which path the parcel must follow; shapes are scaled into `size` around `center` [m]."""

    kind: str = spec("figure8", choices=("figure8", "circle", "route", "csv"), doc="reference shape")
    points: int = spec(
        800,
        lo=2,
        hi=1_000_000,
        doc="run length in control steps (csv: the file's time span sets it)",
    )
    path: str = spec("", doc="CSV file with header t,x,y[,theta] (kind = csv)")
    center: tuple[float, ...] = spec((0.0, 0.0), length=2, doc="shape centre [m]")
    size: tuple[float, ...] = spec((20.0, 10.0), length=2, lo=0.0, lo_open=True, doc="shape extent (width, height) [m]")
    laps: float = spec(1.0, lo=0.0, lo_open=True, hi=100.0, doc="laps of figure8/circle over the run")
    turn_radius: float = spec(2.0, lo=0.0, lo_open=True, doc="route fillet radius [m]")
    waypoints: tuple[tuple[float, ...], ...] = spec(
        (), item_length=2, doc="route corners [[x, y], ...]; empty: a U route filling size"
    )

    def __post_init__(self) -> None:
        if self.kind == "csv" and not self.path:
            raise ScenarioError("reference.path: missing; kind = csv needs a CSV file with header t,x,y[,theta]")
        if self.waypoints and len(self.waypoints) < 2:
            raise ScenarioError(
                f"reference.waypoints: {len(self.waypoints)} point(s); allowed: at least 2 [[x, y], ...]"
            )


@dataclass(frozen=True)
class LmpcConfig:
    """Linear MPC (paper Eq. 5); defaults are the paper's Sec. III-A weights."""

    q: tuple[float, ...] = spec((1e3, 1e3, 1e3), length=3, lo=0.0, doc="state-error weights (x, y, θ)")
    r: tuple[float, ...] = spec((0.1, 1e-3), length=2, lo=0.0, doc="input weights (v, ω)")
    solver: str = spec("piqp", doc="any installed qpsolvers backend")
    formulation: str = spec(
        "paper",
        choices=("paper", "tracking", "delta_u"),
        doc="paper: linearised at the previous point; tracking: along the reference; delta_u: tracking with R on Δu",
    )
    r_delta: tuple[float, ...] = spec((1.0, 0.1), length=2, lo=0.0, doc="Δu weights (v, ω) for formulation = delta_u")


@dataclass(frozen=True)
class NmpcConfig:
    """Nonlinear MPC (paper Eq. 6); defaults are the paper's Sec. III-B weights."""

    q: tuple[float, ...] = spec((100.0, 100.0, 80.0), length=3, lo=0.0, doc="state-error weights (x, y, θ)")
    r: tuple[float, ...] = spec((1.0, 1.0), length=2, lo=0.0, doc="input weights (v, ω)")
    solver: str = spec("sqpmethod", choices=NMPC_SOLVERS, doc="sqpmethod (qrqp, fast) | ipopt (reference) | fatrop")
    rk4_steps: int = spec(1, lo=1, hi=50, doc="RK4 steps per shooting interval")
    max_iter: int = spec(100, lo=1, hi=10_000, doc="solver iteration limit")


@dataclass(frozen=True)
class ControllerConfig:
    """The controller shared settings (Table I) plus one table per controller kind."""

    kind: str = spec("lmpc", choices=("lmpc", "nmpc"), doc="controller")
    ts: float = spec(0.05, lo=0.0, lo_open=True, hi=1.0, doc="control period Ts [s]")
    horizon: int = spec(5, lo=1, hi=200, doc="prediction horizon Hp [steps]")
    v_max: float = spec(10.0, lo=0.0, lo_open=True, doc="speed bound [m/s]")
    omega_max: float = spec(4.0, lo=0.0, lo_open=True, doc="turn-rate bound [rad/s]")
    time_budget_ms: float = spec(
        0.0, lo=0.0, hi=1e6, doc="a solve slower than this counts as failed and falls back [ms]; 0: no budget"
    )
    lmpc: LmpcConfig = spec(LmpcConfig())
    nmpc: NmpcConfig = spec(NmpcConfig())


@dataclass(frozen=True)
class PlantConfig:
    """What the controller drives: the kinematic model with noise (Eq. 7) or the MuJoCo contact twin."""

    kind: str = spec("kinematic", choices=("kinematic", "contact"), doc="plant")
    noise_variance: float = spec(
        0.0011, lo=0.0, hi=1e3, doc="σ² of the scalar disturbance w (Eq. 7, kinematic plant); 0 disables"
    )


@dataclass(frozen=True)
class ConveyorConfig:
    """The roller grid and its physics; defaults are a 2 m × 2 m surface of 50 mm rollers at 0.1 m pitch."""

    rows: int = spec(20, lo=1, hi=400, doc="roller rows (along y)")
    cols: int = spec(20, lo=1, hi=400, doc="roller columns (along x)")
    pitch: float = spec(0.1, lo=0.0, lo_open=True, hi=10.0, doc="distance between roller centres [m]")
    roller_radius: float = spec(0.025, lo=0.0, lo_open=True, hi=1.0, doc="roller radius [m]")
    roller_length: float = spec(0.06, lo=0.0, lo_open=True, hi=10.0, doc="roller length along its axis [m] (≤ pitch)")
    roller_shape: str = spec("capsule", choices=("capsule", "cylinder"), doc="roller collision shape")
    roller_mass: float = spec(0.3, lo=0.0, lo_open=True, hi=100.0, doc="mass of one roller [kg]")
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
    sleep: bool = spec(True, doc="let idle rollers sleep (MuJoCo island sleeping)")

    def __post_init__(self) -> None:
        if self.roller_length > self.pitch:
            raise ScenarioError(
                f"conveyor.roller_length = {self.roller_length}: longer than the pitch; allowed: ≤ pitch ({self.pitch})"
            )


@dataclass(frozen=True)
class ParcelConfig:
    """A free body moved only by friction: a box, or a mesh whose mass properties trimesh computes."""

    size: tuple[float, ...] = spec((0.3, 0.2, 0.15), length=3, lo=0.0, lo_open=True, doc="box edges (x, y, z) [m]")
    mass: float = spec(5.0, lo=0.0, lo_open=True, hi=1e4, doc="mass [kg]")
    friction: float = spec(1.0, lo=0.0, lo_open=True, hi=10.0, doc="sliding friction coefficient")
    mesh: str = spec("", doc="STL/OBJ file; when set it replaces the box (size is then unused)")
    mesh_scale: float = spec(1.0, lo=0.0, lo_open=True, doc="factor from mesh units to metres")
    reference: ReferenceConfig = spec(ReferenceConfig(), doc="this parcel's own path ([[parcels]] only)")


@dataclass(frozen=True)
class FaultsConfig:
    """Faults a real conveyor has: dead rollers, stuck steering, a noisy and late pose measurement."""

    dead_rollers: float | tuple[tuple[int, ...], ...] = spec(
        0.0, lo=0.0, hi=1.0, item_length=2, doc="fraction of rollers dead (drawn with the seed), or [[row, col], ...]"
    )
    dead_mode: str = spec(
        "free", choices=("free", "stuck"), doc="a dead spin motor free-wheels, or its roller is seized (brakes)"
    )
    stuck_steering: tuple[tuple[float, ...], ...] = spec(
        (), item_length=3, doc="[[row, col, angle_rad], ...] rollers whose steering is stuck at an angle"
    )
    known: bool = spec(True, doc="the IK knows the faults: skips dead rollers, spins stuck ones along their angle")
    pose_noise: tuple[float, ...] = spec(
        (0.0, 0.0, 0.0), length=3, lo=0.0, doc="pose measurement noise σ (x, y, θ) [m, m, rad]"
    )
    pose_delay: int = spec(0, lo=0, hi=1000, doc="pose measurement delay [control steps]")

    @property
    def any(self) -> bool:
        """Whether any fault is injected."""
        return bool(self.dead_rollers) or bool(self.stuck_steering) or any(self.pose_noise) or self.pose_delay > 0


@dataclass(frozen=True)
class Scenario:
    """One fully validated experiment."""

    name: str = spec("scenario", doc="label used in outputs")
    seed: int = spec(0, lo=0, hi=2**63 - 1, doc="seed of every random draw")
    description: str = spec("", doc="free text")
    reference: ReferenceConfig = spec(ReferenceConfig())
    controller: ControllerConfig = spec(ControllerConfig())
    plant: PlantConfig = spec(PlantConfig())
    conveyor: ConveyorConfig = spec(ConveyorConfig())
    parcel: ParcelConfig = spec(ParcelConfig())
    parcels: tuple[ParcelConfig, ...] = spec((), doc="several parcels, each with its own [parcels.reference]")
    faults: FaultsConfig = spec(FaultsConfig())
    base_dir: str = dataclasses.field(default=".", init=False, compare=False)
    warnings: tuple[str, ...] = dataclasses.field(default=(), init=False, compare=False)

    @property
    def parcel_list(self) -> tuple[ParcelConfig, ...]:
        """Every parcel with its reference: the [[parcels]] entries, or [parcel] following [reference]."""
        if self.parcels:
            return self.parcels
        return (dataclasses.replace(self.parcel, reference=self.reference),)

    def to_dict(self) -> dict[str, Any]:
        """Plain nested tables (JSON-ready) that `from_dict` turns back into this scenario."""
        data = dataclasses.asdict(self)
        data.pop("base_dir")
        data.pop("warnings")
        if self.parcels:
            data.pop("parcel")
        else:
            data.pop("parcels")
            data["parcel"].pop("reference")  # the single parcel follows [reference]
        return data


def builtin_names() -> list[str]:
    """Names of the scenarios shipped inside the package."""
    return sorted(
        p.name.removesuffix(".toml") for p in resources.files("twin.scenarios").iterdir() if p.name.endswith(".toml")
    )


def load_raw(source: str) -> tuple[dict[str, Any], Path]:
    """The raw tables of a built-in name or a TOML path, and the folder relative paths resolve against."""
    if source in builtin_names():
        text = resources.files("twin.scenarios").joinpath(f"{source}.toml").read_text()
        base = Path.cwd()
    else:
        path = Path(source)
        if not path.is_file():
            raise ScenarioError(
                f"scenario {source!r}: neither a built-in ({', '.join(builtin_names())}) nor a TOML file"
            )
        text = path.read_text()
        base = path.resolve().parent
    try:
        return tomllib.loads(text), base
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"scenario {source!r}: invalid TOML ({exc})") from None


def parse_override(item: str) -> tuple[list[str], Any]:
    """`section.key=value` → (["section", "key"], value); value is TOML, else a plain string."""
    key, sep, text = item.partition("=")
    if not sep or not key.strip():
        raise ScenarioError(f"--set {item!r}: expected KEY=VALUE, e.g. plant.noise_variance=0")
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        value = text
    return [part.strip() for part in key.split(".")], value


def apply_overrides(raw: dict[str, Any], overrides: Sequence[str]) -> dict[str, Any]:
    """A copy of `raw` with each `section.key=value` set (sections are created as needed).

    An integer part indexes an array of tables: `parcels.1.mass=3` sets the second [[parcels]] entry.
    File paths given on the command line are relative to the current folder, whereas paths inside
    a scenario file are relative to that file, so override paths are made absolute here.
    """
    out = _deep_copy(raw)
    for item in overrides:
        keys, value = parse_override(item)
        table: Any = out
        for i, key in enumerate(keys[:-1]):
            table = _descend(table, key, item, ".".join(keys[: i + 1]))
        if keys[-1] in PATH_KEYS and isinstance(value, str) and value:
            value = str(Path(value).resolve())
        if isinstance(table, list):
            raise ScenarioError(f"--set {item!r}: {'.'.join(keys)} is a table; set one of its keys")
        table[keys[-1]] = value
    return out


def _descend(table: Any, key: str, item: str, where: str) -> Any:
    """The sub-table `key` of a table, or entry `key` of an array of tables (created when missing)."""
    if isinstance(table, list):
        if not key.isdigit() or int(key) >= len(table):
            raise ScenarioError(f"--set {item!r}: {where}: allowed: an index 0..{len(table) - 1}")
        return table[int(key)]
    nxt = table.setdefault(key, {})
    if not isinstance(nxt, (dict, list)):
        raise ScenarioError(f"--set {item!r}: {where} is a value, not a table")
    return nxt


def _deep_copy(raw: Any) -> Any:
    if isinstance(raw, dict):
        return {k: _deep_copy(v) for k, v in raw.items()}
    if isinstance(raw, list):
        return [_deep_copy(v) for v in raw]
    return raw


def _hoist_controller_shorthands(raw: dict[str, Any]) -> None:
    """`controller.q|r|solver|...` are shorthands for the table of the selected `controller.kind`.

    A shorthand wins over the same key in the kind's table, so `--set controller.q=[...]` changes
    the weights of whichever controller runs.
    """
    ctrl = raw.get("controller")
    if not isinstance(ctrl, dict):
        return
    kind = ctrl.get("kind", "lmpc")
    if kind not in ("lmpc", "nmpc"):
        return  # build() reports the bad kind
    table_cls = LmpcConfig if kind == "lmpc" else NmpcConfig
    for key in [f.name for f in dataclasses.fields(table_cls)]:
        if key in ctrl:
            table = ctrl.setdefault(kind, {})
            if not isinstance(table, dict):
                return
            table[key] = ctrl.pop(key)


def from_dict(raw: dict[str, Any], base_dir: Path = Path(".")) -> Scenario:
    """Validate raw tables into a Scenario."""
    raw = _deep_copy(raw)
    _hoist_controller_shorthands(raw)
    _check_parcel_tables(raw)
    scenario = build(Scenario, raw)
    _check_solver(scenario.controller)
    object.__setattr__(scenario, "base_dir", str(base_dir))
    from twin.preflight import preflight  # it builds references, whose module imports this one

    object.__setattr__(scenario, "warnings", tuple(preflight(scenario)))
    return scenario


def _check_parcel_tables(raw: dict[str, Any]) -> None:
    """[parcel] follows [reference]; each [[parcels]] entry carries its own reference."""
    if isinstance(raw.get("parcel"), dict) and "reference" in raw["parcel"]:
        raise ScenarioError("parcel.reference: unknown key; the single [parcel] follows the top-level [reference]")
    parcels = raw.get("parcels")
    if isinstance(parcels, list) and parcels:
        if "parcel" in raw:
            raise ScenarioError("parcels: given together with [parcel]; use [[parcels]] alone for several parcels")
        for i, entry in enumerate(parcels):
            if isinstance(entry, dict) and "reference" not in entry:
                raise ScenarioError(f"parcels[{i}].reference: missing; each [[parcels]] entry needs its own reference")


def _check_solver(ctrl: ControllerConfig) -> None:
    import qpsolvers

    if ctrl.lmpc.solver not in qpsolvers.available_solvers:
        raise ScenarioError(
            f"controller.lmpc.solver = {ctrl.lmpc.solver!r}: not an installed qpsolvers backend; "
            f"allowed: one of {'|'.join(sorted(qpsolvers.available_solvers))}"
        )


def load_scenario(source: str = "paper", overrides: Sequence[str] = ()) -> Scenario:
    """Load a built-in name or TOML path, apply `--set` overrides, validate."""
    raw, base = load_raw(source)
    return from_dict(apply_overrides(raw, overrides), base)
