"""What a flow run reports: one record per parcel (flow.csv), collision events, the per-step series, its metrics.

Edge crossings are timed between control steps by linear interpolation, so gaps are measured
finer than one step's travel (0.6 m/s × 50 ms = 30 mm, against a 200 mm target gap). A gap is
speed × (the parcel's front crossing its exit's edge − the previous parcel's rear crossing it),
what a photo-eye at the exit measures on a downstream belt running at the flow's speed.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from twin.flow.config import FlowConfig
    from twin.flow.reservations import Plan

FLOW_COLUMNS = (
    "id",
    "size_l",
    "size_w",
    "size_h",
    "mass",
    "arrival_t",
    "entry_x",
    "entry_y",
    "entry_theta",
    "exit_t",
    "exit",
    "exit_x",
    "exit_y",
    "exit_heading_error_deg",
    "gap_to_previous",
    "collisions",
    "status",
    "entry_t",
    "target_exit",
    "paced",
    "replans",
)


@dataclass
class ParcelRecord:
    """One parcel's row of flow.csv (NaN where a value does not apply, e.g. exit_t of a parcel not delivered)."""

    id: int
    size_l: float
    size_w: float
    size_h: float
    mass: float
    arrival_t: float
    target_exit: int
    entry_x: float = math.nan
    entry_y: float = math.nan
    entry_theta: float = math.nan
    entry_t: float = math.nan
    exit_t: float = math.nan
    exit: int = -1
    exit_x: float = math.nan
    exit_y: float = math.nan
    exit_heading_error_deg: float = math.nan
    gap_to_previous: float = math.nan
    collisions: int = 0
    status: str = "waiting"
    paced: bool = False
    replans: int = 0
    front_t: float = field(default=math.nan, repr=False)  # when the footprint first reached its exit edge

    def row(self) -> list[Any]:
        return [_cell(getattr(self, name)) for name in FLOW_COLUMNS]


def _cell(value: Any) -> Any:
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(float(value))
    return value


def write_flow_csv(records: list[ParcelRecord], path: Path) -> None:
    """One row per parcel, in arrival order; empty cells where a value does not apply."""
    with path.open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(FLOW_COLUMNS)
        writer.writerows(record.row() for record in records)


@dataclass(frozen=True)
class CollisionEvent:
    """Two parcels starting to touch (contact plant: a MuJoCo contact; kinematic: overlapping footprints)."""

    t: float
    a: int
    b: int

    def to_dict(self) -> dict[str, float | int]:
        return {"t": self.t, "a": self.a, "b": self.b}


@dataclass
class FlowLog:
    """A flow run's own outputs: the parcels' records, collision events and per-step series."""

    records: list[ParcelRecord]
    events: list[CollisionEvent] = field(default_factory=list)
    plans: dict[int, Plan] = field(default_factory=dict)  # every parcel's last plan
    on_surface: list[int] = field(default_factory=list)  # per step
    clearance: list[float] = field(default_factory=list)  # per step: least distance between two footprints [m]
    delivered: list[int] = field(default_factory=list)  # per step: parcels delivered so far
    deliveries: list[ParcelRecord] = field(default_factory=list)  # the delivered parcels, in the order they left
    rollers_active: list[int] = field(default_factory=list)  # per step


def gap_error(record: ParcelRecord, target: float) -> float:
    """A singulated parcel's gap error [m]: gap − target when it was paced, any shortfall when it came late.

    A late parcel's larger gap is no error; NaN for a parcel without a gap (the first at its exit).
    """
    miss = record.gap_to_previous - target
    return miss if record.paced else min(miss, 0.0)


