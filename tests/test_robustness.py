"""Robustness: clean errors on bad input, solver fallbacks, faults, determinism, safe outputs."""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from twin import run
from twin.cli import main
from twin.errors import ScenarioError, TwinWarning
from twin.outputs.metrics import TIMING_KEYS
from twin.scenario import apply_overrides, from_dict, load_raw, load_scenario
from twin.setup import prepare


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (["reference.size=[3.0,0.8]"], "reference: the parcel leaves the surface at t = "),
        (["parcel.size=[2.5,0.5,0.2]"], "parcel: footprint 2.5 x 0.5 m is larger than the 2 x 2 m surface"),
        (["parcel.mesh=nosuch.stl"], "parcel.mesh = "),
        (["reference.kind=csv", "reference.path=missing.csv"], "reference.path = "),
        (["faults.dead_rollers=[[3,4],[20,1]]"], "faults.dead_rollers[1] = [20, 1]: not a cell of the 20 x 20 grid"),
        (["faults.dead_rollers=1.5"], "faults.dead_rollers = 1.5: out of range"),
        (['faults.dead_mode="melted"'], "faults.dead_mode = 'melted'"),
    ],
)
def test_scenarios_that_cannot_run_are_refused_before_the_run(overrides, message, tmp_path, capsys):
    with pytest.raises(ScenarioError) as info:
        prepare(load_scenario("conveyor", overrides))
    assert message in str(info.value)
    args = ["run", "--quiet", "--out", str(tmp_path / "out")]
    for o in overrides:
        args += ["--set", o]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "out").exists()  # nothing ran


def test_parcels_that_start_inside_one_another_are_refused():
    with pytest.raises(ScenarioError, match=r"parcels\[0\] and parcels\[1\]: their footprints overlap at the start"):
        prepare(load_scenario("two_parcels", ["parcels.1.reference.center=[-0.4,0.0]"]))
    prepare(load_scenario("two_parcels"))  # 0.8 m apart: fine


def test_broken_mesh_is_one_clean_line(tmp_path):
    bad = tmp_path / "broken.stl"
    bad.write_text("solid nothing\nendsolid nothing\n")
    with pytest.raises(ScenarioError, match=r"parcel\.mesh = .*broken\.stl"):
        prepare(load_scenario("conveyor", [f"parcel.mesh={bad}"]))
    import trimesh

    box = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    open_box = tmp_path / "open.obj"
    trimesh.Trimesh(box.vertices, box.faces[:-2]).export(open_box)  # one side missing
    with pytest.raises(ScenarioError, match="not closed"):
        prepare(load_scenario("conveyor", [f"parcel.mesh={open_box}"]))


def test_too_fast_reference_is_a_warning_with_the_peak_speed(capsys, tmp_path):
    s = prepare(load_scenario("paper", ["controller.v_max=1.5"]))
    assert len(s.warnings) == 1 and "needs 2.22 m/s, above controller.v_max = 1.5" in s.warnings[0]
    with pytest.warns(TwinWarning, match=r"above controller\.v_max = 1\.5"):  # the API warns as well
        run(load_scenario("paper", ["controller.v_max=1.5", "reference.points=40"]))
    assert (
        main(
            [
                "run",
                "paper",
                "--quiet",
                "--no-rrd",
                "--out",
                str(tmp_path),
                "--set",
                "controller.v_max=1.5",
            ]
        )
        == 0
    )
    assert "warning: reference: the reference needs 2.22 m/s" in capsys.readouterr().err
    assert json.loads((tmp_path / "metrics.json").read_text())["warnings"] == list(s.warnings)


# -- property test: any generated scenario table gives a clean error or a successful run --------------------------

