"""`twin bench`: controller and twin speed, side by side with peer tools, as a table and JSON.

Speed is measured here and never asserted in tests. Each section states what it times:
- controller step: the whole controller call in the closed loop of `paper` (noise-free), with
  the solver's own time beside it, for ours and for the peers on the same OCP;
- physics: µs per MuJoCo step and real-time factor with one parcel moving, per grid size, and the
  model build time (spec + compile);
- end to end: the default scenario with MPC, IK, PIDs, physics and recording;
- accuracy: tracking RMS at the chosen timestep against a 4× finer one.
"""

from __future__ import annotations

import json
import platform
import tempfile
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from twin.loop import run
from twin.outputs.files import write_json
from twin.outputs.metrics import summary
from twin.scenario import load_scenario
from twin.setup import prepare

GRIDS = (10, 20, 40, 80)


def _percentiles(samples: np.ndarray) -> dict[str, float | None]:
    return summary(samples, ("median", "p95", "p99", "max"))


def _indices(metrics: dict[str, Any]) -> list[float]:
    return [metrics[k] for k in ("norm_v", "norm_omega", "norm_ex", "norm_ey", "norm_etheta")]


def bench_controllers() -> dict[str, Any]:
    """Closed-loop step times on `paper` (noise off, so every tool faces the same states)."""
    from twin.control.peers import DoMpcNMPC, OptiNMPC

    out: dict[str, Any] = {}
    for kind in ("lmpc", "nmpc"):
        result = run(load_scenario("paper", [f"controller.kind={kind}", "plant.noise_variance=0"]))
        out[kind] = {
            "step_ms": _percentiles(result.trace.step_ms.ravel()),
            "solver_ms": _percentiles(result.trace.solver_ms.ravel()),
            "indices": _indices(result.metrics),
            "failures": result.metrics["solver_failures"],
        }
    peers = {"casadi Opti + ipopt": OptiNMPC}
    try:
        import do_mpc  # noqa: F401

        peers["do-mpc"] = DoMpcNMPC
    except ImportError:
        out["do-mpc"] = {"skipped": "not installed (pip install conveyor-twin[bench])"}
    scenario = load_scenario("paper", ["controller.kind=nmpc", "plant.noise_variance=0"])
    for name, factory in peers.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = run(scenario, controller_factory=factory)
        indices = _indices(result.metrics)
        step = _percentiles(result.trace.step_ms.ravel())
        out[name] = {
            "step_ms": step,
            "solver_ms": _percentiles(result.trace.solver_ms.ravel()),
            "indices": indices,
            "failures": result.metrics["solver_failures"],
            "ratio_ours_over_peer": out["nmpc"]["step_ms"]["median"] / step["median"],
            "same_optimum": bool(np.allclose(indices, out["nmpc"]["indices"], rtol=1e-6, atol=1e-9)),
        }
    return out


def bench_physics(steps: int = 50) -> dict[str, Any]:
    """µs per physics step with a parcel driven in a circle on the middle of each grid size."""
    from twin.conveyor.mjcf import build_spec
    from twin.plant.contact import ContactPlant

    out = {}
    for n in GRIDS:
        # the parcel follows a fixed command here; the reference only has to fit the smallest grid
        scenario = load_scenario("conveyor", [f"conveyor.rows={n}", f"conveyor.cols={n}", "reference.size=[0.1,0.1]"])
        setup = prepare(scenario)
        start = np.array([[0.0, 0.0, 0.3]])
        t0 = time.perf_counter()
        spec = build_spec(setup, start)
        t1 = time.perf_counter()
        spec.compile()
        t2 = time.perf_counter()
        plant = ContactPlant(setup, start)
        u = np.array([[0.3, 0.5]])
        for k in range(steps):
            if k == 10:  # past the start-up transient
                physics0, steps0, wall = *plant.physics_seconds(), time.perf_counter()
            plant.expect([plant.observe()[0][None]])  # no horizon: only the rollers under the parcel
            plant.step(u)
        wall = time.perf_counter() - wall
        physics, physics_steps = plant.physics_seconds()
        simulated = (steps - 10) * scenario.controller.ts
        out[f"{n}x{n}"] = {
            "rollers": n * n,
            "spec_s": t1 - t0,
            "compile_s": t2 - t1,
            "us_per_physics_step": 1e6 * (physics - physics0) / (physics_steps - steps0),
            "rtf_physics_and_ik": simulated / wall,
            "status": str(plant.outcome.status),
        }
    return out


