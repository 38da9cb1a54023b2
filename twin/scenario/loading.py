"""Reading scenarios: built-in names or TOML files, overrides, and validation into a `Scenario`.

Overrides are applied to the raw tables before validation, so an override is checked exactly like
a file value. `from_dict` is pure: it resolves relative file paths against the folder it is given
and validates; nothing is read until `twin.setup.prepare`.
"""

from __future__ import annotations

import json
import tomllib
from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from twin.errors import ScenarioError
from twin.fields import build
from twin.inputs import read_text
from twin.registry import CONTROLLERS
from twin.scenario.reference_config import REFERENCE_KEYS
from twin.scenario.schema import Scenario
from twin.scenario.toml import read_literal

PATH_KEYS = ("path", "mesh")  # string values that name files
DEFAULT_SCENARIO = "conveyor"
Overrides = Mapping[str, Any] | Sequence[str] | None


def builtin_dir() -> Path:
    """The folder of the scenarios shipped inside the package (relative paths in them resolve here)."""
    return Path(str(resources.files("twin.scenarios")))


def builtin_names() -> list[str]:
    """Names of the scenarios shipped inside the package."""
    return sorted(p.name.removesuffix(".toml") for p in builtin_dir().iterdir() if p.name.endswith(".toml"))


def read_toml(path: Path, what: str) -> dict[str, Any]:
    """A TOML file's tables, with one-line errors for a missing, unreadable or malformed file."""
    text = read_text(path, f"{what} {str(path)!r}")
    try:
        return json.loads(text) if path.suffix == ".json" else tomllib.loads(text)
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        kind = "JSON" if path.suffix == ".json" else "TOML"
        raise ScenarioError(f"{what} {str(path)!r}: invalid {kind} ({str(exc).splitlines()[0]})") from None
    except RecursionError:
        raise ScenarioError(f"{what} {str(path)!r}: nested too deeply to read") from None


def load_raw(source: str | Path) -> tuple[dict[str, Any], Path]:
    """The raw tables of a built-in name, a TOML file or a run's scenario.json, and the folder paths resolve against."""
    if not isinstance(source, (str, Path)):
        raise ScenarioError(f"scenario {source!r}: expected a built-in name or a file path (str)")
    source = str(source)
    if source in builtin_names():
        return read_toml(builtin_dir() / f"{source}.toml", "scenario"), builtin_dir()
    path = Path(source)
    if not path.is_file():
        raise ScenarioError(f"scenario {source!r}: neither a built-in ({', '.join(builtin_names())}) nor a TOML file")
    raw = read_toml(path, "scenario")
    if not isinstance(raw, dict):
        raise ScenarioError(f"scenario {source!r}: expected a table of tables")
    return raw, path.resolve().parent


def parse_override(item: str) -> tuple[list[str], Any]:
    """`section.key=value` → (["section", "key"], value); value is TOML, else a plain string."""
    name, sep, text = item.partition("=")
    if not sep or not name.strip():
        raise ScenarioError(f"--set {item!r}: expected KEY=VALUE, e.g. plant.noise_variance=0")
    return [part.strip() for part in name.split(".")], read_literal(text)


