"""Rerun recordings of a run: static scene, per-step poses and fields, time series, events, blueprint.

The recorder receives values only (the trace arrays, the plant's StepLog and Scene), never MjData.
It batches everything with `send_columns`, a slice of steps at a time, so a live viewer sees the run
progress and an interrupted run still leaves a readable file.

Entity layout (timelines `step` and `sim_time`):

    world/surface, world/rollers          static surface and every cell (as its kind draws it)
    world/reference/p{j}                  static reference path
    world/parcels/p{j}  (+ /shape)        pose per step; box or mesh under it
    world/trails/p{j}                     position per step (shown as a trail)
    world/mpc/p{j}                        predicted horizon per step
    world/field/commanded, /achieved      surface velocity at every driven cell (Fig. 5)
    plots/<signal>/<series>               x, y, θ vs reference; errors; v, ω vs bounds; timings; slip
    events                                solver failures, saturation, end of run
    meta/scenario, meta/metrics           the validated scenario and the final metrics (JSON)
"""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import rerun as rr

from twin import palette
from twin.models import tracking_error
from twin.outputs.blueprint import blueprint
from twin.outputs.cell_layers import send_cells_at_work
from twin.outputs.files import finite_json, temporary_beside
from twin.outputs.metrics import at_bound
from twin.outputs.playback import check_recording
from twin.outputs.report import metrics_markdown
from twin.outputs.rrd_file import RrdFile
from twin.outputs.static_scene import log_static
from twin.outputs.trace import Trace
from twin.plant.base import Scene, StepLog

if TYPE_CHECKING:
    from twin.cells.base import CellDrawing
    from twin.setup import Setup

APP_ID = "conveyor_twin"
FLUSH_TIMEOUT_S = 60.0  # a sink that takes longer (a viewer gone, a stalled disk) is given up


