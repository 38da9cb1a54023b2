"""The surface plant: parcels on carriers at the cells' field, the actuator response, agreement with contact."""

import math
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import twin.envs  # noqa: F401  (registers the environments)
from twin import load_scenario, prepare, run
from twin.cli import main
from twin.conveyor.allocation import inside
from twin.plant.carriers import carried_twist, carried_twists
from twin.plant.response import CellStates, Channel, Response, Servo, _steer_lag, cell, measured, steer_step
from twin.plant.surface import SurfacePlant

SHORT = {"reference.points": 60, "reference.laps": 0.15}  # 3 s of the default path, at its speed
HEX = {"conveyor.cell": "omniwheel_hex", "conveyor.rows": 13, "conveyor.cols": 11, "controller.model": "holonomic"}


def _plant(overrides=None) -> SurfacePlant:
    return SurfacePlant(prepare(load_scenario("conveyor", {"plant.kind": "surface", **(overrides or {})})))


def _hold(plant, u, steps: int) -> np.ndarray:
    """Command the parcel-frame twist `u` (3,) for `steps` control steps; the world velocities (steps, 3)."""
    out = []
    for _ in range(steps):
        plant.expect([plant.observe()[0][None]])
        plant.step(np.array([u], dtype=float))
        assert plant.outcome.ok, plant.outcome
        out.append(plant.parcels.state(plant.data)[1][0])
    return np.array(out)


# --- a parcel on its carrier ---


def test_a_box_on_its_carrier_moves_at_the_commanded_speed_in_the_commanded_direction():
    plant = _plant()
    start = plant.observe()[0]
    v = _hold(plant, [0.3, 0.0, 0.0], 20)  # 1 s
    end = plant.observe()[0]
    heading = np.array([math.cos(end[2]), math.sin(end[2])])  # the parcel-frame x axis, where it points now
    np.testing.assert_allclose(v[-1, :2], 0.3 * heading, atol=2e-4)
    assert abs(v[-1, 2]) < 1e-3 and abs(end[2] - start[2]) < 0.05
    assert plant.model.nbody == 1 + 2 and plant.model.njnt == 1  # the world, the parcel, its carrier: no cell bodies
    assert plant.model.npair == 1


def test_a_setpoint_change_is_not_instantaneous():
    """The first step's cells ramp at the spin's rate limit: the parcel ends it slower than a settled surface would."""
    plant = _plant()
    plant.expect([plant.observe()[0][None]])
    plant.step(np.array([[0.3, 0.0, 0.0]]))
    first = plant.log.achieved[-1]
    assert np.allclose(np.hypot(*first.T), 0.3, atol=1e-6)  # reached by the end of the 50 ms step …
    plant.states.set(plant.driven, plant.data.time, plant.states.angle_now[plant.driven], np.zeros(len(plant.driven)))
    spin = plant.states.spins(plant.driven, plant.data.time + np.array([0.002]))[0]
    assert np.all(spin * plant.radius > 0.25)  # … and 2 ms after a stop is set the cells still move (≈ 0.28 m/s)


# --- the response model ---


def test_a_first_order_channel_reaches_63_percent_at_its_time_constant():
    channel = Channel(rate=math.inf, tau=0.02)
    t = np.array([[0.0], [0.02], [0.04], [1.0]])
    y, r = channel.at(np.zeros(1), np.zeros(1), np.array([2.0]), t)
    np.testing.assert_allclose(y[:, 0], 2.0 * (1.0 - np.exp(-t[:, 0] / 0.02)), rtol=1e-12)
    np.testing.assert_allclose(r[:, 0], 2.0)  # no rate limit: the setpoint jumps


