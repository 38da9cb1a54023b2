"""The tests' client side of `twin serve`: node ids by path, method calls (the server is `twin.serve.launch`)."""

from __future__ import annotations

from asyncua import Client, ua

from twin.serve.address_space import NAMESPACE as NS
from twin.serve.launch import served

__all__ = ["NS", "call", "node", "served", "u32"]


def node(client: Client, idx: int, path: str):
    return client.get_node(ua.NodeId(path, idx))


async def call(client: Client, idx: int, method: str, *args: ua.Variant):
    """Call Conveyor.<method> with `args`."""
    return await node(client, idx, "Conveyor").call_method(node(client, idx, f"Conveyor.{method}"), *args)


def u32(n: int) -> ua.Variant:
    return ua.Variant(n, ua.VariantType.UInt32)
