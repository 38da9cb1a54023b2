"""The omni-wheel hexagonal cell kind: its layout, its wheels' two directions in MuJoCo, and runs through the seam."""

import math

import mujoco
import numpy as np
import pytest

from twin import load_scenario, prepare, run
from twin.cells.base import CellBuild
from twin.cells.omniwheel_hex import OmniwheelHex
from twin.cli import main
from twin.conveyor.hex_layout import HexLayout
from twin.errors import ScenarioError
from twin.outputs.playback import read_recording
from twin.outputs.recorder import RerunRecorder
from twin.plant.contact import ContactPlant

HEX = ["conveyor.cell=omniwheel_hex", "conveyor.rows=13", "conveyor.cols=11", "controller.model=holonomic"]
G = 9.81


def _straight(*more: str, axis: str = "x", points: int = 60) -> list[str]:
    """A 0.5 m run at a fixed heading on the 2 m × 2 m hexagonal surface, `points` steps."""
    ends = ("[-0.25,0.0]", "[0.25,0.0]") if axis == "x" else ("[0.0,-0.25]", "[0.0,0.25]")
    return [
        *HEX,
        "reference.kind=route",
        f"reference.waypoints=[{ends[0]},{ends[1]}]",
        "reference.heading=fixed",
        f"reference.points={points}",
        *more,
    ]


# --- the layout ---


def test_modules_tile_at_root3_side_with_three_wheels_at_120_degrees_driving_tangentially():
    side = 0.1
    layout = HexLayout.of(4, 5, side)
    assert layout.centers.shape == (4 * 5 * 3, 2)
    modules = layout.centers.reshape(-1, 3, 2).mean(axis=1)  # a module's wheels stand around its centre
    gaps = np.hypot(*(modules[:, None] - modules[None]).transpose(2, 0, 1))
    np.fill_diagonal(gaps, np.inf)
    np.testing.assert_allclose(gaps.min(axis=1), math.sqrt(3) * side)  # edge to edge: every neighbour at √3·a
    rel = layout.centers.reshape(-1, 3, 2) - modules[:, None]
    np.testing.assert_allclose(np.hypot(rel[..., 0], rel[..., 1]), 0.5 * side)  # on a circle of radius a/2
    d = layout.drive_directions(layout.centers).reshape(-1, 3)
    turns = np.mod(np.diff(d, axis=1), 2 * math.pi)
    np.testing.assert_allclose(turns, 2 * math.pi / 3)  # exactly 120° apart
    along = np.stack([np.cos(d), np.sin(d)], axis=-1)
    np.testing.assert_allclose(np.einsum("mwk,mwk->mw", along, rel), 0.0, atol=1e-12)  # tangential
    cross = rel[..., 0] * along[..., 1] - rel[..., 1] * along[..., 0]
    assert np.all(cross > 0)  # all the same way round: together they turn a parcel about the module
    # a wheel covers a third of a hexagon: pitch² · wheels = the modules' area
    assert layout.pitch**2 * len(layout.centers) == pytest.approx(20 * 1.5 * math.sqrt(3) * side**2)


def test_cells_near_finds_exactly_the_wheels_in_a_box_and_reads_only_modules_near_it():
    layout = HexLayout.of(9, 7, 0.1)
    rng = np.random.default_rng(0)
    half = layout.half_extent
    for _ in range(300):
        lo = rng.uniform(-half - 0.2, half)
        hi = lo + rng.uniform(0.0, 0.6, 2)
        p = layout.centers
        inside = np.flatnonzero(np.all((p >= lo) & (p <= hi), axis=1))
        np.testing.assert_array_equal(layout.cells_near(lo, hi), inside)
    # on 40 000 modules the answer comes from the modules near the box, not from every wheel
    big = HexLayout.of(200, 200, 0.1)
    near = big.cells_near(np.array([-0.1, -0.1]), np.array([0.1, 0.1]))
    assert 0 < len(near) < 20


