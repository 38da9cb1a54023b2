"""The Rerun recording of a flow run: parcels coloured by exit, plans, rollers at work, the flow's series.

Every parcel on the surface is drawn as its box with its plan ahead; the time series are the
throughput, the parcels on the surface and the least clearance; the events are deliveries (with
their gap), refusals and collisions.

Entity layout (timelines `step` and `sim_time`):

    world/surface, world/rollers, world/exits     static section, rollers and exits
    world/paths                                   static: every parcel's whole path, faint, by exit
    world/parcels                                 boxes of the parcels on the surface, labelled p<id>
    world/plans                                   each parcel's plan from now until it leaves
    world/rollers/active                          the rollers driven (contact) or under footprints (kinematic)
    plots/flow/{on_surface,clearance,throughput,delivered}
    events                                        arrivals refused, deliveries (with their gap), collisions
    meta/scenario, meta/metrics
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from twin import palette
from twin.conveyor.allocation import cells_under
from twin.outputs.files import finite_json, temporary_beside
from twin.outputs.playback import check_recording
from twin.outputs.recorder import APP_ID, FLUSH_TIMEOUT_S
from twin.outputs.rrd_file import RrdFile
from twin.outputs.static_scene import log_surface

if TYPE_CHECKING:
    from twin.episode import Result
    from twin.flow.setup import FlowSetup
    from twin.outputs.flow_log import FlowLog
    from twin.outputs.trace import Trace
    from twin.setup import Setup

PLAN_EVERY = 4  # plan points drawn every this many control steps
THROUGHPUT_WINDOW = 60.0  # trailing window of the throughput series [s]


def exit_color(exit_: int) -> tuple[int, ...]:
    return palette.rgb8(palette.parcel_color(exit_))


# what this module records is a flow run: its setup has the flow's section and parcels, its result the
# flow's log, its trace which slot held which parcel
def _flow_setup(setup: Setup) -> FlowSetup:
    assert setup.flow is not None, "not a flow run"
    return setup.flow


def _flow_log(result: Result) -> FlowLog:
    assert result.flow is not None, "not a flow run"
    return result.flow


def _slots(trace: Trace) -> tuple[np.ndarray, np.ndarray]:
    """A flow trace's (steps, slots) masks of the slots holding a parcel and the parcel each held."""
    assert trace.active is not None and trace.ids is not None, "not a flow run's trace"
    return trace.active, trace.ids


def write_flow_recording(result: Result, path: Path, *, recording_id: str) -> None:
    """The flow run as an .rrd at `path` (written under a temporary name, read back, then renamed)."""
    rec = rr.RecordingStream(APP_ID, recording_id=recording_id, send_properties=False)
    with temporary_beside(path) as tmp, RrdFile(rec, tmp, _blueprint(result), timeout_s=FLUSH_TIMEOUT_S) as out:
        _log(rec, result)
        out.finish()
        rec.disconnect()
        check_recording(tmp, path)
        os.replace(tmp, path)


def _blueprint(result: Result) -> rrb.Blueprint:
    half = _flow_setup(result.setup).section.world_half
    extent = float(np.max(half))
    if result.setup.outline is not None:  # an outline fills its square more than a long section does: see it whole
        extent = 1.6 * float(np.hypot(*half))
    eye = rrb.EyeControls3D(
        position=(0.0, -0.45 * extent, 1.05 * extent), look_target=(0.0, 0.0, 0.0), eye_up=(0.0, 0.0, 1.0)
    )
    series = [
        rrb.TimeSeriesView(origin=f"/plots/flow/{name}", name=title)
        for name, title in (
            ("throughput", "throughput [parcels/h]"),
            ("on_surface", "parcels on the surface"),
            ("clearance", "least clearance [m]"),
        )
    ]
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Spatial3DView(origin="/world", name="section", eye_controls=eye),
            rrb.Horizontal(*series, rrb.TextLogView(origin="/events", name="events")),
            row_shares=[3, 2],
        ),
        # open at the end of the run, as a tracking run's recording does: every path drawn, the series whole
        rrb.TimePanel(timeline="sim_time", play_state="following", state="collapsed"),
        collapse_panels=True,
    )


