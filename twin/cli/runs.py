"""`twin run`, `twin compare`, `twin model`: one scenario, every controller × plant, the generated MJCF."""

from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path

from twin.cli import codes
from twin.cli.console import console, error, info, progress_bar
from twin.episode import Result
from twin.errors import TwinError, WriteError
from twin.interrupt import STOP, catching_stops
from twin.loop import run
from twin.outputs import save
from twin.outputs.files import check_output_dir, check_output_file, write_atomic, write_json
from twin.outputs.report import metrics_table, summary_table
from twin.registry import CONTROLLERS, MUJOCO_PLANTS, PLANTS
from twin.scenario import Scenario, load_scenario
from twin.setup import prepare
from twin.status import RunStatus

_CONNECT = re.compile(r"rerun\+https?://[^\s/:]+(:\d{1,5})?(/\S*)?")


def scenario_overrides(args: argparse.Namespace, **chosen: str | None) -> list[str]:
    """The `--set` overrides, then `--seed`, `--plant` and the command's own choices (kind = value)."""
    overrides = [*args.overrides, *([f"seed={args.seed}"] if args.seed is not None else [])]
    if args.plant:
        overrides.append(f'plant.kind="{args.plant}"')
    overrides += [f'{key.replace("_", ".")}="{value}"' for key, value in chosen.items() if value]
    return overrides


def check_recording_options(args: argparse.Namespace, scenario: Scenario) -> None:
    """Refuse recording options that cannot work or contradict each other, before any work."""
    live = bool(args.connect or args.spawn)
    if scenario.flow.on and (live or args.render is not None):
        option = "--render" if args.render is not None else "--connect/--spawn"
        raise TwinError(
            f"{option}: a flow run's recording is written when it ends, without camera frames; "
            "open its run.rrd with twin view"
        )
    if args.no_rrd and getattr(args, "rrd", None):
        raise TwinError("--rrd: given with --no-rrd; allowed: one of them")
    if args.render is not None:
        if args.no_rrd and not live:
            raise TwinError("--render: the frames go into the recording, and --no-rrd writes none")
        if scenario.plant.kind not in MUJOCO_PLANTS:
            raise TwinError("--render: camera frames need a MuJoCo plant; allowed: --plant surface or --plant contact")
        # headless machines render through EGL unless the user chose a backend; must precede `import mujoco`
        if not os.environ.get("DISPLAY") and "mujoco" not in sys.modules:
            os.environ.setdefault("MUJOCO_GL", "egl")
    if args.connect and not _CONNECT.fullmatch(args.connect):
        raise TwinError(f"--connect {args.connect!r}: allowed: a URL like rerun+http://127.0.0.1:9876/proxy")
    if args.spawn and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise TwinError("--spawn: no display here to open a viewer on; use --connect URL or open run.rrd later")


def live_recorder(args: argparse.Namespace, recording_id: str):
    """A recorder streaming to a live viewer (--connect/--spawn), or None: files are written by `save`."""
    if not (args.connect or args.spawn):
        return None
    from twin.outputs.recorder import RerunRecorder

    return RerunRecorder(connect=args.connect, spawn=args.spawn, recording_id=recording_id)


def _execute(
    scenario: Scenario, args: argparse.Namespace, out: Path, label: str, *, quiet: bool
) -> tuple[Result, list[Path]]:
    """Prepare (checks first), run with a progress bar, and save the run's files into `out`.

    Called inside the command's `catching_stops()`: a first Ctrl-C or SIGTERM, whenever it comes,
    ends the run at the next step and lets the save finish whole; the figures are then left out.
    """
    setup = prepare(scenario)
    name = out.name
    with progress_bar(label, quiet=quiet) as progress:
        result = run(
            setup,
            recorder=live_recorder(args, name),
            progress=progress,
            strict=getattr(args, "strict", False),
            render_fps=args.render if scenario.plant.kind in MUJOCO_PLANTS else None,
        )
    stopped_before = STOP.requested
    rrd_path = getattr(args, "rrd", None)
    written = save(result, out, rrd=not args.no_rrd, rrd_path=rrd_path)
    if STOP.requested and not stopped_before:
        info(f"{STOP.signal} while saving: the run had ended; its files are saved whole in {out}")
    if args.plots and STOP.requested:
        info("--plots: left out (stopped)")
    elif args.plots:
        from twin.outputs.figures import write_figures

        written += write_figures(out)
    return result, written


def exit_code(result: Result) -> int:
    status = result.outcome.status
    if status is RunStatus.OK:
        return codes.OK
    if status is RunStatus.SOLVER_FAILED and "--strict" in result.outcome.detail:
        return codes.STRICT
    if status is RunStatus.ERROR:
        return codes.INTERNAL
    return codes.STOPPED


