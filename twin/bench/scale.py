"""The contact twin at scale: model builds, µs per physics step by grid and roller mode, a step's stages, accuracy."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from twin.loop import run
from twin.scenario import load_scenario
from twin.setup import prepare

if TYPE_CHECKING:
    from twin.plant.base import Plant
    from twin.setup import Setup


def physics_us_per_step(plants: dict[str, Any], steps: int) -> dict[str, float]:
    """µs per physics step of each plant: stretches of `steps` control steps taken in turn on every plant.

    These machines drift, so the plants share the drift and the least of the stretches is the cost;
    the first stretch is the start-up and is not counted. The parcel drives a 0.3 m circle, which stays
    on the smallest grid for the whole measurement.
    """
    u = np.array([[0.3, 0.0, 1.0]])
    per_step: dict[str, list[float]] = {name: [] for name in plants}
    for stretch in range(4):
        for name, plant in plants.items():
            physics0, steps0 = plant.physics_seconds()
            for _ in range(steps):
                plant.expect([plant.observe()[0][None]])
                plant.step(u)
            physics, physics_steps = plant.physics_seconds()
            if stretch:
                per_step[name].append((physics - physics0) / (physics_steps - steps0))
    return {name: 1e6 * min(samples) for name, samples in per_step.items()}


SCALE_GRIDS = ((20, 20, ("all", "pool")), (80, 80, ("all", "pool")), (100, 400, ("pool",)))  # rows, cols, modes


TARGETS = {
    "physics_ratio_max": 1.3,  # per-step physics of 80 × 80 and 400 × 100 over 20 × 20, pool
    "rtf_default_pool_min": 25.0,
    "build_s_max": 0.5,
    "cached_build_s_max": 0.05,
    "trajectory_gap_m_max": 1e-3,
    "surface_physics_ratio_max": 1.3,  # issue 23: the surface plant's carriers, whatever the grid
}


# (label, measured key in scale.targets, its limit in TARGETS, format, sense)
TARGET_ROWS = (
    ("physics 80×80 / 20×20, pool", "physics_ratio_80x80", "physics_ratio_max", ".2f", "≤"),
    ("physics 400×100 / 20×20, pool", "physics_ratio_400x100", "physics_ratio_max", ".2f", "≤"),
    ("RTF, default scenario, pool", "rtf_default_pool", "rtf_default_pool_min", ".1f", "≥"),
    ("model build, slowest pool [s]", "build_s_max", "build_s_max", ".3f", "≤"),
    ("cached build, slowest [s]", "cached_build_s_max", "cached_build_s_max", ".4f", "≤"),
    ("pool vs all, trajectory gap [m]", "trajectory_gap_m", "trajectory_gap_m_max", ".1e", "≤"),
    ("surface plant 80×80 / 20×20", "surface_physics_ratio_80x80", "surface_physics_ratio_max", ".2f", "≤"),
    ("surface plant 400×100 / 20×20", "surface_physics_ratio_400x100", "surface_physics_ratio_max", ".2f", "≤"),
)


def bench_scale(steps: int = 25) -> dict[str, Any]:
    """Per grid and roller mode: model build (cold and cached), µs per physics step, end-to-end RTF.

    Physics: one parcel under a fixed command (v = 0.3 m/s, ω = 1 rad/s) on the middle of the
    grid, in stretches taken in turn on every grid (the first one dropped), the best of three.
    End to end: the default scenario's figure-eight on that grid, the better of two runs. Every
    pooled grid also gets a row for the surface plant (mode "surface": the parcel on its carrier).
    """
    from twin.conveyor import mjcf
    from twin.plant.contact import ContactPlant
    from twin.plant.roller_bank import pooled_slots
    from twin.plant.surface import SurfacePlant, carrier_half

    out: dict[str, Any] = {}
    plants: dict[str, Any] = {}
    for rows, cols, modes in SCALE_GRIDS:
        for mode in (*modes, "surface") if "pool" in modes else modes:
            surface = mode == "surface"
            grid = {"conveyor.rows": rows, "conveyor.cols": cols, "conveyor.rollers": "pool" if surface else mode}
            if surface:
                grid["plant.kind"] = "surface"
            setup = prepare(load_scenario("conveyor", grid))
            pool = pooled_slots(setup) if mode == "pool" else 0
            carrier = carrier_half(setup) if surface else 0.0
            mjcf._COMPILED.clear()
            t0 = time.perf_counter()
            mjcf.compiled_model(setup, pool=pool, carrier=carrier)
            t1 = time.perf_counter()
            mjcf.compiled_model(setup, pool=pool, carrier=carrier)
            t2 = time.perf_counter()
            name = f"{rows}x{cols} {mode}"
            if surface:
                plants[name] = SurfacePlant(setup, np.array([[0.0, 0.0, 0.3]]))
                size = 0  # no cell bodies: a carrier under the parcel
            else:
                plants[name] = ContactPlant(setup, np.array([[0.0, 0.0, 0.3]]))
                size = plants[name].bank.size
            e2e = max((run(setup).metrics for _ in range(2)), key=lambda m: m["rtf"])
            out[name] = {
                "rows": rows,
                "cols": cols,
                "mode": mode,
                "cells": rows * cols,
                "roller_bodies": size,
                "build_s": t1 - t0,
                "cached_build_s": t2 - t1,
                "rtf_end_to_end": e2e["rtf"],
                "status": e2e["status"],
            }
    for name, us in physics_us_per_step(plants, steps).items():
        out[name]["us_per_physics_step"] = us
    for row in out.values():  # each plant against its own 20 × 20 pool
        base = out["20x20 surface" if row["mode"] == "surface" else "20x20 pool"]["us_per_physics_step"]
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
        "surface_physics_ratio_80x80": out["80x80 surface"]["physics_ratio_to_20x20_pool"],
        "surface_physics_ratio_400x100": out["100x400 surface"]["physics_ratio_to_20x20_pool"],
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
