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
)


def _fmt(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return f"{value:d}" if isinstance(value, int) else f"{value:.4g}"


def metrics_markdown(metrics: Mapping[str, Any]) -> str:
    """The run's status and indices as a Markdown table (the recording's metrics panel)."""
    status = f"**status: {metrics.get('status', '?')}**"
    if metrics.get("status_detail"):
        status += f" — {metrics['status_detail']}"
    rows = TABLE_II + EXTRA_ROWS + tuple(r for r in CONTACT_ROWS if r[1] in metrics)
    lines = [status, "", "| index | value |", "|---|---|"]
    lines += [f"| {label} | {_fmt(metrics[key])} |" for label, key in rows if key in metrics]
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
    rows = TABLE_II + EXTRA_ROWS + tuple(r for r in CONTACT_ROWS if any(r[1] in m for m in runs.values()))
    for label, key in rows:
        table.add_row(label, *(_fmt(m[key]) if key in m else "—" for m in runs.values()))
    table.add_row(
        "step time median / p95 (ms)",
        *(f"{m['step_ms']['median']:.3f} / {m['step_ms']['p95']:.3f}" for m in runs.values()),
    )
    table.add_row("real-time factor", *(f"{m['rtf']:.1f}" for m in runs.values()))
    table.add_row("status", *(str(m["status"]) for m in runs.values()))
    return table
