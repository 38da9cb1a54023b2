"""Issue 23's measurements: the same scenarios on the kinematic, surface and contact plants, in one process.

Every comparison runs its plants interleaved in this one process (these machines differ about 2×
from one to the next; only ratios within one run mean anything), timings as the median of
`--reps` runs. Prints one JSON document: per scenario and plant the figures of the fidelity
ladder (docs/performance.md), the speed ratios against the contact plant, and the surface plant's
physics cost per step on 20 × 20, 80 × 80 and 400 × 100 grids.

    python scripts/fidelity_ladder.py --reps 3 > ladder.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
import warnings

CHUNK = 50  # env steps a plant runs before the next plant's turn (env_rate)
PLANTS = ("kinematic", "surface", "contact")
KEYS = ("status", "rms_pos", "max_pos", "slip_rms", "slip_max", "tilt_max_deg", "delivered", "collisions")
KEYS += ("gap_error_rms", "physics_us_per_step")
SCENARIOS = ("conveyor", "start_from_rest", "singulate", "sort", "conveyor_hex", "singulate_hex")


def ladder(reps: int, scenarios: tuple[str, ...]) -> dict:
    """Each scenario on each plant, `reps` times interleaved: its figures, the median RTF."""
    from twin import load_scenario, run

    out: dict = {}
    for name in scenarios:
        runs: dict[str, list[dict]] = {p: [] for p in PLANTS}
        for _ in range(reps):
            for plant in PLANTS:
                over = {"plant.kind": plant}
                if plant == "kinematic":
                    over |= {"plant.noise_variance": 0.0, "plant.dynamics": "friction"}
                runs[plant].append(run(load_scenario(name, over)).metrics)
        out[name] = {}
        for plant, ms in runs.items():
            row = {k: ms[0].get(k) for k in KEYS if k in ms[0]}
            row["rtf"] = statistics.median(m["rtf"] for m in ms)
            out[name][plant] = row
        out[name]["rtf_surface_over_contact"] = out[name]["surface"]["rtf"] / out[name]["contact"]["rtf"]
    return out


def env_rate(env_id: str, scenario: str, overrides: dict, steps: int, reps: int, policy: str) -> dict:
    """Steps per second of `env_id` on each plant (median of `reps`), the policy's time included.

    `policy` "mpc": the scenario's own controller through the env (`MpcPolicy`: the parcels move as
    in `twin run`); "random": the same seeded random actions on every plant. The plants' envs run side
    by side in turns of CHUNK steps, so a drift of the machine's speed (it swings by ±10 % over
    minutes here) falls on all three alike instead of on whichever ran during it.
    """
    import gymnasium

    from twin.envs import MpcPolicy

    rates: dict[str, list[float]] = {p: [] for p in PLANTS}
    for _ in range(reps):
        envs, acts, obs, count, wall = {}, {}, {}, dict.fromkeys(PLANTS, 0), dict.fromkeys(PLANTS, 0.0)
        for plant in PLANTS:
            env = envs[plant] = gymnasium.make(env_id, scenario=scenario, plant=plant, overrides=dict(overrides))
            obs[plant], _ = env.reset(seed=0)
            env.action_space.seed(0)
            space = env.action_space
            acts[plant] = MpcPolicy(env) if policy == "mpc" else (lambda _, space=space: space.sample())
        while min(count.values()) < steps:
            for plant, env in envs.items():
                start = time.perf_counter()
                for _ in range(CHUNK):
                    obs[plant], _, term, trunc, _ = env.step(acts[plant](obs[plant]))
                    count[plant] += 1
                    if term or trunc:
                        obs[plant], _ = env.reset(seed=count[plant])
                wall[plant] += time.perf_counter() - start
        for plant, env in envs.items():
            rates[plant].append(count[plant] / wall[plant])
            env.close()
    out = {p: statistics.median(r) for p, r in rates.items()}
    out["surface_over_contact"] = out["surface"] / out["contact"]
    return out


def grid_cost(steps: int = 25) -> dict:
    """The surface plant's µs per physics step on 20 × 20, 80 × 80, 400 × 100 (pool), in turns, the best of 3."""
    from twin import load_scenario, prepare
    from twin.bench.scale import physics_us_per_step
    from twin.plant.surface import SurfacePlant

    grids = {"20x20": (20, 20), "80x80": (80, 80), "400x100": (100, 400)}
    plants = {}
    for name, (rows, cols) in grids.items():
        setup = prepare(
            load_scenario("conveyor", {"plant.kind": "surface", "conveyor.rows": rows, "conveyor.cols": cols})
        )
        plants[name] = SurfacePlant(setup)
    us = physics_us_per_step(plants, steps)
    return {"us_per_physics_step": us, "ratio_to_20x20": {n: v / us["20x20"] for n, v in us.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--scenarios", nargs="*", default=list(SCENARIOS))
    parser.add_argument("--env-steps", type=int, default=300)
    parser.add_argument("--policy", choices=("mpc", "random"), default="mpc", help="what acts in the envs")
    parser.add_argument("--sections", nargs="*", default=["grid", "envs", "ladder"], choices=["grid", "envs", "ladder"])
    args = parser.parse_args()
    if args.env_steps < 1 or args.reps < 1:
        parser.error("--env-steps and --reps: allowed: 1 or more")
    warnings.simplefilter("ignore")
    result: dict = {}
    if "grid" in args.sections:
        result["grid_cost"] = grid_cost()
    if "envs" in args.sections:
        short = {"reference.points": 60, "reference.laps": 0.15}
        rate = (args.env_steps, args.reps, args.policy)
        result["tracking_v0_steps_per_s"] = env_rate("twin/Tracking-v0", "conveyor", short, *rate)
        result["flow_v0_steps_per_s"] = env_rate("twin/Flow-v0", "singulate", {"flow.duration": 20.0}, *rate)
    if "ladder" in args.sections:
        result["ladder"] = ladder(args.reps, tuple(args.scenarios))
    json.dump(result, sys.stdout, indent=1, default=float)
    print()


if __name__ == "__main__":
    main()
