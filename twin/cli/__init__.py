"""The `twin` command line: run, compare, model, view, inspect, plot, sweep, evaluate, serve, bench.

Exit codes: 0 ok; 1 a run that stopped early (its outputs are kept, the status is in
metrics.json); 2 bad input, checked before any work (one line naming the key, file or option);
3 a --strict run whose solve failed; 4 an internal error (a bug: the traceback is saved);
130 stopped by Ctrl-C before anything ran.
"""

from __future__ import annotations

import os

# the Rerun SDK's own log lines (read when it is first imported); its errors reach us as exceptions
os.environ.setdefault("RUST_LOG", "off")

import argparse
import logging
import sys
import tempfile
import traceback
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from twin.cli import codes
from twin.cli.batch import cmd_bench, cmd_sweep
from twin.cli.console import error, warn
from twin.cli.evaluation import cmd_evaluate
from twin.cli.runs import check_positive_fps, cmd_compare, cmd_model, cmd_run
from twin.cli.serving import check_rate, cmd_serve
from twin.cli.viewing import cmd_inspect, cmd_plot, cmd_view
from twin.errors import TwinError, TwinWarning, WriteError
from twin.interrupt import Interrupted
from twin.outputs.files import overlong_name
from twin.registry import CONTROLLERS, PLANTS
from twin.scenario import DEFAULT_SCENARIO
from twin.serve import CONTROLS


def _path(text: str) -> Path:
    """argparse type of every path option: a non-empty path whose every name fits a filesystem.

    argparse would read "" as the current folder; a name over 255 bytes fails only when written.
    """
    if not text.strip():
        raise argparse.ArgumentTypeError("'': allowed: a path")
    path = Path(text)
    too_long = overlong_name(path)
    if too_long:
        raise argparse.ArgumentTypeError(too_long)
    return path


class _Parser(argparse.ArgumentParser):
    """argparse with its errors as one `error:` line (exit 2) instead of a usage block."""

    def error(self, message: str) -> NoReturn:
        error(f"{message} (see: {self.prog} --help)")
        raise SystemExit(codes.BAD_INPUT)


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
    p.add_argument("--plant", choices=PLANTS.names, help="plant to drive (default: the scenario's; twin compare: both)")


def _add_recording_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--no-rrd", action="store_true", help="write no Rerun recording")
    p.add_argument(
        "--connect", metavar="URL", help="also stream live to a viewer, e.g. rerun+http://127.0.0.1:9876/proxy"
    )
    p.add_argument("--spawn", action="store_true", help="also start a Rerun viewer and stream to it live")
    p.add_argument(
        "--render",
        type=check_positive_fps,
        nargs="?",
        const=10.0,
        metavar="FPS",
        help="add MuJoCo camera frames to the recording (contact plant; default 10 frames/s)",
    )
    p.add_argument("--plots", action="store_true", help="also write the PNG figures of `twin plot`")


