"""The closed loop: Setup → controllers, sensor and plant, step by step → Result(trace, metrics, outcome).

One control step: the plant's true poses go through the sensor (noise, delay) to one controller
per parcel; their inputs and predicted horizons go to the plant (the horizons only to a plant that
looks ahead, i.e. the contact plant's allocation stage); the trace and the recorder see every step.
"""

from __future__ import annotations

import logging
import time
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from twin.control.base import Controller, align_heading, make_controller
from twin.errors import TwinError, TwinWarning
from twin.flow.loop import Coordinator, FlowLog
from twin.flow.record import flow_metrics
from twin.interrupt import STOP, Interrupted, catching_stops
from twin.models import ParcelModel
from twin.outputs.base import NullRecorder, Recorder
from twin.outputs.metrics import run_metrics
from twin.outputs.trace import Trace
from twin.plant import Lookahead, Plant, Scene, StepLog, make_plant
from twin.scenario.schema import ControllerConfig, Scenario
from twin.sensor import PoseSensor
from twin.setup import Setup, prepare
from twin.status import OK, Outcome, RunStatus

ProgressFn = Callable[[int, int], None]
MAX_LOGGED_FAILURES = 10  # solver failures logged one by one; the rest are only counted
LIVE_EVERY = 10  # steps between updates of a progress's running figures
log = logging.getLogger("twin")


@dataclass
class Result:
    """What a run leaves: its setup, the trace, the metrics, the plant's log and scene, and how it ended."""

    setup: Setup
    trace: Trace
    metrics: dict[str, Any]
    log: StepLog
    scene: Scene
    outcome: Outcome
    error: str | None = field(default=None, repr=False)  # the traceback of an unexpected error, if any
    flow: FlowLog | None = None  # a flow's parcels, collisions and series ([flow] scenarios)

    @property
    def scenario(self) -> Scenario:
        return self.setup.scenario


def run(
    scenario: Scenario | Setup,
    *,
    recorder: Recorder | None = None,
    progress: ProgressFn | None = None,
    strict: bool = False,
    render_fps: float | None = None,
    controller_factory: Callable[[ControllerConfig, ParcelModel], Controller] = make_controller,
    plant_factory: Callable[[Setup], Plant] = make_plant,
) -> Result:
    """Run the scenario to the end of its longest reference, or until it has to stop.

    A failed solve falls back (shifted previous plan, else a stop) and is counted; with `strict`
    it ends the run (status solver_failed), as does a run in which every solve failed. Ctrl-C or
    SIGTERM ends the run at the next step with status interrupted; a plant fault (a parcel off the
    surface or tipped, diverging physics) with plant_fault; an unexpected exception with error.
    The steps done are kept in every case. Warnings reach the caller through `warnings.warn`
    (category TwinWarning) as well as `metrics["warnings"]`. `progress(done, total)` is called
    after each step; `progress.stage(label)`, if it has one, as each start-up stage begins, and
    `progress.live(rms_pos=, rtf=, failures=)`, if it has one, every few steps.
    `controller_factory(cfg, model)` builds one controller per parcel (`model`: its ParcelModel,
    with the parcel's friction limits): any object answering the Controller protocol can be tried
    (the benchmark runs its peers this way), and `plant_factory` the plant (the loop's own tests
    use fakes). `render_fps` adds camera frames (contact plant).
    """
    if not isinstance(scenario, (Scenario, Setup)):
        raise TwinError(f"run: expected a Scenario (twin.load_scenario) or a Setup, got {type(scenario).__name__}")
    if render_fps is not None and not (isinstance(render_fps, (int, float)) and 0 < render_fps < float("inf")):
        raise TwinError(f"render_fps = {render_fps!r}: allowed: frames per second > 0")
    stage = getattr(progress, "stage", None) or (lambda label: None)
    with catching_stops():
        if not isinstance(scenario, Setup):
            stage("preparing (references, parcels, checks)")
        setup = scenario if isinstance(scenario, Setup) else prepare(scenario)
        for message in setup.warnings:
            warnings.warn(message, TwinWarning, stacklevel=2)
        cfg = setup.scenario.controller
        if setup.flow is None:
            stage(f"building {len(setup.references)} {cfg.kind.upper()} controller(s)")
            controllers = [controller_factory(cfg, setup.model(j)) for j in range(len(setup.references))]
        elif recorder is not None:
            raise TwinError("run: a flow's recording is written from its result (twin.save), not streamed")
        cells = f" ({len(setup.layout.centers)} roller cells)" if setup.scenario.plant.kind == "contact" else ""
        stage(f"building the {setup.scenario.plant.kind} plant{cells}")
        plant = plant_factory(setup)
        if render_fps:
            plant.enable_camera(render_fps)
        if STOP.requested:
            raise Interrupted(f"stopped by {STOP.signal} before the run started")
        scene = plant.scene()
        guarded = _GuardedRecorder(recorder or NullRecorder())
        guarded.begin(setup, scene, camera=bool(render_fps))
        if setup.flow is None:
            loop = _Loop(setup, controllers, plant, guarded, progress, strict)
        else:
            loop = FlowLoop(setup, plant, guarded, progress, strict, controller_factory)
        started = time.perf_counter()
        loop.run()
        wall = time.perf_counter() - started
    trace = loop.trace.truncated(loop.done)
    flow = loop.coordinator.close() if isinstance(loop, FlowLoop) else None
    metrics = result_metrics(setup, trace, plant, loop.outcome, wall, flow=flow)
    guarded.end(trace, plant.log, metrics)
    if guarded.failure:
        metrics["warnings"].append(guarded.failure)
    return Result(setup, trace, metrics, plant.log, scene, loop.outcome, loop.error, flow)


