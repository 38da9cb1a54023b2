"""Policies scored by the same episode loop: the project's MPC, a zero command, or any `module:callable`."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from twin.control.policy import ControllerPolicy, flow_separation
from twin.envs.base import TwinEnv
from twin.envs.tracking import TrackingEnv
from twin.errors import TwinError

Policy = Callable[[np.ndarray], np.ndarray]


class MpcPolicy:
    """The scenario's own controller (LMPC, NMPC or feed-forward) acting in a twin environment.

    The controllers of `twin run` (`ControllerPolicy`: one per parcel, built as it arrives) on what
    the environment's episode core observed — the measured pose and twist and each parcel's
    reference or plan window, the information the observation carries. Their horizons are handed
    to the environment (`propose`) with the action, so the contact plant looks ahead along them as
    in `twin run`: on the same scenario and seed the episode reproduces the run (to the float32
    rounding of the actions, ~1e-8 relative).
    """

    def __init__(self, env: gym.Env) -> None:
        self.env = twin_env(env, "MpcPolicy")
        self.flow = not isinstance(self.env, TrackingEnv)
        self._policy: ControllerPolicy | None = None
        self._episode = -1

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        if self.env.residual:
            raise TwinError(
                "MpcPolicy: this env is residual (it adds the MPC's command itself); the MPC alone is the zero action"
            )
        return self.act()

    def act(self) -> np.ndarray:
        """The controller's action for the environment's current observation (`env.now`), its horizons proposed."""
        env = self.env
        if env.core is None:
            raise TwinError("MpcPolicy: the environment has not been reset")
        if env.episode != self._episode:  # a new episode: a flow's parcels are new, a tracker forgets warm starts
            if self._policy is None or self.flow:
                separation = flow_separation(env.setup)  # flow.coordination = "mpc", as in `twin run`
                self._policy = ControllerPolicy(env.scenario.controller, env.task, separation=separation)
            else:
                self._policy.reset(env.task)
            self._episode = env.episode
        assert self._policy is not None  # built above for the first episode
        command = self._policy(env.now)
        if command.predicted is not None:
            env.propose(command.predicted)
        if isinstance(env, TrackingEnv):
            return env.parcel_model.inputs(command.u[0]).astype(np.float32)
        return command.u.ravel().astype(np.float32)


def twin_env(env: gym.Env, who: str) -> TwinEnv:
    """The twin environment under any wrappers, or a one-line refusal naming `who` asked."""
    inner = env.unwrapped
    if not isinstance(inner, TwinEnv):
        raise TwinError(f"{who}: {type(inner).__name__} is not a twin/Tracking-v0 or twin/Flow-v0 env")
    return inner


def zero_policy(env: gym.Env) -> Policy:
    """Command nothing: the parcel stays where it is (the floor any learned policy must beat)."""
    shape = env.action_space.shape
    assert shape is not None, "a twin env's actions are a Box"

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
    inner = twin_env(env, "evaluate")
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        total, done, info = 0.0, False, dict[str, Any]()
        while not done:
            try:
                action = policy(obs)
            except Exception as exc:  # a user's policy: its failure is named, not a crash of the tool
                raise TwinError(f"policy: failed at step {inner.k} ({type(exc).__name__}: {exc})") from None
            obs, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            done = terminated or truncated
        metrics = inner.episode_metrics()  # also when a wrapper (TimeLimit) ended the episode
        out.append({"seed": seed + i, "return": total, "status": info.get("status"), **metrics})
    return out
