"""The cell-kind seam: the default kind named gives the default run; a second kind plugs in through one row.

`FixedRoller` below is a whole cell kind written the way a new kind is (one class, one registry
row): a roller that only spins, its axle fixed so that its top drives along one direction. It is
registered by a fixture only; the plants, the allocation, the MJCF builder, the roller pool and the
recording run it without an edit, so any of them that still assumed steerable rollers fails here.
"""

import math
from dataclasses import dataclass

import mujoco
import numpy as np
import pytest

from twin import load_scenario, prepare, run
from twin.cells.base import CellBuild, CellDrawing, Drives
from twin.cells.rollers import FaultRows, RollerJoints
from twin.cells.steerable_roller import add_roller, add_spin_actuator, roller_drawing
from twin.cli import main
from twin.conveyor.layout import GridLayout
from twin.errors import ScenarioError
from twin.fields import Checked, build, describe, spec
from twin.outputs.metrics import TIMING_KEYS
from twin.outputs.playback import read_recording
from twin.outputs.recorder import RerunRecorder
from twin.plant.contact import ContactPlant
from twin.registry import CELLS, Entry, Registry
from twin.scenario.conveyor_config import ConveyorConfig, _ConveyorShared
from twin.scenario.tables import with_tables


class FixedRoller:
    """A roller that only spins: no steering joint, its top drives along `DIRECTION` at every cell of a grid."""

    DIRECTION = 0.0  # [rad]

    def __init__(self, cfg: ConveyorConfig) -> None:
        self.cfg = cfg
        self.mount_height = cfg.roller_radius
        self.top = 2.0 * cfg.roller_radius
        self.reach = math.hypot(0.5 * cfg.roller_length, cfg.roller_radius)

    def layout(self) -> GridLayout:
        return GridLayout.of(self.cfg)

    def drives(self, layout: GridLayout) -> Drives:
        return Drives(self.cfg.roller_radius, np.full(len(layout.centers), self.DIRECTION))

    def add_cell(self, spec: mujoco.MjSpec, cell: CellBuild, *, sleep: bool) -> None:
        roll = add_roller(self.cfg, spec.worldbody, cell)  # the roller is the root body, turned to its direction
        half = 0.5 * cell.direction
        roll.pos, roll.quat = list(cell.pos), [math.cos(half), 0.0, 0.0, math.sin(half)]
        if sleep:
            roll.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        add_spin_actuator(spec, self.cfg, cell)

    def joints(self, model: mujoco.MjModel, names: list[str]) -> RollerJoints:
        inertia = 0.5 * self.cfg.roller_mass * self.cfg.roller_radius**2
        rows = FaultRows.of(self, steers=False)
        return RollerJoints(model, names, rows=rows, spin_inertia=inertia, spin_kv=self.cfg.spin_kv, steers=False)

    def drawing(self, layout: GridLayout) -> CellDrawing:
        return roller_drawing(self.cfg, layout, np.full(len(layout.centers), self.DIRECTION))


class CrossRoller(FixedRoller):
    """The same roller turned a quarter: it drives along y (a pooled body must be turned where it is placed)."""

    DIRECTION = 0.5 * math.pi


@pytest.fixture
def fixed_kinds(monkeypatch):
    """Two test-only kinds in the registry, as a module of their own would add them (one row each)."""
    for name, cls in (("fixed_roller", FixedRoller), ("cross_roller", CrossRoller)):
        row = Entry(name, f"{__name__}:{cls.__name__}", "a roller that only spins, along one direction")
        monkeypatch.setitem(CELLS._entries, name, row)


def _straight(axis: str, *more: str) -> list[str]:
    """A 0.5 m straight run along `axis` at a fixed heading 0 on a 12 x 12 grid, 60 steps (3 s)."""
    end = "[0.25,0.0]" if axis == "x" else "[0.0,0.25]"
    start = "[-0.25,0.0]" if axis == "x" else "[0.0,-0.25]"
    return [
        "conveyor.rows=12",
        "conveyor.cols=12",
        "reference.kind=route",
        f"reference.waypoints=[{start},{end}]",
        "reference.heading=fixed",
        "reference.points=60",
        "controller.model=holonomic",
        *more,
    ]


def _plain(metrics: dict) -> dict:
    return {k: v for k, v in metrics.items() if k not in TIMING_KEYS}


@pytest.mark.parametrize("plant", ["contact", "kinematic"])
def test_naming_the_default_cell_kind_gives_the_same_run(plant):
    over = ["reference.points=80", f"plant.kind={plant}"]
    default = run(load_scenario("conveyor", over)).metrics
    named = run(load_scenario("conveyor", [*over, "conveyor.cell=steerable_roller"])).metrics
    assert load_scenario("conveyor").conveyor.cell == "steerable_roller"
    assert _plain(named) == _plain(default)


