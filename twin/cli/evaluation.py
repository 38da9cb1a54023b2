"""`twin evaluate`: score a policy (the MPC, zero, or any `module:callable`) in a Gymnasium environment."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from twin.cli import codes
from twin.cli.console import console, error, info
from twin.errors import TwinError
from twin.interrupt import STOP, catching_stops
from twin.outputs.files import write_json
from twin.scenario import load_scenario
from twin.scenario.loading import DEFAULT_SCENARIO
from twin.scenario.toml import read_literal

# the per-episode columns, as (header, scale): millimetres and degrees, as the summary line
SHOWN = {
    "return": ("return", 1.0),
    "rms_pos": ("RMS pos (mm)", 1e3),
    "max_pos": ("max pos (mm)", 1e3),
    "rms_theta": ("RMS θ (deg)", 57.29577951308232),
    "steps": ("steps", 1),
}
FLOW_SHOWN = {  # Flow-v0 episodes add the flow's figures
    "delivered": ("delivered", 1),
    "arrived": ("arrived", 1),
    "collisions": ("collisions", 1),
    "gap_error_rms": ("gap error RMS (mm)", 1e3),
}
EPISODE_COLUMNS = tuple(SHOWN)


def cmd_evaluate(args: argparse.Namespace) -> int:
    """Episodes seeded seed, seed + 1, …; prints each episode and the mean return and metrics.

    A first Ctrl-C or SIGTERM stops after the episode under way: the episodes run are printed, exit 1.
    """
    import gymnasium
    from rich.table import Table

    from twin.envs import evaluate, load_policy
    from twin.envs.policies import twin_env

    if args.episodes < 1:
        raise TwinError(f"--episodes {args.episodes}: allowed: 1 or more")
    if args.env not in gymnasium.registry or not args.env.startswith("twin/"):
        names = ", ".join(name for name in gymnasium.registry if name.startswith("twin/"))
        raise TwinError(f"--env {args.env!r}: not a twin environment; allowed: {names}")
    if args.seed is not None and args.seed < 0:
        raise TwinError(f"--seed {args.seed}: out of range; allowed: integer ≥ 0")
    if args.scenario is None:  # each environment's own default
        args.scenario = "singulate" if args.env == "twin/Flow-v0" else DEFAULT_SCENARIO
    scenario = load_scenario(args.scenario, args.overrides)  # bad scenario input: refused before any work
    options = env_options(args.options)
    try:
        env = gymnasium.make(
            args.env, scenario=args.scenario, overrides=list(args.overrides), plant=args.plant, **options
        )
    except TypeError as exc:  # an option the environment does not take
        raise TwinError(f"--option: {exc}") from None
    try:
        policy = load_policy(args.policy, env)
        seed = scenario.seed if args.seed is None else args.seed
        episodes = []
        with catching_stops():  # the first Ctrl-C or SIGTERM ends the evaluation after the episode under way
            for i in range(args.episodes):
                episodes += evaluate(env, policy, 1, seed=seed + i)
                if STOP.requested:
                    break
    finally:
        env.close()
    plant = twin_env(env, "twin evaluate").scenario.plant.kind
    table = Table(title=f"{args.policy} on {args.env} ({args.scenario}, {plant} plant)")
    shown = SHOWN | (FLOW_SHOWN if all("delivered" in ep for ep in episodes) else {})
    for name in ("episode", "seed", *(label for label, _ in shown.values()), "status"):
        table.add_column(name, justify="right", overflow="fold")
    for i, ep in enumerate(episodes):
        cells = [_cell(ep[k], scale) for k, (_, scale) in shown.items()]
        table.add_row(str(i), str(ep["seed"]), *cells, str(ep["status"]))
    console.print(table)
    mean = {k: float(np.mean([ep[k] for ep in episodes])) for k in EPISODE_COLUMNS}
    info(
        f"mean return {mean['return']:.6g} over {len(episodes)} episode(s); "
        f"RMS position {1e3 * mean['rms_pos']:.3f} mm, max {1e3 * mean['max_pos']:.3f} mm, "
        f"RMS heading {np.degrees(mean['rms_theta']):.3f} deg"
    )
    if args.out is not None:
        options = {k: repr(v) for k, v in env_options(args.options).items()}
        write_json(
            args.out, {"policy": args.policy, "env": args.env, "options": options, "mean": mean, "episodes": episodes}
        )
    if len(episodes) < args.episodes:
        error(f"evaluation stopped by {STOP.signal}: {len(episodes)} of {args.episodes} episode(s) ran")
        return codes.STOPPED
    return 0


RESERVED = ("scenario", "overrides", "plant")  # set by the command's own arguments


def env_options(items: list[str]) -> dict[str, Any]:
    """`--option NAME=VALUE` items as constructor keywords (VALUE as TOML, else a string; TOML arrays as tuples)."""
    out: dict[str, Any] = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name.isidentifier():
            raise TwinError(f"--option {item!r}: expected NAME=VALUE, e.g. normalize=true")
        if name in RESERVED:
            raise TwinError(f"--option {name}: set by the command itself; use the scenario argument, --set or --plant")
        out[name] = _tuples(read_literal(text))
    return out


def _tuples(value: Any) -> Any:
    """TOML arrays as tuples (the envs' pairs, such as `tolerance` and `randomize`'s ranges), tables kept."""
    if isinstance(value, list):
        return tuple(_tuples(v) for v in value)
    if isinstance(value, dict):
        return {k: _tuples(v) for k, v in value.items()}
    return value


def _cell(value: object, scale: float) -> str:
    if value is None:
        return "—"
    return f"{value * scale:.4g}" if isinstance(value, float) else str(value)