class _GuardedRecorder:
    """A recorder whose failure (an unreachable viewer, a full disk) costs the recording, never the run.

    The first error is turned into a warning and the recorder is dropped for the rest of the run.
    """

    def __init__(self, inner: Recorder) -> None:
        self.inner: Recorder | None = inner
        self.failure: str | None = None

    def _call(self, method: str, *args: Any, **kwargs: Any) -> None:
        if self.inner is None:
            return
        try:
            getattr(self.inner, method)(*args, **kwargs)
        except Exception as exc:
            self.inner = None
            self.failure = f"recording stopped: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
            warnings.warn(self.failure, TwinWarning, stacklevel=3)

    def begin(self, setup: Setup, scene: Scene, *, camera: bool = False) -> None:
        self._call("begin", setup, scene, camera=camera)

    def update(self, trace: Trace, log: StepLog, done: int) -> None:
        self._call("update", trace, log, done)

    def end(self, trace: Trace, log: StepLog, metrics: dict[str, Any]) -> None:
        self._call("end", trace, log, metrics)


def result_metrics(
    setup: Setup,
    trace: Trace,
    plant: Plant,
    outcome: Outcome,
    wall: float,
    *,
    controller: str | None = None,
    flow: FlowLog | None = None,
) -> dict[str, Any]:
    """metrics.json of a run (or of an episode driven by `controller`, e.g. a Gymnasium policy).

    A flow's tracking figures cover the parcels while they were on the surface; its flow figures follow.
    """
    s = setup.scenario
    tracked = trace.occupied()
    out = {
        "scenario": s.name,
        "controller": controller or s.controller.kind,
        "model": s.controller.model,
        "dynamics": s.controller.dynamics,
        "plant": s.plant.kind,
        "plant_dynamics": s.plant.dynamics,
        "status": str(outcome.status),
        "status_detail": outcome.detail,
        "complete": outcome.ok,
        "warnings": list(setup.warnings),
        **run_metrics(tracked, v_max=s.controller.v_max, omega_max=s.controller.omega_max),
        "wall_s": wall,
        "rtf": trace.steps * s.controller.ts / wall if wall > 0 else 0.0,
        **plant.metrics(),
    }
    if flow is not None:
        out["steps"] = trace.steps
        out.update(flow_summary(setup, flow))
        if outcome.ok and (out["left_on_surface"] or out["left_waiting"]):
            out["warnings"].append(
                f"flow: {out['left_on_surface']} parcel(s) still on the surface and {out['left_waiting']} waiting "
                f"upstream when the drain time ended (flow.drain = {s.flow.drain:g} s): the section did not keep up"
            )
    return out


