"""The package's compiled loops (numba): cached on disk where it can write, compiled before any run's clock starts.

A kernel is a plain function under `jit`, and registers beside it (`warm_with`) a call with tiny
arguments of the types the plants pass. `warm_up()`, called by `twin.setup.prepare`, makes every
registered call once per process, so no run's first control step, served step or environment step
waits for numba: compiling them all takes about 10 s the first time (2026-12-25, 2-core AMD EPYC;
numba's own start is 2 s of it), loading them from the disk cache 0.5 s.
"""

from __future__ import annotations

import importlib
import logging
from collections.abc import Callable
from typing import TypeVar

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, DTypeLike

F = TypeVar("F", bound=Callable[..., object])
log = logging.getLogger("twin")
KERNELS = (
    "twin.conveyor.allocation",
    "twin.flow.geometry",
    "twin.planar",
    "twin.plant.carriers",
    "twin.plant.friction",
    "twin.plant.mjstate",
    "twin.plant.response",
    "twin.plant.surface",
    "twin.tasks.crossings",
)  # the modules that have some
_FLOAT = np.dtype(float)
_WARM_UPS: list[Callable[[], object]] = []
_warm = False


def jit(fn: F) -> F:
    """`fn` compiled, its machine code cached where numba can write.

    That is `NUMBA_CACHE_DIR`, else beside its source, else the user's cache (~/.cache/numba). Where
    none can be written (a read-only install without a writable home), numba refuses to cache: then
    it is compiled once per process instead.
    """
    try:
        return njit(cache=True)(fn)  # type: ignore[return-value]
    except RuntimeError:
        log.debug("numba cannot cache %s here: compiled once per process", fn.__name__)
        return njit(fn)  # type: ignore[return-value]


def arg(values: ArrayLike, dtype: DTypeLike = float) -> np.ndarray:
    """`values` as a kernel's array argument: of `dtype`, C-ordered and writeable (copied only if not already).

    numba compiles one signature per type, and a read-only array (a scenario's frozen reference, say)
    or a strided view is another type: so every caller's array arrives as the one the warm-up compiled.
    """
    want = _FLOAT if dtype is float else np.dtype(dtype)
    if isinstance(values, np.ndarray) and values.flags.c_contiguous and values.flags.writeable and values.dtype == want:
        return values
    return np.require(values, want, ("C", "W"))  # 0.8 µs, ten times the check: most arrays pass as they are


def warm_with(call: Callable[[], object]) -> None:
    """Register `call` (a kernel's use with tiny arguments of its usual types) for `warm_up`."""
    _WARM_UPS.append(call)


def warm_up() -> None:
    """Compile (or load) every kernel of the package, once per process."""
    global _warm
    if _warm:
        return
    for module in KERNELS:
        importlib.import_module(module)
    for call in _WARM_UPS:
        call()
    _warm = True
