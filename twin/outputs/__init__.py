"""What a run leaves behind: trace, metrics, run files, the Rerun recording, playback, figures, reports.

`save(result, out_dir)` writes the same files as `twin run`: metrics.json, trace.csv,
scenario.json and run.rrd (flow.csv for a flow, traceback.txt after an unexpected error), as one
transaction: a folder holding metrics.json holds one whole run.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import TwinError, TwinWarning, WriteError
from twin.interrupt import catching_stops
from twin.outputs.files import check_free_space, check_output_dir, locked_folder, staging_folder, write_json
from twin.outputs.flow_log import write_flow_csv

if TYPE_CHECKING:
    from twin.episode import Result

RUN_FILES = ("metrics.json", "trace.csv", "scenario.json", "run.rrd", "traceback.txt", "flow.csv")


def save(result: Result, out_dir: Path | str, *, rrd: bool = True, rrd_path: Path | None = None) -> list[Path]:
    """Write the run's files into `out_dir` as one transaction; returns the paths written.

    Every file is written into a staging folder inside `out_dir` first; only then do they replace
    the folder's files, metrics.json last, with an earlier run's metrics.json removed before the
    first and its other files (run.rrd, flow.csv, traceback.txt) removed where this run has none:
    a folder holding metrics.json holds one whole run, never a mix. Two saves into one folder
    take turns (a lock on the folder). A first Ctrl-C or SIGTERM during the save lets it finish
    (the caller's stop handling, or outside one the signal once the files are whole); a failed
    write raises WriteError. A recording that cannot be written or read back costs the recording
    only: no run.rrd, a warning (`warnings.warn` and metrics.json's `warnings`).
    """
    from twin.episode import Result

    if not isinstance(result, Result):
        raise TwinError(f"save: expected the Result of twin.run, got {type(result).__name__}")
    if not isinstance(out_dir, (str, Path)):
        raise TwinError(f"save: out_dir {out_dir!r}: expected a folder path")
    out = Path(out_dir)
    check_output_dir(out, "out_dir")
    if rrd_path is not None and Path(rrd_path).absolute() == (out / "run.rrd").absolute():
        rrd_path = None  # the folder's own recording: part of the transaction
    metrics = {**result.metrics, "warnings": list(result.metrics.get("warnings", []))}  # the caller's stays as it is
    with catching_stops(redeliver=True), locked_folder(out), staging_folder(out) as staged:
        recording = None if not rrd else rrd_path or staged / "run.rrd"
        shown = rrd_path or out / "run.rrd"
        try:
            files = _stage(result, metrics, staged, recording, shown=shown, name=out.absolute().name)
        except OSError as exc:
            raise WriteError(f"{out}: writing the run's files failed ({exc.strerror or exc})") from None
        except KeyboardInterrupt:
            raise WriteError(f"{out}: saving stopped by a second signal before any file was replaced") from None
        try:
            written = _commit(out, staged, files)
        except OSError as exc:
            raise WriteError(f"{out}: replacing the run's files failed ({exc.strerror or exc})") from None
        except KeyboardInterrupt:
            raise WriteError(f"{out}: saving stopped by a second signal; the folder holds no metrics.json") from None
    if "--rrd" in files:  # the recording written at the path asked for, outside the folder
        written.append(shown)
    return written


def _stage(result: Result, metrics: dict, staged: Path, recording: Path | None, *, shown: Path, name: str) -> list[str]:
    """Write the run's files into the staging folder (metrics.json last); the names staged there.

    `recording`: where the recording goes (the staging folder's run.rrd, or a --rrd path elsewhere,
    written in place atomically: then "--rrd" is among the names), None for none; `shown` names it
    in a warning. A failed recording's warning goes into `metrics` (a copy of the run's).
    """
    files = ["trace.csv"]
    result.trace.write_csv(staged / "trace.csv")
    if result.flow is not None:
        write_flow_csv(result.flow.records, staged / "flow.csv")
        files.append("flow.csv")
    write_json(staged / "scenario.json", result.scenario.to_dict())
    files.append("scenario.json")
    if result.error:
        (staged / "traceback.txt").write_text(result.error)
        files.append("traceback.txt")
    if recording is not None:
        reason = recording_failure(result, recording, shown=shown, name=name)
        if reason is not None:
            failure = f"recording: {shown} not written ({reason})"
            warnings.warn(failure, TwinWarning, stacklevel=4)
            metrics["warnings"].append(failure)
        else:
            files.append("run.rrd" if recording.parent == staged else "--rrd")
    write_json(staged / "metrics.json", metrics)
    files.append("metrics.json")
    return files


def recording_failure(result: Result, path: Path, *, shown: Path | None = None, name: str | None = None) -> str | None:
    """Write the recording at `path` (room checked first, read back after); why it failed, or None.

    A full disk, a size limit or rerun's own errors cost the recording only: the caller warns.
    `shown` is where the user expects the file (`path` may be a staging name), `name` its recording id.
    """
    shown = shown or path
    try:
        check_free_space(shown.parent, recording_bytes(result), str(shown))  # refused before any work, not half-written
        write_recording(result, path, recording_id=name)
    except Exception as exc:
        return exc.strerror if isinstance(exc, OSError) and exc.strerror else f"{type(exc).__name__}: {exc}"
    return None


def _commit(out: Path, staged: Path, files: list[str]) -> list[Path]:
    """Replace the folder's run files by the staged ones: the old metrics.json first, the new one last."""
    (out / "metrics.json").unlink(missing_ok=True)  # from here on the folder claims no whole run
    written = []
    for name in files[:-1]:  # metrics.json is staged last
        if name == "--rrd":  # written where it was asked for already
            continue
        os.replace(staged / name, out / name)
        written.append(out / name)
    for name in RUN_FILES:  # an earlier run's files that this run does not have
        if name not in files:
            (out / name).unlink(missing_ok=True)
    os.replace(staged / "metrics.json", out / "metrics.json")
    return [out / "metrics.json", *written]


def recording_bytes(result: Result) -> int:
    """Room to ask for before writing a recording: about 2.2 kB per step and parcel, twice over, plus 1 MB."""
    return 2 * 2200 * result.trace.steps * max(result.trace.n_parcels, 1) + 2**20


def write_recording(result: Result, path: Path, *, recording_id: str | None = None) -> None:
    """The run as a Rerun recording at `path` (written to a temporary name, read back, then renamed).

    A failed write (a full disk, a file-size limit) raises OSError (see rrd_file), and the file is read
    back before it takes its name: a recording that does not decode raises WriteError and is gone.
    `recording_id` names the recording in the viewer (default: the folder's name).
    """
    from twin.outputs.recorder import RerunRecorder

    name = recording_id or path.absolute().parent.name
    if result.flow is not None:
        from twin.outputs.flow_recording import write_flow_recording

        write_flow_recording(result, path, recording_id=name)
        return
    slip = result.trace.slip[len(result.trace.slip) // 20 :]  # past the start-up spike
    slip_range = (0.0, max(float(np.percentile(slip, 99.5)) * 1.3, 1e-6)) if slip.size and slip.any() else None
    recorder = RerunRecorder(path=path, recording_id=name, slip_range=slip_range)
    recorder.begin(result.setup, result.scene, camera=bool(result.log.frames))
    recorder.end(result.trace, result.log, result.metrics)
