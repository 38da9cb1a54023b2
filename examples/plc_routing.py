"""A routing rule against the twin: a warehouse control system that only says where each parcel goes, over OPC UA.

The twin moves the parcels itself (internal control: its coordinator and MPCs); this client is the routing:

    twin serve sort --plant kinematic --endpoint opc.tcp://127.0.0.1:4841 &
    python examples/plc_routing.py --endpoint opc.tcp://127.0.0.1:4841

Before each parcel arrives (Status "coming") it writes the parcel's TargetExit from what a dimensioner and a
scale would report (Length, Mass): heavy parcels straight on to exit 0, the others alternately to the side
exits 1 and 2. It counts each exit's photo-eye edges as the parcels pass and steps the twin in blocks.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib

from asyncua import Client, ua

NS = "urn:conveyor-twin"
HEAVY = 4.0  # [kg] from here on a parcel goes straight on
BLOCK = 20  # control steps per Step call


async def connect(endpoint: str, tries: int = 100) -> Client:
    """The twin may still be building its plant: try for a while."""
    for _ in range(tries):
        client = Client(endpoint)
        try:
            await client.connect()
            return client
        except OSError:
            await asyncio.sleep(0.2)
    raise SystemExit(f"no OPC UA server at {endpoint}")


async def main(endpoint: str) -> None:
    client = await connect(endpoint)
    try:
        idx = await client.get_namespace_index(NS)

        def node(path: str):
            return client.get_node(ua.NodeId(path, idx))

        parcels = [int((await child.read_browse_name()).Name) for child in await node("Parcels").get_children()]
        routed: dict[int, int] = {}
        side = 1
        status = node("Conveyor.Status")
        while await status.read_value() == "ready":
            for pid in parcels:
                if pid in routed or await node(f"Parcels.{pid}.Status").read_value() != "coming":
                    continue
                mass = await node(f"Parcels.{pid}.Mass").read_value()
                exit_ = 0 if mass >= HEAVY else side
                side = 3 - side if exit_ else side
                await node(f"Parcels.{pid}.TargetExit").write_value(ua.Variant(exit_, ua.VariantType.Int32))
                routed[pid] = exit_
            await node("Conveyor").call_method(node("Conveyor.Step"), ua.Variant(BLOCK, ua.VariantType.UInt32))
        passed = [await node(f"PhotoEyes.Exit{i}.Edges").read_value() // 2 for i in range(3)]
        wanted = [list(routed.values()).count(i) for i in range(3)]
        delivered = await node("Metrics.Delivered").read_value()
        print(
            f"routed {len(routed)} parcels to exits 0/1/2: {wanted}; the exits' photo-eyes saw {passed}; "
            f"delivered {delivered}"
        )
        await node("Conveyor").call_method(node("Conveyor.Shutdown"))
    finally:
        with contextlib.suppress(Exception):  # the twin has shut down: nothing left to close
            await client.disconnect()


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--endpoint", default="opc.tcp://127.0.0.1:4841")
    asyncio.run(main(parser.parse_args().endpoint))
