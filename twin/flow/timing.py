"""The earliest clear timing of a parcel along its route: delays grown until its footprint meets no earlier plan.

A parcel that must wait crawls uniformly before the place it would meet another (its speed profile
holds back from there); one that cannot even enter waits upstream (its entry is delayed). A replan
is first timed back onto its old exit time, so the parcels behind it keep theirs.
"""

from __future__ import annotations

import math

from twin.flow.geometry import footprints_at
from twin.flow.paths import Motion, route, route_along, sample, timed
from twin.flow.reservations import Plan, Reservations, exit_length
from twin.reference import from_positions

DELAY_STEP = 2  # control steps added to an entry or an exit time per planning attempt
MAX_ATTEMPTS = 60  # delays grow by DELAY_GROWTH per try: 60 tries reach far past any drain time
DELAY_GROWTH = 0.2  # a conflict's extra delay (and a blocked entry's wait) grows by at least this share per try
REPLAN_SKIP = 5  # control steps of a replan that cannot be changed any more (it starts where the parcel is)
PLAN_SLACK, MIN_SLACK = 0.2, 0.01  # a new plan's distance beyond the clearance: a share of it, at least [m]
HOLD_ROOM = 0.2  # least length of path over which a delay is taken [m]


def search(
    res: Reservations,
    pid: int,
    motion: Motion,
    exit_: int,
    earliest: int,
    *,
    entering: bool,
    keep: float = -math.inf,
    fresh: bool = False,
) -> tuple[Plan | None, bool]:
    """The earliest clear plan for parcel `pid` from `motion` at step ≥ `earliest` (a replan: not before `keep`).

    A replan follows the path its parcel was on; `fresh` (a parcel sent to another exit) finds a new one.

    Returns the plan (None: an entry found none within MAX_ATTEMPTS tries) and whether it is clear;
    a parcel on the surface must follow something, so a replan gets its most delayed try.

    A replanned parcel is first timed back onto its old exit time `keep`, so the parcels behind
    it keep theirs; it is delayed further only if that conflicts.
    """
    lim, ex, shape = res.limits, res.section.exits[exit_], res.shapes[pid]
    accel, length = lim.accel, exit_length(shape, ex)
    higher = res.higher(pid)
    pace = res.pace_time(pid, exit_, shape)
    walls = res.section.flow_walls  # an outline's (None: the rectangle's): paths keep inside it
    if entering:  # a new plan keeps some slack beyond the clearance, room for replans to rejoin it
        way = route(
            motion, ex, shape, speed=lim.speed, accel=accel, entering=True, walls=walls, clearance=lim.clearance
        )
        need = lim.clearance + max(PLAN_SLACK * lim.clearance, MIN_SLACK)
    else:  # a parcel on the surface stays on the path it was on, only later (if any of it is left)
        old = res.plans[pid]
        if not fresh and old.gone - earliest >= 2:
            states = old.reference.states[earliest - old.start :]
            way = route_along(states, motion, res.section, ex, speed=lim.speed, accel=accel)
        else:
            way = route(
                motion, ex, shape, speed=lim.speed, accel=accel, entering=False, walls=walls, clearance=lim.clearance
            )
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
        states, s_at = sample(prof, res.section, lim.ts)
        outlines = footprints_at(shape.footprint, states)
        gone = res.gone_index(outlines, ex)
        # a replan starts where the parcel is: the first steps cannot be changed, only what follows
        skip = 0 if entering else REPLAN_SKIP
        hit = res.conflict(start, outlines[:gone], higher, skip=skip, radius=shape.radius, need=need)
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
            return plan, True
        if entering and s_at[hit] < prof.s_buffer + HOLD_ROOM:
            wait += max(DELAY_STEP, round(DELAY_GROWTH * wait))
        else:
            hold = min(hold, float(s_at[hit]) - HOLD_ROOM / 2)
            extra += max(DELAY_STEP * lim.ts, DELAY_GROWTH * extra)
    return (None if entering else plan), False
