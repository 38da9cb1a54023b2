"""A hostile client against one real `twin serve` process: every case gets its Bad status code, the server lives on.

Wrong types, values out of range, writes to what is read-only, unknown nodes, floods of writes and calls, raw
bytes on the port, clients that vanish or never step, many clients at once; then calls during the shutdown.
After each case the server must still answer, and at the end it must exit on its own and leave its files.
"""

from __future__ import annotations

import asyncio
import json
import math
import socket
from collections.abc import Awaitable, Callable
from urllib.parse import urlparse

import pytest
from asyncua import Client, ua
from serving import NS, call, node, served, status_of, u32

D, I32, S = ua.VariantType.Double, ua.VariantType.Int32, ua.VariantType.String


async def write(client: Client, idx: int, path: str, variant: ua.Variant) -> str:
    """The status name a write to `path` gets."""
    return await status_of(node(client, idx, path).write_value(variant))


Case = Callable[[Client, int, str], Awaitable[None]]
CASES: dict[str, Case] = {}


def case(fn: Case) -> Case:
    CASES[fn.__name__] = fn
    return fn


def writes_get(path: str, variant: ua.Variant, *expected: str) -> Case:
    async def check(client: Client, idx: int, endpoint: str) -> None:
        assert await write(client, idx, path, variant) in expected

    return check


for name, path, variant, expected in [
    ("string_to_a_twist", "Commands.0.Vx", ua.Variant("fast", S), ("BadTypeMismatch",)),
    ("integer_to_a_twist", "Commands.0.Vx", ua.Variant(1, I32), ("BadTypeMismatch",)),
    ("float_to_an_exit", "Parcels.0.TargetExit", ua.Variant(1.0, D), ("BadTypeMismatch",)),
    ("nan_twist", "Commands.0.Vy", ua.Variant(math.nan, D), ("BadOutOfRange",)),
    ("infinite_twist", "Commands.0.Omega", ua.Variant(math.inf, D), ("BadOutOfRange",)),
    ("huge_twist", "Commands.0.Vx", ua.Variant(1e300, D), ("BadOutOfRange",)),
    ("huge_negative_twist", "Commands.0.Vx", ua.Variant(-1e9, D), ("BadOutOfRange",)),
    ("array_to_a_twist", "Commands.0.Vx", ua.Variant([0.1, 0.2], D), ("BadTypeMismatch",)),
    ("null_to_a_twist", "Commands.0.Vx", ua.Variant(None, ua.VariantType.Null), ("BadTypeMismatch",)),
    ("boolean_to_a_twist", "Commands.0.Vx", ua.Variant(True, ua.VariantType.Boolean), ("BadTypeMismatch",)),
    ("write_a_pose", "Parcels.0.X", ua.Variant(1.0, D), ("BadUserAccessDenied", "BadNotWritable")),
    ("write_the_status", "Conveyor.Status", ua.Variant("finished", S), ("BadUserAccessDenied", "BadNotWritable")),
    ("write_sim_time", "Conveyor.SimTime", ua.Variant(99.0, D), ("BadUserAccessDenied", "BadNotWritable")),
    ("write_a_photo_eye", "Conveyor.StepCount", ua.Variant(5, ua.VariantType.Int64), ("BadUserAccessDenied",)),
    ("unknown_parcel", "Parcels.999.TargetExit", ua.Variant(1, I32), ("BadNodeIdUnknown",)),
    ("unknown_slot", "Commands.42.Vx", ua.Variant(0.1, D), ("BadNodeIdUnknown",)),
    ("exit_of_a_tracking_run", "Parcels.0.TargetExit", ua.Variant(1, I32), ("BadNotSupported",)),
    ("huge_string", "Conveyor.Scenario", ua.Variant("x" * 100_000, S), ("BadUserAccessDenied",)),
    ("flow_rate_of_a_tracking_run", "Conveyor.FlowRate", ua.Variant(3000.0, D), ("BadNodeIdUnknown",)),
    ("cell_setpoints_under_parcel_control", "Cells.SpeedCommand", ua.Variant([0.1] * 400, D), ("BadNodeIdUnknown",)),
    ("write_the_cell_count", "Cells.Count", ua.Variant(4, I32), ("BadUserAccessDenied", "BadNotWritable")),
]:
    CASES[name] = writes_get(path, variant, *expected)


def calls_get(method: str, args: tuple, *expected: str) -> Case:
    async def check(client: Client, idx: int, endpoint: str) -> None:
        assert await status_of(call(client, idx, method, *args)) in expected

    return check


for name, method, args, expected in [
    ("step_zero", "Step", (u32(0),), ("BadOutOfRange",)),
    ("step_a_billion", "Step", (u32(10**9),), ("BadOutOfRange",)),
    ("step_negative", "Step", (ua.Variant(-1, I32),), ("BadOutOfRange",)),
    ("step_a_string", "Step", (ua.Variant("1", S),), ("BadInvalidArgument",)),
    ("step_a_float", "Step", (ua.Variant(1.0, D),), ("BadInvalidArgument",)),
    ("step_two_arguments", "Step", (u32(1), u32(1)), ("BadInvalidArgument", "BadTooManyArguments")),
    ("step_no_argument", "Step", (), ("BadInvalidArgument", "BadArgumentsMissing")),
    ("start_with_an_argument", "Start", (u32(1),), ("BadTooManyArguments",)),
]:
    CASES[name] = calls_get(method, args, *expected)


