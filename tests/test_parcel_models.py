"""Beyond the unicycle: the holonomic and friction models, their MPCs, the feed-forward baseline, the plants."""

import math

import numpy as np
import pytest
import qpsolvers

from twin.control.feedforward import FeedforwardController
from twin.control.lmpc import LinearMPC
from twin.control.nmpc import NonlinearMPC
from twin.control.qp import QpsolversBackend, make_backend
from twin.models import ParcelModel, twist_step
from twin.outputs.metrics import step_log_metrics
from twin.plant.kinematic import KinematicPlant
from twin.reference import figure8, lane_change
from twin.scenario import load_scenario

LANE = lane_change(200, 0.05, center=(0.0, 0.0), size=(1.6, 0.3), shifts=1)
FIG8 = figure8(400, 0.05, center=(0.0, 0.0), size=(1.2, 0.8), laps=1.0)
HOLONOMIC = ParcelModel("holonomic")
FRICTION = ParcelModel("unicycle", "friction", accel_max=2.9, alpha_max=26.0)
HOLONOMIC_FRICTION = ParcelModel("holonomic", "friction", accel_max=2.9, alpha_max=26.0)


def _cfg(*overrides: str):
    return load_scenario("conveyor", list(overrides)).controller


def _rollout(model: ParcelModel, x0: np.ndarray, inputs: np.ndarray, ts: float) -> np.ndarray:
    """The model's own nonlinear step applied to a sequence of inputs: (H+1, nx)."""
    step = model.step_function(ts, "euler")
    out = [np.asarray(x0, dtype=float)]
    for u in inputs:
        out.append(np.asarray(step(out[-1], u)).reshape(-1))
    return np.array(out)


def test_holonomic_step_moves_sideways_in_the_parcel_frame():
    pose = np.array([1.0, 2.0, math.pi / 2])  # facing +y: the parcel's left is −x
    moved = twist_step(pose, np.array([0.0, 0.4, 0.0]), 0.5)
    np.testing.assert_allclose(moved, [0.8, 2.0, math.pi / 2], atol=1e-15)
    # with v_y = 0 the twist step is the paper's unicycle Euler step, bit for bit
    uni = twist_step(pose, np.array([0.3, 0.0, 1.0]), 0.05)
    np.testing.assert_array_equal(uni, pose + 0.05 * np.array([0.3 * math.cos(pose[2]), 0.3 * math.sin(pose[2]), 1.0]))


@pytest.mark.parametrize("change", [0.0, 0.05, 0.145])
def test_friction_step_is_the_exact_ramp_of_a_bounded_acceleration(change):
    """Straight line: from ν the parcel accelerates at a until it reaches u; distance = u·Ts − Δ²/(2a)."""
    a, ts, nu = 2.9, 0.05, 0.3
    model = ParcelModel("unicycle", "friction", accel_max=a, alpha_max=26.0)
    x = np.asarray(model.step_function(ts, "euler")([0.0, 0.0, 0.0, nu, 0.0], [nu + change, 0.0])).reshape(-1)
    tau = change / a
    exact = nu * tau + 0.5 * a * tau**2 + (nu + change) * (ts - tau)
    assert x[0] == pytest.approx(exact, abs=1e-9)
    np.testing.assert_allclose(x[3:], [nu + change, 0.0])  # the parcel's twist has become the command


@pytest.mark.parametrize("model", [HOLONOMIC, FRICTION, HOLONOMIC_FRICTION], ids=lambda m: f"{m.kind}-{m.dynamics}")
def test_lmpc_prediction_matches_the_nonlinear_model_to_first_order(model):
    ctrl = LinearMPC(_cfg("controller.lmpc.formulation=tracking"), model)
    states, twist = LANE.window(60, 5)
    x = np.r_[states[0] + [0.004, -0.003, 0.01], twist[0]]
    qp = ctrl.build_qp(x, states, twist)
    sol, _ = ctrl.solve_qp(qp)
    u = (sol + qp.u_nominal).reshape(-1, model.nu)
    exact = _rollout(model, model.state(x[:3], x[3:]), u, 0.05)
    predicted = qp.predict(sol)
    # the neglected terms are second order in the deviation from the nominal (poses and inputs)
    deviation = max(np.abs(exact[:, :3] - states).max(), np.abs(sol).max())
    assert np.abs(predicted - exact).max() < 10 * deviation**2 + 1e-9


