"""Surfaces of any outline (conveyor.outline).

The polygon geometry, its validation, the clipped layout, the checks of references against it and the
outline_clearance_min metric.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from twin import load_scenario, run
from twin.cli import main
from twin.conveyor.layout import GridLayout
from twin.conveyor.outline import (
    boundary_distance,
    contains,
    footprint_clearance,
    outline_vertices,
    segments_intersect,
    signed_area,
    signed_distance,
)
from twin.conveyor.outlined import OutlinedLayout
from twin.errors import ScenarioError
from twin.flow.geometry import footprints_at
from twin.scenario import Scenario
from twin.scenario.loading import apply_overrides, from_dict
from twin.setup import prepare

SQUARE = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
# an L on the default 2 m × 2 m grid: the strip y ∈ [−1, −0.2] and the strip x ∈ [0.2, 1]
L_OUTLINE = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [0.2, 1.0], [0.2, -0.2], [-1.0, -0.2]]
L_AREA = 2.0 * 0.8 + 0.8 * 1.2


def _box(cx: float, cy: float, hx: float, hy: float) -> np.ndarray:
    return np.array([[cx - hx, cy - hy], [cx + hx, cy - hy], [cx + hx, cy + hy], [cx - hx, cy + hy]])


def l_scenario(*overrides: str, plant: str = "kinematic", points: int = 300) -> Scenario:
    """A parcel driven around the corner of the L, noise-free, starting 50 mm from the west edge."""
    raw = {
        "name": "l_track",
        "reference": {
            "kind": "route",
            "points": points,
            "waypoints": [[-0.8, -0.6], [0.6, -0.6], [0.6, 0.8]],
            "turn_radius": 0.3,
            "heading": "tangent",
        },
        "controller": {"kind": "lmpc", "model": "holonomic", "tolerance": [0.003, 0.03]},
        "plant": {"kind": plant, "noise_variance": 0.0},
        "conveyor": {"outline": L_OUTLINE},
        "parcel": {"size": [0.3, 0.2, 0.15], "mass": 5.0},
    }
    return from_dict(apply_overrides(raw, list(overrides)))


def test_polygon_geometry_is_analytic():
    assert signed_area(SQUARE) == pytest.approx(4.0)
    assert signed_area(SQUARE[::-1]) == pytest.approx(-4.0)
    points = np.array([[1.0, 1.0], [0.5, 1.8], [3.0, 1.0], [-0.5, -0.5]])
    np.testing.assert_array_equal(contains(SQUARE, points), [True, True, False, False])
    np.testing.assert_allclose(boundary_distance(SQUARE, points), [1.0, 0.2, 1.0, np.hypot(0.5, 0.5)])
    np.testing.assert_allclose(signed_distance(SQUARE, points), [1.0, 0.2, -1.0, -np.hypot(0.5, 0.5)])
    o = np.zeros(2)
    assert segments_intersect(o, np.array([1.0, 1.0]), np.array([0.0, 1.0]), np.array([1.0, 0.0]))
    assert segments_intersect(o, np.array([1.0, 0.0]), np.array([1.0, 0.0]), np.array([2.0, 1.0]))  # touching
    assert not segments_intersect(o, np.array([1.0, 0.0]), np.array([0.0, 1.0]), np.array([1.0, 1.0]))


def test_footprint_clearance_inside_outside_and_at_a_reflex_corner():
    inside = _box(1.0, 1.0, 0.3, 0.2)  # 0.8 m from the bottom and top, 0.7 m from the sides
    poking = _box(1.9, 1.0, 0.3, 0.2)  # 0.2 m past x = 2
    got = footprint_clearance(SQUARE, np.stack([inside, poking]))
    np.testing.assert_allclose(got, [0.7, -0.2])
    # a V notch down from the top edge to (1, 1): every corner of the box is inside, the notch's tip
    # pokes 0.1 m into it (to the box's top edge at y = 1.1)
    vee = np.array([[0, 0], [2, 0], [2, 2], [1.1, 2], [1, 1], [0.9, 2], [0, 2]], dtype=float)
    across = _box(1.0, 0.9, 0.4, 0.2)
    assert contains(vee, across).all()
    assert footprint_clearance(vee, across[None])[0] == pytest.approx(-0.1)
    ell = outline_vertices(L_OUTLINE)
    # inside, next to the reflex corner: the corner is the nearest point of the outline
    near = _box(0.0, -0.5, 0.1, 0.1)
    assert footprint_clearance(ell, near[None])[0] == pytest.approx(min(0.2, np.hypot(0.1, 0.2)))
    # a notch of the outside crossing the box with every vertex of both outside the other
    notch = np.array([[0, 0], [4, 0], [4, 2], [2.1, 2], [2.1, 0.5], [1.9, 0.5], [1.9, 2], [0, 2]], dtype=float)
    straddle = _box(2.0, 1.0, 0.5, 0.2)
    assert footprint_clearance(notch, straddle[None])[0] < 0


@pytest.mark.parametrize(
    ("outline", "message"),
    [
        ("[[0, 0], [1, 0]]", "2 vertices"),
        ("[[0, 0], [1, 0], [2, 0]]", "enclose no area"),
        ("[[0, 0], [1, 1], [1, 0], [0, 1]]", "not simple"),
        ("[[0, 0], [1, 0], [1, 0], [0, 1]]", "repeats vertex 1"),
        ("[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]", "repeats vertex 0"),
        ("[[0, 0], [2, 0], [1, 0], [1, 1]]", "not simple"),
        ("[[0, 0], [1, 0], [nan, 1]]", "outline"),
        ("[[0, 0], [1, 0], [inf, 1]]", "outline"),
    ],
)
def test_bad_outlines_are_refused_naming_the_key(outline, message):
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario("lane_change", [f"conveyor.outline={outline}"])
    assert "conveyor.outline" in str(err.value) and "\n" not in str(err.value)


def test_outline_off_the_grid_or_without_a_whole_cell_is_refused_before_any_work(tmp_path):
    off = load_scenario("lane_change", ["conveyor.outline=[[-1, -1], [1.5, -1], [1, 1]]"])
    with pytest.raises(ScenarioError, match=r"conveyor.outline: vertex \[1.5, -1.0\] lies outside"):
        prepare(off)
    # 60 mm across: no 60 mm roller (reach 39 mm about its centre) fits wholly inside
    tiny = load_scenario("lane_change", ["conveyor.outline=[[0.0, 0.0], [0.06, 0.0], [0.06, 0.06], [0.0, 0.06]]"])
    with pytest.raises(ScenarioError, match="holds no whole cell"):
        prepare(tiny)
    out = tmp_path / "run"
    tiny_cli = ["--set", "conveyor.outline=[[0,0],[0.05,0],[0,0.05]]"]
    assert main(["run", "lane_change", "--quiet", "--out", str(out), *tiny_cli]) == 2
    assert not out.exists()


def test_either_winding_gives_the_same_counter_clockwise_outline_and_cells():
    ccw = outline_vertices(L_OUTLINE)
    cw = outline_vertices(L_OUTLINE[::-1])
    assert signed_area(ccw) == pytest.approx(L_AREA) and signed_area(cw) == pytest.approx(L_AREA)
    grid = GridLayout.of(load_scenario("lane_change").conveyor)
    a, b = OutlinedLayout.of(grid, ccw, 0.039), OutlinedLayout.of(grid, cw, 0.039)
    np.testing.assert_array_equal(a.keep, b.keep)


def test_the_clipped_layout_keeps_the_cells_wholly_inside_and_maps_indices():
    grid = GridLayout.of(load_scenario("lane_change").conveyor)  # 20 × 20 at 0.1 m: centres at ±0.05 … ±0.95
    whole = OutlinedLayout.of(grid, outline_vertices([[-1, -1], [1, -1], [1, 1], [-1, 1]]), 0.039)
    assert whole.keep.all()  # the grid's own rectangle keeps every cell
    ell = OutlinedLayout.of(grid, outline_vertices(L_OUTLINE), 0.039)
    assert len(ell.centers) == round(L_AREA / 0.01)  # the L's edges lie on cell boundaries: 256 cells
    assert ell.pitch == grid.pitch
    np.testing.assert_array_equal(ell.half_extent, grid.half_extent)
    # a reach past half the pitch drops the cells along every edge of the L
    assert len(OutlinedLayout.of(grid, outline_vertices(L_OUTLINE), 0.06).centers) < len(ell.centers)
    # cells_near: the grid's answer (every centre in the box, and the grid's rounding) without the cells outside
    rng = np.random.default_rng(1)
    for _ in range(30):
        lo = rng.uniform(-1.2, 1.0, 2)
        hi = lo + rng.uniform(0.0, 0.8, 2)
        near = ell.cells_near(lo, hi)
        scan = np.flatnonzero(np.all((ell.centers >= lo) & (ell.centers <= hi), axis=1))
        assert np.isin(scan, near).all() and np.all(np.diff(near) > 0)
        inner = grid.cells_near(lo, hi)
        np.testing.assert_array_equal(ell.inner_index[near], inner[ell.keep[inner]])
    # rows keep the kind's names; their indices are the kept cells'
    names = {prefix + name: cell for prefix, row in ell.named_rows() for name, cell in row}
    assert len(names) == len(ell.centers) and sorted(names.values()) == list(range(len(ell.centers)))
    assert "r0c0" in names and "r19c0" not in names  # south-west kept, north-west outside
    np.testing.assert_allclose(ell.centers[names["r0c0"]], [-0.95, -0.95])
    assert ell.index(0, 0, "faults.dead_rollers[0]") == names["r0c0"]
    np.testing.assert_allclose(ell.centers[ell.index(19, 19, "w")], [0.95, 0.95])
    with pytest.raises(ScenarioError, match=r"w = \[19, 0\]: that cell lies outside conveyor.outline"):
        ell.index(19, 0, "w")
    with pytest.raises(ScenarioError, match="not a cell of the 20 x 20 grid"):
        ell.index(25, 0, "w")


@dataclasses.dataclass(frozen=True)
class _Scatter:
    """A layout that is no grid (the Layout protocol only): cells at given points, a scan for cells_near."""

    centers: np.ndarray
    pitch: float = 0.1
    half_extent: np.ndarray = dataclasses.field(default_factory=lambda: np.array([1.0, 1.0]))

    def cells_near(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        return np.flatnonzero(np.all((self.centers >= lo) & (self.centers <= hi), axis=1))

    def named_rows(self) -> list[tuple[str, list[tuple[str, int]]]]:
        return [("h", [(str(i), i) for i in range(len(self.centers))])]

    def index(self, row: float, col: float, where: str) -> int:
        return int(col)


def test_any_layout_is_clipped_through_the_protocol():
    points = np.array([[-0.5, -0.5], [0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.2, -0.22]])
    ell = OutlinedLayout.of(_Scatter(points), outline_vertices(L_OUTLINE), 0.03)
    # (−0.5, 0.5) is outside the L, (0.2, −0.22) is 0.02 m from the reflex corner: less than its reach
    np.testing.assert_array_equal(ell.inner_index, [0, 1, 3])
    assert ell.named_rows() == [("h", [("0", 0), ("1", 1), ("3", 2)])]
    np.testing.assert_array_equal(ell.cells_near(np.array([0.0, -1.0]), np.array([1.0, 1.0])), [1, 2])


def test_a_reference_leaving_the_outline_is_refused_naming_when_and_where():
    leaves = l_scenario("reference.waypoints=[[-0.8, -0.6], [0.6, -0.6], [0.6, 0.8], [-0.5, 0.8]]")
    with pytest.raises(ScenarioError, match=r"^reference: the parcel's footprint leaves conveyor.outline at t = \d"):
        prepare(leaves)
    # on every plant (the rectangle's own check is the contact plant's only)
    with pytest.raises(ScenarioError, match=r"leaves conveyor\.outline"):
        prepare(dataclasses.replace(leaves, plant=dataclasses.replace(leaves.plant, kind="contact")))


def test_clearance_metric_on_the_kinematic_plant_is_the_footprints_distance():
    result = run(l_scenario())
    m = result.metrics
    assert m["complete"]
    setup = prepare(l_scenario())
    # the reference starts the 0.3 m box at x = −0.8 facing east: its back edge 0.05 m from the west edge,
    # the closest it comes to the outline; a noise-free run tracks it to well under a millimetre
    ref = setup.references[0]
    want = float(footprint_clearance(setup.outline, footprints_at(setup.shapes[0].footprint, ref.states)).min())
    assert want == pytest.approx(0.05, abs=1e-9)
    assert m["outline_clearance_min"] == pytest.approx(want, abs=1e-3)
    # the same figure from the trace the run wrote
    poses = result.trace.x[:, 0]
    got = footprint_clearance(setup.outline, footprints_at(setup.shapes[0].footprint, poses)).min()
    assert m["outline_clearance_min"] == pytest.approx(float(got), rel=1e-12)
    # without an outline there is no such metric
    assert "outline_clearance_min" not in run(load_scenario("lane_change", ["plant.kind=kinematic"])).metrics


def test_a_parcel_whose_centre_leaves_the_outline_ends_the_kinematic_run():
    from twin.plant.kinematic import KinematicPlant

    setup = prepare(l_scenario())
    plant = KinematicPlant.from_setup(setup)
    for _ in range(40):  # 0.5 m/s north from (−0.8, −0.6): the centre crosses y = −0.2 after 0.8 s
        plant.step(np.array([[0.0, 0.5, 0.0]]))
    assert not plant.outcome.ok and "left the surface" in plant.outcome.detail


def test_contact_plant_builds_only_the_cells_inside_and_carries_the_parcel_round_the_corner():
    scenario = l_scenario(plant="contact", points=300)
    result = run(scenario)
    m = result.metrics
    assert m["complete"], m["status_detail"]
    assert m["rollers"] == round(L_AREA / 0.01)
    assert m["rms_pos"] < 2e-3
    assert 0.045 < m["outline_clearance_min"] <= 0.05 + 2e-3


def test_the_recording_and_the_figures_draw_the_outline(tmp_path):
    import matplotlib.pyplot as plt

    from twin import save
    from twin.outputs.figures import load_run, path_figure
    from twin.outputs.playback import read_recording

    result = run(l_scenario(points=120))
    save(result, tmp_path)
    rec = read_recording(tmp_path / "run.rrd")
    strip = np.array(rec.static("/world/outline", "LineStrips3D:strips")[0])
    ccw = outline_vertices(L_OUTLINE)
    np.testing.assert_allclose(strip[:-1, :2], ccw, atol=1e-6)  # float32 in the file
    np.testing.assert_allclose(strip[-1], strip[0])  # a closed ring
    plate = np.array(rec.static("/world/surface", "Mesh3D:vertex_positions"))[:, :2]
    triangles = np.array(rec.static("/world/surface", "Mesh3D:triangle_indices"))
    assert sum(abs(signed_area(plate[t])) for t in triangles) == pytest.approx(L_AREA, rel=1e-6)
    assert rec.metrics["outline_clearance_min"] == pytest.approx(result.metrics["outline_clearance_min"])
    assert "outline" in (rec.text("/legend") or "")
    # twin plot's path figure, on the kinematic plant too: a polygon patch along the outline
    trace, _, setup = load_run(tmp_path)
    parcels = [{k: v[trace["parcel"] == 0] for k, v in trace.items()}]
    fig = path_figure(parcels, setup, "l", contact=False)
    patches = [p for p in fig.axes[0].patches if isinstance(p, plt.Polygon)]
    assert len(patches) == 1
    np.testing.assert_allclose(patches[0].get_xy()[: len(ccw)], ccw)
    plt.close(fig)


def test_the_full_model_builds_a_body_for_each_cell_inside_with_its_faults():
    from twin.conveyor.mjcf import cell_names, compiled_model

    scenario = l_scenario("conveyor.rollers=all", "faults.dead_rollers=[[0, 0]]", plant="contact", points=60)
    setup = prepare(scenario)
    model = compiled_model(setup, None, pool=0)
    names = cell_names(setup.layout)
    assert len(names) == round(L_AREA / 0.01)
    for name, (x, y) in zip(names, setup.layout.centers, strict=True):
        np.testing.assert_allclose(model.body(f"{name}_steer").pos[:2], [x, y])
    assert "r19c0" not in names  # the L's missing quarter has no body
    dead = setup.layout.index(0, 0, "w")
    assert setup.faults.dead[dead] and setup.faults.dead.sum() == 1
    m = run(scenario).metrics
    assert m["complete"], m["status_detail"]
    assert m["roller_bodies"] == len(names)
