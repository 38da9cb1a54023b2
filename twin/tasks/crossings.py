"""When a parcel's footprint crosses the section's edges: its front (a photo-eye's first sight), centre and rear.

Crossings are timed between control steps by linear interpolation of the signed distances past each
edge line, so exit times (and the gaps measured from them) are finer than one step's travel. On an
outline a parcel leaves across an edge only where its centre crossed between the edge's ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from twin.compiled import arg, jit, warm_with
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


@jit
def _past(outline, pose, normals, lines, before, now):
    """Signed distances (edges, 3) past each edge line of the front, centre and rear into `now`; whether any crossed.

    A quantity crossed its edge's line when it was at most 0 `before` and is past it now. (In numpy,
    25 µs a parcel and step: a flow's bookkeeping's largest part.)
    """
    crossed = False
    for e in range(len(lines)):
        front, rear = -np.inf, np.inf
        for v in range(len(outline)):
            d = outline[v, 0] * normals[e, 0] + outline[v, 1] * normals[e, 1] - lines[e]
            front, rear = max(front, d), min(rear, d)
        now[e, 0], now[e, 2] = front, rear
        now[e, 1] = normals[e, 0] * pose[0] + normals[e, 1] * pose[1] - lines[e]
        for q in range(3):
            crossed = crossed or (before[e, q] <= 0.0 and now[e, q] > 0.0)
    return crossed


warm_with(lambda: _past(np.zeros((4, 2)), np.zeros(3), np.ones((4, 2)), np.ones(4), np.ones((4, 3)), np.empty((4, 3))))


class EdgeCrossings:
    """The crossings of every parcel on the surface of a section across its edges (`Section.crossings`)."""

    def __init__(self, edges: Crossings, ts: float) -> None:
        self.ts = ts
        self._names = edges.names
        self._normals = arg(edges.normals)
        self._lines = arg(edges.lines)
        self._never = np.ones((len(edges.names), 3))  # a first step's "before": no line crossed
        self._segments = edges.segments
        self._tracks: dict[int, _Track] = {}

    def start(self, pid: int) -> None:
        """Parcel `pid` is on the surface from now on."""
        self._tracks[pid] = _Track()

    def update(self, pid: int, pose: np.ndarray, outline: np.ndarray, t: float) -> Exit | None:
        """Parcel `pid` is at `pose` with footprint `outline` (corners, 2) at time t: its exit, once its rear is out."""
        track = self._tracks[pid]
        now = np.empty((len(self._names), 3))  # (edges, front/centre/rear)
        before, before_pose = track.prev, track.prev_pose
        pose = arg(pose)
        moved = _past(arg(outline), pose, self._normals, self._lines, self._never if before is None else before, now)
        if moved and before is not None and before_pose is not None:
            crossed = (before <= 0.0) & (now > 0.0)
            # the fraction of the step at which the front, centre and rear crossed each edge's line
            share = -before / np.where(now != before, now - before, 1.0)
            at = t - self.ts + share * self.ts
            for e in np.flatnonzero(crossed.any(axis=1)).tolist():  # most steps: none
                edge = self._names[e]
                if crossed[e, 0]:
                    track.front_t[edge] = float(at[e, 0])
                if crossed[e, 1]:
                    step = pose - before_pose
                    step[2] = wrap_scalar(step[2])  # a heading read in (−π, π] may wrap
                    centre_pose = before_pose + share[e, 1] * step
                    if self._between_ends(e, centre_pose[:2]):
                        track.centre[edge] = (centre_pose, float(at[e, 1]))
                if crossed[e, 2] and (self._segments is None or edge in track.centre):
                    del self._tracks[pid]
                    where, _ = track.centre.get(edge, (before_pose, float(at[e, 2])))
                    return Exit(edge, float(at[e, 2]), where, track.front_t.get(edge, math.nan))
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
