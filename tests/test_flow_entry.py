"""flow.entry = "footprint": parcels admitted by their footprints, side by side, a sort's in its exit's lane."""

from __future__ import annotations

import itertools

import pytest

import twin
from twin.errors import ScenarioError
from twin.scenario import load_scenario
from twin.setup import prepare

SORT = {"plant.kind": "kinematic", "flow.rate": 6000, "flow.duration": 12, "flow.drain": 10}


def _entries(entry: str) -> tuple[list, dict]:
    result = twin.run(load_scenario("sort", {**SORT, "flow.entry": entry}))
    entered = sorted((r for r in result.flow.records if r.entry_t == r.entry_t), key=lambda r: r.entry_t)
    return entered, result.metrics


def test_the_lanes_of_a_sort_lie_across_the_infeed_in_the_order_of_their_exits():
    """sort's exits east (y = 0), north (0.6), south (−0.6): lanes middle, left, right; offsets kept, shrunk."""
    section = prepare(load_scenario("sort")).flow.section
    lanes = [section.lane_offset(e, 0.0, 0.5) for e in range(3)]
    span = section.entry.hi - section.entry.lo - 2 * section.entry.margin
    assert lanes[2] < lanes[0] < lanes[1]
    assert lanes[1] - lanes[0] == pytest.approx(span / 3) == lanes[0] - lanes[2]
    assert section.lane_offset(1, 0.25, 0.5) - lanes[1] == pytest.approx(0.25 * (span / 3) / 0.5)
    single = prepare(load_scenario("singulate")).flow.section
    assert single.lane_offset(0, 0.13, 0.4) == 0.13  # one outlet: one lane, the arrival's own offset


def test_footprint_entry_lets_parcels_enter_side_by_side_and_keeps_them_apart():
    queued, q_metrics = _entries("queue")
    side, f_metrics = _entries("footprint")
    least_gap = min(b.entry_t - a.entry_t for a, b in itertools.pairwise(side))
    queue_gap = min(b.entry_t - a.entry_t for a, b in itertools.pairwise(queued))
    assert queue_gap >= 0.5  # the circumcircle spacing at 0.6 m/s holds the queue apart in time
    assert least_gap < 0.1  # two parcels entered (almost) at once, side by side
    assert f_metrics["collisions"] == 0 and f_metrics["sort_accuracy"] == 1.0
    assert f_metrics["delivered"] > q_metrics["delivered"]
    lanes = {}
    for r in side:  # each exit's parcels entered in its own band across the infeed
        lanes.setdefault(r.exit, []).append(r.entry_y)
    assert max(lanes[2]) < min(lanes[0]) and max(lanes[0]) < min(lanes[1])


def test_an_unknown_entry_rule_is_refused_naming_the_key():
    with pytest.raises(ScenarioError, match=r"flow\.entry.*footprint"):
        load_scenario("sort", {"flow.entry": "side_by_side"})


def test_one_lane_still_queues():
    """singulate has one outlet, so one lane: footprint entry admits its parcels exactly as the queue does."""
    flow = {"plant.kind": "kinematic", "flow.rate": 4000, "flow.duration": 10}
    queue = twin.run(load_scenario("singulate", flow)).flow
    lane = twin.run(load_scenario("singulate", {**flow, "flow.entry": "footprint"})).flow
    assert [r.row() for r in lane.records] == [r.row() for r in queue.records]