def parser() -> argparse.ArgumentParser:
    from twin import __version__

    top = _Parser(prog="twin", description="Conveyor Twin: MPC on a smart roller conveyor.")
    top.add_argument("--version", action="version", version=f"twin {__version__}")
    sub = top.add_subparsers(dest="command", required=True)
    p_run = sub.add_parser("run", help="run one scenario: metrics.json, trace.csv, scenario.json and run.rrd")
    _add_scenario_args(p_run)
    p_run.add_argument("--controller", choices=CONTROLLERS.names, help="controller (default: the scenario's)")
    p_run.add_argument("--out", type=_path, help="output folder (default: runs/<scenario>-<controller>-<plant>)")
    p_run.add_argument("--rrd", type=_path, metavar="PATH", help="recording file (default: OUT/run.rrd)")
    _add_recording_args(p_run)
    p_run.add_argument("--quiet", action="store_true", help="no progress bar or table")
    p_run.add_argument("--strict", action="store_true", help="end the run at the first failed solve (exit code 3)")
    p_cmp = sub.add_parser("compare", help="every controller on the kinematic and the contact plant, side by side")
    _add_scenario_args(p_cmp)
    p_cmp.add_argument("--out", type=_path, help="output folder (default: runs/<scenario>-compare)")
    p_cmp.add_argument(
        "--models",
        action="store_true",
        help="also every parcel model and dynamics (unicycle|holonomic × kinematic|friction) for each controller",
    )
    _add_recording_args(p_cmp)
    p_model = sub.add_parser("model", help="export the scenario's generated MJCF")
    _add_scenario_args(p_model)
    p_model.add_argument("-o", "--output", type=_path, required=True, help="MJCF file to write")
    p_view = sub.add_parser("view", help="open recordings (files or run folders) in the Rerun viewer")
    p_view.add_argument("paths", nargs="+", type=_path)
    p_view.add_argument("--web", action="store_true", help="serve the web viewer instead of opening a window")
    p_view.add_argument("--bind", default="127.0.0.1", help="address the web viewer listens on (default: %(default)s)")
    p_view.add_argument("--port", type=int, default=9090, help="web page port (default: %(default)s)")
    p_view.add_argument(
        "--grpc-port", type=int, default=9876, help="port the page loads the data from (default: %(default)s)"
    )
    p_view.add_argument("--open", action="store_true", help="also open a browser on this machine")
    p_inspect = sub.add_parser("inspect", help="print a recording's scenario, metrics and contents")
    p_inspect.add_argument("rrd", type=_path)
    p_plot = sub.add_parser("plot", help="write PNG figures (Fig. 3/4/5 layout) from a run folder")
    p_plot.add_argument("run_dir", type=_path)
    p_plot.add_argument("--step", type=int, help="control step of the roller-field figure (default: sharpest turn)")
    p_plot.add_argument("--format", default="png", help="png (default), pdf or svg")
    p_plot.add_argument("--dpi", type=int, default=110, help="resolution of raster figures (default: %(default)s)")
    p_sweep = sub.add_parser("sweep", help="run many scenario variants (axes and random draws) in parallel")
    p_sweep.add_argument("sweep_file", metavar="SWEEP", help="a sweep TOML file or a built-in sweep name")
    p_sweep.add_argument("--out", type=_path, required=True, help="output folder (re-running resumes)")
    p_sweep.add_argument("--engine", choices=("local", "dask"), default="local", help="default: %(default)s")
    p_sweep.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel runs (default: cores)")
    p_sweep.add_argument("--scheduler", metavar="ADDRESS", help="join this Dask scheduler (--engine dask)")
    p_sweep.add_argument("--rrd", action="store_true", help="keep a recording per variant")
    p_eval = sub.add_parser("evaluate", help="score a policy (mpc, zero, module:callable) in a Gymnasium env")
    p_eval.add_argument("policy", help="mpc | zero | module:callable (called with the env, returns obs -> action)")
    p_eval.add_argument("--env", default="twin/Tracking-v0", help="environment id (default: %(default)s)")
    p_eval.add_argument("--episodes", type=int, default=1, help="episodes, seeded seed, seed + 1, ... (default: 1)")
    p_eval.add_argument(
        "--option",
        dest="options",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="an environment option (constructor keyword), VALUE read as TOML, e.g. --option normalize=true",
    )
    p_eval.add_argument("--out", type=_path, metavar="FILE.json", help="also write every episode and the means as JSON")
    _add_scenario_args(p_eval)
    p_eval.set_defaults(scenario=None)  # the environment's own: conveyor (Tracking-v0), singulate (Flow-v0)
    p_serve = sub.add_parser("serve", help="serve the twin over OPC UA for a PLC or any client (virtual commissioning)")
    _add_scenario_args(p_serve)
    p_serve.add_argument(
        "--endpoint", default="opc.tcp://127.0.0.1:4840", help="where to listen (default: %(default)s, loopback)"
    )
    p_serve.add_argument(
        "--mode",
        choices=("lockstep", "realtime"),
        default="lockstep",
        help="lockstep: time advances only in Step(n); realtime: at --rate x wall-clock time (default: %(default)s)",
    )
    p_serve.add_argument(
        "--rate", type=check_rate, help="realtime: simulated seconds per wall-clock second (default 1)"
    )
    p_serve.add_argument(
        "--control",
        choices=CONTROLS,
        default="internal",
        help="internal: the scenario's controllers; external: the client writes Commands/<slot>; "
        "cells: the client writes every cell's setpoints to Cells (default: %(default)s)",
    )
    p_serve.add_argument(
        "--controller", choices=CONTROLLERS.names, help="internal control: controller (default: the scenario's)"
    )
    p_serve.add_argument("--out", type=_path, help="output folder (default: runs/<scenario>-serve-<control>-<plant>)")
    p_serve.add_argument("--no-rrd", action="store_true", help="write no Rerun recording")
    p_serve.add_argument(
        "--users",
        type=_path,
        metavar="FILE",
        help="a TOML [users] table: name = password; anonymous clients then only read",
    )
    p_serve.add_argument(
        "--cert", type=_path, help="server certificate (DER or PEM): offer only Basic256Sha256 sign and encrypt"
    )
    p_serve.add_argument("--key", type=_path, help="the certificate's private key (PEM)")
    p_serve.add_argument(
        "--make-cert", type=_path, metavar="DIR", help="write a self-signed certificate and key into DIR, then exit"
    )
    p_bench = sub.add_parser("bench", help="time the controllers (with peers) and the contact twin")
    p_bench.add_argument("--out", type=_path, default=Path("bench.json"), help="JSON results (default: %(default)s)")
    return top


