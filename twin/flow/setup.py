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
from twin.flow.arrivals import Arrival, arrivals
from twin.flow.section import Section
from twin.scenario.schema import ParcelConfig, Scenario

PARK_SPACING = 0.5  # free space between parked parcels [m]
SLOT_MARGIN = 3  # slots beyond Little's law's estimate


@dataclass(frozen=True)
class FlowSetup:
    """What a flow run adds to a Setup: arrivals with their shapes, the section, the slot count and run length."""

    arrivals: tuple[Arrival, ...]
    shapes: tuple[ParcelShape, ...]  # one per arrival
    section: Section
    slots: int
    steps: int  # the longest the run can last [control steps]
    placeholder: ParcelShape  # what a slot holds while parked

    def parked_pose(self, slot: int) -> np.ndarray:
        """Where slot `slot` waits, off the surface beyond its south-west corner [m, rad]."""
        hx, hy = self.section.world_half
        spacing = 2.0 * self.placeholder.radius + PARK_SPACING
        return np.array([-hx - 2.0 - spacing * slot, -hy - 2.0, 0.0])


def parcel_shapes(scenario: Scenario, stream: list[Arrival]) -> tuple[ParcelShape, ...]:
    return tuple(box_shape(ParcelConfig(size=a.size, mass=a.mass, friction=a.friction)) for a in stream)


def slot_estimate(scenario: Scenario, section: Section) -> int:
    """flow.pool, or Little's law L = λ W with W twice the free transit time, plus a margin.

    From the scenario's rate and sizes alone (not from one seed's draws), so every seed of an
    environment gets the same slots; capped by how many of the smallest boxes the surface holds.
    """
    cfg = scenario.flow
    if cfg.pool:
        return cfg.pool
    radius = max(0.5 * math.hypot(l_, w) for l_, w, _ in cfg.sizes)
    transit = (2.0 * section.half[0] + 2.0 * radius) / cfg.speed
    estimate = math.ceil(cfg.rate / 3600.0 * 2.0 * transit) + SLOT_MARGIN
    area = 4.0 * section.half[0] * section.half[1]
    smallest = min(l_ * w for l_, w, _ in cfg.sizes)
    return max(1, min(estimate, math.ceil(area / smallest)))


def prepare_flow(scenario: Scenario, world_half: np.ndarray) -> FlowSetup:
    cfg = scenario.flow
    stream = arrivals(cfg, scenario.seed)
    shapes = parcel_shapes(scenario, stream)
    section = Section.of(cfg, world_half)
    largest = max(cfg.sizes, key=lambda size: size[0] * size[1] * size[2])
    placeholder = box_shape(ParcelConfig(size=largest, mass=cfg.mass[1], friction=cfg.friction[1]))
    last = stream[-1].t if stream else 0.0
    steps = math.ceil((last + cfg.drain) / scenario.controller.ts) + 1
    # a run needs no more slots than parcels (an environment keeps the estimate for every seed: flow.pool)
    slots = slot_estimate(scenario, section)
    if not scenario.flow.pool:
        slots = min(slots, max(len(stream), 1))
    return FlowSetup(tuple(stream), shapes, section, slots, steps, placeholder)
