"""Replanning a flow's strays: a parcel further than `flow.replan` from its plan is planned again, with back-off.

A parcel just replanned is left alone for a few steps (its controller takes the new plan up); one
whose replans find no clear plan (blocked, or not following) is tried again ever later.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from twin.flow.paths import Motion
from twin.flow.planner import Planner
from twin.flow.section import Section
from twin.planar import to_world

REPLAN_EVERY = 5  # control steps at least between two replans of a parcel
REPLAN_BACKOFF = 80  # the longest wait [control steps] after replans that found no clear plan


class Replanning:
    """Which parcels strayed from their plans, and their new plans (and those of the parcels they displace)."""

    def __init__(self, planner: Planner, section: Section, tolerance: float) -> None:
        self.planner, self.section, self.tolerance = planner, section, tolerance
        self._replanned: dict[int, int] = {}  # parcel id -> the step it was last replanned
        self._wait: dict[int, int] = {}  # parcel id -> steps before it may be replanned again

    def __call__(self, k: int, on_surface: Sequence[tuple[int, int]], measured: np.ndarray) -> list[int]:
        """Replan the strays among `on_surface` (slot, parcel id) at step k; every parcel whose plan changed."""
        plans = self.planner.plans
        strayed = []
        for j, pid in on_surface:
            if k < self._replanned.get(pid, -1) + self._wait.get(pid, REPLAN_EVERY):
                continue  # just replanned: give the controller time to take the new plan up
            if np.hypot(*(measured[j, :2] - plans[pid].state(k)[:2])) > self.tolerance:
                strayed.append(pid)
        if not strayed:
            return []
        motions = {pid: self.motion(pid, measured[j], k) for j, pid in on_surface}
        changed = []
        for pid in sorted(strayed):
            failures = self.planner.failures
            for other in self.planner.replan(pid, k, motions):
                changed.append(other)
                self._replanned[other] = k
            failed = self.planner.failures > failures
            self._wait[pid] = min(2 * self._wait.get(pid, REPLAN_EVERY), REPLAN_BACKOFF) if failed else REPLAN_EVERY
        return changed

    def replanned(self, ids: Sequence[int], k: int) -> None:
        """Parcels given new plans at step k by someone else (a routing order): left alone for a few steps too."""
        for pid in ids:
            self._replanned[pid] = k

    def motion(self, pid: int, measured: np.ndarray, k: int) -> Motion:
        """Where a parcel is (flow frame), moving along its plan's direction at its speed along it.

        The plan's direction rather than the measured velocity's: a controller correcting an error
        moves sideways for a moment, and a path leaving that way would swing out of the section.
        """
        section = self.section
        plan = self.planner.plans[pid]
        pose = section.poses_to_flow(measured[:3])
        ahead = section.vector_to_flow(plan.state(k + 1)[:2] - plan.state(k)[:2])
        if np.linalg.norm(ahead) < 1e-9:
            ahead = section.exits[plan.exit].normal
        ahead = ahead / np.linalg.norm(ahead)
        world = to_world(measured[3:5], measured[2])
        speed = max(float(section.vector_to_flow(world) @ ahead), 0.0)
        return Motion(pose, speed, ahead)
