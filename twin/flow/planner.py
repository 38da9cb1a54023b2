"""Timed paths for the parcels of a flow, kept apart in space and time: prioritised planning.

Each parcel, in arrival order, gets a path and a speed profile along it (`twin.flow.paths`), and
its plan is accepted only if its
footprint stays `clearance` away from every plan accepted before it at every control step — the
space–time reservation of prioritised planning (Erdmann & Lozano-Pérez, "On multiple moving
objects", Algorithmica 2, 1987; Silver's reservation table, AIIDE 2005), here with exact footprint
distances instead of grid cells. A parcel that must wait slows down uniformly over the middle of
its path (never below `paths.MIN_CRAWL`), so it reaches its exit lane at full speed; one that cannot
even enter waits upstream (its entry is delayed). Singulation paces the exits the way industrial
gapping does: parcel i crosses the outlet edge no earlier than
T_i = T_{i−1} + (gap + (l_{i−1} + l_i)/2) / speed, so the edge-to-edge gap is the target exactly
when it was waiting for its slot, and larger when it came late.

Speeds respect friction: along the path the acceleration stays within `ACCEL_SHARE` of μ g for the
least grip of the mix, and the lateral acceleration v² κ within it too (a forward–backward pass over
the arc length); one limit for all, so a follower can always brake as hard as its leader.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from twin.conveyor.parcels import ParcelShape
from twin.flow.geometry import footprints_at
from twin.flow.paths import Motion, smoothstep
from twin.flow.reservations import Limits, Plan, Reservations
from twin.flow.section import Section
from twin.flow.timing import REPLAN_SKIP, search
from twin.models import GRAVITY
from twin.planar import wrap_scalar
from twin.reference import from_positions

ACCEL_SHARE = 0.5  # of the friction limit μ g that the plan uses (the rest is the controller's margin)
REJOIN_STEPS = 10  # least control steps over which a replanned parcel rejoins its plan
REJOIN_SPEED = 0.3  # share of the transport speed a parcel may add to rejoin its plan


def planning_accel(least_friction: float) -> float:
    """The acceleration all plans keep within: ACCEL_SHARE of μ g for the least grip of the mix [m/s²].

    One figure for every parcel, so a follower can always brake as hard as the parcel ahead of it.
    """
    return ACCEL_SHARE * least_friction * GRAVITY


class Planner(Reservations):
    """Prioritised planning in arrival order against the plans accepted so far (see the module's doc)."""

    def __init__(self, section: Section, limits: Limits) -> None:
        super().__init__(section, limits)
        self.failures = 0  # replans that found no plan clear of the others

    def entry_motion(self, lateral: float, heading: float, shape: ParcelShape) -> Motion:
        """Where a parcel enters: just inside the infeed edge at its lateral offset, moving at speed."""
        outline = footprints_at(shape.footprint, np.array([0.0, 0.0, heading]))[0]
        infeed = self.section.entry
        half_w = 0.5 * float(np.ptp(outline[:, 1]))
        y = float(np.clip(infeed.y + lateral, infeed.lo + half_w + infeed.margin, infeed.hi - half_w - infeed.margin))
        x = infeed.x + 0.5 * float(np.ptp(outline[:, 0])) + 0.01
        return Motion(np.array([x, y, heading]), self.limits.speed, np.array([1.0, 0.0]))

    def admit(self, pid: int, motion: Motion, shape: ParcelShape, exit_: int, earliest: int) -> Plan | None:
        """Plan a new parcel entering at step ≥ `earliest`; None if no entry within MAX_ATTEMPTS tries is clear.

        With `limits.queue` it enters no sooner than a circumcircle spacing behind the parcel before it;
        otherwise (flow.entry = "footprint") only behind the one before it in its own lane (for the same
        exit): beside parcels for other exits only the exact footprint distances of the search hold
        it back, so lanes enter side by side, while a lane still queues (entering closer behind in
        one lane was measured to make parcels crawl where they merge, and lowered the throughput).
        """
        self.shapes[pid], self.entries[pid] = shape, motion
        prev = self.latest_before(pid, None if self.limits.queue else exit_)
        if prev is not None:  # one behind the other at the infeed (in its lane): never side by side into a merge
            spacing = self.shapes[prev.id].radius + shape.radius + self.limits.clearance
            earliest = max(earliest, prev.start + math.ceil(spacing / self.limits.speed / self.limits.ts))
        plan, _ = search(self, pid, motion, exit_, earliest, entering=True)
        if plan is not None:
            self.plans[pid] = plan
        return plan

    def finish(self, pid: int) -> None:
        """The parcel has left the surface: its plan no longer reserves anything."""
        if pid in self.plans:
            self.done[pid] = self.plans.pop(pid)

    def reroute(
        self, pid: int, exit_: int, k: int, states: dict[int, Motion], entry: Motion | None = None
    ) -> list[int] | None:
        """Send parcel `pid` to exit `exit_`: a new path from where it is at step k, or from its entry if not yet in.

        Clear of the plans of the parcels before it (as its first plan was), or nothing changes
        (None); the later parcels its new plan disturbs are planned again, as after a replan.
        `states` holds the flow-frame motion of the parcels on the surface; `entry` where a parcel
        not yet in enters for its new exit (its own lane with flow.entry = "footprint"; None: where it
        would have). Returns the ids planned again, `pid` first.
        """
        entering = self.plans[pid].start > k
        if entering:
            motion, earliest = entry or self.entries[pid], self.plans[pid].start
        else:
            motion, earliest = states[pid], k
        plan, clear = search(self, pid, motion, exit_, earliest, entering=entering, fresh=True)
        if plan is None or not clear:
            return None
        self.plans[pid] = plan
        return [pid, *self.replan(pid, k, states, own=False)]

    def replan(self, pid: int, k: int, states: dict[int, Motion], *, own: bool = True) -> list[int]:
        """Plan parcel `pid` again from `states[pid]` at step k, then every later one its new plan disturbs.

        First it rejoins its own plan (its reservation in space and time stays, so nobody else
        moves); only if that is not clear is it planned afresh, and then every later parcel whose
        plan no longer fits is planned again too. `states` holds the flow-frame motion of the
        parcels on the surface; a later parcel not yet entered is planned again from its entry.
        Returns the ids planned again. With `own` False `pid` keeps its plan and only the later ones are.
        """
        changed = []
        for other in sorted(i for i in self.plans if i >= pid):
            plan = self.plans[other]
            if other == pid and not own:
                continue
            if other != pid and self.fits(plan, other):
                continue
            on_surface = plan.start <= k
            if on_surface and other not in states:
                continue
            motion = states[other] if on_surface else self.entries[other]
            paced_ok = plan.t_exit >= self.pace_time(other, plan.exit, self.shapes[other]) - 1e-9
            rejoined = self._rejoin(plan, motion, k) if on_surface and paced_ok else None
            if rejoined is not None:
                self.plans[other] = rejoined
                changed.append(other)
                continue
            start = k if on_surface else plan.start
            new, clear = search(self, other, motion, plan.exit, start, entering=not on_surface, keep=plan.t_exit)
            self.failures += new is not None and not clear  # on the surface: its most delayed try, counted
            if new is not None:
                new.paced = plan.paced and abs(new.t_exit - plan.t_exit) < 1e-6  # back on its slot's schedule
                self.plans[other] = new
                changed.append(other)
        return changed

    def _rejoin(self, plan: Plan, motion: Motion, k: int) -> Plan | None:
        """The plan from where the parcel is, blending back onto its old plan at the same times, if clear.

        The offset fades with a smoothstep over enough steps that the extra speed stays within
        REJOIN_SPEED of the transport speed; None if the blend would outlast the plan or meet another.
        """
        lim, section = self.limits, self.section
        old = plan.reference.states[k - plan.start : plan.gone - plan.start + 1]
        if len(old) < 2:  # the parcel outlived its plan (it stood still): nothing left to rejoin
            return None
        pose = section.poses_to_world(motion.pose)
        offset = pose - old[0]
        offset[2] = wrap_scalar(offset[2])
        steps = max(REJOIN_STEPS, math.ceil(1.875 * np.hypot(*offset[:2]) / (REJOIN_SPEED * lim.speed * lim.ts)))
        if steps >= len(old):
            return None
        fade = 1.0 - smoothstep(np.arange(len(old)) / steps)
        states = old + fade[:, None] * offset
        shape = self.shapes[plan.id]
        outlines = footprints_at(shape.footprint, states)
        higher = self.higher(plan.id)
        need = self.limits.clearance
        if self.conflict(k, outlines, higher, radius=plan.radius, need=need, skip=REPLAN_SKIP) is not None:
            return None
        tail = plan.reference.states[plan.gone - plan.start + 1 :]  # past the edge: as before
        states = np.vstack([states, tail])
        return dataclasses.replace(
            plan,
            start=k,
            reference=from_positions(states[:, :2], lim.ts, theta=states[:, 2]),
            outlines=footprints_at(shape.footprint, states),
        )
