"""Start `twin serve` as a process of its own and wait until it serves: for test harnesses and benchmarks.

`served(out, *args)` runs `python -m twin serve ARGS --endpoint opc.tcp://127.0.0.1:<free port> --out OUT
--no-rrd`, yields once the server prints that it is serving, and stops it (SIGTERM, then SIGKILL if it hangs)
when the block ends. Commissioning tests of a PLC program can drive the twin the same way.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

START_TIMEOUT = 120.0  # [s] building a plant on a busy 2-core machine
NS = "urn:conveyor-twin"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Served:
    """A running server: its process, endpoint and output folder; what it printed once it has ended."""

    proc: subprocess.Popen[str]
    endpoint: str
    out: Path
    output: str = ""

    def stop(self, sig: int = signal.SIGTERM, timeout: float = 120.0) -> int:
        """Signal the server and wait for it to save and exit; its exit code."""
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        return self.wait(timeout)

    def wait(self, timeout: float = 120.0) -> int:
        try:
            rest, err = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            rest, err = self.proc.communicate()
        self.output += (rest or "") + (err or "")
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
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    server = Served(proc, endpoint, out)
    try:
        deadline = time.monotonic() + START_TIMEOUT
        assert proc.stdout is not None
        while True:
            ready, _, _ = select.select([proc.stdout], [], [], max(deadline - time.monotonic(), 0.0))
            line = proc.stdout.readline() if ready else ""
            server.output += line
            if line.startswith("serving "):
                break
            if not line and (proc.poll() is not None or time.monotonic() > deadline):
                server.wait(5)
                raise AssertionError(f"twin serve did not start: {server.output}")
        yield server
    finally:
        if proc.poll() is None:
            server.stop()
