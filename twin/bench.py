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

import contextlib
import importlib.metadata
import json
import logging
import platform
import tempfile
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from rich.console import Console
from rich.table import Table

from twin.loop import run
from twin.outputs.files import write_json
from twin.outputs.metrics import summary
from twin.scenario import load_scenario
from twin.setup import prepare

if TYPE_CHECKING:
    from twin.control.policy import ControllerFactory
    from twin.plant.base import Plant
    from twin.setup import Setup


def _percentiles(samples: np.ndarray) -> dict[str, float | None]:
    return summary(samples, ("median", "p95", "p99", "max"))


def _indices(metrics: dict[str, Any]) -> list[float]:
    return [metrics[k] for k in ("norm_v", "norm_omega", "norm_ex", "norm_ey", "norm_etheta")]


def bench_controllers() -> dict[str, Any]:
    """Closed-loop step times on `paper` (noise off, so every tool faces the same states)."""
    from twin.control.peers import DoMpcNMPC, OptiNMPC, PlainLMPC

    out: dict[str, Any] = {}
    for kind in ("lmpc", "nmpc"):
        result = run(load_scenario("paper", [f"controller.kind={kind}", "plant.noise_variance=0"]))
        out[kind] = {
            "step_ms": _percentiles(result.trace.step_ms.ravel()),
            "solver_ms": _percentiles(result.trace.solver_ms.ravel()),
            "indices": _indices(result.metrics),
            "failures": result.metrics["solver_failures"],
        }
    peers: dict[str, ControllerFactory] = {"casadi Opti + ipopt": OptiNMPC}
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
    out["plain LMPC (numpy + qpsolvers piqp)"] = _lmpc_peer(out["lmpc"], PlainLMPC)
    return out


def _lmpc_peer(ours: dict[str, Any], factory: ControllerFactory) -> dict[str, Any]:
    """The paper's LMPC written plainly, against ours on the same closed loop (issue 20's target: ≤ 0.4×)."""
    scenario = load_scenario("paper", ["controller.kind=lmpc", "plant.noise_variance=0"])
    result = run(scenario, controller_factory=factory)
    indices, step = _indices(result.metrics), _percentiles(result.trace.step_ms.ravel())
    return {
        "step_ms": step,
        "solver_ms": _percentiles(result.trace.solver_ms.ravel()),
        "indices": indices,
        "failures": result.metrics["solver_failures"],
        "ratio_ours_over_peer": ours["step_ms"]["median"] / step["median"],
        "same_optimum": bool(np.allclose(indices, ours["indices"], rtol=1e-6, atol=1e-9)),
    }


SCALE_GRIDS = ((20, 20, ("all", "pool")), (80, 80, ("all", "pool")), (100, 400, ("pool",)))  # rows, cols, modes
TARGETS = {
    "physics_ratio_max": 1.3,  # per-step physics of 80 × 80 and 400 × 100 over 20 × 20, pool
    "rtf_default_pool_min": 25.0,
    "build_s_max": 0.5,
    "cached_build_s_max": 0.05,
    "trajectory_gap_m_max": 1e-3,
}


# (label, measured key in scale.targets, its limit in TARGETS, format, sense)
TARGET_ROWS = (
    ("physics 80×80 / 20×20, pool", "physics_ratio_80x80", "physics_ratio_max", ".2f", "≤"),
    ("physics 400×100 / 20×20, pool", "physics_ratio_400x100", "physics_ratio_max", ".2f", "≤"),
    ("RTF, default scenario, pool", "rtf_default_pool", "rtf_default_pool_min", ".1f", "≥"),
    ("model build, slowest pool [s]", "build_s_max", "build_s_max", ".3f", "≤"),
    ("cached build, slowest [s]", "cached_build_s_max", "cached_build_s_max", ".4f", "≤"),
    ("pool vs all, trajectory gap [m]", "trajectory_gap_m", "trajectory_gap_m_max", ".1e", "≤"),
)


