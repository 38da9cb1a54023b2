"""A sweep's results: results.csv (+ .parquet), summary.json with quantiles per axis value, one plot per axis."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

from twin.outputs.files import write_atomic, write_json
from twin.outputs.metrics import summary
from twin.scenario.toml import toml_literal
from twin.sweep.spec import Sweep, Variant

SUMMARY_METRICS = ("rms_pos", "max_pos", "rms_theta", "slip_rms", "slip_max")
# a flow's figures (parcel flows), summarised and plotted when the runs have them
FLOW_METRICS = ("throughput_pph", "delivered", "collisions", "min_clearance", "gap_error_rms", "double_feeds")
EVENT_LOGS = ("collision_events",)  # per-event lists: in each run's metrics.json, not one column per event
QUANTILES = ("median", "p90", "max")


def flatten(metrics: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested metrics as dotted columns (step_ms.median, parcels.0.rms_pos, ...)."""
    out: dict[str, Any] = {}
    for name, value in metrics.items():
        column = f"{prefix}{name}"
        if isinstance(value, dict):
            out.update(flatten(value, f"{column}."))
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            for i, item in enumerate(value):
                out.update(flatten(item, f"{column}.{i}."))
        elif isinstance(value, list):
            out[column] = "; ".join(map(str, value))
        else:
            out[column] = value
    return out


def row(sweep: Sweep, variant: Variant, metrics: dict[str, Any]) -> dict[str, Any]:
    """One results.csv row: the axis values, the variant id, its status and every metric."""
    out: dict[str, Any] = {
        name: toml_literal(variant.values[name]) if isinstance(variant.values[name], list) else variant.values[name]
        for name in sweep.axes
    }
    out["variant"] = variant.id
    out["status"] = metrics.get("status", "unknown")
    kept = {k: v for k, v in metrics.items() if k != "status" and k not in EVENT_LOGS}
    out.update(flatten(kept))
    return out


def write_results(out: Path, sweep: Sweep, rows: list[dict[str, Any]], *, ran: int, seconds: float) -> dict[str, Any]:
    """results.csv (and results.parquet with pyarrow), summary.json and one PNG per axis; returns the summary."""
    columns: list[str] = [*sweep.axes, "variant", "status"]  # the header even when no variant finished
    for r in rows:
        columns += [c for c in r if c not in columns]

    def write_csv(tmp: Path) -> None:
        with tmp.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=columns)
            writer.writeheader()
            writer.writerows(rows)

    write_atomic(out / "results.csv", write_csv)
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist([{c: _plain(r.get(c)) for c in columns} for r in rows])
        write_atomic(out / "results.parquet", lambda tmp: pq.write_table(table, tmp))
    except ImportError:
        pass
    result = summarize(sweep, rows)
    result["ran"], result["seconds"] = ran, seconds
    result["throughput_per_min"] = 60.0 * ran / seconds if seconds > 0 and ran else None
    write_json(out / "summary.json", result)
    plot_axes(out, sweep, rows)
    return result


def _plain(value: Any) -> Any:
    return value if value is None or isinstance(value, (bool, int, float, str)) else str(value)


def summarize(sweep: Sweep, rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per axis and value: median, p90 and max of the tracking and slip metrics over the variants that ran ok."""
    ok = [r for r in rows if r["status"] == "ok"]
    out: dict[str, Any] = {"variants": len(rows), "ok": len(ok), "failed": len(rows) - len(ok), "axes": {}}
    metrics = [m for m in SUMMARY_METRICS + FLOW_METRICS if any(m in r for r in ok)]
    for axis in sweep.axes:
        table = {}
        for value in dict.fromkeys(str(r[axis]) for r in rows):
            group = [r for r in ok if str(r[axis]) == value]
            stats = {m: _stats([r[m] for r in group if m in r and r[m] is not None]) for m in metrics}
            table[value] = stats | {"n": len(group)}
        out["axes"][axis] = table
    return out


def _stats(values: list[float]) -> dict[str, float | None]:
    return summary(values, QUANTILES) if values else dict.fromkeys(QUANTILES)


def plot_axes(out: Path, sweep: Sweep, rows: list[dict[str, Any]]) -> list[Path]:
    """One PNG per axis: every variant's tracking (and slip) metric against the axis value."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok"]
    flow = any("throughput_pph" in r for r in ok)
    candidates = ("throughput_pph", "collisions", "gap_error_rms") if flow else ("rms_pos", "slip_rms")
    shown = [m for m in candidates if any(m in r and r[m] is not None for r in ok)]
    written: list[Path] = []
    if not shown:
        return written  # no variant finished: nothing to plot
    (out / "plots").mkdir(parents=True, exist_ok=True)
    for axis in sweep.axes:
        fig, axes = plt.subplots(1, len(shown), figsize=(5 * len(shown), 4), squeeze=False)
        labels = list(dict.fromkeys(str(r[axis]) for r in rows))
        numeric = all(isinstance(r[axis], (int, float)) and not isinstance(r[axis], bool) for r in ok)
        for ax, metric in zip(axes[0], shown, strict=True):
            have = [r for r in ok if r.get(metric) is not None]
            xs = [r[axis] if numeric else labels.index(str(r[axis])) for r in have]
            ys = [r[metric] for r in have]
            ax.plot(xs, ys, "o", alpha=0.7)
            if not numeric:
                ax.set_xticks(range(len(labels)), labels, rotation=30)
            ax.set_xlabel(axis)
            ax.set_ylabel(metric)
            ax.grid(alpha=0.3)
        fig.suptitle(f"{sweep.name}: {', '.join(shown)} vs {axis}")
        fig.tight_layout()
        path = out / "plots" / f"{axis.replace('/', '_')}.png"
        write_atomic(path, lambda tmp, fig=fig: fig.savefig(tmp, dpi=100, format="png"))
        plt.close(fig)
        written.append(path)
    return written
