"""Policies scored by the same episode loop: the project's MPC, a zero command, or any `module:callable`."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from twin.control.base import make_controller
from twin.errors import TwinError

Policy = Callable[[np.ndarray], np.ndarray]


class MpcPolicy:
    """The scenario's own controller (LMPC, NMPC or feed-forward) acting in a twin environment.

    It reads what `twin run`'s loop gives a controller — the measured pose and twist and the
    reference window (Tracking-v0) or each slot's plan window (Flow-v0, one controller per parcel,
    built as it arrives), the information the observation carries — so on the same scenario it
    reproduces `twin run` (the kinematic plant exactly; on the contact plant the env's lookahead
    is the held command, not the MPC's horizon).
    """

    def __init__(self, env: gym.Env) -> None:
        self.env = env.unwrapped
        self.flow = hasattr(self.env, "slot_inputs")
        if not self.flow and not hasattr(self.env, "controller_inputs"):
            raise TwinError(f"MpcPolicy: {type(self.env).__name__} is not a twin/Tracking-v0 or twin/Flow-v0 env")
        cfg = self.env.scenario.controller
        self.controller = None if self.flow else make_controller(cfg, self.env.model)
        self._per_parcel: dict[int, Any] = {}  # Flow-v0: parcel id -> its controller
        self._episode = -1

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        if self.env.episode != self._episode:  # a new episode started: forget warm starts
            if self.controller is not None:
                self.controller.reset()
            self._per_parcel = {}
            self._episode = self.env.episode
        if self.flow:
            return self._flow_action()
        x, ref_states, ref_twist = self.env.controller_inputs()
        result = self.controller.step(x, ref_states, ref_twist)
        return self.env.model.inputs(result.u).astype(np.float32)

    def _flow_action(self) -> np.ndarray:
        env = self.env
        action = np.zeros((env.slots, 3))
        inputs = env.slot_inputs()
        for j, (pid, x, ref_states, ref_twist) in inputs.items():
            if pid not in self._per_parcel:
                self._per_parcel[pid] = make_controller(env.scenario.controller, env.parcel_model(pid))
            action[j] = self._per_parcel[pid].step(x, ref_states, ref_twist).u
        on = {pid for pid, *_ in inputs.values()}
        self._per_parcel = {pid: c for pid, c in self._per_parcel.items() if pid in on}
        return action.ravel().astype(np.float32)


def zero_policy(env: gym.Env) -> Policy:
    """Command nothing: the parcel stays where it is (the floor any learned policy must beat)."""
    shape = env.action_space.shape

    def act(observation: np.ndarray) -> np.ndarray:
        return np.zeros(shape, dtype=np.float32)

    return act


def load_policy(name: str, env: gym.Env) -> Policy:
    """`mpc`, `zero`, or `module:callable` — a callable taking the env and returning `policy(obs) -> action`."""
    if name == "mpc":
        return MpcPolicy(env)
    if name == "zero":
        return zero_policy(env)
    module, _, attribute = name.partition(":")
    if not module or not attribute:
        raise TwinError(f"policy {name!r}: allowed: mpc, zero, or module:callable")
    try:  # any exception: a module may fail at import with its own (a SyntaxError, a raise at top level)
        factory: Any = getattr(importlib.import_module(module), attribute)
    except Exception as exc:
        detail = str(exc).splitlines()[0] if str(exc) else ""
        raise TwinError(f"policy {name!r}: cannot import ({type(exc).__name__}: {detail})") from None
    if not callable(factory):
        raise TwinError(f"policy {name!r}: not callable; allowed: a callable taking the env")
    try:
        policy = factory(env)
    except Exception as exc:
        raise TwinError(f"policy {name!r}: building it failed ({type(exc).__name__}: {exc})") from None
    if not callable(policy):
        raise TwinError(f"policy {name!r}: returned {type(policy).__name__}; allowed: a callable obs -> action")

    def numeric(observation: np.ndarray) -> np.ndarray:
        """The user's action, refused unless it is numbers (a string would reach the env as a ValueError)."""
        action = policy(observation)
        if not np.issubdtype(np.asarray(action).dtype, np.number):
            raise TwinError(f"policy {name!r}: acted with {action!r}; allowed: an array of numbers")
        return action

    return numeric


def evaluate(env: gym.Env, policy: Policy, episodes: int, seed: int = 0) -> list[dict[str, Any]]:
    """Run `episodes` seeded episodes (seed, seed + 1, …): per episode the return and the tracking metrics."""
    out = []
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        total, done, info = 0.0, False, {}
        while not done:
            try:
                action = policy(obs)
            except Exception as exc:  # a user's policy: its failure is named, not a crash of the tool
                raise TwinError(f"policy: failed at step {env.unwrapped.k} ({type(exc).__name__}: {exc})") from None
            obs, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            done = terminated or truncated
        metrics = env.unwrapped.episode_metrics()  # also when a wrapper (TimeLimit) ended the episode
        out.append({"seed": seed + i, "return": total, "status": info.get("status"), **metrics})
    return out
