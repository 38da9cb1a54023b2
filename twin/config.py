"""Turning plain TOML tables into frozen dataclasses, with one-line errors that name the key.

Each dataclass field declares its own range or choices through `spec(...)`; `build()` walks the
type hints, so a new scenario key needs one line and inherits type, finiteness and range checks.
"""

from __future__ import annotations

import math
import types
import typing
from dataclasses import MISSING, field, fields, is_dataclass
from typing import Any

from twin.errors import ScenarioError


def spec(
    default: Any = MISSING,
    *,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    choices: tuple[str, ...] | None = None,
    length: int | None = None,
    item_length: int | None = None,
    min_length: int = 0,
    doc: str = "",
) -> Any:
    """A dataclass field with validation metadata; `doc` is the key's one-line description for the README.

    `length` fixes an array's size, `min_length` bounds it below, `item_length` fixes the size of
    each row of an array of arrays (e.g. waypoints [[x, y], ...]).
    """
    meta = {
        "lo": lo,
        "hi": hi,
        "lo_open": lo_open,
        "choices": choices,
        "length": length,
        "item_length": item_length,
        "min_length": min_length,
        "doc": doc,
    }
    return field(default=default, metadata=meta)


def _allowed(meta: dict, kind: str) -> str:
    if meta.get("choices"):
        return "one of " + "|".join(meta["choices"])
    lo, hi = meta.get("lo"), meta.get("hi")
    lo_sym = "<" if meta.get("lo_open") else "≤"
    if lo is not None and hi is not None:
        return f"{kind} with {lo} {lo_sym} value ≤ {hi}"
    if lo is not None:
        return f"{kind} {'>' if meta.get('lo_open') else '≥'} {lo}"
    if hi is not None:
        return f"{kind} ≤ {hi}"
    return kind


def _fail(where: str, value: Any, meta: dict, kind: str, why: str = "") -> typing.NoReturn:
    shown = repr(value) if isinstance(value, str) else value
    reason = f"{why}; " if why else ""
    raise ScenarioError(f"{where} = {shown}: {reason}allowed: {_allowed(meta, kind)}")


def _scalar(where: str, value: Any, tp: type, meta: dict) -> Any:
    if tp is bool:
        if not isinstance(value, bool):
            _fail(where, value, meta, "true or false", "wrong type")
        return value
    if tp is str:
        if not isinstance(value, str):
            _fail(where, value, meta, "a string", "wrong type")
        if meta.get("choices") and value not in meta["choices"]:
            _fail(where, value, meta, "string")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            _fail(where, value, meta, "integer", "wrong type")
        number: float = value
        kind = "integer"
    elif tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            _fail(where, value, meta, "number", "wrong type")
        number = float(value)
        if not math.isfinite(number):
            _fail(where, value, meta, "finite number", "not finite")
        value, kind = number, "number"
    else:  # pragma: no cover - a programming error in a dataclass, not user input
        raise TypeError(f"unsupported field type {tp} at {where}")
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is not None and (number < lo or (meta.get("lo_open") and number == lo)):
        _fail(where, value, meta, kind, "out of range")
    if hi is not None and number > hi:
        _fail(where, value, meta, kind, "out of range")
    return value


