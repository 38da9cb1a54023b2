"""`twin/Tracking-v0`: one parcel on a scenario's reference, as a Gymnasium environment.

Each step is one control period of `twin run`: the plant's pose goes through the scenario's sensor,
the action is the commanded twist, the plant (kinematic or contact) advances by Ts. The episode
ends with the reference (truncated) or when the parcel leaves the surface or tips (terminated).

- action: the command within the scenario's bounds, (v, ω) for the unicycle model or
  (v_x, v_y, ω) for the holonomic one; a holonomic speed above v_max is scaled back to v_max;
- observation (float32, 6 + 6·Hp): the pose error in the parcel frame (e_x, e_y, e_θ), the
  parcel's measured twist (v_x, v_y, ω), the next Hp reference poses in the parcel frame
  (dx, dy, dθ each) and the reference twists over those steps (Hp = controller.horizon);
- reward: −(min(|e_xy|²/p² + e_θ²/h², cost_cap) + effort · Σ (u_i/ū_i)²) after the step, with
  (p, h) the scenario's `controller.tolerance` (3 mm and 0.03 rad when it has none); the tracking
  cost saturates at `cost_cap` (100: an error of 10 tolerances), and leaving the surface costs
  `cost_cap` for every step the episode had left, so ending an episode early never pays. The
  terms are in `info`.
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from twin.control.base import align_heading
from twin.envs.base import TwinEnv, env_scenario
from twin.errors import TwinError
from twin.loop import Result, result_metrics
from twin.models import held_rollout
from twin.outputs.trace import Trace
from twin.plant import Lookahead, make_plant
from twin.plant.base import left_surface
from twin.scenario.schema import Scenario
from twin.sensor import PoseSensor
from twin.setup import Setup, prepare
from twin.status import Outcome, RunStatus

DEFAULT_TOLERANCE = (0.003, 0.03)  # [m, rad] when the scenario states none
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
        effort: float = 1e-3,
        cost_cap: float = 100.0,
        tolerance: tuple[float, float] | None = None,
    ) -> None:
        """`record`: a folder where every finished episode is written as `episode-<seed>-<pid>-<n>.rrd`.

        `tolerance` = (position m, heading rad) scales the reward (default: the scenario's
        `controller.tolerance`, else 3 mm and 0.03 rad — set it for a scenario in other units).
        """
        if not (math.isfinite(effort) and effort >= 0.0):
            raise TwinError(f"effort = {effort!r}: allowed: a number ≥ 0")
        if not (math.isfinite(cost_cap) and cost_cap > 0.0):
            raise TwinError(f"cost_cap = {cost_cap!r}: allowed: a number > 0")
        base = env_scenario("TrackingEnv", scenario, overrides, plant)
        if base.flow.on:
            raise TwinError(f"twin/Tracking-v0: scenario {base.name!r} is a parcel flow; use twin/Flow-v0")
        if len(base.parcel_list) != 1:
            raise TwinError(
                f"twin/Tracking-v0: one parcel per episode; scenario {base.name!r} has {len(base.parcel_list)}"
            )
        self._options(base, render_mode, record)
        self.scenario, self.effort, self.cost_cap = base, effort, cost_cap
        ctrl = base.controller
        self.episode = 0  # episodes started: a policy with memory resets when it changes
        first = prepare(base)
        self.model = first.model(0)  # the parcel's friction limits are the same for every seed
        # the kinematic plant has no surface of its own; it ends an episode off the grid only where the
        # reference stays on it (the paper's 20 × 10 unit path does not, and runs as `twin run` does)
        half = first.layout.half_extent
        self._surface_check = base.plant.kind == "kinematic" and bool(
            np.all(np.abs(first.references[0].states[:, :2]) <= half)
        )
        bounds = np.array(
            [ctrl.v_max, ctrl.omega_max] if self.model.nu == 2 else [ctrl.v_max, ctrl.v_max, ctrl.omega_max]
        )
        self.action_space = gym.spaces.Box(-bounds.astype(np.float32), bounds.astype(np.float32), dtype=np.float32)
        self._bounds = bounds
        self._bound_list = bounds.tolist()
        self._twist_index = list(self.model.twist_index)
        self.horizon = ctrl.horizon
        size = 6 + 6 * self.horizon
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(size,), dtype=np.float32)
        if tolerance is not None and not (len(tolerance) == 2 and all(math.isfinite(t) and t > 0 for t in tolerance)):
            raise TwinError(f"tolerance = {tolerance!r}: allowed: (position m, heading rad), both > 0")
        self._tolerance = tuple(tolerance or ctrl.tolerance or DEFAULT_TOLERANCE)
        self._setups: dict[int, Setup] = {}

    # --- Gymnasium API ---

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else int(seed)
        self.setup = self._setup_for(episode_seed)
        self.reference = self.setup.references[0]
        self.plant = make_plant(self.setup)
        self._sensor = PoseSensor(self.setup.scenario.faults, episode_seed)
        self._lookahead = self.plant if isinstance(self.plant, Lookahead) else None
        self.trace = Trace.allocate(self.reference.steps, 1, self.horizon, self.setup.scenario.controller.ts)
        self.k = 0
        self.episode += 1
        self._left: Outcome | None = None
        self._done = False
        self._measure()
        if self._camera is not None:
            self._camera.close()
            self._camera = None
        return self._observation(), {"k": 0, "seed": episode_seed}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        if self.plant is None:
            raise TwinError("step() before reset()")
        if self._done:
            raise TwinError("step(): the episode has ended; call reset()")
        u = self._command(action)
        k, ts = self.k, self.setup.scenario.controller.ts
        trace = self.trace
        trace.x[k, 0] = align_heading(self._true, self._ref_states[0, 2])
        trace.x_ref[k, 0] = self._ref_states[0]
        trace.u[k, 0] = u
        if self._lookahead is not None:  # the held command rolled out: the rollers the plant pre-steers
            predicted = held_rollout(self._true, u, ts, self.horizon)
            trace.predicted[k, 0] = predicted
            self._lookahead.expect([predicted])
        else:
            trace.predicted[k, 0] = self._true
        self.plant.step(u[None])
        if len(self.plant.log.slip) > k:
            trace.slip[k] = self.plant.log.slip[k]
        if len(self.plant.log.residual) > k:
            trace.allocation_residual[k] = self.plant.log.residual[k]
        self.k = k + 1
        self._measure()  # past the end the window holds the last pose
        terminated = not self.plant.outcome.ok or (self._surface_check and self._off_surface())
        truncated = not terminated and self.k >= self.reference.steps
        self._done = terminated or truncated
        # |e_xy|² is the same in any frame: no rotation into the parcel's for the reward
        ref, true = self._ref_states[0], self._true
        dx, dy = float(ref[0]) - float(true[0]), float(ref[1]) - float(true[1])
        dtheta = math.remainder(float(ref[2]) - float(true[2]), 2.0 * math.pi)
        pos, head = self._tolerance
        position, heading = (dx * dx + dy * dy) / pos**2, dtheta * dtheta / head**2
        scale = min(1.0, self.cost_cap / max(position + heading, 1e-300))  # the tracking cost saturates
        terms = {
            "position": -scale * position,
            "heading": -scale * heading,
            "effort": -self.effort * self._effort,
            "terminal": -self.cost_cap * (self.reference.steps - self.k) if terminated else 0.0,
        }
        info: dict[str, Any] = {"k": self.k, "reward_terms": terms, "status": str(self._outcome.status)}
        if terminated:
            info["status_detail"] = self._outcome.detail
        if self._done:
            info["episode_metrics"] = self.episode_metrics()
            trace, plant = self.trace.truncated(self.k), self.plant
            self._save_episode(
                Result(self.setup, trace, info["episode_metrics"], plant.log, plant.scene(), self._outcome)
            )
        return self._observation(), sum(terms.values()), terminated, truncated, info

    def _command(self, action: np.ndarray) -> np.ndarray:
        """The action checked, clipped into its bounds and turned into the plant's twist (3,); its effort kept.

        In plain floats: a handful of numbers, for which numpy's per-call cost is most of the work.
        """
        action = np.asarray(action, dtype=float)
        values = action.tolist() if action.shape == self.action_space.shape else None
        if values is None or not all(math.isfinite(v) for v in values):
            raise TwinError(
                f"action {action.tolist()}: allowed: {self.action_space.shape[0]} finite numbers within "
                f"±{self._bounds.tolist()}"
            )
        bounds = self._bound_list
        values = [min(max(v, -b), b) for v, b in zip(values, bounds, strict=True)]
        twist = [0.0, 0.0, 0.0]
        for i, v in zip(self._twist_index, values, strict=True):
            twist[i] = v
        speed = math.hypot(twist[0], twist[1])
        if speed > bounds[0]:  # the holonomic speed bound is a disc
            twist[0], twist[1] = twist[0] * bounds[0] / speed, twist[1] * bounds[0] / speed
        inputs = [twist[i] for i in self._twist_index]
        self._effort = sum((v / b) ** 2 for v, b in zip(inputs, bounds, strict=True))
        return np.array(twist)

    # --- what the MPC policy and the metrics read ---

    def controller_inputs(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """What `twin run`'s loop hands a controller now: the measurement (6,), reference poses and twists."""
        return self._measured.copy(), self._ref_states.copy(), self._ref_twist.copy()

    def episode_metrics(self) -> dict[str, Any]:
        """The episode so far as `twin run`'s metrics.json (the controller named "policy"; no wall time)."""
        done = self.trace.truncated(self.k)
        return result_metrics(self.setup, done, self.plant, self._outcome, 0.0, controller="policy")

    # --- internals ---

    @property
    def _outcome(self) -> Outcome:
        return self._left if self._left is not None else self.plant.outcome

    def _off_surface(self) -> bool:
        """The kinematic plant has no surface of its own: the episode ends where the contact plant's would.

        Reads the pose `_measure` took after the step.
        """
        if self._left is None:
            pose, (hx, hy) = self._true, self.setup.layout.half_extent
            if abs(float(pose[0])) > hx or abs(float(pose[1])) > hy:  # the plain test first: it runs every step
                self._left = Outcome(RunStatus.PLANT_FAULT, left_surface(0, pose, self.setup.layout.half_extent))
        return self._left is not None

    def _setup_for(self, seed: int) -> Setup:
        """The prepared scenario with this episode's seed (noise, faults), built once per seed."""
        if seed not in self._setups:
            if len(self._setups) > 64:
                self._setups.clear()
            self._setups[seed] = prepare(dataclasses.replace(self.scenario, seed=seed))
        return self._setups[seed]

    def _measure(self) -> None:
        """The plant's state and its measurement at step k, and the reference window from k."""
        poses = self.plant.observe()
        self._true = poses[0]
        self._measured = self._sensor.measure(poses, self.plant.twists())[0]
        self._ref_states, self._ref_twist = self.reference.window(self.k, self.horizon)

    def _observation(self) -> np.ndarray:
        """Pose error, twist, the window's poses seen from the parcel and its twists (see the module's doc).

        Each reference pose is (R(θ)ᵀ(p_ref − p), θ_ref − θ wrapped); in plain floats, as a few dozen
        numbers cost less that way than through numpy's per-call overhead.
        """
        x, y, theta, *twist = self._measured.tolist()
        c, s = math.cos(theta), math.sin(theta)
        seen = []
        for rx, ry, rtheta in self._ref_states.tolist():
            dx, dy = rx - x, ry - y
            seen.append((c * dx + s * dy, c * dy - s * dx, math.remainder(rtheta - theta, 2.0 * math.pi)))
        flat = [*seen[0], *twist[:3]]
        for row in seen[1:]:
            flat.extend(row)
        flat.extend(self._ref_twist.ravel().tolist())
        return np.array(flat, dtype=np.float32)
