"""`twin serve` from outside: a real server process on loopback, a real asyncua client (no mocks of the protocol).

Lockstep external control reproduces `twin run` on the kinematic plant when the client commands with the
MPC's own commands; photo-eye edges agree with flow.csv's crossings; the watchdog; users and passwords;
SIGTERM saves the run; reconnects. The hostile-client cases are in tests/test_serve_hostile.py.
"""

from __future__ import annotations

import asyncio
import csv
import hashlib
import json
import math
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from asyncua import Client, ua
from serving import NS, call, node, run_with_mpc, served, status_of, u32

import twin
from twin.control.policy import ControllerPolicy
from twin.plant import make_plant
from twin.tasks import make_task

AXES = ("Vx", "Vy", "Omega")
CONVEYOR = ["conveyor", "--plant", "kinematic", "--set", "reference.points=120"]


def test_lockstep_external_control_reproduces_twin_run(tmp_path):
    """The client reads each parcel's state, runs the scenario's LMPC itself and writes its commands: same run."""
    scenario = twin.load_scenario("conveyor", {"plant.kind": "kinematic", "reference.points": 120})
    setup = twin.prepare(scenario)
    task = make_task(setup, make_plant(setup))
    policy = ControllerPolicy(scenario.controller, task)
    slots = task.slots

    async def drive(endpoint: str) -> None:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            commands = [[node(client, idx, f"Commands.{j}.{axis}") for axis in AXES] for j in range(slots)]

            async def write(_: np.ndarray, u: np.ndarray) -> None:
                for j in range(slots):
                    await client.write_values(commands[j], [ua.Variant(float(v), ua.VariantType.Double) for v in u[j]])

            await run_with_mpc(client, idx, task, policy, write)
            await call(client, idx, "Shutdown")

    with served(tmp_path / "served", *CONVEYOR, "--control", "external") as server:
        asyncio.run(drive(server.endpoint))
        assert server.wait() == 0, server.output
    served_metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    local = twin.run(scenario).metrics
    assert served_metrics["steps"] == local["steps"] == setup.steps
    assert served_metrics["rms_pos"] == pytest.approx(local["rms_pos"], abs=1e-9)
    assert served_metrics["rms_theta"] == pytest.approx(local["rms_theta"], abs=1e-9)
    assert served_metrics["controller"] == "opcua" and served_metrics["serve"]["mode"] == "lockstep"


def test_photo_eye_edges_agree_with_flow_csv(tmp_path):
    """Infeed eye rising edges at the parcels' entries, outlet eye falling edges at their exits, within a step."""
    events: list[tuple[str, bool, float]] = []

    class Handler:
        def event_notification(self, event) -> None:
            events.append((event.Eye, event.Blocked, event.SimTime))

    async def drive(endpoint: str) -> None:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            eyes = node(client, idx, "PhotoEyes")
            event_type = await client.nodes.base_event_type.get_child(f"{idx}:PhotoEyeEdgeEventType")
            sub = await client.create_subscription(10, Handler())
            await sub.subscribe_events(eyes, event_type, queuesize=100_000)
            status = node(client, idx, "Conveyor.Status")
            while await status.read_value() == "ready":
                await call(client, idx, "Step", u32(50))
            counts = {}
            for name in ("Infeed", "Outlet"):
                counts[name] = await node(client, idx, f"PhotoEyes.{name}.Edges").read_value()
            for _ in range(100):  # the last notifications on their way
                if len(events) >= sum(counts.values()):
                    break
                await asyncio.sleep(0.05)
            await call(client, idx, "Shutdown")

    args = ["singulate", "--plant", "kinematic", "--set", "flow.duration=8", "--set", "flow.drain=10"]
    with served(tmp_path / "served", *args) as server:
        asyncio.run(drive(server.endpoint))
        assert server.wait() == 0, server.output
    ts = twin.load_scenario("singulate").controller.ts
    with open(tmp_path / "served" / "flow.csv") as fh:
        rows = [r for r in csv.DictReader(fh) if r["status"] == "delivered"]
    assert len(rows) >= 3
    rising = {name: [t for eye, up, t in events if eye == name and up] for name in ("Infeed", "Outlet")}
    falling = {name: [t for eye, up, t in events if eye == name and not up] for name in ("Infeed", "Outlet")}
    assert len(rising["Outlet"]) == len(falling["Outlet"]) == len(rows)
    for row in rows:
        entry, exit_t = float(row["entry_t"]), float(row["exit_t"])
        assert min(abs(t - entry) for t in rising["Infeed"]) <= ts + 1e-9
        assert min(abs(t - exit_t) for t in falling["Outlet"]) <= ts + 1e-9
    for row in rows[1:]:  # the front's crossing, from the gap flow.csv measures: the outlet eye's rising edge
        gap = float(row["gap_to_previous"])
        if not np.isnan(gap):
            prev_exit = max(float(r["exit_t"]) for r in rows if float(r["exit_t"]) < float(row["exit_t"]))
            front = prev_exit + gap / 0.6
            assert min(abs(t - front) for t in rising["Outlet"]) <= ts + 1e-9


