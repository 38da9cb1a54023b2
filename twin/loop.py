"""`twin.run`: a scenario's episode driven by its own controllers, with progress, stops and failures handled.

One control step is the episode core's (`twin.episode`): the task places and replans parcels, the
sensor measures, each parcel's controller solves on its reference window
(`twin.control.policy.ControllerPolicy`), and the plant advances under the commands, looking ahead
along the controllers' horizons where it can. This module adds what a run needs around it: the
start-up stages, Ctrl-C and SIGTERM, solver failures (`--strict`), a streamed recording, progress.
"""

from __future__ import annotations

import logging
import time
import traceback
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np

from twin.compiled import warm_up
from twin.control.base import Controller, make_controller
from twin.control.policy import ControllerPolicy, flow_separation
from twin.episode import Episode, Result
from twin.errors import TwinError, TwinWarning
from twin.interrupt import STOP, Interrupted, catching_stops
from twin.models import ParcelModel
from twin.outputs.base import NullRecorder, Recorder
from twin.outputs.trace import Trace
from twin.plant import Plant, Scene, StepLog, make_plant
from twin.registry import MUJOCO_PLANTS
from twin.scenario.schema import ControllerConfig, Scenario
from twin.setup import Setup, prepare
from twin.status import Outcome, RunStatus
from twin.tasks import make_task

__all__ = ["Result", "run"]

ProgressFn = Callable[[int, int], None]
MAX_LOGGED_FAILURES = 10  # solver failures logged one by one; the rest are only counted
LIVE_EVERY = 10  # steps between updates of a progress's running figures
log = logging.getLogger("twin")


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
    """Run the scenario to the end of its longest reference (a flow: until its drain time), or until it must stop.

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
    if render_fps is not None and not (
        isinstance(render_fps, (int, float)) and not isinstance(render_fps, bool) and 0 < render_fps < float("inf")
    ):
        raise TwinError(f"render_fps = {render_fps!r}: allowed: frames per second > 0")
    if progress is not None and not callable(progress):
        raise TwinError(f"progress = {progress!r}: allowed: None or a callable progress(done, total)")
    if not isinstance(strict, bool):
        raise TwinError(f"strict = {strict!r}: allowed: True or False")
    stage = getattr(progress, "stage", None) or (lambda label: None)
    with catching_stops():
        if not isinstance(scenario, Setup):
            stage("preparing (references, parcels, checks)")
        setup = scenario if isinstance(scenario, Setup) else prepare(scenario)
        warm_up()  # a Setup made elsewhere (another process, a pickle) has not loaded the compiled loops here
        for message in setup.warnings:
            warnings.warn(message, TwinWarning, stacklevel=2)
        cfg = setup.scenario.controller
        if setup.flow is not None and recorder is not None:
            raise TwinError("run: a flow's recording is written from its result (twin.save), not streamed")
        cells = f" ({len(setup.layout.centers)} roller cells)" if setup.scenario.plant.kind in MUJOCO_PLANTS else ""
        stage(f"building the {setup.scenario.plant.kind} plant{cells}")
        plant = plant_factory(setup)
        if render_fps:
            plant.enable_camera(render_fps)
        task = make_task(setup, plant)
        policy = ControllerPolicy(cfg, task, controller_factory, separation=flow_separation(setup))
        if setup.flow is None:
            stage(f"building {task.slots} {cfg.kind.upper()} controller(s)")
            policy.prepare(range(task.slots))
        if STOP.requested:
            raise Interrupted(f"stopped by {STOP.signal} before the run started")
        episode = Episode(setup, plant, task)
        guarded = _GuardedRecorder(recorder or NullRecorder())
        guarded.begin(setup, plant.scene(), camera=bool(render_fps))
        driver = _Driver(episode, policy, guarded, progress, strict)
        started = time.perf_counter()
        driver.run()
        wall = time.perf_counter() - started
    result = episode.result(wall=wall, error=driver.error)
    for message in result.metrics["warnings"][len(setup.warnings) :]:
        warnings.warn(message, TwinWarning, stacklevel=2)
    guarded.end(result.trace, result.log, result.metrics)
    if guarded.failure:
        result.metrics["warnings"].append(guarded.failure)
    return result


def judge_solves(episode: Episode) -> None:
    """After an episode's last step: the count of failed solves logged, and status solver_failed if every one failed."""
    done = episode.steps_done
    trace = episode.trace
    solves = int(np.sum(trace.active[:done])) if trace.active is not None else done * trace.n_parcels
    failures = int(np.sum(~trace.ok[:done]))
    if failures > MAX_LOGGED_FAILURES:
        log.warning("%d solver failures in all (counted in metrics.json)", failures)
    if episode.outcome.ok and solves and failures == solves:
        episode.stop(Outcome(RunStatus.SOLVER_FAILED, f"every solve failed ({failures} of {solves})"))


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


