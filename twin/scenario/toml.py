"""Values written back as TOML source: the scenario reference's defaults, sweep overrides, exported scenarios."""

from __future__ import annotations

import json
import math
from typing import Any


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
    raise TypeError(f"value {value!r}: not representable in TOML")
