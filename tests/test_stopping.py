"""Ctrl-C and SIGTERM end runs, compares and sweeps at a step boundary with their outputs whole.

The signals are real: a timer thread sends them to this process while the work is under way, as
a terminal (Ctrl-C) or `timeout`/Slurm/docker (SIGTERM) would.
"""

import json
import os
import signal
import threading

import pytest

from twin.cli import main

LONG = ["--set", "reference.points=200000", "--set", "reference.laps=10"]  # far longer than the timer, quick to build


def _signal_after(seconds: float, signum: int) -> threading.Timer:
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signum))
    timer.start()
    return timer


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_nmpc_solves_keeps_the_run(tmp_path, signum):
    """CasADi polls for interrupts inside its solves; the first signal must not become its error."""
    timer = _signal_after(1.5, signum)
    code = main(["run", "paper", "--controller", "nmpc", "--quiet", "--no-rrd", "--out", str(tmp_path), *LONG])
    timer.join()
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert code == 1 and metrics["status"] == "interrupted", metrics["status_detail"]
    assert metrics["status_detail"] == f"stopped by {signal.Signals(signum).name}"
    rows = (tmp_path / "trace.csv").read_text().splitlines()
    assert 0 < metrics["steps"] == len(rows) - 1 < 200_000


def test_a_signal_stops_compare_after_the_run_under_way(tmp_path, capsys):
    timer = _signal_after(1.5, signal.SIGINT)
    code = main(["compare", "paper", "--plant", "kinematic", "--no-rrd", "--out", str(tmp_path), *LONG])
    timer.join()
    assert code == 1
    runs = json.loads((tmp_path / "compare.json").read_text())
    assert list(runs) == ["LMPC kinematic"] and runs["LMPC kinematic"]["status"] == "interrupted"
    assert not (tmp_path / "nmpc-kinematic").exists()  # the queued run never started
    assert "compare stopped by SIGINT after 1 run(s)" in capsys.readouterr().err


def test_a_signal_stops_a_sweep_and_a_rerun_finishes_it(tmp_path):
    sweep = tmp_path / "s.toml"
    sweep.write_text('base = "paper"\nset = { "reference.points" = 8000 }\n[axes]\nseed = [1, 2, 3, 4, 5, 6]\n')
    out = tmp_path / "out"
    timer = _signal_after(2.5, signal.SIGTERM)
    assert main(["sweep", str(sweep), "--out", str(out), "--workers", "1"]) == 1
    timer.join()
    first = (out / "results.csv").read_text().splitlines()
    assert 1 <= len(first) - 1 < 6  # some variants finished, not all
    assert main(["sweep", str(sweep), "--out", str(out), "--workers", "1"]) == 0
    assert len((out / "results.csv").read_text().splitlines()) == 7
