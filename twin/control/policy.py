"""The scenario's controllers as the episode's policy: one controller per parcel on the surface."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

import numpy as np

from twin.control.base import Controller, make_controller

if TYPE_CHECKING:
    from twin.episode import Command, Observation, Task
    from twin.models import ParcelModel
    from twin.scenario.schema import ControllerConfig

ControllerFactory = Callable[["ControllerConfig", "ParcelModel"], Controller]


class ControllerPolicy:
    """What `twin run` commands: each parcel's own controller (built as it arrives) on its reference window.

    Each command carries the controllers' horizons, so a plant that looks ahead steers along what
    the MPC predicts; `failed` lists the (parcel, status) of the last step's failed solves.
    """

    def __init__(self, cfg: ControllerConfig, task: Task, factory: ControllerFactory = make_controller) -> None:
        self.cfg, self.task, self.factory = cfg, task, factory
        self.controllers: dict[int, Controller] = {}  # parcel id -> its controller
        self.failed: list[tuple[int, str]] = []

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
        for i, j in enumerate(obs.active.tolist()):
            pid = obs.ids[i]
            ctrl = self._controller(pid)
            ref_states, ref_inputs = obs.windows[i]
            started = time.perf_counter()
            res = ctrl.step(obs.state[j], ref_states, ref_inputs)
            step_ms[j] = 1e3 * (time.perf_counter() - started)
            solver_ms[j], ok[j] = res.solver_ms, res.ok
            u[j], predicted[j] = res.u, res.predicted
            if not res.ok:
                self.failed.append((pid, res.status))
        if len(self.controllers) > len(obs.ids):  # parcels that left: their controllers go
            on = set(obs.ids)
            self.controllers = {pid: c for pid, c in self.controllers.items() if pid in on}
        held = self.cfg.horizon + 1  # a parked slot is expected to stay where it is
        horizons = [np.repeat(obs.true[j][None], held, axis=0) if p is None else p for j, p in enumerate(predicted)]
        return Command(u, horizons, ok, step_ms, solver_ms)
