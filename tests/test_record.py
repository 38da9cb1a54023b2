"""Recordings: contents read back equal the trace, blueprint saved, parcels, interrupts, figures, CLI."""

import csv
import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

from twin.cli import main
from twin.outputs.playback import read_recording

SHORT = ["--set", "reference.points=60"]


@pytest.fixture(scope="module")
def contact_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("rec") / "run"
    assert main(["run", "--out", str(out), "--quiet", *SHORT]) == 0
    return out


def _trace(out):
    return list(csv.DictReader((out / "trace.csv").open()))


def test_recording_holds_the_trace(contact_run):
    rec = read_recording(contact_run / "run.rrd")
    rows = _trace(contact_run)
    for entity in (
        "/world/surface",
        "/world/rollers",
        "/world/reference/p0",
        "/world/parcels/p0",
        "/world/parcels/p0/shape",
        "/world/trails/p0",
        "/world/mpc/p0",
        "/world/field/commanded",
        "/world/field/achieved",
        "/plots/x/p0",
        "/plots/x/p0_ref",
        "/plots/v/bound_hi",
        "/plots/error/e_y/p0",
        "/plots/slip/p0",
        "/plots/slip/roller_error",
        "/plots/timing/step_ms/p0",
        "/events",
        "/meta/scenario",
        "/meta/metrics",
    ):
        assert entity in rec.entities, entity
    steps, poses = rec.column("/world/parcels/p0", "Transform3D:translation")
    np.testing.assert_array_equal(steps, np.arange(60))  # one pose row per control step
    np.testing.assert_allclose([p[0][0] for p in poses], [float(r["x"]) for r in rows], atol=1e-6)  # float32
    for entity, column in (
        ("/plots/x/p0", "x"),
        ("/plots/theta/p0_ref", "theta_ref"),
        ("/plots/v/p0", "v"),
        ("/plots/error/e_x/p0", "e_x"),
        ("/plots/timing/step_ms/p0", "step_ms"),
    ):
        steps, values = rec.scalars(entity)
        np.testing.assert_array_equal(steps, np.arange(60))
        np.testing.assert_array_equal(values, [float(r[column]) for r in rows])
    assert rec.scenario["name"] == "conveyor"
    assert rec.metrics == json.loads((contact_run / "metrics.json").read_text())
    _, arrows = rec.column("/world/field/commanded", "Arrows3D:vectors")
    assert all(len(a) > 0 for a in arrows[1:])  # rollers are driven at every step


def test_recording_carries_its_blueprint(contact_run):
    assert read_recording(contact_run / "run.rrd").has_blueprint


def test_two_parcel_recording_contains_both_parcels(tmp_path):
    out = tmp_path / "two"
    assert main(["run", "two_parcels", "--out", str(out), "--quiet", "--plant", "kinematic"]) == 0
    rec = read_recording(out / "run.rrd")
    for j in (0, 1):
        steps, _ = rec.column(f"/world/parcels/p{j}", "Transform3D:translation")
        assert len(steps) == 300
        assert f"/plots/x/p{j}" in rec.entities and f"/world/reference/p{j}" in rec.entities


def test_no_rrd_writes_no_recording(tmp_path):
    assert main(["run", "paper", "--out", str(tmp_path), "--quiet", "--no-rrd", "--set", "reference.points=20"]) == 0
    assert not (tmp_path / "run.rrd").exists() and (tmp_path / "metrics.json").exists()


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_interrupted_run_keeps_a_readable_recording(tmp_path, monkeypatch, signum):
    """A real signal during step 30 (as Ctrl-C or `timeout` send it): the run ends there, its files whole."""
    from twin.plant.kinematic import KinematicPlant

    original = KinematicPlant.step
    calls = {"n": 0}

    def step(self, u):
        calls["n"] += 1
        if calls["n"] == 30:
            os.kill(os.getpid(), signum)
        original(self, u)

    monkeypatch.setattr(KinematicPlant, "step", step)
    assert main(["run", "paper", "--out", str(tmp_path), "--quiet", "--set", "reference.points=100"]) == 1
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["status"] == "interrupted" and metrics["steps"] == 30
    assert metrics["status_detail"] == f"stopped by {signal.Signals(signum).name}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["metrics.json", "run.rrd", "scenario.json", "trace.csv"]
    rec = read_recording(tmp_path / "run.rrd")
    steps, _ = rec.scalars("/plots/x/p0")
    np.testing.assert_array_equal(steps, np.arange(30))
    assert len(_trace(tmp_path)) == 30


