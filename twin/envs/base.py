"""What the twin's Gymnasium environments share: camera frames, episode recordings, their options' checks."""

from __future__ import annotations

import dataclasses
import os
import warnings
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from twin.errors import TwinError, TwinWarning
from twin.outputs import write_recording
from twin.outputs.files import check_output_dir
from twin.scenario import load_scenario
from twin.scenario.schema import Scenario


def env_scenario(
    name: str, scenario: str | Scenario, overrides: dict[str, Any] | list[str] | None, plant: str | None
) -> Scenario:
    """The scenario an environment runs: a name or file with overrides, or a Scenario; `plant` sets its kind."""
    if overrides is not None and not isinstance(overrides, (dict, list)):
        raise TwinError(f"overrides = {overrides!r}: allowed: a mapping or a list of KEY=VALUE strings")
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


class TwinEnv(gym.Env):
    """A twin scenario as an environment: `plant`, `setup` and `k` are set by the subclass's reset."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 20}

    def _options(self, scenario: Scenario, render_mode: str | None, record: str | Path | None) -> None:
        """Check and keep the rendering and recording options (camera frames come from MuJoCo: contact only)."""
        if render_mode not in (None, "rgb_array"):
            raise TwinError(f"render_mode = {render_mode!r}: allowed: None or 'rgb_array' (contact plant)")
        if render_mode == "rgb_array" and scenario.plant.kind != "contact":
            raise TwinError("render_mode = 'rgb_array': camera frames need the contact plant (plant='contact')")
        self.render_mode = render_mode
        modes = ["rgb_array"] if scenario.plant.kind == "contact" else []
        self.metadata = {**self.metadata, "render_modes": modes, "render_fps": 1.0 / scenario.controller.ts}
        self._record = None if record is None else Path(record)
        if self._record is not None:
            check_output_dir(self._record, "record")
        self._episodes = 0
        self._camera = None
        self.plant = None

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.plant is None:
            return None
        if self._camera is None:
            from twin.plant.camera import Camera

            self._camera = Camera(self.plant.model, extent=float(np.max(self.setup.layout.half_extent)))
        return self._camera.render(self.plant.data)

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
        try:
            self._record.mkdir(parents=True, exist_ok=True)
            write_recording(result, path)
        except OSError as exc:  # a full disk costs the recording, never the episode
            warnings.warn(f"record: {path}: {exc.strerror or exc}", TwinWarning, stacklevel=3)