def cmd_run(args: argparse.Namespace) -> int:
    scenario = load_scenario(args.scenario, scenario_overrides(args, controller_kind=args.controller))
    check_recording_options(args, scenario)
    name = f"{scenario.name}-{scenario.controller.kind}-{scenario.plant.kind}"
    out = args.out or Path("runs") / name
    check_output_dir(out, "--out")
    if args.rrd:
        check_output_file(args.rrd, "--rrd")
    ctrl = scenario.controller
    model = "" if (ctrl.model, ctrl.dynamics) == ("unicycle", "kinematic") else f" ({ctrl.model}, {ctrl.dynamics})"
    label = f"{scenario.name}: {ctrl.kind}{model} on {scenario.plant.kind}"
    with catching_stops():
        result, written = _execute(scenario, args, out, label, quiet=args.quiet)
    if not args.quiet:
        console.print(metrics_table(label, {scenario.controller.kind.upper(): result.metrics}))
        info("wrote " + ", ".join(map(str, written)))
    code = exit_code(result)
    if code:
        error_line = f"run stopped: {result.outcome.status}: {result.outcome.detail} (outputs up to there are saved)"
        if result.error:
            error_line += f"; traceback in {out / 'traceback.txt'}"
        error(error_line)
    return code


MODELS = (("unicycle", "kinematic"), ("holonomic", "kinematic"), ("unicycle", "friction"), ("holonomic", "friction"))


def cmd_compare(args: argparse.Namespace) -> int:
    """Every controller on every plant (or on the one `--plant` names), each run in its own folder.

    With `--models` every controller runs with every parcel model and dynamics too.
    """
    plants = (args.plant,) if args.plant else PLANTS.names
    chosen = {item.partition("=")[0].strip() for item in args.overrides}
    if "controller.kind" in chosen:
        raise TwinError("--set controller.kind: twin compare runs every controller; use twin run to pick one")
    if args.models and chosen & {"controller.model", "controller.dynamics"}:
        raise TwinError(
            "--set controller.model/dynamics: twin compare --models runs every model and dynamics itself; "
            "allowed: --models or those --set keys, not both"
        )
    models = MODELS if args.models else ((None, None),)
    first = load_scenario(args.scenario, scenario_overrides(args))
    if args.models and first.flow.on:
        raise TwinError("--models: a parcel flow runs the holonomic model only (its plans move parcels sideways)")
    if first.flow.on and first.flow.coordination == "mpc":
        raise TwinError(
            "flow.coordination = 'mpc': its separation constraints are the MPCs', and twin compare runs every "
            "controller (the feed-forward too); allowed: twin run, or flow.coordination = 'plans' with twin compare"
        )
    if args.render is not None and args.no_rrd and not (args.connect or args.spawn):
        raise TwinError("--render: the frames go into the recording, and --no-rrd writes none")
    out = args.out or Path("runs") / f"{first.name}-compare"
    check_output_dir(out, "--out")
    metrics: dict[str, dict] = {}
    code = 0
    with catching_stops():
        for plant in plants:
            for kind in CONTROLLERS.names:
                for model, dynamics in models:
                    overrides = scenario_overrides(
                        args,
                        plant_kind=plant,
                        controller_kind=kind,
                        controller_model=model,
                        controller_dynamics=dynamics,
                    )
                    scenario = load_scenario(args.scenario, overrides)
                    if plant in MUJOCO_PLANTS or args.render is None:
                        check_recording_options(args, scenario)
                    label = f"{kind.upper()} {f'{model}/{dynamics} ' if model else ''}{plant}"
                    folder = out / label.lower().replace(" ", "-").replace("/", "-")
                    result, _ = _execute(scenario, args, folder, f"{scenario.name}: {label}", quiet=False)
                    metrics[label] = result.metrics
                    code = max(code, exit_code(result))
                    if STOP.requested:
                        break
                if STOP.requested:
                    break
            if STOP.requested:
                break
        write_json(out / "compare.json", metrics)
    if args.models:
        console.print(summary_table(f"{first.name}: every controller × model × dynamics", metrics))
    else:
        plants_shown = f"{args.plant} plant" if args.plant else "kinematic vs contact"
        console.print(metrics_table(f"{first.name}: Table II layout, {plants_shown}", metrics))
    info(f"wrote {out}/compare.json and one folder per run")
    if not args.no_rrd:
        info(f"see the runs side by side: twin view {out}")
    if STOP.requested:
        error(f"compare stopped by {STOP.signal} after {len(metrics)} run(s); their outputs are saved")
        return codes.STOPPED
    return code


def cmd_model(args: argparse.Namespace) -> int:
    """Write the MJCF that a contact run of this scenario simulates."""
    from twin.conveyor.mjcf import build_spec
    from twin.plant.roller_bank import pooled_slots

    scenario = load_scenario(args.scenario, scenario_overrides(args))
    check_output_file(args.output, "-o/--output")
    setup = prepare(scenario)
    pool = pooled_slots(setup) if scenario.conveyor.rollers == "pool" else 0
    spec = build_spec(setup, pool=pool)
    spec.compile()  # the exported file must be a model MuJoCo accepts
    try:
        write_atomic(args.output, lambda tmp: tmp.write_text(spec.to_xml()))
    except OSError as exc:
        raise WriteError(f"{args.output}: writing the model failed ({exc.strerror or exc})") from None
    bodies = f"a pool of {pool} roller bodies" if pool else "a roller body per cell"
    info(f"wrote {args.output}: {len(setup.layout.centers)} cells, {bodies}, {len(setup.shapes)} parcel(s)")
    return 0


def check_positive_fps(text: str) -> float:
    """argparse type of --render: frames per second, a finite number > 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: frames per second > 0") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: frames per second > 0")
    return value
