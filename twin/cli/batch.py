"""`twin sweep` and `twin bench`: many runs at once, and the speed figures."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from rich.table import Table

from twin.cli import codes
from twin.cli.console import console, error, info, progress_bar, warn
from twin.errors import TwinError
from twin.interrupt import STOP
from twin.outputs.files import check_output_dir, check_output_file


def cmd_sweep(args: argparse.Namespace) -> int:
    from twin.sweep import dask_engine, finished, load_sweep, local_engine, run_sweep

    cap = 4 * (os.cpu_count() or 1)
    if args.workers < 1 or (args.engine == "local" and args.workers > cap):
        raise TwinError(f"--workers {args.workers}: allowed: 1 ≤ workers ≤ {cap} (4 × the cores) for --engine local")
    if args.scheduler and args.engine != "dask":
        raise TwinError("--scheduler: only with --engine dask")
    check_output_dir(args.out, "--out")
    engine = local_engine(args.workers) if args.engine == "local" else dask_engine(args.workers, args.scheduler)
    with progress_bar("validating variants") as progress:
        sweep = load_sweep(args.sweep_file, progress=progress)
    info(
        f"sweep {sweep.name!r}: {len(sweep.variants)} variants of {sweep.base!r} "
        f"on {args.engine} ({args.workers} workers)"
    )
    tally = {"run": 0, "failed": 0}

    def progress(done: int, total: int, metrics: dict | None) -> None:
        if metrics is None and done:
            info(f"{done} of {total} variants already finished in {args.out}: not run again")
        if metrics is not None and finished(metrics):  # a variant just finished (None: the count found on disk)
            tally["run"] += 1
            if metrics.get("status") != "ok":
                tally["failed"] += 1
                warn(f"variant {tally['run']} of this run: {metrics.get('status')}: {metrics.get('status_detail', '')}")
            for message in metrics.get("warnings", []):
                warn(f"variant {tally['run']} of this run: {message}")
        running = min(args.workers, total - done)
        bar.note(f"{running} running · {done} finished · {tally['failed']} failed")
        bar(done, total)

    with progress_bar("variants") as bar:
        rows = run_sweep(sweep, args.out, engine, keep_rrd=args.rrd, progress=progress)
    _print_summary(args.out)
    failed = [r for r in rows if r["status"] != "ok"]
    info(f"wrote {args.out}/results.csv, summary.json, plots/; {len(failed)} of {len(rows)} variants not ok")
    if tally["failed"]:
        warn(f"{tally['failed']} of the {tally['run']} variants run now did not end ok (status in results.csv)")
    if len(rows) < len(sweep.variants):  # only a stop leaves variants unfinished
        done = f"{len(rows)} of {len(sweep.variants)} variants done"
        error(f"sweep stopped by {STOP.signal or 'a signal'}: {done}; give the same command again to finish")
        return codes.STOPPED
    return 0


def _print_summary(out: Path) -> None:
    summary = json.loads((out / "summary.json").read_text())
    for axis, groups in summary["axes"].items():
        present = next(iter(groups.values()), {})
        shown = (
            ("throughput_pph", "collisions", "gap_error_rms")
            if "throughput_pph" in present
            else ("rms_pos", "slip_rms")
        )
        metrics = [m for m in shown if m in present] or [m for m in present if m != "n"][:2]
        table = Table(title=f"by {axis}")
        table.add_column(axis)
        table.add_column("n", justify="right")
        for metric in metrics:
            for q in ("median", "p90", "max"):
                table.add_column(f"{metric} {q}", justify="right")
        for value, stats in groups.items():
            cells = [
                "—" if stats[m][q] is None else f"{stats[m][q]:.4g}" for m in metrics for q in ("median", "p90", "max")
            ]
            table.add_row(value[:12], str(stats["n"]), *cells)
        console.print(table)
    if summary.get("throughput_per_min"):
        info(f"throughput: {summary['throughput_per_min']:.1f} variants/min ({summary['ran']} run now)")


def cmd_bench(args: argparse.Namespace) -> int:
    from twin.bench import main as bench

    check_output_file(args.out, "--out")
    bench(args.out)
    return 0