def test_parcels_of_other_friction_limits_share_one_condensing_and_keep_their_own_bounds():
    """A flow's parcels differ in μ, mass and size: one CasADi function serves them all, fed each one's limits."""
    cfg = _cfg("controller.lmpc.formulation=tracking")
    models = [ParcelModel("unicycle", "friction", accel_max=a, alpha_max=26.0) for a in (0.5, 1.0, 60.0)]
    ctrls = [LinearMPC(cfg, m) for m in models]
    assert all(c._fn is ctrls[0]._fn for c in ctrls)
    states, twist = LANE.window(60, 5)
    x = np.r_[states[0] + [-0.05, 0.0, 0.0], 0.0, 0.0]  # behind the reference, from rest
    first = []
    for model, ctrl in zip(models, ctrls, strict=True):
        qp = ctrl.build_qp(x, states, twist)
        sol, _ = ctrl.solve_qp(qp)
        u = (sol + qp.u_nominal).reshape(-1, 2)
        assert abs(u[0, 0]) <= model.accel_max * 0.05 + 1e-9  # from rest: |v| ≤ a·Ts
        first.append(u[0, 0])
    assert first[0] == pytest.approx(0.5 * 0.05, rel=1e-6) and first[1] == pytest.approx(1.0 * 0.05, rel=1e-6)
    assert first[2] < 60.0 * 0.05 - 1.0  # the loosest is not held by its bound


@pytest.mark.parametrize("model", [HOLONOMIC, HOLONOMIC_FRICTION], ids=lambda m: m.dynamics)
def test_holonomic_qp_keeps_the_speed_octagon_and_backends_agree(model):
    ctrl = LinearMPC(_cfg("controller.v_max=0.2", "controller.lmpc.formulation=tracking"), model)
    states, twist = LANE.window(40, 5)
    x = np.r_[states[0] + [-0.3, 0.2, 0.0], 0.0, 0.0, 0.0]  # far behind and aside: the bound is active
    qp = ctrl.build_qp(x, states, twist)
    assert qp.G is not None
    solutions = {}
    for name in ["auto", "piqp", "daqp", *qpsolvers.available_solvers]:
        backend = make_backend(name) if name in ("auto", "piqp", "daqp") else QpsolversBackend(name)
        sol, _ = backend.solve(qp.P, qp.q, qp.lb, qp.ub, None, qp.G, qp.h)
        assert sol is not None, name
        solutions[name] = sol
        assert np.all(qp.G @ sol <= qp.h + 1e-6)
        u = (sol + qp.u_nominal).reshape(-1, 3)
        assert np.all(np.hypot(u[:, 0], u[:, 1]) <= 0.2 + 1e-6)  # the inscribed octagon never exceeds v_max
    speed = np.hypot(*(solutions["auto"] + qp.u_nominal).reshape(-1, 3)[:, :2].T).max()
    assert speed > 0.2 * math.cos(math.pi / 8) - 1e-6  # and gives at least its apothem: the bound is active
    cost = {name: 0.5 * s @ qp.P @ s + qp.q @ s for name, s in solutions.items()}
    assert max(cost.values()) - min(cost.values()) < 1e-6 * max(1.0, abs(cost["auto"]))


@pytest.mark.parametrize("kind", ["lmpc", "nmpc", "feedforward"])
def test_friction_controllers_never_ask_for_more_than_friction_gives(kind):
    """From rest, a path at 0.5 m/s: every command differs from the parcel's twist by at most a·Ts."""
    cfg = _cfg(f"controller.kind={kind}")
    model = ParcelModel("unicycle", "friction", accel_max=0.3 * 9.81, alpha_max=26.0)
    ctrl = {"lmpc": LinearMPC, "nmpc": NonlinearMPC, "feedforward": FeedforwardController}[kind](cfg, model)
    plant = KinematicPlant(np.zeros((1, 3)), ts=0.05, noise_variance=0.0, seed=0, friction_limits=[[2.943, 26.0]])
    xs = np.column_stack([0.5 * 0.05 * np.arange(60), np.zeros(60)])
    from twin.reference import from_positions

    ref = from_positions(xs, 0.05)
    for k in range(40):
        x = np.r_[plant.observe()[0], plant.twists()[0]]
        states, twist = ref.window(k, cfg.horizon)
        res = ctrl.step(x, states, twist)
        assert abs(res.u[0] - x[3]) <= 2.943 * 0.05 + 1e-6
        plant.step(res.u[None])
    assert step_log_metrics(plant.log)["slip_max"] < 1e-6  # the plant's friction was never exceeded