def test_the_surface_bounds_every_module_and_is_centred():
    layout = HexLayout.of(13, 11, 0.1)
    np.testing.assert_allclose(layout.half_extent, [0.5 * 11.5 * math.sqrt(3) * 0.1, 1.0])
    assert np.all(np.abs(layout.centers) < layout.half_extent)  # every wheel within the modules' bounding box
    modules = layout.centers.reshape(-1, 3, 2).mean(axis=1)
    np.testing.assert_allclose(modules.min(axis=0), -modules.max(axis=0), atol=1e-12)  # centred on the origin


def test_faults_name_a_wheel_by_row_and_three_times_its_module_column_plus_the_wheel():
    setup = prepare(load_scenario("conveyor", [*HEX, "faults.dead_rollers=[[2,7]]"]))
    (dead,) = np.flatnonzero(setup.faults.dead)
    assert dead == 2 * 33 + 7  # module (2, 2), wheel 1
    with pytest.raises(ScenarioError, match=r"^faults\.dead_rollers\[0\] = \[0, 33\]: not a wheel of the 13 x 11"):
        prepare(load_scenario("conveyor", [*HEX, "faults.dead_rollers=[[0,33]]"]))


@pytest.mark.parametrize(
    ("over", "match"),
    [
        (["conveyor.hex_side=0.2"], r"^conveyor\.hex_side = 0\.2: has no effect with conveyor\.cell = 'steerable_"),
        ([*HEX, "conveyor.omniwheel_hex.wheel_diameter=0.09"], r"^conveyor\.omniwheel_hex\.wheel_diameter = 0\.09: "),
        ([*HEX, "faults.stuck_steering=[[1,2,0.3]]"], r"^faults\.stuck_steering\[0\] = \[1, 2, 0\.3\]: conveyor\.cell"),
        ([*HEX, "conveyor.hex_side=0"], r"^conveyor\.hex_side = 0(\.0)?: out of range"),
        (
            [*HEX, "conveyor.rows=60", "conveyor.cols=60", "conveyor.rollers=all"],
            r"^conveyor\.rows × conveyor\.cols = 3600 modules, 10800 cells with conveyor\.rollers = 'all'",
        ),
    ],
)
def test_bad_hexagonal_settings_are_refused_in_one_line(capsys, over, match):
    with pytest.raises(ScenarioError, match=match):
        prepare(load_scenario("conveyor", over))
    assert main(["run", "--quiet", "--no-rrd", *(a for o in over for a in ("--set", o))]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


# --- one wheel's two directions, measured in MuJoCo ---


def _wheel_field(spin: float, v0: tuple[float, float]) -> tuple[np.ndarray, float]:
    """A 5 kg 0.3 × 0.2 box on 10 × 10 wheels 60 mm apart, all driving along x at `spin` [m/s], started at `v0`.

    Returns the box's velocity (k, 2) every physics step over 0.3 s, and the wheels' radius.
    """
    kind = OmniwheelHex(load_scenario("conveyor", HEX).conveyor)
    spec = mujoco.MjSpec()
    spec.option.timestep = 0.002
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    names = [f"w{i}" for i in range(100)]
    for i, name in enumerate(names):
        x, y = (np.divmod(i, 10) - 4.5 * np.ones(2)) * 0.06
        kind.add_cell(spec, CellBuild(name, (float(x), float(y), kind.mount_height)), sleep=False)
    box = spec.worldbody.add_body(name="box", pos=[0, 0, kind.top + 0.075])
    box.add_freejoint()
    box.explicitinertial, box.mass, box.ipos = True, 5.0, [0, 0, 0]
    box.inertia = [5 * (0.2**2 + 0.15**2) / 12, 5 * (0.3**2 + 0.15**2) / 12, 5 * (0.3**2 + 0.2**2) / 12]
    box.add_geom(name="box", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.15, 0.1, 0.075], contype=0, conaffinity=0)
    for name in names:
        spec.add_pair(geomname1="box", geomname2=name, condim=3, friction=[1, 1, 0.005, 1e-4, 1e-4])
    model = spec.compile()
    data = mujoco.MjData(model)
    joints = kind.joints(model, names)
    everyone = np.arange(len(names))
    joints.advance(model, data, 100)  # settle on the wheels
    dof = model.jnt_dofadr[model.body("box").jntadr[0]]
    data.qvel[dof : dof + 2] = v0
    joints.drive(data, everyone, np.zeros(len(names)), np.full(len(names), spin / kind.radius))
    speeds = []
    for _ in range(150):
        joints.advance(model, data, 1)
        speeds.append(data.qvel[dof : dof + 2].copy())
    return np.array(speeds), kind.radius


