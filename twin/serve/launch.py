"""Start `twin serve` as a process of its own and wait until it serves: for test harnesses and benchmarks.

`served(out, *args)` runs `python -m twin serve ARGS --endpoint opc.tcp://127.0.0.1:<free port> --out OUT`
(with `--no-rrd` unless `rrd=True`), yields once the server prints that it is serving, and stops it
(SIGTERM, then SIGKILL if it hangs) when the block ends. Commissioning tests of a PLC program can drive
the twin the same way.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO

START_TIMEOUT = 120.0  # [s] building a plant on a busy 2-core machine


def free_port() -> int:
    """A loopback TCP port nobody listens on now (the kernel's choice)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Served:
    """A running server: its process, endpoint and output folder; what it printed once it has ended."""

    proc: subprocess.Popen[str]
    endpoint: str
    out: Path
    errors: IO[str]  # its stderr, in a file: a pipe nobody reads would stall a long, talkative run
    output: str = ""

    def stop(self, sig: int = signal.SIGTERM, timeout: float = 120.0) -> int:
        """Signal the server and wait for it to save and exit; its exit code."""
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        return self.wait(timeout)

    def wait(self, timeout: float = 120.0) -> int:
        try:
            rest, _ = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            rest, _ = self.proc.communicate()
        self.errors.seek(0)
        self.output += (rest or "") + self.errors.read()
        self.errors.truncate(0)
        return int(self.proc.returncode)


@contextlib.contextmanager
def served(out: Path, *args: str, rrd: bool = False) -> Iterator[Served]:
    """`twin serve ARGS` on a free loopback port, yielded once it prints that it is serving."""
    port = free_port()
    endpoint = f"opc.tcp://127.0.0.1:{port}"
    cmd = [sys.executable, "-m", "twin", "serve", *args, "--endpoint", endpoint, "--out", str(out)]
    if not rrd:
        cmd.append("--no-rrd")
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    with tempfile.TemporaryFile("w+") as errors:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=errors, text=True, env=env)
        server = Served(proc, endpoint, out, errors)
        try:
            _wait_until_serving(server)
            yield server
        finally:
            if proc.poll() is None:
                server.stop()


def _wait_until_serving(server: Served) -> None:
    """Read the server's stdout until it says it is serving; its output in the error if it never does."""
    proc = server.proc
    deadline = time.monotonic() + START_TIMEOUT
    assert proc.stdout is not None
    while True:
        ready, _, _ = select.select([proc.stdout], [], [], max(deadline - time.monotonic(), 0.0))
        line = proc.stdout.readline() if ready else ""
        server.output += line
        if line.startswith("serving "):
            return
        if not line and (proc.poll() is not None or time.monotonic() > deadline):
            server.wait(5)
            raise RuntimeError(f"twin serve did not start: {server.output}")