def test_kinematic_plant_friction_accelerates_at_mu_g():
    plant = KinematicPlant(np.zeros((1, 3)), ts=0.05, noise_variance=0.0, seed=0, friction_limits=[[2.0, 10.0]])
    for k in range(1, 6):
        plant.step(np.array([[1.0, 0.0, 0.0]]))  # the surface jumps to 1 m/s: the parcel slips
        t = 0.05 * k
        assert plant.observe()[0, 0] == pytest.approx(0.5 * 2.0 * t**2, rel=1e-9)
        assert plant.twists()[0, 0] == pytest.approx(2.0 * t, rel=1e-9)
        assert plant.log.slip[-1][0] == pytest.approx(1.0 - 2.0 * t, rel=1e-9)


def test_nmpc_holonomic_speed_bound_is_the_exact_circle():
    ctrl = NonlinearMPC(_cfg("controller.kind=nmpc", "controller.v_max=0.2"), HOLONOMIC)
    states, twist = LANE.window(40, 5)
    res = ctrl.step(states[0] + [-0.3, 0.2, 0.0], states, twist)
    assert res.ok and math.hypot(res.u[0], res.u[1]) == pytest.approx(0.2, abs=1e-6)


@pytest.mark.parametrize("model", ["unicycle", "holonomic"])
def test_feedforward_alone_follows_the_reference_and_feedback_removes_an_offset(model):
    cfg = _cfg("controller.kind=feedforward")
    parcel = ParcelModel(model)
    ctrl = FeedforwardController(cfg, parcel)
    x = FIG8.states[0] + [0.02, -0.02, 0.05]
    errors = []
    for k in range(FIG8.steps - 1):
        states, twist = FIG8.window(k, cfg.horizon)
        errors.append(math.hypot(*(states[0, :2] - x[:2])))
        x = twist_step(x, ctrl.step(x, states, twist).u, cfg.ts)
    assert errors[0] > 0.028 and max(errors[100:]) < 0.01  # the offset decays, the tracking stays close


def test_holonomic_lane_change_beats_the_unicycle_on_the_kinematic_plant():
    from twin import run

    common = {"plant.kind": "kinematic", "reference.kind": "lane_change", "reference.size": [1.6, 0.3]}
    uni = run(load_scenario("conveyor", common)).metrics
    hol = run(load_scenario("conveyor", {**common, "controller.model": "holonomic"})).metrics
    assert hol["rms_pos"] < 0.2 * uni["rms_pos"] and hol["rms_theta"] < math.radians(1.0)
    assert hol["max_abs_v_y"] > 0.05 and uni["max_abs_v_y"] == 0.0  # it moved sideways; the unicycle cannot


# --- the targets on the contact plant (measured figures in the README's model table) ---

START_FROM_REST = {
    "reference.kind": "lane_change",
    "reference.size": [1.6, 0.0001],  # a straight run: 1.6 m at 0.5 m/s from its first instant
    "reference.points": 65,
    "conveyor.friction": 0.3,
    "parcel.friction": 0.3,
}


def test_friction_dynamics_start_a_parcel_from_rest_without_slip():
    from twin import run

    bound = 0.5**2 / (2 * 0.3 * 9.81)  # v²/(2μg): the lag of a parcel accelerating at the friction limit
    kin = run(load_scenario("conveyor", START_FROM_REST)).metrics
    fric = run(load_scenario("conveyor", {**START_FROM_REST, "controller.dynamics": "friction"})).metrics
    assert kin["status"] == fric["status"] == "ok"
    assert fric["slip_max"] < 0.5 * kin["slip_max"]
    assert bound * 0.95 < fric["max_pos"] <= 1.3 * bound  # no controller beats the bound; this one stays near it
    # on the kinematic plant with friction dynamics (no soft contact) it is also the better tracker
    plant = {**START_FROM_REST, "plant.kind": "kinematic", "plant.dynamics": "friction"}
    kin_k = run(load_scenario("conveyor", plant)).metrics
    fric_k = run(load_scenario("conveyor", {**plant, "controller.dynamics": "friction"})).metrics
    assert fric_k["rms_pos"] <= kin_k["rms_pos"] and fric_k["slip_max"] < 1e-6 < kin_k["slip_max"]


def test_holonomic_lane_change_on_the_contact_plant():
    from twin import run

    common = {"reference.kind": "lane_change", "reference.size": [1.6, 0.3], "reference.points": 240}
    uni = run(load_scenario("conveyor", common)).metrics
    hol = run(load_scenario("conveyor", {**common, "controller.model": "holonomic"})).metrics
    assert hol["status"] == "ok" and hol["rms_pos"] < 0.2 * uni["rms_pos"] and hol["rms_theta"] < math.radians(1.0)


