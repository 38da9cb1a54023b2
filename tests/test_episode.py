"""The episode core alone: one place a plant advances; flows and both envs on a fake plant reproduce `twin run`."""

from __future__ import annotations

import ast
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from fakes import FakePlant

import twin
import twin.envs  # registers the environments
from twin import load_scenario, prepare
from twin.envs import MpcPolicy, evaluate
from twin.episode import Command, Episode
from twin.tasks import make_task

PACKAGE = Path(twin.__file__).parent
FLOW = ["flow.duration=6", "plant.kind='kinematic'"]
TRACK = {"reference.points": 60, "reference.laps": 0.15, "plant.kind": "kinematic"}


def _plant_steps(tree: ast.AST) -> list[str]:
    """The functions (qualified by class) that call `<something plant>.step(...)`."""
    found = []

    def visit(node: ast.AST, where: str) -> None:
        for child in ast.iter_child_nodes(node):
            name = where
            if isinstance(child, (ast.FunctionDef, ast.ClassDef)):
                name = f"{where}.{child.name}" if where else child.name
            if isinstance(child, ast.Call) and isinstance(child.func, ast.Attribute) and child.func.attr == "step":
                target = ast.unparse(child.func.value)
                if "plant" in target.lower():
                    found.append(where)
            visit(child, name)

    visit(tree, "")
    return found


def test_a_plant_advances_in_exactly_one_function_of_the_package():
    calls = {}
    for path in PACKAGE.rglob("*.py"):
        if path.relative_to(PACKAGE).parts[0] == "bench":
            continue  # the benchmark times plants on their own
        for where in _plant_steps(ast.parse(path.read_text())):
            calls.setdefault(f"{path.relative_to(PACKAGE)}:{where}", 0)
            calls[f"{path.relative_to(PACKAGE)}:{where}"] += 1
    assert calls == {"episode.py:Episode.advance": 1}


def test_a_flow_on_a_fake_plant_is_the_kinematic_flow():
    """The fake moves exactly as commanded, as the noise-free kinematic plant does: the same flow, record for record."""
    scenario = load_scenario("singulate", FLOW)
    fake = twin.run(scenario, plant_factory=FakePlant)
    real = twin.run(scenario)
    assert fake.metrics["arrived"] == real.metrics["arrived"] > 0
    assert fake.metrics["delivered"] == real.metrics["delivered"] == real.metrics["arrived"]
    for a, b in zip(fake.flow.records, real.flow.records, strict=True):
        assert (a.status, a.exit) == (b.status, b.exit)
        assert a.exit_t == pytest.approx(b.exit_t, abs=1e-12)
    np.testing.assert_allclose(fake.trace.x, real.trace.x, atol=1e-12)


@pytest.mark.parametrize("env_id", ["twin/Tracking-v0", "twin/Flow-v0"])
def test_both_envs_on_a_fake_plant_reproduce_twin_run(env_id):
    plants: list[FakePlant] = []

    def factory(setup):
        plants.append(FakePlant(setup))
        return plants[-1]

    if env_id == "twin/Flow-v0":
        env = gymnasium.make(env_id, scenario="singulate", overrides=FLOW, plant_factory=factory)
        scenario = load_scenario("singulate", [*FLOW, f"flow.pool={env.unwrapped.slots}"])
    else:
        env = gymnasium.make(env_id, scenario="conveyor", overrides=TRACK, plant_factory=factory)
        scenario = load_scenario("conveyor", TRACK)
    episode = evaluate(env, MpcPolicy(env), 1, seed=scenario.seed)[0]
    run = twin.run(scenario, plant_factory=FakePlant)
    assert len(plants) == 1 and plants[0].k == run.metrics["steps"] == episode["steps"]
    for key in ("rms_pos", "max_pos", "norm_v", "norm_omega"):
        assert episode[key] == pytest.approx(run.metrics[key], rel=1e-6, abs=1e-8), key
    if env_id == "twin/Flow-v0":
        assert episode["delivered"] == run.metrics["delivered"] and plants[0].placed and plants[0].parked


def test_a_lookahead_plant_gets_the_policys_horizons_through_the_env():
    """MpcPolicy hands the env its horizons, so a looking-ahead plant steers along the MPC's prediction."""
    plants: list[FakePlant] = []

    def factory(setup):
        plants.append(FakePlant(setup, lookahead=True))
        return plants[-1]

    env = gymnasium.make("twin/Tracking-v0", scenario="conveyor", overrides=TRACK, plant_factory=factory)
    obs, _ = env.reset(seed=0)
    policy = MpcPolicy(env)
    env.step(policy(obs))
    mpc = policy._policy.controllers[0]
    first = plants[0].expected[0][0]
    assert first.shape == (mpc.horizon + 1, 3) and not np.allclose(first, first[0])  # a prediction, not a hold
    env.step(env.action_space.sample() * 0)  # an action without horizons: the command held
    held = plants[0].expected[1][0]
    np.testing.assert_allclose(held, np.broadcast_to(held[0], held.shape))  # a zero command holds the pose


def test_the_core_ignores_a_parked_slots_command_and_refuses_a_step_out_of_turn():
    setup = prepare(load_scenario("singulate", FLOW))
    plant = FakePlant(setup)
    episode = Episode(setup, plant, make_task(setup, plant))
    obs = episode.observe()
    assert len(obs.active) == 0  # nobody has arrived at t = 0
    episode.advance(Command(np.ones((episode.task.slots, 3))))
    np.testing.assert_array_equal(plant.commands[0], 0.0)
    with pytest.raises(RuntimeError, match="without observe"):
        episode.advance(Command(np.zeros((episode.task.slots, 3))))
