"""Preparing a flow run: the parcels that will arrive, the section, and the parcel slots the plants keep.

A flow's plants hold a fixed number of parcel slots (one compiled MuJoCo model serves the whole
run): a slot is parked off the surface until an arrival is placed in it, and parked again when
that parcel has left. The slots start as the largest parcel of the mix; placing one sets its
size, mass, inertia and friction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.conveyor.parcels import ParcelShape, box_shape
from twin.errors import ScenarioError
from twin.flow.arrivals import Arrival, arrivals
from twin.flow.section import Section
from twin.scenario.limits import MAX_STEPS
from twin.scenario.schema import ParcelConfig, Scenario

PARK_SPACING = 0.5  # free space between parked parcels [m]
MAX_ARRIVALS = 10_000  # expected arrivals of one run (rate × duration): 100 minutes at 6000/h
MAX_TRANSIT_STEPS = 100_000  # control steps across the section at flow.speed (each plan samples every one)
MAX_PLANNED_STEPS = 10_000_000  # arrivals × transit steps: the plans' samples, ~120 bytes each (~1.2 GB)
SLOT_MARGIN = 3  # slots beyond Little's law's estimate


@dataclass(frozen=True)
class FlowSetup:
    """What a flow run adds to a Setup: arrivals with their shapes, the section, the slot count and run length."""

    # the stream, one shape per arrival, by id; it grows only when a served flow is ordered to a higher rate
    # (`extend`), and everything that looks a parcel up reads these same lists
    arrivals: list[Arrival]
    shapes: list[ParcelShape]
    section: Section
    slots: int
    steps: int  # the longest the run can last [control steps]
    placeholder: ParcelShape  # what a slot holds while parked

    def extend(self, scenario: Scenario, more: list[Arrival]) -> None:
        """Parcels that join the stream (ids following its last), with their shapes."""
        assert all(a.id == len(self.arrivals) + i for i, a in enumerate(more)), "ids follow the stream's"
        self.arrivals.extend(more)
        self.shapes.extend(parcel_shapes(scenario, more))

    def parked_pose(self, slot: int) -> np.ndarray:
        """Where slot `slot` waits, off the surface beyond its south-west corner [m, rad]."""
        hx, hy = self.section.world_half
        spacing = 2.0 * self.placeholder.radius + PARK_SPACING
        return np.array([-hx - 2.0 - spacing * slot, -hy - 2.0, 0.0])


def parcel_shapes(scenario: Scenario, stream: list[Arrival]) -> list[ParcelShape]:
    return [box_shape(ParcelConfig(size=a.size, mass=a.mass, friction=a.friction)) for a in stream]


def slot_estimate(scenario: Scenario, section: Section) -> int:
    """flow.pool, or Little's law L = λ W with W twice the free transit time, plus a margin.

    From the scenario's rate and sizes alone (not from one seed's draws), so every seed of an
    environment gets the same slots; capped by how many of the smallest boxes the surface holds.
    """
    cfg = scenario.flow
    if cfg.pool:
        return cfg.pool
    estimate = math.ceil(cfg.rate / 3600.0 * 2.0 * free_transit(scenario, section)) + SLOT_MARGIN
    area = section.area
    smallest = min(l_ * w for l_, w, _ in cfg.sizes)
    return max(1, min(estimate, math.ceil(area / smallest)))


def free_transit(scenario: Scenario, section: Section) -> float:
    """Seconds a parcel takes across the section at flow.speed: its way to the farthest exit, its diagonal."""
    cfg = scenario.flow
    radius = max(0.5 * math.hypot(l_, w) for l_, w, _ in cfg.sizes)
    return (section.transit + 2.0 * radius) / cfg.speed


def check_work(scenario: Scenario, section: Section) -> None:
    """Refuse a flow that asks more work than a machine has, before any is done (values each allowed alone).

    The arrivals are drawn before the first step, the run's arrays are sized by its steps, and each
    plan is sampled every control step along its transit: 10⁵ arrivals over 10⁵ s drew 2.8 million
    parcels before the first step; flow.speed = 1e-6 sampled plans of 8·10⁷ steps (GBs).
    """
    cfg, ts = scenario.flow, scenario.controller.ts
    expected = cfg.rate * cfg.duration / 3600.0
    if expected > MAX_ARRIVALS:
        raise ScenarioError(
            f"flow.rate × flow.duration = {cfg.rate:g}/h × {cfg.duration:g} s = {expected:.4g} arrivals; "
            f"allowed: at most {MAX_ARRIVALS} arrivals per run"
        )
    steps = (cfg.duration + cfg.drain) / ts
    if steps > MAX_STEPS:
        raise ScenarioError(
            f"flow.duration + flow.drain = {cfg.duration + cfg.drain:g} s = {steps:.4g} control steps of "
            f"controller.ts = {ts:g} s; allowed: at most {MAX_STEPS} steps"
        )
    transit = free_transit(scenario, section) / ts
    if transit > MAX_TRANSIT_STEPS:
        raise ScenarioError(
            f"flow.speed = {cfg.speed:g}: a parcel would take {transit:.4g} control steps across the section, "
            f"every one of them planned; allowed: at most {MAX_TRANSIT_STEPS} steps "
            f"(flow.speed ≥ {free_transit(scenario, section) * cfg.speed / (MAX_TRANSIT_STEPS * ts):.3g} m/s here)"
        )
    if expected * transit > MAX_PLANNED_STEPS:
        raise ScenarioError(
            f"flow.rate, flow.duration, flow.speed: {expected:.4g} arrivals × {transit:.4g} control steps across "
            f"the section = {expected * transit:.3g} planned steps (about 120 bytes each); allowed: at most "
            f"{MAX_PLANNED_STEPS:.0e} (fewer arrivals, or a faster flow.speed)"
        )


def prepare_flow(scenario: Scenario, world_half: np.ndarray, outline: np.ndarray | None = None) -> FlowSetup:
    """The flow of `scenario` on the rectangle ±`world_half` [m], or on `outline` (v, 2) when one is given."""
    cfg = scenario.flow
    section = Section.of(cfg, world_half, outline)
    check_work(scenario, section)
    stream = arrivals(cfg, scenario.seed)
    shapes = parcel_shapes(scenario, stream)
    largest = max(cfg.sizes, key=lambda size: size[0] * size[1] * size[2])
    placeholder = box_shape(ParcelConfig(size=largest, mass=cfg.mass[1], friction=cfg.friction[1]))
    last = stream[-1].t if stream else 0.0
    steps = math.ceil((last + cfg.drain) / scenario.controller.ts) + 1
    # a run needs no more slots than parcels (an environment keeps the estimate for every seed: flow.pool)
    slots = slot_estimate(scenario, section)
    if not scenario.flow.pool:
        slots = min(slots, max(len(stream), 1))
    return FlowSetup(stream, shapes, section, slots, steps, placeholder)