def test_a_rate_limited_channel_ramps_then_lags_by_its_time_constant():
    channel = Channel(rate=10.0, tau=0.01)
    t = np.linspace(0.0, 0.5, 501)[:, None]
    y, r = channel.at(np.zeros(1), np.zeros(1), np.array([1.0]), t)
    np.testing.assert_allclose(r[:, 0], np.minimum(10.0 * t[:, 0], 1.0), atol=1e-12)
    # a lagged ramp trails by rate·τ once the start has faded, then decays to the target
    k = 60  # t = 0.06 s, well before the ramp ends at 0.1 s
    assert y[k, 0] == pytest.approx(10.0 * t[k, 0] - 0.1 + 0.1 * math.exp(-6.0), rel=1e-9)
    ydot = np.diff(y[:, 0]) / np.diff(t[:, 0])
    lagged = np.diff(y[:, 0]) / 0.001
    np.testing.assert_allclose(ydot, lagged)
    # the same trajectory integrated step by step (Euler, 1 µs) agrees
    fine = np.arange(0.0, 0.2, 1e-6)
    yy, ref = 0.0, np.minimum(10.0 * fine, 1.0)
    out = np.empty(len(fine))
    for i, rr in enumerate(ref):
        out[i] = yy
        yy += (rr - yy) / 0.01 * 1e-6
    exact, _ = channel.at(np.zeros(1), np.zeros(1), np.array([1.0]), fine[::1000, None])
    np.testing.assert_allclose(exact[:, 0], out[::1000], atol=1e-4)


def test_the_first_steps_steering_is_the_contact_plants():
    """From rest, the cells under the parcel turn as the contact plant's hinges do (a first-order lag was 6° ahead).

    Each at its load: a cell under more of the parcel's weight turns slower (its contacts' friction).
    """
    from twin.episode import held_rollout
    from twin.plant.contact import ContactPlant

    angles = []
    for cls, kind in ((SurfacePlant, "surface"), (ContactPlant, "contact")):
        plant = cls(prepare(load_scenario("conveyor", {"plant.kind": kind})))
        u = np.array([0.315, 0.0, 0.0])
        plant.expect([held_rollout(plant.observe()[0], u, 0.05, 5)])
        plant.step(u[None])
        angles.append((plant.log.driven[-1], plant.log.roller_angle[-1]))
    (cells, surface), (contact_cells, contact) = angles
    np.testing.assert_array_equal(cells, contact_cells)
    assert 0.4 < contact.mean() < 0.7  # still turning towards the field (0.93 rad) at the end of the first 50 ms
    assert abs(surface.mean() - contact.mean()) < np.radians(0.5)  # measured 0.1° (without the drag: 1.1°)
    np.testing.assert_allclose(surface, contact, atol=np.radians(3.5))  # measured 2.3° (4.7°)


def test_a_saturated_servo_starts_as_a_parabola_then_trails_a_ramp_by_its_lag():
    """Semi-implicit Euler at the torque limit: θ_k = a·dt²·k(k+1)/2 exactly; unsaturated it trails a ramp by `lag`."""
    dt, steps = 0.002, 10
    state = (np.zeros(1), np.zeros(1), np.zeros(1))
    angles = Servo(rate=1e6, accel=100.0, stiffness=1e8, lag=0.02).advance(*state, np.array([1.0]), dt, steps)[:, 0]
    k = np.arange(steps + 1)
    np.testing.assert_allclose(angles, 100.0 * dt**2 * k * (k + 1) / 2, rtol=1e-12)
    servo = Servo(rate=1.0, accel=1e9, stiffness=1e4, lag=0.02)  # slewed to a far target: a ramp at 1 rad/s
    ramp = servo.advance(np.zeros(1), np.zeros(1), np.zeros(1), np.array([10.0]), dt, 1000)[:, 0]
    trail = dt * np.arange(1001) - ramp  # the slewed setpoint is k·dt·rate after k steps
    # one step behind a target set at the step's start, as the contact plant's lag is measured: lag − dt behind it
    assert trail[-1] == pytest.approx(0.02 - dt, rel=1e-9)


@pytest.mark.parametrize("kv", [0.2, 0.1, 0.8])  # the default damping, half and four times it
@pytest.mark.parametrize("step", [math.pi / 2, 0.3, 0.05, 0.005])
def test_the_fitted_servo_steps_as_the_contact_plants_cell_large_or_small(step, kv):
    """A 90° step is slew- and torque-limited, a small one linear: the one servo reproduces the hinge at both."""
    setup = prepare(load_scenario("conveyor", {"conveyor.steer_kv": kv}))
    dt = setup.scenario.conveyor.timestep
    servo = measured(setup.cell, dt, key=("test", setup.scenario.conveyor)).steer
    assert servo is not None
    model, data, joints = cell(setup.cell, dt)
    physics = steer_step(model, data, joints, step, 150)
    model_angles = servo.advance(np.zeros(1), np.zeros(1), np.zeros(1), np.array([step]), dt, 150)[1:, 0]
    assert np.sqrt(np.mean((model_angles - physics) ** 2)) < 0.01 * step  # within 1 % of the step, RMS
    assert np.max(model_angles) == pytest.approx(np.max(physics), rel=0.01)  # the overshoot too


