"""controller.estimator = "kalman": the filter's gain, its noise reduction, the delay compensation, its outputs."""

from __future__ import annotations

import math

import numpy as np
import pytest

import twin
from twin import load_scenario, prepare
from twin.control.estimator import PoseFilter, noise_covariances
from twin.control.policy import ControllerPolicy
from twin.episode import Episode
from twin.errors import ScenarioError
from twin.models import ParcelModel
from twin.plant import make_plant
from twin.tasks import make_task

TRACK = {"reference.points": 80, "reference.laps": 0.25, "plant.kind": "kinematic"}
NOISE = {"faults.pose_noise": [0.005, 0.005, 0.02]}


def test_the_steady_state_gain_is_the_discrete_riccati_solution_in_one_dimension():
    """A parcel at rest (A = I): the prior P solves P = P − P²/(P + r) + q, so K = P/(P + r) per component."""
    q, r = np.array([1e-6, 4e-6, 1e-4]), np.array([2.5e-5, 1e-6, 4e-4])
    f = PoseFilter(ParcelModel("holonomic"), 0.05, np.diag(q), np.diag(r), np.zeros(6))
    rng = np.random.default_rng(3)
    for _ in range(400):
        f.commanded(np.zeros(3))
        f.predict()
        f.update(rng.normal(0.0, np.sqrt(r)))
    prior = (q + np.sqrt(q**2 + 4 * q * r)) / 2  # the positive root of P² − qP − qr = 0
    np.testing.assert_allclose(np.diag(f.gain), prior / (prior + r), rtol=1e-9)
    np.testing.assert_allclose(f.gain - np.diag(np.diag(f.gain)), 0.0, atol=1e-12)


def test_the_heading_innovation_is_wrapped():
    """A measured heading just past −π of an estimate just below π is a small correction, not a turn."""
    f = PoseFilter(ParcelModel("holonomic"), 0.05, np.eye(3) * 1e-4, np.eye(3) * 1e-4, np.array([0, 0, 3.1, 0, 0, 0]))
    f.commanded(np.zeros(3))
    f.predict()
    f.update(np.array([0.0, 0.0, -3.1]))
    gap = 2 * math.pi - 6.2
    assert 3.1 < f.x[2] < 3.1 + gap


def test_the_prediction_follows_the_model_through_a_turn():
    """With the model exact and no noise, predicting through pending commands is the plant's Euler rollout."""
    model = ParcelModel("holonomic")
    f = PoseFilter(model, 0.05, np.eye(3) * 1e-6, np.eye(3) * 1e-12, np.zeros(6))
    twists = [np.array([0.3, 0.1, 0.8])] * 4
    pose = np.zeros(3)
    for u in twists:
        f.commanded(u)
        pose = twin.models.twist_step(pose, u, 0.05)
    np.testing.assert_allclose(f.current()[:3], pose, atol=1e-12)


def _episode_errors(overrides: dict) -> tuple[np.ndarray, np.ndarray, dict]:
    """Per step of a tracking run: |measured − true| and |estimate − true| positions [m], and its metrics."""
    setup = prepare(load_scenario("conveyor", {**TRACK, **overrides}))
    plant = make_plant(setup)
    task = make_task(setup, plant)
    episode = Episode(setup, plant, task)
    policy = ControllerPolicy(setup.scenario.controller, task)
    measured, estimated = [], []
    while not episode.done:
        obs = episode.observe()
        measured.append(np.hypot(*(obs.measured[0, :2] - obs.true[0, :2])))
        estimated.append(np.hypot(*(obs.state[0, :2] - obs.true[0, :2])))
        episode.advance(policy(obs))
    return np.array(measured), np.array(estimated), episode.metrics(wall=1.0)


def test_with_measurement_noise_the_estimate_is_closer_than_the_measurement():
    measured, estimated, metrics = _episode_errors({**NOISE, "controller.estimator": "kalman"})
    rms = np.sqrt(np.mean(measured**2))
    assert rms > 0.005  # the noise is there (σ = 5 mm per axis)
    assert metrics["estimate_error_rms"] < 0.6 * rms
    assert metrics["estimate_error_rms"] == pytest.approx(np.sqrt(np.mean(estimated**2)))
    assert metrics["estimate_error_max"] == pytest.approx(estimated.max())


@pytest.mark.parametrize("scenario", ["conveyor", "singulate"])
def test_the_delay_is_compensated_exactly_without_noise(scenario):
    """Three steps late and noise-free on the kinematic plant: the prediction through the delay is the true pose."""
    overrides = {"faults.pose_delay": 3, "plant.kind": "kinematic", "plant.noise_variance": 0.0}
    if scenario == "conveyor":
        measured, estimated, metrics = _episode_errors({**overrides, "controller.estimator": "kalman"})
        assert measured.max() > 0.02  # what the delay alone makes of the measurement
        assert estimated.max() < 1e-9
    else:  # a flow: each parcel's filter starts as it enters
        metrics = twin.run(load_scenario(scenario, {**overrides, "flow.duration": 6, "controller.estimator": "kalman"}))
        metrics = metrics.metrics
        assert metrics["arrived"] > 3
    assert metrics["estimate_error_max"] < 1e-9


