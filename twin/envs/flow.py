"""`twin/Flow-v0`: a singulation or sort section as a Gymnasium environment, one command per parcel slot.

Each step is one control period of `twin run` on a flow scenario, through the same episode core: the
flow task plans and places the arrivals and replans strays exactly as there; the action replaces
the parcels' MPCs.

- action (float32, slots × 3): each slot's parcel-frame twist (v_x, v_y, ω) within the scenario's
  bounds (a speed above v_max is scaled back to it); a parked slot's command is ignored;
- observation (float32, slots × (12 + 3 (Hp + 1))): per slot its mask (1 on the surface), measured
  pose (x, y, θ), size (l, w), measured twist (both estimated with controller.estimator = "kalman"),
  target exit (x, y, heading) and the coordinator's plan for it over the next Hp steps (x, y, θ
  each); zeros for a parked slot;
- reward: `delivered` per parcel delivered, −`gap` per metre of gap error of a singulated
  parcel (|gap − target| when it was paced, the shortfall otherwise), −`collision` per new
  collision; terms in `info`;
- terminated when every parcel has been handled (or the plant faults), truncated at the drain
  time; `info["flow_metrics"]` at the end carries `twin run`'s flow metrics;
- `randomize` and `residual` as in `twin/Tracking-v0`: with `residual`, each slot's action is a
  correction of at most `residual_fraction` of the bounds added to its MPC's command, and each slot's
  features gain that command (3) before its plan.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from twin.conveyor.outlined import outline_of, surface_layout
from twin.envs.base import TwinEnv, env_scenario, numeric_action, randomize_ranges, weight
from twin.episode import Command
from twin.errors import TwinError
from twin.flow.section import Section
from twin.flow.setup import slot_estimate
from twin.models import ParcelModel, scale_into
from twin.outputs.flow_log import gap_error as gap_error_of
from twin.plant import Plant
from twin.scenario.schema import Scenario
from twin.setup import Setup, cell_kind, prepare
from twin.tasks.flow import FlowTask

SLOT_FEATURES = 12  # mask, pose (3), size (2), twist (3), exit (3)


class FlowEnv(TwinEnv):
    """A flow scenario (`singulate` by default) driven slot by slot; `plant` overrides its plant kind."""

    def __init__(
        self,
        scenario: str | Scenario = "singulate",
        overrides: dict[str, Any] | list[str] | None = None,
        plant: str | None = None,
        render_mode: str | None = None,
        record: str | Path | None = None,
        plant_factory: Callable[[Setup], Plant] | None = None,
        delivered: float = 1.0,
        gap: float = 10.0,
        collision: float = 10.0,
        slots: int | None = None,
        randomize: dict[str, tuple[float, float]] | None = None,
        residual: bool = False,
        residual_fraction: float = 0.2,
    ) -> None:
        """`slots`: the fixed number of parcel slots (default: what the scenario's flow sizes for seed 0).

        `randomize`: scenario keys drawn per episode from its seed; `residual`: the action corrects the
        MPC's command by at most `residual_fraction` of the bounds (the module's doc).
        """
        delivered, gap, collision = weight("delivered", delivered), weight("gap", gap), weight("collision", collision)
        base = env_scenario("FlowEnv", scenario, overrides, plant)
        if not base.flow.on:
            raise TwinError(f"twin/Flow-v0: scenario {base.name!r} has no [flow] (try 'singulate' or 'sort')")
        self._options(base, render_mode, record, plant_factory)
        if slots is not None and not (isinstance(slots, int) and not isinstance(slots, bool) and 1 <= slots <= 1000):
            raise TwinError(f"slots = {slots!r}: allowed: an integer from 1 to 1000")
        # the slots are sized for the surface the kind lays out
        layout = surface_layout(cell_kind(base), base.conveyor)
        count = slots or slot_estimate(base, Section.of(base.flow, layout.half_extent, outline_of(layout)))
        # every episode has the same slots, whatever its seed draws
        self.scenario = dataclasses.replace(base, flow=dataclasses.replace(base.flow, pool=count))
        self.slots = count
        self.weights = {"delivered": delivered, "gap": gap, "collision": collision}
        ctrl = base.controller
        self.horizon, self.ts = ctrl.horizon, ctrl.ts
        self._bounds = np.array([ctrl.v_max, ctrl.v_max, ctrl.omega_max])
        self._randomize = randomize_ranges(randomize, base)
        share = self._residual_options(residual, residual_fraction)
        self._correction = np.tile(share * self._bounds if self.residual else self._bounds, count)
        bound = self._correction.astype(np.float32)
        self.action_space = gym.spaces.Box(-bound, bound, dtype=np.float32)
        size = count * (self._slot_features + 3 * (self.horizon + 1))
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(size,), dtype=np.float32)

    # --- Gymnasium API ---

    task: FlowTask

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else int(seed)
        self._begin_episode(prepare(self.episode_scenario(episode_seed)))
        self._counted = (0, 0)  # parcels delivered and collisions already rewarded
        assert self.setup.flow is not None
        return self._observation(), {"k": 0, "seed": episode_seed, "arrivals": len(self.setup.flow.arrivals)}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        core = self._check_steppable()
        action = numeric_action(action, self.action_space.shape)
        if action.shape != self.action_space.shape or not np.all(np.isfinite(action)):
            raise TwinError(f"action: allowed: {self.action_space.shape[0]} finite numbers (slots × 3)")
        if self._base_action is not None:  # residual: a bounded correction of the MPC's command
            action = self._base_action + np.clip(action, -self._correction, self._correction)
        u = np.clip(action.reshape(self.slots, 3), -self._bounds, self._bounds)
        u[:, :2] = scale_into(u[:, :2], self._bounds[0])  # the speed bound is a disc
        core.advance(Command(u, self._proposal()))
        terminated, truncated = self._advanced()
        terms = self._reward_terms()
        outcome = core.outcome
        info: dict[str, Any] = {"k": self.k, "reward_terms": terms, "status": str(outcome.status)}
        if terminated or truncated:
            info["flow_metrics"] = self._finish()
        return self._observation(), sum(terms.values()), terminated, truncated, info

    # --- what the MPC policy reads ---

    def parcel_model(self, pid: int) -> ParcelModel:
        """What parcel `pid`'s controller predicts with (the flow's own rule, as `twin run` builds it)."""
        return self.task.parcel_model(pid)

    # --- internals ---

    @property
    def _slot_features(self) -> int:
        """Features per slot before its plan: mask, pose, size, twist, exit, and the MPC's command when residual."""
        return SLOT_FEATURES + (3 if self.residual else 0)

    def _task_done(self) -> bool:
        """Every parcel handled before the drain time: the episode reached its end (terminated)."""
        return bool(self.core and self.core.finished) and self.task.all_handled()

    def _reward_terms(self) -> dict[str, float]:
        log, cfg = self.task.log, self.setup.scenario.flow
        new = log.deliveries[self._counted[0] :]
        gap_error = 0.0
        if cfg.task == "singulate":
            gap_error = sum(abs(gap_error_of(r, cfg.gap)) for r in new if not math.isnan(r.gap_to_previous))
        collisions = len(log.events) - self._counted[1]
        self._counted = (len(log.deliveries), len(log.events))
        w = self.weights
        return {
            "delivered": w["delivered"] * len(new),
            "gap": -w["gap"] * gap_error,
            "collision": -w["collision"] * collisions,
        }

    def _observation(self) -> np.ndarray:
        task, flow, now = self.task, self.setup.flow, self._now
        assert flow is not None
        per_slot = self._slot_features + 3 * (self.horizon + 1)
        obs = np.zeros((self.slots, per_slot))
        if self._base_action is not None:  # residual: every slot's MPC command (zeros for a parked slot)
            obs[:, -3:] = self._base_action.reshape(self.slots, 3)
        section = flow.section
        for i, (j, pid) in enumerate(zip(now.active.tolist(), now.ids, strict=True)):
            shape = flow.shapes[pid]
            plan = task.planner.plans[pid]
            ex = section.exits[plan.exit]
            exit_xy = section.to_world(ex.point)
            states, _ = now.windows[i]
            obs[j, 0] = 1.0
            obs[j, 1:4] = now.state[j, :3]
            assert shape.half_size is not None  # a flow's parcels are boxes
            obs[j, 4:6] = 2.0 * shape.half_size[:2]
            obs[j, 6:9] = now.state[j, 3:6]
            obs[j, 9:12] = (*exit_xy, ex.heading + section.angle)
            obs[j, SLOT_FEATURES : SLOT_FEATURES + states.size] = states.ravel()
        return obs.ravel().astype(np.float32)
