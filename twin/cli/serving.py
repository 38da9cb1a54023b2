"""`twin serve`: the twin behind an OPC UA server, for a PLC or any client to drive (virtual commissioning)."""

from __future__ import annotations

import argparse
import asyncio
import math
import sys
import warnings
from pathlib import Path

from twin.cli.console import info, warn
from twin.cli.runs import exit_code, scenario_overrides
from twin.errors import TwinError, TwinWarning
from twin.interrupt import STOP, Interrupted, catching_stops
from twin.outputs import save
from twin.outputs.files import check_output_dir
from twin.scenario import load_scenario
from twin.setup import prepare
from twin.status import Outcome, RunStatus


def check_rate(text: str) -> float:
    """argparse type of --rate: a finite factor > 0 of wall-clock time."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: a number > 0") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: a number > 0")
    return value


def cmd_serve(args: argparse.Namespace) -> int:
    """Check every option, build the twin, serve it until stopped, then save the run's files as `twin run` does."""
    try:
        from twin.serve.engine import Engine
        from twin.serve.security import load_users, make_certificate, parse_endpoint
        from twin.serve.server import ServeOptions, pacing_metrics, serve
    except ImportError as exc:
        raise TwinError(f"twin serve needs the serve extra: pip install 'conveyor-twin[serve]' ({exc})") from None
    if args.make_cert is not None:
        host = parse_endpoint(args.endpoint)[0]
        cert, key = make_certificate(args.make_cert, host)
        info(f"wrote {cert} and {key} (self-signed, for --cert and --key)")
        return 0
    host, port, loopback = parse_endpoint(args.endpoint)
    if args.rate is not None and args.mode != "realtime":
        raise TwinError("--rate: paces --mode realtime; a lockstep twin steps when a client calls Step(n)")
    if (args.cert is None) != (args.key is None):
        raise TwinError("--cert and --key: allowed: both (the certificate and its private key) or neither")
    for option, path in (("--cert", args.cert), ("--key", args.key)):
        if path is not None and not path.is_file():
            raise TwinError(f"{option} {path}: no such file")
    if args.control != "internal" and args.controller:
        raise TwinError(f"--controller: with --control {args.control} the client commands; allowed: --control internal")
    users = load_users(args.users) if args.users is not None else None
    scenario = load_scenario(args.scenario, scenario_overrides(args, controller_kind=args.controller))
    out = args.out or Path("runs") / f"{scenario.name}-serve-{args.control}-{scenario.plant.kind}"
    check_output_dir(out, "--out")
    if not loopback:
        warn(f"--endpoint {args.endpoint}: not a loopback address, so other machines can reach the twin")
    if users and args.cert is None and not loopback:
        warn("--users without --cert: passwords cross the network unencrypted")
    options = ServeOptions(host, port, args.mode == "realtime", args.rate or 1.0, users, args.cert, args.key)
    with catching_stops():
        setup = prepare(scenario)
        for message in setup.warnings:
            warnings.warn(message, TwinWarning, stacklevel=2)
        engine = Engine(setup, control=args.control)
        if STOP.requested:
            raise Interrupted(f"stopped by {STOP.signal} before serving began")

    def ready(endpoint: str) -> None:
        print(
            f"serving {endpoint} ({args.mode}, {args.control} control): {scenario.name} on {scenario.plant.kind}",
            flush=True,
        )

    runner = asyncio.run(serve(engine, options, ready=ready))
    if not engine.done:
        engine.episode.stop(Outcome(RunStatus.INTERRUPTED, f"serving ended at t = {engine.sim_time:.2f} s"))
    result = engine.result(controller="opcua" if engine.external else None)
    for message in result.metrics["warnings"][len(setup.warnings) :]:
        warnings.warn(message, TwinWarning, stacklevel=2)
    result.metrics["serve"] = pacing_metrics(runner)
    written = save(result, out, rrd=not args.no_rrd)
    info("wrote " + ", ".join(map(str, written)))
    sys.stdout.flush()
    return exit_code(result)
