"""`twin serve --control cells`: a cell-level client writes every cell's setpoints; a real server process on loopback.

The client plays a cell-level PLC program that does the allocation itself: it runs the scenario's LMPC on
what it reads, turns the command into the parcel's rigid field at every cell centre and writes each cell's
steering angle and surface speed. On the kinematic plant (no cells: the parcel moves at the twist the
written cells carry it at) that reproduces `twin run`; on the surface plant the cells' modelled response
drives the parcel as the twin's own allocation does (it writes what the allocation would).
"""

from __future__ import annotations

import asyncio
import csv
import json

import numpy as np
import pytest
from asyncua import Client, ua
from serving import NS, call, node, run_with_mpc, served, status_of, u32

import twin
from twin.control.policy import ControllerPolicy
from twin.plant import make_plant
from twin.tasks import make_task

D = ua.VariantType.Double


def doubles(values) -> ua.Variant:
    return ua.Variant([float(v) for v in values], D)


def rigid_field(centres: np.ndarray, pose: np.ndarray, twist: np.ndarray) -> np.ndarray:
    """(n, 2) the world velocity of a parcel at `pose` moving at parcel-frame `twist`, at each cell centre."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    v = np.array([c * twist[0] - s * twist[1], s * twist[0] + c * twist[1]])
    r = centres - pose[:2]
    return v + twist[2] * np.column_stack([-r[:, 1], r[:, 0]])


class CellPlc:
    """The client's allocation: each cell's angle within ±90° of the one it wrote last, the speed signed to match."""

    def __init__(self, count: int) -> None:
        self.angle = np.zeros(count)

    def setpoints(self, velocity: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        speed = np.hypot(velocity[:, 0], velocity[:, 1])
        heading = np.arctan2(velocity[:, 1], velocity[:, 0])
        turn = np.mod(heading - self.angle + 0.5 * np.pi, np.pi) - 0.5 * np.pi
        angle = self.angle + turn
        sign = np.where(np.cos(angle - heading) >= 0.0, 1.0, -1.0)
        moving = speed > 1e-9
        self.angle = np.where(moving, np.mod(angle + np.pi, 2 * np.pi) - np.pi, self.angle)
        return self.angle.copy(), np.where(moving, sign * speed, 0.0)


def drive_by_cells(scenario_name: str, overrides: dict, args: list[str], out):
    """Serve the scenario with --control cells and drive it to its end by the client's cell-level allocation."""
    scenario = twin.load_scenario(scenario_name, overrides)
    setup = twin.prepare(scenario)
    task = make_task(setup, make_plant(setup))
    policy = ControllerPolicy(scenario.controller, task)

    async def drive(endpoint: str) -> None:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            count = await node(client, idx, "Cells.Count").read_value()
            centres = np.column_stack([await node(client, idx, f"Cells.{a}").read_value() for a in ("X", "Y")])
            plc = CellPlc(count)
            angle_node, speed_node = node(client, idx, "Cells.AngleCommand"), node(client, idx, "Cells.SpeedCommand")

            async def write(measured: np.ndarray, u: np.ndarray) -> None:
                angle, speed = plc.setpoints(rigid_field(centres, measured[0, :3], u[0]))
                await client.write_values([angle_node, speed_node], [doubles(angle), doubles(speed)])

            await run_with_mpc(client, idx, task, policy, write)
            await call(client, idx, "Shutdown")

    with served(out, scenario_name, *args, "--control", "cells") as server:
        asyncio.run(drive(server.endpoint))
        assert server.wait() == 0, server.output
    return scenario, json.loads((out / "metrics.json").read_text())


def trace_xy(path) -> np.ndarray:
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    return np.array([[float(r["x"]), float(r["y"])] for r in rows])


def test_cell_setpoints_of_the_mpc_field_reproduce_twin_run_on_the_kinematic_plant(tmp_path):
    """The written field of the MPC's command carries the parcel at that command: twin run's path to 1 µm."""
    overrides = {"plant.kind": "kinematic", "reference.points": 120}
    args = ["--plant", "kinematic", "--set", "reference.points=120"]
    scenario, served_metrics = drive_by_cells("conveyor", overrides, args, tmp_path / "served")
    local = twin.run(scenario)
    assert served_metrics["steps"] == local.metrics["steps"]
    assert served_metrics["rms_pos"] == pytest.approx(local.metrics["rms_pos"], abs=1e-6)
    twin.save(local, tmp_path / "local", rrd=False)
    path, want = trace_xy(tmp_path / "served" / "trace.csv"), trace_xy(tmp_path / "local" / "trace.csv")
    assert np.max(np.abs(path - want)) < 1e-6  # the fit's regularising pull (1e-6) is all that differs


def test_cell_level_control_tracks_on_the_surface_plant_as_the_allocation_does(tmp_path):
    """Cells at the client's setpoints move the parcel as under the twin's own allocation: the same RMS and slip.

    The client writes what the allocation would: the rigid field, each cell turning the short way round.
    """
    overrides = {"plant.kind": "surface"}
    args = ["--plant", "surface"]
    scenario, served_metrics = drive_by_cells("conveyor", overrides, args, tmp_path / "served")
    local = twin.run(scenario).metrics
    assert served_metrics["status"] == "ok" and served_metrics["plant"] == "surface"
    assert served_metrics["rms_pos"] == pytest.approx(local["rms_pos"], abs=1e-6)  # 1.40 mm both, to 1 µm
    assert served_metrics["slip_rms"] == pytest.approx(local["slip_rms"], rel=1e-3)


