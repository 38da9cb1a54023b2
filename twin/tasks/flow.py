"""A flow as a task: arrivals are planned, placed in free parcel slots, tracked, and parked when gone.

One control step: the task plans the parcels that arrived (prioritised planning, see
`twin.flow.planner`) and places those whose planned entry has come; every parcel on the surface
is measured, replanned if it strayed more than `flow.replan` from its plan, and commanded along
its plan (by its own MPC in `twin run`, by a policy in Flow-v0); after the plant's step, edge
crossings are timed, parcels wholly past an edge are parked, and contacts between parcels are
counted as collisions.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from twin.conveyor.allocation import inside
from twin.conveyor.layout import GridLayout
from twin.conveyor.parcels import ParcelShape
from twin.flow.geometry import distance, footprints_at
from twin.flow.paths import Motion
from twin.flow.planner import Limits, Plan, Planner, planning_accel
from twin.flow.record import CollisionEvent, ParcelRecord, flow_metrics
from twin.flow.section import EDGE_NORMALS
from twin.models import ParcelModel
from twin.status import Outcome, RunStatus

if TYPE_CHECKING:
    from twin.plant import Plant
    from twin.sensor import PoseSensor
    from twin.setup import Setup

REPLAN_EVERY = 5  # control steps at least between two replans of a parcel
REPLAN_BACKOFF = 80  # the longest wait [control steps] after replans that found no clear plan


@dataclass
class FlowLog:
    """A flow run's own outputs: the parcels' records, collision events and per-step series."""

    records: list[ParcelRecord]
    events: list[CollisionEvent] = field(default_factory=list)
    plans: dict[int, Plan] = field(default_factory=dict)  # every parcel's last plan
    on_surface: list[int] = field(default_factory=list)  # per step
    clearance: list[float] = field(default_factory=list)  # per step: least distance between two footprints [m]
    delivered: list[int] = field(default_factory=list)  # per step: parcels delivered so far
    deliveries: list[ParcelRecord] = field(default_factory=list)  # the delivered parcels, in the order they left
    rollers_active: list[int] = field(default_factory=list)  # per step


class _Crossing:
    """Signed distances of a parcel's front, centre and rear past each edge, kept from the previous step."""

    def __init__(self) -> None:
        self.prev: np.ndarray | None = None  # (4 edges, 3) front, centre, rear
        self.prev_pose: np.ndarray | None = None
        self.front_t: dict[str, float] = {}
        self.centre: dict[str, tuple[np.ndarray, float]] = {}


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
            ),
        )
        self.pending = deque(self.flow.arrivals)
        self.waiting: list[int] = []  # planned, not yet on the surface
        slots = self.flow.slots
        self.slots = slots
        self.parcel_in: list[int | None] = [None] * slots
        self.crossing: dict[int, _Crossing] = {}
        self.touching: set[tuple[int, int]] = set()
        self._last_delivered: dict[int, ParcelRecord] = {}  # per exit
        self._replanned: dict[int, int] = {}  # parcel id -> the step it was last replanned
        self._wait: dict[int, int] = {}  # parcel id -> steps before it may be replanned again
        self.log = FlowLog([ParcelRecord(a.id, *a.size, a.mass, a.t, a.exit) for a in self.flow.arrivals])
        self.last_arrival = self.flow.arrivals[-1].t if self.flow.arrivals else 0.0
        half = self.flow.section.world_half
        self._edge_normals = np.array(list(EDGE_NORMALS.values()))
        self._edge_lines = np.array([half[0], half[0], half[1], half[1]])

    # -- before the commands -----------------------------------------------------------------------
    def begin(self, k: int, sensor: PoseSensor) -> Outcome | None:
        """Plan the arrivals up to step k and place those whose entry has come; an outcome if it cannot."""
        t = k * self.ts
        while self.pending and self.pending[0].t <= t + 1e-9:
            a = self.pending.popleft()
            shape = self.flow.shapes[a.id]
            motion = self.planner.entry_motion(a.lateral, a.heading, shape)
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
        self.crossing[pid] = _Crossing()
        rec = self.log.records[pid]
        rec.entry_x, rec.entry_y, rec.entry_theta = (float(v) for v in pose)
        rec.entry_t, rec.status = k * self.ts, "on_surface"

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
        strayed = []
        for j in self.active():
            pid = self.parcel_in[j]
            if k < self._replanned.get(pid, -1) + self._wait.get(pid, REPLAN_EVERY):
                continue  # just replanned: give the controller time to take the new plan up
            if np.hypot(*(measured[j, :2] - self.planner.plans[pid].state(k)[:2])) > self.cfg.replan:
                strayed.append(pid)
        if not strayed:
            return
        motions = {self.parcel_in[j]: self._motion(j, measured[j], k) for j in self.active()}
        for pid in sorted(strayed):
            failures = self.planner.failures
            for changed in self.planner.replan(pid, k, motions):
                self.log.records[changed].replans += 1
                self._replanned[changed] = k
            # a parcel that cannot be planned clear (blocked, or not following) is tried again ever later
            failed = self.planner.failures > failures
            self._wait[pid] = min(2 * self._wait.get(pid, REPLAN_EVERY), REPLAN_BACKOFF) if failed else REPLAN_EVERY

    def _motion(self, j: int, measured: np.ndarray, k: int) -> Motion:
        """Where a parcel is (flow frame), moving along its plan's direction at its speed along it.

        The plan's direction rather than the measured velocity's: a controller correcting an error
        moves sideways for a moment, and a path leaving that way would swing out of the section.
        """
        section = self.flow.section
        plan = self.planner.plans[self.parcel_in[j]]
        pose = section.poses_to_flow(measured[:3])
        ahead = section.vector_to_flow(plan.state(k + 1)[:2] - plan.state(k)[:2])
        if np.linalg.norm(ahead) < 1e-9:
            ahead = section.exits[plan.exit].normal
        ahead = ahead / np.linalg.norm(ahead)
        c, s = math.cos(measured[2]), math.sin(measured[2])
        world = np.array([c * measured[3] - s * measured[4], s * measured[3] + c * measured[4]])
        speed = max(float(section.vector_to_flow(world) @ ahead), 0.0)
        return Motion(pose, speed, ahead)

    def window(self, k: int, j: int) -> tuple[np.ndarray, np.ndarray]:
        """Slot j's plan from step k: poses (H+1, 3) and twists (H, 3), as a controller receives them."""
        return self.planner.plans[self.parcel_in[j]].window(k, self.horizon)

    # -- after the plant's step ------------------------------------------------------------------
    def stepped(self, k: int) -> None:
        """Time edge crossings, park parcels wholly past an edge, count collisions and the least clearance."""
        poses = self.plant.observe()
        t = (k + 1) * self.ts
        active = self.active()
        outlines = {j: footprints_at(self.flow.shapes[self.parcel_in[j]].footprint, poses[j])[0] for j in active}
        self._collisions(active, t)
        self._clearance(active, outlines)
        self._rollers(active, poses)
        for j in active:
            self._cross(j, poses[j], outlines[j], t)
        self.log.on_surface.append(len(active))  # during the step, as the trace has them
        self.log.delivered.append(len(self.log.deliveries))

    def _collisions(self, active: np.ndarray, t: float) -> None:
        touching = {(self.parcel_in[a], self.parcel_in[b]) for a, b in self.plant.parcel_contacts(active)}
        touching = {(min(p), max(p)) for p in touching}
        for a, b in sorted(touching - self.touching):
            self.log.events.append(CollisionEvent(t, a, b))
            self.log.records[a].collisions += 1
            self.log.records[b].collisions += 1
        self.touching = touching

    def _clearance(self, active: np.ndarray, outlines: dict[int, np.ndarray]) -> None:
        if len(active) < 2:
            self.log.clearance.append(math.nan)
            return
        a, b = np.triu_indices(len(active), 1)
        stack = np.array([outlines[j] for j in active])
        self.log.clearance.append(float(np.min(distance(stack[a], stack[b]))))

    def _rollers(self, active: np.ndarray, poses: np.ndarray) -> None:
        """Rollers at work this step: those the contact plant drove, else the cells under the footprints."""
        driven = getattr(self.plant.log, "driven", None)
        if driven:
            self.log.rollers_active.append(len(driven[-1]))
            return
        shapes = [self.flow.shapes[self.parcel_in[j]] for j in active]
        self.log.rollers_active.append(len(cells_under(self.setup.layout, shapes, poses[active])))

    def _cross(self, j: int, pose: np.ndarray, outline: np.ndarray, t: float) -> None:
        pid = self.parcel_in[j]
        cross = self.crossing[pid]
        along = outline @ self._edge_normals.T - self._edge_lines  # (corners, 4 edges)
        centre = self._edge_normals @ pose[:2] - self._edge_lines
        now = np.column_stack([along.max(axis=0), centre, along.min(axis=0)])  # (4 edges, front/centre/rear)
        if cross.prev is not None:
            for e, edge in enumerate(EDGE_NORMALS):
                before, after = cross.prev[e], now[e]
                # the fraction of the step at which the front, centre and rear crossed this edge's line
                share = -before / np.where(after != before, after - before, 1.0)
                crossed = (before <= 0.0) & (after > 0.0)
                if crossed[0]:
                    cross.front_t[edge] = t - self.ts + share[0] * self.ts
                if crossed[1]:
                    step = pose - cross.prev_pose
                    step[2] = math.remainder(step[2], 2.0 * math.pi)  # a heading read in (−π, π] may wrap
                    where = cross.prev_pose + share[1] * step
                    cross.centre[edge] = (where, t - self.ts + share[1] * self.ts)
                if crossed[2]:
                    self._leave(j, pid, edge, t - self.ts + share[2] * self.ts)
                    return
        cross.prev, cross.prev_pose = now, pose.copy()

    def _leave(self, j: int, pid: int, edge: str, t_exit: float) -> None:
        cross, rec = self.crossing.pop(pid), self.log.records[pid]
        section = self.flow.section
        where, _ = cross.centre.get(edge, (cross.prev_pose, t_exit))
        rec.exit = section.nearest_exit(edge, where[:2])
        rec.status = "delivered" if rec.exit >= 0 else "lost"
        rec.exit_t, rec.front_t = t_exit, cross.front_t.get(edge, math.nan)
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
            rec.exit_heading_error_deg = math.degrees(math.remainder(float(where[2]) - target, 2 * math.pi))
            self.log.deliveries.append(rec)
        self.log.plans[pid] = plan
        self.planner.finish(pid)
        self.plant.park(j, self.flow.parked_pose(j))
        self.parcel_in[j] = None

    def finished(self, k: int) -> bool:
        """Whether the run is over after step k: every parcel handled, or the drain time has passed."""
        t = (k + 1) * self.ts
        if not self.pending and not self.waiting and not len(self.active()):
            return True
        return t >= self.last_arrival + self.cfg.drain

    def metrics(self) -> dict[str, Any]:
        """The flow metrics of the log so far (the plans of parcels still on the surface join the log)."""
        for pid, plan in self.planner.plans.items():
            self.log.plans.setdefault(pid, plan)
        cfg = self.cfg
        clearance = [c for c in self.log.clearance if not math.isnan(c)]
        return flow_metrics(
            self.log.records,
            self.log.events,
            rate=cfg.rate,
            duration=cfg.duration,
            target_gap=cfg.gap if cfg.task == "singulate" else None,
            sorting=cfg.task == "sort",
            min_clearance=min(clearance) if clearance else None,
            rollers_active=self.log.rollers_active,
            on_surface=self.log.on_surface,
        )

    def warnings(self, outcome: Outcome) -> list[str]:
        """A flow that lost parcels, or that ended with parcels still on the surface or waiting upstream."""
        records = self.log.records
        out = []
        lost = sum(r.status == "lost" for r in records)
        if lost:
            out.append(f"flow: {lost} of {len(records)} parcel(s) left the section across an edge with no exit (lost)")
        on_surface = sum(r.status == "on_surface" for r in records)
        waiting = sum(r.status == "waiting" for r in records)
        if outcome.ok and (on_surface or waiting):
            out.append(
                f"flow: {on_surface} parcel(s) still on the surface and {waiting} waiting "
                f"upstream when the drain time ended (flow.drain = {self.cfg.drain:g} s): the section did not keep up"
            )
        return out


def cells_under(layout: GridLayout, shapes: list[ParcelShape], poses: np.ndarray) -> np.ndarray:
    """The grid cells (m,) whose centres lie under the footprints of `shapes` at `poses` (n, 3)."""
    cells = []
    for shape, pose in zip(shapes, poses, strict=True):
        near = layout.cells_near(pose[:2] - shape.radius, pose[:2] + shape.radius)
        cells.append(near[inside(layout.centers[near], pose, shape, 0.0)])
    return np.concatenate(cells) if cells else np.zeros(0, dtype=int)