def _log(rec: rr.RecordingStream, result: Result) -> None:
    setup, trace, flow = result.setup, result.trace, _flow_log(result)
    flow_setup = _flow_setup(setup)
    shapes = flow_setup.shapes
    active_slots, ids = _slots(trace)
    rec.log("meta/scenario", rr.TextDocument(json.dumps(setup.scenario.to_dict(), indent=2)), static=True)
    rec.log("meta/metrics", rr.TextDocument(json.dumps(finite_json(result.metrics), indent=2)), static=True)
    z = log_surface(rec, result.scene, flow_setup.section.world_half, outline=setup.outline)
    _log_exits(rec, setup, z)
    _log_paths(rec, result, z)
    steps = trace.steps
    index = [rr.TimeColumn("step", sequence=np.arange(steps)), rr.TimeColumn("sim_time", duration=trace.t)]
    counts, centers, halves, quats, colors, labels, strips = [], [], [], [], [], [], []
    roller_counts, roller_points = [], []
    cells_driven = result.log.driven
    for k in range(steps):
        slots = np.flatnonzero(active_slots[k])
        counts.append(len(slots))
        for j in slots:
            pid = int(ids[k, j])
            shape = shapes[pid]
            pose = result.log.body_pose[k][j]
            centers.append(pose[:3])
            quats.append(pose[3:7])
            halves.append(shape.half_size)
            colors.append(exit_color(flow.records[pid].target_exit))
            labels.append(f"p{pid}")
            plan = flow.plans.get(pid)
            if plan is not None:
                ahead = plan.reference.states[max(k - plan.start, 0) : plan.gone - plan.start + 1 : PLAN_EVERY, :2]
                strips.append(np.column_stack([ahead, np.full(len(ahead), z + 2e-3)]))
            else:
                strips.append(np.zeros((0, 3)))
        if len(cells_driven) > k:
            cells = cells_driven[k]
        else:  # the kinematic plant drives no rollers: the cells under the footprints
            cells = cells_under(setup.layout, [shapes[int(ids[k, j])] for j in slots], trace.x[k, slots])
        roller_counts.append(len(cells))
        roller_points.append(setup.layout.centers[cells])
    boxes = rr.Boxes3D.columns(
        centers=np.array(centers).reshape(-1, 3),
        half_sizes=np.array(halves).reshape(-1, 3),
        quaternions=np.array(quats).reshape(-1, 4),
        colors=np.array(colors, dtype=np.uint8).reshape(-1, 3),
        labels=labels,
        fill_mode=["solid"] * len(labels),
    )
    rec.send_columns("world/parcels", index, boxes.partition(counts))
    plans = rr.LineStrips3D.columns(strips=strips, colors=colors, radii=[-1.5] * len(strips))
    rec.send_columns("world/plans", index, plans.partition(counts))
    points = np.vstack(roller_points) if sum(roller_counts) else np.zeros((0, 2))
    lifted = np.column_stack([points, np.full(len(points), z + 1e-3)])
    active = rr.Points3D.columns(
        positions=lifted, colors=[palette.rgb8(palette.COMMANDED)] * len(lifted), radii=[-3.0] * len(lifted)
    )
    rec.send_columns("world/rollers/active", index, active.partition(roller_counts))
    _log_estimates(rec, index, trace, active_slots, counts, z)
    _log_separation(rec, index, trace, z)
    _log_series(rec, index, result)
    _log_events(rec, result)


def _log_separation(rec: rr.RecordingStream, index: list, trace: Trace, z: float) -> None:
    """The lines the parcels keep to (flow.coordination = "mpc"), every step, as short segments."""
    if trace.lines is None:
        return
    segments = trace.lines[: trace.steps]
    strips = [np.column_stack([seg, np.full(2, z + 5e-3)]) for step in segments for seg in step]
    lines = rr.LineStrips3D.columns(
        strips=strips, colors=[palette.rgb8(palette.SEPARATION)] * len(strips), radii=[-1.5] * len(strips)
    )
    rec.send_columns("world/separation", index, lines.partition([len(step) for step in segments]))