def test_a_box_pushed_along_a_stopped_wheels_axle_slides_with_little_resistance():
    v, _ = _wheel_field(0.0, (0.0, 0.3))
    # after the first 20 ms (the passive rollers touched are spun up), the deceleration over g
    resistance = (v[10, 1] - v[-1, 1]) / ((len(v) - 11) * 0.002 * G)
    assert 0.0 <= resistance <= 0.05
    assert abs(v[-1, 0]) < 1e-4  # and it keeps to its line
    # the same push along the drive direction of the stopped wheels is braked at once: the test tells them apart
    w, _ = _wheel_field(0.0, (0.3, 0.0))
    assert abs(w[-1, 0]) < 0.02


def test_a_box_follows_the_wheels_surface_speed_along_their_drive_direction_while_sliding_across():
    v, _ = _wheel_field(0.3, (0.0, 0.0))
    assert v[-1, 0] == pytest.approx(0.3, rel=5e-3) and abs(v[-1, 1]) < 1e-4
    # sliding across at 0.3 m/s at the same time (the free angle reset keeps the axle level): the same speed
    both, _ = _wheel_field(0.3, (0.3, 0.3))
    assert both[-1, 0] == pytest.approx(0.3, rel=5e-3)
    assert both[-1, 1] > 0.25  # still sliding across, barely resisted


# --- the rest of the twin on omni-wheels, through the seam ---


@pytest.mark.parametrize(("rollers", "allocation"), [("all", "rigid"), ("pool", "rigid"), ("pool", "qp")])
def test_a_parcel_runs_on_omni_wheels_driven_along_their_drive_directions_only(rollers, allocation):
    over = _straight(f"conveyor.rollers={rollers}", f"conveyor.allocation={allocation}", axis="y")
    setup = prepare(load_scenario("conveyor", over))
    plant = ContactPlant(setup)
    m = plant.model
    assert m.nu == plant.bank.size and m.njnt == 2 * plant.bank.size + 1  # driven and free hinge per wheel
    assert not any("steer" in m.joint(i).name for i in range(m.njnt))
    result = run(setup, plant_factory=lambda _: plant)
    metrics = result.metrics
    assert metrics["status"] == "ok" and metrics["cell"] == "omniwheel_hex"
    assert metrics["rms_pos"] < 2e-3 and metrics["rms_theta"] < math.radians(0.5)
    assert result.trace.x[-1, 0, 1] == pytest.approx(0.25, abs=3e-3)  # carried along y, which no wheel drives alone
    direction = setup.cell.drives(setup.layout).direction
    commanded = np.concatenate(plant.log.commanded)
    along = direction[np.concatenate(plant.log.driven)]
    across = commanded[:, 0] * np.sin(along) - commanded[:, 1] * np.cos(along)
    assert np.abs(across).max() < 1e-12 and np.abs(commanded).max() > 0.05  # each wheel only along its direction


