"""The tests' client side of `twin serve`: node ids by path, method calls (the server is `twin.serve.launch`)."""

from __future__ import annotations

from collections.abc import Awaitable, Callable

import numpy as np
from asyncua import Client, ua

from twin.episode import Observation
from twin.serve.address_space import NAMESPACE as NS
from twin.serve.launch import served

__all__ = ["NS", "POSE", "call", "node", "run_with_mpc", "served", "status_of", "u32"]

POSE = ("X", "Y", "Theta", "Vx", "Vy", "Omega")


def node(client: Client, idx: int, path: str):
    return client.get_node(ua.NodeId(path, idx))


async def status_of(request: Awaitable) -> str:
    """The status name a request (a write, a call, a read) gets: "Good" or the Bad code's name."""
    try:
        await request
    except ua.UaStatusCodeError as exc:
        return type(exc).__name__
    return "Good"


async def call(client: Client, idx: int, method: str, *args: ua.Variant):
    """Call Conveyor.<method> with `args`."""
    return await node(client, idx, "Conveyor").call_method(node(client, idx, f"Conveyor.{method}"), *args)


def u32(n: int) -> ua.Variant:
    return ua.Variant(n, ua.VariantType.UInt32)


async def run_with_mpc(
    client: Client, idx: int, task, policy, write: Callable[[np.ndarray, np.ndarray], Awaitable[None]]
) -> None:
    """Until the run ends: read the slots' states, run `policy` (the client's own MPC), `write`(states, u), Step(1)."""
    slots = task.slots
    state = [[node(client, idx, f"Parcels.{j}.{name}") for name in POSE] for j in range(slots)]
    status = node(client, idx, "Conveyor.Status")
    k = 0
    while await status.read_value() == "ready":
        measured = np.array([await client.read_values(row) for row in state])
        windows = [task.window(k, j) for j in range(slots)]
        obs = Observation(k, measured[:, :3], measured, np.arange(slots), list(range(slots)), windows)
        await write(measured, policy(obs).u)
        await call(client, idx, "Step", u32(1))
        k += 1