def test_conveyor_reaches_two_millimetres_with_si_weights():
    from twin import run

    m = run(load_scenario("conveyor")).metrics
    assert m["rms_pos"] <= 0.002 and m["rms_theta"] <= math.radians(1.0)
    paper_weights = run(load_scenario("conveyor", {"controller.tolerance": []})).metrics
    assert paper_weights["rms_pos"] > 2 * m["rms_pos"]  # Q = 1000·I keeps the heading and gives up position


def test_qp_allocation_reports_what_a_speed_limit_cannot_deliver(tmp_path):
    import csv

    from twin import run, save

    over = {"conveyor.allocation": "qp", "reference.points": 80, "controller.v_max": 0.3}
    free = run(load_scenario("conveyor", over)).metrics
    limited = run(load_scenario("conveyor", {**over, "conveyor.roller_speed_max": 0.2})).metrics
    rigid = run(load_scenario("conveyor", {"reference.points": 80})).metrics
    assert "allocation_residual_rms" not in rigid and free["allocation_residual_rms"] < 0.01
    assert limited["allocation_residual_rms"] > 5 * free["allocation_residual_rms"]
    result = run(load_scenario("conveyor", {**over, "conveyor.roller_speed_max": 0.2}))
    save(result, tmp_path, rrd=False)
    rows = list(csv.DictReader((tmp_path / "trace.csv").open()))
    residual = np.array([float(r["allocation_residual"]) for r in rows])
    assert residual.max() > 0.05 and np.sqrt(np.mean(residual**2)) == pytest.approx(
        result.metrics["allocation_residual_rms"], rel=1e-9
    )
    assert all(float(r["v_y"]) == 0.0 for r in rows)  # the unicycle never commands sideways


def test_qp_allocation_carries_a_parcel_over_seized_rollers():
    """30 % of the rollers seized: the healthy ones under the parcel make up for them (seed 0; 10 in the README)."""
    from twin import run

    faults = {"faults.dead_rollers": 0.3, "faults.dead_mode": "stuck"}
    rigid = run(load_scenario("conveyor", faults)).metrics
    qp = run(load_scenario("conveyor", {**faults, "conveyor.allocation": "qp"})).metrics
    assert qp["status"] == "ok" and qp["rms_pos"] <= 0.7 * rigid["rms_pos"]
    assert qp["allocation_residual_rms"] < 0.05  # what the command asks stays deliverable nearly always


def test_kinematic_plant_reports_the_twist_it_moved_with():
    plant = KinematicPlant(np.zeros((1, 3)), ts=0.05, noise_variance=0.0, seed=0)
    plant.step(np.array([[0.3, 0.0, 1.3]]))  # turning: the end heading differs from the start's
    np.testing.assert_array_equal(plant.twists(), [[0.3, 0.0, 1.3]])


def test_what_a_model_or_the_rollers_cannot_give_is_a_warning():
    from twin import prepare

    unicycle = prepare(load_scenario("lane_change", {"controller.model": "unicycle"})).warnings
    assert any("which a unicycle cannot follow" in w for w in unicycle)
    assert not prepare(load_scenario("lane_change")).warnings
    limited = {"conveyor.allocation": "qp", "conveyor.roller_speed_max": 0.3}
    warned = prepare(load_scenario("conveyor", limited)).warnings
    assert any("above conveyor.roller_speed_max = 0.3" in w for w in warned)


def test_plot_reads_a_trace_written_before_v_y_existed(tmp_path):
    import csv

    from twin import run, save
    from twin.outputs.figures import load_run

    save(run(load_scenario("conveyor", {"plant.kind": "kinematic", "reference.points": 20})), tmp_path, rrd=False)
    rows = list(csv.DictReader((tmp_path / "trace.csv").open()))
    with (tmp_path / "trace.csv").open("w", newline="") as fh:  # the columns of an older run
        writer = csv.DictWriter(fh, fieldnames=[k for k in rows[0] if k not in ("v_y", "allocation_residual")])
        writer.writeheader()
        writer.writerows({k: v for k, v in r.items() if k in writer.fieldnames} for r in rows)
    trace, _, _ = load_run(tmp_path)
    assert np.all(trace["v_y"] == 0.0) and len(trace["v_y"]) == 20
