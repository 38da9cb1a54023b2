"""The episode core: the one place a control step happens, whoever chooses the commands.

The dm_control shape: an `Episode` steps a `Plant` for a `Task`. Each control step is two calls:

    observation = episode.observe()      # the task admits parcels, the sensor measures, strays replan
    episode.advance(command)             # traced, the plant steps, the task times exits, the end is checked

`twin run` (its controllers through `twin.control.policy.ControllerPolicy`), `twin compare`, sweeps,
`twin evaluate`, both Gymnasium environments (a policy's action) and `twin serve` (an OPC UA client's
commands, or the controllers in step with a client) drive this same loop, so a
trace, a flow log and a `Result` mean the same thing however they were produced.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from twin.control.base import align_heading
from twin.control.estimator import make_estimator
from twin.models import held_rollout
from twin.outputs.metrics import episode_metrics
from twin.outputs.trace import Trace
from twin.plant.base import CellSetpoints
from twin.sensor import PoseSensor
from twin.status import OK, Outcome

if TYPE_CHECKING:
    from twin.models import ParcelModel
    from twin.outputs.flow_log import FlowLog
    from twin.plant import Plant, Scene, StepLog
    from twin.scenario.schema import Scenario
    from twin.setup import Setup


class Task(Protocol):
    """What the parcels should do, when an episode ends, and what it scores (tracking, a flow)."""

    slots: int  # parcel slots of the plant (a flow's pool; the parcels of a tracking scenario)

    @property
    def log(self) -> FlowLog | None:
        """A flow's own outputs (None for tracking); read-only, so a task may hold just one of the two."""

    def begin(self, k: int, sensor: PoseSensor) -> Outcome | None:
        """Before step k is measured: parcels placed on the plant (and `sensor` told); an outcome if it cannot go on."""

    def measured(self, k: int, measurement: np.ndarray) -> None:
        """Step k's measurement (slots, 6) is known (a flow replans the parcels that strayed)."""

    def active(self) -> np.ndarray:
        """The slots holding a parcel on the surface, in slot order."""

    def parcel_id(self, j: int) -> int:
        """Which parcel slot j holds (tracking: the slot itself)."""

    def parcel_model(self, pid: int) -> ParcelModel:
        """What parcel `pid`'s controller predicts with (the scenario's model, the parcel's friction limits)."""

    def window(self, k: int, j: int) -> tuple[np.ndarray, np.ndarray]:
        """Slot j's reference from step k: poses (H+1, 3) and parcel-frame twists (H, 3)."""

    def stepped(self, k: int) -> None:
        """After the plant's step k (a flow times edge crossings, parks parcels gone, counts collisions)."""

    def finished(self, k: int) -> bool:
        """Whether the episode is over after step k."""

    def metrics(self) -> dict[str, Any]:
        """The task's own figures for metrics.json (a flow's; none for tracking)."""

    def warnings(self, outcome: Outcome) -> list[str]:
        """What the user must hear about how the task went (e.g. a flow that did not keep up)."""


@dataclass
class Observation:
    """What a policy sees at step k: every slot's true and measured state, the active slots' references."""

    k: int
    true: np.ndarray  # (slots, 3) poses: for the trace and the held rollout, never for a controller
    measured: np.ndarray  # (slots, 6) pose and parcel-frame twist, through the sensor (noise, delay)
    active: np.ndarray  # (m,) slots with a parcel on the surface
    ids: list[int]  # (m,) the parcel each active slot holds
    windows: list[tuple[np.ndarray, np.ndarray]]  # (m,) reference poses (H+1, 3) and twists (H, 3)
    estimated: np.ndarray | None = None  # (slots, 6) the estimator's (controller.estimator), None without one

    @property
    def state(self) -> np.ndarray:
        """(slots, 6) what a controller acts on: the estimate when there is an estimator, else the measurement."""
        return self.measured if self.estimated is None else self.estimated


@dataclass
class Command:
    """What a policy hands the core for one step, per slot (a parked slot's entries are ignored).

    `predicted` are the horizons (H+1, 3) the commands were planned with: a plant that looks ahead
    (the contact plant's allocation) pre-steers rollers along them; None means the command held
    over the horizon. `ok`, `step_ms` and `solver_ms` are a controller's solve, for the trace.
    """

    u: np.ndarray  # (slots, 3) parcel-frame twists (v_x, v_y, ω)
    predicted: list[np.ndarray] | None = None
    ok: np.ndarray | None = None  # (slots,)
    step_ms: np.ndarray | None = None  # (slots,)
    solver_ms: np.ndarray | None = None  # (slots,)
    coordination_ms: np.ndarray | None = None  # (slots,) building the separation rows (flow.coordination = "mpc")
    slack: np.ndarray | None = None  # (slots,) how far inside its separation margin each parcel had to plan [m]
    lines: np.ndarray | None = None  # (g, 2, 2) the separating lines the parcels keep to this step [m]
    cells: CellSetpoints | None = None  # a cell-level controller's setpoints, driven instead of allocating u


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


