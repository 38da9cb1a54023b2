"""Validated configuration dataclasses: every field declares its range, and the class checks itself.

A config class derives from `Checked` and declares each field with `spec(...)`. Its `__post_init__`
checks every value against the field's type and range and then runs the class's own cross-field
`check`, so a dataclass built from a TOML table (`build`), directly, or with `dataclasses.replace`
passes the same checks and fails with the same one-line `ScenarioError` naming the key.
"""

from __future__ import annotations

import contextvars
import functools
import math
import numbers
import types
import typing
from collections.abc import Collection
from dataclasses import MISSING, Field, field, fields, is_dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from twin.errors import ScenarioError

# the key path of the table being built, so nested classes name their keys in full (parcels[1].mass)
_WHERE: contextvars.ContextVar[str | None] = contextvars.ContextVar("where", default=None)


def spec(
    default: Any = MISSING,
    *,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    choices: Collection[str] | None = None,
    length: int | None = None,
    item_length: int | None = None,
    min_length: int = 0,
    max_length: int | None = None,
    doc: str = "",
) -> Any:
    """A dataclass field with validation metadata; `doc` is the key's one-line description for the scenario reference.

    `length` fixes an array's size, `min_length`/`max_length` bound it, `item_length` fixes the size
    of each row of an array of arrays (e.g. waypoints [[x, y], ...]).
    """
    meta = {
        "lo": lo,
        "hi": hi,
        "lo_open": lo_open,
        "choices": choices,
        "length": length,
        "item_length": item_length,
        "min_length": min_length,
        "max_length": max_length,
        "doc": doc,
    }
    return field(default=default, metadata=meta)


def key(where: str, name: str) -> str:
    """`where.name`, or `name` at the top level."""
    return f"{where}.{name}" if where else name


def _bound(value: float) -> str:
    return str(value) if isinstance(value, int) else f"{value:g}"


def allowed(meta: dict, kind: str) -> str:
    """The 'allowed: …' part of a message for a field with metadata `meta`."""
    if meta.get("choices"):
        return "one of " + "|".join(meta["choices"])
    lo, hi = meta.get("lo"), meta.get("hi")
    lo_sym = "<" if meta.get("lo_open") else "≤"
    if lo is not None and hi is not None:
        return f"{kind} with {_bound(lo)} {lo_sym} value ≤ {_bound(hi)}"
    if lo is not None:
        return f"{kind} {'>' if meta.get('lo_open') else '≥'} {_bound(lo)}"
    if hi is not None:
        return f"{kind} ≤ {_bound(hi)}"
    return kind


def fail(where: str, value: Any, meta: dict, kind: str, why: str = "") -> typing.NoReturn:
    """Raise the one-line error for `where = value`."""
    shown = repr(value) if isinstance(value, str) else value
    reason = f"{why}; " if why else ""
    raise ScenarioError(f"{where} = {shown}: {reason}allowed: {allowed(meta, kind)}")


def _scalar(where: str, value: Any, tp: type, meta: dict) -> Any:
    if tp is bool:
        if not isinstance(value, bool):
            fail(where, value, meta, "true or false", "wrong type")
        return value
    if tp is str:
        if not isinstance(value, str):
            fail(where, value, meta, "a string", "wrong type")
        if meta.get("choices") and value not in meta["choices"]:
            fail(where, value, meta, "string")
        if "\x00" in value:
            fail(where, value, meta, "a string without NUL characters", "NUL character")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            fail(where, value, meta, "integer", "wrong type")
        value = int(value)  # numpy integers too
        number: float = value
        kind = "integer"
    elif tp is float:
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            fail(where, value, meta, "number", "wrong type")
        try:
            number = float(value)
        except OverflowError:
            fail(where, f"{str(value)[:12]}…", meta, "number", "out of range")
        if not math.isfinite(number):
            fail(where, value, meta, "finite number", "not finite")
        value, kind = number, "number"
    else:  # pragma: no cover - a programming error in a dataclass, not user input
        raise TypeError(f"unsupported field type {tp} at {where}")
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is not None and (number < lo or (meta.get("lo_open") and number == lo)):
        fail(where, value, meta, kind, "out of range")
    if hi is not None and number > hi:
        fail(where, value, meta, kind, "out of range")
    return value


