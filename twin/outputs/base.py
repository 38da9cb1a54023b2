"""What the closed loop tells a recorder, and the recorder that records nothing (no Rerun import here)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from twin.outputs.trace import Trace
    from twin.plant.base import Scene, StepLog
    from twin.setup import Setup


def series_name(j: int, n: int, what: str = "") -> str:
    """A plot series' name: the parcel only when there are several (no `p0` on a single-parcel run)."""
    who = f"p{j}" if n > 1 else ""
    return " ".join(part for part in (who, what) if part) or "parcel"


class Recorder(Protocol):
    """What the closed loop tells a recorder: the run's setup and scene, each step, and the end."""

    def begin(self, setup: Setup, scene: Scene, *, camera: bool = False) -> None: ...

    def update(self, trace: Trace, log: StepLog, done: int) -> None: ...

    def end(self, trace: Trace, log: StepLog, metrics: dict[str, Any]) -> None: ...


class NullRecorder:
    """Records nothing (`--no-rrd`)."""

    def begin(self, setup: Setup, scene: Scene, *, camera: bool = False) -> None:
        pass

    def update(self, trace: Trace, log: StepLog, done: int) -> None:
        pass

    def end(self, trace: Trace, log: StepLog, metrics: dict[str, Any]) -> None:
        pass