def _pairs(overrides: Overrides) -> list[tuple[str, list[str], Any]]:
    """(label, key parts, value) of each override: `KEY=VALUE` strings (TOML values) or a mapping (Python values)."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        out = []
        for name, value in overrides.items():
            if not isinstance(name, str) or not name.strip():
                raise ScenarioError(f"override {name!r}: expected a key such as 'plant.kind'")
            out.append((f"{name}={value!r}", [p.strip() for p in name.split(".")], value))
        return out
    if isinstance(overrides, (str, bytes)) or not isinstance(overrides, (list, tuple)):
        raise ScenarioError(f"overrides {overrides!r}: expected a mapping or a list of KEY=VALUE strings")
    for item in overrides:
        if not isinstance(item, str):
            raise ScenarioError(f"override {item!r}: expected a KEY=VALUE string")
    return [(item, *parse_override(item)) for item in overrides]


def apply_overrides(raw: dict[str, Any], overrides: Overrides) -> dict[str, Any]:
    """A copy of `raw` with each override set (sections are created as needed).

    An integer part indexes an array of tables: `parcels.1.mass=3` sets the second [[parcels]] entry.
    File paths in overrides are relative to the current folder, whereas paths inside a scenario
    file are relative to that file, so override paths are made absolute here.
    """
    out = _deep_copy(raw)
    for label, keys, value in _pairs(overrides):
        table: Any = out
        for i, part in enumerate(keys[:-1]):
            table = _descend(table, part, label, ".".join(keys[: i + 1]))
        if keys[-1] in PATH_KEYS and isinstance(value, str) and value:
            value = str(Path(value).resolve())
        if isinstance(table, list):
            raise ScenarioError(f"--set {label!r}: {'.'.join(keys)} is a table; set one of its keys")
        table[keys[-1]] = _deep_copy(value)
    return out


def _descend(table: Any, part: str, label: str, where: str) -> Any:
    """The sub-table `part` of a table, or entry `part` of an array of tables (created when missing)."""
    if isinstance(table, list):
        if not part.isdigit() or int(part) >= len(table):
            raise ScenarioError(f"--set {label!r}: {where}: allowed: an index 0..{len(table) - 1}")
        return table[int(part)]
    nxt = table.setdefault(part, {})
    if not isinstance(nxt, (dict, list)):
        raise ScenarioError(f"--set {label!r}: {where} is a value, not a table")
    return nxt


def _deep_copy(raw: Any) -> Any:
    if isinstance(raw, dict):
        return {k: _deep_copy(v) for k, v in raw.items()}
    if isinstance(raw, (list, tuple)):
        return [_deep_copy(v) for v in raw]
    return raw


def _hoist_controller_shorthands(raw: dict[str, Any]) -> None:
    """`controller.<key>` of the selected kind's table is a shorthand for `controller.<kind>.<key>`.

    A shorthand wins over the same key in the kind's table, so `--set controller.q=[...]` changes
    the weights of whichever controller runs. The keys come from each kind's registered table.
    """
    ctrl = raw.get("controller")
    if not isinstance(ctrl, dict):
        return
    kind = ctrl.get("kind", "lmpc")
    entry = CONTROLLERS.get(kind) if isinstance(kind, str) else None
    if entry is None or entry.table is None:
        return  # build() reports the bad kind
    import dataclasses

    for name in [f.name for f in dataclasses.fields(entry.table)]:
        if name in ctrl and not isinstance(ctrl[name], dict):
            table = ctrl.setdefault(kind, {})
            if not isinstance(table, dict):
                return
            table[name] = ctrl.pop(name)


def _check_parcel_tables(raw: dict[str, Any]) -> None:
    """[parcel] follows [reference]; [[parcels]] entries carry their own, so the top-level ones cannot apply."""
    if isinstance(raw.get("flow"), dict):
        if raw["flow"].get("task", "none") == "none":
            raise ScenarioError("flow.task: missing; a [flow] table needs task = 'singulate' or 'sort'")
        for table in ("parcel", "parcels", "reference"):
            if table in raw:
                raise ScenarioError(
                    f"{table}: this scenario has [flow], whose arrivals replace [parcel], [[parcels]] and [reference]; "
                    "allowed: parcel sizes and paths through flow.sizes, flow.outlet or flow.exits"
                )
    if isinstance(raw.get("parcel"), dict) and "reference" in raw["parcel"]:
        raise ScenarioError("parcel.reference: unknown key; the single [parcel] follows the top-level [reference]")
    parcels = raw.get("parcels")
    if isinstance(parcels, list) and parcels:
        for table in ("parcel", "reference"):
            if table in raw:
                raise ScenarioError(
                    f"{table}: this scenario has [[parcels]], so [{table}] would have no effect; "
                    f"set parcels.N.{'reference.' if table == 'reference' else ''}<key> instead "
                    f"(e.g. parcels.0.{'reference.points' if table == 'reference' else 'mass'})"
                )
        for i, entry in enumerate(parcels):
            if isinstance(entry, dict) and "reference" not in entry:
                raise ScenarioError(f"parcels[{i}].reference: missing; each [[parcels]] entry needs its own reference")


def _check_overrides_take_effect(scenario: Scenario, overrides: Overrides) -> None:
    """An override of a reference key its kind does not read is refused: it would silently do nothing.

    (A file may hold keys for other kinds, so that switching `kind` with an override works.)
    """
    for label, keys, _ in _pairs(overrides):
        if keys[0] == "reference" and len(keys) == 2:
            ref, where = scenario.reference, "reference"
        elif keys[0] == "parcels" and len(keys) == 4 and keys[2] == "reference" and keys[1].isdigit():
            ref, where = scenario.parcels[int(keys[1])].reference, f"parcels.{keys[1]}.reference"
        else:
            continue
        if keys[-1] not in REFERENCE_KEYS[ref.kind]:
            readers = [k for k, used in REFERENCE_KEYS.items() if keys[-1] in used]
            raise ScenarioError(
                f"--set {label!r}: has no effect with {where}.kind = {ref.kind!r}; "
                f"allowed: with kind = {' or '.join(readers)}"
            )


def _resolve_paths(raw: Any, base: Path) -> None:
    """Make the file paths of every table absolute against `base` (pure string work, no I/O)."""
    if isinstance(raw, dict):
        for name, value in raw.items():
            if name in PATH_KEYS and isinstance(value, str) and value and not Path(value).is_absolute():
                raw[name] = str(base / value)
            else:
                _resolve_paths(value, base)
    elif isinstance(raw, list):
        for value in raw:
            _resolve_paths(value, base)


def from_dict(raw: Mapping[str, Any], base_dir: Path | str = ".") -> Scenario:
    """Validate raw tables into a Scenario; relative file paths resolve against `base_dir`."""
    if not isinstance(raw, Mapping):
        raise ScenarioError(f"scenario: expected a table of tables, got {type(raw).__name__}")
    data = _deep_copy(dict(raw))
    _hoist_controller_shorthands(data)
    _check_parcel_tables(data)
    _resolve_paths(data, Path(base_dir).absolute())
    return build(Scenario, data)


def load_scenario(source: str = DEFAULT_SCENARIO, overrides: Overrides = None) -> Scenario:
    """A built-in name or TOML path with overrides applied, validated.

    `overrides` is a mapping {"plant.kind": "kinematic", "reference.points": 120} of Python values,
    or a list of `KEY=VALUE` strings as `--set` takes them (VALUE read as TOML).
    """
    raw, base = load_raw(source)
    scenario = from_dict(apply_overrides(raw, overrides), base)
    _check_overrides_take_effect(scenario, overrides)
    return scenario