class RerunRecorder:
    """Streams a run to an .rrd file and/or a live viewer; every `chunk` steps one batch is sent.

    The file is written under a temporary name beside `path` and renamed when the recording ends,
    so a reader never finds half a recording where a finished one is expected.
    """

    def __init__(
        self,
        *,
        path: Path | None = None,
        connect: str | None = None,
        spawn: bool = False,
        chunk: int = 50,
        recording_id: str | None = None,
        slip_range: tuple[float, float] | None = None,
    ) -> None:
        """`slip_range` fixes the slip plot's axis [m/s] (known when a finished run is written)."""
        self.chunk, self._slip_range = chunk, slip_range
        self._rec = rr.RecordingStream(APP_ID, recording_id=recording_id, send_properties=False)
        self._targets = (path, connect, spawn)
        self._temporary: contextlib.ExitStack | None = None
        self._file: RrdFile | None = None
        self._sent = 0
        self._z = 0.0
        self._cells: CellDrawing | None = None
        self._bounds = (0.0, 0.0)
        self._lateral = False
        self._saturated: np.ndarray | None = None

    def begin(self, setup: Setup, scene: Scene, *, camera: bool = False) -> None:
        rec = self._rec
        scenario, references = setup.scenario, setup.references
        n = len(scene.parcels)
        span = max(float(np.max(np.abs(ref.states[:, :2]))) for ref in references) * 1.3
        bp = blueprint(n, scene.surface_half, span, camera=camera, slip_range=self._slip_range)
        path, connect, spawn = self._targets
        if path is not None:
            self._temporary = contextlib.ExitStack()
            tmp = self._temporary.enter_context(temporary_beside(path))
            self._file = self._temporary.enter_context(RrdFile(rec, tmp, bp, timeout_s=FLUSH_TIMEOUT_S))
        if connect is not None:
            rec.connect_grpc(connect, default_blueprint=bp)
        if spawn:
            rec.spawn(default_blueprint=bp)
        self._bounds = (scenario.controller.v_max, scenario.controller.omega_max)
        self._lateral = scenario.controller.model == "holonomic"
        self._z = log_static(rec, setup, scene, camera=camera)
        self._cells = scene.cells
        self._saturated = np.zeros((n, 2), dtype=bool)

    def update(self, trace: Trace, log: StepLog, done: int) -> None:
        if done - self._sent >= self.chunk:
            self._send(trace, log, self._sent, done)
            self._sent = done

    def end(self, trace: Trace, log: StepLog, metrics: dict[str, Any]) -> None:
        done = trace.steps
        while done > self._sent:  # what the run has not streamed yet, one batch at a time
            upto = min(done, self._sent + self.chunk)
            self._send(trace, log, self._sent, upto)
            self._sent = upto
        status = metrics.get("status", "ok")
        self._at(trace, max(done - 1, 0))
        level = rr.TextLogLevel.INFO if status == "ok" else rr.TextLogLevel.ERROR
        self._rec.log("events", rr.TextLog(f"run ended after {done} steps: {status}", level=level))
        self._rec.log("meta/metrics", rr.TextDocument(json.dumps(finite_json(metrics), indent=2)), static=True)
        self._rec.log(
            "meta/report", rr.TextDocument(metrics_markdown(metrics), media_type="text/markdown"), static=True
        )
        file, path = self._file, self._targets[0]
        if file is None or path is None or self._temporary is None:  # a live viewer only
            self._rec.flush(timeout_sec=FLUSH_TIMEOUT_S)
            self._rec.disconnect()
            return
        with self._temporary:  # the temporary name is removed whatever happens
            file.finish()  # flushes the recording into the file
            self._rec.disconnect()
            check_recording(file.path, path)
            os.replace(file.path, path)
        self._temporary = self._file = None

    def _send(self, trace: Trace, log: StepLog, a: int, b: int) -> None:
        rec = self._rec
        steps = np.arange(a, b)
        index = [rr.TimeColumn("step", sequence=steps), rr.TimeColumn("sim_time", duration=trace.t[a:b])]
        err = tracking_error(trace.x_ref[a:b], trace.x[a:b])  # this slice only, not the whole trace
        poses = np.array(log.body_pose[a:b]) if len(log.body_pose) >= b else None
        for j in range(trace.n_parcels):
            if poses is not None:
                pos = poses[:, j, :3]
                rec.send_columns(
                    f"world/parcels/p{j}", index, rr.Transform3D.columns(translation=pos, quaternion=poses[:, j, 3:7])
                )
            else:
                pos = np.column_stack([trace.x[a:b, j, :2], np.zeros(b - a)])
            color = palette.rgb8(palette.parcel_color(j))
            trail = np.column_stack([pos[:, :2], np.full(b - a, self._z + 2e-3)])
            rec.send_columns(
                f"world/trails/p{j}", index, rr.Points3D.columns(positions=trail, colors=[color] * (b - a))
            )
            pred = trace.predicted[a:b, j]
            strips = [np.column_stack([p[:, :2], np.full(len(p), self._z + 4e-3)]) for p in pred]
            rec.send_columns(
                f"world/mpc/p{j}",
                index,
                rr.LineStrips3D.columns(
                    strips=strips, colors=[palette.rgb8(palette.HORIZON)] * (b - a), radii=[-2.5] * (b - a)
                ),
            )
            for k, name in enumerate(("x", "y", "theta")):
                rec.send_columns(f"plots/{name}/p{j}", index, rr.Scalars.columns(scalars=trace.x[a:b, j, k]))
                rec.send_columns(f"plots/{name}/p{j}_ref", index, rr.Scalars.columns(scalars=trace.x_ref[a:b, j, k]))
            for k, name in enumerate(("e_x", "e_y", "e_theta")):
                rec.send_columns(f"plots/error/{name}/p{j}", index, rr.Scalars.columns(scalars=err[:, j, k]))
            if trace.x_est is not None and trace.x_meas is not None:
                self._send_estimates(index, trace, j, a, b)
            position = np.hypot(err[:, j, 0], err[:, j, 1])
            rec.send_columns(f"plots/error/position/p{j}", index, rr.Scalars.columns(scalars=position))
            rec.send_columns(f"plots/v/p{j}", index, rr.Scalars.columns(scalars=trace.u[a:b, j, 0]))
            rec.send_columns(f"plots/omega/p{j}", index, rr.Scalars.columns(scalars=trace.u[a:b, j, 2]))
            if self._lateral:  # a holonomic command: its lateral speed beside v
                rec.send_columns(f"plots/v/p{j}_y", index, rr.Scalars.columns(scalars=trace.u[a:b, j, 1]))
            rec.send_columns(f"plots/timing/step_ms/p{j}", index, rr.Scalars.columns(scalars=trace.step_ms[a:b, j]))
            rec.send_columns(f"plots/timing/solver_ms/p{j}", index, rr.Scalars.columns(scalars=trace.solver_ms[a:b, j]))
            rec.send_columns(f"plots/solver_ok/p{j}", index, rr.Scalars.columns(scalars=trace.ok[a:b, j].astype(float)))
            if len(log.slip) >= b:
                slip = np.array(log.slip[a:b])[:, j]
                rec.send_columns(f"plots/slip/p{j}", index, rr.Scalars.columns(scalars=slip))
        for name, bound in zip(("v", "omega"), self._bounds, strict=True):
            rec.send_columns(f"plots/{name}/bound_hi", index, rr.Scalars.columns(scalars=np.full(b - a, bound)))
            rec.send_columns(f"plots/{name}/bound_lo", index, rr.Scalars.columns(scalars=np.full(b - a, -bound)))
        if self._cells is not None and len(log.driven) >= b:
            send_cells_at_work(self._rec, index, log, (a, b), self._cells, z=self._z, speed_bound=self._bounds[0])
        self._send_events(trace, a, b)
        for k, frame in log.frames:
            if a <= k < b:
                self._at(trace, k)
                rec.log("camera", rr.Image(frame).compress(jpeg_quality=85))

    def _send_estimates(self, index: list, trace: Trace, j: int, a: int, b: int) -> None:
        """Parcel j's estimate and measurement beside its true pose (controller.estimator): plots and points."""
        assert trace.x_est is not None and trace.x_meas is not None
        rec, z = self._rec, self._z + 6e-3
        for kind, poses, color in (("est", trace.x_est, palette.ESTIMATE), ("meas", trace.x_meas, palette.MEASURED)):
            for k, name in enumerate(("x", "y", "theta")):
                rec.send_columns(f"plots/{name}/p{j}_{kind}", index, rr.Scalars.columns(scalars=poses[a:b, j, k]))
            points = np.column_stack([poses[a:b, j, :2], np.full(b - a, z)])
            rec.send_columns(
                f"world/{'estimates' if kind == 'est' else 'measured'}/p{j}",
                index,
                rr.Points3D.columns(positions=points, colors=[palette.rgb8(color)] * (b - a), radii=[-4.0] * (b - a)),
            )
        miss = np.hypot(*(trace.x_est[a:b, j, :2] - trace.x[a:b, j, :2]).T)
        rec.send_columns(f"plots/error/estimate/p{j}", index, rr.Scalars.columns(scalars=miss))

    def _at(self, trace: Trace, k: int) -> None:
        """Log what follows at control step k (both timelines)."""
        self._rec.set_time("step", sequence=k)
        self._rec.set_time("sim_time", duration=float(trace.t[k]) if trace.steps else 0.0)

    def _send_events(self, trace: Trace, a: int, b: int) -> None:
        rec, saturated = self._rec, self._saturated
        assert saturated is not None  # begin() sized it
        bounds = np.array(self._bounds)
        for k in range(a, b):
            for j in range(trace.n_parcels):
                msgs = []
                if not trace.ok[k, j]:
                    msgs.append((f"parcel {j}: solver failed, fallback applied", rr.TextLogLevel.WARN))
                u = trace.u[k, j]
                at = at_bound(np.array([np.hypot(u[0], u[1]), u[2]]), bounds)
                for i, label in enumerate(("v", "ω")):
                    if at[i] and not saturated[j, i]:
                        msgs.append((f"parcel {j}: {label} saturated at its bound", rr.TextLogLevel.INFO))
                saturated[j] = at
                if msgs:
                    self._at(trace, k)
                    for text, level in msgs:
                        rec.log("events", rr.TextLog(text, level=level))
