"""Parcel flows: [flow] tables, arrivals, footprint geometry, the planner's invariants, and whole runs."""

import csv
import itertools
import math
import re

import numpy as np
import pytest

import twin
from twin.cli import main
from twin.errors import ScenarioError
from twin.flow.arrivals import arrivals
from twin.flow.config import FlowConfig
from twin.flow.geometry import distance, footprints_at, least_distance, overlapping
from twin.flow.paths import speed_profile
from twin.flow.planner import Planner, planning_accel
from twin.flow.reservations import Limits
from twin.flow.section import Section
from twin.flow.setup import parcel_shapes
from twin.outputs.flow_log import FLOW_COLUMNS
from twin.outputs.playback import read_recording
from twin.scenario import load_scenario

KINEMATIC = ["plant.kind='kinematic'"]
MIX = ((0.33, 0.19, 0.12), (0.45, 0.3, 0.25), (0.6, 0.4, 0.4))


def run_flow(name: str, *overrides: str) -> twin.Result:
    return twin.run(load_scenario(name, [*KINEMATIC, *overrides]))


@pytest.fixture(scope="module")
def singulated():
    return run_flow("singulate", "flow.duration=20")


# -- the [flow] table -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("override", "named"),
    [
        ("flow.rate=0", "flow.rate"),
        ("flow.rate=-5", "flow.rate"),
        ("flow.sizes=[[0.3, 0.2, 0.1], [2.5, 0.4, 0.3], [0.3, 0.2, 0.1]]", "flow.sizes[1]"),
        ("flow.sizes=[[0.9, 0.9, 0.3], [0.3, 0.2, 0.1], [0.3, 0.2, 0.1]]", "flow.sizes[0]"),
        ("flow.weights=[1.0, 2.0]", "flow.weights"),
        ("flow.outlet=[0.0, 0.6]", "flow.outlet"),
        ("flow.mass=[5.0, 1.0]", "flow.mass"),
        ("flow.exits=[[2.0, 0.0]]", "flow.exits"),  # a sort key on a singulator
        ("controller.model='unicycle'", "controller.model"),
        ("flow.speed=2.0", "flow.speed"),  # above controller.v_max
        ("flow.lateral_spread=5.0", "flow.lateral_spread"),
        ("flow.outlet=[2.0, 0.6]", "flow.outlet"),  # a corner: the lane would ride over the side edge
        ("flow.task='none'", "flow.task"),
        ("flow.arrival='bursty'", "flow.arrival"),
    ],
)
def test_bad_flow_tables_are_refused_naming_the_key(override, named):
    with pytest.raises(ScenarioError, match="^" + re.escape(named)):
        load_scenario("singulate", [override])


def test_sizes_below_the_roller_pitch_and_duplicate_exits_are_refused():
    with pytest.raises(ScenarioError, match=r"^flow\.sizes\[0\].*pitch"):
        load_scenario("singulate", ["flow.sizes=[[0.05, 0.3, 0.1]]", "flow.weights=[]"])
    with pytest.raises(ScenarioError, match=r"^flow\.exits\[1\].*same point"):
        load_scenario("sort", ["flow.exits=[[2.0, 0.0], [2.0, 0.0]]"])


def test_sort_exits_must_lie_on_an_edge_other_than_the_infeed():
    with pytest.raises(ScenarioError, match=r"^flow.exits\[1\]"):
        load_scenario("sort", ["flow.exits=[[2.0, 0.0], [0.5, 0.2]]"])
    with pytest.raises(ScenarioError, match=r"^flow.exits\[0\].*infeed"):
        load_scenario("sort", ["flow.exits=[[-2.0, 0.0]]"])


def test_flow_replaces_parcel_and_reference_tables(tmp_path):
    path = tmp_path / "f.toml"
    path.write_text('[flow]\ntask = "singulate"\n[controller]\nmodel = "holonomic"\n[parcel]\nmass = 2.0\n')
    with pytest.raises(ScenarioError, match=r"^parcel: this scenario has \[flow\]"):
        load_scenario(str(path))
    path.write_text("[flow]\nrate = 100.0\n")
    with pytest.raises(ScenarioError, match=r"^flow\.task: missing"):
        load_scenario(str(path))


def test_cli_refuses_a_bad_flow_with_exit_2_before_any_work(tmp_path, capsys):
    code = main(["run", "singulate", "--set", "flow.rate=0", "--out", str(tmp_path / "x")])
    assert code == 2
    assert "flow.rate" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("option", [["--spawn"], ["--connect", "rerun+http://127.0.0.1:9876/proxy"], ["--render"]])
