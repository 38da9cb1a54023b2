"""The `twin` command line: run, compare, model, view, inspect, plot."""

from __future__ import annotations

import argparse
import logging
import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from twin.errors import TwinError
from twin.output import write_atomic, write_json, write_result
from twin.record import NullRecorder, Recorder, RerunRecorder
from twin.report import metrics_table
from twin.scenario import Scenario, load_scenario
from twin.sim import Result, run

DEFAULT_SCENARIO = "conveyor"
console = Console()
err_console = Console(stderr=True)


def _add_scenario_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "scenario", nargs="?", default=DEFAULT_SCENARIO, help="built-in name or TOML file (default: %(default)s)"
    )
    p.add_argument("--seed", type=int, help="override the scenario seed")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario value, e.g. --set plant.noise_variance=0 (repeatable)",
    )
    p.add_argument("--plant", choices=("kinematic", "contact"), help="plant to drive (default: the scenario's)")


def _add_recording_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--no-rrd", action="store_true", help="write no Rerun recording")
    p.add_argument(
        "--connect", metavar="URL", help="also stream live to a viewer, e.g. rerun+http://127.0.0.1:9876/proxy"
    )
    p.add_argument("--spawn", action="store_true", help="also start a Rerun viewer and stream to it live")
    p.add_argument(
        "--render",
        type=float,
        nargs="?",
        const=10.0,
        metavar="FPS",
        help="add MuJoCo camera frames to the recording (contact plant; default 10 frames/s)",
    )
    p.add_argument("--plots", action="store_true", help="also write the PNG figures of `twin plot`")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="twin", description="Conveyor Twin: MPC on a smart roller conveyor.")
    sub = parser.add_subparsers(dest="command", required=True)
    p_run = sub.add_parser("run", help="run one scenario: metrics.json, trace.csv and run.rrd")
    _add_scenario_args(p_run)
    p_run.add_argument("--controller", choices=("lmpc", "nmpc"), help="controller (default: the scenario's)")
    p_run.add_argument("--out", type=Path, help="output folder (default: runs/<scenario>-<controller>-<plant>)")
    p_run.add_argument("--rrd", type=Path, metavar="PATH", help="recording file (default: OUT/run.rrd)")
    _add_recording_args(p_run)
    p_run.add_argument("--quiet", action="store_true", help="no progress bar or table")
    p_run.add_argument("--strict", action="store_true", help="end the run at the first failed solve (exit code 3)")
    p_cmp = sub.add_parser("compare", help="LMPC and NMPC on the kinematic and the contact plant, side by side")
    _add_scenario_args(p_cmp)
    p_cmp.add_argument("--out", type=Path, help="output folder (default: runs/<scenario>-compare)")
    _add_recording_args(p_cmp)
    p_model = sub.add_parser("model", help="export the scenario's generated MJCF")
    _add_scenario_args(p_model)
    p_model.add_argument("-o", "--output", type=Path, required=True, help="MJCF file to write")
    p_view = sub.add_parser("view", help="open recordings (files or run folders) in the Rerun viewer")
    p_view.add_argument("paths", nargs="+", type=Path)
    p_view.add_argument("--web", action="store_true", help="serve the web viewer instead of opening a window")
    p_inspect = sub.add_parser("inspect", help="print a recording's scenario, metrics and contents")
    p_inspect.add_argument("rrd", type=Path)
    p_plot = sub.add_parser("plot", help="write PNG figures (Fig. 3/4/5 layout) from a run folder")
    p_plot.add_argument("run_dir", type=Path)
    p_plot.add_argument("--step", type=int, help="control step of the roller-field figure (default: sharpest turn)")
    p_sweep = sub.add_parser("sweep", help="run many scenario variants (axes and random draws) in parallel")
    p_sweep.add_argument("sweep_file", type=Path, metavar="SWEEP.toml")
    p_sweep.add_argument("--out", type=Path, required=True, help="output folder (re-running resumes)")
    p_sweep.add_argument("--engine", choices=("local", "dask"), default="local", help="default: %(default)s")
    p_sweep.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel runs (default: cores)")
    p_sweep.add_argument("--scheduler", metavar="ADDRESS", help="join this Dask scheduler (--engine dask)")
    p_sweep.add_argument("--rrd", action="store_true", help="keep a recording per variant")
    p_bench = sub.add_parser("bench", help="time the controllers (with peers) and the contact twin")
    p_bench.add_argument("--out", type=Path, default=Path("bench.json"), help="JSON results (default: %(default)s)")
    return parser


def _scenario_overrides(args: argparse.Namespace, *extra: str) -> list[str]:
    overrides = [*args.overrides, *([f"seed={args.seed}"] if args.seed is not None else [])]
    if args.plant:
        overrides.append(f'plant.kind="{args.plant}"')
    overrides.extend(extra)
    return overrides