def test_the_cells_watchdog_holds_then_stops_every_cell(tmp_path):
    async def drive(endpoint: str) -> list:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            count = await node(client, idx, "Cells.Count").read_value()
            speed = node(client, idx, "Cells.SpeedCommand")
            xy = [node(client, idx, "Parcels.0.X"), node(client, idx, "Parcels.0.Y")]
            await node(client, idx, "Cells.AngleCommand").write_value(doubles(np.zeros(count)))
            await speed.write_value(doubles(np.full(count, 0.2)))
            seen = [await client.read_values(xy)]
            for _ in range(5):  # one fresh step, three held ones, then stopped
                await call(client, idx, "Step", u32(1))
                seen.append(await client.read_values(xy))
            names = ("Cells.Held", "Cells.Stopped", "Metrics.WatchdogTrips", "Metrics.HeldCommands")
            figures = [await node(client, idx, name).read_value() for name in names]
            await speed.write_value(doubles(np.full(count, 0.2)))
            await call(client, idx, "Step", u32(1))
            seen.append(await client.read_values(xy))
            figures.append(await node(client, idx, "Cells.Stopped").read_value())
            await call(client, idx, "Shutdown")
            return [seen, *figures]

    args = ["--plant", "kinematic", "--set", "reference.points=120", "--set", "serve.watchdog=3"]
    args += ["--set", "plant.noise_variance=0", "--set", "plant.dynamics=kinematic", "--control", "cells"]
    with served(tmp_path / "served", "conveyor", *args) as server:
        seen, held, stopped, trips, counted, again = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1  # stopped before the reference's end: outputs kept
    moves = np.diff(np.array(seen), axis=0)
    assert moves[:4, 0] == pytest.approx([0.2 * 0.05] * 4, rel=1e-6)  # every cell at 0.2 m/s along x
    assert moves[:4, 1] == pytest.approx([0.0] * 4, abs=1e-9)
    assert np.abs(moves[4]).max() < 1e-8  # stopped cells hold it (but for the fit's 1e-6 pull towards its own twist)
    assert stopped and trips == 1 and held == counted == 4
    assert moves[5, 0] == pytest.approx(0.01, rel=1e-6) and not again


def test_bad_cell_writes_get_bad_status_codes_and_change_nothing(tmp_path):
    async def drive(endpoint: str) -> dict:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            count = await node(client, idx, "Cells.Count").read_value()
            speed = node(client, idx, "Cells.SpeedCommand")
            angle = node(client, idx, "Cells.AngleCommand")
            cases = {
                "short": (speed, doubles(np.zeros(count - 1))),
                "too fast": (speed, doubles(np.full(count, 11.0))),
                "nan": (angle, doubles([np.nan] + [0.0] * (count - 1))),
                "scalar": (speed, ua.Variant(0.1, D)),
                "ints": (speed, ua.Variant([0] * count, ua.VariantType.Int32)),
            }
            codes: dict = {name: await status_of(target.write_value(value)) for name, (target, value) in cases.items()}
            codes["unchanged"] = await speed.read_value() == [0.0] * count
            # external control's parcel slots are not served in cells mode
            codes["commands"] = await status_of(node(client, idx, "Commands").read_browse_name())
            await call(client, idx, "Shutdown")
            return codes

    with served(tmp_path / "served", "conveyor", "--plant", "kinematic", "--control", "cells") as server:
        got = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1
    assert got == {
        "short": "BadIndexRangeInvalid",
        "too fast": "BadOutOfRange",
        "nan": "BadOutOfRange",
        "scalar": "BadTypeMismatch",
        "ints": "BadTypeMismatch",
        "unchanged": True,
        "commands": "BadNodeIdUnknown",
    }


def test_cells_that_cannot_steer_take_speeds_only(tmp_path):
    """Omni-wheel modules drive along their own directions: no AngleCommand, and Steers says so per cell."""

    async def drive(endpoint: str) -> tuple:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            children = await node(client, idx, "Cells").get_children()
            names = {(await child.read_browse_name()).Name for child in children}
            steers = await node(client, idx, "Cells.Steers").read_value()
            await call(client, idx, "Shutdown")
            return names, steers

    with served(tmp_path / "served", "conveyor_hex", "--plant", "surface", "--control", "cells") as server:
        names, steers = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1
    assert "SpeedCommand" in names and "AngleCommand" not in names
    assert len(steers) > 0 and not any(steers)


def test_after_a_reset_the_cells_take_writes_again(tmp_path):
    """A Reset's new episode has new setpoint holders: writes reach them, and the nodes show the new (zero) speeds."""

    async def drive(endpoint: str) -> tuple:
        async with Client(endpoint) as client:
            idx = await client.get_namespace_index(NS)
            count = await node(client, idx, "Cells.Count").read_value()
            speed = node(client, idx, "Cells.SpeedCommand")
            x = node(client, idx, "Parcels.0.X")
            await speed.write_value(doubles(np.full(count, 0.2)))
            await call(client, idx, "Step", u32(2))
            await call(client, idx, "Reset")
            shown = await speed.read_value()
            start = await x.read_value()
            await speed.write_value(doubles(np.full(count, 0.2)))
            await call(client, idx, "Step", u32(2))
            moved = await x.read_value() - start
            await call(client, idx, "Shutdown")
            return shown, moved

    args = ["--plant", "kinematic", "--set", "plant.noise_variance=0", "--set", "plant.dynamics=kinematic"]
    with served(tmp_path / "served", "conveyor", *args, "--control", "cells") as server:
        shown, moved = asyncio.run(drive(server.endpoint))
        assert server.wait() == 1
    assert shown == [0.0] * len(shown) and moved == pytest.approx(2 * 0.2 * 0.05, rel=1e-6)