def test_live_recording_options_are_refused_for_a_flow(tmp_path, option, capsys):
    assert main(["run", "singulate", "--out", str(tmp_path / "x"), *option]) == 2
    assert "flow run's recording" in capsys.readouterr().err


def test_flow_scenario_round_trips_through_its_dict():
    s = load_scenario("sort")
    again = twin.scenario.from_dict(s.to_dict())
    assert again == s
    assert "parcel" not in s.to_dict() and "reference" not in s.to_dict()
    assert "flow" not in load_scenario("conveyor").to_dict()  # runs without a flow keep their files


# -- arrivals -------------------------------------------------------------------------------------
def test_periodic_arrivals_are_evenly_spaced_at_the_rate():
    cfg = FlowConfig(task="singulate", rate=1800.0, arrival="periodic", duration=20.0)
    times = [a.t for a in arrivals(cfg, 0)]
    np.testing.assert_allclose(np.diff(times), 2.0)
    assert len(times) == 10


def test_poisson_arrivals_have_the_rate_and_exponential_gaps():
    cfg = FlowConfig(task="singulate", rate=3600.0, duration=4000.0)
    gaps = np.diff([a.t for a in arrivals(cfg, 3)])
    assert abs(np.mean(gaps) - 1.0) < 0.05  # 4000 draws: the mean within 5 % (≈ 3 standard errors)
    assert abs(np.std(gaps) - 1.0) < 0.06  # an exponential's spread equals its mean
    assert arrivals(cfg, 3) == arrivals(cfg, 3)
    assert arrivals(cfg, 3) != arrivals(cfg, 4)


def test_sizes_follow_their_weights_and_routes_their_rule():
    cfg = FlowConfig(task="sort", sizes=MIX, weights=(0.5, 0.3, 0.2), duration=3000.0, exits=((2.0, 0.0), (1.0, 0.6)))
    stream = arrivals(cfg, 0)
    share = np.mean([a.size == MIX[0] for a in stream])
    assert abs(share - 0.5) < 0.05
    assert [a.exit for a in stream[:4]] == [0, 1, 0, 1]  # round robin
    by_size = arrivals(FlowConfig(**{**cfg.__dict__, "route": "size"}), 0)
    assert all(a.exit == (1 if a.size == MIX[2] else 0) for a in by_size)  # sizes split by footprint, in order


# -- geometry -------------------------------------------------------------------------------------
def test_polygon_distance_matches_analytic_cases():
    square = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
    a = footprints_at(square, np.array([0.0, 0.0, 0.0]))
    b = footprints_at(square, np.array([2.0, 0.0, 0.0]))
    np.testing.assert_allclose(distance(a, b), [1.0])
    diamond = footprints_at(square, np.array([2.0, 0.0, math.pi / 4]))  # a vertex points at the square
    np.testing.assert_allclose(distance(a, diamond), [1.5 - math.sqrt(0.5)])
    corner = footprints_at(square, np.array([2.0, 2.0, 0.0]))  # corner to corner
    np.testing.assert_allclose(distance(a, corner), [math.sqrt(2.0)])
    touching = footprints_at(square, np.array([0.9, 0.3, 0.2]))
    assert overlapping(a, touching)[0] and distance(a, touching)[0] == 0.0


def _edge_points(poly: np.ndarray, n: int = 400) -> np.ndarray:
    t = np.linspace(0, 1, n)[:, None]
    return np.vstack([poly[i] + t * (poly[(i + 1) % len(poly)] - poly[i]) for i in range(len(poly))])


def test_polygon_distance_agrees_with_dense_sampling():
    rng = np.random.default_rng(0)
    box = np.array([[-0.3, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.3, 0.2]])
    for _ in range(20):
        pa, pb = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
        a, b = footprints_at(box, pa), footprints_at(box, pb)
        ea, eb = _edge_points(a[0]), _edge_points(b[0])
        sampled = np.min(np.linalg.norm(ea[:, None] - eb[None], axis=-1))
        exact = distance(a, b)[0]
        if not overlapping(a, b)[0]:
            assert exact <= sampled + 1e-12 and sampled - exact < 2e-3


