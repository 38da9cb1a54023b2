"""flow.coordination = "mpc": separation rows, the LMPC that keeps them, and flows under process noise."""

from __future__ import annotations

import numpy as np
import pytest

import twin
from twin.control.lmpc import LinearMPC
from twin.control.nmpc import NonlinearMPC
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


def _running_into_a_standing_neighbour(kind: str):
    """A controller of `kind`, a reference at 0.6 m/s along x, and rows against a box standing 0.1 m ahead of it."""
    cfg = ControllerConfig(kind=kind, model="holonomic", tolerance=(0.003, 0.03), v_max=1.0)
    h = cfg.horizon
    ref = np.column_stack([0.03 * np.arange(h + 1), np.zeros(h + 1), np.zeros(h + 1)])  # 0.6 m/s along x
    twist = np.tile([0.6, 0.0, 0.0], (h, 1))
    standing = np.tile([0.40, 0.0, 0.0], (h, 1))  # a parcel 0.4 m ahead, at rest: 0.1 m between the boxes
    rows = separation_rows(ref[1:], BOX, [(standing, BOX)], margin=0.08)
    return cfg, ref, twist, standing, rows


@pytest.mark.parametrize("kind", ["lmpc", "nmpc"])
def test_the_mpc_keeps_its_rows_while_its_reference_runs_into_a_neighbour(kind):
    cfg, ref, twist, standing, rows = _running_into_a_standing_neighbour(kind)
    make = {"lmpc": LinearMPC, "nmpc": NonlinearMPC}[kind]
    mpc = make(cfg, ParcelModel("holonomic"))
    free = make(cfg, ParcelModel("holonomic")).step(np.zeros(3), ref, twist)
    kept = mpc.step_separated(np.zeros(3), ref, twist, rows, weight=1e8)
    assert kept.ok
    gaps = distance(footprints_at(BOX, kept.predicted[1:]), footprints_at(BOX, standing))
    free_gaps = distance(footprints_at(BOX, free.predicted[1:]), footprints_at(BOX, standing))
    assert free_gaps.min() < 0.03  # the reference alone would come far closer
    assert gaps.min() >= 0.08 - 1e-3  # a soft constraint: the slack costs far more than the tracking error
    assert 0.0 <= mpc.slack < 1e-3


def test_the_nmpc_and_the_lmpc_keep_the_same_rows_alike():
    """Same rows, same reference: the two MPCs stop short of the neighbour at the same place (to 2 mm)."""
    cfg, ref, twist, _, rows = _running_into_a_standing_neighbour("nmpc")
    nmpc = NonlinearMPC(cfg, ParcelModel("holonomic")).step_separated(np.zeros(3), ref, twist, rows, 1e8)
    lmpc = LinearMPC(cfg, ParcelModel("holonomic")).step_separated(np.zeros(3), ref, twist, rows, 1e8)
    assert np.max(np.abs(nmpc.predicted[-1, :2] - lmpc.predicted[-1, :2])) < 2e-3


def test_without_rows_the_separated_nmpc_step_is_its_plain_step():
    cfg, ref, twist, _, _ = _running_into_a_standing_neighbour("nmpc")
    none = separation_rows(ref[1:], BOX, [], margin=0.08)
    plain = NonlinearMPC(cfg, ParcelModel("holonomic")).step(np.zeros(3), ref, twist)
    separated = NonlinearMPC(cfg, ParcelModel("holonomic")).step_separated(np.zeros(3), ref, twist, none, 1e8)
    np.testing.assert_array_equal(plain.u, separated.u)
    np.testing.assert_array_equal(plain.predicted, separated.predicted)


def test_more_neighbours_than_slots_get_a_larger_nlp_whose_unused_rows_hold():
    """5 neighbours: the 8-slot NLP; its 3 unused slots take no slack and change nothing."""
    cfg, ref, twist, standing, rows = _running_into_a_standing_neighbour("nmpc")
    far = [(standing + np.array([0.0, dy, 0.0]), BOX) for dy in (2.0, -2.0, 3.0, -3.0)]
    five = separation_rows(ref[1:], BOX, [(standing, BOX), *far], margin=0.08)
    mpc = NonlinearMPC(cfg, ParcelModel("holonomic"))
    kept = mpc.step_separated(np.zeros(3), ref, twist, five, weight=1e8)
    one = NonlinearMPC(cfg, ParcelModel("holonomic")).step_separated(np.zeros(3), ref, twist, rows, 1e8)
    assert kept.ok and set(mpc._separated) == {8}
    np.testing.assert_allclose(kept.predicted, one.predicted, atol=1e-6)


def test_coordination_needs_an_mpc():
    with pytest.raises(ScenarioError, match=r"flow\.coordination.*'lmpc' or 'nmpc'"):
        load_scenario("singulate", {"flow.coordination": "mpc", "controller.kind": "feedforward"})


@pytest.mark.parametrize("kind", ["lmpc", "nmpc"])
def test_a_coordinated_flow_reports_its_cost_and_without_noise_matches_the_plans(kind):
    flow = {"plant.kind": "kinematic", "plant.noise_variance": 0.0, "flow.duration": 8, "controller.kind": kind}
    plans = twin.run(load_scenario("sort", flow)).metrics
    mpc = twin.run(load_scenario("sort", {**flow, "flow.coordination": "mpc"})).metrics
    assert mpc["coordination_ms"]["median"] > 0 and "coordination_ms" not in plans
    assert mpc["separation_short_steps"] == 0  # without noise the plans' 60 mm never crowd the 10 mm margin
    assert mpc["collisions"] == plans["collisions"] == 0
    assert mpc["delivered"] == plans["delivered"] > 0


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["lmpc", "nmpc"])
def test_under_process_noise_the_coordinated_flow_does_not_collide(kind):
    """singulate, seed 1, σ² = 2e-4: the plans alone let parcels collide; the neighbour-aware MPCs do not."""
    noisy = {"plant.kind": "kinematic", "plant.noise_variance": 2e-4, "seed": 1, "controller.kind": kind}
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


def test_the_benchmark_times_both_mpcs_with_their_rows():
    from twin.bench.controllers import bench_separation
    from twin.bench.tables import separation_table

    figures = bench_separation(steps=4)
    assert set(figures) == {f"{k} {n}" for k in ("lmpc", "nmpc") for n in (0, 1, 2, 4)}
    assert all(row["step_ms"]["median"] > 0 for row in figures.values())
    assert separation_table(figures).row_count == 8
