"""Train a residual PPO policy that corrects the MPC on a twin its model gets wrong, then score both.

    pip install torch --index-url https://download.pytorch.org/whl/cpu && pip install -e ".[rl]"
    python examples/train_residual.py --steps 600000 --out runs/ppo-residual

The mismatch: the surface plant (MuJoCo friction), a 2-step pose delay (`faults.pose_delay`), and
each episode's parcel mass and friction drawn from 8–20 kg and μ 0.2–0.5 — outside the scenario's
5 kg and μ 1.0, while the MPC's unicycle model assumes the parcel moves as commanded, now. The
policy's action is a correction of at most `residual_fraction` (20 %) of the bounds added to the
MPC's command (`residual = True`), so the zero action is the MPC alone. Writes the same files as
`train_ppo.py`; the table sets it against the MPC alone on held-out seeds (masses, frictions, phases
no training episode drew).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from learning import plot_curve, table, train, twin_evaluate

MISMATCH = {
    "id": "twin/Tracking-v0",
    "scenario": "conveyor",
    "plant": "surface",
    "overrides": {"faults.pose_delay": 2},
    "randomize": {"parcel.mass": (8.0, 20.0), "parcel.friction": (0.2, 0.5)},
    "normalize": True,
    "start": "random",
    "tolerance": (0.03, 0.3),
    "reward_scale": 0.01,
}
ENV = {**MISMATCH, "residual": True, "residual_fraction": 0.2}
PPO = {"n_steps": 512, "batch_size": 256, "gamma": 0.99, "learning_rate": 3e-4, "policy_kwargs": {"log_std_init": -1.0}}
HELD_OUT = (1000, 10)
TARGET_CHANGE = -20.0  # [%] of the MPC's RMS


def main(argv: list[str] | None = None) -> None:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--steps", type=int, default=600_000, help="PPO training steps (default: %(default)s)")
    args.add_argument("--out", type=Path, default=Path("runs/ppo-residual"), help="output folder")
    args.add_argument("--check-every", type=int, default=50_000, help="steps between deterministic checks")
    args.add_argument("--episodes", type=int, default=HELD_OUT[1], help="held-out evaluation episodes")
    opts = args.parse_args(argv)
    curve = train(ENV, steps=opts.steps, out=opts.out, ppo=PPO, max_episode_steps=200, check_every=opts.check_every)
    seeds = (HELD_OUT[0], opts.episodes)
    model = opts.out / "model.zip"
    command, learned = twin_evaluate("learning:policy", ENV, seeds=seeds, out=opts.out / "residual.json", model=model)
    _, mpc = twin_evaluate("mpc", MISMATCH, seeds=seeds, out=opts.out / "mpc.json")
    mpc_mm = 1e3 * mpc["mean"]["rms_pos"]
    plot_curve(
        curve,
        opts.out / "curve.png",
        title="Residual PPO on the mismatched twin (surface)",
        mpc_mm=mpc_mm,
        target_mm=mpc_mm * (1.0 + TARGET_CHANGE / 100.0),
    )
    text = table(learned, mpc, "residual")
    (opts.out / "table.md").write_text(f"`{' '.join(command)}`\n\n{text}")
    print(f"{opts.steps} steps in {curve['wall_s'] / 60:.1f} min\n{text}")


if __name__ == "__main__":
    main()