def test_least_distance_is_the_least_pairwise_distance_of_outlines_of_any_size():
    rng = np.random.default_rng(1)
    box = np.array([[-0.3, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.3, 0.2]])
    triangle = np.array([[0.0, -0.25], [0.2, 0.15], [-0.2, 0.15]])
    hexagon = 0.2 * np.column_stack([np.cos(np.arange(6) * np.pi / 3), np.sin(np.arange(6) * np.pi / 3)])
    for _ in range(10):
        shapes = [box, triangle, hexagon, box]
        outlines = [footprints_at(s, rng.uniform(-1.5, 1.5, 3))[0] for s in shapes]
        pairwise = min(distance(outlines[i][None], outlines[j][None])[0] for i in range(4) for j in range(i + 1, 4))
        assert least_distance(outlines) == pairwise
    assert least_distance(outlines[:1]) == math.inf
    apart = [footprints_at(box, np.array([x, 0.0, 0.0]))[0] for x in (0.0, 1.0, 3.0)]
    assert least_distance(apart) == pytest.approx(0.4)  # 1.0 between centres less two half-lengths of 0.3


# -- speed profiles and the planner ---------------------------------------------------------------
def test_speed_profile_is_the_analytic_ramp_within_its_limits():
    s = np.linspace(0.0, 2.0, 2001)
    limit = np.full_like(s, 1.0)
    limit[1500:] = 0.3  # slow down for the last half metre
    v = speed_profile(s, limit.copy(), 0.0, 2.0)
    np.testing.assert_allclose(v[:200], np.sqrt(4.0 * s[:200]), atol=1e-12)  # v = sqrt(2 a s) from rest
    assert np.all(v <= limit + 1e-12)
    assert np.all(np.abs(np.diff(v**2)) <= 2 * 2.0 * np.diff(s) + 1e-12)  # |dv/dt| ≤ a


def _planned(cfg: FlowConfig, n: int):
    stream = arrivals(cfg, 1)[:n]
    section = Section.of(cfg, np.array([2.0, 0.6]))
    limits = Limits(cfg.speed, cfg.gap, cfg.clearance, 0.05, cfg.task == "singulate", planning_accel(0.5))
    planner = Planner(section, limits)
    scenario = load_scenario("singulate")
    for a, shape in zip(stream, parcel_shapes(scenario, stream), strict=True):
        planner.admit(a.id, planner.entry_motion(a.lateral, a.heading, shape), shape, a.exit, math.ceil(a.t / 0.05))
    return planner


@pytest.mark.parametrize("task", ["singulate", "sort"])
def test_plans_keep_every_footprint_clear_of_every_other(task):
    extra = {"exits": ((2.0, 0.0), (1.0, 0.6), (1.0, -0.6))} if task == "sort" else {}
    cfg = FlowConfig(task=task, rate=3600.0, sizes=MIX, **extra)
    planner = _planned(cfg, 25)
    plans = list(planner.plans.values())
    assert len(plans) == 25
    least = math.inf
    for i, a in enumerate(plans):
        for b in plans[:i]:
            k0, k1 = max(a.start, b.start), min(a.gone, b.gone)
            if k1 > k0:
                least = min(least, float(np.min(distance(a.outlines_between(k0, k1), b.outlines_between(k0, k1)))))
    assert least >= cfg.clearance


def test_singulation_paces_each_exit_from_its_predecessor():
    cfg = FlowConfig(task="singulate", rate=3600.0, sizes=MIX)
    plans = sorted(_planned(cfg, 25).plans.values(), key=lambda p: p.id)
    for prev, nxt in itertools.pairwise(plans):
        least = (cfg.gap + 0.5 * (prev.length + nxt.length)) / cfg.speed
        assert nxt.t_exit - prev.t_exit >= least - 1e-9
        if nxt.paced:
            assert nxt.t_exit - prev.t_exit == pytest.approx(least, abs=1e-6)  # the bisection's resolution
    assert sum(p.paced for p in plans) >= 5  # a busy stream: many parcels wait for their slot


# -- whole runs -----------------------------------------------------------------------------------
def test_singulation_delivers_every_parcel_at_the_gap_without_collisions(singulated):
    m, records = singulated.metrics, singulated.flow.records
    assert singulated.outcome.ok
    assert m["delivered"] == m["arrived"] == len(records) > 5
    assert m["collisions"] == 0 and m["min_clearance"] >= 0.05
    gaps = [r.gap_to_previous for r in records if not math.isnan(r.gap_to_previous)]
    assert min(gaps) >= 0.2 - 1e-6  # never below the target ...
    paced = [r.gap_to_previous for r in records if r.paced]
    assert paced and np.allclose(paced, 0.2, atol=1e-6)  # ... and exactly it when paced
    assert m["gap_error_rms"] < 1e-6 and m["double_feeds"] == 0
    assert m["exit_heading_error_max_deg"] < 1e-6
    assert all(r.exit == 0 and r.exit_x == pytest.approx(2.0) for r in records)


