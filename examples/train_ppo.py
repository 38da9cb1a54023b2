"""Train PPO to track on `twin/Tracking-v0` (`conveyor`, kinematic plant), then score it beside the MPC.

    pip install torch --index-url https://download.pytorch.org/whl/cpu && pip install -e ".[rl]"
    python examples/train_ppo.py --steps 1000000 --out runs/ppo-tracking

What makes it learn (each an option of the environment, see docs/gymnasium.md): actions and
observations normalised (`normalize`), a reward of order one per step whose quadratic reaches its cap
only at 10 cm (`tolerance`, `reward_scale`), and episodes begun anywhere along the figure-eight
(`start = "random"`). Writes `OUT/model.zip`, `OUT/curve.json`, `OUT/curve.png` and `OUT/table.md`:
the trained policy and the MPC through `twin evaluate` on held-out seeds (start phases no training
episode was seeded with).
"""

from __future__ import annotations

from pathlib import Path

from learning import example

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
TARGET_MM = 10.0


def main(argv: list[str] | None = None) -> None:
    example(
        argv,
        doc=__doc__ or "",
        env=ENV,
        baseline=ENV,
        ppo=PPO,
        steps=1_000_000,
        out=Path("runs/ppo-tracking"),
        label="PPO",
        target=lambda mpc_mm: TARGET_MM,
    )


if __name__ == "__main__":
    main()
