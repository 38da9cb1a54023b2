"""What the twin's Gymnasium environments share: the episode core, camera frames, recordings, option checks.

An environment's episode is the episode core's (`twin.episode`), the policy's action as its command:
the same steps, trace, flow log and metrics as `twin run` on the same scenario and seed.
"""

from __future__ import annotations

import dataclasses
import math
import os
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import gymnasium as gym
import numpy as np

from twin.episode import Episode, Observation, Task
from twin.errors import TwinError, TwinWarning
from twin.outputs import recording_failure
from twin.outputs.files import check_output_dir
from twin.plant import Plant, make_plant
from twin.registry import MUJOCO_PLANTS
from twin.scenario import load_scenario
from twin.scenario.loading import apply_overrides, from_dict
from twin.scenario.schema import Scenario
from twin.setup import Setup
from twin.tasks import make_task

if TYPE_CHECKING:
    import mujoco

    from twin.plant.camera import Camera


def weight(name: str, value: Any) -> float:
    """A keyword argument that must be a finite number ≥ 0 (a reward weight), refused in one line otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0.0):
        raise TwinError(f"{name} = {value!r}: allowed: a number ≥ 0")
    return float(value)


def numeric_action(action: Any, shape: tuple[int, ...] | None) -> np.ndarray:
    """The action as floats, or a one-line refusal naming what an action must be (a string, a ragged list)."""
    try:
        return np.asarray(action, dtype=float)
    except (TypeError, ValueError):
        raise TwinError(f"action {action!r}: allowed: {shape[0] if shape else '?'} finite numbers") from None


def positive(name: str, value: Any) -> float:
    """A keyword argument that must be a finite number > 0, refused in one line otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value > 0.0):
        raise TwinError(f"{name} = {value!r}: allowed: a number > 0")
    return float(value)


def flag(name: str, value: Any) -> bool:
    """A keyword argument that must be True or False, refused in one line otherwise."""
    if not isinstance(value, bool):
        raise TwinError(f"{name} = {value!r}: allowed: True or False")
    return value