def test_a_pooled_wheel_keeps_its_passive_rollers_spin_while_it_has_no_body():
    setup = prepare(load_scenario("conveyor", _straight()))
    plant = ContactPlant(setup)
    joints, data = plant.rollers, plant.data
    slots = np.array([0, 1])
    data.qvel[joints.passive_dof[slots]] = [4.0, -2.0]
    data.qvel[joints.spin_dof[slots]] = [3.0, 0.0]
    state = joints.save(data, slots)
    assert state.shape == (2, joints.state_size) and state[:, -1].tolist() == [4.0, -2.0]
    assert not data.qvel[joints.passive_dof[slots]].any()  # a body that leaves stops
    decay = joints.passive_decay
    joints.restore(plant.model, data, slots, state, np.array([0.0, decay]), np.ones(2))
    np.testing.assert_allclose(data.qvel[joints.passive_dof[slots]], [4.0, -2.0 / math.e])
    np.testing.assert_allclose(joints.angles(data, slots), state[:, 0])


@pytest.mark.parametrize("faults", [[], ["faults.dead_rollers=0.1"]])
def test_pooled_wheels_carry_the_parcel_as_a_wheel_body_per_cell_does(faults):
    over = ["reference.points=120", *faults]
    full = run(load_scenario("conveyor_hex", [*over, "conveyor.rollers=all"]))
    pool = run(load_scenario("conveyor_hex", over))
    assert full.metrics["status"] == pool.metrics["status"] == "ok"
    assert pool.metrics["roller_bodies"] < full.metrics["roller_bodies"] == 429
    # the same motion to 0.01 mm and 0.01 mrad: a wheel without a body lets its spins decay in closed form, where
    # a body of its own decays them by the integrator (and sleeps once slow enough)
    assert np.abs(full.trace.x - pool.trace.x).max() < 1e-5


def test_the_pool_is_sized_by_the_parcel_not_by_the_surface():
    small, large = (
        run(load_scenario("conveyor_hex", ["reference.points=20", f"conveyor.rows={n}", f"conveyor.cols={n}"])).metrics
        for n in (20, 200)
    )
    assert large["rollers"] == 100 * small["rollers"] == 120_000
    assert large["roller_bodies"] == small["roller_bodies"] and large["status"] == "ok"


def test_a_seized_wheel_brakes_its_axle_only_and_a_dead_one_gives_no_torque():
    over = [*HEX, "conveyor.rollers=all", "faults.dead_rollers=[[6,16],[6,17]]", "faults.dead_mode=stuck"]
    setup = prepare(load_scenario("conveyor", over))
    plant = ContactPlant(setup)
    j, m = plant.rollers, plant.model
    cells = np.flatnonzero(setup.faults.dead)
    healthy = 0
    assert (m.dof_damping[j.spin_dof[cells]] > 100 * m.dof_damping[j.spin_dof[healthy]]).all()  # braked axle
    np.testing.assert_array_equal(m.dof_damping[j.passive_dof[cells]], m.dof_damping[j.passive_dof[healthy]])
    # the pid's kv (its bias term on the velocity): none on a dead wheel
    assert (m.actuator_biasprm[j.spin_actuator[cells]] == 0.0).all()
    assert m.actuator_biasprm[j.spin_actuator[healthy]].any()


def test_ten_percent_dead_wheels_with_qp_still_track():
    over = _straight("conveyor.allocation=qp", "faults.dead_rollers=0.1", "conveyor.roller_speed_max=1.1")
    healthy = run(load_scenario("conveyor", _straight("conveyor.allocation=qp"))).metrics
    metrics = run(load_scenario("conveyor", over)).metrics
    assert metrics["status"] == "ok" and metrics["rms_pos"] < 2e-3
    assert metrics["roller_speed_peak"] <= 1.1 + 1e-3
    assert healthy["rms_pos"] < 2e-3


