"""The tests' flow episodes driven step by step, as `twin serve` drives them: the task at hand between steps."""

from __future__ import annotations

import twin
from twin.control.policy import ControllerPolicy, flow_separation
from twin.episode import Episode
from twin.plant import make_plant
from twin.setup import Setup
from twin.tasks.flow import FlowTask


def flow_episode(name: str, overrides: list[str]) -> tuple[Setup, FlowTask, Episode, ControllerPolicy]:
    """Scenario `name` with `overrides`: its setup, flow task, episode and the twin's own controllers."""
    scenario = twin.load_scenario(name, overrides)
    setup = twin.prepare(scenario)
    plant = make_plant(setup)
    task = FlowTask(setup, plant)
    policy = ControllerPolicy(scenario.controller, task, separation=flow_separation(setup))
    return setup, task, Episode(setup, plant, task), policy
