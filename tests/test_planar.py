"""The plane's maths: rotations are inverse and orthonormal, the rigid field is the motion's derivative."""

import numpy as np
import pytest

from twin.models import twist_step
from twin.planar import rigid_field, to_body, to_world, twist_to_body, twist_to_world, wrap_angle, wrap_scalar

RNG = np.random.default_rng(3)


def test_rotations_are_inverse_and_keep_lengths():
    v, theta = RNG.normal(size=(50, 2)), RNG.uniform(-7, 7, size=50)
    np.testing.assert_allclose(to_body(to_world(v, theta), theta), v, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*to_world(v, theta).T), np.hypot(*v.T), rtol=1e-12)
    np.testing.assert_allclose(to_world([1.0, 0.0], np.pi / 2), [0.0, 1.0], atol=1e-15)  # x turns into y
    twist = RNG.normal(size=(50, 3))
    np.testing.assert_allclose(twist_to_body(twist_to_world(twist, theta), theta), twist, atol=1e-12)


def test_the_rigid_field_is_the_derivative_of_the_rigid_motion():
    """A body point's velocity from Eq. 4 matches the finite difference of the pose's exact motion."""
    pose, twist = np.array([0.3, -0.2, 0.7]), np.array([0.4, -0.1, 0.9])
    body = RNG.normal(scale=0.2, size=(6, 2))
    h = 1e-7

    def world_points(p):
        return p[:2] + to_world(body, p[2])

    after = twist_step(pose[None], twist[None], h)[0]  # Euler over h: exact to O(h) for the derivative
    numeric = (world_points(after) - world_points(pose)) / h
    np.testing.assert_allclose(rigid_field(world_points(pose), pose, twist), numeric, atol=1e-6)


@pytest.mark.parametrize("angle", [0.0, 3.0, -3.0, np.pi, -np.pi, 7.5, -20.0])
def test_both_wraps_agree_on_the_half_open_interval(angle):
    assert -np.pi < wrap_scalar(angle) <= np.pi
    assert wrap_scalar(angle) == pytest.approx(wrap_angle(angle), abs=1e-12)