def test_the_recording_draws_the_wheels_as_discs_across_their_drive_directions(tmp_path):
    setup = prepare(load_scenario("conveyor", _straight(points=30)))
    path = tmp_path / "run.rrd"
    assert run(setup, recorder=RerunRecorder(path=path)).metrics["status"] == "ok"
    rec = read_recording(path)
    for entity in ("/world/rollers", "/world/rollers/driven", "/world/field/commanded"):
        assert entity in rec.entities, entity
    _, quats = rec.column("/world/rollers/driven", "Cylinders3D:quaternions")
    assert all(len(q) for q in quats)
    x, y, z, w = np.array(quats[-1]).T
    axis = np.column_stack([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])  # a cylinder's z
    _, colors = rec.column("/world/rollers/driven", "Cylinders3D:colors")
    assert len(colors[-1]) == len(axis)
    directions = {round(math.degrees(math.atan2(-ax, ay))) % 360 for ax, ay, _ in axis}  # axle ⟂ drive direction
    assert directions <= {90, 210, 330} and len(directions) == 3


# --- the hexagonal targets (contact plant) ---


def test_conveyor_hex_tracks_the_figure_eight_within_2_mm_and_1_degree_below_the_wheel_speed_limit():
    metrics = run(load_scenario("conveyor_hex")).metrics
    assert metrics["status"] == "ok" and metrics["cell"] == "omniwheel_hex"
    assert metrics["rms_pos"] <= 2e-3 and metrics["rms_theta"] <= math.radians(1.0)
    assert metrics["roller_speed_peak_commanded"] <= 1.1 and metrics["roller_speed_peak"] <= 1.1


def test_the_qp_holds_every_wheel_at_the_speed_limit_where_the_rigid_field_would_exceed_it():
    fast = ["reference.points=150", "controller.v_max=2.0", "controller.omega_max=5.0"]
    rigid = run(load_scenario("conveyor_hex", [*fast, "conveyor.allocation=rigid", "conveyor.roller_speed_max=0"]))
    qp = run(load_scenario("conveyor_hex", fast)).metrics
    assert rigid.metrics["roller_speed_peak_commanded"] > 1.5  # the path asks for more than 1.1 m/s somewhere
    assert qp["status"] == "ok" and qp["roller_speed_peak_commanded"] <= 1.1 + 1e-9
    assert qp["roller_speed_peak"] <= 1.1 * 1.005  # the speed loops overshoot their setpoints by < 0.5 %
    assert qp["allocation_residual_max"] > 0.1  # and the shortfall is reported


def _turn_then_move(path) -> list[str]:
    """The 0.6 × 0.4 m test parcel turned 90° in place over 1.5 s, moved 0.5 m in 1 s, then held for 1 s."""
    ts = 0.05
    t = np.arange(0.0, 3.5 + 1e-9, ts)
    ramp = lambda s: np.clip(s, 0, 1) ** 3 * (10 - 15 * np.clip(s, 0, 1) + 6 * np.clip(s, 0, 1) ** 2)  # noqa: E731
    theta = 0.5 * math.pi * ramp(t / 1.5)
    x = -0.25 + 0.5 * ramp(t - 1.5)
    np.savetxt(
        path, np.column_stack([t, x, np.full_like(t, 0.037), theta]), delimiter=",", header="t,x,y,theta", comments=""
    )
    corner = np.abs(np.gradient(x, ts)) + np.abs(np.gradient(theta, ts)) * math.hypot(0.3, 0.2)
    assert 0.8 < corner.max() <= 1.1  # the reference keeps every corner within 1.1 m/s
    return ["reference.kind=csv", f"reference.path={path}", "parcel.size=[0.6,0.4,0.3]", "parcel.mass=10.0"]


def test_the_test_parcel_turned_in_place_and_moved_ends_within_2_mm_and_half_a_degree(tmp_path):
    result = run(load_scenario("conveyor_hex", _turn_then_move(tmp_path / "turn.csv")))
    assert result.metrics["status"] == "ok"
    error = result.trace.x_ref[-1, 0] - result.trace.x[-1, 0]
    assert math.hypot(error[0], error[1]) <= 2e-3 and abs(error[2]) <= math.radians(0.5)
    assert result.trace.x[-1, 0, 2] == pytest.approx(0.5 * math.pi, abs=math.radians(0.5))  # it did turn
    assert result.metrics["roller_speed_peak"] <= 1.1


