"""The generated MJCF: sizes compile with the right counts; exported examples regenerate identically."""

import runpy
from pathlib import Path

import mujoco
import numpy as np
import pytest

from twin.cli import main
from twin.conveyor.layout import GridLayout
from twin.conveyor.mjcf import build_spec
from twin.errors import ScenarioError
from twin.scenario import load_scenario
from twin.setup import prepare

MODELS = Path(__file__).parent.parent / "models"
# the exported examples and how make_models.py makes them
EXAMPLES = runpy.run_path(str(Path(__file__).parent.parent / "scripts" / "make_models.py"))["EXPORTS"]


@pytest.mark.parametrize(
    ("rows", "cols", "shape"), [(1, 1, "capsule"), (3, 7, "cylinder"), (10, 10, "capsule"), (20, 40, "capsule")]
)
def test_models_compile_with_counts_matching_the_grid(rows, cols, shape):
    s = load_scenario(
        "conveyor",
        [
            f"conveyor.rows={rows}",
            f"conveyor.cols={cols}",
            f"conveyor.roller_shape={shape}",
            "reference.size=[0.01,0.01]",
            "parcel.size=[0.05,0.05,0.05]",
        ],
    )
    setup = prepare(s)
    spec, layout = build_spec(setup, np.zeros((1, 3))), setup.layout
    m = spec.compile()
    n = rows * cols
    assert m.njnt == 2 * n + 1  # steer + spin per roller, one free joint
    assert m.nactuator == 2 * n and m.nu == 2 * n  # single-input pid actuators
    assert m.npair == n and m.nbody == 1 + 2 * n + 1
    assert np.all(m.actuator_gaintype == mujoco.mjtGain.mjGAIN_PID)
    assert len(layout.centers) == n
    geom = m.geom(f"r{rows - 1}c{cols - 1}")
    assert geom.type[0] == (mujoco.mjtGeom.mjGEOM_CAPSULE if shape == "capsule" else mujoco.mjtGeom.mjGEOM_CYLINDER)
    assert np.all(m.geom_contype == 0)  # collisions are the explicit pairs only


def test_spin_pid_is_a_pure_speed_loop():
    spec = build_spec(prepare(load_scenario("conveyor")), np.zeros((1, 3)))
    m = spec.compile()
    spin = m.actuator("r0c0_spin").id
    assert m.actuator_biasprm[spin, 1] == 0.0  # kp = 0 (MuJoCo's default kp is 1)
    assert m.actuator_biasprm[spin, 2] == pytest.approx(-1.0)  # -kv
    assert m.actuator_forcerange[spin].tolist() == [-1.0, 1.0]


def test_grid_cells_near_a_box():
    layout = GridLayout.of(load_scenario("conveyor").conveyor)
    cells = layout.cells_near(np.array([-0.12, -0.02]), np.array([0.08, 0.13]))
    pts = layout.centers[cells]
    assert np.all((pts >= [-0.12 - 0.1, -0.02 - 0.1]) & (pts <= [0.08 + 0.1, 0.13 + 0.1]))
    inside = np.all((layout.centers >= [-0.12, -0.02]) & (layout.centers <= [0.08, 0.13]), axis=1)
    assert set(np.flatnonzero(inside)) <= set(cells)


def test_timestep_must_divide_the_control_period():
    assert load_scenario("conveyor").substeps == 25
    with pytest.raises(ScenarioError, match=r"conveyor\.timestep = 0\.003: must divide controller\.ts"):
        load_scenario("conveyor", ["conveyor.timestep=0.003"])
    assert load_scenario("conveyor", ["conveyor.timestep=0.003", "plant.kind=kinematic"]).plant.kind == "kinematic"


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_exported_examples_regenerate_identically(name, tmp_path):
    scenario, overrides = EXAMPLES[name]
    out = tmp_path / name
    args = ["model", scenario, "-o", str(out)]
    for o in overrides:
        args += ["--set", o]
    assert main(args) == 0
    assert out.read_text() == (MODELS / name).read_text()
    mujoco.MjModel.from_xml_path(str(out))
