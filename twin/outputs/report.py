"""Terminal tables: the paper's Table II layout and the figures we add, for one or more runs."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from rich.table import Table

TABLE_II = (
    ("‖v‖₂", "norm_v"),
    ("‖ω‖₂", "norm_omega"),
    ("‖e_x‖₂", "norm_ex"),
    ("‖e_y‖₂", "norm_ey"),
    ("‖e_θ‖₂", "norm_etheta"),
)
LATERAL_ROWS = (("‖v_y‖₂", "norm_v_y"),)  # shown when a run commands sideways (the holonomic model)
EXTRA_ROWS = (
    ("RMS position error", "rms_pos"),
    ("max position error", "max_pos"),
    ("RMS heading error", "rms_theta"),
    ("share of steps at v bound", "sat_v"),
    ("share of steps at ω bound", "sat_omega"),
    ("solver failures", "solver_failures"),
)
CONTACT_ROWS = (
    ("slip RMS (m/s)", "slip_rms"),
    ("slip max (m/s)", "slip_max"),
    ("roller speed error RMS (m/s)", "roller_speed_error_rms"),
    ("max tilt (deg)", "tilt_max_deg"),
    ("physics step (µs)", "physics_us_per_step"),
    ("allocation residual RMS (m/s)", "allocation_residual_rms"),
)
FLOW_ROWS = (  # a flow run's figures (shown when the run has them)
    ("parcels arrived / delivered", ("arrived", "delivered")),
    ("throughput (parcels/h)", "throughput_pph"),
    ("arrivals (parcels/h)", "arrival_pph"),
    ("gap mean / std (m)", ("gap_mean", "gap_std")),
    ("gap error RMS (m)", "gap_error_rms"),
    ("double feeds", "double_feeds"),
    ("collisions", "collisions"),
    ("least clearance (m)", "min_clearance"),
    ("sort accuracy", "sort_accuracy"),
    ("exit heading error max (deg)", "exit_heading_error_max_deg"),
    ("parcels on the surface, most", "parcels_on_surface_max"),
    ("rollers at work, mean", "rollers_active_mean"),
)
# one row per run: the figures that tell models and controllers apart (twin compare --models)
SUMMARY_COLUMNS = (
    ("RMS pos (mm)", "rms_pos", 1e3),
    ("max pos (mm)", "max_pos", 1e3),
    ("RMS θ (deg)", "rms_theta", 57.29577951308232),
    ("slip max (m/s)", "slip_max", 1.0),
    ("fails", "solver_failures", 1),
)


def _fmt(value: Any) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return f"{value:d}" if isinstance(value, int) else f"{value:.4g}"


def _cell(metrics: Mapping[str, Any], key: str | tuple[str, ...]) -> str:
    """One table cell: a metric, or several joined by " / "; "—" where the run has none."""
    keys = (key,) if isinstance(key, str) else key
    return " / ".join(_fmt(metrics.get(k)) for k in keys) if keys[0] in metrics else "—"


def _rows(runs: list[Mapping[str, Any]]) -> tuple:
    """The rows the runs have: a flow's figures first, then Table II and the rest."""
    flow = FLOW_ROWS if any("delivered" in m for m in runs) else ()
    lateral = LATERAL_ROWS if any(m.get("model") == "holonomic" for m in runs) else ()
    contact = tuple(r for r in CONTACT_ROWS if any(r[1] in m for m in runs))
    return flow + TABLE_II + lateral + EXTRA_ROWS + contact


def summary_table(title: str, runs: Mapping[str, Mapping[str, Any]]) -> Table:
    """One row per run (label → metrics), the tracking figures as columns: fits many runs on a terminal."""
    table = Table(title=title)
    for name in ("controller", "model", "dynamics", "plant"):
        table.add_column(name)
    for name, _, _ in SUMMARY_COLUMNS:
        table.add_column(name, justify="right")
    table.add_column("step median (ms)", justify="right")
    table.add_column("status")
    for m in runs.values():
        cells = [_short(m[key] * scale) if key in m else "—" for _, key, scale in SUMMARY_COLUMNS]
        names = (m["controller"], m["model"], m["dynamics"], m["plant"])
        table.add_row(*names, *cells, f"{m['step_ms']['median']:.3f}", str(m["status"]))
    return table


def _short(value: float) -> str:
    """Three significant figures at most, no exponent below 1e5: table cells that stay narrow."""
    return f"{value:d}" if isinstance(value, int) else f"{value:.3g}" if abs(value) < 1e5 else f"{value:.2e}"


def metrics_markdown(metrics: Mapping[str, Any]) -> str:
    """The run's status and indices as a Markdown table (the recording's metrics panel)."""
    status = f"**status: {metrics.get('status', '?')}**"
    if metrics.get("status_detail"):
        status += f" — {metrics['status_detail']}"
    lines = [status, "", "| index | value |", "|---|---|"]
    lines += [f"| {label} | {_cell(metrics, key)} |" for label, key in _rows([metrics])]
    if "step_ms" in metrics:
        lines.append(
            f"| step time median / p95 (ms) | {metrics['step_ms']['median']:.3f} / {metrics['step_ms']['p95']:.3f} |"
        )
    if "rtf" in metrics:
        lines.append(f"| real-time factor | {metrics['rtf']:.1f} |")
    for warning in metrics.get("warnings", []):
        lines.append(f"\n⚠ {warning}")
    return "\n".join(lines)


def metrics_table(title: str, runs: Mapping[str, Mapping[str, Any]]) -> Table:
    """One column per run (label → metrics.json content), rows in the order of Table II first."""
    table = Table(title=title)
    table.add_column("Perf. index")
    for name in runs:
        table.add_column(name, justify="right")
    for label, key in _rows(list(runs.values())):
        table.add_row(label, *(_cell(m, key) for m in runs.values()))
    table.add_row(
        "step time median / p95 (ms)",
        *(f"{m['step_ms']['median']:.3f} / {m['step_ms']['p95']:.3f}" for m in runs.values()),
    )
    table.add_row("real-time factor", *(f"{m['rtf']:.1f}" for m in runs.values()))
    table.add_row("status", *(str(m["status"]) for m in runs.values()))
    return table