def test_watchdog_holds_then_stops_a_slot_without_fresh_commands(tmp_path):
    async def drive(endpoint: str) -> list:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            xy = [node(client, idx, "Parcels.0.X"), node(client, idx, "Parcels.0.Y")]
            seen = [await client.read_values(xy)]
            await node(client, idx, "Commands.0.Vx").write_value(ua.Variant(0.2, ua.VariantType.Double))
            for _ in range(5):  # one fresh step, three held ones, then stopped
                await call(client, idx, "Step", u32(1))
                seen.append(await client.read_values(xy))
            held = await node(client, idx, "Commands.0.Held").read_value()
            stopped = await node(client, idx, "Commands.0.Stopped").read_value()
            trips = await node(client, idx, "Metrics.WatchdogTrips").read_value()
            await node(client, idx, "Commands.0.Vx").write_value(ua.Variant(0.2, ua.VariantType.Double))
            await call(client, idx, "Step", u32(1))
            seen.append(await client.read_values(xy))
            again = await node(client, idx, "Commands.0.Stopped").read_value()
            await call(client, idx, "Shutdown")
            return [seen, held, stopped, trips, again]

    args = [*CONVEYOR, "--control", "external", "--set", "serve.watchdog=3", "--set", "plant.noise_variance=0"]
    with served(tmp_path / "served", *args) as server:
        seen, held, stopped, trips, again = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1  # stopped before the reference's end: outputs kept
    moves = np.hypot(*np.diff(np.array(seen), axis=0).T)
    assert moves[:4] == pytest.approx([0.2 * 0.05] * 4, rel=1e-6)  # fresh, then held for 3 steps
    assert moves[4] == 0.0 and stopped and trips == 1 and held == 4
    assert moves[5] == pytest.approx(0.01, rel=1e-6) and not again
    metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    assert metrics["status"] == "interrupted" and metrics["steps"] == 6


def test_sigterm_saves_the_run_and_a_client_can_reconnect(tmp_path):
    async def session(endpoint: str, steps: int) -> int:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            await call(client, idx, "Step", u32(steps))
            return await node(client, idx, "Conveyor.StepCount").read_value()

    with served(tmp_path / "served", *CONVEYOR, rrd=True) as server:
        assert asyncio.run(session(server.endpoint, 7)) == 7
        assert asyncio.run(session(server.endpoint, 3)) == 10  # a second connection finds the run where it was
        assert server.stop(signal.SIGTERM) == 1, server.output
    metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    assert metrics["steps"] == 10 and metrics["status"] == "interrupted"
    files = sorted(p.name for p in (tmp_path / "served").iterdir())
    assert files == ["metrics.json", "run.rrd", "scenario.json", "trace.csv"]