def bench_end_to_end() -> dict[str, Any]:
    """The default scenario through the CLI's pieces: MPC + IK + PID + physics (+ recording)."""
    from twin.outputs.recorder import RerunRecorder

    scenario = load_scenario("conveyor")
    # best of three each way: the machine's noise is larger than the recording's cost
    off = min((run(scenario) for _ in range(3)), key=lambda r: r.metrics["wall_s"])
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "run.rrd"
        on = min(
            (run(scenario, recorder=RerunRecorder(path=path)) for _ in range(3)), key=lambda r: r.metrics["wall_s"]
        )
        size = path.stat().st_size
    return {
        "rtf_no_recording": off.metrics["rtf"],
        "rtf_recording": on.metrics["rtf"],
        "wall_s_no_recording": off.metrics["wall_s"],
        "wall_s_recording": on.metrics["wall_s"],
        "recording_overhead": on.metrics["wall_s"] / off.metrics["wall_s"] - 1.0,
        "rrd_mb": size / 1e6,
        "physics_us_per_step": off.metrics["physics_us_per_step"],
        "rms_pos": off.metrics["rms_pos"],
    }


def bench_accuracy() -> dict[str, Any]:
    """Tracking and real-time factor at the default dt = 2 ms and a coarse 5 ms, against dt = 0.5 ms."""
    fine = run(load_scenario("conveyor", ["conveyor.timestep=0.0005"])).metrics
    out: dict[str, Any] = {"fine_dt_s": 0.0005, "rms_pos_fine": fine["rms_pos"], "slip_rms_fine": fine["slip_rms"]}
    for dt in (0.002, 0.005):
        m = run(load_scenario("conveyor", [f"conveyor.timestep={dt}"])).metrics
        out[f"dt={dt}"] = {
            "rms_pos": m["rms_pos"],
            "slip_rms": m["slip_rms"],
            "rtf": m["rtf"],
            "relative_difference": abs(m["rms_pos"] - fine["rms_pos"]) / fine["rms_pos"],
        }
    return out


def machine() -> dict[str, str]:
    import os

    import casadi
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
        "casadi": casadi.__version__,
        "piqp": piqp.__version__,
    }


def tables(results: dict[str, Any]) -> list[Table]:
    ctrl = Table(title="controller step, closed loop on `paper` (ms)")
    for col in ("controller", "median", "p95", "p99", "max", "solver median", "ours / peer", "same optimum"):
        ctrl.add_column(col, justify="right")
    for name, row in results["controllers"].items():
        if "skipped" in row:
            ctrl.add_row(name, row["skipped"], "", "", "", "", "", "")
            continue
        s = row["step_ms"]
        ratio = f"{row['ratio_ours_over_peer']:.3f}" if "ratio_ours_over_peer" in row else ""
        same = str(row.get("same_optimum", ""))
        ctrl.add_row(
            name.upper() if name in ("lmpc", "nmpc") else name,
            f"{s['median']:.4f}",
            f"{s['p95']:.4f}",
            f"{s['p99']:.4f}",
            f"{s['max']:.3f}",
            f"{row['solver_ms']['median']:.4f}",
            ratio,
            same,
        )
    phys = Table(title="contact twin, one parcel moving")
    for col in ("grid", "rollers", "spec build (s)", "compile (s)", "µs / physics step", "RTF (physics + IK)"):
        phys.add_column(col, justify="right")
    for grid, row in results["physics"].items():
        phys.add_row(
            grid,
            str(row["rollers"]),
            f"{row['spec_s']:.2f}",
            f"{row['compile_s']:.2f}",
            f"{row['us_per_physics_step']:.0f}",
            f"{row['rtf_physics_and_ik']:.1f}",
        )
    e2e, acc = results["end_to_end"], results["accuracy"]
    other = Table(title="end to end (default scenario) and accuracy")
    other.add_column("figure")
    other.add_column("value", justify="right")
    other.add_row("real-time factor, no recording", f"{e2e['rtf_no_recording']:.1f}")
    other.add_row("real-time factor, recording", f"{e2e['rtf_recording']:.1f}")
    other.add_row("recording overhead", f"{100 * e2e['recording_overhead']:.0f} %")
    other.add_row("run.rrd size (MB)", f"{e2e['rrd_mb']:.2f}")
    other.add_row("RMS position error at dt = 0.5 ms (mm)", f"{1e3 * acc['rms_pos_fine']:.2f}")
    for dt in ("0.002", "0.005"):
        row = acc[f"dt={dt}"]
        other.add_row(
            f"dt = {1e3 * float(dt):g} ms: RMS error (mm), vs 0.5 ms, RTF",
            f"{1e3 * row['rms_pos']:.2f}, {100 * row['relative_difference']:.1f} % off, {row['rtf']:.1f}",
        )
    return [ctrl, phys, other]


def main(out: Path = Path("bench.json")) -> dict[str, Any]:
    console = Console()
    results: dict[str, Any] = {"machine": machine()}
    for name, fn in (
        ("controllers", bench_controllers),
        ("physics", bench_physics),
        ("end_to_end", bench_end_to_end),
        ("accuracy", bench_accuracy),
    ):
        with console.status(f"benchmark: {name}"):
            results[name] = fn()
    for table in tables(results):
        console.print(table)
    write_json(out, results)
    console.print(f"machine: {json.dumps(results['machine'])}\nwrote {out}")
    return results
