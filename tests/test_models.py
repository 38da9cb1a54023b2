"""The unicycle model: Euler step, linearization against finite differences, angle wrapping."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from paper_model import dynamics, euler_step, linearize

from twin.models import tracking_error
from twin.planar import wrap_angle

finite = st.floats(-20, 20, allow_nan=False)


@given(x=st.tuples(finite, finite, finite), u=st.tuples(finite, st.floats(-4, 4)), ts=st.floats(0.001, 0.2))
def test_linearization_matches_central_differences(x, u, ts):
    x, u = np.array(x), np.array(u)
    a, b = linearize(x, u, ts)
    eps = 1e-6
    a_fd = np.column_stack(
        [(euler_step(x + eps * e, u, ts) - euler_step(x - eps * e, u, ts)) / (2 * eps) for e in np.eye(3)]
    )
    b_fd = np.column_stack(
        [(euler_step(x, u + eps * e, ts) - euler_step(x, u - eps * e, ts)) / (2 * eps) for e in np.eye(2)]
    )
    np.testing.assert_allclose(a, a_fd, atol=1e-7)
    np.testing.assert_allclose(b, b_fd, atol=1e-7)


def test_batched_linearization_equals_single():
    rng = np.random.default_rng(1)
    x, u = rng.normal(size=(7, 3)), rng.normal(size=(7, 2))
    a, b = linearize(x, u, 0.05)
    for i in range(7):
        ai, bi = linearize(x[i], u[i], 0.05)
        np.testing.assert_array_equal(a[i], ai)
        np.testing.assert_array_equal(b[i], bi)


def test_euler_step_of_straight_motion():
    x = euler_step(np.array([1.0, 2.0, np.pi / 2]), np.array([2.0, 0.5]), 0.1)
    np.testing.assert_allclose(x, [1.0, 2.2, np.pi / 2 + 0.05], atol=1e-15)
    np.testing.assert_allclose(dynamics(np.zeros(3), np.array([1.0, 0.0])), [1.0, 0.0, 0.0])


@pytest.mark.parametrize(
    ("angle", "wrapped"),
    [(np.pi, np.pi), (-np.pi, np.pi), (3 * np.pi, np.pi), (0.1, 0.1), (2 * np.pi + 0.1, 0.1), (-3.5, 2 * np.pi - 3.5)],
)
def test_wrap_angle_is_half_open(angle, wrapped):
    assert wrap_angle(angle) == pytest.approx(wrapped, abs=1e-12)


def test_heading_error_is_wrapped():
    e = tracking_error(np.array([0.0, 0.0, 3.1]), np.array([0.0, 0.0, -3.1]))
    assert e[2] == pytest.approx(6.2 - 2 * np.pi)


@given(angle=st.floats(-1e4, 1e4, allow_nan=False))
def test_scalar_wrap_agrees_with_the_vectorized_one(angle):
    from twin.planar import wrap_scalar

    assert wrap_scalar(angle) == pytest.approx(wrap_angle(angle), abs=1e-9) or abs(wrap_angle(angle)) == pytest.approx(
        np.pi
    )
    assert -np.pi < wrap_scalar(angle) <= np.pi