def test_users_file_refuses_a_wrong_password_and_anonymous_writes(tmp_path):
    users = tmp_path / "users.toml"
    digest = hashlib.sha256(b"pw").hexdigest()
    users.write_text(f'[users]\nplc = "s3cret"\nscada = "sha256:{digest}"\n')

    async def attempt(endpoint: str, user: str | None, password: str | None) -> str:
        client = Client(endpoint)
        if user is not None:
            client.set_user(user)
            client.set_password(password or "")
        try:
            await client.connect()
        except Exception as exc:
            return f"refused: {type(exc).__name__}"
        try:
            idx = await client.get_namespace_index(NS)
            await node(client, idx, "Conveyor.SimTime").read_value()  # everyone may read
            try:
                await node(client, idx, "Commands.0.Vx").write_value(ua.Variant(0.1, ua.VariantType.Double))
            except ua.UaStatusCodeError as exc:
                return f"read only: {type(exc).__name__}"
            return "wrote"
        finally:
            await client.disconnect()

    with served(tmp_path / "served", *CONVEYOR, "--control", "external", "--users", str(users)) as server:
        assert asyncio.run(attempt(server.endpoint, "plc", "s3cret")) == "wrote"
        assert asyncio.run(attempt(server.endpoint, "scada", "pw")) == "wrote"
        assert asyncio.run(attempt(server.endpoint, "plc", "wrong")).startswith("refused")
        assert asyncio.run(attempt(server.endpoint, "nobody", "s3cret")).startswith("refused")
        assert asyncio.run(attempt(server.endpoint, None, None)) == "read only: BadUserAccessDenied"
        assert server.stop() == 1


def test_sign_and_encrypt_with_a_made_certificate(tmp_path):
    """--make-cert writes a self-signed pair; a server with it offers only Basic256Sha256 sign and encrypt."""
    from twin.cli import main
    from twin.serve.security import make_certificate

    assert main(["serve", "--make-cert", str(tmp_path / "pki")]) == 0
    client_cert, client_key = make_certificate(tmp_path / "client")
    cert, key = tmp_path / "pki" / "server-cert.der", tmp_path / "pki" / "server-key.pem"

    async def attempt(endpoint: str, secure: bool) -> float:
        client = Client(endpoint)
        if secure:
            await client.set_security_string(f"Basic256Sha256,SignAndEncrypt,{client_cert},{client_key}")
        async with client:
            idx = await client.get_namespace_index(NS)
            return float(await call(client, idx, "Step", u32(2)))

    with served(tmp_path / "served", *CONVEYOR, "--cert", str(cert), "--key", str(key)) as server:
        assert asyncio.run(attempt(server.endpoint, True)) == pytest.approx(0.1)
        with pytest.raises(Exception):  # noqa: B017 - asyncua refuses the unsecured channel its own way
            asyncio.run(attempt(server.endpoint, False))
        assert server.stop() == 1


def test_routing_orders_a_parcel_to_another_exit(tmp_path):
    """Internal control of a sort: TargetExit before a parcel arrives and while it is on the surface; not after."""

    async def drive(endpoint: str) -> tuple:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            target = node(client, idx, "Parcels.3.TargetExit")
            now = await target.read_value()
            new = (now + 1) % 3
            await target.write_value(ua.Variant(new, ua.VariantType.Int32))
            with pytest.raises(ua.UaStatusCodeError) as bad_exit:
                await target.write_value(ua.Variant(7, ua.VariantType.Int32))
            while await node(client, idx, "Parcels.0.Status").read_value() != "on_surface":
                await call(client, idx, "Step", u32(1))
            await call(client, idx, "Step", u32(5))
            first = node(client, idx, "Parcels.0.TargetExit")
            moved = (await first.read_value() + 2) % 3
            await first.write_value(ua.Variant(moved, ua.VariantType.Int32))  # on the surface: a new path there
            status = node(client, idx, "Conveyor.Status")
            while await status.read_value() == "ready":
                await call(client, idx, "Step", u32(100))
            with pytest.raises(ua.UaStatusCodeError) as delivered:
                await first.write_value(ua.Variant((moved + 1) % 3, ua.VariantType.Int32))
            shown = await first.read_value()
            await call(client, idx, "Shutdown")
            return new, moved, shown, type(bad_exit.value).__name__, type(delivered.value).__name__

    args = ["sort", "--plant", "kinematic", "--set", "flow.duration=6", "--set", "flow.drain=10"]
    with served(tmp_path / "served", *args) as server:
        new, moved, shown, bad_exit, delivered = asyncio.run(drive(server.endpoint))
        assert server.wait() == 0, server.output
    assert bad_exit == "BadOutOfRange" and delivered == "BadInvalidState" and shown == moved
    with open(tmp_path / "served" / "flow.csv") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh)}
    for pid, exit_ in (("3", new), ("0", moved)):
        row = rows[pid]
        assert int(row["target_exit"]) == exit_ and int(row["exit"]) == exit_ and row["status"] == "delivered"
    metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    assert metrics["collisions"] == 0 and metrics["sort_accuracy"] == 1.0


