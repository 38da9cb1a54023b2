"""A cell-level controller against the twin: a PLC program that sets every cell itself, over OPC UA.

Where `plc_gapping.py` writes each parcel's twist and lets the twin's allocation turn it into cell
setpoints, this client is the allocation too (cell-level control):

    twin serve conveyor --plant surface --control cells --endpoint opc.tcp://127.0.0.1:4842 &
    python examples/plc_cells.py --endpoint opc.tcp://127.0.0.1:4842

Each scan it reads the parcel's pose, picks a twist that brings it to a parking spot (a proportional law
on position and heading, within the line speed) and writes, for the cells under and around the parcel,
the velocity that twist gives each cell's centre as an angle and a speed (each cell turned the short way,
the speed signed to match); every other cell stops. Then it steps the twin once. It stops when the
parcel rests within 5 mm and 2° of the spot and prints where it is.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import math

import numpy as np
from asyncua import Client, ua

NS = "urn:conveyor-twin"
SPOT = (0.4, -0.3, math.pi / 2)  # where the parcel is parked: x, y [m], heading [rad]
SPEED = 0.3  # [m/s] the line speed
GAIN, TURN_GAIN = 1.5, 2.0  # [1/s] position and heading gains
REACH = 0.35  # [m] cells this close to the parcel's centre are driven
MAX_SCANS = 2000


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


def twist_to(pose: np.ndarray) -> np.ndarray:
    """World velocity (vx, vy) and turn rate towards SPOT, the speed within SPEED."""
    error = np.array(SPOT[:2]) - pose[:2]
    v = GAIN * error
    norm = float(np.hypot(*v))
    if norm > SPEED:
        v *= SPEED / norm
    turn = math.remainder(SPOT[2] - pose[2], 2 * math.pi)
    return np.array([v[0], v[1], TURN_GAIN * turn])


def cell_setpoints(centres: np.ndarray, angle: np.ndarray, pose: np.ndarray, twist: np.ndarray):
    """Angles and speeds for every cell: the rigid field of `twist` near the parcel, stopped elsewhere."""
    r = centres - pose[:2]
    velocity = twist[:2] + twist[2] * np.column_stack([-r[:, 1], r[:, 0]])
    near = np.hypot(r[:, 0], r[:, 1]) < REACH
    speed = np.hypot(velocity[:, 0], velocity[:, 1])
    heading = np.arctan2(velocity[:, 1], velocity[:, 0])
    turn = np.mod(heading - angle + 0.5 * np.pi, np.pi) - 0.5 * np.pi  # within ±90° of where the cell points
    new_angle = np.where(near & (speed > 1e-6), angle + turn, angle)
    signed = np.where(np.cos(new_angle - heading) >= 0.0, speed, -speed)
    return np.mod(new_angle + np.pi, 2 * np.pi) - np.pi, np.where(near, signed, 0.0)


async def main(endpoint: str) -> None:
    client = await connect(endpoint)
    try:
        idx = await client.get_namespace_index(NS)

        def node(path: str):
            return client.get_node(ua.NodeId(path, idx))

        centres = np.column_stack([await node(f"Cells.{axis}").read_value() for axis in ("X", "Y")])
        angle = np.zeros(len(centres))
        pose_nodes = [node(f"Parcels.0.{name}") for name in ("X", "Y", "Theta", "Vx", "Vy", "Omega")]
        commands = [node("Cells.AngleCommand"), node("Cells.SpeedCommand")]
        step = node("Conveyor.Step")
        scans = 0
        while scans < MAX_SCANS:
            state = np.array(await client.read_values(pose_nodes))
            pose, moving = state[:3], float(np.hypot(state[3], state[4]))
            off = float(np.hypot(*(np.array(SPOT[:2]) - pose[:2])))
            turned = abs(math.remainder(SPOT[2] - pose[2], 2 * math.pi))
            if off < 0.005 and turned < math.radians(2.0) and moving < 0.01:
                break
            angle, speed = cell_setpoints(centres, angle, pose, twist_to(pose))
            values = [ua.Variant(v.tolist(), ua.VariantType.Double) for v in (angle, speed)]
            await client.write_values(commands, values)
            await node("Conveyor").call_method(step, ua.Variant(1, ua.VariantType.UInt32))
            scans += 1
        print(
            f"parked after {scans} scans: {1e3 * off:.1f} mm and {math.degrees(turned):.1f} deg off, "
            f"moving at {1e3 * moving:.1f} mm/s"
        )
        await node("Conveyor").call_method(node("Conveyor.Shutdown"))
    finally:
        with contextlib.suppress(Exception):  # the twin has shut down: nothing left to close
            await client.disconnect()


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--endpoint", default="opc.tcp://127.0.0.1:4842")
    asyncio.run(main(parser.parse_args().endpoint))
