"""Train a residual PPO policy that corrects the MPC on a twin its model gets wrong, then score both.

    pip install torch --index-url https://download.pytorch.org/whl/cpu && pip install -e ".[rl]"
    python examples/train_residual.py --steps 400000 --out runs/ppo-residual

The mismatch: the surface plant (MuJoCo friction), a 2-step pose delay (`faults.pose_delay`), and
each episode's parcel mass and friction drawn from 8–20 kg and μ 0.2–0.5 — outside the scenario's
5 kg and μ 1.0, while the MPC's unicycle model assumes the parcel moves as commanded, now. The
policy's action is a correction of at most `residual_fraction` (20 %) of the bounds added to the
MPC's command (`residual = True`), so the zero action is the MPC alone. Writes the same files as
`train_ppo.py`; the table sets it against the MPC alone on held-out seeds (masses, frictions, phases
no training episode drew).
"""

from __future__ import annotations

from pathlib import Path

from learning import example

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
TARGET_CHANGE = -0.2  # of the MPC's RMS


def main(argv: list[str] | None = None) -> None:
    example(
        argv,
        doc=__doc__ or "",
        env=ENV,
        baseline=MISMATCH,  # the MPC alone on the same twin, the same draws
        ppo=PPO,
        steps=400_000,
        out=Path("runs/ppo-residual"),
        label="residual PPO",
        target=lambda mpc_mm: (1.0 + TARGET_CHANGE) * mpc_mm,
    )


if __name__ == "__main__":
    main()