def test_a_flow_rate_order_brings_new_parcels_and_a_reset_takes_them_away(tmp_path):
    """Conveyor.FlowRate written at 5 s: new parcels get nodes and are delivered; bad rates get Bad codes."""

    async def drive(endpoint: str) -> dict:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            rate = node(client, idx, "Conveyor.FlowRate")
            got = {"rate": await rate.read_value()}
            await call(client, idx, "Step", u32(100))
            got["negative"] = await status_of(rate.write_value(ua.Variant(-1.0, ua.VariantType.Double)))
            got["too many"] = await status_of(rate.write_value(ua.Variant(90_000.0, ua.VariantType.Double)))
            got["int"] = await status_of(rate.write_value(ua.Variant(4800, ua.VariantType.Int32)))
            got["order"] = await status_of(rate.write_value(ua.Variant(4800.0, ua.VariantType.Double)))
            await call(client, idx, "Step", u32(1))
            got["parcels"] = len(await node(client, idx, "Parcels").get_children())
            status = node(client, idx, "Conveyor.Status")
            while await status.read_value() == "ready":
                await call(client, idx, "Step", u32(100))
            last = got["parcels"] - 1
            got["last status"] = await node(client, idx, f"Parcels.{last}.Status").read_value()
            await call(client, idx, "Reset")
            got["after reset"] = len(await node(client, idx, "Parcels").get_children())
            got["rate after reset"] = await rate.read_value()
            await call(client, idx, "Shutdown")
            return got

    args = ["singulate", "--plant", "kinematic", "--set", "flow.duration=20", "--set", "flow.pool=12"]
    with served(tmp_path / "served", *args) as server:
        got = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1  # the Reset's new episode was stopped by the shutdown
    own = len(twin.prepare(twin.load_scenario("singulate", {"flow.duration": 20})).flow.arrivals)
    assert got["rate"] == got["rate after reset"] == 2400.0
    assert got["negative"] == "BadOutOfRange" and got["too many"] == "BadResourceUnavailable"
    assert got["int"] == "BadTypeMismatch" and got["order"] == "Good"
    assert got["parcels"] > own and got["after reset"] == own and got["last status"] == "delivered"


def test_realtime_runs_by_itself_and_reports_its_pacing(tmp_path):
    """--mode realtime steps on the clock (Step refused), pauses on Stop, resets, writes its pacing to metrics.json."""

    async def drive(endpoint: str) -> tuple:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            refused = await status_of(call(client, idx, "Step", u32(1)))
            await call(client, idx, "Stop")
            paused = await node(client, idx, "Conveyor.StepCount").read_value()
            await asyncio.sleep(0.3)
            still = await node(client, idx, "Conveyor.StepCount").read_value()
            await call(client, idx, "Start")
            await call(client, idx, "Reset")  # a new episode, on a new schedule
            assert await node(client, idx, "Conveyor.StepCount").read_value() < paused + 2
            status = node(client, idx, "Conveyor.Status")
            while await status.read_value() == "running":
                await asyncio.sleep(0.05)
            final = await status.read_value()
            await call(client, idx, "Shutdown")
            return refused, paused, still, final

    args = [*CONVEYOR[:-1], "reference.points=40", "--mode", "realtime", "--rate", "4"]
    with served(tmp_path / "served", *args) as server:
        refused, paused, still, final = asyncio.run(drive(server.endpoint))
        assert server.wait() == 0, server.output
    assert refused == "BadInvalidState" and paused == still and final == "finished"
    pacing = json.loads((tmp_path / "served" / "metrics.json").read_text())["serve"]
    assert pacing["mode"] == "realtime" and pacing["rate"] == 4.0 and pacing["steps"] == 40
    assert {"jitter_p50_ms", "jitter_p99_ms", "overruns"} <= pacing.keys()