def test_a_lane_change_at_fixed_heading_on_omni_wheels_within_1_mm():
    over = ["conveyor.cell=omniwheel_hex", "conveyor.rows=13", "conveyor.cols=11", "conveyor.allocation=qp"]
    metrics = run(load_scenario("lane_change", [*over, "conveyor.roller_speed_max=1.1"])).metrics
    assert metrics["status"] == "ok" and metrics["rms_pos"] <= 1e-3 and metrics["max_abs_v_y"] > 0.05


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_ten_percent_dead_wheels_with_qp_stay_within_one_and_a_half_times_the_healthy_run(seed):
    healthy = run(load_scenario("conveyor_hex", [f"seed={seed}"])).metrics
    dead = run(load_scenario("conveyor_hex", [f"seed={seed}", "faults.dead_rollers=0.1"])).metrics
    assert dead["status"] == "ok" and dead["rms_pos"] <= 1.5 * healthy["rms_pos"]


@pytest.mark.parametrize("plant", ["kinematic", pytest.param("contact", marks=pytest.mark.slow)])
@pytest.mark.parametrize("name", ["singulate_hex", "sort_hex"])
def test_the_hexagonal_flows_deliver_every_parcel_at_2400_per_hour_without_collisions(name, plant):
    scenario = load_scenario(name, [f"plant.kind={plant}"])
    assert scenario.flow.rate == 2400.0 and scenario.conveyor.cell == "omniwheel_hex"
    metrics = run(scenario).metrics
    assert metrics["status"] == "ok" and metrics["arrived"] > 30
    assert metrics["delivered"] == metrics["arrived"] and metrics["collisions"] == 0
    if name == "singulate_hex":
        assert metrics["gap_error_rms"] <= 0.15 * scenario.flow.gap
    else:
        assert metrics["sort_accuracy"] == 1.0


@pytest.mark.parametrize("controller", ["nmpc", "feedforward"])
def test_the_other_controllers_track_on_omni_wheels_with_the_holonomic_model(controller):
    metrics = run(load_scenario("conveyor", _straight(f"controller.kind={controller}", axis="y"))).metrics
    assert metrics["status"] == "ok" and metrics["rms_pos"] < 2e-3 and metrics["cell"] == "omniwheel_hex"


def test_the_mpc_through_tracking_v0_on_omni_wheels_reproduces_twin_run():
    import gymnasium

    import twin.envs  # noqa: F401  (registers the environments)
    from twin.envs import MpcPolicy, evaluate

    scenario = load_scenario("conveyor_hex", ["reference.points=60", "reference.laps=0.15"])
    env = gymnasium.make("twin/Tracking-v0", scenario=scenario)
    episode = evaluate(env, MpcPolicy(env), 1, seed=scenario.seed)[0]
    ref = run(scenario).metrics
    assert episode["steps"] == ref["steps"] == 60
    for key in ("rms_pos", "rms_theta", "slip_rms"):
        assert episode[key] == pytest.approx(ref[key], rel=1e-6, abs=1e-12), key


def test_flow_v0_runs_the_hexagonal_singulator_on_the_contact_plant():
    import gymnasium

    import twin.envs  # noqa: F401  (registers the environments)
    from twin.envs import MpcPolicy, evaluate

    env = gymnasium.make("twin/Flow-v0", scenario="singulate_hex", overrides={"flow.duration": 4.0})
    episode = evaluate(env, MpcPolicy(env), 1, seed=0)[0]
    assert episode["status"] == "ok" and episode["delivered"] == episode["arrived"] > 0
