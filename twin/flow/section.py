"""The section a flow crosses, seen in the flow frame: its extent, the infeed edge and the exits.

The flow frame has x along the flow (away from the infeed edge) and y to its left, centred on the
surface; planning happens there, so every infeed edge is the same problem turned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.flow.config import FlowConfig, edge_of, far_edge, infeed_frame

EDGE_NORMALS = {"east": (1.0, 0.0), "west": (-1.0, 0.0), "north": (0.0, 1.0), "south": (0.0, -1.0)}  # outward


@dataclass(frozen=True)
class Exit:
    """An exit in the flow frame: its point on the edge, the edge's outward unit normal, the exit heading [rad]."""

    point: np.ndarray  # (2,)
    normal: np.ndarray  # (2,)
    heading: float
    edge: str  # the world edge it lies on

    @property
    def line(self) -> float:
        """The edge's offset along the normal: a point p is past the edge when normal · p > line."""
        return float(self.normal @ self.point)


@dataclass(frozen=True)
class Section:
    """The surface in the flow frame (half extents `half` [m]) and the world angle of the flow frame's x."""

    angle: float
    half: np.ndarray  # (2,) half length along the flow, half width
    world_half: np.ndarray  # (2,) the surface's half extents in the world
    exits: tuple[Exit, ...]

    @classmethod
    def of(cls, cfg: FlowConfig, world_half: np.ndarray) -> Section:
        frame = infeed_frame(cfg.infeed)
        half = np.array(world_half if frame.along_x else world_half[::-1], dtype=float)
        world_half = np.asarray(world_half, dtype=float)
        if cfg.task == "sort":
            points = [np.array(p, dtype=float) for p in cfg.exits]
        else:
            far = np.array(EDGE_NORMALS[far_edge(cfg.infeed)]) * world_half
            points = [np.array(cfg.outlet, dtype=float) if cfg.outlet else far]
        section = cls(frame.angle, half, world_half, ())
        exits = []
        for p in points:
            edge = edge_of(tuple(p), tuple(world_half)) or far_edge(cfg.infeed)
            normal = section.vector_to_flow(np.array(EDGE_NORMALS[edge]))
            exits.append(
                Exit(section.to_flow(p), normal, math.atan2(normal[1], normal[0]) + math.radians(cfg.heading), edge)
            )
        return cls(frame.angle, half, world_half, tuple(exits))

    def _rot(self, angle: float) -> np.ndarray:
        c, s = math.cos(angle), math.sin(angle)
        return np.array([[c, -s], [s, c]])

    def to_flow(self, xy: np.ndarray) -> np.ndarray:
        """World points (…, 2) in the flow frame."""
        return np.asarray(xy) @ self._rot(self.angle)

    def vector_to_flow(self, v: np.ndarray) -> np.ndarray:
        return np.asarray(v) @ self._rot(self.angle)

    def to_world(self, xy: np.ndarray) -> np.ndarray:
        """Flow-frame points (…, 2) in the world."""
        return np.asarray(xy) @ self._rot(self.angle).T

    def poses_to_world(self, poses: np.ndarray) -> np.ndarray:
        """Flow-frame poses (…, 3) in the world (θ turned by the frame's angle)."""
        out = np.array(poses, dtype=float)
        out[..., :2] = self.to_world(out[..., :2])
        out[..., 2] += self.angle
        return out

    def poses_to_flow(self, poses: np.ndarray) -> np.ndarray:
        out = np.array(poses, dtype=float)
        out[..., :2] = self.to_flow(out[..., :2])
        out[..., 2] -= self.angle
        return out

    def nearest_exit(self, edge: str, point_world: np.ndarray) -> int:
        """The exit on `edge` nearest to `point_world` (2,), or −1 when the edge has none."""
        best, where = -1, math.inf
        p = self.to_flow(point_world)
        for i, ex in enumerate(self.exits):
            if ex.edge == edge and (d := float(np.linalg.norm(ex.point - p))) < where:
                best, where = i, d
        return best
