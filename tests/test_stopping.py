"""Ctrl-C and SIGTERM end runs, compares and sweeps at a step boundary with their outputs whole.

The signals are real: a timer thread sends them to this process while the work is under way, as
a terminal (Ctrl-C) or `timeout`/Slurm/docker (SIGTERM) would.
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from twin.cli import main

LONG = ["--set", "reference.points=200000", "--set", "reference.laps=10"]  # far longer than the timer, quick to build


def _signal_after(seconds: float, signum: int) -> threading.Timer:
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signum))
    timer.start()
    return timer


def _signal_when(ready, signum: int, timeout: float = 120.0) -> threading.Thread:
    """Send `signum` to this process as soon as `ready()` is true (polled), or after `timeout` seconds."""

    def wait_then_signal() -> None:
        deadline = time.monotonic() + timeout
        while not ready() and time.monotonic() < deadline:
            time.sleep(0.05)
        os.kill(os.getpid(), signum)

    thread = threading.Thread(target=wait_then_signal)
    thread.start()
    return thread


def _signal_after_steps(monkeypatch, steps: int, signum: int) -> threading.Thread:
    """Send `signum` once the run has advanced `steps` steps: a loaded machine builds the controllers slowly."""
    from twin.episode import Episode

    advance, stepped = Episode.advance, []

    def counted(self, command):
        stepped.append(1)
        return advance(self, command)

    monkeypatch.setattr(Episode, "advance", counted)
    return _signal_when(lambda: len(stepped) >= steps, signum)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_nmpc_solves_keeps_the_run(tmp_path, monkeypatch, signum):
    """CasADi polls for interrupts inside its solves; the first signal must not become its error."""
    thread = _signal_after_steps(monkeypatch, 20, signum)
    code = main(["run", "paper", "--controller", "nmpc", "--quiet", "--no-rrd", "--out", str(tmp_path), *LONG])
    thread.join()
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert code == 1 and metrics["status"] == "interrupted", metrics["status_detail"]
    assert metrics["status_detail"] == f"stopped by {signal.Signals(signum).name}"
    rows = (tmp_path / "trace.csv").read_text().splitlines()
    assert 0 < metrics["steps"] == len(rows) - 1 < 200_000


def test_a_signal_stops_compare_after_the_run_under_way(tmp_path, monkeypatch, capsys):
    thread = _signal_after_steps(monkeypatch, 20, signal.SIGINT)
    code = main(["compare", "paper", "--plant", "kinematic", "--no-rrd", "--out", str(tmp_path), *LONG])
    thread.join()
    assert code == 1
    runs = json.loads((tmp_path / "compare.json").read_text())
    assert list(runs) == ["LMPC kinematic"] and runs["LMPC kinematic"]["status"] == "interrupted"
    assert not (tmp_path / "nmpc-kinematic").exists()  # the queued run never started
    assert "compare stopped by SIGINT after 1 run(s)" in capsys.readouterr().err


def test_a_signal_stops_a_sweep_and_a_rerun_finishes_it(tmp_path):
    sweep = tmp_path / "s.toml"
    sweep.write_text('base = "paper"\nset = { "reference.points" = 8000 }\n[axes]\nseed = [1, 2, 3, 4, 5, 6]\n')
    out = tmp_path / "out"
    # once a variant has finished (a stop now stops the one under way too, so a timer alone may find none)
    timer = _signal_when(lambda: any((out / "runs").glob("*/metrics.json")), signal.SIGTERM)
    assert main(["sweep", str(sweep), "--out", str(out), "--workers", "1"]) == 1
    timer.join()
    first = (out / "results.csv").read_text().splitlines()
    assert 1 <= len(first) - 1 < 6  # some variants finished, not all
    assert main(["sweep", str(sweep), "--out", str(out), "--workers", "1"]) == 0
    assert len((out / "results.csv").read_text().splitlines()) == 7


def _stopped_variants(out):
    """Each variant folder's metrics status (None: no metrics.json), and whether any error.txt was written."""
    folders = sorted((out / "runs").iterdir()) if (out / "runs").exists() else []
    statuses = [
        json.loads((f / "metrics.json").read_text())["status"] if (f / "metrics.json").exists() else None
        for f in folders
    ]
    return statuses, any((f / "error.txt").exists() for f in folders)


LONG_SWEEP = 'base = "paper"\nset = { "reference.points" = 1000000, "reference.laps" = 50 }\n[axes]\nseed = [1, 2, 3]\n'


