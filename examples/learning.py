"""What the training examples share: PPO on a twin env, its learning curve, and the table `twin evaluate` makes.

`policy` is the `module:callable` that `twin evaluate` loads a trained model through:

    export PYTHONPATH=examples TWIN_MODEL=runs/ppo-tracking/model.zip
    twin evaluate learning:policy --plant kinematic --option normalize=true --option start='"random"'

Needs the `[rl]` extra (stable-baselines3, PyTorch); everything runs on the CPU, one thread per process.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

import twin.envs  # noqa: F401  (registers the environments)
from twin.envs import evaluate
from twin.scenario.toml import toml_literal

MODEL_VARIABLE = "TWIN_MODEL"  # where `policy` finds the model: this variable, else DEFAULT_MODEL
DEFAULT_MODEL = Path("runs/ppo-tracking/model.zip")
HERE = Path(__file__).resolve().parent


def policy(env: gymnasium.Env) -> Callable[[np.ndarray], np.ndarray]:
    """`twin evaluate learning:policy`: the saved PPO model's deterministic action for each observation."""
    import torch
    from stable_baselines3 import PPO

    torch.set_num_threads(1)
    path = Path(os.environ.get(MODEL_VARIABLE, DEFAULT_MODEL))
    if not path.is_file():
        raise FileNotFoundError(f"no model at {path} (set {MODEL_VARIABLE}, or train one first)")
    model = PPO.load(path, device="cpu")
    for name in ("observation_space", "action_space"):
        trained, given = getattr(model, name).shape, getattr(env, name).shape
        if trained != given:  # most often: the env's options are not those it was trained with
            raise ValueError(f"{path} was trained on a {name} of shape {trained}, this env's is {given}")

    def act(observation: np.ndarray) -> np.ndarray:
        return model.predict(observation, deterministic=True)[0]

    return act


def train(
    env_kwargs: dict[str, Any],
    *,
    steps: int,
    out: Path,
    ppo: dict[str, Any],
    n_envs: int = 4,
    check_every: int = 50_000,
    check_seeds: tuple[int, ...] = (500, 501),
    seed: int = 0,
) -> dict[str, Any]:
    """Train PPO on `twin/<env_kwargs["id"]>`; save `out/model.zip` and `out/curve.json`; the curve returned.

    The curve holds every training episode's RMS and, every `check_every` steps, the deterministic
    policy's RMS on `check_seeds` (neither the training seeds, drawn at random, nor the held-out
    seeds of `table`).
    """
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.env_util import make_vec_env

    torch.set_num_threads(1)  # the machine is shared: one core per training
    kwargs = {k: v for k, v in env_kwargs.items() if k != "id"}
    venv = make_vec_env(
        lambda: gymnasium.make(env_kwargs["id"], **kwargs),
        n_envs=n_envs,
        seed=seed,
    )
    check_env = gymnasium.make(env_kwargs["id"], **kwargs)
    curve: dict[str, Any] = {"episodes": [], "checks": [], "env": env_kwargs, "ppo": ppo, "steps": steps}
    model = PPO("MlpPolicy", venv, seed=seed, device="cpu", verbose=0, **ppo)

    def check() -> None:
        act = lambda obs: model.predict(obs, deterministic=True)[0]  # noqa: E731
        runs = evaluate(check_env, act, len(check_seeds), seed=check_seeds[0])
        rms = [float(r["rms_pos"]) for r in runs]
        curve["checks"].append({"step": model.num_timesteps, "rms_pos": rms, "status": [r["status"] for r in runs]})
        wall = time.perf_counter() - start
        print(f"{model.num_timesteps:>9} steps  {wall:7.0f} s  check RMS {1e3 * np.mean(rms):8.2f} mm", flush=True)

    class Curve(BaseCallback):
        """Every finished training episode's RMS, and a deterministic check every `check_every` steps."""

        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                metrics = info.get("episode_metrics")
                if metrics is not None:
                    curve["episodes"].append((self.num_timesteps, float(metrics["rms_pos"]), metrics["status"]))
            if self.num_timesteps // check_every > len(curve["checks"]) - 1:
                check()
            return True

    start = time.perf_counter()
    check()
    model.learn(total_timesteps=steps, callback=Curve())
    check()
    curve["wall_s"] = time.perf_counter() - start
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / "model.zip")
    (out / "curve.json").write_text(json.dumps(curve, indent=1) + "\n")
    return curve