def bench_scale(steps: int = 25) -> dict[str, Any]:
    """Per grid and roller mode: model build (cold and cached), µs per physics step, end-to-end RTF.

    Physics: one parcel under a fixed command (v = 0.3 m/s, ω = 1 rad/s) on the middle of the
    grid, in stretches taken in turn on every grid (the first one dropped), the best of three.
    End to end: the default scenario's figure-eight on that grid, the better of two runs.
    """
    from twin.conveyor import mjcf
    from twin.plant.contact import ContactPlant
    from twin.plant.roller_bank import pooled_slots

    out: dict[str, Any] = {}
    plants: dict[str, Any] = {}
    for rows, cols, modes in SCALE_GRIDS:
        for mode in modes:
            grid = {"conveyor.rows": rows, "conveyor.cols": cols, "conveyor.rollers": mode}
            setup = prepare(load_scenario("conveyor", grid))
            pool = pooled_slots(setup) if mode == "pool" else 0
            mjcf._COMPILED.clear()
            t0 = time.perf_counter()
            mjcf.compiled_model(setup, pool=pool)
            t1 = time.perf_counter()
            mjcf.compiled_model(setup, pool=pool)
            t2 = time.perf_counter()
            name = f"{rows}x{cols} {mode}"
            plants[name] = ContactPlant(setup, np.array([[0.0, 0.0, 0.3]]))
            e2e = max((run(setup).metrics for _ in range(2)), key=lambda m: m["rtf"])
            out[name] = {
                "rows": rows,
                "cols": cols,
                "mode": mode,
                "cells": rows * cols,
                "roller_bodies": plants[name].bank.size,
                "build_s": t1 - t0,
                "cached_build_s": t2 - t1,
                "rtf_end_to_end": e2e["rtf"],
                "status": e2e["status"],
            }
    # physics: stretches taken in turn on every plant (these machines drift; the minimum is the cost)
    u = np.array([[0.3, 0.0, 1.0]])  # a 0.3 m circle: it stays on the smallest grid for the whole run
    per_step: dict[str, list[float]] = {name: [] for name in plants}
    for stretch in range(4):
        for name, plant in plants.items():
            physics0, steps0 = plant.physics_seconds()
            for _ in range(steps):
                plant.expect([plant.observe()[0][None]])
                plant.step(u)
            physics, physics_steps = plant.physics_seconds()
            if stretch:  # the first stretch is the start-up
                per_step[name].append((physics - physics0) / (physics_steps - steps0))
    for name, samples in per_step.items():
        out[name]["us_per_physics_step"] = 1e6 * min(samples)
    base = out["20x20 pool"]["us_per_physics_step"]
    for row in out.values():
        row["physics_ratio_to_20x20_pool"] = row["us_per_physics_step"] / base
    full = run(load_scenario("conveyor", {"conveyor.rollers": "all"}))
    pooled = run(load_scenario("conveyor", {"conveyor.rollers": "pool"}))
    gap = np.hypot(*(full.trace.x[..., :2] - pooled.trace.x[..., :2]).transpose(2, 0, 1))
    pool_rows = [r for r in out.values() if r["mode"] == "pool"]
    out["targets"] = {
        "physics_ratio_80x80": out["80x80 pool"]["physics_ratio_to_20x20_pool"],
        "physics_ratio_400x100": out["100x400 pool"]["physics_ratio_to_20x20_pool"],
        "rtf_default_pool": out["20x20 pool"]["rtf_end_to_end"],
        "build_s_max": max(r["build_s"] for r in pool_rows),
        "cached_build_s_max": max(r["cached_build_s"] for r in out.values() if isinstance(r, dict) and "mode" in r),
        "trajectory_gap_m": float(gap.max()),
        "limits": TARGETS,
    }
    return out


