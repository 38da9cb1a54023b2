"""Roller allocation by QP: the rigid field when nothing is wrong, the healthy rollers making up for faulty ones."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from twin.control.qp import qp_backends
from twin.conveyor import qp_allocation
from twin.conveyor.qp_allocation import QpAllocator, _fit_matrix, _jacobians

# a 5 × 4 grid of rollers 0.1 m apart under a 0.5 m × 0.4 m parcel whose centre is off the grid's
CENTER = np.array([0.03, -0.02])
POINTS = np.array([[x, y] for x in np.arange(-0.2, 0.21, 0.1) for y in np.arange(-0.15, 0.16, 0.1)])
WEIGHTS = np.where((np.abs(POINTS[:, 0]) > 0.15) | (np.abs(POINTS[:, 1]) > 0.1), 0.5, 1.0)  # edge rollers half
GYRATION = math.sqrt((0.5**2 + 0.4**2) / 12.0)
TWIST = np.array([0.4, -0.1, 0.8])
DEAD = np.isin(np.arange(20), [0, 1, 4, 5, 8, 13])  # 30 %, bunched on one side so the rest must turn harder
STUCK = np.full(20, np.nan)
STUCK[[10, 15, 18]] = [0.3, 2.0, -1.2]


def rigid_velocity(points: np.ndarray, center: np.ndarray, twist: np.ndarray) -> np.ndarray:
    """Velocities (m, 2) [m/s] of `points` (m, 2) on a rigid body at `center` moving with world twist (V_x, V_y, ω)."""
    return (twist @ _jacobians(points - center)).reshape(-1, 2)


def fitted_twist(points: np.ndarray, center: np.ndarray, weights: np.ndarray, velocity: np.ndarray) -> np.ndarray:
    """The twist (V_x, V_y, ω) a parcel at `center` takes from rollers at `points` moving at `velocity` (m, 2)."""
    return _fit_matrix(_jacobians(points - center), weights) @ velocity.reshape(-1)


def _independent_fit(points, center, weights):
    """M from a weighted least-squares solve of the stacked per-roller Jacobians (no shared code)."""
    rows = []
    for q in points - center:
        rows += [[1.0, 0.0, -q[1]], [0.0, 1.0, q[0]]]
    root = np.sqrt(np.repeat(weights, 2))
    return np.linalg.pinv(root[:, None] * np.array(rows)) * root


def _residual(velocity, twist=TWIST):
    fit = _independent_fit(POINTS, CENTER, WEIGHTS) @ velocity.reshape(-1)
    return float(np.linalg.norm(np.array([1.0, 1.0, GYRATION]) * (fit - twist)))


def _objective(velocity, allocator):
    """m ‖S(Mw − t)‖² + λ_c ‖w − w_prev‖² + λ_r ‖w − w_rigid‖², the QP's objective, with w_prev unknown (rigid)."""
    deviation = np.sum((velocity - rigid_velocity(POINTS, CENTER, TWIST)) ** 2)
    return len(POINTS) * _residual(velocity) ** 2 + (allocator.change_weight + allocator.rigid_weight) * deviation


def test_without_limits_or_faults_the_rigid_field_comes_back():
    result = QpAllocator().allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION)
    assert result.ok
    np.testing.assert_allclose(result.velocity, rigid_velocity(POINTS, CENTER, TWIST), atol=1e-6)
    assert result.residual < 1e-6


def test_rigid_field_is_a_rigid_motion():
    velocity = rigid_velocity(POINTS, CENTER, TWIST)
    rel = POINTS - CENTER
    np.testing.assert_allclose(velocity, TWIST[:2] + TWIST[2] * np.column_stack([-rel[:, 1], rel[:, 0]]))


points_st = st.lists(st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5)), max_size=13)


