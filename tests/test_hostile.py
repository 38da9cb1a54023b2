"""Hostile input: every bad input exits 2 with one `error:` line naming the culprit, and nothing runs.

A run that stops exits 1 with `status` (one of STATUSES) and `status_detail` in metrics.json. Paths in the
tables below may hold `{tmp}`, replaced by the test's `tmp_path`; the process runs in `{tmp}/cwd`, so even a
default (relative) output folder lands where the before/after snapshot of `tmp_path` sees it.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

import twin
from twin.cli import main

TINY = ("reference.points=12", "reference.laps=0.01")  # a 0.6 s figure-eight slow enough to raise no warning
POINTS = TINY[:1]  # for route references (no laps)
STATUSES = {"ok", "interrupted", "solver_failed", "plant_fault", "error"}
SWEEP = 'base = "paper"\nset = { "reference.points" = 12, "reference.laps" = 0.01 }\n'
SWEEP_OK = SWEEP + "[axes]\nseed = [1, 2]\n"


def box_stl(path: Path) -> None:
    import trimesh

    trimesh.creation.box(extents=(0.1, 0.1, 0.1)).export(path)


def read_only_dir(path: Path) -> None:
    path.mkdir()
    path.chmod(0o500)


def run(*sets, args=(), scenario="paper", plant="kinematic", tiny=TINY, rrd=False, out="{tmp}/out"):
    """`twin run` argv: quiet, tiny, kinematic, no recording unless told otherwise."""
    argv = ["run", scenario, "--plant", plant, "--quiet", *(["--out", out] if out else [])]
    argv += [] if rrd else ["--no-rrd"]
    for s in (*tiny, *sets):
        argv += ["--set", s]
    return [*argv, *args]


def sweep(*args):
    return ["sweep", "{tmp}/s.toml", "--out", "{tmp}/out", "--workers", "1", *args]


@pytest.fixture(autouse=True)
def _cwd(tmp_path, monkeypatch):
    """Run in {tmp}/cwd: relative (default) outputs land under tmp_path, where `refused` looks."""
    (tmp_path / "cwd").mkdir()
    monkeypatch.chdir(tmp_path / "cwd")


def cli(argv) -> int:
    """`twin.cli.main` as the shell sees it: a SystemExit (argparse, --version) is an exit code too."""
    try:
        return main([str(a) for a in argv])
    except SystemExit as exc:
        return 0 if exc.code is None else exc.code


def make(tmp: Path, files: dict) -> None:
    """Create `files` under tmp: text, bytes, None (a folder) or a callable taking the path."""
    for name, content in files.items():
        path = tmp / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if content is None:
            path.mkdir()
        elif callable(content):
            content(path)
        elif isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")


def snapshot(root: Path) -> set:
    return {(p, None if p.is_dir() else (p.stat().st_size, p.stat().st_mtime_ns)) for p in root.rglob("*")}


def strict_json(path: Path) -> dict:
    """metrics.json as strict JSON: `Infinity` and `NaN` are not JSON."""
    return json.loads(path.read_text(), parse_constant=lambda c: pytest.fail(f"{path}: {c} is not JSON"))


def refused(capsys, tmp: Path, argv, fragment: str, codes=(2,)) -> str:
    """Run argv: one `error:` line naming `fragment`, no traceback, the exit code, nothing written, quickly."""
    before = snapshot(tmp)
    start = time.monotonic()
    code = cli([str(a).replace("{tmp}", str(tmp)) for a in argv])
    elapsed = time.monotonic() - start
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert "Traceback" not in err, err
    assert code in codes, f"exit {code}, stderr:\n{err}"
    assert len(lines) == 1 and lines[0].startswith("error:"), f"not one `error:` line:\n{err}"
    assert fragment in lines[0], f"{fragment!r} not named in: {lines[0]}"
    assert snapshot(tmp) == before, "bad input wrote or changed files"
    assert elapsed < 30, f"took {elapsed:.1f} s to refuse"
    return lines[0]


def case(id, argv, fragment, files=None, marks=()):
    return pytest.param(files or {}, argv, fragment, id=id, marks=marks)


def mesh_scale(scale: str):
    return case(
        f"mesh-scale-{scale}",
        run("parcel.mesh={tmp}/box.stl", f"parcel.mesh_scale={scale}"),
        "parcel.mesh_scale",
        {"box.stl": box_stl},
    )


CSV = run("reference.kind=csv", "reference.path={tmp}/ref.csv", tiny=())
NOISE = '"plant.noise_variance" = { uniform = [0, 0.01] }'
SAMPLES = [  # (id, the key named, the [sample] table after n = 2)
    ("uniform-nan", "sample.plant.noise_variance", '"plant.noise_variance" = { uniform = [nan, 2] }'),
    ("integers-reversed", "sample.controller.horizon", '"controller.horizon" = { integers = [5, 1] }'),
    ("seed-negative", "sample.seed", f"seed = -1\n{NOISE}"),
    ("seed-string", "sample.seed", f'seed = "x"\n{NOISE}'),
]
AXIS_REPEAT = '[axes]\n"plant.noise_variance" = [0, 0.0]\n'  # 0 and 0.0 are one scenario
ROOT = pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere")
CONTACT = {"scenario": "conveyor", "plant": "contact"}

CASES = [
    # 1. output paths are checked before any work
    case("run-out-is-file", run(), "--out", {"out": "a file\n"}),
    case("run-out-read-only", run(), "--out", {"out": read_only_dir}, marks=ROOT),
    case("run-rrd-is-folder", run(args=("--rrd", "{tmp}/rec"), rrd=True), "--rrd", {"rec": None}),
    case("model-o-is-folder", ["model", "conveyor", "-o", "{tmp}/model"], "-o", {"model": None}),
    case("sweep-out-is-file", sweep(), "--out", {"s.toml": SWEEP_OK, "out": "a file\n"}),
    # 2. a scenario name must not escape the output folder (default folder: runs/<name>-...)
    case("name-dotdot", run(scenario="{tmp}/s.toml", out=None), "name", {"s.toml": 'name = "../../x"\n'}),
    case("name-slash", run(scenario="{tmp}/s.toml", out=None), "name", {"s.toml": 'name = "a/b"\n'}),
    # 3. messages are not read as rich markup
    case("markup-waypoints", run("reference.kind=route", "reference.waypoints=[[0,0]]", tiny=POINTS), "[[x, y], ...]"),
    case("markup-missing-file", run(scenario="{tmp}/a[/x]b.toml"), "a[/x]b.toml"),
    case("markup-folder", run(scenario="{tmp}/[red]/s.toml"), "[red]", {"[red]/s.toml": "name = \n"}),
    # 4. validation gaps
    case(
        "route-repeated-point",
        run("reference.kind=route", "reference.waypoints=[[0,0],[0,0],[1,0]]", tiny=POINTS),
        "reference.waypoints",
    ),
    mesh_scale("1e-12"),
    mesh_scale("1e12"),
    case("csv-absurd-span", CSV, "reference.path", {"ref.csv": "t,x,y\n0,0,0\n1e12,1,1\n"}),
    case("csv-duplicate-column", CSV, "reference.path", {"ref.csv": "t,x,y,x\n0,0,0,0\n1,0.1,0,0.1\n2,0.2,0,0.2\n"}),
    case("non-utf8-scenario", run(scenario="{tmp}/latin.toml"), "latin.toml", {"latin.toml": b'name = "\xff\xfe"\n'}),
    case("reference-size-huge", run("reference.size=[1e300,1e300]"), "reference.size"),
    case("parcel-size-huge", run("parcel.size=[1e300,1,1]"), "parcel.size"),
    case("roller-diameter-over-pitch", run("conveyor.roller_radius=0.09"), "conveyor.roller_radius"),
    case("stuck-steering-absurd", run("faults.stuck_steering=[[1,1,1e9]]"), "faults.stuck_steering"),
    case("noise-absurd", run("plant.noise_variance=999"), "plant.noise_variance"),
    case("render-nan", run(args=("--render", "nan"), rrd=True, **CONTACT), "--render"),
    case("render-negative", run(args=("--render", "-1"), rrd=True, **CONTACT), "--render"),
    case("connect-not-a-url", run(args=("--connect", "notaurl")), "--connect"),
    case("timestep-not-dividing-ts", run("conveyor.timestep=0.003", **CONTACT), "conveyor.timestep"),
    case("no-rrd-with-rrd", run(args=("--rrd", "{tmp}/x.rrd")), "--no-rrd"),
    case("no-rrd-with-render", run(args=("--render",), **CONTACT), "--no-rrd"),
    # 5. sweeps
    *(case(f"sweep-{id}", sweep(), key, {"s.toml": f"{SWEEP}[sample]\nn = 2\n{body}\n"}) for id, key, body in SAMPLES),
    case("sweep-axis-repeat", sweep(), "plant.noise_variance", {"s.toml": SWEEP + AXIS_REPEAT}),
    case("sweep-axis-is-a-table", sweep(), "axes.parcel.mass", {"s.toml": SWEEP + '[axes]\n"parcel.mass" = {a = 1}\n'}),
    case(
        "sweep-axis-value-table",
        sweep(),
        "axes.parcel.mass[1]",
        {"s.toml": SWEEP + '[axes]\n"parcel.mass" = [1, {a = 1}]\n'},
    ),
    case("sweep-set-value-table", sweep(), "set.parcel.mass", {"s.toml": 'set = { "parcel.mass" = {a = 1} }\n'}),
    case(
        "sweep-choice-table",
        sweep(),
        "choice[0]",
        {"s.toml": f'{SWEEP}[sample]\n"parcel.mass" = {{choice = [{{a = 1}}]}}\n'},
    ),
    # found by a hostile review after the redesign
    case("model-o-is-a-fifo", ["model", "conveyor", "-o", "{tmp}/pipe"], "not a regular file", {"pipe": os.mkfifo}),
    case("rrd-is-a-fifo", run(args=("--rrd", "{tmp}/pipe"), rrd=True), "not a regular file", {"pipe": os.mkfifo}),
    case("csv-is-a-fifo", CSV, "not a regular file", {"ref.csv": os.mkfifo}),
    case("out-empty", run(out=None, args=("--out", "")), "--out"),
    case("workers-huge", sweep("--workers", "100000"), "--workers", {"s.toml": SWEEP_OK}),
    case("name-too-long", run(scenario="{tmp}/s.toml", out=None), "name", {"s.toml": f'name = "{"a" * 300}"\n'}),
    case(
        "toml-nested-deep",
        run(scenario="{tmp}/s.toml"),
        "nested too deeply",
        {"s.toml": "a = " + "[" * 5000 + "]" * 5000},
    ),
    case("int-too-large", run("controller.v_max=1" + "0" * 400), "controller.v_max"),
    case("parcel-mass-tiny", run("parcel.mass=1e-300", **CONTACT), "parcel.mass"),
    case("roller-mass-tiny", run("conveyor.roller_mass=1e-300", **CONTACT), "conveyor.roller_mass"),
    case("csv-theta-absurd", CSV, "theta", {"ref.csv": "t,x,y,theta\n0,0,0,0\n1,0.1,0,1e300\n"}),
    case("sweep-n-zero", sweep(), "sample.n", {"s.toml": f"{SWEEP}[sample]\nn = 0\n{NOISE}\n"}),
    case(
        "sweep-key-twice",
        sweep(),
        "axes.seed",
        {"s.toml": 'base = "paper"\nset = { seed = 3 }\n[axes]\nseed = [1, 2]\n'},
    ),
    case("compare-sets-the-kind", ["compare", "paper", "--set", "controller.kind=nmpc", "--out", "{tmp}/o"], "compare"),
    case("compare-no-rrd-render", ["compare", "paper", "--no-rrd", "--render", "--out", "{tmp}/o"], "--render"),
    # issue 12's keys and issue 14's evaluate
    case("tolerance-one-number", run("controller.tolerance=[0.003]"), "controller.tolerance"),
    case("tolerance-and-q", run("controller.tolerance=[0.003,0.03]", "controller.lmpc.q=[1,1,1]"), "tolerance"),
    case("model-unknown", run("controller.model=car"), "controller.model"),
    case("heading-csv-on-figure8", run("reference.heading=csv"), "reference.heading"),
    case("theta-without-fixed", run("reference.theta=1"), "reference.theta"),
    case("lane-change-too-many-shifts", run("reference.kind=lane_change", "reference.shifts=500"), "reference.points"),
    case("speed-max-with-rigid", run("conveyor.roller_speed_max=0.2"), "conveyor.roller_speed_max"),
    case("plant-friction-on-contact", run("plant.dynamics=friction", **CONTACT), "plant.dynamics"),
    case("feedforward-unstable", run("controller.kind=feedforward", "controller.feedforward.kp=[60,1,1]"), "kp[0]"),
    case("evaluate-unknown-policy", ["evaluate", "nosuch:policy"], "nosuch:policy"),
    case("evaluate-bad-policy-name", ["evaluate", "mpc:"], "policy"),
    case("evaluate-unknown-env", ["evaluate", "mpc", "--env", "twin/Nope-v0"], "--env"),
    case("evaluate-zero-episodes", ["evaluate", "mpc", "--episodes", "0"], "--episodes"),
    case("evaluate-bad-set", ["evaluate", "mpc", "--set", "controller.horizon=-1"], "controller.horizon"),
    case("evaluate-two-parcels", ["evaluate", "mpc", "two_parcels"], "one parcel per episode"),
    # issue 20: bad input that reached the user as an internal error
    case("out-name-over-255-bytes", run(out="{tmp}/" + "a" * 300), "--out"),
    case("name-over-255-bytes", run(scenario="{tmp}/s.toml", out=None), "name", {"s.toml": f'name = "{"€" * 100}"\n'}),
    case(
        "flow-weights-overflow",
        run("flow.weights=[1e308, 1e308, 1e308]", scenario="singulate", tiny=()),
        "flow.weights",
    ),
    case(
        "mesh-random-bytes",
        run("parcel.mesh={tmp}/r.stl"),
        "neither a binary STL",
        {"r.stl": bytes(range(256)) * 2},  # not UTF-8, and no binary STL's size: trimesh's loader failed inside
    ),
    case("mesh-not-stl-or-obj", run("parcel.mesh={tmp}/m.glb"), "allowed: .stl or .obj", {"m.glb": b"glTF"}),
    case("pool-size-with-all-rollers", run("conveyor.rollers=all", "conveyor.pool_size=50"), "conveyor.pool_size"),
    # allowed values whose work would exhaust the machine (each refused before the arrivals are drawn)
    case("flow-speed-crawl", run("flow.speed=1e-6", scenario="singulate", tiny=()), "flow.speed = 1e-06"),
    case("flow-arrivals", run("flow.rate=1e5", "flow.duration=1e5", scenario="singulate", tiny=()), "arrivals"),
    case("flow-steps", run("flow.rate=100", "flow.duration=1e5", scenario="singulate", tiny=()), "flow.drain"),
    case(
        "flow-planned",
        run("flow.rate=6000", "flow.duration=600", "flow.speed=0.002", scenario="singulate", tiny=()),
        "planned steps",
    ),
    # 7. argparse errors are one line too
    case("argparse-unknown-option", run(args=("--bogus",)), "--bogus"),
    case("argparse-bad-choice", run(args=("--controller", "xyz")), "--controller"),
]


@pytest.mark.parametrize(("files", "argv", "fragment"), CASES)
def test_bad_input_is_one_error_line_and_nothing_runs(files, argv, fragment, tmp_path, capsys):
    make(tmp_path, files)
    refused(capsys, tmp_path, argv, fragment)


@pytest.mark.parametrize(
    ("source", "fragment"),
    [
        pytest.param("def make(env)\n", "cannot import (SyntaxError", id="syntax-error"),
        pytest.param("raise RuntimeError('boom')\n", "cannot import (RuntimeError: boom)", id="raises-at-import"),
        pytest.param("def make(env):\n    return 'abc'\n", "returned str", id="factory-returns-a-string"),
        pytest.param("def make(env):\n    return lambda obs: 'abc'\n", "acted with 'abc'", id="acts-with-a-string"),
    ],
)
def test_evaluate_refuses_a_broken_policy_module(source, fragment, request, tmp_path, monkeypatch, capsys):
    module = f"hostile_policy_{request.node.callspec.id.replace('-', '_')}"
    (tmp_path / f"{module}.py").write_text(source)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(sys, "dont_write_bytecode", True)  # no __pycache__: nothing may be written
    argv = ["evaluate", f"{module}:make", "--plant", "kinematic", "--set", "reference.points=12"]
    refused(capsys, tmp_path, argv, fragment)


def test_qp_allocation_on_the_kinematic_plant_warns_that_it_does_nothing():
    """A warning, not a refusal: `twin compare` runs a qp scenario on both plants."""
    setup = twin.prepare(twin.load_scenario("paper", {"conveyor.allocation": "qp", "plant.kind": "kinematic"}))
    assert any("conveyor.allocation = 'qp'" in w and "no effect" in w for w in setup.warnings)
    contact = twin.prepare(twin.load_scenario("conveyor", {"conveyor.allocation": "qp"}))
    assert not any("conveyor.allocation" in w for w in contact.warnings)


def test_unreachable_dask_scheduler_is_one_line(tmp_path, capsys):
    pytest.importorskip("distributed")
    make(tmp_path, {"s.toml": SWEEP_OK})
    argv = sweep("--engine", "dask", "--scheduler", "tcp://127.0.0.1:1")
    refused(capsys, tmp_path, argv, "127.0.0.1:1", codes=(1, 2))


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("plot") / "run"
    assert cli(run(out=str(out))) == 0
    return out


@pytest.mark.parametrize(
    ("damage", "args", "fragment"),
    [
        pytest.param("trace.csv", (), "trace.csv", id="header-only-trace"),
        pytest.param("metrics.json", (), "metrics.json", id="truncated-metrics"),
        pytest.param(None, ("--step", "-5"), "--step", id="negative-step"),
    ],
)
def test_plot_refuses_a_damaged_run_folder(damage, args, fragment, run_dir, tmp_path, capsys):
    folder = tmp_path / "run"
    shutil.copytree(run_dir, folder)
    if damage == "trace.csv":
        (folder / damage).write_text((folder / damage).read_text().splitlines()[0] + "\n")
    elif damage == "metrics.json":
        (folder / damage).write_text('{"status": ')
    refused(capsys, tmp_path, ["plot", folder, *args], fragment)


@pytest.fixture(scope="module")
def flow_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("plot") / "flow"
    assert cli(run("flow.duration=3", "flow.drain=5", scenario="singulate", tiny=(), out=str(out))) == 0
    return out


def _edit_line(path: Path, line: int, edit) -> None:
    lines = path.read_text().splitlines()
    lines[line] = edit(lines[line])
    path.write_text("\n".join(lines) + "\n")


def _set_cell(path: Path, column: str, value: str) -> None:
    """Set one cell of the first data row of a CSV file."""
    names = path.read_text().splitlines()[0].split(",")
    _edit_line(
        path, 1, lambda row: ",".join(value if n == column else c for n, c in zip(names, row.split(","), strict=True))
    )


FLOW_DAMAGE = [
    pytest.param(lambda p: p.write_text("garbage\nxx\n"), "not a flow.csv", id="garbage"),
    pytest.param(lambda p: p.write_bytes(b"\xff\xfe\x00garbage"), "unreadable", id="binary"),
    pytest.param(lambda p: _edit_line(p, 1, lambda row: row[:20]), "line 2 is ragged", id="ragged-short"),
    pytest.param(lambda p: _edit_line(p, 1, lambda row: row + ",1,2"), "line 2 is ragged", id="ragged-long"),
    pytest.param(lambda p: _set_cell(p, "target_exit", "abc"), "line 2", id="not-a-number"),
    pytest.param(lambda p: _set_cell(p, "id", "999"), "id 999", id="unknown-parcel"),
]


@pytest.mark.parametrize(("damage", "fragment"), FLOW_DAMAGE)
def test_plot_refuses_a_damaged_flow_csv(damage, fragment, flow_dir, tmp_path, capsys):
    folder = tmp_path / "flow"
    shutil.copytree(flow_dir, folder)
    damage(folder / "flow.csv")
    assert fragment in refused(capsys, tmp_path, ["plot", folder], "flow.csv")


@pytest.mark.parametrize("value", ["nan", "7", "-1", "0.5"])
def test_plot_refuses_a_trace_with_a_parcel_the_run_does_not_have(value, run_dir, tmp_path, capsys):
    folder = tmp_path / "run"
    shutil.copytree(run_dir, folder)
    _set_cell(folder / "trace.csv", "parcel", value)
    assert "parcel" in refused(capsys, tmp_path, ["plot", folder], "trace.csv")


def test_a_full_disk_during_plots_is_a_failed_write(run_dir, tmp_path):
    """Under a file-size limit (a full disk for the writer) the figures cannot be written: exit 1, one line."""
    import resource
    import signal

    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes fail with EFBIG instead of killing the process
        resource.setrlimit(resource.RLIMIT_FSIZE, (4000, 4000))  # below any figure

    folder = tmp_path / "run"
    shutil.copytree(run_dir, folder)
    proc = subprocess.run(
        [sys.executable, "-m", "twin", "plot", str(folder)],
        capture_output=True,
        text=True,
        preexec_fn=limit,
        timeout=300,
    )
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert len(lines) == 1 and "writing the figure failed" in lines[0], proc.stderr
    assert not list(folder.glob("*.png"))  # no half figure under its name


def test_plot_refuses_an_empty_trace_and_a_step_on_a_kinematic_run(run_dir, tmp_path, capsys):
    folder = tmp_path / "run"
    shutil.copytree(run_dir, folder)
    refused(capsys, tmp_path, ["plot", folder, "--step", "3"], "--step: only a contact run")
    (folder / "trace.csv").write_text("")
    refused(capsys, tmp_path, ["plot", folder], "trace.csv: empty")


def test_a_run_folder_scenario_json_runs_again(run_dir, tmp_path, capsys):
    assert cli(["run", run_dir / "scenario.json", "--quiet", "--no-rrd", "--out", tmp_path / "again"]) == 0
    first, again = (strict_json(d / "metrics.json") for d in (run_dir, tmp_path / "again"))
    assert again["rms_pos"] == first["rms_pos"] and again["steps"] == first["steps"]


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: twin.load_scenario(123), "expected a built-in name or a file path"),
        (lambda: twin.load_scenario("paper", 5), "expected a mapping or a list"),
        (lambda: twin.load_scenario("paper", {"seed"}), "expected a mapping or a list"),
        (lambda: twin.load_scenario("paper", ["seed=1", 2]), "expected a KEY=VALUE string"),
        (lambda: twin.run("conveyor"), "run: expected a Scenario"),
        (lambda: twin.save(None, "x"), "save: expected the Result"),
        (lambda: twin.run(twin.load_scenario("conveyor"), render_fps=float("nan")), "render_fps = nan"),
    ],
)
def test_the_api_refuses_wrong_types_with_its_own_error(call, message):
    with pytest.raises(twin.TwinError, match=message):
        call()


def test_numpy_numbers_are_numbers():
    import numpy as np

    s = twin.load_scenario("paper", {"controller.horizon": np.int64(7), "controller.ts": np.float32(0.05)})
    assert s.controller.horizon == 7 and type(s.controller.horizon) is int


def test_csv_with_a_byte_order_mark_is_accepted(tmp_path, capsys):
    csv = tmp_path / "excel.csv"
    csv.write_bytes("\ufefft,x,y\n0,0,0\n1,0.1,0\n2,0.2,0\n".encode())
    out = tmp_path / "out"
    code = cli(run("reference.kind=csv", f"reference.path={csv}", tiny=(), out=str(out)))
    err = capsys.readouterr().err
    assert code == 0 and "Traceback" not in err, err
    assert strict_json(out / "metrics.json")["status"] == "ok"


def test_a_run_whose_every_solve_fails_is_solver_failed(tmp_path, capsys):
    out = tmp_path / "out"
    code = cli(run("controller.time_budget_ms=1e-9", out=str(out)))
    err = capsys.readouterr().err
    assert code == 1 and "Traceback" not in err, err
    metrics = strict_json(out / "metrics.json")
    assert metrics["status"] == "solver_failed" and metrics["status"] in STATUSES
    assert isinstance(metrics["status_detail"], str)


def test_version(capsys):
    assert cli(["--version"]) == 0
    assert twin.__version__ in capsys.readouterr().out
    env = {**os.environ, "PYTHONPATH": str(Path(twin.__file__).parent.parent)}
    proc = subprocess.run(
        [sys.executable, "-m", "twin", "--version"], capture_output=True, text=True, env=env, timeout=60
    )
    assert proc.returncode == 0 and twin.__version__ in proc.stdout, proc.stderr
