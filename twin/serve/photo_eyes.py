"""Photo-eyes over the surface: light barriers that report Blocked while a parcel's footprint cuts their beam.

A flow gets one across its infeed (just inside the edge, where a parcel's footprint is placed) and one on
each exit's edge line (the outlet of a singulation, `Exit<i>` of a sort): the exit eye's rising edge is a
parcel's front crossing the edge and its falling edge the rear, the crossings flow.csv times. More come
from `[[sensors.photo_eyes]]`. Eyes see the true poses, as real light barriers do, not the measurement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.flow.geometry import footprints_at, overlapping
from twin.setup import Setup

INFEED_INSET = 0.05  # [m] the infeed eye's beam inside the infeed edge: an entering footprint starts 0.01 m past it
EXIT_WIDTH_MARGIN = 0.1  # [m] an exit eye spans the largest parcel's diagonal and this much


@dataclass(frozen=True)
class PhotoEye:
    """One beam from `start` to `end` (world, [m])."""

    name: str
    start: np.ndarray  # (2,)
    end: np.ndarray  # (2,)

    def cut_by(self, outline: np.ndarray) -> bool:
        """Whether the convex polygon `outline` (k, 2) meets the beam: the footprints' overlap test on a 2-gon."""
        return bool(overlapping(outline[None], np.stack([self.start, self.end])[None])[0])


@dataclass(frozen=True)
class Edge:
    """A photo-eye changing state after a control step: which, to what, at which simulated time [s]."""

    eye: str
    blocked: bool
    t: float


def photo_eyes(setup: Setup) -> list[PhotoEye]:
    """The scenario's photo-eyes: the flow's own (unless sensors.flow_eyes = false), then [[sensors.photo_eyes]]."""
    s = setup.scenario
    eyes = []
    if setup.flow is not None and s.sensors.flow_eyes:
        section = setup.flow.section
        infeed = section.entry
        x = infeed.x + INFEED_INSET
        ends = section.to_world(np.array([[x, infeed.lo], [x, infeed.hi]]))
        eyes.append(PhotoEye("Infeed", ends[0], ends[1]))
        width = 2.0 * max(shape.radius for shape in setup.flow.shapes) + EXIT_WIDTH_MARGIN
        singulate = s.flow.task == "singulate"
        for i, ex in enumerate(section.exits):
            others = [
                float(np.linalg.norm(o.point - ex.point)) for o in section.exits if o is not ex and o.edge == ex.edge
            ]
            half = 0.5 * min([width, *others])
            along = np.array([-ex.normal[1], ex.normal[0]])
            ends = section.to_world(np.array([ex.point - half * along, ex.point + half * along]))
            eyes.append(PhotoEye("Outlet" if singulate else f"Exit{i}", ends[0], ends[1]))
    for cfg in s.sensors.photo_eyes:
        middle = np.array(cfg.position, dtype=float)
        angle = math.radians(cfg.direction)
        beam = 0.5 * cfg.length * np.array([math.cos(angle), math.sin(angle)])
        eyes.append(PhotoEye(cfg.name, middle - beam, middle + beam))
    return eyes


class PhotoEyeBank:
    """Every photo-eye's state, updated from the parcels' footprints after each control step."""

    def __init__(self, eyes: list[PhotoEye]) -> None:
        self.eyes = eyes
        self.blocked = np.zeros(len(eyes), dtype=bool)

    def update(self, outlines: list[np.ndarray], t: float) -> list[Edge]:
        """The eyes' states under `outlines` (world footprints (k, 2) of the parcels on the surface) at time t."""
        edges = []
        for i, eye in enumerate(self.eyes):
            now = any(eye.cut_by(outline) for outline in outlines)
            if now != self.blocked[i]:
                self.blocked[i] = now
                edges.append(Edge(eye.name, now, t))
        return edges


def outlines(setup: Setup, poses: np.ndarray, active: np.ndarray, ids: list[int]) -> list[np.ndarray]:
    """The world footprints (k, 2) of the parcels in slots `active` (holding parcels `ids`) at `poses` (slots, 3)."""
    shapes = setup.parcel_shapes
    return [footprints_at(shapes[pid].footprint, poses[j])[0] for j, pid in zip(active.tolist(), ids, strict=True)]