class _Driver:
    """Drives an episode with the controllers' commands: progress, live figures, failures and stops."""

    def __init__(
        self,
        episode: Episode,
        policy: ControllerPolicy,
        recorder: _GuardedRecorder,
        progress: ProgressFn | None,
        strict: bool,
    ) -> None:
        self.episode, self.policy, self.recorder = episode, policy, recorder
        self.progress, self.strict = progress, strict
        self.live = getattr(progress, "live", None)  # a progress that shows running figures
        self.error: str | None = None
        self.failures = 0

    def run(self) -> None:
        """Control steps until the episode ends or has to stop; never raises."""
        episode = self.episode
        try:
            self._steps()
        except KeyboardInterrupt:  # a second Ctrl-C inside a step
            episode.stop(Outcome(RunStatus.INTERRUPTED, "stopped by a second SIGINT"))
        except Exception as exc:
            if STOP.requested:  # a solver that turned the signal into its own error
                episode.stop(Outcome(RunStatus.INTERRUPTED, f"stopped by {STOP.signal}"))
            else:
                episode.stop(Outcome(RunStatus.ERROR, f"{type(exc).__name__}: {exc}".splitlines()[0]))
                self.error = traceback.format_exc()
        judge_solves(episode)

    def _steps(self) -> None:
        episode, trace = self.episode, self.episode.trace
        steps = trace.steps
        squared, entries = 0.0, 0  # running sum of squared position errors, for the live RMS
        started = time.perf_counter()
        while not episode.done:
            obs = episode.observe()
            if episode.done:  # the task could not go on (a flow with no free slot)
                break
            k = obs.k
            command = self.policy(obs)
            for pid, status in self.policy.failed:
                self._solver_failed(k, pid, status)
            episode.advance(command)
            done = episode.k
            self.recorder.update(trace, episode.plant.log, done)
            if self.live is not None:
                rows = obs.active
                squared += float(np.sum((trace.x_ref[k, rows, :2] - trace.x[k, rows, :2]) ** 2))
                entries += len(rows)
                if done % LIVE_EVERY == 0 or done == steps:
                    wall = time.perf_counter() - started
                    rms = (squared / max(entries, 1)) ** 0.5
                    rtf = done * episode.ts / wall if wall > 0 else 0.0
                    self.live(rms_pos=rms, rtf=rtf, failures=self.failures)
            if self.progress is not None:
                self.progress(done, steps)
            if STOP.requested:
                episode.stop(Outcome(RunStatus.INTERRUPTED, f"stopped by {STOP.signal}"))

    def _solver_failed(self, k: int, parcel: int, status: str = "") -> None:
        """Log a failed solve (the first few) and, with --strict, end the run after this step."""
        self.failures += 1
        if self.failures <= MAX_LOGGED_FAILURES:
            log.warning("step %d, parcel %d: solver failed%s", k, parcel, f", {status}" if status else "")
        if self.strict:
            self.episode.stop(Outcome(RunStatus.SOLVER_FAILED, f"solve failed at step {k} (parcel {parcel}; --strict)"))