VALUES = st.one_of(
    st.integers(-5, 1000),
    st.floats(allow_nan=True, allow_infinity=True),
    st.booleans(),
    st.text(max_size=8),
    st.lists(st.floats(-100, 100), max_size=4),
    st.lists(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=3), max_size=3),
    st.integers(-(2**70), 2**70),
)
KEYS = st.sampled_from(
    [
        "seed",
        "reference.kind",
        "reference.points",
        "reference.size",
        "reference.laps",
        "reference.turn_radius",
        "reference.center",
        "controller.kind",
        "controller.ts",
        "controller.horizon",
        "controller.v_max",
        "controller.omega_max",
        "controller.q",
        "controller.r",
        "controller.lmpc.formulation",
        "plant.noise_variance",
        "plant.kind",
        "faults.pose_noise",
        "faults.pose_delay",
        "faults.stuck_steering",
        "faults.dead_rollers",
        "reference.waypoints",
        "parcel.size",
        "parcel.mass",
        "parcel.mesh_scale",
        "conveyor.pitch",
        "conveyor.roller_radius",
        "conveyor.rows",
        "name",
        "nonsense.key",
        "controller.bogus",
    ]
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(changes=st.dictionaries(KEYS, VALUES, max_size=3))
def test_generated_scenarios_give_clean_errors_or_runs(changes):
    raw, base = load_raw("paper")
    raw = apply_overrides(raw, ["reference.points=12", "plant.kind=kinematic"])
    for key, value in changes.items():
        table = raw
        *parents, leaf = key.split(".")
        for part in parents:
            table = table.setdefault(part, {})
        table[leaf] = value
    try:
        scenario = from_dict(raw, base)
        prepare(scenario)
    except ScenarioError as exc:
        assert "\n" not in str(exc) and str(exc)
        return
    if scenario.reference.points * scenario.controller.horizon > 20_000:
        return  # valid but too long for a property test
    m = run(scenario).metrics
    assert m["status"] in ("ok", "solver_failed") and np.isfinite(m["rms_pos"])
    json.dumps(m, allow_nan=False)  # strict JSON: no value diverged to inf or nan


# -- solver failures never crash a run --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "overrides",
    [
        ["controller.kind=nmpc", "controller.nmpc.max_iter=1"],  # never converges
        ["controller.time_budget_ms=1e-9"],  # every solve is late
    ],
)
def test_failed_solves_fall_back_and_are_counted(overrides, tmp_path):
    """Every solve fails: the run goes to its end on the fallbacks, and its status says so."""
    m = run(load_scenario("paper", [*overrides, "reference.points=40"])).metrics
    assert m["status"] == "solver_failed" and m["status_detail"] == "every solve failed (40 of 40)"
    assert m["steps"] == 40 and m["solver_failures"] == 40 and m["complete"] is False
    assert m["max_abs_v"] <= 10.0 and np.isfinite(m["rms_pos"])


def test_strict_turns_a_failure_into_an_error(tmp_path):
    out = tmp_path / "strict"
    code = main(
        [
            "run",
            "paper",
            "--quiet",
            "--strict",
            "--out",
            str(out),
            "--set",
            "controller.time_budget_ms=1e-9",
            "--set",
            "reference.points=40",
        ]
    )
    assert code == 3
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["status"] == "solver_failed" and metrics["complete"] is False
    assert metrics["status_detail"] == "solve failed at step 0 (parcel 0; --strict)"
    assert metrics["steps"] == 1 and (out / "trace.csv").exists() and (out / "run.rrd").exists()


# -- faults -------------------------------------------------------------------------------------------------------


def test_ten_percent_dead_rollers_keep_tracking():
    """Measured (seeds 0-3): 10 % free-wheeling dead rollers give 0.77-1.04x the nominal RMS error."""
    nominal = run(load_scenario("conveyor")).metrics
    faulty = run(load_scenario("conveyor", ["faults.dead_rollers=0.1"])).metrics
    assert faulty["status"] == "ok" and faulty["steps"] == nominal["steps"]
    assert faulty["rms_pos"] <= 1.5 * nominal["rms_pos"]


def test_dead_rollers_are_drawn_with_the_seed_and_follow_their_mode():
    from twin.plant.contact import ContactPlant

    a, b, c = (prepare(load_scenario("conveyor", ["faults.dead_rollers=0.1", f"seed={s}"])).faults for s in (4, 4, 5))
    assert a.dead.sum() == 40 and np.array_equal(a.dead, b.dead) and not np.array_equal(a.dead, c.dead)
    faulty = ["faults.dead_rollers=[[10,10]]", "faults.dead_mode=stuck", "faults.stuck_steering=[[10,11,0.5]]"]
    faulty.append("conveyor.rollers=all")  # a body per cell, its faults built in (the pool: test_pool.py)
    plant = ContactPlant(prepare(load_scenario("conveyor", faulty)), np.array([[0.3, 0.3, 0.0]]))
    m = plant.model
    assert m.actuator_biasprm[m.actuator("r10c10_spin").id, 2] == 0.0  # no motor
    assert m.dof_damping[m.joint("r10c10_spin").dofadr[0]] == 1e3  # seized
    assert plant.data.qpos[m.joint("r10c11_steer").qposadr[0]] == 0.5


def test_known_stuck_steering_spins_along_its_angle():
    from twin.conveyor.allocation import drive_set
    from twin.conveyor.layout import GridLayout
    from twin.conveyor.parcels import box_shape
    from twin.scenario import ParcelConfig

    layout = GridLayout.of(load_scenario("conveyor").conveyor)
    stuck = np.full(400, np.nan)
    stuck[210] = 0.3
    dead = np.zeros(400, dtype=bool)
    dead[189] = True
    pose = np.array([*layout.centers[210], 0.0])
    ds = drive_set(
        layout,
        [box_shape(ParcelConfig())],
        pose[None],
        np.array([[0.4, 0.0, 0.0]]),
        [pose[None]],
        np.zeros(400),
        radius=0.025,
        margin=0.05,
        lookahead=False,
        spin_dead=dead,
        fixed_angle=stuck,
    )
    i = int(np.flatnonzero(ds.cells == 210)[0])
    assert ds.angle[i] == 0.3 and ds.spin[i] == pytest.approx(0.4 * np.cos(0.3) / 0.025)
    j = int(np.flatnonzero(ds.cells == 189)[0])
    assert ds.spin[j] == 0.0 and ds.angle[j] == 0.0  # steered along the field (here 0), not spun