def test_flow_trace_has_a_row_per_step_and_parcel_on_the_surface(singulated):
    trace, records = singulated.trace, singulated.flow.records
    columns = trace.to_dict()
    assert len(columns["t"]) == int(trace.active.sum())
    for r in records[:3]:
        rows = columns["parcel"] == r.id
        t = columns["t"][rows]
        assert t[0] == pytest.approx(r.entry_t) and t[-1] <= r.exit_t
        assert np.allclose(np.diff(t), 0.05)


def test_flow_files_are_written_and_read_back(tmp_path):
    out = tmp_path / "run"
    assert (
        main(["run", "singulate", "--plant", "kinematic", "--set", "flow.duration=8", "--out", str(out), "--quiet"])
        == 0
    )
    rows = list(csv.DictReader((out / "flow.csv").open()))
    assert tuple(rows[0]) == FLOW_COLUMNS
    assert all(r["status"] == "delivered" for r in rows)
    rec = read_recording(out / "run.rrd")
    for entity in ("/world/parcels", "/world/plans", "/world/rollers/active", "/plots/flow/throughput", "/events"):
        assert entity in rec.entities, entity
    steps, on_surface = rec.scalars("/plots/flow/on_surface")
    trace = list(csv.DictReader((out / "trace.csv").open()))
    per_step = np.bincount([round(float(r["t"]) / 0.05) for r in trace], minlength=len(steps))
    np.testing.assert_array_equal(on_surface, per_step)
    assert rec.metrics["delivered"] == len(rows)


def test_sort_sends_every_parcel_to_its_exit():
    result = run_flow("sort", "flow.duration=15")
    m = result.metrics
    assert m["delivered"] == m["arrived"] and m["sort_accuracy"] == 1.0 and m["collisions"] == 0
    assert {r.exit for r in result.flow.records} == {0, 1, 2}
    for r in result.flow.records:
        assert abs(r.exit_heading_error_deg) < 1e-6


def test_a_heading_that_wraps_at_the_exit_is_measured_as_one_turn():
    # infeed south, an exit on the west edge: parcels leave heading ±π, where the contact plant's yaw wraps
    exits = "flow.exits=[[0.0, 2.0], [0.6, 1.0], [-0.6, 1.0]]"
    overrides = ["flow.duration=8", "flow.infeed='south'", exits, "conveyor.rows=40", "conveyor.cols=12"]
    result = twin.run(load_scenario("sort", overrides))  # parcel 5 leaves west: 134° off before the fix
    assert result.metrics["delivered"] == result.metrics["arrived"] > 0
    assert result.metrics["exit_heading_error_max_deg"] < 3.0


def test_seeded_flows_repeat_and_other_seeds_differ(singulated):
    again = run_flow("singulate", "flow.duration=20")
    np.testing.assert_array_equal(again.trace.x, singulated.trace.x)
    other = run_flow("singulate", "flow.duration=20", "seed=5")
    assert [r.arrival_t for r in other.flow.records] != [r.arrival_t for r in singulated.flow.records]


def test_a_strayed_parcel_is_replanned_and_the_flow_stays_clear():
    result = run_flow("singulate", "flow.duration=20", "plant.noise_variance=1e-6", "flow.replan=0.002")
    m = result.metrics
    assert m["replans"] > 50  # the noise keeps pushing parcels off their plans by more than 2 mm
    assert m["collisions"] == 0 and m["delivered"] == m["arrived"]
    assert m["gap_min"] >= 0.2 - 0.01


def test_kinematic_plant_reports_overlapping_footprints_as_contacts():
    result = run_flow("singulate", "flow.duration=3", "flow.pool=3")
    plant = twin.plant.kinematic.KinematicPlant.from_setup(result.setup)
    shape = result.setup.flow.shapes[0]
    plant.place(0, shape, np.array([0.0, 0.0, 0.0]), np.zeros(3), np.zeros(2))
    plant.place(1, shape, np.array([0.2, 0.05, 0.3]), np.zeros(3), np.zeros(2))
    plant.place(2, shape, np.array([1.0, 0.0, 0.0]), np.zeros(3), np.zeros(2))
    assert plant.parcel_contacts(np.array([0, 1, 2])) == {(0, 1)}


