"""References: shapes, feed-forward consistency, horizon extension, CSV import."""

import numpy as np
import pytest

from twin import reference as refs
from twin.errors import ScenarioError


def test_circle_feed_forward_is_analytic():
    ref = refs.circle(801, 0.05, center=(1.0, 2.0), size=(10.0, 10.0), laps=1.0)
    speed = 5.0 * 2 * np.pi / 40.0
    np.testing.assert_allclose(ref.twist[:, 0], speed, rtol=1e-4)
    np.testing.assert_allclose(ref.twist[:, 2], speed / 5.0, rtol=1e-4)
    np.testing.assert_allclose(np.hypot(ref.states[:, 0] - 1.0, ref.states[:, 1] - 2.0), 5.0, atol=1e-12)
    assert ref.states[-1, 2] - ref.states[0, 2] == pytest.approx(2 * np.pi, abs=1e-6)  # unwrapped tangent


def test_figure8_default_stays_inside_paper_bounds():
    ref = refs.figure8(800, 0.05, center=(0.0, 0.0), size=(20.0, 10.0), laps=1.0)
    v_peak, w_peak = ref.peak_speed()
    assert v_peak == pytest.approx(2 * np.pi / 39.95 * np.hypot(10.0, 10.0), rel=1e-3)
    assert v_peak < 0.3 * 10.0 and w_peak < 0.3 * 4.0
    assert np.ptp(ref.states[:, 0]) == pytest.approx(20.0, rel=1e-3)
    assert np.ptp(ref.states[:, 1]) == pytest.approx(10.0, rel=1e-3)


def test_route_is_constant_speed_with_rounded_right_angles():
    ref = refs.route(800, 0.05, waypoints=refs.default_route((0.0, 0.0), (20.0, 10.0)), turn_radius=2.0)
    v = ref.twist[5:-5, 0]
    assert np.ptp(v) / np.mean(v) < 0.01
    assert ref.states[-1, 2] - ref.states[0, 2] == pytest.approx(np.pi, abs=1e-3)  # two left turns
    # on the arcs, ω = v / r
    assert np.max(ref.twist[:, 2]) == pytest.approx(np.mean(v) / 2.0, rel=0.08)


def test_window_holds_last_pose_with_zero_input():
    ref = refs.circle(10, 0.05, center=(0.0, 0.0), size=(2.0, 2.0), laps=1.0)
    states, inputs = ref.window(8, 5)
    assert states.shape == (6, 3) and inputs.shape == (5, 3)
    np.testing.assert_array_equal(states[2:], np.repeat(ref.states[-1:], 4, axis=0))
    np.testing.assert_array_equal(inputs[2:], 0.0)
    np.testing.assert_array_equal(inputs[:2], ref.twist[8:10])


def test_csv_resampled_onto_control_grid(tmp_path):
    path = tmp_path / "line.csv"
    t = np.array([0.0, 0.3, 1.0, 2.0])
    path.write_text("t,x,y\n" + "\n".join(f"{ti},{2 * ti},{-ti}" for ti in t) + "\n")
    ref = refs.from_csv(path, 0.1)
    assert ref.steps == 21
    np.testing.assert_allclose(ref.states[:, 0], 0.2 * np.arange(21), atol=1e-12)
    np.testing.assert_allclose(ref.twist[:, 0], np.sqrt(5.0), rtol=1e-9)
    np.testing.assert_allclose(ref.states[:, 2], np.arctan2(-1, 2), atol=1e-12)


def test_csv_theta_column_is_used(tmp_path):
    path = tmp_path / "spin.csv"
    path.write_text("t,x,y,theta\n0,0,0,0\n1,0,0,1\n")
    ref = refs.from_csv(path, 0.5)
    np.testing.assert_allclose(ref.states[:, 2], [0.0, 0.5, 1.0])
    np.testing.assert_allclose(ref.twist[:, 2], 1.0)


def test_csv_heading_can_be_fixed_or_the_tangent_and_csv_needs_the_column(tmp_path):
    path = tmp_path / "line.csv"
    path.write_text("t,x,y,theta\n0,0,0,0.3\n1,1,0,0.3\n")
    np.testing.assert_allclose(refs.from_csv(path, 0.5).states[:, 2], 0.3)  # auto: the file's column
    np.testing.assert_allclose(refs.from_csv(path, 0.5, heading="tangent").states[:, 2], 0.0)
    fixed = refs.from_csv(path, 0.5, heading="fixed", theta=1.0)
    np.testing.assert_allclose(fixed.states[:, 2], 1.0)
    # a heading across the path: the reference twist is sideways in the parcel frame
    np.testing.assert_allclose(fixed.twist[:, :2], np.tile([np.cos(1.0), -np.sin(1.0)], (3, 1)), atol=1e-12)
    bare = tmp_path / "bare.csv"
    bare.write_text("t,x,y\n0,0,0\n1,1,0\n")
    with pytest.raises(ScenarioError, match="heading = 'csv' needs a theta column"):
        refs.from_csv(bare, 0.5, heading="csv")


@pytest.mark.parametrize("shifts", [1, 2, 3])
def test_lane_change_shifts_by_the_lane_width_at_a_fixed_heading(shifts):
    ref = refs.lane_change(601, 0.05, center=(0.5, 0.2), size=(1.5, 0.3), shifts=shifts, theta=0.0)
    x, y = ref.states[:, 0], ref.states[:, 1]
    np.testing.assert_allclose(np.diff(x), 1.5 / 600, rtol=1e-9)  # constant forward speed
    assert (x[0], x[-1]) == pytest.approx((-0.25, 1.25))
    assert y.min() == pytest.approx(0.05) and y.max() == pytest.approx(0.35)  # a band of size[1] about the centre
    levels = np.round((y - 0.05) / 0.3, 9)
    assert np.sum(np.abs(np.diff(levels[::50])) > 0) >= shifts  # it changes lane `shifts` times
    assert y[-1] == pytest.approx(0.05 + 0.3 * (shifts % 2))
    np.testing.assert_array_equal(ref.states[:, 2], 0.0)
    np.testing.assert_allclose(ref.twist[:, 2], 0.0)
    # the lateral speed integrates to the shifts and is continuous (quintic smoothstep: no jump)
    vy = ref.twist[:, 1]
    np.testing.assert_allclose(np.cumsum(vy[:-1] + vy[1:]) * 0.025, y[1:] - y[0], atol=2e-4)
    assert np.max(np.abs(np.diff(ref.twist[:, 1]))) < 0.01


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("t,x\n0,0\n1,1\n", "missing y"),
        ("t,x,y\n0,0,0\n", "needs at least 2"),
        ("t,x,y\n0,0,0\n1,1,1\n1,2,2\n", "strictly increase (line 4)"),
        ("t,x,y\n0,0,0\n1,nan,1\n", "non-finite value on line 3"),
        ("t,x,y\n0,0,0\n1,abc,1\n", "unreadable number"),
    ],
)
def test_bad_csv_is_reported(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=r"reference\.path") as info:
        refs.from_csv(path, 0.05)
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_missing_csv_is_reported(tmp_path):
    with pytest.raises(ScenarioError, match="file not found"):
        refs.from_csv(tmp_path / "nope.csv", 0.05)