def test_inspect_prints_scenario_metrics_and_contents(contact_run, capsys):
    assert main(["inspect", str(contact_run / "run.rrd")]) == 0
    text = capsys.readouterr().out
    assert "conveyor" in text and "default blueprint: yes" in text
    assert "/world/parcels/p0" in text and "‖e_x‖₂" in text


def test_plot_writes_the_report_figures(contact_run):
    assert main(["plot", str(contact_run)]) == 0
    import matplotlib.image as mpimg

    for name in ("states.png", "inputs.png", "errors.png", "path.png", "slip.png", "field.png"):
        img = mpimg.imread(contact_run / name)
        assert img.shape[0] > 300 and img.shape[1] > 500
        assert img[..., :3].std() > 0.05  # something is drawn
    assert main(["plot", str(contact_run), "--format", "svg", "--dpi", "60"]) == 0
    assert (contact_run / "errors.svg").read_text().lstrip().startswith("<?xml")
    assert main(["plot", str(contact_run), "--format", "gif"]) == 2


def test_trace_slip_column_is_the_plants(contact_run):
    rows = _trace(contact_run)
    slip = np.array([float(r["slip"]) for r in rows])
    metrics = json.loads((contact_run / "metrics.json").read_text())
    assert np.sqrt(np.mean(slip**2)) == pytest.approx(metrics["slip_rms"], rel=1e-12)


def test_view_without_display_says_how(contact_run, monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", str(contact_run)]) == 2
    assert "no display here" in capsys.readouterr().err


def test_render_adds_camera_frames(tmp_path):
    out = tmp_path / "render"
    env = {**os.environ, "MUJOCO_GL": "egl"}
    cmd = [
        sys.executable,
        "-m",
        "twin",
        "run",
        "--out",
        str(out),
        "--quiet",
        "--render",
        "10",
        "--set",
        "reference.points=20",
    ]
    subprocess.run(cmd, check=True, env=env, timeout=300)
    rec = read_recording(out / "run.rrd")
    steps, frames = rec.column("/camera", "EncodedImage:blob")
    np.testing.assert_array_equal(steps, [0, 2, 4, 6, 8, 10, 12, 14, 16, 18])
    blob = bytes(frames[0][0])
    assert blob[:2] == b"\xff\xd8" and len(blob) > 1000  # a real JPEG, not an empty image


def test_progress_without_a_terminal_prints_plain_lines_with_running_figures(tmp_path):
    """Piped through `cat` or a CI log: the start-up stages, then a line per tenth with RMS, RTF, failed solves."""
    cmd = [sys.executable, "-m", "twin", "run", "paper", "--no-rrd", "--out", str(tmp_path)]
    cmd += ["--set", "reference.points=40000", "--set", "reference.laps=20"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.startswith("paper: lmpc on kinematic")]
    assert any("building the kinematic plant" in line for line in lines)
    steps = [line for line in lines if "/40000 (" in line]
    assert steps and steps[-1].startswith("paper: lmpc on kinematic: 40000/40000 (100 %")
    assert all("mm · RTF" in line and "failed solve" in line for line in steps)


def test_the_recording_shows_the_driven_rollers_turning_and_a_legend_and_metrics(contact_run):
    rec = read_recording(contact_run / "run.rrd")
    for entity in ("/world/rollers/driven", "/legend", "/meta/report", "/plots/error/position/p0"):
        assert entity in rec.entities, entity
    _, quats = rec.column("/world/rollers/driven", "Capsules3D:quaternions")
    _, arrows = rec.column("/world/field/achieved", "Arrows3D:vectors")
    assert [len(q) for q in quats] == [len(a) for a in arrows]  # one roller drawn per driven cell, every step
    q = np.array(quats[-1])
    # the capsule's axis, turned by its quaternion, lies in the plane and across the achieved velocity
    x, y, z, w = q.T
    axis = np.column_stack([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])
    v = np.array(arrows[-1])[:, :2]
    moving = np.hypot(v[:, 0], v[:, 1]) > 1e-3
    np.testing.assert_allclose(axis[:, 2], 0.0, atol=1e-6)
    np.testing.assert_allclose(np.sum(axis[moving, :2] * v[moving], axis=1), 0.0, atol=1e-5)
    assert rec.text("/meta/report").startswith("**status: ok**") and "‖e_x‖₂" in rec.text("/meta/report")
    assert "commanded" in rec.text("/legend") and "achieved" in rec.text("/legend")