def bench_step_profile() -> dict[str, Any]:
    """Where one pooled control step of the default scenario goes: each stage timed inside a whole run.

    The contact plant's stages (allocation = the IK, placement, mj_step, measurement and checks)
    are timed by wrapping them on the run's plant; the controller by the loop's own step_ms; the
    recording by a Rerun recorder's streaming calls; the rest is the loop's own bookkeeping.
    """
    from twin.outputs.recorder import RerunRecorder
    from twin.plant import make_plant
    from twin.plant.contact import ContactPlant

    spent: dict[str, float] = {}

    def timed(stage: str, fn: Any) -> Any:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            start = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                spent[stage] = spent.get(stage, 0.0) + time.perf_counter() - start

        return wrapper

    def time_calls(owner: object, name: str, stage: str) -> None:
        # an instance attribute shadowing the method (or callable attribute) `name`: monkey-patching,
        # which mypy cannot type (a method assigned on an instance), hence setattr
        setattr(owner, name, timed(stage, getattr(owner, name)))

    def instrumented(setup: Setup) -> Plant:
        plant = make_plant(setup)
        # the conveyor scenario runs the contact plant, whose stages are timed here
        assert isinstance(plant, ContactPlant), f"the step profile times a contact plant, not {type(plant).__name__}"
        time_calls(plant, "allocation", "allocation (IK)")
        time_calls(plant.bank, "place", "pool placement")
        time_calls(plant, "_measure", "measurement and checks")
        return plant

    setup = prepare(load_scenario("conveyor"))
    run(setup)  # warm: the model is compiled and cached
    with tempfile.TemporaryDirectory() as tmp:
        recorder = RerunRecorder(path=Path(tmp) / "run.rrd")
        time_calls(recorder, "update", "recording (streamed)")
        time_calls(recorder, "end", "recording (streamed)")
        result = run(setup, recorder=recorder, plant_factory=instrumented)
    steps = result.trace.steps
    physics_s = result.metrics["physics_us_per_step"] * result.metrics["physics_steps"] * 1e-6
    ms = {
        "controller (LMPC)": float(result.trace.step_ms.sum()) / steps,
        "allocation (IK)": 1e3 * spent["allocation (IK)"] / steps,
        "pool placement": 1e3 * spent["pool placement"] / steps,
        "mj_step (physics)": 1e3 * physics_s / steps,
        "measurement and checks": 1e3 * spent["measurement and checks"] / steps,
        "recording (streamed)": 1e3 * spent.get("recording (streamed)", 0.0) / steps,
    }
    total = 1e3 * result.metrics["wall_s"] / steps
    ms["loop and the rest"] = total - sum(ms.values())
    return {"ms": ms, "total_ms": total, "rtf": result.metrics["rtf"]}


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


@contextlib.contextmanager
def _quiet_log() -> Iterator[None]:
    """Solver-failure lines are counted in the metrics; the benchmark's own table is the output here."""
    logger = logging.getLogger("twin")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


MODEL_TARGETS_MS = {"lmpc": 0.060, "nmpc": 0.3}  # issue 12: controller step with holonomic/friction models
ALLOCATION_TARGET_MS = 0.100  # issue 12: QP allocation per control step and parcel


