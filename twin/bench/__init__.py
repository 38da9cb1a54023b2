"""`twin bench`: controller and twin speed, side by side with peer tools, as a table and JSON.

Speed is measured here and never asserted in tests. Each section states what it times:
- controller step: the whole controller call in the closed loop of `paper` (noise-free), with
  the solver's own time beside it, for ours and for the peers on the same OCP;
- scale: per grid (20 × 20, 80 × 80, 400 × 100) and roller mode (pool, all): model build, cached
  build, µs per MuJoCo step with one parcel moving, end-to-end real-time factor; the targets;
- step profile: where one pooled control step of the default scenario goes, stage by stage;
- end to end: the default scenario with MPC, IK, PIDs, physics and recording;
- accuracy: tracking RMS at the chosen timestep against a 4× finer one.
"""

from __future__ import annotations

import importlib.metadata
import json
import platform
from pathlib import Path
from typing import Any

from rich.console import Console

from twin.bench.controllers import bench_controllers, bench_models, bench_separation
from twin.bench.scale import bench_accuracy, bench_end_to_end, bench_scale, bench_step_profile
from twin.bench.tables import tables
from twin.outputs.files import write_json

__all__ = ["machine", "main"]


def machine() -> dict[str, str]:
    import os

    import mujoco
    import piqp

    cpu = (
        next(
            (
                line.split(":", 1)[1].strip()
                for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")
            ),
            platform.processor(),
        )
        if Path("/proc/cpuinfo").exists()
        else ""
    )
    return {
        "cpu": cpu,
        "cores": str(os.cpu_count()),
        "python": platform.python_version(),
        "mujoco": mujoco.__version__,
        "casadi": importlib.metadata.version("casadi"),  # casadi's stubs leave out its __version__
        "piqp": piqp.__version__,
    }


def main(out: Path = Path("bench.json")) -> dict[str, Any]:
    console = Console(width=None if Console().is_terminal else 120)
    results: dict[str, Any] = {"machine": machine()}
    for name, fn in (
        ("controllers", bench_controllers),
        ("scale", bench_scale),
        ("step_profile", bench_step_profile),
        ("end_to_end", bench_end_to_end),
        ("accuracy", bench_accuracy),
        ("models", bench_models),
        ("separation", bench_separation),
    ):
        with console.status(f"benchmark: {name}"):
            results[name] = fn()
    for table in tables(results):
        console.print(table)
    write_json(out, results)
    console.print(f"machine: {json.dumps(results['machine'])}\nwrote {out}")
    return results
