"""Controller speed: each controller step in the closed loop of `paper` beside its peer tools, and per parcel model."""

from __future__ import annotations

import contextlib
import logging
import time
import warnings
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

import numpy as np

from twin.loop import run
from twin.outputs.metrics import summary
from twin.scenario import load_scenario

if TYPE_CHECKING:
    from twin.control.policy import ControllerFactory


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


SEPARATION_TARGETS_MS = {"lmpc": 0.3, "nmpc": 1.0}  # issue 24: median step with 4 neighbours' rows
_BOX = np.array([[0.15, 0.1], [-0.15, 0.1], [-0.15, -0.1], [0.15, -0.1]])  # 0.3 × 0.2 m
_AROUND = np.array([[0.45, 0.0], [0.0, 0.28], [0.0, -0.28], [-0.42, 0.05]])  # neighbours' centres [m]


def bench_separation(steps: int = 300, seed: int = 0) -> dict[str, Any]:
    """Each MPC's step with separation rows against 0, 1, 2 and 4 standing neighbours (flow.coordination = "mpc").

    A 0.3 × 0.2 m box runs at 0.3 m/s towards its first neighbour, the others beside and behind it
    (5–8 cm away); every step starts a few mm off the reference (seeded), so the warm start does
    not make the solve trivial. Building the rows is timed apart from the step.
    """
    from twin.control.base import SeparatedController, make_controller
    from twin.control.separation import separation_rows
    from twin.models import ParcelModel

    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    for kind in ("lmpc", "nmpc"):
        cfg = load_scenario("singulate", {"controller.kind": kind}).controller
        h, ts = cfg.horizon, cfg.ts
        ref = np.column_stack([0.3 * ts * np.arange(h + 1), np.zeros(h + 1), np.zeros(h + 1)])
        twist = np.tile([0.3, 0.0, 0.0], (h, 1))
        for count in (0, 1, 2, 4):
            ctrl = make_controller(cfg, ParcelModel("holonomic"))
            assert isinstance(ctrl, SeparatedController)
            others = [(np.tile([*c, 0.0], (h, 1)), _BOX) for c in _AROUND[:count]]
            step_ms, rows_ms = [], []
            for _ in range(steps):
                x = np.array([*rng.normal(0.0, 0.003, 2), rng.normal(0.0, 0.01)])
                started = time.perf_counter()
                rows = separation_rows(ref[1:] + np.array([*x[:2], 0.0]), _BOX, others, margin=0.01)
                built = time.perf_counter()
                ctrl.step_separated(x, ref, twist, rows, weight=1e8)
                rows_ms.append(1e3 * (built - started))
                step_ms.append(1e3 * (time.perf_counter() - built))
            out[f"{kind} {count}"] = {
                "step_ms": _percentiles(np.array(step_ms[1:])),  # the first builds the separated NLP
                "rows_ms": _percentiles(np.array(rows_ms[1:])),
            }
    return out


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