def test_sigterm_to_a_sweep_stops_its_running_variants_and_exits_1(tmp_path, capsys):
    """docker and systemd signal the sweep's main process only: the variants under way must stop too."""
    sweep = tmp_path / "s.toml"
    sweep.write_text(LONG_SWEEP)
    out = tmp_path / "out"
    timer = _signal_when(_under_way(os.getpid()), signal.SIGTERM)
    code = main(["sweep", str(sweep), "--out", str(out), "--workers", "1"])
    timer.join()
    assert code == 1
    assert "sweep stopped by SIGTERM: 0 of 3 variants done" in capsys.readouterr().err
    statuses, errors = _stopped_variants(out)
    assert statuses == ["interrupted"] and not errors  # stopped at a step and saved; the queued ones never ran
    metrics = json.loads(next((out / "runs").iterdir()).joinpath("metrics.json").read_text())
    assert 0 < metrics["steps"] < 1_000_000
    assert "error" not in (out / "results.csv").read_text()


def _under_way(pid: int, settle: float = 2.0):
    """A predicate: true `settle` seconds after process `pid` first has a child (a pool worker, its variant started)."""
    seen: list[float] = []

    def ready() -> bool:
        if not seen and _children(pid):
            seen.append(time.monotonic())
        return bool(seen) and time.monotonic() - seen[0] > settle

    return ready


def _sweep_process(tmp_path, sweep_text: str) -> subprocess.Popen:
    """`twin sweep` in its own session, as from a terminal; returns once its variants are under way."""
    (tmp_path / "s.toml").write_text(sweep_text)
    cmd = [sys.executable, "-m", "twin", "sweep", str(tmp_path / "s.toml"), "--out", str(tmp_path / "out")]
    proc = subprocess.Popen(
        [*cmd, "--workers", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    for line in proc.stdout:
        if line.startswith("sweep 's'"):  # validated: the pool starts now
            break
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(_children(proc.pid)) < 2:
        time.sleep(0.2)
    time.sleep(2.0)  # the variants past their start
    return proc


def _children(pid: int) -> list[int]:
    path = f"/proc/{pid}/task/{pid}/children"
    return [int(c) for c in open(path).read().split()] if os.path.exists(path) else []


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="reads the process tree from /proc")
def test_ctrl_c_to_a_sweep_records_no_errors_and_exits_1(tmp_path):
    """A terminal's Ctrl-C goes to the whole process group: the stop is one stop, not an error per variant."""
    proc = _sweep_process(tmp_path, LONG_SWEEP)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    assert "sweep stopped by SIGINT: 0 of 3 variants done" in err and "Traceback" not in err
    statuses, errors = _stopped_variants(tmp_path / "out")
    assert statuses == ["interrupted", "interrupted"] and not errors


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="reads the process tree from /proc")
def test_a_killed_sweep_leaves_no_worker_running(tmp_path):
    proc = _sweep_process(tmp_path, LONG_SWEEP)
    workers = _children(proc.pid)
    assert len(workers) == 2
    proc.kill()
    proc.communicate(timeout=60)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and any(os.path.exists(f"/proc/{w}") for w in workers):
        time.sleep(0.2)
    alive = [w for w in workers if os.path.exists(f"/proc/{w}")]
    for w in alive:  # left behind: clean up before failing
        os.kill(w, signal.SIGKILL)
    assert not alive, "the workers outlived the sweep"


def test_sigterm_stops_evaluate_after_the_episode_under_way(capsys):
    def unhandled(signum, frame):  # as the default handler would end the process, without ending pytest
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, unhandled)
    try:
        timer = _signal_after(3.0, signal.SIGTERM)
        argv = ["evaluate", "zero", "--plant", "kinematic", "--episodes", "1000", "--set", "reference.points=2000"]
        code = main([*argv, "--set", "reference.laps=1"])
        timer.join()
    finally:
        signal.signal(signal.SIGTERM, previous)
    out, err = capsys.readouterr()
    assert code == 1, err
    stopped = [line for line in err.splitlines() if line.startswith("error:")]
    assert len(stopped) == 1 and "evaluation stopped by SIGTERM" in stopped[0]
    ran = int(stopped[0].split(": ")[2].split(" of ")[0])
    assert 1 <= ran < 1000 and f"over {ran} episode(s)" in out  # the episodes that ran are printed
