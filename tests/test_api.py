"""The Python API: the API page's first example runs as written, the API list, overrides, warnings."""

import json
import re
import warnings
from pathlib import Path

import pytest

import twin
from twin.cli import main

API_PAGE = (Path(__file__).parent.parent / "docs" / "reference" / "api.md").read_text()


def test_the_api_page_example_runs_as_written(tmp_path, monkeypatch, capsys):
    block = re.search(r"# Python API.*?```python\n(.*?)```", API_PAGE, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "docs/reference/api.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("ok ") and float(out[0].split()[1]) < 0.05
    assert out[1].startswith("controller.horizon = -3: out of range; allowed: integer with 1 ≤ value ≤ ")
    files = sorted(p.name for p in (tmp_path / "runs" / "api-example").iterdir())
    assert files == ["metrics.json", "run.rrd", "scenario.json", "trace.csv"]


def test_public_names():
    for name in twin.__all__:
        assert hasattr(twin, name), name
    assert {"load_scenario", "run", "save", "ScenarioError", "prepare", "Result"} <= set(twin.__all__)


def test_overrides_as_python_values_or_set_strings_are_the_same_scenario():
    as_values = twin.load_scenario("conveyor", {"reference.size": [1.0, 0.6], "plant.kind": "kinematic"})
    as_strings = twin.load_scenario("conveyor", ["reference.size=[1.0,0.6]", "plant.kind=kinematic"])
    assert as_values == as_strings and as_values.reference.size == (1.0, 0.6)
    assert twin.load_scenario("conveyor", {"name": "true"}).name == "true"  # a Python string stays a string


def test_the_default_scenario_is_the_clis():
    from twin.scenario import DEFAULT_SCENARIO

    assert twin.load_scenario() == twin.load_scenario(DEFAULT_SCENARIO) and DEFAULT_SCENARIO == "conveyor"


def test_warnings_reach_the_caller_and_the_metrics():
    scenario = twin.load_scenario("paper", {"controller.v_max": 1.5, "reference.points": 40})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = twin.run(scenario)
    messages = [str(w.message) for w in caught if issubclass(w.category, twin.TwinWarning)]
    assert messages and messages == result.metrics["warnings"]


def test_the_trace_dict_is_the_csv(tmp_path):
    import csv

    result = twin.run(twin.load_scenario("two_parcels", {"plant.kind": "kinematic"}))
    twin.save(result, tmp_path, rrd=False)
    rows = list(csv.DictReader((tmp_path / "trace.csv").open()))
    columns = result.trace.to_dict()
    assert list(columns) == list(rows[0]) and len(rows) == len(columns["t"]) == 2 * 300
    for name, values in columns.items():
        assert [float(r[name]) for r in rows] == pytest.approx(values.tolist(), rel=0, abs=0), name


def test_save_without_rrd_removes_an_old_recording(tmp_path):
    result = twin.run(twin.load_scenario("paper", {"reference.points": 30}))
    twin.save(result, tmp_path)
    assert (tmp_path / "run.rrd").is_file()
    twin.save(result, tmp_path, rrd=False)
    assert not (tmp_path / "run.rrd").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary names left


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"horizon": -3}, "controller.horizon = -3: out of range"),
        ({"ts": float("nan")}, "controller.ts = nan: not finite"),
        ({"kind": "pid"}, "controller.kind = 'pid': allowed: one of lmpc|nmpc"),
    ],
)
def test_replace_runs_the_same_checks_as_a_file(change, message):
    import dataclasses

    controller = twin.load_scenario().controller
    with pytest.raises(twin.ScenarioError, match=re.escape(message)):
        dataclasses.replace(controller, **change)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"progress": 5}, "progress = 5: allowed: None or a callable"),
        ({"strict": "yes"}, "strict = 'yes': allowed: True or False"),
        ({"render_fps": True}, "render_fps = True"),
    ],
)
def test_run_refuses_options_of_the_wrong_type_before_any_work(kwargs, message):
    with pytest.raises(twin.TwinError, match=message):
        twin.run(twin.load_scenario("paper", {"reference.points": 10}), **kwargs)


def test_a_flow_that_loses_parcels_says_so_on_the_terminal(capsys, tmp_path):
    """Parcels lost off the side are a warning on the terminal (and in the API), not only in metrics.json."""
    args = ["run", "singulate", "--plant", "kinematic", "--quiet", "--no-rrd", "--out", str(tmp_path)]
    code = main([*args, "--set", "flow.duration=6", "--set", "faults.pose_delay=25", "--set", "flow.drain=30"])
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["lost"] > 0 and code == 0
    err = capsys.readouterr().err
    assert f"warning: flow: {metrics['lost']} of {metrics['arrived']} parcel(s) left the section" in err
    with pytest.warns(twin.TwinWarning, match="left the section across an edge with no exit"):
        twin.run(twin.load_scenario("singulate", ["plant.kind=kinematic", "flow.duration=6", "faults.pose_delay=25"]))