class _Loop:
    """The control loop's state: the trace so far, how many steps are done, and how it ended."""

    def __init__(
        self,
        setup: Setup,
        controllers: list[Controller],
        plant: Plant,
        recorder: Recorder,
        progress: ProgressFn | None,
        strict: bool,
    ) -> None:
        s = setup.scenario
        self.references, self.controllers, self.plant = setup.references, controllers, plant
        self.sensor = PoseSensor(s.faults, s.seed)
        self.trace = Trace.allocate(setup.steps, len(setup.references), s.controller.horizon, s.controller.ts)
        self.recorder, self.progress, self.strict = recorder, progress, strict
        self.lookahead = plant if isinstance(plant, Lookahead) else None
        self.live = getattr(progress, "live", None)  # a progress that shows running figures
        self.ts = s.controller.ts
        self.done = 0
        self.outcome: Outcome = OK
        self.error: str | None = None

    def run(self) -> None:
        """Control steps until the references end or the run has to stop; never raises."""
        try:
            self._steps()
        except KeyboardInterrupt:  # a second Ctrl-C inside a step
            self.outcome = Outcome(RunStatus.INTERRUPTED, "stopped by a second SIGINT")
        except Exception as exc:
            if STOP.requested:  # a solver that turned the signal into its own error
                self.outcome = Outcome(RunStatus.INTERRUPTED, f"stopped by {STOP.signal}")
            else:
                self.outcome = Outcome(RunStatus.ERROR, f"{type(exc).__name__}: {exc}".splitlines()[0])
                self.error = traceback.format_exc()
        self.done = len(self.plant.log.body_pose)  # plants log a step only once it is complete
        steps = self.done * len(self.references)
        failures = int(np.sum(~self.trace.ok[: self.done]))
        if failures > MAX_LOGGED_FAILURES:
            log.warning("%d solver failures in all (counted in metrics.json)", failures)
        if self.outcome.ok and steps and failures == steps:
            self.outcome = Outcome(RunStatus.SOLVER_FAILED, f"every solve failed ({failures} of {steps})")

    def _steps(self) -> None:
        trace, plant = self.trace, self.plant
        steps, horizon = trace.steps, trace.predicted.shape[2] - 1
        u = np.zeros((len(self.references), 3))
        failures = 0
        squared = 0.0  # running sum of squared position errors, for the live RMS
        started = time.perf_counter()
        for k in range(steps):
            true = plant.observe()
            measured = self.sensor.measure(true, plant.twists())
            predicted = []
            for j, (ref, ctrl) in enumerate(zip(self.references, self.controllers, strict=True)):
                ref_states, ref_inputs = ref.window(k, horizon)
                t0 = time.perf_counter()
                res = ctrl.step(measured[j], ref_states, ref_inputs)
                trace.step_ms[k, j] = 1e3 * (time.perf_counter() - t0)
                trace.solver_ms[k, j] = res.solver_ms
                trace.ok[k, j] = res.ok
                trace.x[k, j] = align_heading(true[j], ref_states[0, 2])  # the pose, not its measurement
                trace.x_ref[k, j] = ref_states[0]
                trace.u[k, j] = u[j] = res.u
                trace.predicted[k, j] = res.predicted
                predicted.append(res.predicted)
                if not res.ok:
                    failures += 1
                    self._solver_failed(k, j, failures, res.status)
            self._advance(k, u, predicted)
            done = k + 1
            self.recorder.update(trace, plant.log, done)
            if self.live is not None:
                squared += float(np.sum((trace.x_ref[k, :, :2] - trace.x[k, :, :2]) ** 2))
                if done % LIVE_EVERY == 0 or done == steps:
                    wall = time.perf_counter() - started
                    rms = (squared / (done * len(self.references))) ** 0.5
                    self.live(rms_pos=rms, rtf=done * self.ts / wall if wall > 0 else 0.0, failures=failures)
            if self.progress is not None:
                self.progress(done, steps)
            if self._must_stop():
                break

    def _solver_failed(self, k: int, parcel: int, failures: int, status: str = "") -> None:
        """Log a failed solve (the first few) and, with --strict, end the run."""
        if failures <= MAX_LOGGED_FAILURES:
            log.warning("step %d, parcel %d: solver failed%s", k, parcel, f", {status}" if status else "")
        if self.strict and self.outcome.ok:
            self.outcome = Outcome(RunStatus.SOLVER_FAILED, f"solve failed at step {k} (parcel {parcel}; --strict)")

    def _advance(self, k: int, u: np.ndarray, predicted: list[np.ndarray]) -> None:
        """The plant's step under the commands u, the horizons to a plant that looks ahead; its slip traced."""
        plant, trace = self.plant, self.trace
        if self.lookahead is not None:
            self.lookahead.expect(predicted)
        plant.step(u)
        if len(plant.log.slip) > k:
            trace.slip[k] = plant.log.slip[k]
        if len(plant.log.residual) > k:
            trace.allocation_residual[k] = plant.log.residual[k]

    def _must_stop(self) -> bool:
        """Whether the run ends after this step: a plant fault, a stop signal, or an outcome already set."""
        if not self.plant.outcome.ok and self.outcome.ok:
            self.outcome = self.plant.outcome
        if STOP.requested and self.outcome.ok:
            self.outcome = Outcome(RunStatus.INTERRUPTED, f"stopped by {STOP.signal}")
        return not self.outcome.ok


