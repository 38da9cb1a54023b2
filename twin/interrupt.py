"""Ctrl-C and SIGTERM as a request to stop, so a run ends at a step boundary with its outputs kept.

While `catching_stops()` is active, the first SIGINT or SIGTERM only sets `STOP.requested` (the
closed loop, `twin compare` and `twin sweep` check it between steps or runs); a second one raises
KeyboardInterrupt at once. Solvers that poll for interrupts (CasADi does) therefore never see an
exception from the first signal and cannot turn it into an error of their own.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType


class StopFlag:
    """Whether a stop was asked for, and by which signal."""

    def __init__(self) -> None:
        self.signal: str | None = None

    @property
    def requested(self) -> bool:
        return self.signal is not None

    def clear(self) -> None:
        self.signal = None

    def _handle(self, signum: int, _frame: FrameType | None) -> None:
        if self.requested:
            raise KeyboardInterrupt  # the second signal: stop now
        self.signal = signal.Signals(signum).name


STOP = StopFlag()
_depth = 0


@contextlib.contextmanager
def catching_stops(*, redeliver: bool = False) -> Iterator[StopFlag]:
    """Turn SIGINT/SIGTERM into `STOP.requested` for the duration (main thread only; nests).

    With `redeliver`, a stop that arrived inside the outermost block is raised again once the block
    ends without an error (one that failed raises its own), under the handlers from before: work that
    must finish whole (a save) finishes, then the signal does what it would have done
    (KeyboardInterrupt for SIGINT, the caller's SIGTERM handler). Nested inside another block, the
    outer one's owner handles the stop instead.
    """
    global _depth
    if threading.current_thread() is not threading.main_thread():
        yield STOP
        return
    outermost = _depth == 0
    if outermost:
        STOP.clear()
        previous = {s: signal.signal(s, STOP._handle) for s in (signal.SIGINT, signal.SIGTERM)}
    _depth += 1
    ended_whole = False
    try:
        yield STOP
        ended_whole = True
    finally:
        _depth -= 1
        if outermost:
            for s, handler in previous.items():
                signal.signal(s, handler)
            # a block that failed keeps its own error; only finished work hands the signal on
            if redeliver and ended_whole and STOP.signal is not None:
                signal.raise_signal(signal.Signals[STOP.signal])


def die_with_parent(signum: int = signal.SIGKILL) -> None:
    """Have the kernel send `signum` to this process when its parent dies (Linux; elsewhere nothing).

    For helper processes (a sweep's pool workers, the web viewer's server): a parent killed with
    SIGKILL cannot stop them itself, and an orphan would keep its CPU or its ports.
    """
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    pr_set_pdeathsig = 1
    ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, signum)


def _forget_in_child() -> None:
    """A forked child (a sweep's pool worker) starts with no handler of ours and no stop, whatever its parent had."""
    global _depth
    _depth = 0
    STOP.clear()


os.register_at_fork(after_in_child=_forget_in_child)


class Interrupted(Exception):
    """A stop was asked for before the run started: nothing was run, nothing is written."""
