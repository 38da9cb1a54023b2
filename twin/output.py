"""Writing a run's files; every file is written to a temporary name and renamed into place."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from twin.sim import Result


def write_atomic(path: Path, write: Callable[[Path], None]) -> None:
    """Call `write(tmp)` on a temporary file beside `path`, then rename it: readers never see half a file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the file the usual permissions
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, lambda tmp: tmp.write_text(json.dumps(data, indent=2) + "\n"))


def write_result(out_dir: Path, result: Result) -> None:
    """`metrics.json`, `trace.csv` and `scenario.json` (the validated scenario) in `out_dir`."""
    write_json(out_dir / "metrics.json", result.metrics)
    write_json(out_dir / "scenario.json", result.scenario.to_dict())
    write_atomic(out_dir / "trace.csv", result.trace.write_csv)
