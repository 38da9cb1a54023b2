"""Saving a run is one transaction: a folder with metrics.json holds one whole run, whatever fails or interrupts."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import threading

import pytest

import twin
import twin.outputs
from twin import load_scenario
from twin.cli import main
from twin.errors import TwinWarning, WriteError

SHORT = {"reference.points": 40, "reference.laps": 0.1, "plant.kind": "kinematic"}


@pytest.fixture(scope="module")
def runs():
    """Two different short runs (tracking, and a flow with its flow.csv) to save over each other."""
    flow = twin.run(load_scenario("singulate", ["flow.duration=3", "plant.kind='kinematic'"]))
    return twin.run(load_scenario("conveyor", SHORT)), flow


def _whole(folder) -> tuple[str, int]:
    """The run a folder holds, checked to be one: its scenario in metrics.json and scenario.json, its trace's rows."""
    metrics = json.loads((folder / "metrics.json").read_text())
    scenario = json.loads((folder / "scenario.json").read_text())
    assert metrics["scenario"] == scenario["name"]
    rows = len((folder / "trace.csv").read_text().splitlines()) - 1
    assert (folder / "flow.csv").exists() is (metrics["scenario"] == "singulate")
    return metrics["scenario"], rows


def test_a_save_replaces_an_earlier_runs_files_whole(tmp_path, runs):
    track, flow = runs
    twin.save(flow, tmp_path)
    assert (tmp_path / "flow.csv").exists() and (tmp_path / "run.rrd").exists()
    twin.save(track, tmp_path, rrd=False)
    assert _whole(tmp_path) == ("conveyor", track.trace.steps)
    assert not (tmp_path / "flow.csv").exists() and not (tmp_path / "run.rrd").exists()  # not this run's
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no staging left behind


def test_a_failing_save_leaves_the_earlier_run_untouched(tmp_path, runs, monkeypatch):
    track, flow = runs
    twin.save(flow, tmp_path, rrd=False)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}

    def full_disk(self, path):
        path.write_text("t,parcel\n0,")  # half a file, then the disk is full
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(type(track.trace), "write_csv", full_disk)
    with pytest.raises(WriteError, match="No space left on device"):
        twin.save(track, tmp_path, rrd=False)
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_two_saves_into_one_folder_never_mix(tmp_path, runs):
    track, flow = runs
    errors = []

    def save(result):
        try:
            for _ in range(3):
                twin.save(result, tmp_path, rrd=False)
        except Exception as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=save, args=(r,)) for r in (track, flow)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    name, rows = _whole(tmp_path)
    assert rows == {"conveyor": track, "singulate": flow}[name].trace.to_dict()["t"].size


def test_a_failing_recording_costs_the_recording_only(tmp_path, runs, monkeypatch):
    track, _ = runs

    def broken(result, path, *, recording_id=None):
        path.write_bytes(b"half")
        raise RuntimeError("rerun: sink closed")

    monkeypatch.setattr(twin.outputs, "write_recording", broken)
    with pytest.warns(TwinWarning, match="recording: .*run.rrd not written .*sink closed"):
        written = twin.save(track, tmp_path)
    assert not (tmp_path / "run.rrd").exists() and tmp_path / "run.rrd" not in written
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert any("sink closed" in w for w in metrics["warnings"])
    assert not any("sink closed" in w for w in track.metrics["warnings"])  # the caller's Result is unchanged


@pytest.mark.parametrize(
    ("scenario", "overrides", "limit"),
    [("singulate", ["flow.duration=4"], 120_000), ("conveyor", [], 400_000)],  # trace.csv fits, run.rrd does not
)
def test_a_recording_cut_short_by_a_file_size_limit_is_refused_not_renamed(tmp_path, scenario, overrides, limit):
    """The failed write is reported, a truncated file never takes its name, and the save does not hang.

    Rerun's own file sink hung here in about 1 run of 15 (a flush waiting on its dead writer thread);
    the recording is now written by twin.outputs.rrd_file, so the write itself raises.
    """

    def limit_file_size():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "twin", "run", scenario, "--plant", "kinematic", "--quiet", "--out", str(out)]
    for item in overrides:
        cmd += ["--set", item]
    proc = subprocess.run(cmd, preexec_fn=limit_file_size, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "run.rrd not written" in proc.stderr  # rerun raised, or the file did not read back whole
    assert not (out / "run.rrd").exists()
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["status"] == "ok" and any("run.rrd not written" in w for w in metrics["warnings"])


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_first_signal_during_the_save_lets_it_finish_whole(tmp_path, monkeypatch, capsys, signum):
    real = twin.outputs.write_json

    def signalled(path, data):
        if path.name == "scenario.json":
            os.kill(os.getpid(), signum)  # as a terminal or `timeout` would, while the files are written
        real(path, data)

    monkeypatch.setattr(twin.outputs, "write_json", signalled)
    args = ["run", "conveyor", "--quiet", "--out", str(tmp_path), "--set", "reference.points=40"]
    assert main([*args, "--set", "reference.laps=0.1", "--plant", "kinematic"]) == 0  # the run was complete
    assert _whole(tmp_path) == ("conveyor", 40) and (tmp_path / "run.rrd").is_file()
    assert f"{signal.Signals(signum).name} while saving" in capsys.readouterr().out


def test_a_signal_during_twin_save_is_delivered_once_the_files_are_whole(tmp_path, runs, monkeypatch):
    track, _ = runs
    real = twin.outputs.write_json

    def signalled(path, data):
        if path.name == "scenario.json":
            os.kill(os.getpid(), signal.SIGINT)
        real(path, data)

    monkeypatch.setattr(twin.outputs, "write_json", signalled)
    with pytest.raises(KeyboardInterrupt):
        twin.save(track, tmp_path, rrd=False)
    assert _whole(tmp_path) == ("conveyor", track.trace.steps)


def test_an_over_long_folder_name_is_refused_in_one_line_by_the_api(runs):
    with pytest.raises(twin.TwinError, match="at most 255 bytes per name"):
        twin.save(runs[0], "x" * 300)


def test_a_save_leaves_the_callers_result_as_it_was_and_clears_what_a_killed_save_left(tmp_path, runs, monkeypatch):
    track, _ = runs
    before = list(track.metrics["warnings"])
    (tmp_path / ".saving-killed").mkdir()  # what a save killed with SIGKILL leaves
    (tmp_path / ".saving-killed" / "trace.csv").write_text("t\n")

    def broken(result, path, *, recording_id=None):
        raise RuntimeError("sink closed")

    monkeypatch.setattr(twin.outputs, "write_recording", broken)
    with pytest.warns(TwinWarning):
        twin.save(track, tmp_path)
    assert track.metrics["warnings"] == before  # the warning went into the saved metrics.json only
    assert any("sink closed" in w for w in json.loads((tmp_path / "metrics.json").read_text())["warnings"])
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_recording_asked_for_at_the_folders_own_path_is_kept(tmp_path, runs):
    track, _ = runs
    written = twin.save(track, tmp_path, rrd_path=tmp_path / "run.rrd")
    assert (tmp_path / "run.rrd").is_file() and tmp_path / "run.rrd" in written


def test_a_failing_save_from_python_raises_its_own_error_even_when_a_signal_came(tmp_path, runs, monkeypatch):
    """A stop during a save that then fails is not re-sent over the failure: the caller sees what went wrong."""
    track, _ = runs

    def full_disk(self, path):
        os.kill(os.getpid(), signal.SIGINT)
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(type(track.trace), "write_csv", full_disk)
    with pytest.raises(WriteError, match="No space left on device"):
        twin.save(track, tmp_path, rrd=False)
