"""Sweep files: a base scenario, `[axes]` whose product is run, and seeded `[sample]` draws.

    base = "conveyor"
    set = { "plant.kind" = "kinematic" }          # fixed overrides (optional)
    [axes]
    "parcel.mass" = [3.0, 5.0, 8.0]
    seed = [1, 2, 3]
    [sample]
    n = 8
    seed = 0
    "parcel.friction" = { uniform = [0.6, 1.2] }

`load_sweep` expands the file into variants and prepares every one of them (the same checks a run
makes), so a sweep never starts on a variant that cannot run.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ScenarioError
from twin.scenario import load_raw
from twin.scenario.loading import apply_overrides, from_dict, read_toml
from twin.scenario.toml import toml_literal
from twin.setup import prepare

DISTRIBUTIONS = ("uniform", "loguniform", "normal", "integers", "choice")
MAX_VARIANTS = 100_000
_TOP_KEYS = {"base", "name", "set", "axes", "sample"}


@dataclass(frozen=True)
class Variant:
    """One point of a sweep: its stable id and the values it sets (key → value)."""

    id: str
    values: dict[str, Any]

    @property
    def overrides(self) -> list[str]:
        return [f"{key}={toml_literal(value)}" for key, value in self.values.items()]


@dataclass(frozen=True)
class Sweep:
    """A validated sweep: base scenario, fixed overrides, the axis keys and every variant."""

    base: str
    name: str
    fixed: dict[str, Any]
    axes: tuple[str, ...]
    variants: tuple[Variant, ...]

    def overrides(self, variant: Variant) -> list[str]:
        """The fixed overrides, then the variant's own."""
        return [f"{key}={toml_literal(value)}" for key, value in self.fixed.items()] + variant.overrides


def builtin_sweeps() -> list[str]:
    """Names of the sweeps shipped inside the package (`twin sweep NAME`)."""
    return sorted(p.name.removesuffix(".toml") for p in _builtin_dir().iterdir() if p.name.endswith(".toml"))


def _builtin_dir() -> Path:
    return Path(str(resources.files("twin.sweep") / "builtin"))


def _variant_id(base: str, values: dict[str, Any]) -> str:
    text = json.dumps({"base": base, "values": values}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:10]


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _same(value: Any) -> str:
    """A canonical form: 1 and 1.0 are the same axis value (they make the same scenario)."""
    if _number(value):
        return repr(float(value))
    if isinstance(value, list):
        return "[" + ",".join(_same(v) for v in value) + "]"
    return json.dumps(value)


def _draw(key: str, spec: Any, rng: np.random.Generator) -> Any:
    where = f"sample.{key}"
    if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in DISTRIBUTIONS:
        raise ScenarioError(f"{where} = {spec!r}: allowed: one of {{{', '.join(DISTRIBUTIONS)} = [...]}}")
    kind, args = next(iter(spec.items()))
    if not isinstance(args, list) or not args:
        raise ScenarioError(f"{where}.{kind} = {args!r}: allowed: an array of parameters")
    if kind == "choice":
        _check_plain(f"{where}.choice", args)
        return args[int(rng.integers(len(args)))]
    if len(args) != 2 or not all(_number(a) and math.isfinite(a) for a in args):
        raise ScenarioError(f"{where}.{kind} = {args!r}: allowed: two finite numbers")
    lo, hi = args
    if kind == "normal":
        if hi < 0:
            raise ScenarioError(f"{where}.normal = {args!r}: allowed: [mean, σ ≥ 0]")
        return float(rng.normal(lo, hi))
    if lo > hi:
        raise ScenarioError(f"{where}.{kind} = {args!r}: allowed: [low, high] with low ≤ high")
    if kind == "uniform":
        return float(rng.uniform(lo, hi))
    if kind == "loguniform":
        if lo <= 0:
            raise ScenarioError(f"{where}.loguniform = {args!r}: allowed: two numbers > 0")
        return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
    if lo != int(lo) or hi != int(hi):
        raise ScenarioError(f"{where}.integers = {args!r}: allowed: two whole numbers")
    return int(rng.integers(int(lo), int(hi), endpoint=True))


def _check_plain(where: str, value: Any) -> None:
    """Refuse a table as an override value: `--set` and the variant ids take numbers, strings, booleans and arrays."""
    if isinstance(value, list):
        for i, item in enumerate(value):
            _check_plain(f"{where}[{i}]", item)
    elif not isinstance(value, (bool, int, float, str)):
        raise ScenarioError(
            f"{where} = {value!r}: allowed: a number, string, boolean or an array of them (not a table)"
        )


