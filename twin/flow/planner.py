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
from twin.flow.paths import Motion, route, route_along, sample, smoothstep, timed
from twin.flow.reservations import Limits, Plan, Reservations, exit_length
from twin.flow.section import Section
from twin.models import GRAVITY
from twin.reference import from_positions

ACCEL_SHARE = 0.5  # of the friction limit μ g that the plan uses (the rest is the controller's margin)
DELAY_STEP = 2  # control steps added to an entry or an exit time per planning attempt
MAX_ATTEMPTS = 60  # delays grow by DELAY_GROWTH per try: 60 tries reach far past any drain time
DELAY_GROWTH = 0.2  # a conflict's extra delay (and a blocked entry's wait) grows by at least this share per try
REPLAN_SKIP = 5  # control steps of a replan that cannot be changed any more (it starts where the parcel is)
REJOIN_STEPS = 10  # least control steps over which a replanned parcel rejoins its plan
REJOIN_SPEED = 0.3  # share of the transport speed a parcel may add to rejoin its plan
PLAN_SLACK, MIN_SLACK = 0.2, 0.01  # a new plan's distance beyond the clearance: a share of it, at least [m]
HOLD_ROOM = 0.2  # least length of path over which a delay is taken [m]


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
        hx, hy = self.section.half
        half_w = 0.5 * float(np.ptp(outline[:, 1]))
        y = float(np.clip(lateral, -hy + half_w + 0.01, hy - half_w - 0.01))
        x = -hx + 0.5 * float(np.ptp(outline[:, 0])) + 0.01
        return Motion(np.array([x, y, heading]), self.limits.speed, np.array([1.0, 0.0]))

    def admit(self, pid: int, motion: Motion, shape: ParcelShape, exit_: int, earliest: int) -> Plan | None:
        """Plan a new parcel entering at step ≥ `earliest`; None if no entry within MAX_ATTEMPTS tries is clear."""
        self.shapes[pid], self.entries[pid] = shape, motion
        prev = self.latest_before(pid)
        if prev is not None:  # one behind the other at the infeed: never side by side into a merge
            spacing = self.shapes[prev.id].radius + shape.radius + self.limits.clearance
            earliest = max(earliest, prev.start + math.ceil(spacing / self.limits.speed / self.limits.ts))
        plan = self._search(pid, motion, exit_, earliest, entering=True)
        if plan is not None:
            self.plans[pid] = plan
        return plan

    def finish(self, pid: int) -> None:
        """The parcel has left the surface: its plan no longer reserves anything."""
        if pid in self.plans:
            self.done[pid] = self.plans.pop(pid)

    def replan(self, pid: int, k: int, states: dict[int, Motion]) -> list[int]:
        """Plan parcel `pid` again from `states[pid]` at step k, then every later one its new plan disturbs.

        First it rejoins its own plan (its reservation in space and time stays, so nobody else
        moves); only if that is not clear is it planned afresh, and then every later parcel whose
        plan no longer fits is planned again too. `states` holds the flow-frame motion of the
        parcels on the surface; a later parcel not yet entered is planned again from its entry.
        Returns the ids planned again.
        """
        changed = []
        for other in sorted(i for i in self.plans if i >= pid):
            plan = self.plans[other]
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
            new = self._search(
                other, motion, plan.exit, k if on_surface else plan.start, entering=not on_surface, keep=plan.t_exit
            )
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
        offset[2] = math.remainder(offset[2], 2 * math.pi)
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

    def _fits(self, plan: Plan, pid: int) -> bool:
        higher = self.higher(pid)
        pace = self.pace_time(pid, plan.exit, self.shapes[pid])
        outlines = plan.outlines[: plan.gone - plan.start]
        clear = self.conflict(plan.start, outlines, higher, radius=plan.radius, need=self.limits.clearance)
        return clear is None and plan.t_exit >= pace - 1e-9

    def _pace_time(self, pid: int, exit_: int, shape: ParcelShape) -> float:
        """Earliest exit time singulation allows parcel `pid` (−inf when not singulating or first)."""
        prev = self.latest_before(pid, exit_) if self.limits.singulate else None
        if prev is None:
            return -math.inf
        ex = self.section.exits[exit_]
        return prev.t_exit + (self.limits.gap + 0.5 * (prev.length + exit_length(shape, ex))) / self.limits.speed

    def _search(
        self, pid: int, motion: Motion, exit_: int, earliest: int, *, entering: bool, keep: float = -math.inf
    ) -> Plan | None:
        """The earliest clear plan for parcel `pid` from `motion` at step ≥ `earliest` (a replan: not before `keep`).

        A replanned parcel is first timed back onto its old exit time `keep`, so the parcels behind
        it keep theirs; it is delayed further only if that conflicts.
        """
        lim, ex, shape = self.limits, self.section.exits[exit_], self.shapes[pid]
        accel, length = lim.accel, exit_length(shape, ex)
        higher = self.higher(pid)
        pace = self.pace_time(pid, exit_, shape)
        if entering:  # a new plan keeps some slack beyond the clearance, room for replans to rejoin it
            way = route(motion, ex, shape, speed=lim.speed, accel=accel, entering=True)
            need = lim.clearance + max(PLAN_SLACK * lim.clearance, MIN_SLACK)
        else:  # a parcel on the surface stays on the path it was on, only later (if any of it is left)
            old = self.plans[pid]
            if old.gone - earliest >= 2:
                states = old.reference.states[earliest - old.start :]
                way = route_along(states, motion, self.section, ex, speed=lim.speed, accel=accel)
            else:
                way = route(motion, ex, shape, speed=lim.speed, accel=accel, entering=False)
            need = lim.clearance
        free = timed(way)
        wait, hold = 0, math.inf
        extra = max(0.0, keep - max(pace, earliest * lim.ts + free.t_edge))
        plan = None
        for _ in range(MAX_ATTEMPTS):
            start = earliest + wait
            paced_delay = max(0.0, pace - (start * lim.ts + free.t_edge))
            delay = paced_delay + extra
            prof = free
            if delay > 0.0:
                prof = timed(way, delay=delay, hold_until=hold)
            t_exit = start * lim.ts + prof.t_edge
            if t_exit < start * lim.ts + free.t_edge + delay - 1e-6 and entering:
                # it cannot crawl slowly enough before the place it must wait for: enter later instead
                wait += max(DELAY_STEP, round(DELAY_GROWTH * wait))
                extra = max(0.0, extra - DELAY_STEP * lim.ts)
                continue
            states, s_at = sample(prof, self.section, lim.ts)
            outlines = footprints_at(shape.footprint, states)
            gone = self.gone_index(outlines, ex)
            # a replan starts where the parcel is: the first steps cannot be changed, only what follows
            skip = 0 if entering else REPLAN_SKIP
            hit = self.conflict(start, outlines[:gone], higher, skip=skip, radius=shape.radius, need=need)
            plan = Plan(
                id=pid,
                start=start,
                reference=from_positions(states[:, :2], lim.ts, theta=states[:, 2]),
                outlines=outlines,
                radius=shape.radius,
                gone=start + gone,
                t_exit=t_exit,
                paced=paced_delay > 0.0 and extra == 0.0 and abs(t_exit - pace) < 1e-6,
                exit=exit_,
                length=length,
            )
            if hit is None:
                return plan
            if entering and s_at[hit] < prof.s_buffer + HOLD_ROOM:
                wait += max(DELAY_STEP, round(DELAY_GROWTH * wait))
            else:
                hold = min(hold, float(s_at[hit]) - HOLD_ROOM / 2)
                extra += max(DELAY_STEP * lim.ts, DELAY_GROWTH * extra)
        if entering:
            return None
        # a parcel on the surface must follow something: its most delayed try, the failure counted
        self.failures += 1
        return plan