class Episode:
    """One episode of `task` on `plant`: the trace so far, the step reached, how it ended."""

    def __init__(self, setup: Setup, plant: Plant, task: Task) -> None:
        s = setup.scenario
        self.setup, self.plant, self.task = setup, plant, task
        self.sensor = PoseSensor(s.faults, s.seed)
        self.estimator = make_estimator(s, task.parcel_model)
        self.horizon, self.ts = s.controller.horizon, s.controller.ts
        self.trace = Trace.allocate(setup.steps, task.slots, self.horizon, self.ts)
        if setup.flow is not None:
            self.trace.flow_slots(setup.steps, task.slots)
        if self.estimator is not None:
            self.trace.estimates(setup.steps, task.slots)
        self.k = 0
        self.outcome: Outcome = OK
        self.finished = False  # the task's natural end (as opposed to a stop)
        self._observation: Observation | None = None

    @property
    def done(self) -> bool:
        """No further step: the task is over, the plant faulted, or a stop was set."""
        return self.finished or not self.outcome.ok or self.k >= self.trace.steps

    def observe(self) -> Observation:
        """Begin step k: the task places arrivals, the sensor measures, the estimator filters, strays replan.

        Once the episode is done (or the task refuses to go on), the closing state instead: measured,
        with no step begun (what an environment returns after its last step).
        """
        k, task = self.k, self.task
        if not self.done:
            refused = task.begin(k, self.sensor)
            if refused is not None:
                self.stop(refused)
        true = self.plant.observe()
        measured = self.sensor.measure(true, self.plant.twists())
        open_step = not self.done
        active = task.active()
        ids = [task.parcel_id(j) for j in active.tolist()]
        estimated = None if self.estimator is None else self.estimator.estimate(k, measured, active, ids)
        if open_step:  # the task replans from what the controllers will act on
            task.measured(k, measured if estimated is None else estimated)
        windows = [task.window(k, j) for j in active.tolist()]
        obs = Observation(k, true, measured, active, ids, windows, estimated)
        self._observation = obs if open_step else None
        return obs

    def advance(self, command: Command) -> None:
        """Step k under `command`: traced, the plant's one step, the task's bookkeeping, the end checked.

        The only place in the package (outside `twin bench`) where a plant advances.
        """
        obs = self._observation
        if obs is None:
            raise RuntimeError("advance() without observe() for this step, or after the episode ended")
        k, trace, plant = self.k, self.trace, self.plant
        u = np.array(command.u, dtype=float)
        if len(obs.active) < len(u):  # a parked slot's command is ignored
            parked = np.ones(len(u), dtype=bool)
            parked[obs.active] = False
            u[parked] = 0.0
        if self.estimator is not None:
            self.estimator.commanded(u, obs.active)
        predicted = command.predicted
        if predicted is None and plant.lookahead:  # the commands held: the rollers pre-steered along them
            predicted = [held_rollout(obs.true[j], u[j], self.ts, self.horizon) for j in range(len(u))]
        for i, j in enumerate(obs.active):
            ref_states = obs.windows[i][0]
            trace.x[k, j] = align_heading(obs.true[j], ref_states[0, 2])  # the pose, not its measurement
            trace.x_ref[k, j] = ref_states[0]
            trace.u[k, j] = u[j]
            trace.predicted[k, j] = obs.true[j] if predicted is None else predicted[j]
            if trace.x_est is not None and trace.x_meas is not None and obs.estimated is not None:
                trace.x_est[k, j] = align_heading(obs.estimated[j, :3], ref_states[0, 2])
                trace.x_meas[k, j] = align_heading(obs.measured[j, :3], ref_states[0, 2])
        if command.ok is not None:
            trace.ok[k] = command.ok
        if command.step_ms is not None:
            trace.step_ms[k] = command.step_ms
        if command.solver_ms is not None:
            trace.solver_ms[k] = command.solver_ms
        if command.coordination_ms is not None:
            if trace.coordination_ms is None:
                trace.coordination_ms = np.zeros_like(trace.step_ms)
            trace.coordination_ms[k] = command.coordination_ms
        if command.slack is not None:
            if trace.slack is None:
                trace.slack = np.zeros_like(trace.step_ms)
            trace.slack[k] = command.slack
        if command.lines is not None:
            if trace.lines is None:
                trace.lines = [np.zeros((0, 2, 2))] * trace.steps
            trace.lines[k] = command.lines
        if trace.active is not None and trace.ids is not None:
            trace.active[k, obs.active] = True
            trace.ids[k, obs.active] = obs.ids
        if plant.lookahead and predicted is not None:
            plant.expect(predicted)
        cells = () if command.cells is None else (command.cells,)  # only a cell-level client's run has them
        plant.step(u, *cells)
        log = plant.log
        if len(log.slip) > k:
            trace.slip[k] = log.slip[k]
        if len(log.residual) > k:
            trace.allocation_residual[k] = log.residual[k]
        self.task.stepped(k)
        self.k = k + 1
        self._observation = None
        if not plant.outcome.ok:
            self.stop(plant.outcome)
        elif self.task.finished(k):
            self.finished = True

    def stop(self, outcome: Outcome) -> None:
        """End the episode with `outcome` (the first reason to stop is the one kept)."""
        if self.outcome.ok:
            self.outcome = outcome

    @property
    def steps_done(self) -> int:
        """Control steps the plant completed: it logs a pose once a step is whole (one that faults midway is not)."""
        return len(self.plant.log.body_pose)

    def metrics(self, *, wall: float, controller: str | None = None) -> dict[str, Any]:
        """metrics.json of the steps done (`controller` names who commanded them when not the scenario's)."""
        return self._metrics(self.trace.truncated(self.steps_done), wall, controller)

    def _metrics(self, trace: Trace, wall: float, controller: str | None) -> dict[str, Any]:
        return episode_metrics(
            self.setup,
            trace,
            self.plant.log,
            self.plant.metrics(),
            self.outcome,
            wall,
            controller=controller,
            task_metrics=self.task.metrics(),
            task_warnings=self.task.warnings(self.outcome),
        )

    def result(self, *, wall: float, controller: str | None = None, error: str | None = None) -> Result:
        """The episode so far as a Result: the trace of the steps done, metrics.json, the flow log."""
        trace, plant = self.trace.truncated(self.steps_done), self.plant
        metrics = self._metrics(trace, wall, controller)
        return Result(self.setup, trace, metrics, plant.log, plant.scene(), self.outcome, error, self.task.log)