def test_pose_noise_and_delay_reach_the_controller_only():
    from twin.scenario import FaultsConfig
    from twin.sensor import PoseSensor

    sensor = PoseSensor(FaultsConfig(pose_delay=2), seed=0)
    seen = [sensor.measure(np.full((1, 3), k, dtype=float), np.full((1, 3), -k, dtype=float))[0] for k in range(5)]
    assert [s[0] for s in seen] == [0.0, 0.0, 0.0, 1.0, 2.0]
    assert [s[3] for s in seen] == [0.0, 0.0, 0.0, -1.0, -2.0]  # the twist is delayed with the pose
    noisy = PoseSensor(FaultsConfig(pose_noise=(0.01, 0.01, 0.0)), seed=0)
    draws = np.array([noisy.measure(np.zeros((1, 3)), np.ones((1, 3)))[0] for _ in range(4000)])
    assert draws[:, 0].std() == pytest.approx(0.01, rel=0.05) and np.all(draws[:, 2] == 0.0)
    assert np.all(draws[:, 3:] == 1.0)  # and carries no noise
    clean = run(load_scenario("paper", ["plant.noise_variance=0", "reference.points=200"])).metrics
    delayed = run(
        load_scenario("paper", ["plant.noise_variance=0", "reference.points=200", "faults.pose_delay=3"])
    ).metrics
    assert delayed["status"] == "ok" and delayed["rms_pos"] > clean["rms_pos"]


# -- determinism and safe outputs ---------------------------------------------------------------------------------


def test_contact_runs_are_deterministic():
    overrides = ["reference.points=80", "faults.dead_rollers=0.1", "faults.pose_noise=[0.002,0.002,0.01]"]
    a, b = (run(load_scenario("conveyor", overrides)) for _ in range(2))
    strip = lambda m: {k: v for k, v in m.items() if k not in TIMING_KEYS}  # noqa: E731
    assert strip(a.metrics) == strip(b.metrics)
    np.testing.assert_array_equal(a.trace.x, b.trace.x)
    np.testing.assert_array_equal(a.trace.u, b.trace.u)


def test_outputs_are_written_atomically(tmp_path, monkeypatch):
    from twin.outputs import files as output

    target = tmp_path / "metrics.json"
    target.write_text('{"old": true}')

    def explode(tmp):
        tmp.write_text('{"half')
        raise OSError("disk full")

    with pytest.raises(OSError):
        output.write_atomic(target, explode)
    assert json.loads(target.read_text()) == {"old": True}  # the old file survives whole
    assert [p.name for p in tmp_path.iterdir()] == ["metrics.json"]  # no temporary left behind


# -- physics faults end the run with a status, and what happened up to then is saved ---------------------------


def test_a_parcel_tipping_over_ends_the_run_and_keeps_its_outputs(tmp_path):
    out = tmp_path / "tip"
    code = main(
        [
            "run",
            "--quiet",
            "--out",
            str(out),
            "--set",
            "parcel.size=[0.1,0.1,0.5]",
            "--set",
            "parcel.mass=2",
            "--set",
            "reference.points=200",
        ]
    )
    assert code == 1
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["status"] == "plant_fault" and metrics["complete"] is False
    assert metrics["status_detail"].startswith("parcel 0 tipped over")
    assert 0 < metrics["steps"] < 200
    from twin.outputs.playback import read_recording

    rec = read_recording(out / "run.rrd")
    steps, _ = rec.scalars("/plots/x/p0")
    assert len(steps) == metrics["steps"] == len((out / "trace.csv").read_text().splitlines()) - 1
    assert rec.metrics["status"] == metrics["status"]


def test_mujoco_instability_warnings_stop_the_plant():
    import mujoco

    from twin.plant.contact import ContactPlant

    plant = ContactPlant(prepare(load_scenario("conveyor")), np.array([[0.0, 0.0, 0.0]]))
    plant.step(np.array([[0.1, 0.0, 0.0]]))
    assert plant.outcome.ok
    plant.data.warning[int(mujoco.mjtWarning.mjWARN_BADQACC)].number += 1  # as mj_step does when it diverges
    plant.step(np.array([[0.1, 0.0, 0.0]]))
    assert plant.outcome.status == "plant_fault" and plant.outcome.detail == "physics unstable (bad qacc)"
