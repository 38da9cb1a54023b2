"""Run metrics: the paper's Table II indices and the figures a control engineer asks for next.

Table II reports "the 2-norm" of each signal over the run; here that is the plain Euclidean norm
over all control steps, ‖s‖₂ = sqrt(Σ_k s_k²), with e = x_ref − x and e_θ wrapped to (−π, π].
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from twin.conveyor.outline import footprint_clearance
from twin.flow.geometry import footprints_at
from twin.outputs.trace import Trace

if TYPE_CHECKING:
    from twin.plant.base import StepLog
    from twin.setup import Setup
    from twin.status import Outcome

# metrics that measure the machine rather than the run: they differ between identical reruns
TIMING_KEYS = frozenset(
    {"step_ms", "solver_ms", "wall_s", "rtf", "physics_us_per_step", "allocation_ms", "coordination_ms"}
)
_AT_BOUND = 1e-6  # relative tolerance for counting a step as saturated
SLACK_REPORTED = 1e-3  # [m] a separation slack above this counts as a step the margin was not kept


def at_bound(values: np.ndarray, bound: float | np.ndarray) -> np.ndarray:
    """Which |values| sit at their bound (within a relative 1e-6): the steps counted as saturated."""
    return np.abs(values) >= np.asarray(bound) * (1 - _AT_BOUND)


def summary(samples: Any, quantiles: tuple[str, ...] = ("median", "p95", "max")) -> dict[str, float | None]:
    """Named quantiles of `samples` (median, pNN, max, min); all 0 for no samples.

    The one percentile summary of the project: metrics.json timings, the benchmark and sweep tables.
    """
    arr = np.asarray(samples, dtype=float).reshape(-1)
    out: dict[str, float | None] = {}
    for name in quantiles:
        if arr.size == 0:
            out[name] = 0.0
        elif name == "median":
            out[name] = float(np.median(arr))
        elif name == "max":
            out[name] = float(np.max(arr))
        elif name == "min":
            out[name] = float(np.min(arr))
        else:
            out[name] = float(np.percentile(arr, float(name.removeprefix("p"))))
    return out


def tracking_metrics(trace: Trace, *, v_max: float, omega_max: float, parcel: int | None = None) -> dict[str, Any]:
    """Indices over all parcels (or one): norms, RMS/max errors, saturation shares, total variation."""
    sel = slice(None) if parcel is None else slice(parcel, parcel + 1)
    err = trace.errors[:, sel].reshape(-1, 3)
    u = trace.u[:, sel]
    v, v_y, omega = u[..., 0].reshape(-1), u[..., 1].reshape(-1), u[..., 2].reshape(-1)
    speed = np.hypot(v, v_y)
    pos = np.hypot(err[:, 0], err[:, 1])
    # total variation counts the first move from the initial input u = 0 (paper Sec. IV-A)
    du = np.abs(np.diff(u, axis=0, prepend=np.zeros_like(u[:1])))
    n = max(len(v), 1)
    return {
        "norm_v": float(np.linalg.norm(v)),
        "norm_omega": float(np.linalg.norm(omega)),
        "norm_v_y": float(np.linalg.norm(v_y)),
        "norm_ex": float(np.linalg.norm(err[:, 0])),
        "norm_ey": float(np.linalg.norm(err[:, 1])),
        "norm_etheta": float(np.linalg.norm(err[:, 2])),
        "rms_pos": float(np.sqrt(np.mean(pos**2))) if pos.size else 0.0,
        "max_pos": float(np.max(pos)) if pos.size else 0.0,
        "rms_theta": float(np.sqrt(np.mean(err[:, 2] ** 2))) if pos.size else 0.0,
        "max_abs_v": float(np.max(np.abs(v))) if v.size else 0.0,
        "max_abs_omega": float(np.max(np.abs(omega))) if v.size else 0.0,
        "max_abs_v_y": float(np.max(np.abs(v_y))) if v.size else 0.0,
        "sat_v": float(np.sum(at_bound(speed, v_max)) / n),
        "sat_omega": float(np.sum(at_bound(omega, omega_max)) / n),
        "tv_v": float(du[..., 0].sum()),
        "tv_omega": float(du[..., 2].sum()),
    }


def run_metrics(trace: Trace, *, v_max: float, omega_max: float) -> dict[str, Any]:
    """Tracking indices plus controller timing and failures; per-parcel entries when N > 1."""
    out = tracking_metrics(trace, v_max=v_max, omega_max=omega_max)
    out["steps"] = trace.steps
    out["step_ms"] = summary(trace.step_ms)
    out["solver_ms"] = summary(trace.solver_ms)
    out["solver_failures"] = int(np.sum(~trace.ok))
    if trace.n_parcels > 1:
        out["parcels"] = [
            tracking_metrics(trace, v_max=v_max, omega_max=omega_max, parcel=j) for j in range(trace.n_parcels)
        ]
    return out


def episode_metrics(
    setup: Setup,
    trace: Trace,
    log: StepLog,
    plant_facts: dict[str, Any],
    outcome: Outcome,
    wall: float,
    *,
    controller: str | None = None,
    task_metrics: dict[str, Any] | None = None,
    task_warnings: list[str] | None = None,
) -> dict[str, Any]:
    """metrics.json of an episode (`controller` names who commanded it when not the scenario's, e.g. "policy").

    A flow's tracking figures cover the parcels while they were on the surface; its flow figures follow.
    """
    s = setup.scenario
    out = {
        "scenario": s.name,
        "controller": controller or s.controller.kind,
        "model": s.controller.model,
        "dynamics": s.controller.dynamics,
        "plant": s.plant.kind,
        "plant_dynamics": s.plant.dynamics,
        "cell": s.conveyor.cell,
        "status": str(outcome.status),
        "status_detail": outcome.detail,
        "complete": outcome.ok,
        "warnings": [*setup.warnings, *(task_warnings or [])],
        **run_metrics(trace.occupied(), v_max=s.controller.v_max, omega_max=s.controller.omega_max),
        "wall_s": wall,
        "rtf": trace.steps * s.controller.ts / wall if wall > 0 else 0.0,
        **step_log_metrics(log),
        **plant_facts,
        **allocation_metrics(log),
    }
    if trace.coordination_ms is not None:  # flow.coordination = "mpc": the separation rows' cost per parcel step
        occupied = trace.occupied()
        assert occupied.coordination_ms is not None
        out["coordination_ms"] = summary(occupied.coordination_ms)
        if occupied.slack is not None:  # the margin not kept, reported: parcel steps and the worst [m]
            out["separation_slack_max"] = float(np.max(occupied.slack)) if occupied.slack.size else 0.0
            out["separation_short_steps"] = int(np.sum(occupied.slack > SLACK_REPORTED))
    if trace.x_est is not None:  # controller.estimator: how far the estimates were from the true poses
        err = trace.estimate_errors()
        out["estimate_error_rms"] = _rms(err)
        out["estimate_error_max"] = float(np.max(err)) if err.size else 0.0
    if setup.outline is not None:
        out["outline_clearance_min"] = outline_clearance_min(setup, trace)
    if task_metrics:
        out["steps"] = trace.steps  # a flow's trace rows are slots: the steps are the run's
        out.update(task_metrics)
    return out


_CHUNK = 4096  # footprints measured at once (bounds the temporary arrays)


def outline_clearance_min(setup: Setup, trace: Trace) -> float | None:
    """Least signed clearance [m] of any parcel footprint to conveyor.outline over the run (< 0: one left it).

    Every parcel at every step of `trace` (a flow's: the slots' steps on the surface), at its true pose;
    None when no parcel was on the surface. A flow's infeed and exit edges are open: there the outline
    goes on along the chutes beyond them (`Section.walls`), which parcels enter from and leave onto.
    """
    walls = setup.outline if setup.flow is None else setup.flow.section.walls  # a flow's open edges have chutes
    assert walls is not None  # called for runs on an outline
    least = np.inf
    for j in range(trace.n_parcels):
        steps = np.arange(trace.steps) if trace.active is None else np.flatnonzero(trace.active[:, j])
        for start in range(0, len(steps), _CHUNK):
            rows = steps[start : start + _CHUNK]
            if trace.ids is None:
                outlines = footprints_at(setup.shapes[j].footprint, trace.x[rows, j])
            else:
                assert setup.flow is not None  # a flow's trace names the parcel each slot held
                ids, poses = trace.ids[rows, j], trace.x[rows, j]
                outlines = np.stack(
                    [footprints_at(setup.flow.shapes[int(i)].footprint, x)[0] for i, x in zip(ids, poses, strict=True)]
                )
            least = min(least, float(np.min(footprint_clearance(walls, outlines))))
    return float(least) if np.isfinite(least) else None


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(values)))) if values.size else 0.0


def step_log_metrics(log: StepLog) -> dict[str, float]:
    """Slip (any plant that logs it) and, where actuators are driven, their tracking errors and the tilt."""
    if not (log.slip or log.actuated):
        return {}
    slip = np.concatenate(log.slip) if log.slip else np.zeros(1)
    out = {"slip_rms": _rms(slip), "slip_max": float(np.max(slip))}
    if log.actuated:
        steer = np.array(log.steer_error)
        out["roller_speed_error_rms"] = _rms(np.array(log.roller_error) if log.roller_error else np.zeros(1))
        out["steer_error_rms"] = _rms(steer[~np.isnan(steer)])
        out["tilt_max_deg"] = max(log.tilt_max_deg, default=0.0)
        # the fastest any driven cell's top moved (a wheel's or roller's surface speed), to hold against
        # conveyor.roller_speed_max: commanded by the allocation, and achieved by the cell
        for name, values in (("roller_speed_peak", log.achieved), ("roller_speed_peak_commanded", log.commanded)):
            speeds = [np.hypot(v[:, 0], v[:, 1]).max() for v in values if len(v)]
            out[name] = float(max(speeds, default=0.0))
    return out


def allocation_metrics(log: StepLog) -> dict[str, Any]:
    """The QP allocation's shortfall and solve time per parcel (conveyor.allocation = "qp"); else nothing."""
    if not log.residual:
        return {}
    residual = np.concatenate(log.residual)
    return {
        "allocation_residual_rms": _rms(residual),
        "allocation_residual_max": float(np.max(residual)),
        "allocation_ms": summary(log.allocation_ms),
    }