def fraction(name: str, value: Any) -> float:
    """A keyword argument that must be a number in (0, 1], refused in one line otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0.0 < value <= 1.0):
        raise TwinError(f"{name} = {value!r}: allowed: a number in (0, 1]")
    return float(value)


RANDOMIZE_STREAM = 26  # the draws' own stream of the episode seed, apart from the plant's noise and the faults


def randomize_ranges(value: Any, scenario: Scenario) -> dict[str, tuple[float, float]]:
    """`randomize`: {scenario key: (low, high)}, each key checked by building the scenario at both ends.

    The controller's keys are refused: the scenario's controller (the MPC, the residual's base) is
    built from the environment's scenario, so a drawn controller key would change only half of it.
    """
    if value is None:
        return {}
    allowed = "a mapping {scenario key: (low, high)}, e.g. {'parcel.mass': (2.0, 20.0)}"
    if not isinstance(value, dict):
        raise TwinError(f"randomize = {value!r}: allowed: {allowed}")
    out = {}
    for name, bounds in value.items():
        if not isinstance(name, str) or name.startswith("controller."):
            raise TwinError(f"randomize: key {name!r}: allowed: a scenario key outside [controller]")
        ok = isinstance(bounds, (tuple, list)) and len(bounds) == 2
        ok = ok and all(isinstance(b, (int, float)) and not isinstance(b, bool) and math.isfinite(b) for b in bounds)
        if not ok or bounds[0] > bounds[1]:
            raise TwinError(f"randomize[{name!r}] = {bounds!r}: allowed: (low, high), finite numbers, low ≤ high")
        for end in bounds:
            with_values(scenario, {name: float(end)})  # a key that is not a number, or out of its range, fails here
        out[name] = (float(bounds[0]), float(bounds[1]))
    return out


def with_values(scenario: Scenario, values: dict[str, float]) -> Scenario:
    """`scenario` with some keys set, validated as `--set` is (a ScenarioError names the key and its range)."""
    return from_dict(apply_overrides(scenario.to_dict(), values))


def env_scenario(
    name: str, scenario: str | Scenario, overrides: dict[str, Any] | list[str] | None, plant: str | None
) -> Scenario:
    """The scenario an environment runs: a name or file with overrides, or a Scenario; `plant` sets its kind."""
    if overrides is not None and not isinstance(overrides, (dict, list)):
        raise TwinError(f"overrides = {overrides!r}: allowed: a mapping or a list of KEY=VALUE strings")
    if isinstance(overrides, list) and not all(isinstance(item, str) for item in overrides):
        raise TwinError(f"overrides = {overrides!r}: allowed: a list of KEY=VALUE strings")
    if not isinstance(scenario, (str, Scenario)):
        raise TwinError(f"scenario = {scenario!r}: allowed: a built-in name, a TOML file path or a Scenario")
    if plant is not None and not isinstance(plant, str):
        raise TwinError(f"plant = {plant!r}: allowed: None or a plant kind name")
    if isinstance(scenario, Scenario):
        if overrides:
            raise TwinError(f"{name}: overrides apply to a scenario name or file, not to a loaded Scenario")
        if plant is None:
            return scenario
        return dataclasses.replace(scenario, plant=dataclasses.replace(scenario.plant, kind=plant))
    extra = {} if plant is None else {"plant.kind": plant}
    if isinstance(overrides, list):
        return load_scenario(scenario, [*overrides, *(f"{k}={v}" for k, v in extra.items())])
    return load_scenario(scenario, {**(overrides or {}), **extra})


@runtime_checkable
class _Simulated(Protocol):
    """A plant with a MuJoCo model and data (the contact plant): what camera frames are rendered from."""

    model: mujoco.MjModel
    data: mujoco.MjData


class TwinEnv(gym.Env):
    """A twin scenario as an environment whose episodes are the episode core's (`core`), one per reset."""

    # not a ClassVar: gym.Env declares an instance attribute, and `_options` gives each env its own modes and
    # rate (replacing this default, never mutating it)
    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 20}  # noqa: RUF012
    action_space: gym.spaces.Box  # both envs act with a box of twists
    _camera: Camera | None  # made on the first render (`_options` starts it at None)
    core: Episode | None = None
    episode = 0  # episodes started: a policy with memory resets when it changes
    scenario: Scenario  # what every episode runs (its seed drawn per episode)
    task: Task  # this episode's task (tracking, or a flow)

    residual = False  # the action corrects the scenario's controller (`_residual_options`)
    _base: Any = None  # residual: the scenario's controller (an MpcPolicy), acting on every observation
    _base_action: np.ndarray | None = None  # residual: its action for the current observation
    _randomize: dict[str, tuple[float, float]] = {}  # noqa: RUF012  (replaced per env, never mutated)

    # --- the episode core, which every step goes through ---

    def episode_scenario(self, seed: int) -> Scenario:
        """The scenario of the episode seeded `seed`: the seed set and the `randomize` keys drawn from it."""
        scenario = dataclasses.replace(self.scenario, seed=seed)
        if not self._randomize:
            return scenario
        rng = np.random.default_rng([seed, RANDOMIZE_STREAM])
        return with_values(scenario, {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in self._randomize.items()})

    def _residual_options(self, residual: Any, share: Any) -> float:
        """Check `residual` and `residual_fraction`; the correction's share of the bounds when residual."""
        self.residual = flag("residual", residual)
        share = fraction("residual_fraction", share)
        if self.residual:
            from twin.envs.policies import MpcPolicy  # the policies module imports the envs

            self._base = MpcPolicy(self)
        return share

    def _act_base(self) -> None:
        """residual: the scenario's controller acts on the observation just taken (its horizons proposed)."""
        if self._base is not None and not self._done:
            self._base_action = np.asarray(self._base.act(), dtype=float)

    def _begin_episode(self, setup: Setup) -> None:
        """A new episode of `setup` on a new plant; its first observation taken."""
        self.setup = setup
        self.plant = self._plant_factory(setup)
        self.task = make_task(setup, self.plant)
        self.core = Episode(setup, self.plant, self.task)
        self.episode += 1
        self._proposed: tuple[int, list[np.ndarray]] | None = None
        self._done = False
        self._now: Observation = self.core.observe()
        self._act_base()
        if self._camera is not None:
            self._camera.close()
            self._camera = None

    @property
    def now(self) -> Observation:
        """The episode core's latest observation: what the next action answers (MpcPolicy reads it)."""
        return self._now

    @property
    def k(self) -> int:
        """The control step the next action is for."""
        return 0 if self.core is None else self.core.k

    @property
    def trace(self):  # the core's trace, as twin run writes it
        return None if self.core is None else self.core.trace

    def propose(self, horizons: Sequence[np.ndarray]) -> None:
        """The horizons (H+1, 3) per slot that the next action was planned with (a planning policy's, MpcPolicy).

        The contact plant pre-steers its rollers along them, as in `twin run`; without them it steers
        along the action held over the horizon. They apply to the next step only.
        """
        core = self.core
        if core is None:
            raise TwinError("propose() before reset()")
        shape = (core.horizon + 1, 3)
        try:
            given = [np.asarray(h, dtype=float) for h in horizons]
        except (TypeError, ValueError):
            raise TwinError(f"propose: allowed: {core.task.slots} horizons of shape {shape}, numbers") from None
        if len(given) != core.task.slots or any(h.shape != shape or not np.all(np.isfinite(h)) for h in given):
            raise TwinError(
                f"propose: {len(given)} horizon(s); allowed: one per slot ({core.task.slots}), "
                f"each {shape} finite poses (x, y, θ)"
            )
        self._proposed = (self.k, given)

    def _proposal(self) -> list[np.ndarray] | None:
        if self._proposed is not None and self._proposed[0] == self.k:
            return self._proposed[1]
        return None

    def _check_steppable(self) -> Episode:
        """The episode core, refusing a step before reset() or after the episode ended."""
        if self.core is None:
            raise TwinError("step() before reset()")
        if self._done:
            raise TwinError("step(): the episode has ended; call reset()")
        return self.core

    def _advanced(self) -> tuple[bool, bool]:
        """After the core's step: the next observation (or the closing one), and (terminated, truncated)."""
        core = self.core
        assert core is not None
        self._now = core.observe()
        terminated = not core.outcome.ok or self._task_done()
        truncated = not terminated and core.done
        self._done = terminated or truncated
        self._act_base()
        return terminated, truncated

    def _task_done(self) -> bool:
        """Whether the task ended by reaching its goal (terminated) rather than its time (truncated)."""
        return False

    def episode_metrics(self) -> dict[str, Any]:
        """The episode so far as `twin run`'s metrics.json (the controller named "policy"; no wall time)."""
        if self.core is None:
            raise TwinError("episode_metrics() before reset()")
        return self.core.metrics(wall=0.0, controller="policy")

    def _finish(self) -> dict[str, Any]:
        """The ended episode's metrics; its recording written when recording."""
        assert self.core is not None
        result = self.core.result(wall=0.0, controller="policy")
        self._save_episode(result)
        return result.metrics

    def _options(
        self,
        scenario: Scenario,
        render_mode: str | None,
        record: str | Path | None,
        plant_factory: Callable[[Setup], Plant] | None,
    ) -> None:
        """Check and keep the rendering, recording and plant options (camera frames come from MuJoCo: contact only).

        `plant_factory(setup)` builds each episode's plant instead of the scenario's kind (a plant of
        your own answering `twin.plant.Plant`; the tests drive both envs on a fake one).
        """
        if plant_factory is not None and not callable(plant_factory):
            raise TwinError(f"plant_factory = {plant_factory!r}: allowed: None or a callable setup -> Plant")
        if record is not None and not isinstance(record, (str, os.PathLike)):
            raise TwinError(f"record = {record!r}: allowed: None or a folder path")
        self._plant_factory = plant_factory or make_plant
        if render_mode not in (None, "rgb_array"):
            raise TwinError(f"render_mode = {render_mode!r}: allowed: None or 'rgb_array' (contact plant)")
        if render_mode == "rgb_array" and scenario.plant.kind not in MUJOCO_PLANTS:
            raise TwinError(
                "render_mode = 'rgb_array': camera frames need a MuJoCo plant; allowed: plant='surface' or 'contact'"
            )
        self.render_mode = render_mode
        modes = ["rgb_array"] if scenario.plant.kind in MUJOCO_PLANTS else []
        self.metadata = {**self.metadata, "render_modes": modes, "render_fps": 1.0 / scenario.controller.ts}
        self._record = None if record is None else Path(record)
        if self._record is not None:
            check_output_dir(self._record, "record")
        self._episodes = 0
        self._camera = None

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.core is None:
            return None
        plant = self.plant
        if not isinstance(plant, _Simulated):
            raise TwinError("render(): camera frames need a plant with a MuJoCo model and data (the contact plant)")
        if self._camera is None:
            from twin.plant.camera import Camera

            self._camera = Camera(plant.model, extent=float(np.max(self.setup.layout.half_extent)))
        return self._camera.render(plant.data)

    def close(self) -> None:
        if self._camera is not None:
            self._camera.close()
            self._camera = None

    def _save_episode(self, result: Any) -> None:
        """Write a finished episode's Result as `record/episode-<seed>-<pid>-<n>.rrd` (when recording)."""
        if self._record is None:
            return
        # the seed and the process name the file, so envs of one vector never write over each other
        path = self._record / f"episode-{self.setup.scenario.seed}-{os.getpid()}-{self._episodes:04d}.rrd"
        self._episodes += 1
        reason = recording_failure(result, path)  # a failure costs the recording, never the episode
        if reason is not None:
            warnings.warn(f"record: {path}: {reason}", TwinWarning, stacklevel=3)
