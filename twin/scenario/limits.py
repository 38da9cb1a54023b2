"""The bounds every scenario keeps, so that an allowed value never asks more of the machine than it can give."""

from __future__ import annotations

import re

SPAN = 1e4  # largest coordinate or extent a scenario may name [m]: squares over a run stay finite
MAX_STEPS = 1_000_000  # longest run [control steps]
MAX_CELLS_ALL = 10_000  # largest grid with a body per cell (rollers = "all": 100 × 100 builds in ~20 s)
NAME_PATTERN = re.compile(r"[\w][\w .+-]*")
NAME_BYTES = 200  # a name's UTF-8 bytes: its run folder adds at most "-feedforward-kinematic" within 255