def plot_curve(curve: dict[str, Any], path: Path, *, title: str, mpc_mm: float, target_mm: float | None) -> None:
    """The learning curve: training episodes' RMS, the deterministic checks, the MPC's and the target's levels."""
    import matplotlib
    import matplotlib.ticker

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.2), dpi=120)
    if curve["episodes"]:
        steps, rms, _ = zip(*curve["episodes"], strict=True)
        ax.scatter(steps, 1e3 * np.array(rms), s=4, alpha=0.25, color="tab:blue", label="training episodes")
    checks = curve["checks"]
    ax.plot(
        [c["step"] for c in checks],
        [1e3 * float(np.mean(c["rms_pos"])) for c in checks],
        "o-",
        color="tab:blue",
        label="deterministic policy (check seeds)",
    )
    ax.axhline(mpc_mm, color="tab:orange", ls="--", label=f"MPC alone, held-out seeds ({mpc_mm:.3g} mm)")
    if target_mm is not None:
        ax.axhline(target_mm, color="tab:green", ls=":", label=f"target ({target_mm:.3g} mm)")
    ax.set_yscale("log")
    millimetres = matplotlib.ticker.FuncFormatter(lambda value, _: f"{value:g}")  # 200, not 2×10²
    ax.yaxis.set_major_formatter(millimetres)
    low, high = ax.get_ylim()
    if high / low < 10.0:  # within one decade the minor ticks are the only labels
        ax.yaxis.set_minor_formatter(millimetres)
    ax.set_xlabel("training steps")
    ax.set_ylabel("RMS position error [mm]")
    ax.set_title(f"{title} — {curve['wall_s'] / 60:.1f} min on one thread")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def twin_evaluate(
    name: str, env_kwargs: dict[str, Any], *, seeds: tuple[int, int], out: Path, model: Path | None = None
) -> tuple[list[str], dict[str, Any]]:
    """Run `twin evaluate NAME` on episodes seeds[0] … seeds[0] + seeds[1] − 1; the command and its JSON."""
    command = ["twin", "evaluate", name, env_kwargs["scenario"], "--env", env_kwargs["id"], "--seed", str(seeds[0])]
    command += ["--episodes", str(seeds[1]), "--out", str(out)]
    for key, value in env_kwargs.items():
        if key == "plant":
            command += ["--plant", value]
        elif key == "overrides":
            command += [arg for k, v in value.items() for arg in ("--set", f"{k}={toml_literal(v)}")]
        elif key not in ("id", "scenario"):
            command += ["--option", f"{key}={toml_literal(value)}"]
    environ = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")])}
    if model is not None:
        environ[MODEL_VARIABLE] = str(model)
    subprocess.run([sys.executable, "-m", "twin", *command[1:]], check=True, env=environ, stdout=subprocess.DEVNULL)
    return command, json.loads(out.read_text())


def table(learned: dict[str, Any], mpc: dict[str, Any], label: str) -> str:
    """A Markdown table, one row per held-out seed: RMS of `label` and of the MPC, the change, the statuses."""
    rows = [
        f"| seed | {label} RMS (mm) | MPC RMS (mm) | change | {label} status | MPC status |",
        "|---|---|---|---|---|---|",
    ]
    for a, b in zip(learned["episodes"], mpc["episodes"], strict=True):
        change = 100.0 * (a["rms_pos"] / b["rms_pos"] - 1.0)
        rows.append(
            f"| {a['seed']} | {1e3 * a['rms_pos']:.2f} | {1e3 * b['rms_pos']:.2f} | {change:+.0f} % "
            f"| {a['status']} | {b['status']} |"
        )
    mean_a, mean_b = learned["mean"]["rms_pos"], mpc["mean"]["rms_pos"]
    rows.append(f"| mean | {1e3 * mean_a:.2f} | {1e3 * mean_b:.2f} | {100.0 * (mean_a / mean_b - 1.0):+.0f} % | | |")
    return "\n".join(rows) + "\n"


def example(
    argv: list[str] | None,
    *,
    doc: str,
    env: dict[str, Any],
    baseline: dict[str, Any],
    ppo: dict[str, Any],
    steps: int,
    out: Path,
    label: str,
    target: Callable[[float], float],
    held_out: tuple[int, int] = (1000, 10),
) -> None:
    """An example's command line: train on `env`, then `twin evaluate` the policy and `mpc` on `baseline`.

    `target(mpc_mm)` is the learning curve's target level [mm]; `held_out` the first seed and count.
    """
    args = argparse.ArgumentParser(description=doc.splitlines()[0])
    args.add_argument("--steps", type=int, default=steps, help="PPO training steps (default: %(default)s)")
    args.add_argument("--out", type=Path, default=out, help="output folder (default: %(default)s)")
    args.add_argument("--check-every", type=int, default=50_000, help="steps between deterministic checks")
    args.add_argument("--episodes", type=int, default=held_out[1], help="held-out evaluation episodes")
    opts = args.parse_args(argv)
    curve = train(env, steps=opts.steps, out=opts.out, ppo=ppo, check_every=opts.check_every)
    seeds = (held_out[0], opts.episodes)
    model = opts.out / "model.zip"
    command, learned = twin_evaluate("learning:policy", env, seeds=seeds, out=opts.out / "learned.json", model=model)
    _, mpc = twin_evaluate("mpc", baseline, seeds=seeds, out=opts.out / "mpc.json")
    mpc_mm = 1e3 * mpc["mean"]["rms_pos"]
    title = f"{label} on {env['id']} ({env['scenario']}, {env['plant']})"
    plot_curve(curve, opts.out / "curve.png", title=title, mpc_mm=mpc_mm, target_mm=target(mpc_mm))
    text = table(learned, mpc, label)
    (opts.out / "table.md").write_text(f"`{shlex.join(command)}`\n\n{text}")
    print(f"{opts.steps} steps in {curve['wall_s'] / 60:.1f} min\n{text}")
