"""Inverse kinematics: a rigid-motion field, nearest-equivalent steering, footprint assignment."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from twin.conveyor.allocation import STILL_SPEED, drive_set, inside, rigid_field, roller_setpoints
from twin.conveyor.layout import GridLayout
from twin.conveyor.parcels import box_shape
from twin.scenario import ParcelConfig, load_scenario

coord = st.floats(-1.0, 1.0)
pose_st = st.tuples(coord, coord, st.floats(-10.0, 10.0))
cmd_st = st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-2.0, 2.0))  # (v_x, v_y, ω)


@given(pose=pose_st, u=cmd_st, q=st.lists(st.tuples(coord, coord), min_size=2, max_size=12))
def test_field_is_a_rigid_motion(pose, u, q):
    points = np.array(q)
    vel = rigid_field(points, np.array(pose), np.array(u))
    # for any two points, v2 − v1 = ω ẑ × (Q2 − Q1)
    d = points[1:] - points[0]
    expected = u[2] * np.column_stack([-d[:, 1], d[:, 0]])
    np.testing.assert_allclose(vel[1:] - vel[0], expected, atol=1e-12)
    # at the parcel's own reference point the field is (v_x, v_y) turned from the parcel frame
    at_p = rigid_field(np.array([pose[:2]]), np.array(pose), np.array(u))[0]
    c, s = np.cos(pose[2]), np.sin(pose[2])
    np.testing.assert_allclose(at_p, [u[0] * c - u[1] * s, u[0] * s + u[1] * c], atol=1e-12)


def test_field_matches_the_paper_eq4_as_printed():
    pose, u = np.array([0.3, -0.2, 0.7]), np.array([0.4, 0.0, 1.3])  # a unicycle twist: v_y = 0
    q = np.array([[0.5, 0.1]])
    vp = u[0] * np.array([np.cos(pose[2]), np.sin(pose[2])])
    eq4 = vp + np.array([pose[1] - q[0, 1], -pose[0] + q[0, 0]]) * u[2]
    np.testing.assert_allclose(rigid_field(q, pose, u)[0], eq4)


@settings(max_examples=200)
@given(
    vel=st.lists(st.tuples(st.floats(-2, 2), st.floats(-2, 2)), min_size=1, max_size=20), current=st.floats(-20.0, 20.0)
)
def test_setpoints_deliver_the_velocity_and_never_swing_more_than_a_quarter_turn(vel, current):
    v = np.array(vel)
    cur = np.full(len(v), current)
    angle, spin = roller_setpoints(v, cur, 0.025)
    assert np.all(np.abs(angle - cur) <= 0.5 * np.pi + 1e-9)
    delivered = spin[:, None] * 0.025 * np.column_stack([np.cos(angle), np.sin(angle)])
    moving = np.hypot(v[:, 0], v[:, 1]) >= STILL_SPEED
    np.testing.assert_allclose(delivered[moving], v[moving], atol=1e-9)
    assert np.all(spin[~moving] == 0.0) and np.all(angle[~moving] == cur[~moving])


def test_footprint_with_margin():
    shape = box_shape(ParcelConfig(size=(0.4, 0.2, 0.1)))
    pose = np.array([1.0, 2.0, np.pi / 2])  # long side along y
    pts = np.array([[1.0, 2.19], [1.0, 2.21], [1.09, 2.0], [1.11, 2.0], [1.12, 2.0]])
    np.testing.assert_array_equal(inside(pts, pose, shape, 0.0), [True, False, True, False, False])
    np.testing.assert_array_equal(inside(pts, pose, shape, 0.015), [True, True, True, True, False])


def test_two_parcels_never_share_a_roller_and_current_footprint_wins():
    layout = GridLayout.of(load_scenario("conveyor").conveyor)
    shapes = [box_shape(ParcelConfig()), box_shape(ParcelConfig())]
    poses = np.array([[0.0, 0.0, 0.0], [0.32, 0.0, 0.0]])
    # parcel 0 predicts it will move right, onto the rollers under parcel 1
    predicted = [np.array([[0.1 * i, 0.0, 0.0] for i in range(6)]), poses[1][None]]
    ds = drive_set(
        layout,
        shapes,
        poses,
        np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]),
        predicted,
        np.zeros(400),
        radius=0.025,
        margin=0.05,
        lookahead=True,
    )
    assert len(np.unique(ds.cells)) == len(ds.cells)
    under_1 = inside(layout.centers[ds.cells], poses[1], shapes[1], 0.0)
    assert under_1.any() and np.all(ds.owner[under_1] == 1)
    # parcel 0 pre-steers rollers ahead of it that no other parcel stands on
    ahead = (layout.centers[ds.cells, 0] > 0.2) & (ds.owner == 0)
    assert not ahead.any() or not inside(layout.centers[ds.cells[ahead]], poses[1], shapes[1], 0.0).any()
    assert np.all(np.abs(ds.spin[ds.owner == 1]) < 1e-12)  # parcel 1 is commanded to stand still


@given(poses=st.lists(pose_st, min_size=1, max_size=6), margin=st.floats(0.0, 0.1))
def test_inside_any_pose_equals_the_union_of_single_poses(poses, margin):
    shape = box_shape(ParcelConfig(size=(0.3, 0.2, 0.1)))
    pts = np.random.default_rng(0).uniform(-1.2, 1.2, size=(200, 2))
    union = np.zeros(len(pts), dtype=bool)
    for pose in poses:
        union |= inside(pts, np.array(pose), shape, margin)
    np.testing.assert_array_equal(inside(pts, np.array(poses), shape, margin), union)
