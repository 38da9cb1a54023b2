"""When a parcel's footprint crosses the section's edges: its front (a photo-eye's first sight), centre and rear.

Crossings are timed between control steps by linear interpolation of the signed distances past each
edge line, so exit times (and the gaps measured from them) are finer than one step's travel. On an
outline a parcel leaves across an edge only where its centre crossed between the edge's ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from twin.flow.section import Crossings
from twin.planar import wrap_scalar


@dataclass(frozen=True)
class Exit:
    """A parcel wholly past an edge: which, when its rear crossed, its pose as its centre crossed, its front's time."""

    edge: str
    t: float
    centre_pose: np.ndarray
    front_t: float


@dataclass
class _Track:
    """Signed distances of one parcel's front, centre and rear past each edge, kept from the previous step."""

    prev: np.ndarray | None = None  # (edges, 3) front, centre, rear
    prev_pose: np.ndarray | None = None
    front_t: dict[str, float] = field(default_factory=dict)
    centre: dict[str, tuple[np.ndarray, float]] = field(default_factory=dict)


class EdgeCrossings:
    """The crossings of every parcel on the surface of a section across its edges (`Section.crossings`)."""

    def __init__(self, edges: Crossings, ts: float) -> None:
        self.ts = ts
        self._names = edges.names
        self._normals = edges.normals
        self._lines = edges.lines
        self._segments = edges.segments
        self._tracks: dict[int, _Track] = {}

    def start(self, pid: int) -> None:
        """Parcel `pid` is on the surface from now on."""
        self._tracks[pid] = _Track()

    def update(self, pid: int, pose: np.ndarray, outline: np.ndarray, t: float) -> Exit | None:
        """Parcel `pid` is at `pose` with footprint `outline` (corners, 2) at time t: its exit, once its rear is out."""
        track = self._tracks[pid]
        along = outline @ self._normals.T - self._lines  # (corners, edges)
        centre = self._normals @ pose[:2] - self._lines
        now = np.column_stack([along.max(axis=0), centre, along.min(axis=0)])  # (4 edges, front/centre/rear)
        if track.prev is not None and track.prev_pose is not None:
            for e, edge in enumerate(self._names):
                before, after = track.prev[e], now[e]
                # the fraction of the step at which the front, centre and rear crossed this edge's line
                share = -before / np.where(after != before, after - before, 1.0)
                crossed = (before <= 0.0) & (after > 0.0)
                at = t - self.ts + share * self.ts
                if crossed[0]:
                    track.front_t[edge] = float(at[0])
                if crossed[1]:
                    step = pose - track.prev_pose
                    step[2] = wrap_scalar(step[2])  # a heading read in (−π, π] may wrap
                    centre_pose = track.prev_pose + share[1] * step
                    if self._between_ends(e, centre_pose[:2]):
                        track.centre[edge] = (centre_pose, float(at[1]))
                if crossed[2] and (self._segments is None or edge in track.centre):
                    del self._tracks[pid]
                    where, _ = track.centre.get(edge, (track.prev_pose, float(at[2])))
                    return Exit(edge, float(at[2]), where, track.front_t.get(edge, math.nan))
        track.prev, track.prev_pose = now, pose.copy()
        return None

    def _between_ends(self, e: int, point: np.ndarray) -> bool:
        """Whether `point` on edge e's line lies between the edge's ends (always, for the rectangle's lines)."""
        if self._segments is None:
            return True
        a, b = self._segments[e]
        d = b - a
        t = float((point - a) @ d) / float(d @ d)
        return -1e-9 <= t <= 1.0 + 1e-9
