"""flow.coordination = "mpc": separation rows, the LMPC that keeps them, and flows under process noise."""

from __future__ import annotations

import numpy as np
import pytest

import twin
from twin.control.lmpc import LinearMPC
from twin.control.separation import separation_rows
from twin.errors import ScenarioError
from twin.flow.geometry import distance, footprints_at
from twin.models import ParcelModel
from twin.scenario import load_scenario
from twin.scenario.controller_config import ControllerConfig

BOX = np.array([[0.15, 0.1], [-0.15, 0.1], [-0.15, -0.1], [0.15, -0.1]])  # 0.3 x 0.2 m


def test_a_row_met_with_equality_leaves_the_margin_between_the_footprints():
    """Two boxes side by side and turned: moved onto its row's line, the parcel is `margin` from the other."""
    own = np.array([[0.0, 0.0, 0.3]] * 2)
    other = np.array([[0.45, 0.1, -0.2]] * 2)
    rows = separation_rows(own, BOX, [(other, BOX)], margin=0.05)
    assert rows.n_groups == 1 and list(rows.stages) == [1, 2]
    n, bound = rows.normals[0], rows.bounds[0]
    shifted = own[0].copy()
    shifted[:2] += (bound - n @ own[0, :2]) * n  # onto the line n·p = bound
    gap = distance(footprints_at(BOX, shifted[None]), footprints_at(BOX, other[:1]))[0]
    assert gap >= 0.05 - 1e-9
    assert gap < 0.05 + 0.02  # the separating axis is the box's own edge normal here: little lost


def test_the_lmpc_keeps_its_rows_while_its_reference_runs_into_a_neighbour():
    cfg = ControllerConfig(model="holonomic", tolerance=(0.003, 0.03), v_max=1.0)
    mpc = LinearMPC(cfg, ParcelModel("holonomic"))
    h = cfg.horizon
    ref = np.column_stack([0.03 * np.arange(h + 1), np.zeros(h + 1), np.zeros(h + 1)])  # 0.6 m/s along x
    twist = np.tile([0.6, 0.0, 0.0], (h, 1))
    standing = np.tile([0.40, 0.0, 0.0], (h, 1))  # a parcel 0.4 m ahead, at rest: 0.1 m between the boxes
    rows = separation_rows(ref[1:], BOX, [(standing, BOX)], margin=0.08)
    free = LinearMPC(cfg, ParcelModel("holonomic")).step(np.zeros(3), ref, twist)
    kept = mpc.step_separated(np.zeros(3), ref, twist, rows, weight=1e8)
    assert kept.ok
    gaps = distance(footprints_at(BOX, kept.predicted[1:]), footprints_at(BOX, standing))
    free_gaps = distance(footprints_at(BOX, free.predicted[1:]), footprints_at(BOX, standing))
    assert free_gaps.min() < 0.03  # the reference alone would come far closer
    assert gaps.min() >= 0.08 - 1e-3  # a soft constraint: the slack costs far more than the tracking error


def test_coordination_needs_the_lmpc():
    with pytest.raises(ScenarioError, match=r"flow\.coordination.*lmpc"):
        load_scenario("singulate", {"flow.coordination": "mpc", "controller.kind": "nmpc"})


def test_a_coordinated_flow_reports_its_cost_and_without_noise_matches_the_plans():
    flow = {"plant.kind": "kinematic", "plant.noise_variance": 0.0, "flow.duration": 8}
    plans = twin.run(load_scenario("sort", flow)).metrics
    mpc = twin.run(load_scenario("sort", {**flow, "flow.coordination": "mpc"})).metrics
    assert mpc["coordination_ms"]["median"] > 0 and "coordination_ms" not in plans
    assert mpc["separation_short_steps"] == 0  # without noise the plans' 60 mm never crowd the 10 mm margin
    assert mpc["collisions"] == plans["collisions"] == 0
    assert mpc["delivered"] == plans["delivered"] > 0


@pytest.mark.slow
def test_under_process_noise_the_coordinated_flow_does_not_collide():
    """singulate, seed 1, σ² = 2e-4: the plans alone let parcels collide; the neighbour-aware LMPCs do not."""
    noisy = {"plant.kind": "kinematic", "plant.noise_variance": 2e-4, "seed": 1}
    plans = twin.run(load_scenario("singulate", noisy)).metrics
    mpc = twin.run(load_scenario("singulate", {**noisy, "flow.coordination": "mpc"})).metrics
    assert plans["collisions"] > 0
    assert mpc["collisions"] == 0 and mpc["delivered"] == mpc["arrived"]
    assert 0 < mpc["separation_slack_max"] < mpc["min_clearance"] + 0.066  # reported, never hidden


def test_compare_refuses_coordination_before_any_run(tmp_path, capsys):
    from twin.cli import main

    args = ["compare", "singulate", "--plant", "kinematic", "--no-rrd", "--out", str(tmp_path / "c")]
    assert main([*args, "--set", "flow.coordination=mpc"]) == 2
    assert "flow.coordination" in capsys.readouterr().err and not (tmp_path / "c").exists()


def test_a_flow_recording_draws_the_lines_the_parcels_keep_to(tmp_path):
    """The lines of the run's steps are in the recording, step by step, each a 0.4 m segment across its axis."""
    from twin.cli import main
    from twin.outputs.playback import read_recording

    sets = ["--set", "flow.coordination=mpc", "--set", "plant.noise_variance=2e-4", "--set", "flow.duration=10"]
    assert main(["run", "singulate", "--plant", "kinematic", "--out", str(tmp_path / "f"), "--quiet", *sets]) == 0
    rec = read_recording(tmp_path / "f" / "run.rrd")
    steps, strips = rec.column("/world/separation", "LineStrips3D:strips")
    drawn = [len(s) for s in strips]
    assert sum(drawn) > 0 and len(steps) > 0
    segment = np.array(next(s for s in strips if len(s))[0])[:, :2]
    assert np.hypot(*(segment[1] - segment[0])) == pytest.approx(0.4, abs=1e-5)  # float32