def test_a_run_without_arrivals_or_that_falls_behind_says_so():
    empty = run_flow("singulate", "flow.rate=1", "flow.duration=5")
    assert empty.metrics["arrived"] == 0 and any("no parcel arrives" in w for w in empty.metrics["warnings"])
    behind = run_flow("singulate", "flow.rate=40000", "flow.duration=3", "flow.drain=2")
    m = behind.metrics
    assert m["left_on_surface"] + m["left_waiting"] + m["delivered"] + m["rejected"] == m["arrived"]
    assert m["left_waiting"] > 0 and any("did not keep up" in w for w in m["warnings"])


def test_too_few_parcel_slots_stop_the_run_and_say_which_key(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["run", "singulate", "--plant", "kinematic", "--set", "flow.pool=1", "--out", str(out), "--quiet"])
    assert code == 1
    assert "flow.pool" in capsys.readouterr().err
    assert (out / "flow.csv").is_file()  # the outputs up to there are kept


# -- the contact plant's parcel slots ---------------------------------------------------------------
@pytest.fixture(scope="module")
def contact_slots():
    import twin.setup
    from twin.plant.contact import ContactPlant

    setup = twin.setup.prepare(load_scenario("singulate", ["flow.duration=3", "flow.pool=3"]))
    return setup, ContactPlant(setup)


def test_a_placed_slot_takes_the_parcels_size_mass_and_friction(contact_slots):
    import mujoco

    from twin.conveyor.parcels import box_shape
    from twin.scenario.schema import ParcelConfig

    _, plant = contact_slots
    shape = box_shape(ParcelConfig(size=(0.33, 0.19, 0.12), mass=2.0, friction=0.6))
    twist = np.array([0.2, 0.0, 0.0])
    plant.place(0, shape, np.array([0.0, 0.0, 0.3]), twist, np.zeros(2))
    for _ in range(20):  # carried along at 0.2 m/s (a parcel at rest falls asleep and its contacts with it)
        plant.step(np.array([twist, np.zeros(3), np.zeros(3)]))
    m, d = plant.model, plant.data
    body = plant.parcels.body[0]
    assert d.xpos[body][2] == pytest.approx(2 * 0.025 + 0.06, abs=2e-3)  # resting on the rollers' tops
    normal = 0.0
    force = np.zeros(6)
    for i in range(d.ncon):
        if plant.parcels.geom[0] in d.contact.geom[i]:
            mujoco.mj_contactForce(m, d, i, force)
            normal += force[0]
    assert normal == pytest.approx(2.0 * 9.81, rel=0.03)  # its weight: the mass was set
    geom = plant.parcels.geom[0]
    pairs = plant.slots.pairs_of(geom)
    others = np.where(m.pair_geom1[pairs] == geom, m.pair_geom2[pairs], m.pair_geom1[pairs])
    rollers = pairs[[m.geom(int(o)).name.startswith("p") and "parcel" not in m.geom(int(o)).name for o in others]]
    assert len(rollers) == plant.bank.size
    assert np.allclose(m.pair_friction[rollers, 0], 0.6)  # min(roller 1.0, parcel 0.6)
    pose = plant.observe()[0]
    assert pose[0] == pytest.approx(0.2 * 20 * 0.05 * np.cos(0.3), abs=5e-3) and abs(pose[2] - 0.3) < 2e-3


def test_contact_slots_that_touch_are_reported(contact_slots):
    import mujoco

    from twin.conveyor.parcels import box_shape
    from twin.scenario.schema import ParcelConfig

    setup, plant = contact_slots
    shape = box_shape(ParcelConfig(size=(0.3, 0.2, 0.15), mass=2.0, friction=0.6))
    plant.place(1, shape, np.array([1.0, 0.0, 0.0]), np.zeros(3), np.zeros(2))
    plant.place(2, shape, np.array([1.299, 0.0, 0.0]), np.zeros(3), np.zeros(2))  # 1 mm into the other
    mujoco.mj_forward(plant.model, plant.data)
    assert (1, 2) in plant.parcel_contacts(np.array([0, 1, 2]))
    plant.park(2, setup.flow.parked_pose(2))
    mujoco.mj_forward(plant.model, plant.data)
    assert plant.parcel_contacts(np.array([0, 1, 2])) == set()


def test_contact_singulation_delivers_at_the_gap():
    result = twin.run(load_scenario("singulate", ["flow.duration=8"]))
    m = result.metrics
    assert result.outcome.ok, result.outcome
    assert m["delivered"] == m["arrived"] >= 3 and m["collisions"] == 0
    assert m["gap_error_rms"] < 0.15 * 0.2
    assert m["exit_heading_error_max_deg"] < 3.0
    assert m["roller_bodies"] > 0 and m["tilt_max_deg"] < 5.0
