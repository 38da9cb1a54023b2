"""Gymnasium environments: the twin as a training and evaluation ground for learned controllers.

`import twin.envs` registers `twin/Tracking-v0` and `twin/Flow-v0` (Gymnasium 1.x loads no plugins
by itself; `gymnasium.make("twin.envs:twin/Tracking-v0", ...)` imports this module first):

    env = gymnasium.make("twin/Tracking-v0", scenario="conveyor", overrides={...}, plant="kinematic")
    env = gymnasium.make("twin/Flow-v0", scenario="singulate", plant="kinematic")
"""

from __future__ import annotations

from twin.envs.policies import MpcPolicy, evaluate, load_policy, zero_policy

__all__ = ["MpcPolicy", "evaluate", "load_policy", "register_envs", "zero_policy"]

TRACKING = "twin/Tracking-v0"
FLOW = "twin/Flow-v0"


def register_envs() -> None:
    """Register the environments with Gymnasium (idempotent: importing this module again does nothing)."""
    import gymnasium

    if TRACKING not in gymnasium.registry:
        gymnasium.register(id=TRACKING, entry_point="twin.envs.tracking:TrackingEnv")
    if FLOW not in gymnasium.registry:
        gymnasium.register(id=FLOW, entry_point="twin.envs.flow:FlowEnv")


register_envs()