@given(q=points_st, twist=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-5, 5)), seed=st.integers(0, 99))
def test_the_fit_returns_a_rigid_fields_twist_and_is_weighted_least_squares(q, twist, seed):
    points = np.array([*q, (0.3, 0.2), (-0.3, -0.1)])  # two points apart keep the fit well posed
    rng = np.random.default_rng(seed)
    weights = rng.uniform(0.1, 1.0, len(points))
    twist = np.array(twist)
    np.testing.assert_allclose(
        fitted_twist(points, CENTER, weights, rigid_velocity(points, CENTER, twist)), twist, atol=1e-8
    )
    velocity = rng.normal(size=(len(points), 2))
    expected = _independent_fit(points, CENTER, weights) @ velocity.reshape(-1)
    np.testing.assert_allclose(fitted_twist(points, CENTER, weights, velocity), expected, atol=1e-7)


def test_a_fit_with_fewer_than_two_weighted_points_stays_finite():
    velocity = np.array([[0.3, -0.2], [5.0, 5.0]])
    one = fitted_twist(POINTS[:2], CENTER, np.array([1.0, 0.0]), velocity)
    # the one weighted roller's velocity is reproduced by the fit; the ridge keeps it finite
    np.testing.assert_allclose(rigid_velocity(POINTS[:1], CENTER, one)[0], velocity[0], atol=1e-6)
    np.testing.assert_array_equal(fitted_twist(POINTS[:2], CENTER, np.zeros(2), velocity), np.zeros(3))
    result = QpAllocator(speed_max=1.0).allocate(POINTS[:1], CENTER, np.ones(1), TWIST, GYRATION)
    assert result.ok and np.all(np.isfinite(result.velocity))


def test_healthy_rollers_make_up_for_seized_ones():
    rigid = rigid_velocity(POINTS, CENTER, TWIST)
    braked = np.where(DEAD[:, None], 0.0, rigid)
    shortfall = _residual(braked)
    assert shortfall > 0.1  # the rigid field with seized rollers leaves the parcel well short of the command
    result = QpAllocator().allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=DEAD)
    assert result.ok
    np.testing.assert_array_equal(result.velocity[DEAD], 0.0)
    # the defaults' small regularisers cost ~(λ_change + λ_rigid) of the shortfall, then a second step
    # from the first one's velocities (what the plant does) is as close as the rigid pull allows
    assert result.residual < 0.03 * shortfall
    again = QpAllocator().allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=DEAD, previous=result.velocity)
    assert again.residual < 0.5 * result.residual
    # and without regularisers to speak of the fitted twist is the command
    exact = QpAllocator(change_weight=0.0, rigid_weight=1e-7).allocate(
        POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=DEAD
    )
    assert exact.residual < 1e-6
    speed = np.hypot(*result.velocity[~DEAD].T)
    assert np.mean(speed) > np.mean(np.hypot(*rigid[~DEAD].T))


def test_stuck_rollers_keep_their_direction_and_dead_wins_over_stuck():
    dead = np.zeros(20, bool)
    dead[18] = True  # stuck and dead: dead
    result = QpAllocator(speed_max=0.7).allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=dead, stuck_angle=STUCK)
    assert result.ok
    w, angle = result.velocity[[10, 15]], STUCK[[10, 15]]
    np.testing.assert_allclose(w[:, 0] * np.sin(angle) - w[:, 1] * np.cos(angle), 0.0, atol=1e-12)
    assert np.all(np.hypot(*w.T) > 0.05)  # they drive along their directions
    np.testing.assert_array_equal(result.velocity[18], 0.0)
    assert result.residual < 0.01 * np.linalg.norm(TWIST)  # the free rollers make up for the rest


