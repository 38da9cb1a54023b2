"""A flow ordered to another arrival rate while it runs (`FlowTask.set_rate`, `twin serve`'s Conveyor.FlowRate).

The parcels still to come have their gaps scaled by old over new rate, which keeps a Poisson stream
Poisson and a periodic one periodic at the new rate; a lower rate cancels those pushed past the stream's
end, a higher one draws new parcels after the stream's own, up to its end.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from flows import flow_episode

import twin
from twin.plant import make_plant
from twin.tasks.flow import FlowTask


def flow_task(*overrides: str) -> FlowTask:
    scenario = twin.load_scenario("singulate", ["plant.kind='kinematic'", *overrides])
    setup = twin.prepare(scenario)
    return FlowTask(setup, make_plant(setup))


def times_after(task: FlowTask, t: float) -> np.ndarray:
    return np.array([a.t for a in task.pending if a.t > t])


def test_a_periodic_stream_takes_the_new_period_from_the_order_on():
    task = flow_task("flow.arrival='periodic'", "flow.rate=1800", "flow.duration=60")  # a parcel every 2 s
    k = 100  # t = 5 s (controller.ts = 0.05)
    t = k * task.ts
    before = times_after(task, t)
    task.set_rate(3600.0, k)  # every 1 s
    after = times_after(task, t)
    assert after[0] == pytest.approx(t + (before[0] - t) / 2.0)
    assert np.diff(after) == pytest.approx(np.full(len(after) - 1, 1.0))
    assert after[-1] <= task.last_arrival + 1e-9 and task.last_arrival - after[-1] < 1.0
    assert task.rate == 3600.0 and task.rate_orders == [(t, 3600.0)]


@pytest.mark.parametrize("orders", [(4800.0,), (300.0, 4800.0), (4800.0, 300.0, 2400.0, 4800.0)])
def test_a_poisson_stream_ordered_higher_arrives_at_the_new_rate(orders):
    """Counts over many seeds: arrivals after the orders = last rate × remaining time (to 4 standard errors)."""
    counts, expected = [], []
    for seed in range(12):
        task = flow_task("flow.rate=1200", "flow.duration=300", f"seed={seed}")
        k = 600  # t = 30 s
        t = k * task.ts
        for rate in orders:
            task.set_rate(rate, k)
        counts.append(len(times_after(task, t)))
        expected.append(4800.0 / 3600.0 * (task.last_arrival - t))
    total, mean = sum(counts), sum(expected)
    assert abs(total - mean) < 4.0 * math.sqrt(mean), (total, mean)
    ids = [a.id for a in task.pending]
    assert ids == sorted(ids) and ids[-1] == len(task.flow.arrivals) - 1 == len(task.log.records) - 1


def test_a_lower_rate_cancels_the_parcels_pushed_past_the_end_and_metrics_leave_them_out():
    task = flow_task("flow.arrival='periodic'", "flow.rate=3600", "flow.duration=20")  # 20 parcels, 0 … 19 s
    task.set_rate(1800.0, 0)  # every 2 s from t = 0: those after 19 s cannot come
    kept = [a.t for a in task.pending]
    assert kept == pytest.approx([2.0 * i for i in range(10)])
    statuses = [r.status for r in task.log.records]
    assert statuses.count("cancelled") == 10 and len(task.flow.arrivals) == 20
    metrics = task.metrics()
    assert metrics["cancelled"] == 10 and metrics["arrived"] == 10
    assert metrics["arrival_pph"] == pytest.approx(3600.0 * 10 / 20.0)
    assert metrics["rate_orders"] == [{"t": 0.0, "rate_pph": 1800.0}]


def test_the_same_orders_bring_the_same_parcels():
    def stream() -> list:
        task = flow_task("flow.duration=60", "seed=4")
        task.set_rate(3600.0, 200)
        task.set_rate(6000.0, 400)
        return [(a.id, a.t, a.size, a.mass, a.exit) for a in task.pending]

    first = stream()
    assert first == stream() and len(first) > 0


def test_orders_the_flow_cannot_take_are_refused_naming_the_limit():
    task = flow_task("flow.duration=20")
    assert "flow.rate = -1" in task.why_not_rate(-1.0)
    assert "flow.rate" in task.why_not_rate(2e5) and "100000" in task.why_not_rate(2e5)
    too_many = task.why_not_rate(90_000.0)
    assert too_many is not None and f"holds {task.slots}" in too_many and "flow.pool" in too_many
    assert task.why_not_rate(100.0) is None and task.why_not_rate(task.rate) is None


def test_a_flood_of_orders_cannot_grow_the_run_past_its_parcel_limit():
    """Alternating orders cancel and draw parcels again and again; the records stop growing at MAX_ARRIVALS."""
    from twin.flow.setup import MAX_ARRIVALS

    task = flow_task("flow.duration=600", "flow.pool=200")
    refused = None
    for i in range(2000):
        rate = 6000.0 if i % 2 else 600.0
        refused = task.why_not_rate(rate)
        if refused is not None:
            break
        task.set_rate(rate, 0)
    assert refused is not None and f"at most {MAX_ARRIVALS} parcels" in refused
    assert len(task.log.records) <= MAX_ARRIVALS


def test_a_run_ordered_higher_delivers_the_new_parcels():
    """Through the episode core, as twin serve runs it: the order at 5 s, every parcel delivered, 0 collisions."""
    setup, task, episode, policy = flow_episode(
        "singulate", ["plant.kind='kinematic'", "flow.duration=20", "flow.pool=12"]
    )
    own = len(setup.flow.arrivals)
    while not episode.done:
        obs = episode.observe()
        if episode.k == 100:
            assert task.why_not_rate(4800.0) is None
            task.set_rate(4800.0, episode.k)
        episode.advance(policy(obs))
    metrics = episode.result(wall=1.0).metrics
    assert len(setup.flow.arrivals) > own  # the order drew new parcels
    assert metrics["status"] == "ok" and metrics["collisions"] == 0
    assert metrics["delivered"] == metrics["arrived"] == len(setup.flow.arrivals) - metrics["cancelled"]


def test_orders_per_run_are_bounded():
    from twin.tasks.flow import MAX_RATE_ORDERS

    task = flow_task("flow.duration=20")
    for _ in range(MAX_RATE_ORDERS):
        assert task.why_not_rate(task.rate) is None
        task.set_rate(task.rate, 0)
    refused = task.why_not_rate(100.0)
    assert refused is not None and f"at most {MAX_RATE_ORDERS} per run" in refused
