"""An .rrd file written by this process from rerun's in-memory encoder, so a failed write raises here.

Rerun's own file sink (`RecordingStream.save`) writes on a thread that stops at a failed write (a
full disk, a file-size limit) and only logs it; in rerun 0.41 a later flush can then wait for that
thread forever (the file-size-limit test of tests/test_save.py hung in about 1 run of 15). Reading the
encoded bytes from a binary stream and writing them with a Python file makes the same failure an
OSError at the write, which the callers already turn into a warning.

The bytes are read once, at the end: each read of a binary stream is a whole stream of its own
(header and footer), and rerun 0.41 does not read such pieces back as one file (a CRC error).
The recording is thus held in memory until it is written, as compressed as the file is.
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from types import TracebackType
from typing import BinaryIO

import rerun as rr
import rerun.blueprint as rrb


class RrdFile:
    """The recording `rec` logs from now on, written to `path` (the blueprint first, as the viewer's default).

    `finish()` flushes rerun's batcher (waiting at most `timeout_s`), writes the file and closes it.
    Used as a context manager, the file is closed on the way out whatever happens.
    """

    def __init__(self, rec: rr.RecordingStream, path: Path, blueprint: rrb.Blueprint, *, timeout_s: float) -> None:
        self._stream = rr.binary_stream(rec)
        rec.send_blueprint(blueprint, make_active=False, make_default=True)
        self._timeout_s = timeout_s
        self.path = path
        self._file: BinaryIO = path.open("wb")

    def finish(self) -> None:
        data = self._stream.read(flush=True, flush_timeout_sec=self._timeout_s)
        if data:
            self._file.write(data)
        self._file.close()

    def __enter__(self) -> RrdFile:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        with contextlib.suppress(OSError):  # finish() closed it already, or the write that failed is raising
            self._file.close()
