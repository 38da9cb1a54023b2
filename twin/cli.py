"""The `twin` command line: run, compare."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from twin.errors import TwinError
from twin.output import write_atomic, write_json, write_result
from twin.scenario import Scenario, load_scenario
from twin.sim import Result, run

DEFAULT_SCENARIO = "conveyor"
console = Console()
err_console = Console(stderr=True)

# Table II rows: (label, metrics key)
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


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="twin", description="Conveyor Twin: MPC on a smart roller conveyor.")
    sub = parser.add_subparsers(dest="command", required=True)
    p_run = sub.add_parser("run", help="run one scenario and write metrics.json and trace.csv")
    _add_scenario_args(p_run)
    p_run.add_argument("--controller", choices=("lmpc", "nmpc"), help="controller (default: the scenario's)")
    p_run.add_argument("--out", type=Path, help="output folder (default: runs/<scenario>-<controller>-<plant>)")
    p_run.add_argument("--quiet", action="store_true", help="no progress bar or table")
    p_cmp = sub.add_parser(
        "compare", help="run LMPC and NMPC on the kinematic and the contact plant; print Table II side by side"
    )
    _add_scenario_args(p_cmp)
    p_cmp.add_argument("--out", type=Path, help="output folder (default: runs/<scenario>-compare)")
    p_model = sub.add_parser("model", help="export the scenario's generated MJCF")
    _add_scenario_args(p_model)
    p_model.add_argument("-o", "--output", type=Path, required=True, help="MJCF file to write")
    return parser


def _seed(args: argparse.Namespace) -> list[str]:
    return [f"seed={args.seed}"] if args.seed is not None else []


def _scenario_overrides(args: argparse.Namespace, *extra: str) -> list[str]:
    overrides = [*args.overrides, *_seed(args)]
    if args.plant:
        overrides.append(f'plant.kind="{args.plant}"')
    overrides.extend(extra)
    return overrides


def _run_with_progress(scenario: Scenario, *, quiet: bool, label: str) -> Result:
    if quiet:
        return run(scenario)
    columns = (
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("steps"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=err_console, transient=True) as bar:
        task = bar.add_task(label, total=None)
        return run(scenario, progress=lambda done, total: bar.update(task, completed=done, total=total))


def _fmt(value: float | int) -> str:
    return f"{value:d}" if isinstance(value, int) else f"{value:.4g}"


def _metrics_table(title: str, results: dict[str, Result]) -> Table:
    table = Table(title=title)
    table.add_column("Perf. index")
    for name in results:
        table.add_column(name, justify="right")
    for label, key in TABLE_II + EXTRA_ROWS:
        table.add_row(label, *(_fmt(r.metrics[key]) for r in results.values()))
    table.add_row(
        "step time median / p95 (ms)",
        *(f"{r.metrics['step_ms']['median']:.3f} / {r.metrics['step_ms']['p95']:.3f}" for r in results.values()),
    )
    for label, key in CONTACT_ROWS:
        if any(key in r.metrics for r in results.values()):
            table.add_row(label, *(_fmt(r.metrics[key]) if key in r.metrics else "—" for r in results.values()))
    table.add_row("real-time factor", *(f"{r.metrics['rtf']:.1f}" for r in results.values()))
    table.add_row("status", *(r.metrics["status"] for r in results.values()))
    return table


def cmd_run(args: argparse.Namespace) -> int:
    extra = [f'controller.kind="{args.controller}"'] if args.controller else []
    scenario = load_scenario(args.scenario, _scenario_overrides(args, *extra))
    label = f"{scenario.name}: {scenario.controller.kind} on {scenario.plant.kind}"
    result = _run_with_progress(scenario, quiet=args.quiet, label=label)
    out = args.out or Path("runs") / f"{scenario.name}-{scenario.controller.kind}-{scenario.plant.kind}"
    write_result(out, result)
    if not args.quiet:
        console.print(_metrics_table(label, {scenario.controller.kind.upper(): result}))
        console.print(f"wrote {out}/metrics.json, {out}/trace.csv")
    return 0 if result.metrics["status"] == "ok" else 1


def cmd_compare(args: argparse.Namespace) -> int:
    """Both controllers on both plants (or on the one `--plant` names), each run in its own folder."""
    plants = (args.plant,) if args.plant else ("kinematic", "contact")
    results: dict[str, Result] = {}
    name = args.scenario
    for plant in plants:
        for kind in ("lmpc", "nmpc"):
            extra = (f'controller.kind="{kind}"', f'plant.kind="{plant}"')
            scenario = load_scenario(args.scenario, [*args.overrides, *_seed(args), *extra])
            name = scenario.name
            label = f"{kind.upper()} {plant}"
            results[label] = _run_with_progress(scenario, quiet=False, label=f"{scenario.name}: {label}")
    out = args.out or Path("runs") / f"{name}-compare"
    for label, result in results.items():
        write_result(out / label.lower().replace(" ", "-"), result)
    write_json(out / "compare.json", {label: r.metrics for label, r in results.items()})
    console.print(_metrics_table(f"{name}: Table II layout, kinematic vs contact", results))
    console.print(f"wrote {out}/compare.json and one folder per run")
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


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return {"run": cmd_run, "compare": cmd_compare, "model": cmd_model}[args.command](args)
    except TwinError as exc:
        err_console.print(f"[red]error:[/red] {exc}", highlight=False, soft_wrap=True)
        return 2
    except KeyboardInterrupt:
        err_console.print("interrupted")
        return 130


if __name__ == "__main__":
    sys.exit(main())
