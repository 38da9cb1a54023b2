"""The plans a flow's parcels have been given, as a space–time reservation table, and the queries against it.

Priority is arrival order: a plan is clear when its footprint stays `clearance` from the plans of
every earlier parcel at every control step (exact polygon distances; circumscribed circles first).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.conveyor.parcels import ParcelShape
from twin.flow.geometry import distance, footprints_at
from twin.flow.paths import Motion
from twin.flow.section import Exit, Section
from twin.reference import Reference

CONFLICT_CHUNK = 32  # steps whose footprints are measured at once while looking for a plan's first conflict


@dataclass
class Plan:
    """A parcel's accepted plan: world states from `start` (a control step) to where it has left the surface."""

    id: int
    start: int
    reference: Reference  # world frame, every Ts
    outlines: np.ndarray  # (n, k, 2) world footprints at each step
    radius: float  # the footprint's circumradius [m]
    gone: int  # control step at which its footprint is wholly past the edge
    t_exit: float  # time the centre crosses the exit edge [s]
    paced: bool  # whether its exit time was set by the predecessor's (singulation waiting for its slot)
    exit: int
    length: float  # footprint extent along the exit direction at the exit heading [m]

    def state(self, k: int) -> np.ndarray:
        """The planned world pose at step k (held at the ends)."""
        return self.reference.states[min(max(k - self.start, 0), self.reference.steps - 1)]

    def window(self, k: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
        return self.reference.window(max(k - self.start, 0), horizon)

    def outlines_between(self, k0: int, k1: int) -> np.ndarray:
        return self.outlines[k0 - self.start : k1 - self.start]


def exit_length(shape: ParcelShape, ex: Exit) -> float:
    """The footprint's extent along the exit direction at the exit heading [m]."""
    turned = footprints_at(shape.footprint, np.array([0.0, 0.0, ex.heading - math.atan2(ex.normal[1], ex.normal[0])]))
    return float(np.ptp(turned[0, :, 0]))


@dataclass(frozen=True)
class Limits:
    """What the planner may ask of every parcel: transport speed [m/s], gap [m], clearance [m], Ts [s]."""

    speed: float
    gap: float
    clearance: float
    ts: float
    singulate: bool
    accel: float  # acceleration every plan keeps within [m/s²], the same for all (see `planning_accel`)
    queue: bool = True  # flow.entry = "queue": parcels enter one behind the other, spaced by their circumcircles


class Reservations:
    """Accepted plans (still reserving space) and gone ones (kept for pacing and the outputs)."""

    def __init__(self, section: Section, limits: Limits) -> None:
        self.section, self.limits = section, limits
        self.plans: dict[int, Plan] = {}  # accepted, not yet gone
        self.done: dict[int, Plan] = {}  # gone (kept for pacing and the outputs)
        self.shapes: dict[int, ParcelShape] = {}
        self.entries: dict[int, Motion] = {}

    def higher(self, pid: int) -> list[Plan]:
        """The plans that come before parcel `pid` (priority is arrival order) and still reserve space."""
        return [p for i, p in self.plans.items() if i < pid]

    def latest_before(self, pid: int, exit_: int | None = None) -> Plan | None:
        """The last plan, gone or not, of a parcel that arrived before `pid` (through `exit_`, if given)."""
        earlier = [p for i, p in {**self.done, **self.plans}.items() if i < pid and exit_ in (None, p.exit)]
        return max(earlier, key=lambda p: p.id) if earlier else None

    def fits(self, plan: Plan, pid: int) -> bool:
        higher = self.higher(pid)
        pace = self.pace_time(pid, plan.exit, self.shapes[pid])
        outlines = plan.outlines[: plan.gone - plan.start]
        clear = self.conflict(plan.start, outlines, higher, radius=plan.radius, need=self.limits.clearance)
        return clear is None and plan.t_exit >= pace - 1e-9

    def pace_time(self, pid: int, exit_: int, shape: ParcelShape) -> float:
        """Earliest exit time singulation allows parcel `pid` (−inf when not singulating or first)."""
        prev = self.latest_before(pid, exit_) if self.limits.singulate else None
        if prev is None:
            return -math.inf
        ex = self.section.exits[exit_]
        return prev.t_exit + (self.limits.gap + 0.5 * (prev.length + exit_length(shape, ex))) / self.limits.speed

    def gone_index(self, outlines: np.ndarray, ex: Exit) -> int:
        """First step at which the outline is wholly past the exit's edge (the last step if never)."""
        normal = self.section.to_world(ex.normal)
        line = float(normal @ self.section.to_world(ex.point))
        past = np.all(outlines @ normal > line, axis=1)
        return int(np.argmax(past)) if past.any() else len(outlines) - 1

    def conflict(
        self, start: int, outlines: np.ndarray, others: list[Plan], *, radius: float, need: float, skip: int = 0
    ) -> int | None:
        """The first step (from `start`) at which `outlines` come closer than `need` [m] to another plan.

        Steps whose circumscribed circles are that far apart are clear without measuring the polygons.
        """
        first: int | None = None
        end = start + len(outlines)
        centres = outlines.mean(axis=1)  # a box's vertex mean is its centre
        for other in others:
            k0, k1 = max(start + skip, other.start), min(end, other.gone)
            if k1 <= k0:
                continue
            mine, theirs = outlines[k0 - start : k1 - start], other.outlines_between(k0, k1)
            gap = np.hypot(*(centres[k0 - start : k1 - start] - theirs.mean(axis=1)).T) - radius - other.radius
            near = np.flatnonzero(gap < need)
            if first is not None:
                near = near[near < first - (k0 - start)]  # only an earlier conflict matters now
            for at in range(0, len(near), CONFLICT_CHUNK):  # in order: the first close step ends the search
                chunk = near[at : at + CONFLICT_CHUNK]
                close = chunk[distance(mine[chunk], theirs[chunk]) < need]
                if close.size:
                    first = int(k0 - start + close[0])
                    break
        return first
