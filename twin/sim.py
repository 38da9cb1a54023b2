"""The closed loop: scenario → references, controllers and plant → Result(trace, metrics)."""

from __future__ import annotations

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
from twin.trace import Trace

ProgressFn = Callable[[int, int], None]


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
) -> Result:
    """Run the scenario to the end of its longest reference, or until the plant reports a fault.

    `controller_factory` builds one controller per parcel: any object answering the Controller
    protocol can be tried on the same scenario and plants (the benchmark runs its peers this way).
    Ctrl-C ends the loop early: the steps done so far are kept, with status "interrupted".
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
    started = time.perf_counter()
    interrupted = False
    try:
        done = _loop(references, controllers, plant, trace, recorder, progress)
    except KeyboardInterrupt:
        interrupted = True
        done = len(plant.log.body_pose)  # plants log a step only once it is complete
    wall = time.perf_counter() - started
    trace = trace.truncated(done)
    status = "interrupted" if interrupted else plant.status
    metrics = {
        "scenario": scenario.name,
        "controller": scenario.controller.kind,
        "plant": scenario.plant.kind,
        "status": status,
        **run_metrics(trace, v_max=scenario.controller.v_max, omega_max=scenario.controller.omega_max),
        "wall_s": wall,
        "rtf": done * scenario.controller.ts / wall if wall > 0 else 0.0,
        **plant.metrics(),
    }
    recorder.end(trace, plant.log, metrics)
    return Result(scenario=scenario, trace=trace, metrics=metrics, references=references)


def _loop(
    references: list[Reference],
    controllers: list,
    plant: Plant,
    trace: Trace,
    recorder: Recorder,
    progress: ProgressFn | None,
) -> int:
    """Control steps until the references end or the plant stops; returns the number of steps done."""
    steps, horizon = trace.steps, trace.predicted.shape[2] - 1
    u = np.zeros((len(references), 2))
    done = 0
    for k in range(steps):
        poses = plant.observe()
        predicted = []
        for j, (ref, ctrl) in enumerate(zip(references, controllers, strict=True)):
            ref_states, ref_inputs = ref.window(k, horizon)
            t0 = time.perf_counter()
            res = ctrl.step(poses[j], ref_states, ref_inputs)
            trace.step_ms[k, j] = 1e3 * (time.perf_counter() - t0)
            trace.solver_ms[k, j] = res.solver_ms
            trace.ok[k, j] = res.ok
            trace.x[k, j] = align_heading(poses[j], ref_states[0, 2])
            trace.x_ref[k, j] = ref_states[0]
            trace.u[k, j] = u[j] = res.u
            trace.predicted[k, j] = res.predicted
            predicted.append(res.predicted)
        plant.step(u, predicted)
        done = k + 1
        recorder.update(trace, plant.log, done)
        if progress is not None:
            progress(done, steps)
        if plant.status != "ok":
            break
    return done