def _recorder(args: argparse.Namespace, path: Path, recording_id: str, *, render: float | None) -> Recorder:
    if args.no_rrd and not (args.connect or args.spawn):
        return NullRecorder()
    return RerunRecorder(
        path=None if args.no_rrd else path,
        connect=args.connect,
        spawn=args.spawn,
        recording_id=recording_id,
        render_fps=render,
    )


def _run(scenario: Scenario, *, quiet: bool, label: str, recorder: Recorder, strict: bool = False) -> Result:
    if quiet:
        return run(scenario, recorder=recorder, strict=strict)
    columns = (
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("steps"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=err_console, transient=True) as bar:
        task = bar.add_task(label, total=None)
        return run(
            scenario,
            progress=lambda done, total: bar.update(task, completed=done, total=total),
            recorder=recorder,
            strict=strict,
        )


def _warn(scenario: Scenario) -> None:
    for warning in scenario.warnings:
        err_console.print(f"[yellow]warning:[/yellow] {warning}", highlight=False, soft_wrap=True)


def _prepare_render(args: argparse.Namespace, scenario: Scenario) -> None:
    if args.render is None:
        return
    if scenario.plant.kind != "contact":
        raise TwinError("--render: camera frames need the contact plant (--plant contact)")
    if args.render <= 0:
        raise TwinError(f"--render {args.render}: allowed: frames per second > 0")
    # headless machines render through EGL unless the user chose a backend; must precede `import mujoco`
    if not os.environ.get("DISPLAY") and "mujoco" not in sys.modules:
        os.environ.setdefault("MUJOCO_GL", "egl")


def _finish_run(out: Path, result: Result, args: argparse.Namespace) -> list[Path]:
    write_result(out, result)
    written = [out / "metrics.json", out / "trace.csv"]
    if args.plots:
        from twin.figures import write_figures

        written += write_figures(out)
    return written


def cmd_run(args: argparse.Namespace) -> int:
    extra = [f'controller.kind="{args.controller}"'] if args.controller else []
    scenario = load_scenario(args.scenario, _scenario_overrides(args, *extra))
    _warn(scenario)
    _prepare_render(args, scenario)
    name = f"{scenario.name}-{scenario.controller.kind}-{scenario.plant.kind}"
    out = args.out or Path("runs") / name
    rrd = args.rrd or out / "run.rrd"
    label = f"{scenario.name}: {scenario.controller.kind} on {scenario.plant.kind}"
    recorder = _recorder(args, rrd, name, render=args.render)
    result = _run(scenario, quiet=args.quiet, label=label, recorder=recorder, strict=args.strict)
    written = _finish_run(out, result, args)
    if not args.no_rrd:
        written.append(rrd)
    if not args.quiet:
        console.print(metrics_table(label, {scenario.controller.kind.upper(): result.metrics}))
        console.print("wrote " + ", ".join(map(str, written)))
    if result.metrics["status"] == "ok":
        return 0
    err_console.print(f"run stopped: {result.metrics['status']} (outputs up to there are saved)")
    return 3 if "--strict" in result.metrics["status"] else 1


def cmd_compare(args: argparse.Namespace) -> int:
    """Both controllers on both plants (or on the one `--plant` names), each run in its own folder."""
    plants = (args.plant,) if args.plant else ("kinematic", "contact")
    metrics: dict[str, dict] = {}
    name = args.scenario
    out = args.out
    for plant in plants:
        for kind in ("lmpc", "nmpc"):
            extra = (f'controller.kind="{kind}"', f'plant.kind="{plant}"')
            scenario = load_scenario(args.scenario, _scenario_overrides(args, *extra))
            _warn(scenario)
            name = scenario.name
            out = args.out or Path("runs") / f"{name}-compare"
            label = f"{kind.upper()} {plant}"
            folder = out / label.lower().replace(" ", "-")
            render = args.render if plant == "contact" else None  # only the contact twin has a camera
            if render is not None:
                _prepare_render(args, scenario)
            recorder = _recorder(args, folder / "run.rrd", f"{name}-{kind}-{plant}", render=render)
            result = _run(scenario, quiet=False, label=f"{name}: {label}", recorder=recorder)
            _finish_run(folder, result, args)
            metrics[label] = result.metrics
    assert out is not None
    write_json(out / "compare.json", metrics)
    console.print(metrics_table(f"{name}: Table II layout, kinematic vs contact", metrics))
    console.print(f"wrote {out}/compare.json and one folder per run")
    if not args.no_rrd:
        console.print(f"see the runs side by side: twin view {out}")
    return 0


def cmd_model(args: argparse.Namespace) -> int:
    """Write the MJCF that a contact run of this scenario simulates."""
    from twin.conveyor.mjcf import build_spec
    from twin.sim import scenario_references

    scenario = load_scenario(args.scenario, _scenario_overrides(args))
    start = [ref.states[0] for ref in scenario_references(scenario)]
    spec, layout, _ = build_spec(scenario, np.array(start))
    spec.compile()  # the exported file must be a model MuJoCo accepts
    write_atomic(args.output, lambda tmp: tmp.write_text(spec.to_xml()))
    console.print(f"wrote {args.output}: {layout.rows} x {layout.cols} rollers, {len(start)} parcel(s)")
    return 0


def _recordings(paths: Sequence[Path]) -> list[Path]:
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            files += sorted(path.rglob("*.rrd"))
        elif path.is_file():
            files.append(path)
        else:
            raise TwinError(f"{path}: no such recording or folder")
    if not files:
        raise TwinError(f"{', '.join(map(str, paths))}: no .rrd recordings found")
    return files


def cmd_view(args: argparse.Namespace) -> int:
    """Open one or several recordings in the Rerun viewer (several appear side by side in its list)."""
    files = _recordings(args.paths)
    viewer = [sys.executable, "-m", "rerun"] if shutil.which("rerun") is None else [shutil.which("rerun")]
    if args.web:
        return subprocess.call([*viewer, "--web-viewer", *map(str, files)])
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise TwinError(
            "no display here: use `twin view --web FILE` and open the printed address in a browser, "
            f"or copy {files[0]} to a machine with a screen and run `rerun {files[0].name}`"
        )
    return subprocess.call([*viewer, *map(str, files)])


def cmd_inspect(args: argparse.Namespace) -> int:
    from twin.playback import read_recording

    rec = read_recording(args.rrd)
    scen = rec.scenario
    console.print(f"[bold]{args.rrd}[/bold]: scenario {scen.get('name', '?')!r} — {scen.get('description', '')}")
    if scen:
        ctrl, plant = scen.get("controller", {}), scen.get("plant", {})
        console.print(
            f"  controller {ctrl.get('kind')}, Ts {ctrl.get('ts')} s, horizon {ctrl.get('horizon')}; "
            f"plant {plant.get('kind')}; seed {scen.get('seed')}"
        )
    console.print(f"  default blueprint: {'yes' if rec.has_blueprint else 'no'}")
    if rec.metrics:
        console.print(metrics_table("metrics", {"run": rec.metrics}))
    table = Table(title="contents")
    for col in ("entity", "rows", "kind", "components"):
        table.add_column(col)
    for path, info in sorted(rec.entities.items()):
        if path.startswith("/__"):
            continue
        comps = sorted({c.split(":")[0] for c in info.components})
        table.add_row(
            path, str(info.rows), "static" if info.static and not info.timelines else "per step", ", ".join(comps)
        )
    console.print(table)
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from twin.figures import write_figures

    written = write_figures(args.run_dir, field_step=args.step)
    console.print("wrote " + ", ".join(map(str, written)))
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from twin.sweep import dask_engine, load_sweep, local_engine, run_sweep

    if args.workers < 1:
        raise TwinError(f"--workers {args.workers}: allowed: an integer ≥ 1")
    if args.scheduler and args.engine != "dask":
        raise TwinError("--scheduler: only with --engine dask")
    sweep = load_sweep(args.sweep_file)
    engine = local_engine(args.workers) if args.engine == "local" else dask_engine(args.workers, args.scheduler)
    console.print(
        f"sweep {sweep.name!r}: {len(sweep.variants)} variants of {sweep.base!r} on {args.engine} "
        f"({args.workers} workers)"
    )
    columns = (TextColumn("[bold]variants"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=err_console, transient=True) as bar:
        task = bar.add_task("variants", total=len(sweep.variants))
        rows = run_sweep(
            sweep,
            args.out,
            engine,
            keep_rrd=args.rrd,
            progress=lambda done, total: bar.update(task, completed=done, total=total),
        )
    _print_sweep_summary(args.out)
    failed = [r for r in rows if r["status"] != "ok"]
    console.print(f"wrote {args.out}/results.csv, summary.json, plots/; {len(failed)} of {len(rows)} variants not ok")
    return 0


def _print_sweep_summary(out: Path) -> None:
    import json

    summary = json.loads((out / "summary.json").read_text())
    for axis, groups in summary["axes"].items():
        present = next(iter(groups.values()), {})
        metrics = [m for m in ("rms_pos", "slip_rms") if m in present] or [m for m in present if m != "n"][:2]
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
        console.print(f"throughput: {summary['throughput_per_min']:.1f} variants/min ({summary['ran']} run now)")


def cmd_bench(args: argparse.Namespace) -> int:
    from twin.bench import main as bench

    bench(args.out)
    return 0


COMMANDS = {
    "bench": cmd_bench,
    "sweep": cmd_sweep,
    "run": cmd_run,
    "compare": cmd_compare,
    "model": cmd_model,
    "view": cmd_view,
    "inspect": cmd_inspect,
    "plot": cmd_plot,
}


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    logging.basicConfig(format="warning: %(message)s", level=logging.WARNING)
    try:
        return COMMANDS[args.command](args)
    except TwinError as exc:
        err_console.print(f"[red]error:[/red] {exc}", highlight=False, soft_wrap=True)
        return 2
    except KeyboardInterrupt:
        err_console.print("interrupted")
        return 130


if __name__ == "__main__":
    sys.exit(main())
