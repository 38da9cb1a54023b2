"""Gymnasium environments: the twin as a training and evaluation ground for learned controllers.

`import twin.envs` (or, after `pip install`, importing gymnasium, through the `gymnasium.envs`
entry point) registers `twin/Tracking-v0`:

    env = gymnasium.make("twin/Tracking-v0", scenario="conveyor", overrides={...}, plant="kinematic")
"""

from __future__ import annotations

from twin.envs.policies import MpcPolicy, evaluate, load_policy, zero_policy

__all__ = ["MpcPolicy", "evaluate", "load_policy", "register_envs", "zero_policy"]

TRACKING = "twin/Tracking-v0"


def register_envs() -> None:
    """Register the environments with Gymnasium (idempotent: the plugin hook and the import both call it)."""
    import gymnasium

    if TRACKING not in gymnasium.registry:
        gymnasium.register(id=TRACKING, entry_point="twin.envs.tracking:TrackingEnv")


register_envs()