def flow_summary(setup: Setup, flow: FlowLog) -> dict[str, Any]:
    """The flow metrics of a flow run's log."""
    cfg = setup.scenario.flow
    clearance = [c for c in flow.clearance if not np.isnan(c)]
    return flow_metrics(
        flow.records,
        flow.events,
        rate=cfg.rate,
        duration=cfg.duration,
        target_gap=cfg.gap if cfg.task == "singulate" else None,
        sorting=cfg.task == "sort",
        min_clearance=min(clearance) if clearance else None,
        rollers_active=flow.rollers_active,
        on_surface=flow.on_surface,
    )


class FlowLoop(_Loop):
    """The loop of a flow: a coordinator places, plans and retires parcels in the plant's slots (twin.flow.loop)."""

    def __init__(
        self,
        setup: Setup,
        plant: Plant,
        recorder: Recorder,
        progress: ProgressFn | None,
        strict: bool,
        controller_factory: Callable[[ControllerConfig, ParcelModel], Controller],
    ) -> None:
        super().__init__(setup, [], plant, recorder, progress, strict)
        self.trace.flow_slots(self.trace.steps, len(setup.references))
        self.coordinator = Coordinator(setup, plant, self.sensor, controller_factory)

    def _steps(self) -> None:
        trace, plant, coord = self.trace, self.plant, self.coordinator
        failures = 0
        for k in range(trace.steps):
            refused = coord.admit(k)
            if refused is not None:
                self.outcome = refused
                break
            true = plant.observe()
            measured = self.sensor.measure(true, plant.twists())
            coord.replan(k, measured)
            u, predicted = coord.command(k, measured, true, trace)
            for j in np.flatnonzero(trace.active[k] & ~trace.ok[k]):
                failures += 1
                self._solver_failed(k, int(trace.ids[k, j]), failures)
            self._advance(k, u, predicted)
            coord.after_step(k)
            self.recorder.update(trace, plant.log, k + 1)
            if self.progress is not None:
                self.progress(k + 1, trace.steps)
            if self._must_stop() or coord.finished(k):
                break
