"""Sweeps: same metrics as single runs, local and Dask agree, resume, failures, validation, contract."""

import csv
import json

import pytest

from twin import run
from twin.cli import main
from twin.errors import ScenarioError
from twin.outputs.metrics import TIMING_KEYS
from twin.scenario import load_scenario
from twin.sweep import load_sweep, local_engine, run_sweep

KINEMATIC = """
base = "paper"
set = { "reference.points" = 60 }
[axes]
"controller.horizon" = [3, 8]
seed = [1, 2]
[sample]
n = 2
seed = 3
"plant.noise_variance" = { uniform = [0.0, 0.002] }
"""


def _write(tmp_path, text, name="sweep.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _rows(out):
    return list(csv.DictReader((out / "results.csv").open()))


def _comparable(row):
    return {k: v for k, v in row.items() if k.split(".")[0] not in TIMING_KEYS}


def test_sweep_equals_running_each_variant_alone(tmp_path):
    sweep = load_sweep(_write(tmp_path, KINEMATIC))
    assert len(sweep.variants) == 2 * 2 * 2
    rows = run_sweep(sweep, tmp_path / "out", local_engine(2))
    for variant, row in zip(sweep.variants, rows, strict=True):
        alone = run(load_scenario("paper", ["reference.points=60", *variant.overrides])).metrics
        assert row["variant"] == variant.id and row["status"] == "ok"
        for key in ("norm_v", "norm_ex", "rms_pos", "max_pos", "steps", "solver_failures"):
            assert row[key] == alone[key], key
        on_disk = json.loads((tmp_path / "out" / "runs" / variant.id / "metrics.json").read_text())
        assert on_disk["rms_pos"] == alone["rms_pos"]


def test_results_csv_contract(tmp_path):
    out = tmp_path / "out"
    assert main(["sweep", str(_write(tmp_path, KINEMATIC)), "--out", str(out), "--workers", "1"]) == 0
    rows = _rows(out)
    assert len(rows) == 8
    for column in (
        "controller.horizon",
        "seed",
        "plant.noise_variance",
        "variant",
        "status",
        "rms_pos",
        "norm_etheta",
        "solver_failures",
        "step_ms.median",
    ):
        assert column in rows[0], column
    assert {r["controller.horizon"] for r in rows} == {"3", "8"}
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["axes"]) == {"controller.horizon", "seed", "plant.noise_variance"}
    assert summary["axes"]["seed"]["1"]["n"] == 4
    assert (out / "plots" / "controller.horizon.png").stat().st_size > 5000
    assert (out / "results.parquet").exists()
    assert not list((out / "runs").rglob("*.rrd"))  # recordings are off by default


def test_local_and_dask_give_identical_results(tmp_path):
    pytest.importorskip("distributed")
    from twin.sweep import dask_engine

    sweep = load_sweep(_write(tmp_path, KINEMATIC))
    local = run_sweep(sweep, tmp_path / "local", local_engine(2))
    dask = run_sweep(sweep, tmp_path / "dask", dask_engine(2, None))
    assert [_comparable(r) for r in local] == [_comparable(r) for r in dask]


def test_resume_runs_nothing_twice(tmp_path, monkeypatch):
    sweep = load_sweep(_write(tmp_path, KINEMATIC))
    out = tmp_path / "out"
    first = run_sweep(sweep, out, local_engine(1))
    calls = []

    def counting(jobs, keep_rrd):
        calls.extend(jobs)
        yield from local_engine(1)(jobs, keep_rrd)

    again = run_sweep(sweep, out, counting)
    assert calls == []
    assert [_comparable(r) for r in again] == [_comparable(r) for r in first]
    (out / "runs" / sweep.variants[0].id / "metrics.json").unlink()  # lose one: only it runs again
    run_sweep(sweep, out, counting)
    assert [job.variant.id for job in calls] == [sweep.variants[0].id]
    interrupted = out / "runs" / sweep.variants[1].id / "metrics.json"  # a run cut short is not finished
    interrupted.write_text(json.dumps({**json.loads(interrupted.read_text()), "status": "interrupted"}))
    calls.clear()
    run_sweep(sweep, out, counting)
    assert [job.variant.id for job in calls] == [sweep.variants[1].id]


