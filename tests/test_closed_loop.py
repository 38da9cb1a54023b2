"""Closed loop on the kinematic plant: tracking bounds, noise statistics, determinism, outputs."""

import csv
import json

import numpy as np
import pytest

from twin import run
from twin.cli import main
from twin.outputs.metrics import TIMING_KEYS
from twin.scenario import load_scenario

# noise-free RMS position error measured on each built-in path (0.012–0.049 units); bound with 2x margin.
# The LMPC's steady ~0.02 offset is the Euler model's own: exact position tracking needs the chord
# heading, which lags the tangent θ_ref by ω·Ts/2, and Q weighs θ as much as x and y.
RMS_BOUND = {"lmpc": 0.045, "nmpc": 0.1}
SHAPES = {"figure8": [], "circle": ["reference.size=[10,10]"], "route": []}


@pytest.mark.parametrize("kind", ["lmpc", "nmpc"])
@pytest.mark.parametrize("shape", list(SHAPES))
def test_noise_free_tracking_on_each_reference(kind, shape):
    scenario = load_scenario(
        "paper", [f"reference.kind={shape}", f"controller.kind={kind}", "plant.noise_variance=0", *SHAPES[shape]]
    )
    m = run(scenario).metrics
    assert m["status"] == "ok" and m["steps"] == 800 and m["solver_failures"] == 0
    assert m["rms_pos"] < RMS_BOUND[kind]
    assert m["max_pos"] < 3 * RMS_BOUND[kind]
    assert m["rms_theta"] < 0.02
    assert m["max_abs_v"] <= 10.0 + 1e-9 and m["max_abs_omega"] <= 4.0 + 1e-9


@pytest.mark.parametrize("formulation", ["tracking", "delta_u"])
def test_lmpc_formulations_track(formulation):
    m = run(load_scenario("paper", [f"controller.lmpc.formulation={formulation}", "plant.noise_variance=0"])).metrics
    assert m["rms_pos"] < RMS_BOUND["lmpc"]


def test_delta_u_penalty_smooths_inputs_under_noise():
    base = run(load_scenario("paper", ["controller.lmpc.formulation=tracking"])).metrics
    smooth = run(
        load_scenario("paper", ["controller.lmpc.formulation=delta_u", "controller.lmpc.r_delta=[10,10]"])
    ).metrics
    assert smooth["tv_omega"] < 0.8 * base["tv_omega"]


def test_noise_is_a_variance_along_E():
    """With u = 0 forever the plant only integrates E·w: increments have variance σ² (x, y) and 0.01σ² (θ)."""
    from twin.plant.kinematic import KinematicPlant

    plant = KinematicPlant(np.zeros((1, 3)), ts=0.05, noise_variance=0.0011, seed=3)
    poses = []
    for _ in range(20000):
        plant.step(np.zeros((1, 3)))
        poses.append(plant.observe()[0])
    inc = np.diff(np.array(poses), axis=0)
    assert np.var(inc[:, 0]) == pytest.approx(0.0011, rel=0.05)
    np.testing.assert_allclose(inc[:, 1], inc[:, 0])
    np.testing.assert_allclose(inc[:, 2], 0.1 * inc[:, 0])


def test_same_seed_same_run_and_other_seed_differs():
    a, b = (run(load_scenario("paper", ["reference.points=200", "seed=5"])) for _ in range(2))
    c = run(load_scenario("paper", ["reference.points=200", "seed=6"]))
    strip = lambda m: {k: v for k, v in m.items() if k not in TIMING_KEYS}  # noqa: E731
    assert strip(a.metrics) == strip(b.metrics)
    np.testing.assert_array_equal(a.trace.x, b.trace.x)
    assert strip(a.metrics) != strip(c.metrics)


def test_run_writes_contract_files(tmp_path):
    out = tmp_path / "run"
    assert (
        main(
            [
                "run",
                "paper",
                "--controller",
                "nmpc",
                "--out",
                str(out),
                "--seed",
                "2",
                "--quiet",
                "--set",
                "reference.points=100",
            ]
        )
        == 0
    )
    metrics = json.loads((out / "metrics.json").read_text())
    for key in (
        "scenario",
        "controller",
        "plant",
        "steps",
        "norm_v",
        "norm_omega",
        "norm_ex",
        "norm_ey",
        "norm_etheta",
        "rms_pos",
        "max_pos",
        "rms_theta",
        "max_abs_v",
        "max_abs_omega",
        "solver_failures",
        "wall_s",
        "status",
    ):
        assert key in metrics, key
    assert set(metrics["step_ms"]) == {"median", "p95", "max"}
    assert metrics["controller"] == "nmpc" and metrics["steps"] == 100
    rows = list(csv.DictReader((out / "trace.csv").open()))
    assert len(rows) == 100
    for col in ("t", "x", "y", "theta", "x_ref", "y_ref", "theta_ref", "v", "omega", "step_ms"):
        assert col in rows[0]
    v = np.array([float(r["v"]) for r in rows])
    assert np.linalg.norm(v) == pytest.approx(metrics["norm_v"], rel=1e-12)
    ex = np.array([float(r["x_ref"]) - float(r["x"]) for r in rows])
    assert np.linalg.norm(ex) == pytest.approx(metrics["norm_ex"], rel=1e-9)
    assert json.loads((out / "scenario.json").read_text())["seed"] == 2


def test_compare_prints_table_ii(tmp_path, capsys):
    assert (
        main(["compare", "paper", "--plant", "kinematic", "--out", str(tmp_path), "--set", "reference.points=80"]) == 0
    )
    text = capsys.readouterr().out
    assert "LMPC" in text and "NMPC" in text and "‖e_θ‖₂" in text
    both = json.loads((tmp_path / "compare.json").read_text())
    assert set(both) == {"LMPC kinematic", "NMPC kinematic", "FEEDFORWARD kinematic"}


def test_compare_models_runs_every_controller_with_every_model(tmp_path, capsys):
    args = ["compare", "conveyor", "--plant", "kinematic", "--models", "--no-rrd", "--out", str(tmp_path)]
    assert main([*args, "--set", "reference.points=60", "--set", "reference.laps=0.15"]) == 0  # 3 s of the path
    runs = json.loads((tmp_path / "compare.json").read_text())
    assert len(runs) == 12 and "LMPC holonomic/friction kinematic" in runs
    combos = {(m["controller"], m["model"], m["dynamics"]) for m in runs.values()}
    assert len(combos) == 12
    assert (tmp_path / "nmpc-holonomic-friction-kinematic" / "trace.csv").is_file()
    assert "every controller × model × dynamics" in capsys.readouterr().out
    assert main([*args, "--set", "controller.model=holonomic"]) == 2  # --models runs every model itself


def test_every_model_and_controller_runs_on_the_contact_plant(tmp_path):
    args = ["compare", "conveyor", "--plant", "contact", "--models", "--no-rrd", "--out", str(tmp_path)]
    assert main([*args, "--set", "reference.points=40", "--set", "reference.laps=0.1"]) == 0
    runs = json.loads((tmp_path / "compare.json").read_text())
    assert len(runs) == 12 and all(m["status"] == "ok" and m["rms_pos"] < 0.02 for m in runs.values())
