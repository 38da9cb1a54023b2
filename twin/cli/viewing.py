"""`twin view`, `twin inspect`, `twin plot`: looking at runs that are done."""

from __future__ import annotations

import argparse
import contextlib
import ipaddress
import os
import shutil
import signal
import socket
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

from rich.table import Table
from rich.text import Text

from twin.cli.console import console, info
from twin.errors import TwinError
from twin.interrupt import die_with_parent
from twin.outputs.report import metrics_table


def _recordings(paths: Sequence[Path]) -> list[Path]:
    """The recording files named (a folder: every .rrd under it), each checked to be a Rerun file."""
    from twin.outputs.playback import check_rrd_header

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
    for file in files:
        check_rrd_header(file)
    return files


def web_viewer_command(
    viewer: list[str], files: list[Path], *, bind: str, port: int, grpc_port: int, open_browser: bool
) -> list[str]:
    """The Rerun command serving `files` to a browser on `bind` (the web page on `port`, its data on `grpc_port`)."""
    mode = "--web-viewer" if open_browser else "--serve-web"  # --web-viewer also opens a browser
    ports = ["--bind", bind, "--web-viewer-port", str(port), "--port", str(grpc_port)]
    return [*viewer, mode, *ports, *map(str, files)]


def web_viewer_url(bind: str, port: int, grpc_port: int) -> str:
    """The one address to open: the web page, told where its data is."""
    host = "127.0.0.1" if bind in ("0.0.0.0", "::") else bind
    return f"http://{host}:{port}/?url=rerun%2Bhttp%3A%2F%2F{host}%3A{grpc_port}%2Fproxy"


def _viewer() -> list[str]:
    """The Rerun viewer's own binary when the wheel bundles it, so that nothing stands between twin and it.

    The `rerun` launcher would start the binary as its child, which outlives the launcher when twin is killed.
    """
    try:
        import rerun_cli

        binary = Path(rerun_cli.__file__).with_name("rerun")
        if binary.is_file() and os.access(binary, os.X_OK):
            return [str(binary)]
    except ImportError:
        pass
    return [sys.executable, "-m", "rerun"] if shutil.which("rerun") is None else [str(shutil.which("rerun"))]


def _bind_address(bind: str) -> str:
    """--bind as the IP address the server is given (`localhost` is 127.0.0.1); refused unless an IP address."""
    address = "127.0.0.1" if bind == "localhost" else bind
    try:
        ipaddress.ip_address(address)
    except ValueError:
        raise TwinError(f"--bind {bind!r}: allowed: an IP address, e.g. 127.0.0.1 or 0.0.0.0, or localhost") from None
    return address


def _check_port_free(bind: str, port: int, option: str) -> None:
    """Refuse a port something already listens on, before the server is started (it would fail without a word)."""
    family = socket.AF_INET6 if ":" in bind else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as a server binds: TIME_WAIT is no conflict
        try:
            probe.bind((bind, port))
        except OSError as exc:
            raise TwinError(
                f"{option} {port}: {bind}:{port} cannot be used ({exc.strerror}); allowed: a free port"
            ) from None


def _stop_on_sigterm(signum: int, frame: object) -> None:
    raise KeyboardInterrupt  # SIGTERM stops the server as Ctrl-C does


def _serve(command: list[str]) -> int:
    """Run the viewer server until it ends, or until twin is stopped (Ctrl-C, SIGTERM): then stop it too."""
    # its own process group (a terminal's Ctrl-C reaches twin, which stops it), and it dies with twin
    proc = subprocess.Popen(command, start_new_session=True, preexec_fn=lambda: die_with_parent(signal.SIGTERM))
    previous = signal.signal(signal.SIGTERM, _stop_on_sigterm)
    try:
        return proc.wait()
    except KeyboardInterrupt:
        info("stopping the viewer server")
        return 0
    finally:
        signal.signal(signal.SIGTERM, previous)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)


def cmd_view(args: argparse.Namespace) -> int:
    """Open one or several recordings in the Rerun viewer (several appear side by side in its list)."""
    files = _recordings(args.paths)
    viewer = _viewer()
    if args.web:
        for option, port in (("--port", args.port), ("--grpc-port", args.grpc_port)):
            if not 1 <= port <= 65535:
                raise TwinError(f"{option} {port}: allowed: 1..65535")
        bind = _bind_address(args.bind)
        if args.port == args.grpc_port:
            raise TwinError(f"--port {args.port}: the same as --grpc-port; allowed: two different ports")
        _check_port_free(bind, args.port, "--port")
        _check_port_free(bind, args.grpc_port, "--grpc-port")
        command = web_viewer_command(
            viewer, files, bind=bind, port=args.port, grpc_port=args.grpc_port, open_browser=args.open
        )
        url = web_viewer_url(bind, args.port, args.grpc_port)
        info(f"serving {len(files)} recording(s) on {bind}; open {url}")
        if bind in ("127.0.0.1", "::1"):
            tunnel = f"-L {args.port}:127.0.0.1:{args.port} -L {args.grpc_port}:127.0.0.1:{args.grpc_port}"
            info(f"from another machine: ssh {tunnel} THIS_HOST, then open the same address there")
        info("Ctrl-C stops the server")
        return _serve(command)
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise TwinError(
            "no display here: use `twin view --web FILE` and open the printed address in a browser, "
            f"or copy {files[0]} to a machine with a screen and run `rerun {files[0].name}`"
        )
    return subprocess.call([*viewer, *map(str, files)])


def cmd_inspect(args: argparse.Namespace) -> int:
    from twin.outputs.playback import read_recording

    path = args.rrd / "run.rrd" if args.rrd.is_dir() else args.rrd  # a run folder: its recording
    rec = read_recording(path)
    scen = rec.scenario
    info(f"{args.rrd}: scenario {scen.get('name', '?')!r} — {scen.get('description', '')}")
    if scen:
        ctrl, plant = scen.get("controller", {}), scen.get("plant", {})
        info(
            f"  controller {ctrl.get('kind')}, Ts {ctrl.get('ts')} s, horizon {ctrl.get('horizon')}; "
            f"plant {plant.get('kind')}; seed {scen.get('seed')}"
        )
    info(f"  default blueprint: {'yes' if rec.has_blueprint else 'no'}")
    if rec.metrics:
        console.print(metrics_table("metrics", {"run": rec.metrics}))
    table = Table(title="contents")
    for col in ("entity", "rows", "kind", "components"):
        table.add_column(col)
    for path, entity in sorted(rec.entities.items()):
        if path.startswith("/__"):
            continue
        comps = sorted({c.split(":")[0] for c in entity.components})
        kind = "static" if entity.static and not entity.timelines else "per step"
        table.add_row(Text(path), str(entity.rows), kind, ", ".join(comps))
    console.print(table)
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from twin.outputs.figures import write_figures

    if args.step is not None and args.step < 0:
        raise TwinError(f"--step {args.step}: allowed: a control step ≥ 0")
    written = write_figures(args.run_dir, field_step=args.step, fmt=args.format, dpi=args.dpi)
    info("wrote " + ", ".join(map(str, written)))
    return 0
