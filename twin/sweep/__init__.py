"""`twin sweep`: many scenario variants, locally in a process pool or on a Dask cluster.

spec.py reads and validates a sweep file, engines.py runs the variants, summary.py writes the
results. Each variant runs in its own folder DIR/runs/<variant>, so a re-run skips the variants
already finished and a failed variant never stops the others.
"""

from __future__ import annotations

import contextlib
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from twin.errors import WriteError
from twin.interrupt import catching_stops
from twin.outputs.files import write_atomic
from twin.sweep.engines import Engine, Job, dask_engine, local_engine, run_variant
from twin.sweep.spec import Sweep, Variant, builtin_sweeps, load_sweep
from twin.sweep.summary import row, write_results

__all__ = [
    "Engine",
    "Job",
    "Sweep",
    "Variant",
    "builtin_sweeps",
    "dask_engine",
    "finished",
    "finished_metrics",
    "load_sweep",
    "local_engine",
    "run_sweep",
    "run_variant",
]


def finished_metrics(folder: Path) -> dict[str, Any] | None:
    """The metrics of a variant folder whose run finished (metrics.json, trace.csv and a flow's flow.csv), else None.

    An interrupted run, a truncated metrics.json or a missing trace.csv (or flow.csv) count as not finished.
    """
    try:
        metrics = json.loads((folder / "metrics.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not finished(metrics):
        return None
    files = ("trace.csv", "flow.csv") if "throughput_pph" in metrics else ("trace.csv",)
    return metrics if all((folder / name).is_file() for name in files) else None


def finished(metrics: Any) -> bool:
    """Whether a variant's metrics are a finished run (an interrupted one runs again with the next sweep)."""
    return isinstance(metrics, dict) and metrics.get("status") not in (None, "interrupted")


def run_sweep(
    sweep: Sweep,
    out: Path,
    engine: Engine,
    *,
    keep_rrd: bool = False,
    progress: Callable[[int, int, dict[str, Any] | None], None] | None = None,
) -> list[dict[str, Any]]:
    """Run every unfinished variant, then write results.csv (+ .parquet), summary and plots.

    `progress(done, total, metrics)` is called as each variant ends (metrics None for the
    ones found finished on disk). Ctrl-C/SIGTERM stops handing out variants and stops the running
    ones; the results of those that finished are written (`twin.interrupt.STOP.requested` tells),
    and the rest (those stopped and those never started) run when the same command is given again.
    A failed write of the results raises WriteError.
    """
    runs = out / "runs"
    rows: dict[str, dict[str, Any]] = {}
    jobs = []
    for variant in sweep.variants:
        folder = runs / variant.id
        previous = finished_metrics(folder)
        if previous is not None:
            rows[variant.id] = row(sweep, variant, previous)  # resume: finished variants are not run again
        else:
            jobs.append(Job(variant, sweep.base, sweep.overrides(variant), str(folder)))
    if progress:
        progress(len(rows), len(sweep.variants), None)
    started, ran = time.perf_counter(), 0
    with catching_stops(), contextlib.closing(engine(jobs, keep_rrd)) as ended:
        for variant, metrics in ended:
            if finished(metrics):
                rows[variant.id] = row(sweep, variant, metrics)
                ran += 1
            if metrics.get("status") == "error":
                _write_error(runs / variant.id, metrics)
            if progress:
                progress(len(rows), len(sweep.variants), metrics)
        ordered = [rows[v.id] for v in sweep.variants if v.id in rows]
        try:
            write_results(out, sweep, ordered, ran=ran, seconds=time.perf_counter() - started)
        except OSError as exc:
            raise WriteError(f"{out}: writing the sweep's results failed ({exc.strerror or exc})") from None
    return ordered


def _write_error(folder: Path, metrics: dict[str, Any]) -> None:
    """A failed variant's error beside its outputs (error.txt), so its folder says why it has no metrics."""
    text = f"{metrics.get('status_detail', '')}\n"
    try:
        write_atomic(folder / "error.txt", lambda tmp: tmp.write_text(text))
    except OSError as exc:
        raise WriteError(f"{folder / 'error.txt'}: write failed ({exc.strerror or exc})") from None
