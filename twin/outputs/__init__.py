"""What a run leaves behind: trace, metrics, run files, the Rerun recording, playback, figures, reports.

`save(result, out_dir)` writes the same files as `twin run`: metrics.json, trace.csv,
scenario.json and run.rrd (each to a temporary name, then renamed into place).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import TwinError, WriteError
from twin.flow.record import write_flow_csv
from twin.outputs.files import check_free_space, check_output_dir, write_atomic, write_json

if TYPE_CHECKING:
    from twin.loop import Result

RUN_FILES = ("metrics.json", "trace.csv", "scenario.json", "run.rrd", "traceback.txt", "flow.csv")


def save(result: Result, out_dir: Path | str, *, rrd: bool = True, rrd_path: Path | None = None) -> list[Path]:
    """Write the run's files into `out_dir`; returns the paths written.

    The trace, scenario and metrics come first (metrics.json last of them, so a folder holding it
    holds a whole run), then the recording, which therefore never costs them; a failed write
    raises WriteError. A run.rrd left by an earlier run in the folder is removed when `rrd` is false, and
    traceback.txt (the traceback of an unexpected error) is written only when there was one.
    """
    from twin.loop import Result

    if not isinstance(result, Result):
        raise TwinError(f"save: expected the Result of twin.run, got {type(result).__name__}")
    if not isinstance(out_dir, (str, Path)):
        raise TwinError(f"save: out_dir {out_dir!r}: expected a folder path")
    out = Path(out_dir)
    check_output_dir(out, "out_dir")
    try:
        write_atomic(out / "trace.csv", result.trace.write_csv)
        if result.flow is not None:
            write_atomic(out / "flow.csv", lambda tmp: write_flow_csv(result.flow.records, tmp))
        write_json(out / "scenario.json", result.scenario.to_dict())
        write_json(out / "metrics.json", result.metrics)  # last: a folder with metrics.json holds a whole run
    except OSError as exc:
        raise WriteError(f"{out}: writing the run's files failed ({exc.strerror or exc})") from None
    written = [out / "metrics.json", out / "trace.csv", out / "scenario.json"]
    if result.flow is not None:
        written.insert(2, out / "flow.csv")
    else:
        (out / "flow.csv").unlink(missing_ok=True)  # not this run's
    if result.error:
        write_atomic(out / "traceback.txt", lambda tmp: tmp.write_text(result.error or ""))
        written.append(out / "traceback.txt")
    else:
        (out / "traceback.txt").unlink(missing_ok=True)
    path = rrd_path or out / "run.rrd"
    if rrd:
        # about 2.2 kB per step and parcel (0.86 MB for the default run), twice over for safety
        needed = 2 * 2200 * result.trace.steps * max(result.trace.n_parcels, 1) + 2**20
        check_free_space(path.parent, needed, str(path))
        write_recording(result, path)
        written.append(path)
    elif rrd_path is None:
        path.unlink(missing_ok=True)  # not this run's recording
    return written


def write_recording(result: Result, path: Path, *, recording_id: str | None = None) -> None:
    """The run as a Rerun recording at `path` (written to a temporary name and renamed)."""
    from twin.outputs.recorder import RerunRecorder

    if result.flow is not None:
        from twin.flow.recording import write_flow_recording

        write_flow_recording(result, path)
        return
    slip = result.trace.slip[len(result.trace.slip) // 20 :]  # past the start-up spike
    slip_range = (0.0, max(float(np.percentile(slip, 99.5)) * 1.3, 1e-6)) if slip.size and slip.any() else None
    recorder = RerunRecorder(path=path, recording_id=recording_id or path.parent.name, slip_range=slip_range)
    recorder.begin(result.setup, result.scene, camera=bool(result.log.frames))
    recorder.end(result.trace, result.log, result.metrics)