def _table(raw: dict[str, Any], name: str) -> dict[str, Any]:
    table = raw.get(name, {})
    if not isinstance(table, dict):
        raise ScenarioError(f"{name}: allowed: a table")
    return dict(table)


def _whole(where: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
        raise ScenarioError(f"{where} = {value!r}: allowed: integer with {lo} ≤ value ≤ {hi}")
    return value


def resolve_sweep(source: str | Path) -> Path:
    """A sweep file path, or the file of a built-in sweep name."""
    path = Path(source)
    if not path.is_file() and str(source) in builtin_sweeps():
        return _builtin_dir() / f"{source}.toml"
    return path


def load_sweep(source: str | Path, *, progress: Callable[[int, int], None] | None = None) -> Sweep:
    """Read and expand a sweep file (or built-in name), then prepare every variant (nothing runs yet)."""
    path = resolve_sweep(source)
    if not path.is_file():
        raise ScenarioError(
            f"sweep {str(source)!r}: neither a file nor a built-in sweep ({', '.join(builtin_sweeps())})"
        )
    raw = read_toml(path, "sweep")
    for name in raw:
        if name not in _TOP_KEYS:
            raise ScenarioError(f"{name}: unknown sweep key; allowed: {', '.join(sorted(_TOP_KEYS))}")
    base = raw.get("base", "conveyor")
    if not isinstance(base, str):
        raise ScenarioError(f"base = {base!r}: allowed: a built-in scenario name or a scenario file")
    if not Path(base).is_absolute() and (path.parent / base).is_file():
        base = str((path.parent / base).resolve())  # a scenario file beside the sweep
    fixed, axes, sample = _table(raw, "set"), _table(raw, "axes"), _table(raw, "sample")
    for name, values in axes.items():
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"axes.{name} = {values!r}: allowed: a non-empty array of values")
        _check_plain(f"axes.{name}", values)
        seen: dict[str, Any] = {}
        for value in values:
            if _same(value) in seen:
                raise ScenarioError(
                    f"axes.{name} = {values!r}: {toml_literal(value)} repeats {toml_literal(seen[_same(value)])}; "
                    "allowed: distinct values"
                )
            seen[_same(value)] = value
    n = _whole("sample.n", sample.pop("n", 0 if not sample else 1), 0, MAX_VARIANTS)
    if n == 0 and any(k != "seed" for k in sample):
        raise ScenarioError("sample.n = 0: the [sample] table names distributions; allowed: n ≥ 1")
    for name, value in fixed.items():
        _check_plain(f"set.{name}", value)
    for name in axes:
        if name in fixed:
            raise ScenarioError(f"axes.{name}: also set in `set`; allowed: a key in one of them")
    rng = np.random.default_rng(_whole("sample.seed", sample.pop("seed", 0), 0, 2**63 - 1))
    count = math.prod(len(v) for v in axes.values()) * max(n, 1)
    if count > MAX_VARIANTS:
        raise ScenarioError(f"sweep {str(path)!r}: {count} variants; allowed: at most {MAX_VARIANTS}")
    draws = [{name: _draw(name, spec, rng) for name, spec in sample.items()} for _ in range(n)] or [{}]
    names = list(axes)
    variants = []
    for point in itertools.product(*(axes[k] for k in names)):
        for draw in draws:
            values = {**dict(zip(names, point, strict=True)), **draw}
            variants.append(Variant(_variant_id(base, {**fixed, **values}), values))
    sweep = Sweep(
        base=base,
        name=str(raw.get("name", path.stem)),
        fixed=fixed,
        axes=tuple(names + list(sample)),
        variants=tuple(variants),
    )
    _validate(sweep, progress)
    return sweep


def _validate(sweep: Sweep, progress: Callable[[int, int], None] | None) -> None:
    """Prepare every variant as its run will (references and meshes are built once per distinct table)."""
    raw, base_dir = load_raw(sweep.base)
    for i, variant in enumerate(sweep.variants):
        try:
            prepare(from_dict(apply_overrides(raw, sweep.overrides(variant)), base_dir))
        except ScenarioError as exc:
            shown = ", ".join(f"{k}={toml_literal(v)}" for k, v in variant.values.items())
            raise ScenarioError(f"variant {i} ({shown or 'base'}): {exc}") from None
        if progress is not None:
            progress(i + 1, len(sweep.variants))
