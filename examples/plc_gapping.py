"""A gapping PLC program against the twin: singulate a parcel stream by a distance rule, over OPC UA.

Start the twin in lockstep with external control, then this client (each scan of the PLC is one control step):

    twin serve singulate --plant kinematic --control external --endpoint opc.tcp://127.0.0.1:4840 &
    python examples/plc_gapping.py --endpoint opc.tcp://127.0.0.1:4840

Every scan reads the inputs (the outlet photo-eye, which parcel each slot holds and where it is), runs the
rule and writes the outputs (a twist per occupied slot), then steps the twin once, as a PLC in PLCSIM's
single-step mode would. The rule: every parcel heads for the outlet lane at the line speed, steering onto
its centre line and squaring up; a parcel closer than the gap behind any parcel further along stops and
waits (zero-pressure accumulation). The outlet photo-eye measures the gaps the rule achieved.
The twin's own coordinator plays no part: this is the program under test.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import math

from asyncua import Client, ua

NS = "urn:conveyor-twin"
SPEED = 0.6  # [m/s] line speed
GAP = 0.25  # [m] kept between a parcel's front and the rear of the one ahead
LANE_GAIN, HEADING_GAIN = 2.0, 3.0  # [1/s] steering onto the outlet lane's centre line, squaring up
LENGTH = 0.45  # [m] the longest parcel expected: a parcel's extent along the line, for the gap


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


def rule(poses: dict[int, tuple[float, float, float]], lane_y: float) -> dict[int, tuple[float, float, float]]:
    """Each parcel's parcel-frame twist (v_x, v_y, ω) from the parcels' world poses (x, y, θ) by id."""
    out = {}
    for pid, (x, y, theta) in poses.items():
        ahead = [px for other, (px, _, _) in poses.items() if other != pid and (px, other) > (x, pid)]
        blocked = any(px - x < LENGTH + GAP for px in ahead)
        vx_world = 0.0 if blocked else SPEED
        vy_world = 0.0 if blocked else max(-0.3, min(0.3, LANE_GAIN * (lane_y - y)))
        c, s = math.cos(theta), math.sin(theta)
        out[pid] = (c * vx_world + s * vy_world, -s * vx_world + c * vy_world, -HEADING_GAIN * theta)
    return out


async def main(endpoint: str) -> None:
    client = await connect(endpoint)
    try:
        idx = await client.get_namespace_index(NS)

        def node(path: str):
            return client.get_node(ua.NodeId(path, idx))

        conveyor, step = node("Conveyor"), node("Conveyor.Step")
        slots = len(await node("Commands").get_children())
        holding = [node(f"Commands.{j}.Parcel") for j in range(slots)]
        outlet = node("PhotoEyes.Outlet.Blocked")
        lane_y = 0.5 * sum(await client.read_values([node("PhotoEyes.Outlet.StartY"), node("PhotoEyes.Outlet.EndY")]))
        status = node("Conveyor.Status")
        was_blocked, cleared_at, gaps = False, None, []
        while await status.read_value() == "ready":
            parcel_in = await client.read_values(holding)  # the inputs of this scan
            occupied = [(j, pid) for j, pid in enumerate(parcel_in) if pid >= 0]
            pose_nodes = [node(f"Parcels.{pid}.{axis}") for _, pid in occupied for axis in ("X", "Y", "Theta")]
            values = await client.read_values(pose_nodes) if pose_nodes else []
            poses = {pid: tuple(values[3 * i : 3 * i + 3]) for i, (_, pid) in enumerate(occupied)}
            t = await node("Conveyor.SimTime").read_value()
            blocked = await outlet.read_value()
            if blocked and not was_blocked and cleared_at is not None:  # a front after a rear: the gap between
                gaps.append(SPEED * (t - cleared_at))
            if was_blocked and not blocked:
                cleared_at = t
            was_blocked = blocked
            twists = rule(poses, lane_y)  # the program
            nodes, variants = [], []
            for j, pid in occupied:  # the outputs of this scan
                for axis, value in zip(("Vx", "Vy", "Omega"), twists[pid], strict=True):
                    nodes.append(node(f"Commands.{j}.{axis}"))
                    variants.append(ua.Variant(float(value), ua.VariantType.Double))
            if nodes:
                await client.write_values(nodes, variants)
            await conveyor.call_method(step, ua.Variant(1, ua.VariantType.UInt32))
        delivered = await node("Metrics.Delivered").read_value()
        collisions = await node("Metrics.Collisions").read_value()
        held = await node("Metrics.HeldCommands").read_value()
        shortest = min(gaps) if gaps else math.nan
        print(
            f"delivered {delivered}, collisions {collisions}, stale commands {held}; outlet eye: {len(gaps)} gaps, "
            f"shortest {shortest:.3f} m at the line speed (rule: {GAP} m)"
        )
        await conveyor.call_method(node("Conveyor.Shutdown"))
    finally:
        with contextlib.suppress(Exception):  # the twin has shut down: nothing left to close
            await client.disconnect()


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--endpoint", default="opc.tcp://127.0.0.1:4840")
    asyncio.run(main(parser.parse_args().endpoint))
