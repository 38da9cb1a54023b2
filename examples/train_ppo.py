"""Train a small PPO policy on `twin/Tracking-v0` (kinematic plant), then score it beside the MPC.

    pip install -e ".[rl]"          # stable-baselines3 (and PyTorch)
    python examples/train_ppo.py --steps 200000

The policy sees what the environment observes (pose error, twist and the reference ahead, in the
parcel frame) and commands (v, ω); the MPC baseline is scored by the same episode loop.
"""

from __future__ import annotations

import argparse

import gymnasium

import twin.envs  # noqa: F401  (registers twin/Tracking-v0)
from twin.envs import MpcPolicy, evaluate

ENV = {"scenario": "conveyor", "plant": "kinematic"}


def make_env() -> gymnasium.Env:
    return gymnasium.make("twin/Tracking-v0", **ENV)


def main(argv: list[str] | None = None) -> None:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--steps", type=int, default=200_000, help="PPO training steps")
    args.add_argument("--episodes", type=int, default=3, help="evaluation episodes")
    opts = args.parse_args(argv)
    try:
        from stable_baselines3 import PPO
    except ImportError:
        raise SystemExit('this example needs stable-baselines3: pip install -e ".[rl]"') from None
    env = make_env()
    model = PPO("MlpPolicy", env, n_steps=2048, batch_size=256, gamma=0.98, verbose=1, seed=0)
    model.learn(total_timesteps=opts.steps)
    learned = evaluate(env, lambda obs: model.predict(obs, deterministic=True)[0], opts.episodes)
    mpc = evaluate(env, MpcPolicy(env), opts.episodes)
    for name, episodes in (("PPO", learned), ("MPC", mpc)):
        mean_return = sum(e["return"] for e in episodes) / len(episodes)
        rms = sum(e["rms_pos"] for e in episodes) / len(episodes)
        print(f"{name}: mean return {mean_return:.1f}, RMS position {1e3 * rms:.2f} mm")


if __name__ == "__main__":
    main()
