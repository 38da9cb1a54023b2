"""The parcels of a flow: when each arrives, its size, mass and friction, where it enters and where it goes.

Everything is drawn from the scenario's seed on its own stream, so a flow is the same on either
plant and changing the controller does not change the parcels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.flow.config import FlowConfig

ARRIVAL_STREAM = 0xF10  # the seed sequence's second word for arrival draws


@dataclass(frozen=True)
class Arrival:
    """One parcel of the stream; `lateral` and `heading` are in the flow frame [m, rad]."""

    id: int
    t: float  # [s]
    size: tuple[float, float, float]  # box edges (l, w, h) [m]
    mass: float
    friction: float
    lateral: float
    heading: float
    exit: int  # index into the task's exits (singulate: 0, the outlet)


def exit_count(cfg: FlowConfig) -> int:
    return len(cfg.exits) if cfg.task == "sort" else 1


def arrivals(cfg: FlowConfig, seed: int) -> list[Arrival]:
    """Every parcel arriving in [0, duration): Poisson (exponential gaps, mean 3600/rate s) or periodic."""
    rng = np.random.default_rng([seed, ARRIVAL_STREAM])
    period = 3600.0 / cfg.rate
    first = float(rng.exponential(period)) if cfg.arrival == "poisson" else 0.0
    return _parcels(cfg, rng, _times(cfg, rng, period, first, cfg.duration), first_id=0)


def more_arrivals(
    cfg: FlowConfig, seed: int, order: int, *, first_id: int, after: float, until: float, rate: float
) -> list[Arrival]:
    """The parcels a stream at `rate` [1/h] brings after `after` up to `until` [s], ids from `first_id`.

    A served flow ordered to a higher rate (`FlowTask.set_rate`) runs out of its own parcels early;
    these follow them, drawn from the seed on a stream of their own per order (`order` ≥ 1), so the
    same orders at the same times give the same parcels. The first comes a gap after `after`.
    """
    rng = np.random.default_rng([seed, ARRIVAL_STREAM, order])
    period = 3600.0 / rate
    first = after + (float(rng.exponential(period)) if cfg.arrival == "poisson" else period)
    times = _times(cfg, rng, period, first, until, closed=True)
    return _parcels(cfg, rng, times, first_id=first_id)


def _times(
    cfg: FlowConfig, rng: np.random.Generator, period: float, first: float, until: float, *, closed: bool = False
) -> list[float]:
    """Arrival times from `first` at gaps of mean `period` [s] (exponential or fixed), before `until` (or at it)."""
    times: list[float] = []
    t = first
    while t < until or (closed and t == until):
        times.append(t)
        t += float(rng.exponential(period)) if cfg.arrival == "poisson" else period
    return times


def _parcels(cfg: FlowConfig, rng: np.random.Generator, times: list[float], *, first_id: int) -> list[Arrival]:
    """The parcels arriving at `times`: sizes, masses, frictions, entries and exits drawn from `rng`."""
    n = len(times)
    kinds = rng.choice(len(cfg.sizes), size=n, p=cfg.size_weights)
    (mass_lo, mass_hi), (friction_lo, friction_hi) = cfg.mass, cfg.friction
    mass = rng.uniform(mass_lo, mass_hi, size=n)
    friction = rng.uniform(friction_lo, friction_hi, size=n)
    lateral = rng.uniform(-0.5, 0.5, size=n) * cfg.lateral_spread
    heading = rng.uniform(-0.5, 0.5, size=n) * math.radians(cfg.heading_spread)
    exits = _routes(cfg, kinds, rng, first_id)
    return [
        Arrival(
            id=first_id + i,
            t=times[i],
            size=_box(cfg.sizes[kinds[i]]),
            mass=float(mass[i]),
            friction=float(friction[i]),
            lateral=float(lateral[i]),
            heading=float(heading[i]),
            exit=int(exits[i]),
        )
        for i in range(n)
    ]


def _box(size: tuple[float, ...]) -> tuple[float, float, float]:
    """A `[flow] sizes` row (checked to be three edges) as (l, w, h)."""
    l_, w, h = size
    return float(l_), float(w), float(h)


def _routes(cfg: FlowConfig, kinds: np.ndarray, rng: np.random.Generator, first_id: int) -> np.ndarray:
    """Each parcel's exit: random, by size (smallest footprints to the first exit), or in turn (by id)."""
    n_exits, n = exit_count(cfg), len(kinds)
    if cfg.route == "random":
        return rng.integers(0, n_exits, size=n)
    if cfg.route == "size":
        area = np.array([l_ * w for l_, w, _ in cfg.sizes])
        rank = np.argsort(np.argsort(area, kind="stable"), kind="stable")  # 0 = smallest footprint
        return rank[kinds] * n_exits // len(cfg.sizes)
    return (first_id + np.arange(n)) % n_exits
