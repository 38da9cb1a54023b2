"""The served run: the scenario's episode, stepped by its own controllers or by a client's commands.

`twin serve` drives the episode core (`twin.episode.Episode`) as `twin run` does — observe, command,
advance — except that the next step's observation is taken right after a step (what the address space
shows is what the next command answers) and that a step happens when a client asks for it (lockstep)
or when the clock says so (realtime). Internal control commands with the scenario's controllers
(`ControllerPolicy`, the coordinator's plans for a flow); external control with the twists a client
wrote per parcel slot (`CommandSlots`); cell-level control with the setpoints it wrote per cell
(`CellCommands`), driven as written instead of the allocation's.
"""

from __future__ import annotations

import time

import numpy as np

from twin.control.policy import ControllerPolicy, flow_separation
from twin.episode import Episode, Observation, Result
from twin.loop import judge_solves
from twin.plant import make_plant
from twin.serve import CONTROLS
from twin.serve.cell_commands import CellCommands
from twin.serve.commands import CommandSlots
from twin.serve.photo_eyes import Edge, PhotoEyeBank, outlines, photo_eyes
from twin.setup import Setup, prepare
from twin.tasks import make_task
from twin.tasks.flow import FlowTask


class Engine:
    """One served episode at a time: its steps, its photo-eyes, its live figures; a new one on `reset`."""

    def __init__(self, setup: Setup, *, control: str = "internal") -> None:
        """`control`: one of CONTROLS (internal: the twin's controllers; external: parcel twists; cells: setpoints)."""
        assert control in CONTROLS, control
        self.setup, self.control = setup, control
        self.ts = setup.scenario.controller.ts
        self._stream = len(setup.flow.arrivals) if setup.flow is not None else 0  # the scenario's own parcels
        self.reset()

    @property
    def external(self) -> bool:
        """Whether a client commands (parcel twists or cell setpoints), not the twin's controllers."""
        return self.control != "internal"

    def reset(self) -> None:
        """A new episode of the same setup (same seed): a new plant, task, controllers, commands and eyes."""
        if self.setup.flow is not None and len(self.setup.flow.arrivals) != self._stream:
            self.setup = prepare(self.setup.scenario)  # a rate order grew the stream: the scenario's own again
        setup = self.setup
        plant = make_plant(setup)
        self.task = make_task(setup, plant)
        self.episode = Episode(setup, plant, self.task)
        self.policy: ControllerPolicy | None = None
        if self.control == "internal":
            self.policy = ControllerPolicy(setup.scenario.controller, self.task, separation=flow_separation(setup))
            if setup.flow is None:
                self.policy.prepare(range(self.task.slots))
        watchdog = setup.scenario.serve.watchdog
        self.commands = CommandSlots(self.task.slots, watchdog)
        self.cells = CellCommands(setup, watchdog)
        self.eyes = PhotoEyeBank(photo_eyes(setup))
        self.solver_failures = 0
        self.wall = 0.0  # [s] spent stepping
        self._squared, self._entries = 0.0, 0  # running sum of squared position errors, for the live RMS
        self.obs: Observation = self.episode.observe()

    @property
    def done(self) -> bool:
        return self.episode.done

    @property
    def sim_time(self) -> float:
        """Simulated time [s] at the start of the step to come."""
        return self.episode.k * self.ts

    @property
    def flow(self) -> FlowTask | None:
        return self.task if isinstance(self.task, FlowTask) else None

    def step(self) -> list[Edge]:
        """One control step (the caller checks `done` first); the photo-eyes' edges it caused."""
        started = time.perf_counter()
        episode, obs = self.episode, self.obs
        if self.policy is not None:
            command = self.policy(obs)
            self.solver_failures += len(self.policy.failed)
        elif self.control == "cells":
            plant = episode.plant
            command = self.cells.command(obs, self.setup.parcel_shapes, plant.twists())
        else:
            command = self.commands.command(obs)
        k = obs.k
        episode.advance(command)
        rows = obs.active
        trace = episode.trace
        self._squared += float(np.sum((trace.x_ref[k, rows, :2] - trace.x[k, rows, :2]) ** 2))
        self._entries += len(rows)
        active = self.task.active()
        ids = [self.task.parcel_id(j) for j in active.tolist()]
        edges = self.eyes.update(outlines(self.setup, episode.plant.observe(), active, ids), episode.k * self.ts)
        self.obs = episode.observe()
        self.wall += time.perf_counter() - started
        return edges

    @property
    def rms_pos(self) -> float:
        """RMS position error [m] of the steps so far (0 before the first)."""
        return (self._squared / max(self._entries, 1)) ** 0.5

    def result(self, *, controller: str | None = None) -> Result:
        """The episode so far as twin run's Result (`controller` names who commanded it)."""
        judge_solves(self.episode)
        return self.episode.result(wall=self.wall, controller=controller)