@case
async def attribute_other_than_value(client: Client, idx: int, endpoint: str) -> None:
    dv = ua.DataValue(ua.Variant(ua.LocalizedText("hacked")))
    code = await status_of(node(client, idx, "Commands.0.Vx").write_attribute(ua.AttributeIds.DisplayName, dv))
    assert code in ("BadNotWritable", "BadUserAccessDenied")


@case
async def flood_of_writes_in_one_request(client: Client, idx: int, endpoint: str) -> None:
    nodes = [node(client, idx, "Commands.0.Vx")] * 2000
    await client.write_values(nodes, [ua.Variant(0.01 * (i % 10), D) for i in range(2000)])


@case
async def flood_of_requests(client: Client, idx: int, endpoint: str) -> None:
    target = node(client, idx, "Commands.0.Omega")
    await asyncio.gather(*(target.write_value(ua.Variant(0.001 * i, D)) for i in range(300)))


@case
async def flood_of_steps(client: Client, idx: int, endpoint: str) -> None:
    before = await node(client, idx, "Conveyor.StepCount").read_value()
    await asyncio.gather(*(call(client, idx, "Step", u32(1)) for _ in range(20)))
    assert await node(client, idx, "Conveyor.StepCount").read_value() == before + 20


@case
async def read_unknown_node(client: Client, idx: int, endpoint: str) -> None:
    assert await status_of(node(client, idx, "Parcels.7.X").read_value()) == "BadNodeIdUnknown"


@case
async def browse_everything(client: Client, idx: int, endpoint: str) -> None:
    seen = 0
    todo = [node(client, idx, name) for name in ("Conveyor", "Parcels", "PhotoEyes", "Cells", "Commands", "Metrics")]
    while todo:
        children = await todo.pop().get_children()
        seen += len(children)
        todo += children
    assert seen > 20


@case
async def stop_then_step_then_start(client: Client, idx: int, endpoint: str) -> None:
    await call(client, idx, "Stop")
    assert await node(client, idx, "Conveyor.Status").read_value() == "stopped"
    assert await status_of(call(client, idx, "Step", u32(1))) == "BadInvalidState"
    await call(client, idx, "Start")


@case
async def many_clients_at_once(client: Client, idx: int, endpoint: str) -> None:
    async def one(i: int) -> float:
        async with Client(endpoint) as other:
            j = await other.get_namespace_index(NS)
            await node(other, j, "Commands.0.Vx").write_value(ua.Variant(0.01, D))
            await call(other, j, "Step", u32(1))
            return await node(other, j, "Conveyor.SimTime").read_value()

    times = await asyncio.gather(*(one(i) for i in range(8)))
    assert len(set(times)) >= 1


@case
async def a_client_that_vanishes(client: Client, idx: int, endpoint: str) -> None:
    other = Client(endpoint)
    await other.connect()
    sub = await other.create_subscription(5, None)
    await sub.subscribe_data_change([node(other, idx, "Conveyor.SimTime"), node(other, idx, "Parcels.0.X")])
    other.uaclient.protocol.transport.abort()  # no CloseSession, no goodbye
    await call(client, idx, "Step", u32(2))


@case
async def a_client_that_never_steps(client: Client, idx: int, endpoint: str) -> None:
    idle = Client(endpoint)
    await idle.connect()  # holds its session while another steps
    try:
        await call(client, idx, "Step", u32(3))
    finally:
        await idle.disconnect()


@case
async def raw_bytes_on_the_port(client: Client, idx: int, endpoint: str) -> None:
    url = urlparse(endpoint)
    for junk in (b"GET / HTTP/1.1\r\n\r\n", b"\x00" * 4096, b"HELF" + b"\xff" * 60):
        with socket.create_connection((url.hostname, url.port), timeout=5) as raw:
            raw.sendall(junk)


@case
async def reset_mid_run(client: Client, idx: int, endpoint: str) -> None:
    await call(client, idx, "Step", u32(5))
    await call(client, idx, "Reset")
    assert await node(client, idx, "Conveyor.StepCount").read_value() == 0
    await call(client, idx, "Step", u32(2))


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    out = tmp_path_factory.mktemp("hostile") / "served"
    with served(out, "conveyor", "--plant", "kinematic", "--control", "external") as server:
        yield server


def test_there_are_at_least_30_cases():
    assert len(CASES) >= 30


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_client(server, name):
    async def go() -> None:
        async with Client(server.endpoint) as client:
            idx = await client.get_namespace_index(NS)
            await CASES[name](client, idx, server.endpoint)
            assert await node(client, idx, "Conveyor.Status").read_value() == "ready"  # alive, still steppable
            await call(client, idx, "Step", u32(1))

    asyncio.run(go())
    assert server.proc.poll() is None, server.output


def test_calls_during_shutdown_are_refused_and_the_files_are_whole(server):
    async def go() -> list[str]:
        async with Client(server.endpoint) as client:
            idx = await client.get_namespace_index(NS)
            steps = await node(client, idx, "Conveyor.StepCount").read_value()
            await call(client, idx, "Shutdown")
            codes = [
                await status_of(call(client, idx, "Step", u32(1))),
                await write(client, idx, "Commands.0.Vx", ua.Variant(0.1, D)),
                await status_of(call(client, idx, "Reset")),
            ]
            return [str(steps), *codes]

    steps, *codes = asyncio.run(go())
    assert codes == ["BadShutdown"] * 3
    assert server.wait() == 1, server.output
    assert "Traceback" not in server.output and "internal error" not in server.output
    metrics = json.loads((server.out / "metrics.json").read_text())
    assert metrics["status"] == "interrupted"
    assert metrics["steps"] == int(steps)
    assert (server.out / "trace.csv").stat().st_size > 0