@pytest.mark.parametrize(
    ("example", "args", "said"),
    [
        ("plc_gapping.py", ["singulate", "--control", "external"], "collisions 0"),
        ("plc_routing.py", ["sort"], "delivered"),
    ],
)
def test_the_examples_drive_a_served_flow(tmp_path, example, args, said):
    """The PLC examples against a short flow on the kinematic plant: they run it to its end and shut the twin down."""
    short = ["--plant", "kinematic", "--set", "flow.duration=6", "--set", "flow.drain=10"]
    script = Path(__file__).parent.parent / "examples" / example
    with served(tmp_path / "served", *args, *short) as server:
        done = subprocess.run(
            [sys.executable, str(script), "--endpoint", server.endpoint], capture_output=True, text=True, timeout=600
        )
        assert done.returncode == 0, done.stderr
        assert server.wait() == 0, server.output
    assert said in done.stdout
    metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    assert metrics["status"] == "ok" and metrics["delivered"] == metrics["arrived"] > 0


def test_the_cell_level_example_parks_a_parcel(tmp_path):
    """examples/plc_cells.py sets every cell itself (--control cells) and parks the parcel within 5 mm and 2°."""
    script = Path(__file__).parent.parent / "examples" / "plc_cells.py"
    with served(tmp_path / "served", "conveyor", "--plant", "surface", "--control", "cells") as server:
        done = subprocess.run(
            [sys.executable, str(script), "--endpoint", server.endpoint], capture_output=True, text=True, timeout=600
        )
        assert done.returncode == 0, done.stderr
        assert server.wait() == 1, server.output  # shut down before the reference's end: outputs kept
    assert done.stdout.startswith("parked after")
    metrics = json.loads((tmp_path / "served" / "metrics.json").read_text())
    assert metrics["controller"] == "opcua" and metrics["plant"] == "surface" and metrics["tilt_max_deg"] < 5.0


def test_the_contact_plant_reports_its_cells(tmp_path):
    async def drive(endpoint: str) -> tuple:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            await call(client, idx, "Step", u32(3))
            names = ("Cells.Driven", "Cells.Setpoint", "Cells.Measured")
            return tuple([await node(client, idx, name).read_value() for name in names])

    with served(tmp_path / "served", "conveyor", "--set", "reference.points=20") as server:
        driven, setpoint, measured = asyncio.run(drive(server.endpoint))
        assert server.stop() == 1
    assert len(driven) == len(setpoint) == len(measured) > 0
    assert max(setpoint) > 0.0 and all(math.isfinite(v) for v in measured)


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--endpoint", "http://127.0.0.1:4840"], "allowed: opc.tcp://HOST:PORT"),
        (["--endpoint", "opc.tcp://127.0.0.1:99999"], "allowed: opc.tcp://HOST:PORT"),
        (["--endpoint", "opc.tcp://127.0.0.1:4840/path"], "a path is not served"),
        (["--rate", "2"], "--rate: paces --mode realtime"),
        (["--mode", "realtime", "--rate", "0"], "allowed: a number > 0"),
        (["--cert", "cert.der"], "--cert and --key"),
        (["--control", "external", "--controller", "nmpc"], "--controller"),
        (["--control", "cells", "--controller", "nmpc"], "--controller: with --control cells"),
        (["--users", "missing.toml"], "no such file"),
        (["--set", "serve.watchdog=0"], "serve.watchdog = 0"),
        (["--set", 'sensors.photo_eyes=[{name="9x"}]'], "sensors.photo_eyes[0].name"),
    ],
)
def test_bad_options_are_refused_before_any_work(tmp_path, capsys, monkeypatch, args, says):
    from twin.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(["serve", "--plant", "kinematic", *args]) == 2
    assert says in capsys.readouterr().err
    assert not (tmp_path / "runs").exists()


def test_a_users_file_must_be_a_users_table(tmp_path, capsys):
    from twin.cli import main

    bad = tmp_path / "users.toml"
    for text in ("plc = 1\n", "[users]\nplc = 3\n", "[users]\n", "not toml ["):
        bad.write_text(text)
        assert main(["serve", "--users", str(bad)]) == 2
        assert "--users" in capsys.readouterr().err


def test_endpoints_name_loopback_or_not():
    from twin.serve.security import parse_endpoint

    assert parse_endpoint("opc.tcp://127.0.0.1:4840") == ("127.0.0.1", 4840, True)
    assert parse_endpoint("opc.tcp://localhost:4841")[2]
    assert not parse_endpoint("opc.tcp://10.1.2.3:4840")[2]  # served with a warning (never bound in the tests)
