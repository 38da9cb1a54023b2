"""Flows on a surface of its own outline: infeed and exits as points on its edges, paths kept inside, transfer_l."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twin import load_scenario, run
from twin.cli import main
from twin.conveyor.outline import (
    footprint_clearance,
    outline_vertices,
    outward_normals,
    signed_area,
    signed_distance,
)
from twin.conveyor.parcels import box_shape
from twin.errors import ScenarioError
from twin.flow.geometry import footprints_at
from twin.flow.paths import Motion, path, route
from twin.flow.section import Crossings
from twin.scenario.schema import ParcelConfig
from twin.setup import prepare
from twin.tasks.crossings import EdgeCrossings

L_OUTLINE = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [0.8, 2.0], [0.8, -0.8], [-2.0, -0.8]]
L_AREA = 4.0 * 1.2 + 1.2 * 2.8


def transfer(*overrides: str, plant: str = "kinematic") -> object:
    return load_scenario("transfer_l", [f"plant.kind={plant}", *overrides])


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (["conveyor.outline=[]"], r"flow.infeed = \[-2.0, -1.4\]: a point needs conveyor.outline"),
        (["flow.infeed='west'"], "flow.infeed = 'west': on conveyor.outline the infeed is a point"),
        (["flow.infeed=[-1.0, -1.4]"], r"flow.infeed = \[-1.0, -1.4\]: not on an edge of conveyor.outline"),
        (["flow.outlet=[1.8, -2.0]"], r"flow.outlet = \[1.8, -2.0\]: within 0.361 m .* of an end"),
        (["flow.outlet=[-2.0, -1.0]"], r"flow.outlet = \[-2.0, -1.0\]: not on an edge of conveyor.outline other than"),
        (["flow.outlet=[]"], "flow.outlet: missing; on conveyor.outline the outlet is a point"),
        (["flow.lateral_spread=1.5"], "flow.lateral_spread = 1.5: wider than the 1.2 m infeed edge"),
        (
            ["flow.sizes=[[0.85, 0.75, 0.2]]", "flow.weights=[]"],
            r"flow.sizes\[0\] = \[0.85, 0.75, ...\]: does not fit the 1.2 m infeed edge",
        ),
    ],
)
def test_flow_points_on_an_outline_are_checked_before_any_work(overrides, message):
    with pytest.raises(ScenarioError, match=message) as err:
        transfer(*overrides)
    assert "\n" not in str(err.value)


def test_a_bad_infeed_point_exits_2_from_the_cli(tmp_path):
    out = tmp_path / "run"
    assert main(["run", "transfer_l", "--quiet", "--out", str(out), "--set", "flow.infeed=[0.0, 0.0]"]) == 2
    assert not out.exists()


def test_the_section_on_the_l_is_laid_out_from_the_outline():
    setup = prepare(transfer())
    section = setup.flow.section
    assert section.angle == pytest.approx(0.0)  # across the west edge: the flow frame is the world's
    entry = section.entry
    assert (entry.x, entry.y, entry.lo, entry.hi) == pytest.approx((-2.0, -1.4, -2.0, -0.8))
    (ex,) = section.exits
    np.testing.assert_allclose(ex.point, [1.4, 2.0])
    np.testing.assert_allclose(ex.normal, [0.0, 1.0], atol=1e-12)
    assert ex.heading == pytest.approx(math.pi / 2)
    assert section.area == pytest.approx(L_AREA)
    # walls: the L with a chute 2 × 0.361 + 0.4 m long beyond the infeed edge and the exit edge, both 1.2 m wide
    run_ = 2 * 0.5 * math.hypot(0.6, 0.4) + 0.4
    assert signed_area(section.walls) == pytest.approx(L_AREA + 2 * 1.2 * run_)
    np.testing.assert_allclose(
        sorted(map(tuple, section.openings.reshape(-1, 2))),
        sorted([(-2.0, -0.8), (-2.0, -2.0), (2.0, 2.0), (0.8, 2.0)]),
    )
    # the manhattan way from the infeed point to the outlet sizes the slots and the work checks
    assert section.transit == pytest.approx(3.4 + 3.4)
    # the hexagonal kind's wheels, clipped: each wheel's reach lies inside the L, and a module row is cut away
    centres, reach = setup.layout.centers, setup.cell.reach
    assert signed_distance(outline_vertices(L_OUTLINE), centres).min() >= reach - 1e-12
    assert 0 < len(centres) < 3 * 27 * 24


def test_a_path_that_would_cut_the_inner_corner_turns_inside_the_l():
    # a narrow L (0.6 m legs): the one-cubic path from the infeed to the outlet cuts the inner corner
    narrow = outline_vertices([[-2, -2], [2, -2], [2, 2], [1.4, 2], [1.4, -1.4], [-2, -1.4]])
    shape = box_shape(ParcelConfig(size=(0.33, 0.19, 0.12), mass=1.0, friction=0.5))
    start = Motion(np.array([-1.8, -1.7, 0.0]), 0.6, np.array([1.0, 0.0]))
    from twin.flow.section import Exit

    ex = Exit(np.array([1.7, 2.0]), np.array([0.0, 1.0]), math.pi / 2, "edge2")
    # with the chutes beyond the infeed (west) and the exit (north) edges, as a section has them
    walls = outline_vertices([[-2.5, -2], *narrow.tolist()[:3], [2, 3], [1.4, 3], *narrow.tolist()[3:], [-2.5, -1.4]])

    def least(points: np.ndarray, s: np.ndarray, s_lane: float) -> float:
        theta = np.interp(s / s_lane, [0, 1], [0.0, math.pi / 2])  # any turn of heading: the point is the corner
        return float(footprint_clearance(walls, footprints_at(shape.footprint, np.column_stack([points, theta]))).min())

    cubic = path(start.pose[:2], start.direction, ex, shape.radius, exit_zone=0.6)
    assert least(cubic[0], cubic[1], cubic[2]) < 0  # it leaves the L
    way = route(start, ex, shape, speed=0.6, accel=2.0, entering=True, walls=walls, clearance=0.05)
    poses = np.column_stack([way.points, way.theta])
    assert float(footprint_clearance(walls, footprints_at(shape.footprint, poses)).min()) >= 0.05
    # the rectangle's path is the one cubic, as before
    plain = route(start, ex, shape, speed=0.6, accel=2.0, entering=True)
    np.testing.assert_array_equal(plain.points, cubic[0])


def test_crossings_on_an_outline_count_only_between_an_edges_ends():
    # the L's inner wall x = 0.8 (outward −x) runs from y = 2 down to −0.8; its line goes on through the lower leg
    outline = outline_vertices(L_OUTLINE)
    n = len(outline)
    normals = outward_normals(outline)
    np.testing.assert_allclose(normals[3], [-1.0, 0.0])  # edge 3: (0.8, 2) → (0.8, −0.8), the inner wall
    edges = Crossings(
        tuple(f"edge{i}" for i in range(n)),
        normals,
        np.einsum("ij,ij->i", normals, outline),
        np.stack([outline, np.roll(outline, -1, axis=0)], axis=1),
    )
    box = box_shape(ParcelConfig(size=(0.3, 0.2, 0.1), mass=1.0, friction=0.5)).footprint

    def drive(start: np.ndarray, step: np.ndarray, steps: int) -> object:
        crossings = EdgeCrossings(edges, 0.05)
        crossings.start(0)
        pose = start.astype(float)
        for k in range(steps):
            out = crossings.update(0, pose, footprints_at(box, pose)[0], k * 0.05)
            if out is not None:
                return out
            pose = pose + step
        return None

    # west along the lower leg across the inner wall's line (x = 0.8 at y = −1.4): no edge there
    assert drive(np.array([1.4, -1.4, 0.0]), np.array([-0.05, 0.0, 0.0]), 40) is None
    # west out of the upright leg across the inner wall itself: it left across that edge
    out = drive(np.array([1.4, 1.0, 0.0]), np.array([-0.05, 0.0, 0.0]), 40)
    assert out is not None and out.edge == "edge3"
    assert out.centre_pose[0] == pytest.approx(0.8)


def test_transfer_l_on_the_kinematic_plant_delivers_every_parcel_inside_the_outline(tmp_path):
    import matplotlib.pyplot as plt

    from twin import save
    from twin.outputs.figures import load_run
    from twin.outputs.flow_figures import paths_figure, read_flow_csv
    from twin.outputs.playback import read_recording

    result = run(transfer())
    m = result.metrics
    assert m["complete"], m["status_detail"]
    assert m["arrived"] > 20 and m["delivered"] == m["arrived"]
    assert m["collisions"] == 0 and m["lost"] == 0 and m["rejected"] == 0
    assert m["outline_clearance_min"] >= 0.0
    # the metric is the least clearance of the footprints the trace holds, to the walls
    section = result.setup.flow.section
    trace = result.trace
    step, slot = np.nonzero(trace.active)
    feet = np.stack(
        [
            footprints_at(result.setup.flow.shapes[trace.ids[k, j]].footprint, trace.x[k, j])[0]
            for k, j in zip(step, slot, strict=True)
        ]
    )
    assert m["outline_clearance_min"] == pytest.approx(float(footprint_clearance(section.walls, feet).min()))
    save(result, tmp_path)
    rec = read_recording(tmp_path / "run.rrd")
    strip = np.array(rec.static("/world/outline", "LineStrips3D:strips")[0])
    np.testing.assert_allclose(strip[:-1, :2], outline_vertices(L_OUTLINE), atol=1e-6)
    trace_cols, _, setup = load_run(tmp_path)
    fig = paths_figure(trace_cols, read_flow_csv(tmp_path / "flow.csv", len(setup.flow.shapes)), setup, "t")
    polygons = [p for p in fig.axes[0].patches if isinstance(p, plt.Polygon)]
    np.testing.assert_allclose(polygons[0].get_xy()[:6], outline_vertices(L_OUTLINE))
    plt.close(fig)


@pytest.mark.slow
def test_transfer_l_on_the_contact_plant_delivers_every_parcel_inside_the_outline():
    m = run(transfer(plant="contact")).metrics
    assert m["complete"], m["status_detail"]
    assert m["delivered"] == m["arrived"] > 20
    assert m["collisions"] == 0 and m["lost"] == 0
    assert m["outline_clearance_min"] >= 0.0
    assert m["cell"] == "omniwheel_hex"
    # the wheels of the modules wholly inside the L: a little under its area's worth (8.16 m², 3 per module)
    module_area = 1.5 * math.sqrt(3.0) * 0.1**2
    assert 0.9 * 3 * 8.16 / module_area < m["rollers"] < 3 * 8.16 / module_area


def test_a_t_shaped_sorter_sends_each_parcel_to_its_own_arm():
    """Sorting on an outline: in at the foot of a T's stem, out at the ends of its bar, two exits in turn."""
    scenario = load_scenario(
        "sort",
        [
            "plant.kind=kinematic",
            "conveyor.rows=40",
            "conveyor.cols=40",
            "conveyor.outline=[[-0.6, -2], [0.6, -2], [0.6, 0.8], [2, 0.8], [2, 2], [-2, 2], [-2, 0.8], [-0.6, 0.8]]",
            "flow.infeed=[0.0, -2.0]",
            "flow.exits=[[2.0, 1.4], [-2.0, 1.4]]",
            "flow.rate=1800",
            "flow.duration=30",
        ],
    )
    section = prepare(scenario).flow.section
    assert section.angle == pytest.approx(math.pi / 2)  # in across the south edge of the stem: northwards
    np.testing.assert_allclose([ex.normal for ex in section.exits], [[0.0, -1.0], [0.0, 1.0]], atol=1e-12)
    result = run(scenario)
    m = result.metrics
    assert m["complete"] and m["arrived"] > 5
    assert m["delivered"] == m["arrived"] and m["sort_accuracy"] == 1.0
    assert m["collisions"] == 0 and m["outline_clearance_min"] >= 0.0
    assert {r.exit for r in result.flow.records} == {0, 1}