def test_a_target_changed_midway_continues_from_where_the_cell_stood():
    states = CellStates(
        Response(Channel(100.0, 0.005), Servo(10.0, 200.0, 1e4, 0.01)),
        np.zeros(2),
        np.full(2, np.nan),
        np.zeros(2, bool),
    )
    cells = np.arange(2)
    states.set(cells, 0.0, np.array([1.0, 1.0]), np.array([5.0, 5.0]))
    turned = states.steer(cells, 0.002, 15)  # 30 ms
    spin = states.spins(cells, np.array([0.03]))
    states.set(cells[:1], 0.03, np.array([0.0]), np.array([0.0]))  # cell 0 turns back and stops at t = 0.03 s
    np.testing.assert_allclose(states.spins(cells, np.array([0.03])), spin, atol=1e-12)  # no jump at the change
    np.testing.assert_array_equal(states.angle_now, turned[-1])
    later = states.steer(cells, 0.002, 50)
    np.testing.assert_array_equal(later[0], turned[-1])  # it goes on from where it stood
    slower = states.spins(cells, np.array([0.13]))
    assert slower[0, 0] < spin[0, 0] and slower[0, 1] >= spin[0, 1]  # only cell 0 slows
    assert later[-1, 0] < later[:, 0].max() and later[-1, 0] < later[-1, 1]  # and turns back (after its own lag)
    states.rest(cells[1:])  # no parcel near cell 1 any more: it stands where it is
    assert states.steer(cells[1:], 0.002, 5)[-1, 0] == later[-1, 1]


def test_a_steps_stretches_are_the_trapezoid_of_its_physics_steps_angles(default_cell):
    """`CellStates.advance` (the plant's one compiled loop) against `steer`'s angle at every physics step."""
    _, response = default_cell
    cells = np.arange(3)
    twins = [CellStates(response, np.zeros(3), np.array([np.nan, np.nan, 0.3]), np.zeros(3, bool)) for _ in range(2)]
    for states in twins:
        states.set(cells, 0.0, np.array([1.2, -0.4, 1.0]), np.array([10.0, 5.0, 2.0]))
    loads = (np.array([2.0, 0.0, 2.0]), np.array([8.0, 0.0, 8.0]))
    lengths = np.array([5, 5, 4, 5, 5])
    times = np.array([0.005, 0.015, 0.024, 0.033, 0.043, 0.048])
    spins, mean = twins[0].advance(cells, times, 0.002, lengths, loads)
    steps = twins[1].steer(cells, 0.002, int(lengths.sum()), loads)
    halfway = 0.5 * (steps[:-1] + steps[1:])
    trapezoid = np.add.reduceat(halfway, np.cumsum(lengths) - lengths, axis=0) / lengths[:, None]
    np.testing.assert_allclose(mean, trapezoid, rtol=1e-14, atol=1e-16)  # numpy sums in its own order
    np.testing.assert_array_equal(spins, twins[1].spins(cells, times))
    for name in ("angle_now", "rate", "setpoint", "target"):
        np.testing.assert_array_equal(getattr(twins[0], name), getattr(twins[1], name))
    assert mean[-1, 2] == 0.3 and mean[-1, 0] > 0.2 and mean[-1, 1] < -0.2  # the stuck cell stays, the others turn


def test_the_response_is_fitted_to_the_contact_plants_own_cell():
    """The fitted channels reproduce what one simulated contact-plant roller does, and the physics behind them."""
    setup = prepare(load_scenario("conveyor"))
    cfg = setup.scenario.conveyor
    response = measured(setup.cell, cfg.timestep, key=("test", cfg))
    inertia = 0.5 * cfg.roller_mass * cfg.roller_radius**2 + cfg.armature
    assert response.spin.rate == pytest.approx(cfg.spin_torque / inertia, rel=0.1)  # torque-limited ramp
    assert response.spin.tau < cfg.timestep  # the speed loop's own lag is shorter than a physics step
    assert response.steer is not None
    assert response.steer.rate == pytest.approx(cfg.steer_slewmax, rel=0.05)  # the steering's setpoint slew limit
    assert response.steer.lag == pytest.approx(cfg.steer_kv / cfg.steer_kp, rel=0.02)  # the PD's lag behind a ramp
    turning = cfg.armature + 1e-5 + cfg.roller_mass * (3 * cfg.roller_radius**2 + cfg.roller_length**2) / 12
    assert response.steer.accel == pytest.approx(cfg.steer_torque / turning, rel=0.05)  # its torque limit
    assert response.steer.stiffness == pytest.approx(cfg.steer_kp / turning, rel=0.05)  # its gain
    damped = prepare(load_scenario("conveyor", {"conveyor.steer_kv": 0.4}))
    slower = measured(damped.cell, cfg.timestep, key=("test damped", damped.scenario.conveyor)).steer
    assert slower is not None and slower.lag == pytest.approx(0.4 / cfg.steer_kp, rel=0.02)  # twice the damping
    hexes = prepare(load_scenario("conveyor_hex"))
    wheel = measured(hexes.cell, cfg.timestep, key=("test hex", hexes.scenario.conveyor))
    assert wheel.steer is None and wheel.spin.rate > 100.0