def test_without_an_estimator_nothing_is_estimated():
    result = twin.run(load_scenario("conveyor", {**TRACK, **NOISE}))
    assert result.trace.x_est is None
    assert "estimate_error_rms" not in result.metrics
    assert "x_est" not in result.trace.to_dict()


def test_the_covariances_come_from_the_noise_keys():
    s = load_scenario("paper", {**NOISE, "plant.noise_variance": 4e-4})
    q, r = noise_covariances(s)
    e = np.array([1.0, 1.0, 0.1])
    np.testing.assert_allclose(q - np.diag(np.diag(q)), 4e-4 * (np.outer(e, e) - np.diag(e**2)))
    assert q[0, 0] == pytest.approx(4e-4 + 1e-6)
    np.testing.assert_allclose(np.diag(r), np.array([0.005, 0.005, 0.02]) ** 2 + np.array([1e-10, 1e-10, 1e-8]))


def test_the_trace_carries_the_estimates(tmp_path):
    result = twin.run(load_scenario("conveyor", {**TRACK, **NOISE, "controller.estimator": "kalman"}))
    path = tmp_path / "trace.csv"
    result.trace.write_csv(path)
    table = np.genfromtxt(path, delimiter=",", names=True)
    assert table.dtype.names[-6:] == ("x_est", "y_est", "theta_est", "x_meas", "y_meas", "theta_meas")
    np.testing.assert_allclose(table["x_est"], result.trace.x_est[:, 0, 0])
    assert np.abs(table["x_est"] - table["x"]).max() > 0  # estimates, not copies of the pose


def test_an_unknown_estimator_is_refused_naming_the_key():
    with pytest.raises(ScenarioError, match=r"controller\.estimator.*kalman"):
        load_scenario("conveyor", {"controller.estimator": "luenberger"})


def test_the_recording_holds_estimates_beside_measurements_and_true_poses(tmp_path):
    from twin.cli import main
    from twin.outputs.playback import read_recording

    sets = ["--set", "controller.estimator=kalman", "--set", "faults.pose_noise=[0.005, 0.005, 0.02]"]
    sets += ["--set", "faults.pose_delay=2", "--set", "reference.points=60"]
    assert main(["run", "--plant", "kinematic", "--out", str(tmp_path / "t"), "--quiet", *sets]) == 0
    rec = read_recording(tmp_path / "t" / "run.rrd")
    rows = np.genfromtxt(tmp_path / "t" / "trace.csv", delimiter=",", names=True)
    for entity, column in (("/plots/x/p0", "x"), ("/plots/x/p0_est", "x_est"), ("/plots/y/p0_meas", "y_meas")):
        steps, values = rec.scalars(entity)
        np.testing.assert_array_equal(steps, np.arange(60))
        np.testing.assert_array_equal(values, rows[column])
    _, points = rec.column("/world/estimates/p0", "Points3D:positions")
    np.testing.assert_allclose([p[0][1] for p in points], rows["y_est"], atol=1e-6)  # float32
    assert np.abs(rows["x_meas"] - rows["x"]).max() > 0.005 > np.abs(rows["x_est"] - rows["x"]).mean()

    flow = ["--set", "flow.duration=4", "--set", "flow.drain=6", *sets[:6]]
    assert main(["run", "singulate", "--plant", "kinematic", "--out", str(tmp_path / "f"), "--quiet", *flow]) == 0
    rec = read_recording(tmp_path / "f" / "run.rrd")
    result_rows = np.genfromtxt(tmp_path / "f" / "trace.csv", delimiter=",", names=True)
    for entity, column in (("/world/estimates", "x_est"), ("/world/measured", "x_meas")):
        _, points = rec.column(entity, "Points3D:positions")
        xs = sorted(float(p[0]) for step in points for p in step)
        np.testing.assert_allclose(xs, sorted(result_rows[column]), atol=1e-5)


@pytest.mark.slow
def test_on_the_contact_plant_the_filter_halves_the_tracking_error_under_noise_and_delay():
    """The issue's target, on a quarter of the figure-eight: RMS position error with kalman ≤ 0.5× without."""
    late = {**NOISE, "faults.pose_delay": 3, "reference.points": 100, "reference.laps": 0.25}
    raw = twin.run(load_scenario("conveyor", late)).metrics
    kf = twin.run(load_scenario("conveyor", {**late, "controller.estimator": "kalman"})).metrics
    assert raw["plant"] == kf["plant"] == "contact"
    assert kf["rms_pos"] <= 0.5 * raw["rms_pos"]
    assert kf["estimate_error_rms"] < 0.005
