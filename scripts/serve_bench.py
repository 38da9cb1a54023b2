"""Issue 25's targets, measured from outside: `twin serve` in its own process, an asyncua client in this one.

- lockstep round trip on the kinematic plant, external control: `Step(1)` + reading one parcel's pose
  (X, Y, Theta) + writing one command (Vx, Vy, Omega), with 1 parcel (`conveyor`) and with 10 (ten small
  parcels on circles of their own; and reading and commanding all ten, a whole PLC scan); and cell-level
  control (`--control cells`): `Step(1)` + the pose + writing every cell's angle and speed (two arrays of 400);
  the median and p90 over `--steps` round trips
- realtime at 1x on the contact plant's default scenario (`conveyor`, its figure-eight stretched to
  `--seconds` at the same speed), internal control, a client sampling the parcel's pose at 10 Hz meanwhile:
  the pacing the server measured (how late each step began: p50, p99, max; overruns = steps begun more than
  a period late) and whether every step ran

Prints one JSON document; timings depend on the machine and its load (say which, beside the figures).

    python scripts/serve_bench.py --steps 1000 --seconds 60 > serve_bench.json
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

from asyncua import Client, ua

from twin.serve.address_space import NAMESPACE
from twin.serve.launch import served

TEN = """name = "ten_parcels"
[controller]
kind = "lmpc"
ts = 0.05
v_max = 1.0
omega_max = 2.0
tolerance = [0.003, 0.03]
[plant]
kind = "kinematic"
noise_variance = 0.0
"""


def ten_parcels(points: int) -> str:
    """Ten parcels, each on a circle of its own (0.2 m across) on the 2 m x 2 m grid."""
    text = TEN
    for cx in (-0.8, -0.4, 0.0, 0.4, 0.8):
        for cy in (-0.5, 0.5):
            text += (
                f'[[parcels]]\nsize = [0.12, 0.08, 0.1]\nmass = 1.0\n[parcels.reference]\nkind = "circle"\n'
                f"points = {points}\ncenter = [{cx}, {cy}]\nsize = [0.2, 0.2]\n"
            )
    return text


async def round_trips(endpoint: str, steps: int, parcels: int = 1, *, cells: bool = False) -> list[float]:
    """`steps` lockstep round trips reading and commanding the first `parcels` parcels (or every cell): [ms] each."""
    async with Client(endpoint) as client:
        idx = await client.get_namespace_index(NAMESPACE)

        def node(path: str):
            return client.get_node(ua.NodeId(path, idx))

        pose = [node(f"Parcels.{j}.{axis}") for j in range(parcels) for axis in ("X", "Y", "Theta")]
        if cells:
            command = [node("Cells.AngleCommand"), node("Cells.SpeedCommand")]
            count = await node("Cells.Count").read_value()
        else:
            command = [node(f"Commands.{j}.{axis}") for j in range(parcels) for axis in ("Vx", "Vy", "Omega")]
        conveyor, step = node("Conveyor"), node("Conveyor.Step")
        one = ua.Variant(1, ua.VariantType.UInt32)
        times = []
        for k in range(steps):
            started = time.perf_counter()
            await client.read_values(pose)
            speed = 0.1 if k % 2 else -0.1  # back and forth: the parcels stay on the surface
            if cells:
                values = [
                    ua.Variant([0.0] * count, ua.VariantType.Double),
                    ua.Variant([speed] * count, ua.VariantType.Double),
                ]
            else:
                values = [ua.Variant(v, ua.VariantType.Double) for v in (speed, 0.0, 0.0) * parcels]
            await client.write_values(command, values)
            await conveyor.call_method(step, one)
            times.append(1e3 * (time.perf_counter() - started))
        await conveyor.call_method(node("Conveyor.Shutdown"))
        return times


async def sample_until_finished(endpoint: str) -> int:
    """Read the parcel's pose at 10 Hz until the run is over (a SCADA's load); samples taken."""
    async with Client(endpoint) as client:
        idx = await client.get_namespace_index(NAMESPACE)

        def node(path: str):
            return client.get_node(ua.NodeId(path, idx))

        pose = [node(f"Parcels.0.{axis}") for axis in ("X", "Y", "Theta")]
        status, samples = node("Conveyor.Status"), 0
        while await status.read_value() == "running":
            await client.read_values(pose)
            samples += 1
            await asyncio.sleep(0.1)
        await node("Conveyor").call_method(node("Conveyor.Shutdown"))
        return samples


def summary(times: list[float]) -> dict:
    ordered = sorted(times)
    return {
        "round_trips": len(times),
        "median_ms": statistics.median(times),
        "p90_ms": ordered[int(0.9 * (len(ordered) - 1))],
        "steps_per_s": 1e3 / statistics.median(times),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000, help="lockstep round trips per case")
    parser.add_argument("--seconds", type=float, default=60.0, help="realtime run length [s] (the issue: 600)")
    parser.add_argument("--skip-realtime", action="store_true")
    opts = parser.parse_args()
    report: dict = {"machine": {"cpu": _cpu(), "cores": os.cpu_count(), "python": platform.python_version()}}
    with tempfile.TemporaryDirectory() as tmp:
        points = opts.steps + 10
        ten = Path(tmp) / "ten.toml"
        ten.write_text(ten_parcels(points))
        conveyor = ["conveyor", "--plant", "kinematic", "--set", f"reference.points={points}"]
        cases = {  # name: server arguments, parcels the client reads and commands each round trip, control
            "lockstep_1_parcel": (conveyor, 1, "external"),
            "lockstep_10_parcels": ([str(ten)], 1, "external"),
            "lockstep_10_parcels_all_read_and_commanded": ([str(ten)], 10, "external"),
            "lockstep_cells_400": (conveyor, 1, "cells"),
        }
        for name, (args, parcels, control) in cases.items():
            with served(Path(tmp) / name, *args, "--control", control) as server:
                times = asyncio.run(round_trips(server.endpoint, opts.steps, parcels, cells=control == "cells"))
                server.wait()
            report[name] = summary(times)
        if not opts.skip_realtime:
            steps = round(opts.seconds / 0.05)
            args = ["conveyor", "--set", f"reference.points={steps}", "--set", f"reference.laps={opts.seconds / 20:g}"]
            with served(Path(tmp) / "realtime", *args, "--mode", "realtime") as server:
                samples = asyncio.run(sample_until_finished(server.endpoint))
                code = server.wait()
            metrics = json.loads((Path(tmp) / "realtime" / "metrics.json").read_text())
            report["realtime_contact_1x"] = {
                "seconds": opts.seconds,
                "steps_planned": steps,
                "exit_code": code,
                "client_samples": samples,
                "rms_pos_mm": 1e3 * metrics["rms_pos"],
                **metrics["serve"],
            }
    json.dump(report, sys.stdout, indent=2)
    print()


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == "__main__":
    main()