COMMANDS = {
    "run": cmd_run,
    "compare": cmd_compare,
    "model": cmd_model,
    "view": cmd_view,
    "inspect": cmd_inspect,
    "plot": cmd_plot,
    "sweep": cmd_sweep,
    "bench": cmd_bench,
    "evaluate": cmd_evaluate,
    "serve": cmd_serve,
}


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """TwinWarnings as one `warning:` line; everything else as Python prints it."""
    if issubclass(category, TwinWarning):
        warn(str(message))
    else:
        _default_showwarning(message, category, filename, lineno, file, line)


_default_showwarning = warnings.showwarning


def _internal_error() -> int:
    """An exception nobody expected: one line, and the traceback in a file to attach to a report."""
    fd, path = tempfile.mkstemp(prefix="twin-traceback-", suffix=".txt")
    with os.fdopen(fd, "w") as fh:
        fh.write(traceback.format_exc())
    exc = sys.exc_info()[1]
    error(f"internal error ({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}); traceback in {path}")
    return codes.INTERNAL


def main(argv: Sequence[str] | None = None) -> int:
    """Parse, dispatch, and turn every expected failure into its exit code and one line."""
    try:
        args = parser().parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    logging.basicConfig(format="warning: %(message)s", level=logging.WARNING)
    with warnings.catch_warnings():
        warnings.simplefilter("always", TwinWarning)  # the CLI always shows a scenario's warnings
        warnings.showwarning = _show_warning
        return _dispatch(args)


def _dispatch(args: argparse.Namespace) -> int:
    try:
        return COMMANDS[args.command](args)
    except WriteError as exc:
        error(f"{exc}; the outputs are incomplete")
        return codes.STOPPED
    except TwinError as exc:
        error(str(exc))
        return codes.BAD_INPUT
    except (KeyboardInterrupt, Interrupted) as exc:
        error(f"interrupted{f': {exc}' if str(exc) else ''}; nothing was written")
        return codes.INTERRUPTED
    except Exception:
        return _internal_error()
    finally:
        warnings.showwarning = _default_showwarning
