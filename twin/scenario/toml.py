"""Values as TOML source and back: the reference's defaults, sweep overrides, `--set` and `--option` values."""

from __future__ import annotations

import json
import math
import tomllib
from typing import Any


def read_literal(text: str) -> Any:
    """A command-line value: `text` read as a TOML value, else the plain string it is (`--set kind=lmpc`)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def toml_literal(value: Any) -> str:
    """`value` as TOML source, so it reads back exactly as it was (floats keep every digit)."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isfinite(value):
            return repr(value)
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    if isinstance(value, dict):  # an inline table, its keys quoted
        pairs = (f"{json.dumps(str(k), ensure_ascii=False)} = {toml_literal(v)}" for k, v in value.items())
        return "{" + ", ".join(pairs) + "}"
    raise TypeError(f"value {value!r}: not representable in TOML")