def test_an_unknown_cell_kind_is_refused_in_one_line_listing_the_kinds(capsys, fixed_kinds):
    with pytest.raises(
        ScenarioError, match=r"conveyor\.cell = 'hex': allowed: one of steerable_roller\|omniwheel_hex\|fixed_roller"
    ):
        load_scenario("conveyor", ["conveyor.cell=hex"])
    assert main(["run", "--quiet", "--set", "conveyor.cell=hex"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "conveyor.cell = 'hex'" in err and "steerable_roller" in err


@pytest.mark.parametrize(("rollers", "allocation"), [("all", "rigid"), ("pool", "rigid"), ("pool", "qp")])
def test_a_second_cell_kind_runs_through_the_seam(fixed_kinds, rollers, allocation):
    over = _straight(
        "x", "conveyor.cell=fixed_roller", f"conveyor.rollers={rollers}", f"conveyor.allocation={allocation}"
    )
    setup = prepare(load_scenario("conveyor", over))
    plant = ContactPlant(setup)
    m = plant.model
    # the MJCF builder built the kind's cells: a spin joint and actuator each, no steering anywhere
    assert m.njnt == plant.bank.size + 1 and m.nu == plant.bank.size
    assert not any("steer" in m.joint(i).name for i in range(m.njnt))
    result = run(setup, plant_factory=lambda _: plant)
    assert result.metrics["status"] == "ok", result.metrics["status"]
    assert result.metrics["cell"] == "fixed_roller"  # metrics.json names the kind
    assert result.metrics["rms_pos"] < 2e-3  # tracked by rollers that can only drive along x
    commanded = np.concatenate(plant.log.commanded)
    assert np.abs(commanded[:, 1]).max() < 1e-12  # the allocation asked only for what the cells can do
    assert np.all(np.concatenate(plant.log.roller_angle) == 0.0)


def test_a_pooled_cell_of_a_fixed_kind_is_turned_where_it_is_placed(fixed_kinds):
    setup = prepare(load_scenario("conveyor", _straight("y", "conveyor.cell=cross_roller")))
    plant = ContactPlant(setup)
    result = run(setup, plant_factory=lambda _: plant)
    assert result.metrics["status"] == "ok" and result.metrics["rms_pos"] < 2e-3
    pose = result.trace.x[-1, 0]
    assert pose[1] == pytest.approx(0.25, abs=5e-3) and abs(pose[0]) < 5e-3  # carried along y
    placed = plant.bank.pool.cell_of >= 0
    np.testing.assert_allclose(plant.rollers.angles(plant.data, np.flatnonzero(placed)), 0.5 * math.pi)


def test_the_recording_draws_a_second_cell_kind(fixed_kinds, tmp_path):
    setup = prepare(load_scenario("conveyor", _straight("y", "conveyor.cell=cross_roller")))
    path = tmp_path / "run.rrd"
    result = run(setup, recorder=RerunRecorder(path=path))
    assert result.metrics["status"] == "ok"
    rec = read_recording(path)
    for entity in ("/world/rollers", "/world/rollers/driven", "/world/field/commanded"):
        assert entity in rec.entities, entity
    _, quats = rec.column("/world/rollers/driven", "Capsules3D:quaternions")
    assert all(len(q) for q in quats)
    x, y, z, w = np.array(quats[-1]).T
    # a capsule's axis is its local z, drawn across the drive direction: along x for rollers driving along y
    axis = np.column_stack([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])
    np.testing.assert_allclose(np.abs(axis[:, 0]), 1.0, atol=1e-6)


def test_faults_name_the_layouts_cells():
    setup = prepare(load_scenario("conveyor", ["faults.dead_rollers=[[3,4]]", "faults.stuck_steering=[[5,6,0.5]]"]))
    assert np.flatnonzero(setup.faults.dead).tolist() == [3 * 20 + 4]
    assert setup.faults.stuck_angle[5 * 20 + 6] == 0.5
    with pytest.raises(ScenarioError, match=r"faults\.dead_rollers\[0\] = \[20, 0\]: not a cell of the 20 x 20 grid"):
        prepare(load_scenario("conveyor", ["faults.dead_rollers=[[20,0]]"]))


@dataclass(frozen=True)
class _HexTable(Checked):
    """What a kind's own table looks like: its keys under [conveyor.<kind>]."""

    SECTION = "conveyor.hex"
    side: float = spec(0.1, lo=0.0, lo_open=True, hi=10.0, doc="module side [m]")


def test_a_cell_kind_brings_its_own_table_with_its_registry_row():
    kinds = Registry("cell", *CELLS.values(), Entry("hex", "nowhere:Hex", "hexagonal modules", _HexTable))
    conveyor = with_tables("ConveyorConfig", _ConveyorShared, kinds, "with a hex table")
    assert build(conveyor, {"hex": {"side": 0.2}}, "conveyor").hex.side == 0.2
    assert conveyor().hex == _HexTable()  # the defaults, whatever the kind
    with pytest.raises(ScenarioError, match=r"^conveyor\.hex\.side = -1\.0: out of range"):
        build(conveyor, {"hex": {"side": -1.0}}, "conveyor")
    assert ("hex.side", "0.1", "number with 0 < value ≤ 10", "module side [m]") in describe(conveyor)
    assert [f for f in describe(ConveyorConfig) if f[0].startswith("hex.")] == []  # the real schema: no such kind