@pytest.fixture(scope="module")
def default_cell():
    setup = prepare(load_scenario("conveyor"))
    cfg = setup.scenario.conveyor
    return setup, measured(setup.cell, cfg.timestep, key=("test", cfg), friction=cfg.friction)


def test_the_steering_drag_is_the_friction_torque_of_the_contacts(default_cell):
    """Past its knee the drag is μ·N·ℓ/J: ℓ = length/2 − radius (a capsule's contacts at its caps' centres)."""
    setup, response = default_cell
    cfg = setup.scenario.conveyor
    turning = cfg.armature + 1e-5 + cfg.roller_mass * (3 * cfg.roller_radius**2 + cfg.roller_length**2) / 12
    drag = response.drag
    assert drag is not None
    assert drag.lever == pytest.approx((0.5 * cfg.roller_length - cfg.roller_radius) / turning, rel=0.01)
    assert drag.relax == pytest.approx(2.0 / (0.95 * 0.02))  # MuJoCo's b at the default solref and solimp
    assert drag.share(np.array([1 / 5.0]))[0] == pytest.approx(2.06, abs=0.1)  # under a 5 kg parcel: 3x the inertia


def _ramp_trail(servo, ramp: float, dt: float, drag=None) -> float:
    """How far the servo trails a setpoint ramping at `ramp` [rad/s] from rest, once settled [s]."""
    slewed = Servo(ramp, servo.accel, servo.stiffness, servo.lag)
    steps = 150
    angles = slewed.advance(*np.zeros((3, 1)), np.array([1e3]), dt, steps, drag)[1:, 0]
    trail = (ramp * dt * np.arange(1, steps + 1) - angles) / ramp
    return float(trail[2 * steps // 3 :].mean())


LOADS = [(8.2, 1.0, None), (8.2, 1.0, 5.0), (16.4, 1.0, 5.0), (8.2, 0.5, 5.0), (6.1, 1.0, 2.0)]


@pytest.mark.parametrize(("normal", "mu", "mass"), LOADS)
def test_a_cell_under_a_parcel_trails_and_steps_as_its_servo_braked_by_the_drag(default_cell, normal, mu, mass):
    """A cell pressed by N (friction μ) under a body of `mass`, against the drag measured at 10 N, μ 1, 5 kg.

    Behind a slow ramp (the contacts stick: the added inertia follows the body's mass, not N) and a
    fast one (they slide: μ·N·ℓ/J) it trails as the model does, and it steps as the model within
    0.5 % of a 90° step and 1.5 % of small ones; the unloaded servo misses it by more.
    """
    setup, response = default_cell
    dt = setup.scenario.conveyor.timestep
    servo, drag = response.steer, response.drag
    assert servo is not None and drag is not None
    model, data, joints = cell(setup.cell, dt, normal=normal, friction=mu, mass=mass)
    weight = model.body_invweight0[model.geom("plate").bodyid[0], 0]
    braking = drag.on(drag.share(np.array([weight])), np.array([mu * normal]))
    free = cell(setup.cell, dt)
    for ramp, rel in ((0.05, 0.06), (10.0, 0.03)):  # the added inertia: within 5 % from 0.8 to 5 kg
        rig = _steer_lag(model, data, joints, dt, ramp, 150) - _steer_lag(*free, dt, ramp, 150)
        assert _ramp_trail(servo, ramp, dt, braking) - _ramp_trail(servo, ramp, dt) == pytest.approx(rig, rel=rel)
    for step, bound in ((math.pi / 2, 0.005), (0.05, 0.015), (0.005, 0.015)):
        physics = steer_step(model, data, joints, step, 150)
        errors = [
            np.sqrt(np.mean((servo.advance(*np.zeros((3, 1)), np.array([step]), dt, 150, d)[1:, 0] - physics) ** 2))
            for d in (braking, None)
        ]
        assert errors[0] < bound * step
        assert errors[0] < errors[1]


def test_each_parcels_weight_is_borne_by_the_cells_centred_beneath_it():
    """The friction loads sum to the parcel's μ·m·g, on the cells its footprint covers the centres of, evenly.

    Their hinges' added inertia is the parcel's (its mass's), whatever share each bears.
    """
    plant = _plant()
    shape = plant.shapes[0]
    pose = plant.observe()[0]  # where the step's loads are found
    _hold(plant, [0.2, 0.0, 0.0], 1)
    inertia, friction = plant._loads
    mu = min(load_scenario("conveyor").conveyor.friction, shape.friction)
    assert friction.sum() == pytest.approx(mu * shape.mass * 9.81)
    beneath = inside(plant.layout.centers[plant._near], pose, shape, 0.0)
    loaded_cells = friction > 0.0
    assert loaded_cells.sum() >= 4  # a parcel rests on several cells
    np.testing.assert_array_equal(loaded_cells, beneath)
    np.testing.assert_allclose(friction[loaded_cells], mu * shape.mass * 9.81 / loaded_cells.sum())
    assert plant.response.drag is not None
    np.testing.assert_allclose(inertia[loaded_cells], plant.response.drag.share(np.array([1.0 / shape.mass]))[0])
    assert not inertia[~loaded_cells].any()


def test_a_parcel_with_no_cell_centred_beneath_it_rests_on_every_cell_it_touches():
    plant = _plant()
    weight = plant.shapes[0].mass * 9.81 * min(1.0, plant.shapes[0].friction)
    plant._owner, plant._under = np.array([0, 0, 0]), np.array([0, 1, 2])
    _, friction = plant._bearing_loads(np.zeros(3, dtype=bool), 4)
    np.testing.assert_allclose(friction, [weight / 3] * 3 + [0.0])
    _, friction = plant._bearing_loads(np.array([False, True, False]), 4)
    np.testing.assert_allclose(friction, [0.0, weight, 0.0, 0.0])


# --- the same cells, the same scenarios, as the contact plant ---


def test_the_figure_eight_agrees_with_the_contact_plant():
    """Issue 23's agreement targets on `conveyor`: slip RMS within 30 %, RMS within 0.5 mm (measured: 0.44).

    The slip is its first step's (the cells turning from rest), a little lower than the contact
    plant's. What is left of the RMS's gap is mostly the start, then a sideways creep in the turns
    (0.76 mm/s against 0.10: MuJoCo's soft friction holding the centripetal acceleration; docs/models.md).
    """
    surface = run(load_scenario("conveyor", {"plant.kind": "surface"})).metrics
    contact = run(load_scenario("conveyor", {"plant.kind": "contact"})).metrics
    assert surface["status"] == contact["status"] == "ok" and surface["plant"] == "surface"
    assert abs(surface["rms_pos"] - contact["rms_pos"]) < 5e-4
    assert 0.7 * contact["slip_rms"] < surface["slip_rms"] < contact["slip_rms"]
    for key in ("physics_us_per_step", "rollers", "roller_bodies", "tilt_max_deg", "roller_speed_error_rms"):
        assert key in surface


def test_the_model_is_the_same_whatever_the_grid():
    small = _plant(SHORT)
    big = _plant({**SHORT, "conveyor.rows": 100, "conveyor.cols": 400})
    assert big.model.ngeom == small.model.ngeom and big.model.npair == small.model.npair == 1


# --- the field the cells carry a parcel at ---

RNG = np.random.default_rng(3)
OFFSETS = RNG.uniform(-0.15, 0.15, (9, 2))  # nine cells under a parcel [m]


def _field(twist: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Directions (1, m) and speeds (1, m) of cells that move their points at the rigid field of `twist`."""
    v = twist[:2] + twist[2] * np.column_stack([-offsets[:, 1], offsets[:, 0]])
    return np.arctan2(v[:, 1], v[:, 0])[None], np.hypot(*v.T)[None]


def test_cells_on_a_rigid_field_carry_the_parcel_at_that_field():
    twist = np.array([0.3, 0.1, -0.8])
    angle, speed = _field(twist, OFFSETS)
    got = carried_twist(OFFSETS, angle, speed, np.ones((len(OFFSETS), 2)), np.zeros(3))
    np.testing.assert_allclose(got[0], twist, atol=1e-5)


def test_disagreeing_cells_carry_the_parcel_at_their_least_squares_field():
    """A seized cell among driven ones, steering half turned: the twist numpy's lstsq finds for the same rows."""
    twist = np.array([0.3, 0.0, 0.2])
    angle, speed = _field(twist, OFFSETS)
    angle[0, 1:4] += 0.4
    speed[0, 0] = 0.0
    grip = np.ones((len(OFFSETS), 2))
    got = carried_twist(OFFSETS, angle, speed, grip, np.zeros(3))[0]
    e = np.stack([np.cos(angle[0]), np.sin(angle[0])], axis=1)
    rows, target = [], []
    for (rx, ry), (cx, cy), s in zip(OFFSETS, e, speed[0], strict=True):
        for ax, ay, t in ((cx, cy, s), (-cy, cx, 0.0)):  # along, across
            rows.append([ax, ay, ay * rx - ax * ry])
            target.append(t)
    expected = np.linalg.lstsq(np.array(rows), np.array(target), rcond=None)[0]
    np.testing.assert_allclose(got, expected, atol=1e-6)
    assert got[0] < 0.3  # the seized cell holds it back


def test_omniwheels_hold_along_their_drive_only_and_what_no_cell_holds_is_the_parcels_own():
    """Wheels all driving along x at 0.2 m/s: the parcel's sideways speed and spin are its own."""
    n = len(OFFSETS)
    angle, speed = np.zeros((1, n)), np.full((1, n), 0.2)
    own = np.array([0.0, 0.15, 0.0])
    got = carried_twist(OFFSETS * [0.0, 1.0], angle, speed, np.column_stack([np.ones(n), np.zeros(n)]), own)
    np.testing.assert_allclose(got[0], [0.2, 0.15, 0.0], atol=1e-5)
    nothing = carried_twist(OFFSETS, angle, speed, np.zeros((n, 2)), own)  # every cell free-wheeling both ways
    np.testing.assert_allclose(nothing[0], own, atol=1e-12)


def test_parcels_fitted_together_get_each_the_twist_fitted_alone():
    """Several parcels in one batch (the surface plant's step): each twist is its own cells' fit, times kept apart."""
    angle = RNG.uniform(-np.pi, np.pi, (3, 2 * len(OFFSETS)))
    speed = RNG.uniform(-0.3, 0.3, angle.shape)
    grip = np.ones((2 * len(OFFSETS), 2))
    grip[1, 0] = grip[len(OFFSETS) + 2, 1] = 0.0  # a free-wheeling cell under the first, a sliding one under the second
    offsets = np.vstack([OFFSETS, -OFFSETS[:, ::-1]])
    owner = np.repeat([2, 0], len(OFFSETS))  # the first cells under parcel 2, the others under parcel 0
    own = RNG.normal(size=(3, 2))
    own = np.column_stack([own, np.zeros(3)])
    got = carried_twists(offsets, owner, angle, speed, grip, own)
    for j in (0, 2):
        mine = owner == j
        alone = carried_twist(offsets[mine], angle[:, mine], speed[:, mine], grip[mine], own[j])
        np.testing.assert_allclose(got[:, j], alone, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(got[:, 1], np.broadcast_to(own[1], (3, 3)), atol=1e-15)  # on no cell: its own twist


def test_the_loads_are_the_cells_the_parcels_footprint_touches():
    """The allocation's touched cells (DriveSet.touching) are those the footprint test finds near each parcel."""
    plant = SurfacePlant(prepare(load_scenario("two_parcels", {"plant.kind": "surface"})))
    poses = plant.observe()
    plant.expect([pose[None] for pose in poses])
    drive = plant._allocate(poses, np.zeros((len(poses), 3)))
    centres = plant.layout.centers
    for j, pose in enumerate(poses):
        expected = np.flatnonzero(inside(centres, pose, plant.shapes[j], plant.cell.top_half))
        assert expected.size >= 4  # a parcel rests on several cells
        np.testing.assert_array_equal(np.sort(drive.touching[drive.touched_by == j]), expected)


def test_the_figure_eight_on_omniwheels_agrees_with_the_contact_plant():
    over = {**HEX, **SHORT}
    surface = run(load_scenario("conveyor", {**over, "plant.kind": "surface"})).metrics
    contact = run(load_scenario("conveyor", {**over, "plant.kind": "contact"})).metrics
    assert surface["status"] == contact["status"] == "ok"
    assert abs(surface["rms_pos"] - contact["rms_pos"]) < 1e-3


# --- faults ---


def test_faults_are_the_cells_own_a_dead_top_is_at_rest_and_a_stuck_one_keeps_its_direction():
    over = ["faults.stuck_steering=[[10,10,0.5]]", "faults.dead_rollers=[[10,11]]", 'faults.dead_mode="stuck"']
    over += [f"{k}={v}" for k, v in SHORT.items()] + ['plant.kind="surface"']
    plant = SurfacePlant(prepare(load_scenario("conveyor", over)))
    stuck, dead = plant.layout.index(10, 10, "t"), plant.layout.index(10, 11, "t")
    cells = np.array([stuck, dead])
    plant.states.set(cells, 0.0, np.array([1.0, 1.0]), np.array([10.0, 10.0]))
    angle, spin = plant.states.steer(cells, plant.dt, 250)[-1], plant.states.spins(cells, np.array([0.5]))[0]
    assert angle[0] == pytest.approx(0.5) and spin[0] == pytest.approx(10.0)
    assert angle[1] == pytest.approx(1.0, abs=1e-6) and spin[1] == 0.0
    m = run(load_scenario("conveyor", over)).metrics
    assert m["status"] == "ok"


# --- through the envs and the command line ---


def test_tracking_env_passes_the_checker_on_the_surface_plant():
    env = gymnasium.make("twin/Tracking-v0", scenario="conveyor", overrides=SHORT, plant="surface")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        check_env(env.unwrapped, skip_render_check=True)


def test_flow_env_passes_the_checker_on_the_surface_plant():
    env = gymnasium.make("twin/Flow-v0", scenario="singulate", plant="surface", overrides={"flow.duration": 4.0})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        check_env(env.unwrapped, skip_render_check=True)


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["--set", "plant.dynamics=friction"], "plant.dynamics"),
        (["--set", "conveyor.timestep=0.003"], "conveyor.timestep"),
    ],
)
def test_bad_input_on_the_surface_plant_is_one_line_and_exit_2(argv, fragment, capsys, tmp_path):
    code = main(["run", "conveyor", "--plant", "surface", "--out", str(tmp_path / "r"), *argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and fragment in err[0], err
    assert not (tmp_path / "r").exists()


def test_twin_compare_lists_three_plants():
    from twin.registry import PLANTS

    assert PLANTS.names == ("kinematic", "surface", "contact")  # the fidelity ladder, in order


@pytest.mark.parametrize(
    ("cell", "mode", "along", "across"),
    [
        ("steerable_roller", "free", True, False),  # a free-wheeling roller rolls with the parcel, grips across
        ("steerable_roller", "stuck", False, False),  # a seized one holds at rest: friction all round
        ("omniwheel_hex", "free", True, True),  # a dead wheel turns freely, its passive rollers too
        ("omniwheel_hex", "stuck", False, True),  # a seized wheel still lets the parcel slide along its axle
    ],
)
def test_a_dead_cell_lets_the_parcel_pass_where_its_hardware_would(cell, mode, along, across):
    over = [
        f'conveyor.cell="{cell}"',
        "faults.dead_rollers=[[3,4]]",
        f'faults.dead_mode="{mode}"',
        'plant.kind="surface"',
    ]
    if cell == "omniwheel_hex":
        over += ["conveyor.rows=13", "conveyor.cols=11", 'controller.model="holonomic"']
    plant = SurfacePlant(prepare(load_scenario("conveyor", over)))
    dead = int(np.flatnonzero(plant.states.dead)[0])
    free_along, free_across = plant._grip.T == 0.0
    assert (free_along[dead], free_across[dead]) == (along, across)
    healthy = int(np.flatnonzero(~plant.states.dead)[0])
    assert (free_along[healthy], free_across[healthy]) == (False, cell == "omniwheel_hex")
    plant.states.set(np.array([dead]), 0.0, np.array([0.0]), np.array([20.0]))
    assert plant.states.spins(np.array([dead]), np.array([1.0]))[0, 0] == 0.0  # asked to spin, it does not
