"""`twin view`, `twin inspect`, `twin plot`: looking at runs that are done."""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

from rich.table import Table
from rich.text import Text

from twin.cli.console import console, info
from twin.errors import TwinError
from twin.outputs.report import metrics_table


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
    from twin.outputs.playback import read_recording

    rec = read_recording(args.rrd)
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
    written = write_figures(args.run_dir, field_step=args.step)
    info("wrote " + ", ".join(map(str, written)))
    return 0
