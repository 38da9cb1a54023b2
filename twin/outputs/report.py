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
# one row per run: the figures that tell models and controllers apart (twin compare --models)
SUMMARY_COLUMNS = (
    ("RMS pos (mm)", "rms_pos", 1e3),
    ("max pos (mm)", "max_pos", 1e3),
    ("RMS θ (deg)", "rms_theta", 57.29577951308232),
    ("slip max (m/s)", "slip_max", 1.0),
    ("fails", "solver_failures", 1),
)


def _fmt(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return f"{value:d}" if isinstance(value, int) else f"{value:.4g}"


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


def summary_markdown(runs: Mapping[str, Mapping[str, Any]]) -> str:
    """`summary_table` as Markdown (the README's model comparison tables)."""
    head = ["controller", "model", "dynamics", "plant", *(name for name, _, _ in SUMMARY_COLUMNS)]
    head += ["step median (ms)", "status"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for m in runs.values():
        cells = [m["controller"], m["model"], m["dynamics"], m["plant"]]
        cells += [_short(m[key] * scale) if key in m else "—" for _, key, scale in SUMMARY_COLUMNS]
        lines.append("| " + " | ".join(cells) + f" | {m['step_ms']['median']:.3f} | {m['status']} |")
    return "\n".join(lines)


def metrics_markdown(metrics: Mapping[str, Any]) -> str:
    """The run's status and indices as a Markdown table (the recording's metrics panel)."""
    status = f"**status: {metrics.get('status', '?')}**"
    if metrics.get("status_detail"):
        status += f" — {metrics['status_detail']}"
    lateral = LATERAL_ROWS if metrics.get("model") == "holonomic" else ()
    rows = TABLE_II + lateral + EXTRA_ROWS + tuple(r for r in CONTACT_ROWS if r[1] in metrics)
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
    lateral = LATERAL_ROWS if any(m.get("model") == "holonomic" for m in runs.values()) else ()
    contact = tuple(r for r in CONTACT_ROWS if any(r[1] in m for m in runs.values()))
    rows = TABLE_II + lateral + EXTRA_ROWS + contact
    for label, key in rows:
        table.add_row(label, *(_fmt(m[key]) if key in m else "—" for m in runs.values()))
    table.add_row(
        "step time median / p95 (ms)",
        *(f"{m['step_ms']['median']:.3f} / {m['step_ms']['p95']:.3f}" for m in runs.values()),
    )
    table.add_row("real-time factor", *(f"{m['rtf']:.1f}" for m in runs.values()))
    table.add_row("status", *(str(m["status"]) for m in runs.values()))
    return table
