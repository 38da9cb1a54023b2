"""The closed loop: scenario → references, controllers and plant → Result(trace, metrics)."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from twin.control import Controller, make_controller
from twin.control.base import align_heading
from twin.metrics import run_metrics
from twin.plant import KinematicPlant, Plant
from twin.record import NullRecorder, Recorder
from twin.reference import Reference, build_reference
from twin.scenario import ControllerConfig, Scenario
from twin.sensor import PoseSensor
from twin.trace import Trace

ProgressFn = Callable[[int, int], None]
MAX_LOGGED_FAILURES = 10  # solver failures logged one by one; the rest are only counted
log = logging.getLogger("twin")


@dataclass
class Result:
    """What a run leaves: its scenario, the full trace, the metrics and the plant's final status."""

    scenario: Scenario
    trace: Trace
    metrics: dict[str, Any]
    references: list[Reference]


def scenario_references(scenario: Scenario) -> list[Reference]:
    """One reference per parcel on the control grid."""
    ts, base = scenario.controller.ts, Path(scenario.base_dir)
    return [build_reference(parcel.reference, ts, base) for parcel in scenario.parcel_list]


def make_plant(scenario: Scenario, references: list[Reference]) -> Plant:
    """The plant the scenario names, with every parcel at its reference's first pose (paper Sec. IV-A)."""
    start = np.array([ref.states[0] for ref in references])
    if scenario.plant.kind == "contact":
        from twin.plant.contact import ContactPlant  # MuJoCo is loaded only when a contact run needs it

        return ContactPlant(scenario, start)
    return KinematicPlant(
        start,
        ts=scenario.controller.ts,
        noise_variance=scenario.plant.noise_variance,
        seed=scenario.seed,
        parcel_sizes=[p.size for p in scenario.parcel_list],
    )


def run(
    scenario: Scenario,
    *,
    progress: ProgressFn | None = None,
    recorder: Recorder | None = None,
    controller_factory: Callable[[ControllerConfig], Controller] = make_controller,
    strict: bool = False,
) -> Result:
    """Run the scenario to the end of its longest reference, or until the plant reports a fault.

    `controller_factory` builds one controller per parcel: any object answering the Controller
    protocol can be tried on the same scenario and plants (the benchmark runs its peers this way).
    A failed solve falls back (shifted previous plan, else a stop) and is counted; with `strict`
    it ends the run instead. Ctrl-C ends the loop early: the steps done so far are kept, with
    status "interrupted".
    """
    references = scenario_references(scenario)
    controllers = [controller_factory(scenario.controller) for _ in references]
    plant = make_plant(scenario, references)
    recorder = recorder or NullRecorder()
    if recorder.render_fps:
        plant.enable_camera(recorder.render_fps)
    recorder.begin(scenario, references, plant.scene())
    steps = max(ref.steps for ref in references)
    horizon = scenario.controller.horizon
    trace = Trace.allocate(steps, len(references), horizon, scenario.controller.ts)
    loop = _Loop(
        references, controllers, plant, PoseSensor(scenario.faults, scenario.seed), trace, recorder, progress, strict
    )
    started = time.perf_counter()
    try:
        loop.run()
    except KeyboardInterrupt:
        loop.status = "interrupted"
        loop.done = len(plant.log.body_pose)  # plants log a step only once it is complete
    done = loop.done
    wall = time.perf_counter() - started
    trace = trace.truncated(done)
    status = loop.status
    metrics = {
        "scenario": scenario.name,
        "controller": scenario.controller.kind,
        "plant": scenario.plant.kind,
        "status": status,
        "complete": status == "ok",
        "warnings": list(scenario.warnings),
        **run_metrics(trace, v_max=scenario.controller.v_max, omega_max=scenario.controller.omega_max),
        "wall_s": wall,
        "rtf": done * scenario.controller.ts / wall if wall > 0 else 0.0,
        **plant.metrics(),
    }
    recorder.end(trace, plant.log, metrics)
    return Result(scenario=scenario, trace=trace, metrics=metrics, references=references)


@dataclass
class _Loop:
    """The control loop's state: how many steps are done and why it stopped."""

    references: list[Reference]
    controllers: list[Controller]
    plant: Plant
    sensor: PoseSensor
    trace: Trace
    recorder: Recorder
    progress: ProgressFn | None
    strict: bool
    done: int = 0
    status: str = "ok"

    def run(self) -> None:
        """Control steps until the references end, the plant stops, or (strict) a solve fails."""
        trace, plant = self.trace, self.plant
        steps, horizon = trace.steps, trace.predicted.shape[2] - 1
        u = np.zeros((len(self.references), 2))
        failures = 0
        for k in range(steps):
            true = plant.observe()
            measured = self.sensor.measure(true)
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
                    if failures <= MAX_LOGGED_FAILURES:
                        log.warning("step %d, parcel %d: solver failed, %s", k, j, res.status)
                    if self.strict:
                        self.status = f"solver failed at step {k} (parcel {j}; --strict)"
            plant.step(u, predicted)
            self.done = k + 1
            self.recorder.update(trace, plant.log, self.done)
            if self.progress is not None:
                self.progress(self.done, steps)
            if plant.status != "ok":
                self.status = plant.status
            if self.status != "ok":
                break
        if failures > MAX_LOGGED_FAILURES:
            log.warning("%d solver failures in all (counted in metrics.json)", failures)