def test_a_failing_variant_is_recorded_and_the_rest_finish(tmp_path):
    csv_path = tmp_path / "route.csv"
    csv_path.write_text("t,x,y\n0,0,0\n1,1,0\n2,2,1\n")
    text = f'base = "paper"\n[axes]\n"reference.path" = ["{csv_path}"]\n"reference.kind" = ["csv"]\nseed = [1, 2]\n'
    sweep = load_sweep(_write(tmp_path, text))
    csv_path.unlink()  # valid when checked, gone when run: the variant fails at run time
    rows = run_sweep(sweep, tmp_path / "out", local_engine(1))
    assert all(r["status"] == "error" and r["status_detail"].startswith("ScenarioError") for r in rows)
    assert (tmp_path / "out" / "runs" / sweep.variants[0].id / "error.txt").exists()
    good = _write(tmp_path, 'base = "paper"\nset = { "reference.points" = 30 }\n[axes]\nseed = [1, 2]\n', "ok.toml")
    mixed = run_sweep(load_sweep(good), tmp_path / "mixed", local_engine(1))
    assert [r["status"] for r in mixed] == ["ok", "ok"]


def test_a_bad_axis_value_is_refused_before_anything_runs(tmp_path, capsys):
    path = _write(tmp_path, 'base = "conveyor"\n[axes]\n"parcel.mass" = [3.0, -1.0]\nseed = [1]\n')
    with pytest.raises(
        ScenarioError, match=r"variant 1 \(parcel\.mass=-1\.0, seed=1\): parcel\.mass = -1\.0: out of range"
    ):
        load_sweep(path)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    assert "variant 1" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
    with pytest.raises(ScenarioError, match=r"sample\.x = "):
        load_sweep(_write(tmp_path, "[sample]\nn = 2\nx = { gamma = [1, 2] }\n", "bad.toml"))
    with pytest.raises(ScenarioError, match="bogus: unknown sweep key"):
        load_sweep(_write(tmp_path, "bogus = 1\n", "bogus.toml"))


def test_the_sweep_command_reports_failed_variants_and_their_warnings(tmp_path, capsys, monkeypatch):
    csv_path = tmp_path / "route.csv"
    csv_path.write_text("t,x,y\n0,0,0\n1,1,0\n2,2,1\n")
    fixed = f'{{ "reference.kind" = "csv", "reference.path" = "{csv_path}" }}'
    text = f'base = "paper"\nset = {fixed}\n[axes]\nseed = [1, 2]\n'
    sweep = _write(tmp_path, text)
    fast = _write(tmp_path, 'base = "paper"\nset = { "reference.points" = 30 }\n[axes]\nseed = [1, 2]\n', "fast.toml")
    assert main(["sweep", str(fast), "--out", str(tmp_path / "fast"), "--workers", "1"]) == 0
    assert capsys.readouterr().err.count("warning: variant") == 4  # each variant's two speed warnings
    loaded = load_sweep(sweep)
    csv_path.unlink()  # valid when checked, gone when run
    monkeypatch.setattr("twin.sweep.load_sweep", lambda *a, **k: loaded)
    assert main(["sweep", str(sweep), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    err = capsys.readouterr().err
    assert err.count("warning: variant") == 2 and "error: ScenarioError" in err
    assert "2 of the 2 variants run now did not end ok" in err


def test_resume_runs_a_flow_variant_again_without_its_flow_csv(tmp_path):
    text = 'base = "singulate"\nset = { "plant.kind" = "kinematic", "flow.duration" = 2.0, "flow.drain" = 5.0 }\n'
    sweep = load_sweep(_write(tmp_path, text + "[axes]\nseed = [1, 2]\n"))
    out = tmp_path / "out"
    run_sweep(sweep, out, local_engine(1))
    calls = []

    def counting(jobs, keep_rrd):
        calls.extend(jobs)
        yield from local_engine(1)(jobs, keep_rrd)

    (out / "runs" / sweep.variants[1].id / "flow.csv").unlink()
    run_sweep(sweep, out, counting)
    assert [job.variant.id for job in calls] == [sweep.variants[1].id]
    assert (out / "runs" / sweep.variants[1].id / "flow.csv").is_file()


def test_a_full_disk_while_writing_the_results_is_a_failed_write(tmp_path):
    """Under a file-size limit (a full disk for the writer) the results cannot be written: exit 1, one line."""
    import resource
    import signal
    import subprocess
    import sys

    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes fail with EFBIG instead of killing the process
        resource.setrlimit(resource.RLIMIT_FSIZE, (8000, 8000))  # a variant's files fit, the plots do not

    sweep = _write(tmp_path, 'base = "paper"\nset = { "reference.points" = 12 }\n[axes]\nseed = [1, 2]\n')
    cmd = [sys.executable, "-m", "twin", "sweep", str(sweep), "--out", str(tmp_path / "out"), "--workers", "1"]
    proc = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=limit, timeout=300)
    errors = [line for line in proc.stderr.splitlines() if line.startswith("error:")]
    assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert len(errors) == 1 and "writing the sweep's results failed" in errors[0], proc.stderr
