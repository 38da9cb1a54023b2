"""The roller pool: bookkeeping, equivalence with the full grid, cell state, faults, cached builds, big grids."""

import numpy as np
import pytest

from twin import load_scenario, prepare, run
from twin.conveyor.mjcf import compiled_model
from twin.conveyor.pool import PoolExhausted, RollerPool
from twin.plant.contact import ContactPlant


def test_the_pool_keeps_slots_in_place_and_reuses_freed_ones():
    pool = RollerPool(4, 100)
    first = pool.place(np.array([10, 11, 12]))
    assert first.arrived.tolist() == [0, 1, 2] and first.arrived_cells.tolist() == [10, 11, 12]
    second = pool.place(np.array([11, 12, 13, 14]))  # 10 leaves, 13 and 14 arrive; 11 and 12 stay put
    assert second.released.tolist() == [0] and second.released_cells.tolist() == [10]
    assert sorted(zip(second.arrived_cells.tolist(), second.arrived.tolist(), strict=True)) == [(13, 0), (14, 3)]
    assert pool.slots(np.array([11, 12])).tolist() == [1, 2]
    assert pool.occupied.tolist() == [11, 12, 13, 14]
    with pytest.raises(PoolExhausted, match="5 cells need a roller, the pool holds 4"):
        pool.place(np.arange(5))
    with pytest.raises(PoolExhausted, match=r"cells \[99\] have no roller"):
        pool.slots(np.array([99]))


def _trajectory_gap(a, b) -> float:
    return float(np.max(np.hypot(*(a.trace.x[..., :2] - b.trace.x[..., :2]).transpose(2, 0, 1))))


@pytest.mark.parametrize("source", ["conveyor", "two_parcels"])
def test_the_pool_moves_parcels_as_the_full_grid_does(source):
    full = run(load_scenario(source, {"conveyor.rollers": "all"}))
    pool = run(load_scenario(source, {"conveyor.rollers": "pool"}))
    assert full.metrics["status"] == pool.metrics["status"] == "ok"
    assert _trajectory_gap(full, pool) <= 1e-3  # measured: 0.0000 mm on both
    for key in ("slip_rms", "slip_max", "roller_speed_error_rms", "steer_error_rms"):
        assert pool.metrics[key] == pytest.approx(full.metrics[key], rel=0.05), key
    assert pool.metrics["roller_bodies_used_max"] < pool.metrics["roller_bodies"] < full.metrics["roller_bodies"]


@pytest.mark.parametrize("sleep", [True, False])
def test_cells_keep_their_state_and_faults_across_the_pool(sleep):
    """Cell states and faults travel with the cells: the pool agrees with the full grid to the last digits.

    With dead, seized and stuck rollers and a noisy sensor, with island sleeping on and off.
    """
    faults = {
        "reference.points": 200,
        "faults.dead_rollers": 0.1,
        "faults.dead_mode": "stuck",
        "faults.stuck_steering": [[10, 11, 0.5], [9, 10, -0.3]],
        "faults.pose_noise": [0.002, 0.002, 0.01],
        "conveyor.sleep": sleep,
    }
    full = run(load_scenario("conveyor", {**faults, "conveyor.rollers": "all"}))
    pool = run(load_scenario("conveyor", {**faults, "conveyor.rollers": "pool"}))
    assert _trajectory_gap(full, pool) <= 1e-9


def test_a_pooled_roller_takes_its_cells_state_and_faults():
    setup = prepare(load_scenario("conveyor", {"faults.dead_rollers": [[10, 10]], "faults.dead_mode": "stuck"}))
    plant = ContactPlant(setup)
    bank, m, d = plant.bank, plant.model, plant.data
    cell = 10 * 20 + 10
    here = plant.observe()
    bank.place(d, np.array([cell, cell + 1]), 0.0, here)
    dead, healthy = bank.bodies(np.array([cell, cell + 1]))
    j = bank.joints
    assert m.actuator_biasprm[j.spin_actuator[dead], 2] == 0.0 < -m.actuator_biasprm[j.spin_actuator[healthy], 2]
    assert m.dof_damping[j.spin_dof[dead]] == 1e3 and m.dof_damping[j.spin_dof[healthy]] == pytest.approx(1e-4)
    np.testing.assert_allclose(m.body_pos[j.body[dead], :2], setup.layout.centers[cell])
    d.qpos[j.steer_qpos[healthy]] = 0.7  # the cell's roller turned to 0.7 rad …
    bank.place(d, np.array([cell]), 0.1, here)  # … leaves the pool …
    assert bank.cell_angles(d)[cell + 1] == 0.7 and m.body_pos[j.body[healthy], 2] < 0  # … parked
    bank.place(d, np.array([cell, cell + 1]), 0.2, here)  # … and a roller back there holds 0.7 rad again
    back = bank.bodies(np.array([cell + 1]))[0]
    assert d.qpos[j.steer_qpos[back]] == 0.7 and d.ctrl[j.steer_ctrl[back]] == 0.7


def test_a_pool_too_small_stops_the_run_with_a_clear_status():
    m = run(load_scenario("conveyor", {"conveyor.pool_size": 5, "reference.points": 20})).metrics
    assert m["status"] == "plant_fault" and m["steps"] == 0
    assert m["status_detail"].startswith("roller pool exhausted:") and "conveyor.pool_size" in m["status_detail"]


def test_compiled_models_are_cached_and_copied():
    from twin.conveyor import mjcf

    setup = prepare(load_scenario("conveyor"))
    a = compiled_model(setup, pool=40)
    entries = len(mjcf._COMPILED)
    b = compiled_model(setup, pool=40)
    assert len(mjcf._COMPILED) == entries  # the second build came from the cache …
    a.body_pos[1] = (9.0, 9.0, 9.0)
    assert not np.allclose(b.body_pos[1], 9.0)  # … as a copy of its own
    assert compiled_model(setup, pool=41).nbody == a.nbody + 2  # another pool size is another model


def test_the_pool_costs_the_same_on_a_400_by_100_floor():
    short = {"reference.points": 60, "reference.laps": 0.15}  # 3 s of the default path, at its speed
    s = load_scenario("conveyor", {"conveyor.rows": 100, "conveyor.cols": 400, **short})
    small = ContactPlant(prepare(load_scenario("conveyor", short)))
    big = ContactPlant(prepare(s))
    assert big.model.nbody == small.model.nbody and big.bank.size == small.bank.size  # set by the parcel, not the grid
    m = run(s).metrics
    assert m["status"] == "ok" and m["rollers"] == 40_000 and m["roller_bodies"] == small.bank.size


def test_a_parcel_outrunning_its_rollers_stops_the_run(monkeypatch):
    """With no guard band the pool covers only what touches the parcel now: moving on reaches bare cells."""
    import twin.plant.roller_bank

    monkeypatch.setattr(twin.plant.roller_bank, "motion_guard", lambda setup: 0.0)
    plant = ContactPlant(prepare(load_scenario("conveyor")), np.array([[0.0, 0.0, 0.0]]))
    for _ in range(40):
        plant.expect([plant.observe()[0][None]])
        plant.step(np.array([[0.5, 0.0, 0.0]]))
        if not plant.outcome.ok:
            break
    assert plant.outcome.status == "plant_fault"
    assert "without a roller" in plant.outcome.detail
