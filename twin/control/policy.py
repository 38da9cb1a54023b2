"""The scenario's controllers as the episode's policy: one controller per parcel on the surface."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.control.base import Controller, SeparatedController, make_controller
from twin.control.separation import SeparationRows, separation_rows

if TYPE_CHECKING:
    from twin.episode import Command, Observation, Task
    from twin.models import ParcelModel
    from twin.scenario.schema import ControllerConfig
    from twin.setup import Setup

ControllerFactory = Callable[["ControllerConfig", "ParcelModel"], Controller]


@dataclass(frozen=True)
class Separation:
    """flow.coordination = "mpc": what each parcel's MPC keeps from its higher-priority neighbours.

    `footprint(pid)` the parcel's corners (k, 2) in its frame; `margin` [m] the distance kept between
    predicted footprints; `weight` the slack's cost; `reach` [m] how far beyond both circumradii a
    neighbour is still considered over the horizon.
    """

    footprint: Callable[[int], np.ndarray]
    radius: Callable[[int], float]
    margin: float
    weight: float
    reach: float


MARGIN_FLOOR = 0.01  # [m] kept between predicted footprints without noise
MARGIN_SIGMAS = 2.0  # and this many σ of two parcels' relative one-step disturbance on top
SLACK_WEIGHT = 1e8  # cost ½ w s² of a slack s [m]: 1 mm costs like 30 mm of error at tolerance 3 mm


def flow_separation(setup: Setup) -> Separation | None:
    """The separation a flow's MPCs keep with flow.coordination = "mpc" (None otherwise).

    The margin grows with the disturbance the scenario declares: the kinematic plant moves each parcel
    by w (1, 1) per step, w ~ N(0, σ²) with σ² = plant.noise_variance, so two parcels' relative
    displacement has σ_rel = 2σ; margin = MARGIN_FLOOR + MARGIN_SIGMAS σ_rel.
    """
    s = setup.scenario
    if setup.flow is None or s.flow.coordination != "mpc":
        return None
    shapes = setup.flow.shapes
    margin = MARGIN_FLOOR + MARGIN_SIGMAS * 2.0 * math.sqrt(s.plant.noise_variance)
    reach = 2.0 * s.controller.v_max * s.controller.horizon * s.controller.ts + margin
    return Separation(
        footprint=lambda pid: shapes[pid].footprint,
        radius=lambda pid: shapes[pid].radius,
        margin=margin,
        weight=SLACK_WEIGHT,
        reach=reach,
    )


class ControllerPolicy:
    """What `twin run` commands: each parcel's own controller (built as it arrives) on its reference window.

    Each command carries the controllers' horizons, so a plant that looks ahead steers along what
    the MPC predicts; `failed` lists the (parcel, status) of the last step's failed solves.
    """

    def __init__(
        self,
        cfg: ControllerConfig,
        task: Task,
        factory: ControllerFactory = make_controller,
        *,
        separation: Separation | None = None,
    ) -> None:
        self.cfg, self.task, self.factory = cfg, task, factory
        self.controllers: dict[int, Controller] = {}  # parcel id -> its controller
        self.failed: list[tuple[int, str]] = []
        self.separation = separation
        self._last: dict[int, np.ndarray] = {}  # parcel id -> its last predicted horizon (H+1, 3)

    def prepare(self, ids: Iterable[int]) -> None:
        """Build the controllers of these parcels now (a tracking run's, before its plant is built)."""
        for pid in ids:
            self._controller(pid)

    def reset(self, task: Task) -> None:
        """A new episode of the same parcels (`task`): the controllers kept, their warm starts forgotten."""
        self.task = task
        for ctrl in self.controllers.values():
            ctrl.reset()

    def _controller(self, pid: int) -> Controller:
        ctrl = self.controllers.get(pid)
        if ctrl is None:
            ctrl = self.controllers[pid] = self.factory(self.cfg, self.task.parcel_model(pid))
        return ctrl

    def __call__(self, obs: Observation) -> Command:
        from twin.episode import Command

        slots = len(obs.true)
        u = np.zeros((slots, 3))
        ok = np.ones(slots, dtype=bool)
        step_ms, solver_ms = np.zeros(slots), np.zeros(slots)
        predicted: list[np.ndarray | None] = [None] * slots
        self.failed = []
        order = list(enumerate(obs.active.tolist()))
        coordination_ms = np.zeros(slots) if self.separation is not None else None
        slack = np.zeros(slots)
        lines: list[np.ndarray] = []  # the separating lines kept at the first stage (g, 2, 2) each
        if self.separation is not None:  # priority order: a parcel yields to those that arrived before it
            order.sort(key=lambda item: obs.ids[item[0]])
        solved: dict[int, np.ndarray] = {}  # this step's horizons of the parcels solved so far
        for i, j in order:
            pid = obs.ids[i]
            ctrl = self._controller(pid)
            ref_states, ref_inputs = obs.windows[i]
            started = time.perf_counter()
            if self.separation is not None and coordination_ms is not None:
                rows = self._rows(pid, obs.state[j], ref_states, solved)
                coordination_ms[j] = 1e3 * (time.perf_counter() - started)
                assert isinstance(ctrl, SeparatedController), "flow.coordination = 'mpc' is checked to be an MPC's"
                res = ctrl.step_separated(obs.state[j], ref_states, ref_inputs, rows, self.separation.weight)
                slack[j] = ctrl.slack
                if len(rows.bounds):
                    lines.append(rows.lines(res.predicted[1]))
                solved[pid] = res.predicted
                self._last[pid] = res.predicted
            else:
                res = ctrl.step(obs.state[j], ref_states, ref_inputs)
            step_ms[j] = 1e3 * (time.perf_counter() - started)
            solver_ms[j], ok[j] = res.solver_ms, res.ok
            u[j], predicted[j] = res.u, res.predicted
            if not res.ok:
                self.failed.append((pid, res.status))
        if len(self.controllers) > len(obs.ids):  # parcels that left: their controllers go
            on = set(obs.ids)
            self.controllers = {pid: c for pid, c in self.controllers.items() if pid in on}
            self._last = {pid: h for pid, h in self._last.items() if pid in on}
        held = self.cfg.horizon + 1  # a parked slot is expected to stay where it is
        horizons = [np.repeat(obs.true[j][None], held, axis=0) if p is None else p for j, p in enumerate(predicted)]
        if coordination_ms is None:
            return Command(u, horizons, ok, step_ms, solver_ms)
        kept = np.concatenate(lines) if lines else np.zeros((0, 2, 2))
        return Command(u, horizons, ok, step_ms, solver_ms, coordination_ms, slack, kept)

    def _rows(self, pid: int, x: np.ndarray, ref_states: np.ndarray, solved: dict[int, np.ndarray]) -> SeparationRows:
        """Separation rows of parcel `pid` against the higher-priority parcels within reach, solved this step."""
        sep = self.separation
        assert sep is not None
        last = self._last.get(pid)
        if last is None:  # no horizon yet: the reference from where it is
            own = ref_states[1:].copy()
            own[:, :2] += x[:2] - ref_states[0, :2]
        else:  # the last horizon one step on, its last stage extrapolated
            own = np.vstack([last[2:], 2 * last[-1] - last[-2]])
        others = []
        for other, horizon in solved.items():
            gap = float(np.min(np.hypot(*(horizon[1:, :2] - own[:, :2]).T)))
            if gap < sep.radius(pid) + sep.radius(other) + sep.reach:
                others.append((horizon[1:], sep.footprint(other)))
        return separation_rows(own, sep.footprint(pid), others, sep.margin)