def check_value(where: str, value: Any, tp: Any, meta: dict) -> Any:
    """`value` checked against type `tp` and `meta`, normalised (arrays → tuples, integers → floats)."""
    origin = typing.get_origin(tp)
    if isinstance(tp, types.UnionType):
        # `float | tuple[...]` or `str | tuple[...]`: a scalar or an array; the value's shape picks the member
        for member in typing.get_args(tp):
            if (typing.get_origin(member) is tuple) == isinstance(value, (list, tuple)):
                inner = meta
                if typing.get_origin(member) is tuple and _innermost(member) is int:
                    # lo/hi bound the number; integer entries are indices, checked ≥ 0 here and in context later
                    inner = {**meta, "lo": 0, "hi": None}
                elif typing.get_origin(member) is tuple:
                    inner = {**meta, "choices": None}  # the choices name the string member's values
                return check_value(where, value, member, inner)
        fail(where, value, meta, " or ".join(type_name(m) for m in typing.get_args(tp)), "wrong type")
    if origin is tuple:
        item_tp = typing.get_args(tp)[0]
        if not isinstance(value, (list, tuple)):
            fail(where, value, meta, f"an array of {type_name(item_tp)}", "wrong type")
        if meta.get("length") is not None and len(value) != meta["length"]:
            fail(where, value, meta, f"an array of {meta['length']} {type_name(item_tp)}", "wrong length")
        if len(value) < meta.get("min_length", 0):
            fail(where, value, meta, f"an array of at least {meta['min_length']} {type_name(item_tp)}", "too short")
        if meta.get("max_length") is not None and len(value) > meta["max_length"]:
            fail(where, value, meta, f"an array of at most {meta['max_length']} {type_name(item_tp)}", "too long")
        inner = {k: v for k, v in meta.items() if k not in ("length", "item_length", "min_length", "max_length")}
        inner["length"] = meta.get("item_length")
        return tuple(check_value(f"{where}[{i}]", v, item_tp, inner) for i, v in enumerate(value))
    if isinstance(tp, type) and is_dataclass(tp):  # a nested table's class (is_dataclass is also true of instances)
        if isinstance(value, tp):
            return value  # checked when it was made
        if not isinstance(value, dict):
            fail(where, value, meta, "a table", "wrong type")
        return build(tp, value, where)
    return _scalar(where, value, tp, meta)


def _innermost(tp: Any) -> Any:
    """The element type of a (nested) tuple type: int for tuple[tuple[int, ...], ...]."""
    while typing.get_origin(tp) is tuple:
        tp = typing.get_args(tp)[0]
    return tp


def type_name(tp: Any) -> str:
    """How a type is named in messages and in the scenario reference (plural)."""
    if typing.get_origin(tp) is tuple:
        return "arrays"
    return {float: "numbers", int: "integers", str: "strings", bool: "booleans"}.get(tp, "tables")


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    """The resolved field types of a config class (resolving them is slow; every construction needs them)."""
    return typing.get_type_hints(cls)


class Checked:
    """Base of the frozen config dataclasses: checks (and normalises) every field on construction.

    `SECTION` names the class's table for messages when it is built directly; `build` passes the
    full path of nested tables instead. Subclasses add cross-field rules in `check(where)`.
    """

    SECTION: ClassVar[str] = ""
    if TYPE_CHECKING:  # every subclass is a dataclass, so `fields(self)` applies
        __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    def __post_init__(self) -> None:
        where = _WHERE.get()
        where = self.SECTION if where is None else where
        cls: type = type(self)  # as `type`: mypy checks a class object against Hashable by its instances
        hints = _hints(cls)
        for f in fields(self):
            if not f.init:
                continue
            value = getattr(self, f.name)
            normal = check_value(key(where, f.name), value, hints[f.name], dict(f.metadata))
            if normal is not value:
                # the usual way a frozen dataclass normalises its own fields; nothing else mutates it
                object.__setattr__(self, f.name, normal)
        self.check(where)

    def check(self, where: str) -> None:
        """Cross-field rules of this table (none by default)."""


def build(cls: type, data: dict, where: str = "") -> Any:
    """The dataclass `cls` made from the table `data`, rejecting unknown keys; `where` prefixes messages."""
    names = [f.name for f in fields(cls) if f.init]
    for name in data:
        if name not in names:
            raise ScenarioError(f"{key(where, name)}: unknown key; allowed keys here: {', '.join(sorted(names))}")
    token = _WHERE.set(where)
    try:
        return cls(**{name: data[name] for name in names if name in data})
    finally:
        _WHERE.reset(token)


def describe(cls: type, prefix: str = "") -> list[tuple[str, str, str, str]]:
    """(key, default, allowed, description) for every key of `cls`, nested tables flattened with dots."""
    from twin.scenario.toml import toml_literal

    rows = []
    hints = typing.get_type_hints(cls)
    for f in fields(cls):
        if not f.init:
            continue
        name = f"{prefix}{f.name}"
        meta = dict(f.metadata)
        tp = hints[f.name]
        if isinstance(tp, type) and is_dataclass(tp):
            rows += describe(tp, f"{name}.")
            continue
        item = typing.get_args(tp)[0] if typing.get_origin(tp) is tuple else tp
        if isinstance(item, type) and is_dataclass(item):
            rows.append((f"{name}[]", "", "array of tables", meta.get("doc", "")))
            rows += describe(item, f"{name}[].")
            continue
        if isinstance(tp, types.UnionType) and str in typing.get_args(tp):
            points = f"array of {meta.get('length')} numbers"
            kind = f"one of {'|'.join(meta['choices'])}, or an {points}"
            rows.append((name, toml_literal(f.default), kind, meta.get("doc", "")))
            continue
        if isinstance(tp, types.UnionType):
            kind = f"number, or array of [{meta.get('item_length')} integers]"
            rows.append((name, toml_literal(f.default), allowed({**meta, "choices": None}, kind), meta.get("doc", "")))
            continue
        if typing.get_origin(tp) is tuple:
            count = f"{meta['length']} " if meta.get("length") else ""
            kind = f"array of {count}{type_name(item)}"
            if typing.get_origin(item) is tuple:
                kind = f"array of [{meta.get('item_length')} numbers]"
        else:
            kind = type_name(tp).removesuffix("s")
        rows.append((name, toml_literal(f.default), allowed(meta, kind), meta.get("doc", "")))
    return rows
