"""`twin/Tracking-v0`: one parcel on a scenario's reference, as a Gymnasium environment.

Each step is one control period of `twin run`, through the same episode core: the plant's pose goes
through the scenario's sensor, the action is the commanded twist, the plant (kinematic or contact)
advances by Ts. The episode ends with the reference (truncated) or when the parcel leaves the
surface or tips (terminated; on the kinematic plant where the reference stays on the grid, as in
`twin run`).

- action: the command within the scenario's bounds, (v, ω) for the unicycle model or
  (v_x, v_y, ω) for the holonomic one; a holonomic speed above v_max is scaled back to v_max;
- observation (float32, 6 + 6·Hp): the pose error in the parcel frame (e_x, e_y, e_θ), the
  parcel's measured twist (v_x, v_y, ω) (pose and twist estimated with controller.estimator = "kalman"),
  the next Hp reference poses in the parcel frame
  (dx, dy, dθ each) and the reference twists over those steps (Hp = controller.horizon);
- reward: −(min(|e_xy|²/p² + e_θ²/h², cost_cap) + effort · Σ (u_i/ū_i)²) after the step, with
  (p, h) the scenario's `controller.tolerance` (3 mm and 0.03 rad when it has none); the tracking
  cost saturates at `cost_cap` (100: an error of 10 tolerances), and leaving the surface costs
  `cost_cap` for every step the episode had left, so ending an episode early never pays. The
  terms are in `info`, each multiplied by `reward_scale`.

For a learner (all off by default, so the MPC through the env still reproduces `twin run`):

- `normalize`: the action in [−1, 1] per input (±1 the bounds), and the observation divided by
  fixed physical scales — distances by v_max·Ts and angles by ω_max·Ts (how far one control step at
  full speed goes), twists by the bounds — so its entries are of order one;
- `start = "random"`: the episode begins at a sample of the reference drawn from its seed (a closed
  reference only, such as a whole lap of the figure-eight: the loop then runs once from there);
- `randomize` = {scenario key: (low, high)}: each episode's values drawn uniformly from its seed
  (e.g. the parcel's mass and friction), while the scenario's controller keeps the scenario's;
- `residual`: the action is a correction, at most `residual_fraction` (0.2) of the bounds, added to
  the scenario's own controller's command (which the observation gains at its end, scaled by the
  bounds when normalised); the zero action is that controller exactly.
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from twin.envs.base import TwinEnv, env_scenario, flag, numeric_action, positive, randomize_ranges, weight
from twin.episode import Command
from twin.errors import TwinError
from twin.planar import wrap_scalar
from twin.plant import Plant
from twin.reference import from_phase, is_closed
from twin.scenario.schema import Scenario
from twin.setup import Setup, prepare

DEFAULT_TOLERANCE = (0.003, 0.03)  # [m, rad] when the scenario states none
STARTS = ("beginning", "random")  # where an episode begins along the reference
PHASE_STREAM = 27  # the start phase's own stream of the episode seed
if not os.environ.get("DISPLAY") and "mujoco" not in sys.modules:
    os.environ.setdefault("MUJOCO_GL", "egl")  # headless training machines render through EGL (as `--render`)


class TrackingEnv(TwinEnv):
    """One parcel of `scenario` tracking its reference; `plant` overrides the scenario's plant kind."""

    cost_cap: float

    def __init__(
        self,
        scenario: str | Scenario = "conveyor",
        overrides: dict[str, Any] | list[str] | None = None,
        plant: str | None = None,
        render_mode: str | None = None,
        record: str | Path | None = None,
        plant_factory: Callable[[Setup], Plant] | None = None,
        effort: float = 1e-3,
        cost_cap: float = 100.0,
        tolerance: tuple[float, float] | None = None,
        reward_scale: float = 1.0,
        normalize: bool = False,
        start: str = "beginning",
        randomize: dict[str, tuple[float, float]] | None = None,
        residual: bool = False,
        residual_fraction: float = 0.2,
    ) -> None:
        """`record`: a folder where every finished episode is written as `episode-<seed>-<pid>-<n>.rrd`.

        `tolerance` = (position m, heading rad) scales the reward (default: the scenario's
        `controller.tolerance`, else 3 mm and 0.03 rad — set it for a scenario in other units);
        `reward_scale` multiplies every reward term. What a learner needs (the module's doc):
        `normalize`, `start = "random"`, `randomize`, `residual` with `residual_fraction`.
        """
        effort, cost_cap = weight("effort", effort), positive("cost_cap", cost_cap)
        self.reward_scale, self.normalize = positive("reward_scale", reward_scale), flag("normalize", normalize)
        if start not in STARTS:
            raise TwinError(f"start = {start!r}: allowed: {' or '.join(map(repr, STARTS))}")
        self.start = start
        base = env_scenario("TrackingEnv", scenario, overrides, plant)
        if base.flow.on:
            raise TwinError(f"twin/Tracking-v0: scenario {base.name!r} is a parcel flow; use twin/Flow-v0")
        if len(base.parcel_list) != 1:
            raise TwinError(
                f"twin/Tracking-v0: one parcel per episode; scenario {base.name!r} has {len(base.parcel_list)}"
            )
        self._options(base, render_mode, record, plant_factory)
        self.scenario, self.effort, self.cost_cap = base, effort, cost_cap
        ctrl = base.controller
        first = prepare(base)
        if start == "random" and not is_closed(first.references[0]):
            raise TwinError(
                f"start = 'random': scenario {base.name!r}'s reference does not end where it begins; "
                "allowed: a closed reference (a whole lap: reference.laps a whole number), or start = 'beginning'"
            )
        self.parcel_model = first.parcel_model(0)  # the parcel's friction limits are the same for every seed
        self._randomize = randomize_ranges(randomize, base)  # drawn per episode (the model above is the MPC's)
        bounds = np.array(
            [ctrl.v_max, ctrl.omega_max] if self.parcel_model.nu == 2 else [ctrl.v_max, ctrl.v_max, ctrl.omega_max]
        )
        share = self._residual_options(residual, residual_fraction)
        self._correction = share * bounds if self.residual else bounds  # what the action spans, physically
        high = np.ones_like(bounds) if self.normalize else self._correction
        self.action_space = gym.spaces.Box(-high.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        self._bound_list = bounds.tolist()
        self._twist_index = list(self.parcel_model.twist_index)
        self.horizon = ctrl.horizon
        size = 6 + 6 * self.horizon + (len(bounds) if self.residual else 0)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(size,), dtype=np.float32)
        self._obs_scale = self._observation_scale(bounds) if self.normalize else None
        if tolerance is not None and not (
            isinstance(tolerance, (tuple, list))
            and len(tolerance) == 2
            and all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in tolerance)
            and all(math.isfinite(t) and t > 0 for t in tolerance)
        ):
            raise TwinError(f"tolerance = {tolerance!r}: allowed: (position m, heading rad), both > 0")
        self._tolerance = tuple(tolerance or ctrl.tolerance or DEFAULT_TOLERANCE)
        self._setups: dict[int, Setup] = {}
        self._phases: dict[int, int] = {}  # start = "random": the sample each seed's episode begins at

    # --- Gymnasium API ---

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else int(seed)
        setup = self._setup_for(episode_seed)
        self._begin_episode(setup)
        self.reference = setup.references[0]
        info = {"k": 0, "seed": episode_seed, "phase": self._phases.get(episode_seed, 0)}
        return self._observation(), info

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        core = self._check_steppable()
        u = self._command(action)
        core.advance(Command(u[None], self._proposal()))
        terminated, truncated = self._advanced()
        # |e_xy|² is the same in any frame: no rotation into the parcel's for the reward
        obs = self._now
        ref, true = obs.windows[0][0][0], obs.true[0]
        dx, dy = float(ref[0]) - float(true[0]), float(ref[1]) - float(true[1])
        dtheta = wrap_scalar(float(ref[2]) - float(true[2]))
        pos, head = self._tolerance
        position, heading = (dx * dx + dy * dy) / pos**2, dtheta * dtheta / head**2
        scale = min(1.0, self.cost_cap / max(position + heading, 1e-300))  # the tracking cost saturates
        scale, gain = scale * self.reward_scale, self.reward_scale
        terms = {
            "position": -scale * position,
            "heading": -scale * heading,
            "effort": -gain * self.effort * self._effort,
            "terminal": -gain * self.cost_cap * (self.reference.steps - self.k) if terminated else 0.0,
        }
        outcome = core.outcome
        info: dict[str, Any] = {"k": self.k, "reward_terms": terms, "status": str(outcome.status)}
        if terminated:
            info["status_detail"] = outcome.detail
        if terminated or truncated:
            info["episode_metrics"] = self._finish()
        return self._observation(), sum(terms.values()), terminated, truncated, info

    def _command(self, action: np.ndarray) -> np.ndarray:
        """The action checked and turned into the plant's twist (3,); its effort kept for the reward."""
        raw = numeric_action(action, self.action_space.shape)
        if raw.shape != self.action_space.shape:
            raise TwinError(f"action {raw.tolist()}: allowed: {len(self._bound_list)} finite numbers")
        if self.normalize:  # ±1 → ± what the action spans
            raw = np.clip(raw, -1.0, 1.0) * self._correction
        if self._base_action is not None:  # residual: a bounded correction of the controller's command
            raw = self._base_action + np.clip(raw, -self._correction, self._correction)
        twist, self._effort = bounded_twist(raw.tolist(), self._bound_list, self._twist_index)
        return np.array(twist)

    # --- internals ---

    def _setup_for(self, seed: int) -> Setup:
        """The prepared scenario with this episode's seed (noise, faults), built once per seed."""
        if seed not in self._setups:
            if len(self._setups) > 64:
                self._setups.clear()
                self._phases.clear()
            setup = prepare(self.episode_scenario(seed))
            if self.start == "random":  # the loop begun at a sample drawn from the seed
                ref = setup.references[0]
                phase = int(np.random.default_rng([seed, PHASE_STREAM]).integers(ref.steps - 1))
                setup = dataclasses.replace(setup, references=(from_phase(ref, phase),))
                self._phases[seed] = phase
            self._setups[seed] = setup
        return self._setups[seed]

    def _observation_scale(self, bounds: np.ndarray) -> np.ndarray:
        """normalize: the observation's divisors, in units of one control step at full speed (see the module's doc)."""
        ctrl = self.scenario.controller
        reach, turn = ctrl.v_max * ctrl.ts, ctrl.omega_max * ctrl.ts  # [m], [rad] in one step at the bounds
        pose = [reach, reach, turn]
        twist = [ctrl.v_max, ctrl.v_max, ctrl.omega_max]
        scale = [*pose, *twist, *pose * self.horizon, *twist * self.horizon]
        if self.residual:
            scale += bounds.tolist()
        return 1.0 / np.array(scale)

    def _observation(self) -> np.ndarray:
        """Pose error, twist, the window's poses seen from the parcel and its twists (see the module's doc).

        Each reference pose is (R(θ)ᵀ(p_ref − p), θ_ref − θ wrapped): `twin.planar.to_body` written out in
        plain floats, as a few dozen numbers cost less that way than through numpy's per-call overhead.
        """
        obs = self._now
        states, ref_twist = obs.windows[0]
        x, y, theta, *twist = obs.state[0].tolist()  # the estimate with controller.estimator
        c, s = math.cos(theta), math.sin(theta)
        seen = []
        for rx, ry, rtheta in states.tolist():
            dx, dy = rx - x, ry - y
            seen.append((c * dx + s * dy, c * dy - s * dx, wrap_scalar(rtheta - theta)))
        flat = [*seen[0], *twist[:3]]
        for row in seen[1:]:
            flat.extend(row)
        flat.extend(ref_twist.ravel().tolist())
        if self._base_action is not None:
            flat.extend(self._base_action.tolist())
        if self._obs_scale is not None:
            return (np.array(flat) * self._obs_scale).astype(np.float32)
        return np.array(flat, dtype=np.float32)


def bounded_twist(values: list[float], bounds: list[float], twist_index: list[int]) -> tuple[list[float], float]:
    """The action `values` clipped into ±`bounds`, as a twist (3,) (the speed bound a disc), and its effort Σ (u/ū)².

    In plain floats: a handful of numbers, for which numpy's per-call cost is most of the work.
    """
    if not all(math.isfinite(v) for v in values):
        raise TwinError(f"action {values}: allowed: {len(bounds)} finite numbers within ±{bounds}")
    values = [min(max(v, -b), b) for v, b in zip(values, bounds, strict=True)]
    twist = [0.0, 0.0, 0.0]
    for i, v in zip(twist_index, values, strict=True):
        twist[i] = v
    speed = math.hypot(twist[0], twist[1])
    if speed > bounds[0]:  # the holonomic speed bound is a disc
        twist[0], twist[1] = twist[0] * bounds[0] / speed, twist[1] * bounds[0] / speed
    inputs = [twist[i] for i in twist_index]
    return twist, sum((v / b) ** 2 for v, b in zip(inputs, bounds, strict=True))
