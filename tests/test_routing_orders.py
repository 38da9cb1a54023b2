"""Routing orders (`FlowTask.why_not_route`, `route`; twin serve's Parcels.<id>.TargetExit) for planned parcels.

A parcel on the surface sent to another exit gets a new path from where it is, clear of the plans of the
parcels before it, and the later ones give way; so a sort whose every parcel is re-routed on the way still
delivers each to its new exit with no collision.
"""

from __future__ import annotations

import pytest
from flows import flow_episode


def sort_run(plant: str, reroute_every: int = 20):
    """A 20 s sort with every parcel, once on the surface a while, ordered to the next exit; (metrics, task, orders)."""
    setup, task, episode, policy = flow_episode("sort", [f"plant.kind='{plant}'", "flow.duration=20"])
    orders: dict[int, int | None] = {}
    while not episode.done:
        obs = episode.observe()
        if episode.k % reroute_every == 0:
            for _, pid in task.on_surface():
                if pid not in orders:
                    new = (task.log.records[pid].target_exit + 1) % len(setup.flow.section.exits)
                    ok = task.why_not_route(pid, new) is None
                    if ok:
                        task.route(pid, new)
                    orders[pid] = new if ok else None
        episode.advance(policy(obs))
    return episode.result(wall=1.0).metrics, task, orders


@pytest.mark.parametrize("plant", ["kinematic", "surface"])
def test_a_sort_rerouted_on_the_way_delivers_every_parcel_to_its_new_exit(plant):
    metrics, task, orders = sort_run(plant)
    taken = {pid: exit_ for pid, exit_ in orders.items() if exit_ is not None}
    assert len(taken) >= 0.8 * len(orders) and len(orders) == metrics["arrived"] > 5
    assert metrics["status"] == "ok" and metrics["collisions"] == 0 and metrics["lost"] == 0
    assert metrics["delivered"] == metrics["arrived"] and metrics["sort_accuracy"] == 1.0
    records = task.log.records
    assert all(records[pid].exit == exit_ == records[pid].target_exit for pid, exit_ in taken.items())


def test_asking_changes_nothing_until_the_order_is_given():
    _, task, episode, policy = flow_episode("sort", ["plant.kind='kinematic'", "flow.duration=10"])
    while not task.on_surface():
        episode.advance(policy(episode.observe()))
    for _ in range(5):
        episode.advance(policy(episode.observe()))
    episode.observe()
    pid = task.on_surface()[0][1]
    before = dict(task.planner.plans)
    new = (before[pid].exit + 1) % 3
    assert task.why_not_route(pid, new) is None
    assert task.planner.plans == before and task.log.records[pid].target_exit == before[pid].exit
    task.route(pid, new)
    plan = task.planner.plans[pid]
    assert plan.exit == new and plan is not before[pid] and task.log.records[pid].target_exit == new
    assert plan.start == episode.k  # from where the parcel is now


def test_orders_that_cannot_apply_are_refused_saying_why():
    _, task, _ = sort_run("kinematic", reroute_every=10_000)
    assert task.why_not_route(0, 9) == "exit 9: allowed: 0 to 2"
    assert task.log.records[0].status == "delivered"
    why = task.why_not_route(0, 1)
    assert why is not None and why.startswith("parcel 0 is delivered")


def test_a_parcel_waiting_upstream_rerouted_enters_in_its_new_exits_lane():
    """With footprint entry each exit has a lane across the infeed: a rerouted waiting parcel enters in the new one."""
    setup, task, episode, policy = flow_episode(
        "sort", ["plant.kind='kinematic'", "flow.duration=20", "flow.entry='footprint'"]
    )
    moved: dict[int, int] = {}
    while not episode.done:
        obs = episode.observe()
        for pid in list(task.waiting):
            if pid not in moved:
                new = (task.planner.plans[pid].exit + 1) % 3
                if task.why_not_route(pid, new) is None:
                    task.route(pid, new)
                    moved[pid] = new
                    entry = task.planner.entries[pid]
                    assert entry.pose[1] == pytest.approx(task._entry(setup.flow.arrivals[pid], new).pose[1])
                    assert task.planner.plans[pid].exit == new
        episode.advance(policy(obs))
    metrics = episode.result(wall=1.0).metrics
    assert moved and metrics["collisions"] == 0 and metrics["delivered"] == metrics["arrived"]
    assert all(task.log.records[pid].exit == exit_ for pid, exit_ in moved.items())