def flow_metrics(
    records: list[ParcelRecord],
    events: list[CollisionEvent],
    *,
    rate: float,
    duration: float,
    target_gap: float | None,
    sorting: bool,
    min_clearance: float | None,  # None: never two parcels on the surface at once
    rollers_active: list[int],
    on_surface: list[int],
) -> dict[str, Any]:
    """The figures a singulator or sorter is sized by (docs/flows.md defines each)."""
    delivered = [r for r in records if r.status == "delivered"]
    transit = [r.exit_t - r.arrival_t for r in delivered]
    window = (float(np.median(transit)), duration + float(np.median(transit))) if transit else (0.0, duration)
    in_window = sum(window[0] <= r.exit_t < window[1] for r in delivered)
    gaps = np.array([r.gap_to_previous for r in delivered if not math.isnan(r.gap_to_previous)])
    cancelled = sum(r.status == "cancelled" for r in records)  # a served flow's rate order took them away
    arrived = len(records) - cancelled
    out: dict[str, Any] = {
        "arrived": arrived,
        "delivered": len(delivered),
        "rejected": sum(r.status == "rejected" for r in records),
        "lost": sum(r.status == "lost" for r in records),
        "left_on_surface": sum(r.status == "on_surface" for r in records),
        "left_waiting": sum(r.status == "waiting" for r in records),  # planned or not, never entered
        "cancelled": cancelled,
        "arrival_pph": 3600.0 * arrived / duration,
        "rate_pph": rate,
        "throughput_pph": 3600.0 * in_window / (window[1] - window[0]),
        "transit_s": float(np.mean(transit)) if transit else 0.0,
        "gap_mean": float(np.mean(gaps)) if gaps.size else None,
        "gap_std": float(np.std(gaps)) if gaps.size else None,
        "gap_min": float(np.min(gaps)) if gaps.size else None,
        "gap_error_rms": None,
        "double_feeds": None,
        "min_clearance": min_clearance,
        "collisions": len(events),
        "collision_events": [e.to_dict() for e in events],
        "sort_accuracy": (
            sum(r.exit == r.target_exit for r in delivered) / len(delivered) if delivered and sorting else None
        ),
        "exit_heading_error_max_deg": max((abs(r.exit_heading_error_deg) for r in delivered), default=0.0),
        "rollers_active_mean": float(np.mean(rollers_active)) if rollers_active else 0.0,
        "parcels_on_surface_max": max(on_surface, default=0),
        "paced": sum(r.paced for r in delivered),
        "replans": sum(r.replans for r in records),
    }
    if target_gap is not None:
        errors = [gap_error(r, target_gap) for r in delivered if not math.isnan(r.gap_to_previous)]
        out["gap_error_rms"] = float(np.sqrt(np.mean(np.square(errors)))) if errors else 0.0
        out["double_feeds"] = int(np.sum(gaps < 0.5 * target_gap)) if gaps.size else 0
    return out


def flow_summary(log: FlowLog, cfg: FlowConfig) -> dict[str, Any]:
    """metrics.json's flow figures of a flow's log under its `[flow]` table."""
    clearance = [c for c in log.clearance if not math.isnan(c)]
    return flow_metrics(
        log.records,
        log.events,
        rate=cfg.rate,
        duration=cfg.duration,
        target_gap=cfg.gap if cfg.task == "singulate" else None,
        sorting=cfg.task == "sort",
        min_clearance=min(clearance) if clearance else None,
        rollers_active=log.rollers_active,
        on_surface=log.on_surface,
    )


def flow_warnings(records: list[ParcelRecord], cfg: FlowConfig, *, keeping_up: bool) -> list[str]:
    """A flow that lost parcels, or (`keeping_up`: the run was not stopped) ended with parcels left behind."""
    out = []
    lost = sum(r.status == "lost" for r in records)
    if lost:
        out.append(f"flow: {lost} of {len(records)} parcel(s) left the section across an edge with no exit (lost)")
    on_surface = sum(r.status == "on_surface" for r in records)
    waiting = sum(r.status == "waiting" for r in records)
    if keeping_up and (on_surface or waiting):
        out.append(
            f"flow: {on_surface} parcel(s) still on the surface and {waiting} waiting "
            f"upstream when the drain time ended (flow.drain = {cfg.drain:g} s): the section did not keep up"
        )
    return out