def _log_estimates(
    rec: rr.RecordingStream, index: list, trace: Trace, active_slots: np.ndarray, counts: list[int], z: float
) -> None:
    """Every parcel's estimated and measured pose as points beside its box (controller.estimator), slot order."""
    if trace.x_est is None or trace.x_meas is None:
        return
    step, slot = np.nonzero(active_slots[: trace.steps])  # step by step, slots in order: as the boxes
    for entity, poses, color in (
        ("world/estimates", trace.x_est, palette.ESTIMATE),
        ("world/measured", trace.x_meas, palette.MEASURED),
    ):
        xy = poses[step, slot, :2]
        points = rr.Points3D.columns(
            positions=np.column_stack([xy, np.full(len(xy), z + 6e-3)]),
            colors=[palette.rgb8(color)] * len(xy),
            radii=[-4.0] * len(xy),
        )
        rec.send_columns(entity, index, points.partition(counts))


def _log_paths(rec: rr.RecordingStream, result: Result, z: float) -> None:
    """Every parcel's whole path, static and faint, coloured by its exit: the flow at a glance at any time."""
    trace, records = result.trace, _flow_log(result).records
    active, ids = _slots(trace)
    strips, colors = [], []
    for rec_ in records:
        rows = active & (ids == rec_.id)
        if rows.any():
            strips.append(np.column_stack([trace.x[rows][:, :2], np.full(int(rows.sum()), z + 1e-3)]))
            colors.append((*exit_color(rec_.target_exit), 110))
    if strips:
        rec.log("world/paths", rr.LineStrips3D(strips, colors=colors, radii=[-0.75] * len(strips)), static=True)


def _log_exits(rec: rr.RecordingStream, setup: Setup, z: float) -> None:
    section = _flow_setup(setup).section
    for i, ex in enumerate(section.exits):
        point = section.to_world(ex.point)
        along = section.to_world(np.array([-ex.normal[1], ex.normal[0]]))
        ends = np.array([point - 0.3 * along, point + 0.3 * along])
        rec.log(
            f"world/exits/e{i}",
            rr.LineStrips3D(
                [np.column_stack([ends, np.full(2, z + 3e-3)])],
                colors=[exit_color(i)],
                radii=[0.015],
                labels=[f"exit {i}"],
            ),
            static=True,
        )


def throughput_series(delivered: np.ndarray, ts: float, window: float = THROUGHPUT_WINDOW) -> np.ndarray:
    """Parcels per hour delivered over the trailing `window` [s] at each step (the elapsed time before that)."""
    lag = max(1, round(window / ts))
    before = np.concatenate([np.zeros(lag), delivered])[: len(delivered)]
    span = np.minimum(np.arange(1, len(delivered) + 1), lag) * ts
    return 3600.0 * (delivered - before) / span


def _log_series(rec: rr.RecordingStream, index: list, result: Result) -> None:
    flow, ts = _flow_log(result), result.setup.scenario.controller.ts
    n = result.trace.steps
    delivered = np.array(flow.delivered[:n], dtype=float)
    series = {
        "on_surface": np.array(flow.on_surface[:n], dtype=float),
        "clearance": np.array(flow.clearance[:n], dtype=float),
        "delivered": delivered,
        "throughput": throughput_series(delivered, ts),
    }
    for name, values in series.items():
        if len(values) == n:
            rec.send_columns(f"plots/flow/{name}", index, rr.Scalars.columns(scalars=values))


def _log_events(rec: rr.RecordingStream, result: Result) -> None:
    flow = _flow_log(result)
    entries = []
    for r in flow.records:
        if r.status == "delivered":
            gap = "" if math.isnan(r.gap_to_previous) else f", gap {r.gap_to_previous:.3f} m"
            entries.append((r.exit_t, f"parcel {r.id} delivered to exit {r.exit}{gap}", rr.TextLogLevel.INFO))
        elif r.status == "rejected":
            entries.append((r.arrival_t, f"parcel {r.id} refused: no clear entry", rr.TextLogLevel.WARN))
        elif r.status == "lost":
            entries.append((r.exit_t, f"parcel {r.id} left through no exit", rr.TextLogLevel.ERROR))
    for e in flow.events:
        entries.append((e.t, f"collision: parcels {e.a} and {e.b}", rr.TextLogLevel.ERROR))
    for t, text, level in sorted(entries, key=lambda item: item[0]):
        rec.set_time("sim_time", duration=t)
        rec.log("events", rr.TextLog(text, level=level))