def bench_models() -> dict[str, Any]:
    """Controller steps per model and dynamics on the default path (kinematic plant), and the QP allocation's cost.

    The paper's unicycle is measured in the same run, so the ratios hold on any machine.
    """
    lane = {"plant.kind": "kinematic"}
    out: dict[str, Any] = {}
    for kind in ("lmpc", "nmpc", "feedforward"):
        for model in ("unicycle", "holonomic"):
            for dynamics in ("kinematic", "friction"):
                over = {**lane, "controller.kind": kind, "controller.model": model, "controller.dynamics": dynamics}
                with warnings.catch_warnings(), _quiet_log():
                    warnings.simplefilter("ignore")
                    m = run(load_scenario("conveyor", over)).metrics
                out[f"{kind} {model}/{dynamics}"] = {
                    "step_ms": m["step_ms"],
                    "solver_ms": m["solver_ms"],
                    "rms_pos": m["rms_pos"],
                    "failures": m["solver_failures"],
                }
    for alloc in ("rigid", "qp"):
        m = run(load_scenario("conveyor", {"conveyor.allocation": alloc})).metrics
        out[f"contact allocation {alloc}"] = {"step_ms": m["step_ms"], "rtf": m["rtf"], "rms_pos": m["rms_pos"]}
        if alloc == "qp":
            out[f"contact allocation {alloc}"]["allocation_ms"] = m["allocation_ms"]
    return out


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
    scale = results["scale"]
    phys = Table(title="contact twin at scale: one parcel, roller pool vs a body per cell")
    for col in ("grid", "rollers", "bodies", "build (s)", "cached (ms)", "µs / physics step", "× 20×20 pool", "RTF"):
        phys.add_column(col, justify="right")
    for name, row in scale.items():
        if name == "targets":
            continue
        phys.add_row(
            name,
            str(row["cells"]),
            str(row["roller_bodies"]),
            f"{row['build_s']:.2f}",
            f"{1e3 * row['cached_build_s']:.1f}",
            f"{row['us_per_physics_step']:.0f}",
            f"{row['physics_ratio_to_20x20_pool']:.2f}",
            f"{row['rtf_end_to_end']:.1f}",
        )
    t = scale["targets"]
    lim = t["limits"]
    targets = Table(title="scale targets (issue #11), measured in this run")
    for col in ("target", "measured", "limit", ""):
        targets.add_column(col, justify="right")
    for label, measured, limit, fmt, sense in TARGET_ROWS:
        value, bound = t[measured], lim[limit]
        ok = value <= bound if sense == "≤" else value >= bound
        targets.add_row(label, format(value, fmt), f"{sense} {bound}", "met" if ok else "NOT MET")
    prof = results["step_profile"]
    profile = Table(title="one pooled control step on the default scenario [ms]")
    profile.add_column("stage")
    profile.add_column("ms / step", justify="right")
    profile.add_column("share", justify="right")
    for stage, ms in prof["ms"].items():
        profile.add_row(stage, f"{ms:.3f}", f"{100 * ms / prof['total_ms']:.0f} %")
    profile.add_row("total", f"{prof['total_ms']:.3f}", f"RTF {prof['rtf']:.1f}")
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
    return [ctrl, phys, targets, profile, other, models_table(results["models"])]


def models_table(models: dict[str, Any]) -> Table:
    """The `bench_models` figures with the issue's targets."""
    per_model = Table(title="controller step by parcel model, `conveyor` on the kinematic plant (ms)")
    for col in ("controller / model", "step median", "p95", "× unicycle", "RMS pos (mm)", "fails", "target"):
        per_model.add_column(col, justify="right")
    for name, row in models.items():
        if name.startswith("contact"):
            continue
        kind = name.split()[0]
        base = models[f"{kind} unicycle/kinematic"]["step_ms"]["median"]
        median = row["step_ms"]["median"]
        limit = MODEL_TARGETS_MS.get(kind) if "unicycle/kinematic" not in name else None
        verdict = "" if limit is None else f"≤ {limit} ms: {'met' if median <= limit else 'NOT MET'}"
        per_model.add_row(
            name,
            f"{median:.4f}",
            f"{row['step_ms']['p95']:.4f}",
            f"{median / base:.2f}",
            f"{1e3 * row['rms_pos']:.2f}",
            str(row["failures"]),
            verdict,
        )
    qp = models["contact allocation qp"]
    alloc_ms = qp["allocation_ms"]["median"]
    per_model.add_row(
        "QP allocation per parcel (contact)",
        f"{alloc_ms:.4f}",
        f"{qp['allocation_ms']['p95']:.4f}",
        f"RTF {qp['rtf']:.1f} vs {models['contact allocation rigid']['rtf']:.1f} rigid",
        f"{1e3 * qp['rms_pos']:.2f}",
        "",
        f"≤ {ALLOCATION_TARGET_MS} ms: {'met' if alloc_ms <= ALLOCATION_TARGET_MS else 'NOT MET'}",
    )
    return per_model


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
    ):
        with console.status(f"benchmark: {name}"):
            results[name] = fn()
    for table in tables(results):
        console.print(table)
    write_json(out, results)
    console.print(f"machine: {json.dumps(results['machine'])}\nwrote {out}")
    return results
