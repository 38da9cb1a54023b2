"""The built-in scenarios give the metrics recorded before the 2026-12 redesign (a refactor keeps results).

The values in tests/data/baseline_metrics.json were written by scripts/baseline_metrics.py on the
code before the redesign; every non-timing metric must come out the same. A relative 1e-9 allows
for another CPU's floating-point paths, nothing more: any change of behaviour is far larger.
"""

import json
from pathlib import Path

import pytest

from twin import load_scenario, run

BASELINE = json.loads((Path(__file__).parent / "data" / "baseline_metrics.json").read_text())


# means of cell counts decided by a footprint test: a parcel entering aligned with the grid puts cell centres
# exactly on its margin, where another CPU's last bit of a pose flips one cell in one step (1 in ~50 000)
CELL_COUNTS = {"rollers_active_mean": 1e-4}


def _close(got, want, rel: float = 1e-9) -> bool:
    if isinstance(want, dict):
        return isinstance(got, dict) and got.keys() >= want.keys() and all(_close(got[k], want[k]) for k in want)
    if isinstance(want, list):
        return isinstance(got, list) and len(got) == len(want) and all(map(_close, got, want))
    if isinstance(want, float):
        return got == pytest.approx(want, rel=rel, abs=1e-12)
    return got == want


def _drift(metrics: dict, want: dict) -> dict:
    """The recorded metrics that came out otherwise: name -> (recorded, now)."""
    return {k: (v, metrics.get(k)) for k, v in want.items() if not _close(metrics.get(k), v, CELL_COUNTS.get(k, 1e-9))}


@pytest.mark.parametrize("name", list(BASELINE))
def test_builtin_scenarios_keep_their_metrics(name):
    case = BASELINE[name]
    metrics = run(load_scenario(case["source"], case["overrides"])).metrics
    drift = _drift(metrics, case["metrics"])
    assert not drift, drift


FLOWS = json.loads((Path(__file__).parent / "data" / "baseline_flows.json").read_text())


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=[pytest.mark.slow] if n.endswith("contact") else []) for n in FLOWS]
)
def test_builtin_flows_keep_their_metrics_and_records(name):
    """singulate and sort on both plants: every non-timing metric and every flow.csv cell as recorded."""
    from twin.outputs.flow_log import FLOW_COLUMNS

    case = FLOWS[name]
    result = run(load_scenario(case["source"], case["overrides"]))
    drift = _drift(result.metrics, case["metrics"])
    assert not drift, drift
    rows = [dict(zip(FLOW_COLUMNS, r.row(), strict=True)) for r in result.flow.records]
    assert len(rows) == len(case["flow"])
    for got, want in zip(rows, case["flow"], strict=True):
        changed = {k: (want[k], v) for k, v in got.items() if not _same_cell(v, want[k])}
        assert not changed, (got["id"], changed)


def _number(cell):
    """A flow.csv cell as a float when it holds a number (its row writes floats as text, with repr), else None."""
    if isinstance(cell, bool):
        return None
    try:
        return float(cell)
    except (TypeError, ValueError):
        return None


def _same_cell(got, want) -> bool:
    """flow.csv cells agree: numbers at rel 1e-9 (abs 1e-12: a zero comes out as 1e-53 on another CPU), text exactly."""
    g, w = _number(got), _number(want)
    if g is None or w is None:
        return got == want
    return g == pytest.approx(w, rel=1e-9, abs=1e-12, nan_ok=True)