def test_a_speed_limit_holds_and_the_residual_is_what_is_missing():
    speed_max = 0.3  # the rigid field needs up to ~0.6 m/s
    assert np.hypot(*rigid_velocity(POINTS, CENTER, TWIST).T).max() > 1.5 * speed_max
    allocator = QpAllocator(speed_max=speed_max)
    result = allocator.allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=DEAD, stuck_angle=STUCK)
    assert result.ok
    speed = np.hypot(*result.velocity.T)
    assert np.all(speed <= speed_max * (1 + 1e-12))
    assert np.any(speed > speed_max * math.cos(math.pi / 8) - 1e-6)  # the limit is active
    assert result.residual > 0.05
    assert result.residual == pytest.approx(_residual(result.velocity), rel=1e-9)
    # the QP does at least as well as the best-known feasible guess: the rigid field within the faults,
    # held radially inside the octagon
    guess = rigid_velocity(POINTS, CENTER, TWIST)
    guess[DEAD] = 0.0
    for i in np.flatnonzero(~np.isnan(STUCK)):
        along = np.array([math.cos(STUCK[i]), math.sin(STUCK[i])])
        guess[i] = (guess[i] @ along) * along
    guess *= np.minimum(1.0, speed_max * math.cos(math.pi / 8) / np.maximum(np.hypot(*guess.T), 1e-12))[:, None]
    assert _objective(result.velocity, allocator) < _objective(guess, allocator)


def test_backends_agree():
    others = [name for name in qp_backends() if name != "piqp"]
    assert others  # daqp is in the dev extra
    previous = rigid_velocity(POINTS, CENTER, TWIST) + np.random.default_rng(3).normal(scale=0.2, size=(20, 2))
    args = (POINTS, CENTER, WEIGHTS, TWIST, GYRATION)
    faults = {"dead": DEAD, "stuck_angle": STUCK, "previous": previous}
    first = QpAllocator(speed_max=0.3).allocate(*args, **faults)
    for name in others:
        other = QpAllocator(speed_max=0.3, solver=name).allocate(*args, **faults)
        assert other.ok, name
        np.testing.assert_allclose(other.velocity, first.velocity, atol=1e-6, err_msg=name)


def test_the_change_penalty_uses_the_freedom_the_fit_leaves():
    fit = _independent_fit(POINTS, CENTER, WEIGHTS)
    rigid = rigid_velocity(POINTS, CENTER, TWIST).reshape(-1)
    # a shear the fit does not see: far from the rigid field, yet it moves the parcel no differently
    shear = np.random.default_rng(7).normal(size=40)
    shear -= np.linalg.pinv(fit) @ (fit @ shear)
    shear *= 2.0 / np.linalg.norm(shear)
    allocator = QpAllocator()
    result = allocator.allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, previous=(rigid + shear).reshape(-1, 2))
    # min λ_c‖d − shear‖² + λ_r‖d‖² over the free directions: d = λ_c / (λ_c + λ_r) shear
    expected = rigid + allocator.change_weight / (allocator.change_weight + allocator.rigid_weight) * shear
    np.testing.assert_allclose(result.velocity.reshape(-1), expected, atol=1e-6)
    assert result.residual < 1e-6


def test_the_objective_is_the_documented_one():
    # with no constraints, the QP's optimum solves the normal equations of
    # m ‖S(Mw − t)‖² + λ_c ‖w − w_prev‖² + λ_r ‖w − w_rigid‖², built here from scratch
    previous = np.random.default_rng(11).normal(scale=0.5, size=(20, 2))
    previous[3] = np.nan  # unknown: the rigid field stands in
    result = QpAllocator(change_weight=0.05, rigid_weight=0.02).allocate(
        POINTS, CENTER, WEIGHTS, TWIST, GYRATION, previous=previous
    )
    scale = np.array([1.0, 1.0, GYRATION])
    k = scale[:, None] * _independent_fit(POINTS, CENTER, WEIGHTS)
    rigid = rigid_velocity(POINTS, CENTER, TWIST).reshape(-1)
    previous[3] = rigid[6:8]
    lhs = 20 * k.T @ k + (0.05 + 0.02) * np.eye(40)
    rhs = 20 * k.T @ (scale * TWIST) + 0.05 * previous.reshape(-1) + 0.02 * rigid
    np.testing.assert_allclose(result.velocity.reshape(-1), np.linalg.solve(lhs, rhs), atol=1e-6)
    assert result.residual > 1e-3  # the pull toward a random previous field costs some of the command


