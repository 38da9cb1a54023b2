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
    points: int = spec(800, lo=2, hi=1_000_000, doc="run length in control steps (csv: set by the file)")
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
    lmpc: LmpcConfig = spec(LmpcConfig())
    nmpc: NmpcConfig = spec(NmpcConfig())

    @property
    def selected(self) -> LmpcConfig | NmpcConfig:
        """The table of the controller that runs."""
        return self.lmpc if self.kind == "lmpc" else self.nmpc


@dataclass(frozen=True)
class PlantConfig:
    """What the controller drives: the paper's kinematic model with noise (Eq. 7)."""

    kind: str = spec("kinematic", choices=("kinematic",), doc="plant")
    noise_variance: float = spec(0.0011, lo=0.0, hi=1e3, doc="σ² of the scalar disturbance w (Eq. 7); 0 disables")


@dataclass(frozen=True)
class Scenario:
    """One fully validated experiment."""

    name: str = spec("scenario", doc="label used in outputs")
    seed: int = spec(0, lo=0, hi=2**63 - 1, doc="seed of every random draw")
    description: str = spec("", doc="free text")
    reference: ReferenceConfig = spec(ReferenceConfig())
    controller: ControllerConfig = spec(ControllerConfig())
    plant: PlantConfig = spec(PlantConfig())
    base_dir: str = dataclasses.field(default=".", init=False, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain nested tables (JSON-ready), as stored with every run."""
        data = dataclasses.asdict(self)
        data.pop("base_dir")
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

    File paths given on the command line are relative to the current folder, whereas paths inside
    a scenario file are relative to that file, so override paths are made absolute here.
    """
    out = _deep_copy(raw)
    for item in overrides:
        keys, value = parse_override(item)
        table = out
        for i, key in enumerate(keys[:-1]):
            nxt = table.setdefault(key, {})
            if not isinstance(nxt, dict):
                raise ScenarioError(f"--set {item!r}: {'.'.join(keys[: i + 1])} is a value, not a table")
            table = nxt
        if keys[-1] in PATH_KEYS and isinstance(value, str) and value:
            value = str(Path(value).resolve())
        table[keys[-1]] = value
    return out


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
    for key in ("q", "r", "solver", "formulation", "r_delta", "rk4_steps", "max_iter"):
        if key in ctrl:
            table = ctrl.setdefault(kind, {})
            if not isinstance(table, dict):
                return
            table[key] = ctrl.pop(key)


def from_dict(raw: dict[str, Any], base_dir: Path = Path(".")) -> Scenario:
    """Validate raw tables into a Scenario."""
    raw = _deep_copy(raw)
    _hoist_controller_shorthands(raw)
    ref = raw.get("reference")
    if isinstance(ref, dict) and ref.get("kind") == "csv" and "points" in ref:
        raise ScenarioError("reference.points: not used with kind = csv; the CSV's time span sets the run length")
    scenario = build(Scenario, raw)
    _check_solver(scenario.controller)
    object.__setattr__(scenario, "base_dir", str(base_dir))
    _check_reference(scenario)
    return scenario


def _check_reference(scenario: Scenario) -> None:
    """Build the reference once so a missing CSV or an impossible route fails before any run starts."""
    from twin.reference import build_reference  # reference.py imports this module's dataclasses

    build_reference(scenario.reference, scenario.controller.ts, Path(scenario.base_dir))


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
