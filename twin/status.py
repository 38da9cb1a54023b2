"""How a run ended: a small enum plus a detail string, serialised once into metrics.json."""

from __future__ import annotations

import enum
from dataclasses import dataclass


class RunStatus(enum.StrEnum):
    """`ok` ran to the end; the others stopped early with their outputs kept."""

    OK = "ok"
    INTERRUPTED = "interrupted"  # Ctrl-C or SIGTERM
    SOLVER_FAILED = "solver_failed"  # --strict and a solve failed, or every solve failed
    PLANT_FAULT = "plant_fault"  # a parcel left the surface or tipped, or the physics diverged
    ERROR = "error"  # an unexpected exception inside the loop


@dataclass(frozen=True)
class Outcome:
    """A status with what happened, e.g. (plant_fault, "parcel 0 tipped over (35° tilt)")."""

    status: RunStatus = RunStatus.OK
    detail: str = ""

    @property
    def ok(self) -> bool:
        return self.status is RunStatus.OK


OK = Outcome()
