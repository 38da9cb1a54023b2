"""`twin sweep`: many scenario variants, locally in a process pool or on a Dask cluster.

spec.py reads and validates a sweep file, engines.py runs the variants, summary.py writes the
results. Each variant runs in its own folder DIR/runs/<variant>, so a re-run skips the variants
already finished and a failed variant never stops the others.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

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
    "finished_metrics",
    "load_sweep",
    "local_engine",
    "run_sweep",
    "run_variant",
]


def finished_metrics(folder: Path) -> dict[str, Any] | None:
    """The metrics of a variant folder whose run finished (metrics.json and trace.csv whole), else None.

    An interrupted run, a truncated metrics.json or a missing trace.csv count as not finished.
    """
    try:
        metrics = json.loads((folder / "metrics.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(metrics, dict) or metrics.get("status") in (None, "interrupted"):
        return None
    return metrics if (folder / "trace.csv").is_file() else None


def run_sweep(
    sweep: Sweep,
    out: Path,
    engine: Engine,
    *,
    keep_rrd: bool = False,
    progress: Callable[[int, int, dict[str, Any] | None], None] | None = None,
) -> list[dict[str, Any]]:
    """Run every unfinished variant, then write results.csv (+ .parquet), summary and plots.

    `progress(done, total, metrics)` is called as each variant finishes (metrics None for the
    ones found finished on disk). Ctrl-C/SIGTERM stops handing out variants; the results of those
    that finished are written (`twin.interrupt.STOP.requested` tells), and the rest run when the
    same command is given again.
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
    started = time.perf_counter()
    with catching_stops():
        for variant, metrics in engine(jobs, keep_rrd):
            rows[variant.id] = row(sweep, variant, metrics)
            if metrics.get("status") == "error":
                folder = runs / variant.id
                folder.mkdir(parents=True, exist_ok=True)
                text = f"{metrics.get('status_detail', '')}\n"
                write_atomic(folder / "error.txt", lambda tmp, text=text: tmp.write_text(text))
            if progress:
                progress(len(rows), len(sweep.variants), metrics)
    ordered = [rows[v.id] for v in sweep.variants if v.id in rows]
    write_results(out, sweep, ordered, ran=len(jobs), seconds=time.perf_counter() - started)
    return ordered
