"""A flow as a task: arrivals are planned, placed in free parcel slots, tracked, and parked when gone.

One control step: the task plans the parcels that arrived (prioritised planning, see
`twin.flow.planner`) and places those whose planned entry has come; every parcel on the surface
is measured, replanned if it strayed more than `flow.replan` from its plan, and commanded along
its plan (by its own MPC in `twin run`, by a policy in Flow-v0); after the plant's step, edge
crossings are timed, parcels wholly past an edge are parked, and contacts between parcels are
counted as collisions.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from typing import TYPE_CHECKING, Any

import numpy as np

from twin.errors import ScenarioError
from twin.flow.arrivals import Arrival, more_arrivals
from twin.flow.geometry import footprints_at
from twin.flow.paths import Motion
from twin.flow.planner import Planner, planning_accel
from twin.flow.reservations import Limits, Plan
from twin.flow.setup import MAX_ARRIVALS, MAX_PLANNED_STEPS, free_transit
from twin.models import ParcelModel
from twin.outputs.flow_log import CollisionEvent, FlowLog, ParcelRecord, flow_summary, flow_warnings
from twin.planar import wrap_scalar
from twin.status import Outcome, RunStatus
from twin.tasks.crossings import EdgeCrossings, Exit
from twin.tasks.replanning import Replanning
from twin.tasks.watch import FlowWatch, least_clearance

if TYPE_CHECKING:
    from twin.plant import Plant
    from twin.sensor import PoseSensor
    from twin.setup import Setup


MAX_RATE_ORDERS = 1000  # flow-rate orders one run takes (each is a line of metrics.json)


class FlowTask:
    """Arrivals → plans → slots; the records of every parcel; exits, collisions and clearance."""

    def __init__(self, setup: Setup, plant: Plant) -> None:
        s = setup.scenario
        assert setup.flow is not None and s.flow is not None, "a flow task needs a [flow] scenario"
        self.setup, self.flow, self.plant = setup, setup.flow, plant
        self.cfg, self.ctrl_cfg, self.ts = s.flow, s.controller, s.controller.ts
        self.horizon = s.controller.horizon
        self.roller_friction = s.conveyor.friction
        self.planner = Planner(
            self.flow.section,
            Limits(
                speed=s.flow.speed,
                gap=s.flow.gap,
                clearance=s.flow.clearance,
                ts=self.ts,
                singulate=s.flow.task == "singulate",
                accel=planning_accel(min(s.flow.friction[0], s.conveyor.friction)),
                queue=s.flow.entry == "queue",
            ),
        )
        self.pending = deque(self.flow.arrivals)
        self.waiting: list[int] = []  # planned, not yet on the surface
        slots = self.flow.slots
        self.slots = slots
        self.parcel_in: list[int | None] = [None] * slots
        assert self.flow.section.crossings is not None  # Section.of lays out the edges
        self.crossings = EdgeCrossings(self.flow.section.crossings, self.ts)
        self.replanning = Replanning(self.planner, self.flow.section, s.flow.replan)
        self.watch = FlowWatch(setup.layout)
        self._last_delivered: dict[int, ParcelRecord] = {}  # per exit
        self.log = FlowLog([_record(a) for a in self.flow.arrivals])
        self.last_arrival = self.flow.arrivals[-1].t if self.flow.arrivals else 0.0
        self.rate = s.flow.rate  # [parcels/h] the arrivals' rate now (a served flow may be ordered another)
        self.rate_orders: list[tuple[float, float]] = []  # (t [s], rate [1/h]) of every order so far
        self._covered = s.flow.duration  # [s] how far the stream is drawn (a Poisson stream's extension starts there)
        self._last_t = 0.0  # [s] when the last parcel that arrived did
        self._last_measured = (0, np.zeros((slots, 6)))  # (k, the states measured at step k): a routing order's start
        # a routing order found clear by why_not_route: (parcel, exit, the plans with it, ids planned again, k,
        # where it enters if not yet in)
        self._route: tuple[int, int, dict[int, Plan], list[int], int, Motion] | None = None

    # -- before the commands -----------------------------------------------------------------------
    def begin(self, k: int, sensor: PoseSensor) -> Outcome | None:
        """Plan the arrivals up to step k and place those whose entry has come; an outcome if it cannot."""
        t = k * self.ts
        while self.pending and self.pending[0].t <= t + 1e-9:
            a = self.pending.popleft()
            self._last_t = a.t
            shape = self.flow.shapes[a.id]
            motion = self._entry(a, a.exit)
            plan = self.planner.admit(a.id, motion, shape, a.exit, max(k, math.ceil(a.t / self.ts - 1e-9)))
            if plan is None:
                self.log.records[a.id].status = "rejected"
            else:
                self.waiting.append(a.id)
        for pid in [p for p in self.waiting if self.planner.plans[p].start <= k]:
            free = [j for j, held in enumerate(self.parcel_in) if held is None]
            if not free:
                return Outcome(
                    RunStatus.PLANT_FAULT,
                    f"parcel {pid} arrives at t = {t:.2f} s with all {self.flow.slots} parcel slots on the surface; "
                    "set flow.pool higher",
                )
            self._place(pid, free[0], k, sensor)
            self.waiting.remove(pid)
        return None

    def _place(self, pid: int, slot: int, k: int, sensor: PoseSensor) -> None:
        plan, shape = self.planner.plans[pid], self.flow.shapes[pid]
        pose = plan.state(k)
        twist = plan.reference.twist[min(k - plan.start, plan.reference.steps - 1)]
        model = self.parcel_model(pid)
        self.plant.place(slot, shape, pose, twist, np.array([model.accel_max, model.alpha_max]))
        sensor.restart(slot, np.concatenate([pose, twist]))
        self.parcel_in[slot] = pid
        self.crossings.start(pid)
        rec = self.log.records[pid]
        rec.entry_x, rec.entry_y, rec.entry_theta = (float(v) for v in pose)
        rec.entry_t, rec.status = k * self.ts, "on_surface"

    def why_not_route(self, pid: int, exit_: int) -> str | None:
        """Why parcel `pid` cannot be sent to exit `exit_` now, or None if it can (`route` then does).

        Before it arrives the order only changes where the plan made then will go. A parcel planned
        already (waiting upstream, or on the surface from where it was last measured) gets a new
        path to that exit, clear of the plans of the parcels before it, and the later ones give way
        as after a replan; if none is clear now the order is refused and the parcel keeps its plan.
        The new plans found here are what `route` installs.
        """
        self._route = None
        if not 0 <= exit_ < len(self.flow.section.exits):
            return f"exit {exit_}: allowed: 0 to {len(self.flow.section.exits) - 1}"
        if any(a.id == pid for a in self.pending):
            return None
        status = self.log.records[pid].status
        if pid not in self.planner.plans or status not in ("waiting", "on_surface"):
            return f"parcel {pid} is {status}; allowed: a parcel still to come, waiting or on the surface"
        if self.planner.plans[pid].exit == exit_:
            return None
        k, measured = self._last_measured
        motions = {p: self.replanning.motion(p, measured[j], k) for j, p in self.on_surface()}
        entry = self._entry(self.flow.arrivals[pid], exit_)
        planner = self.planner
        plans, failures = dict(planner.plans), planner.failures
        changed = planner.reroute(pid, exit_, k, motions, entry)
        if changed is not None:
            self._route = (pid, exit_, planner.plans, changed, k, entry)
        planner.plans, planner.failures = plans, failures  # the order is only carried out by route()
        if changed is None:
            return f"parcel {pid}: no path to exit {exit_} clear of the parcels before it now; it keeps its plan"
        return None

    def route(self, pid: int, exit_: int) -> None:
        """Send parcel `pid` to exit `exit_` instead (a routing order, checked by `why_not_route` just before)."""
        for i, a in enumerate(self.pending):
            if a.id == pid:
                self.pending[i] = dataclasses.replace(a, exit=exit_)
        found = self._route
        if found is None or found[:2] != (pid, exit_) or found[4] != self._last_measured[0]:
            # not what the check just found (a step came between): found again, or the order lapses
            found = self._route if self.why_not_route(pid, exit_) is None else None
        self._route = None
        if found is not None and found[:2] == (pid, exit_):
            _, _, plans, changed, k, entry = found
            self.planner.plans = plans
            if plans[pid].start > k:  # not yet in: it enters where its new plan starts
                self.planner.entries[pid] = entry
            self.replanning.replanned(changed, k)
            for other in changed[1:]:
                self.log.records[other].replans += 1
        self.log.records[pid].target_exit = exit_

    def _entry(self, a: Arrival, exit_: int) -> Motion:
        """Where arrival `a` enters the section going to exit `exit_` (in that exit's lane with footprint entry)."""
        lateral = a.lateral
        if self.cfg.entry == "footprint":  # each parcel in its exit's lane across the infeed
            lateral = self.flow.section.lane_offset(exit_, a.lateral, self.cfg.lateral_spread)
        return self.planner.entry_motion(lateral, a.heading, self.flow.shapes[a.id])

    def on_surface(self) -> list[tuple[int, int]]:
        """(slot, parcel id) of every parcel on the surface."""
        return [(int(j), self.parcel_id(int(j))) for j in self.active()]

    def why_not_rate(self, rate: float) -> str | None:
        """Why the parcels still to come cannot arrive at `rate` [parcels/h] from now, or None (`set_rate`).

        A higher rate is refused when even its mean number of parcels on the surface (at the free
        transit time) exceeds the slots; nearer that, a burst can still fill them all and stop the run.
        """
        scenario = self.setup.scenario
        try:
            cfg = dataclasses.replace(self.cfg, rate=rate)
        except ScenarioError as exc:
            return str(exc)
        if len(self.rate_orders) >= MAX_RATE_ORDERS:
            return f"flow.rate: {len(self.rate_orders)} orders so far; allowed: at most {MAX_RATE_ORDERS} per run"
        if rate <= self.rate:
            return None
        # cancelled parcels keep their records, and every plan is kept for the outputs: both limits of a run hold
        now = self._last_measured[0] * self.ts
        parcels = len(self.log.records) + math.ceil(rate / 3600.0 * max(self.last_arrival - now, 0.0))
        transit = free_transit(dataclasses.replace(scenario, flow=cfg), self.flow.section)
        if parcels > MAX_ARRIVALS or parcels * transit / self.ts > MAX_PLANNED_STEPS:
            return (
                f"flow.rate = {rate:g}: would bring the run to about {parcels} parcels of {transit / self.ts:.0f} "
                f"planned steps each; allowed: at most {MAX_ARRIVALS} parcels and {MAX_PLANNED_STEPS:.0e} planned "
                "steps per run"
            )
        # Little's law with the free transit time: the parcels on the surface at once, on average
        mean = math.ceil(rate / 3600.0 * transit)
        if mean > self.slots:
            return (
                f"flow.rate = {rate:g}: keeps about {mean} parcels on the surface and the twin holds {self.slots} "
                f"parcel slots; allowed: a rate its slots carry (serve it with a larger flow.pool)"
            )
        return None

    def set_rate(self, rate: float, k: int) -> None:
        """From step k on the parcels still to come arrive at `rate` [parcels/h] (checked by `why_not_rate`).

        Their gaps from now scale by the old rate over the new: exact for either stream (a scaled
        exponential gap is an exponential gap at the new rate, a fixed one the new period). Parcels
        pushed past the stream's last arrival are cancelled (the run's length was set when it
        started); a stream that now ends early is followed, up to that time, by new parcels drawn
        from the seed for this order (`twin.flow.arrivals.more_arrivals`, ids after the stream's).
        """
        t, end, scale = k * self.ts, self.last_arrival, self.rate / rate
        kept: deque[Arrival] = deque()
        for a in self.pending:
            when = t + (a.t - t) * scale if a.t > t else a.t
            record = self.log.records[a.id]
            if when > end + 1e-9:
                record.status = "cancelled"
                continue
            record.arrival_t = when
            kept.append(dataclasses.replace(a, t=when))
        self.pending = kept
        # how far the stream is drawn now: scaled, and never past its end (what lay beyond was cancelled)
        self._covered = min(t + max(self._covered - t, 0.0) * scale, end)
        self.rate = rate
        self.rate_orders.append((t, rate))
        if self.cfg.arrival == "poisson":
            after = self._covered  # memoryless: the stream at the new rate goes on from where it is drawn to
        else:  # a period after the last parcel, and not before now
            after = max(kept[-1].t if kept else self._last_t, t - 3600.0 / rate)
        if after >= end:
            return
        more = more_arrivals(
            self.cfg,
            self.setup.scenario.seed,
            len(self.rate_orders),
            first_id=len(self.flow.arrivals),
            after=after,
            until=end,
            rate=rate,
        )
        self._covered = end
        self.flow.extend(self.setup.scenario, more)
        self.log.records.extend(_record(a) for a in more)
        self.pending.extend(more)

    def parcel_model(self, pid: int) -> ParcelModel:
        """What parcel `pid`'s controller predicts with: the scenario's model, the parcel's friction limits."""
        limits = self.flow.shapes[pid].friction_limits(self.roller_friction)
        return ParcelModel(self.ctrl_cfg.model, self.ctrl_cfg.dynamics, *limits)

    def active(self) -> np.ndarray:
        return np.array([j for j, pid in enumerate(self.parcel_in) if pid is not None], dtype=int)

    def parcel_id(self, j: int) -> int:
        pid = self.parcel_in[j]
        assert pid is not None, f"slot {j} is parked"
        return pid

    def measured(self, k: int, measured: np.ndarray) -> None:
        """Plan again every parcel further than flow.replan from where its plan has it now."""
        self._last_measured = (k, measured)
        for pid in self.replanning(k, self.on_surface(), measured):
            self.log.records[pid].replans += 1

    def window(self, k: int, j: int) -> tuple[np.ndarray, np.ndarray]:
        """Slot j's plan from step k: poses (H+1, 3) and twists (H, 3), as a controller receives them."""
        return self.planner.plans[self.parcel_id(j)].window(k, self.horizon)

    # -- after the plant's step ------------------------------------------------------------------
    def stepped(self, k: int) -> None:
        """Time edge crossings, park parcels wholly past an edge, count collisions and the least clearance."""
        poses = self.plant.observe()
        t = (k + 1) * self.ts
        active = self.active()
        ids = {int(j): self.parcel_id(int(j)) for j in active}
        outlines = {j: footprints_at(self.flow.shapes[ids[int(j)]].footprint, poses[j])[0] for j in active}
        for a, b in self.watch.new_collisions(self.plant.parcel_contacts(active), ids):
            self.log.events.append(CollisionEvent(t, a, b))
            self.log.records[a].collisions += 1
            self.log.records[b].collisions += 1
        self.log.clearance.append(least_clearance([outlines[j] for j in active]))
        shapes = [self.flow.shapes[ids[int(j)]] for j in active]
        self.log.rollers_active.append(self.watch.rollers_at_work(self.plant.log, shapes, poses[active]))
        for j in active.tolist():
            pid = self.parcel_id(j)
            out = self.crossings.update(pid, poses[j], outlines[j], t)
            if out is not None:
                self._leave(j, pid, out)
        self.log.on_surface.append(len(active))  # during the step, as the trace has them
        self.log.delivered.append(len(self.log.deliveries))

    def _leave(self, j: int, pid: int, out: Exit) -> None:
        """Parcel `pid` left across an edge: delivered at the exit there (or lost), its slot parked."""
        rec, section = self.log.records[pid], self.flow.section
        where = out.centre_pose
        rec.exit = section.nearest_exit(out.edge, where[:2])
        rec.status = "delivered" if rec.exit >= 0 else "lost"
        rec.exit_t, rec.front_t = out.t, out.front_t
        rec.exit_x, rec.exit_y = float(where[0]), float(where[1])
        plan = self.planner.plans[pid]  # a parcel on the surface always has one
        rec.paced = plan.paced
        if rec.exit >= 0:
            # a photo-eye at the exit: the gap on a belt running at the flow's speed
            prev = self._last_delivered.get(rec.exit)
            if prev is not None and not math.isnan(rec.front_t):
                rec.gap_to_previous = self.cfg.speed * (rec.front_t - prev.exit_t)
            self._last_delivered[rec.exit] = rec
            target = section.exits[rec.exit].heading + section.angle
            rec.exit_heading_error_deg = math.degrees(wrap_scalar(float(where[2]) - target))
            self.log.deliveries.append(rec)
        self.log.plans[pid] = plan
        self.planner.finish(pid)
        self.plant.park(j, self.flow.parked_pose(j))
        self.parcel_in[j] = None

    def finished(self, k: int) -> bool:
        """Whether the run is over after step k: every parcel handled, or the drain time has passed."""
        return self.all_handled() or (k + 1) * self.ts >= self.last_arrival + self.cfg.drain

    def all_handled(self) -> bool:
        """Every parcel has arrived, entered and left (delivered, lost or rejected)."""
        return not self.pending and not self.waiting and not len(self.active())

    def metrics(self) -> dict[str, Any]:
        """The flow metrics of the log so far (the plans of parcels still on the surface join the log)."""
        for pid, plan in self.planner.plans.items():
            self.log.plans.setdefault(pid, plan)
        orders = [{"t": t, "rate_pph": rate} for t, rate in self.rate_orders]
        return {**flow_summary(self.log, self.cfg), "rate_orders": orders}

    def warnings(self, outcome: Outcome) -> list[str]:
        return flow_warnings(self.log.records, self.cfg, keeping_up=outcome.ok)


def _record(a: Arrival) -> ParcelRecord:
    """The flow.csv row of an arrival before it arrives."""
    return ParcelRecord(a.id, *a.size, a.mass, a.t, a.exit)