class _Failing:
    def solve(self, *args, **kwargs):
        return None, 0.5


def test_a_failed_solve_falls_back_to_the_clipped_rigid_field(monkeypatch):
    monkeypatch.setattr(qp_allocation, "make_backend", lambda name: _Failing())
    result = QpAllocator(speed_max=0.3).allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=DEAD, stuck_angle=STUCK)
    assert not result.ok and result.solve_ms == 0.5
    rigid = rigid_velocity(POINTS, CENTER, TWIST)
    healthy = ~DEAD & np.isnan(STUCK)
    speed = np.hypot(*rigid[healthy].T)
    np.testing.assert_allclose(result.velocity[healthy], rigid[healthy] * np.minimum(1.0, 0.3 / speed)[:, None])
    np.testing.assert_array_equal(result.velocity[DEAD], 0.0)
    along = np.array([math.cos(STUCK[10]), math.sin(STUCK[10])])
    projected = (rigid[10] @ along) * along  # the part of the rigid field a stuck roller can deliver
    np.testing.assert_allclose(result.velocity[10], projected * min(1.0, 0.3 / np.hypot(*projected)))
    assert result.residual == pytest.approx(_residual(result.velocity), rel=1e-9)


def test_all_dead_rollers_deliver_nothing():
    result = QpAllocator(speed_max=1.0).allocate(POINTS, CENTER, WEIGHTS, TWIST, GYRATION, dead=np.ones(20, bool))
    assert result.ok
    np.testing.assert_array_equal(result.velocity, 0.0)
    assert result.residual == pytest.approx(np.linalg.norm([TWIST[0], TWIST[1], GYRATION * TWIST[2]]))


@pytest.mark.parametrize(
    "kwargs", [{"speed_max": -1.0}, {"speed_max": math.nan}, {"change_weight": 0.0, "rigid_weight": 0.0}]
)
def test_bad_settings_are_refused(kwargs):
    with pytest.raises(ValueError):
        QpAllocator(**kwargs)


# omni-wheels: drive directions at 120° repeating over the grid (as three wheels of a hexagonal module)
OMNI = np.arange(20) % 3 * (2.0 * math.pi / 3.0) + 0.5


def test_a_fit_where_no_roller_slides_is_the_closed_form():
    jt = qp_allocation._jacobians(POINTS - CENTER)
    slides = np.zeros(20, bool)
    np.testing.assert_allclose(
        qp_allocation._sliding_fit(jt, WEIGHTS, OMNI, slides), qp_allocation._fit_matrix(jt, WEIGHTS), atol=1e-12
    )


def test_rollers_that_slide_across_their_direction_count_only_along_it():
    d = np.column_stack([np.cos(OMNI), np.sin(OMNI)])
    along = np.sum(rigid_velocity(POINTS, CENTER, TWIST) * d, axis=1)
    across = np.random.default_rng(3).normal(size=20)[:, None] * np.column_stack([-d[:, 1], d[:, 0]])
    fit = qp_allocation._sliding_fit(qp_allocation._jacobians(POINTS - CENTER), WEIGHTS, OMNI, np.ones(20, bool))
    # the wheels' speeds along their directions deliver the twist; what they do across moves nothing
    np.testing.assert_allclose(fit @ (along[:, None] * d + across).reshape(-1), TWIST, atol=1e-9)
    result = QpAllocator().allocate(
        POINTS, CENTER, WEIGHTS, TWIST, GYRATION, stuck_angle=OMNI, slides=np.ones(20, bool)
    )
    assert result.ok and result.residual < 1e-6
    np.testing.assert_allclose(result.velocity, along[:, None] * d, atol=1e-6)  # each wheel along its direction