def _coerce(where: str, value: Any, tp: Any, meta: dict) -> Any:
    origin = typing.get_origin(tp)
    if isinstance(tp, types.UnionType):
        # e.g. `float | tuple[...]`: a number or an array; the value's shape picks the member
        members = typing.get_args(tp)
        for member in members:
            if (typing.get_origin(member) is tuple) == isinstance(value, (list, tuple)):
                # lo/hi bound the number; array entries are indices, checked ≥ 0 here and in context later
                inner = meta if typing.get_origin(member) is not tuple else {**meta, "lo": 0, "hi": None}
                return _coerce(where, value, member, inner)
        _fail(where, value, meta, " or ".join(_name(m) for m in members), "wrong type")
    if origin is tuple:
        args = typing.get_args(tp)
        item_tp = args[0]
        if not isinstance(value, (list, tuple)):
            _fail(where, value, meta, f"an array of {_name(item_tp)}", "wrong type")
        if meta.get("length") is not None and len(value) != meta["length"]:
            _fail(where, value, meta, f"an array of {meta['length']} {_name(item_tp)}", "wrong length")
        if len(value) < meta.get("min_length", 0):
            _fail(where, value, meta, f"an array of at least {meta['min_length']} {_name(item_tp)}", "too short")
        inner = {k: v for k, v in meta.items() if k not in ("length", "item_length", "min_length")}
        inner["length"] = meta.get("item_length")
        return tuple(_coerce(f"{where}[{i}]", v, item_tp, inner) for i, v in enumerate(value))
    if is_dataclass(tp):
        if not isinstance(value, dict):
            _fail(where, value, meta, "a table", "wrong type")
        return build(tp, value, where)
    return _scalar(where, value, tp, meta)


def _name(tp: Any) -> str:
    if typing.get_origin(tp) is tuple:
        return "arrays"
    return {float: "numbers", int: "integers", str: "strings", bool: "booleans"}.get(tp, "tables")


def build(cls: type, data: dict, where: str = "") -> Any:
    """Validate the table `data` into dataclass `cls`, rejecting unknown keys; `where` prefixes messages."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in fields(cls) if f.init}
    for key in data:
        if key not in names:
            path = f"{where}.{key}" if where else key
            raise ScenarioError(f"{path}: unknown key; allowed keys here: {', '.join(sorted(names))}")
    kwargs = {}
    for f in fields(cls):
        if not f.init:
            continue
        path = f"{where}.{f.name}" if where else f.name
        if f.name in data:
            kwargs[f.name] = _coerce(path, data[f.name], hints[f.name], dict(f.metadata))
        elif f.default is MISSING and f.default_factory is MISSING:
            raise ScenarioError(f"{path}: missing; {_allowed(dict(f.metadata), _name(hints[f.name]))}")
    return cls(**kwargs)


def describe(cls: type, prefix: str = "") -> list[tuple[str, str, str, str]]:
    """(key, default, allowed, description) for every key of `cls`, nested tables flattened with dots."""
    rows = []
    hints = typing.get_type_hints(cls)
    for f in fields(cls):
        if not f.init:
            continue
        key = f"{prefix}{f.name}"
        meta = dict(f.metadata)
        tp = hints[f.name]
        if is_dataclass(tp):
            rows += describe(tp, f"{key}.")
            continue
        item = typing.get_args(tp)[0] if typing.get_origin(tp) is tuple else tp
        if is_dataclass(item):
            rows.append((f"{key}[]", "", "array of tables", meta.get("doc", "")))
            rows += describe(item, f"{key}[].")
            continue
        if isinstance(tp, types.UnionType):
            kind = f"number, or array of [{meta.get('item_length')} integers]"
            rows.append((key, _shown(f.default), _allowed({**meta, "choices": None}, kind), meta.get("doc", "")))
            continue
        if typing.get_origin(tp) is tuple:
            count = f"{meta['length']} " if meta.get("length") else ""
            kind = f"array of {count}{_name(item)}"
            if typing.get_origin(item) is tuple:
                kind = f"array of [{meta.get('item_length')} numbers]"
        else:
            kind = _name(tp).removesuffix("s")
        rows.append((key, _shown(f.default), _allowed(meta, kind), meta.get("doc", "")))
    return rows


def _shown(default: Any) -> str:
    """A default as it would be written in TOML."""
    if isinstance(default, bool):
        return str(default).lower()
    if isinstance(default, str):
        return f'"{default}"'
    if isinstance(default, tuple):
        return "[" + ", ".join(_shown(v) for v in default) + "]"
    return str(default)
