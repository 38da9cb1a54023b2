"""Train PPO to track on `twin/Tracking-v0` (`conveyor`, kinematic plant), then score it beside the MPC.

    pip install torch --index-url https://download.pytorch.org/whl/cpu && pip install -e ".[rl]"
    python examples/train_ppo.py --steps 1000000 --out runs/ppo-tracking

What makes it learn (each an option of the environment, see docs/gymnasium.md): actions and
observations normalised (`normalize`), a reward of order one per step whose quadratic reaches its cap
only at 10 cm (`tolerance`, `reward_scale`), and episodes begun anywhere along the figure-eight
(`start = "random"`). Writes `OUT/model.zip`, `OUT/curve.json`, `OUT/curve.png` and `OUT/table.md`:
the trained policy and the MPC through `twin evaluate` on held-out seeds.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from learning import plot_curve, table, train, twin_evaluate

ENV = {
    "id": "twin/Tracking-v0",
    "scenario": "conveyor",
    "plant": "kinematic",
    "normalize": True,
    "start": "random",
    "tolerance": (0.01, 0.1),
    "reward_scale": 0.01,
}
PPO = {"n_steps": 512, "batch_size": 256, "gamma": 0.99, "learning_rate": 3e-4, "policy_kwargs": {"log_std_init": -1.0}}
HELD_OUT = (1000, 10)  # seeds 1000 … 1009: start phases no training episode was seeded with
TARGET_MM = 10.0


def main(argv: list[str] | None = None) -> None:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--steps", type=int, default=1_000_000, help="PPO training steps (default: %(default)s)")
    args.add_argument("--out", type=Path, default=Path("runs/ppo-tracking"), help="output folder")
    args.add_argument("--check-every", type=int, default=50_000, help="steps between deterministic checks")
    args.add_argument("--episodes", type=int, default=HELD_OUT[1], help="held-out evaluation episodes")
    opts = args.parse_args(argv)
    curve = train(ENV, steps=opts.steps, out=opts.out, ppo=PPO, max_episode_steps=200, check_every=opts.check_every)
    seeds = (HELD_OUT[0], opts.episodes)
    command, learned = twin_evaluate(
        "learning:policy", ENV, seeds=seeds, out=opts.out / "ppo.json", model=opts.out / "model.zip"
    )
    _, mpc = twin_evaluate("mpc", ENV, seeds=seeds, out=opts.out / "mpc.json")
    plot_curve(
        curve,
        opts.out / "curve.png",
        title="PPO on twin/Tracking-v0 (conveyor, kinematic)",
        mpc_mm=1e3 * mpc["mean"]["rms_pos"],
        target_mm=TARGET_MM,
    )
    text = table(learned, mpc, "PPO")
    (opts.out / "table.md").write_text(f"`{' '.join(command)}`\n\n{text}")
    print(f"{opts.steps} steps in {curve['wall_s'] / 60:.1f} min\n{text}")


if __name__ == "__main__":
    main()
