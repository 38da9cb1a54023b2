"""What a run leaves behind: trace, metrics, run files, the Rerun recording, playback, figures, reports.

`save(result, out_dir)` writes the same files as `twin run`: metrics.json, trace.csv,
scenario.json and run.rrd (each to a temporary name, then renamed into place).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from twin.outputs.files import check_output_dir, write_atomic, write_json

if TYPE_CHECKING:
    from twin.loop import Result

RUN_FILES = ("metrics.json", "trace.csv", "scenario.json", "run.rrd", "traceback.txt")


def save(result: Result, out_dir: Path | str, *, rrd: bool = True, rrd_path: Path | None = None) -> list[Path]:
    """Write the run's files into `out_dir`; returns the paths written.

    The metrics, trace and scenario come first, so a recording that cannot be written never costs
    them. A run.rrd left by an earlier run in the folder is removed when `rrd` is false, and
    traceback.txt (the traceback of an unexpected error) is written only when there was one.
    """
    out = Path(out_dir)
    check_output_dir(out, "out_dir")
    write_json(out / "metrics.json", result.metrics)
    write_json(out / "scenario.json", result.scenario.to_dict())
    write_atomic(out / "trace.csv", result.trace.write_csv)
    written = [out / "metrics.json", out / "trace.csv", out / "scenario.json"]
    if result.error:
        write_atomic(out / "traceback.txt", lambda tmp: tmp.write_text(result.error or ""))
        written.append(out / "traceback.txt")
    else:
        (out / "traceback.txt").unlink(missing_ok=True)
    path = rrd_path or out / "run.rrd"
    if rrd:
        write_recording(result, path)
        written.append(path)
    elif rrd_path is None:
        path.unlink(missing_ok=True)  # not this run's recording
    return written


def write_recording(result: Result, path: Path, *, recording_id: str | None = None) -> None:
    """The run as a Rerun recording at `path` (written to a temporary name and renamed)."""
    from twin.outputs.recorder import RerunRecorder

    recorder = RerunRecorder(path=path, recording_id=recording_id or path.parent.name)
    recorder.begin(result.setup, result.scene, camera=bool(result.log.frames))
    recorder.end(result.trace, result.log, result.metrics)
