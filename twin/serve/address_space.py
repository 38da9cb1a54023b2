"""The served twin's OPC UA address space under namespace `urn:conveyor-twin`, and the checks on what clients write.

Nodes have string ids that spell their browse path (`ns=<urn:conveyor-twin>;s=Parcels.3.X`), so a PLC
programmer can address a tag without browsing. Every value carries its engineering unit (the
`EngineeringUnits` property, UNECE codes). What a client writes goes through `GuardedAttributes` first:
a wrong type, a value out of range or an order that cannot apply now gets a Bad status code for that
item (and nothing changes), the rest is applied to the engine at the next step.
"""

from __future__ import annotations

import math
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from asyncua import Node, Server, ua
from asyncua.common.manage_nodes import delete_nodes
from asyncua.crypto.permission_rules import User, UserRole
from asyncua.server.address_space import AttributeService
from asyncua.server.event_generator import EventGenerator

from twin.serve.commands import AXES
from twin.serve.engine import Engine
from twin.serve.photo_eyes import Edge

if TYPE_CHECKING:
    from asyncua.server.internal_server import InternalServer

NAMESPACE = "urn:conveyor-twin"
V = ua.VariantType
UNITS = {"m": "MTR", "rad": "C81", "m/s": "MTS", "rad/s": "2A", "s": "SEC", "ms": "C26", "kg": "KGM", "1/h": "H10"}
MAX_STEPS_PER_CALL = 100_000  # Step(n): a larger n would hold every other client for too long


def bad(code: int) -> ua.StatusCode:
    """The status code `code` (a `ua.StatusCodes` member) as asyncua's typed StatusCode."""
    return ua.StatusCode(ua.UInt32(code))


def _unit(symbol: str) -> ua.EUInformation:
    """The UNECE unit `symbol` as OPC UA's EUInformation (UnitId: the common code's bytes)."""
    code = UNITS[symbol]
    unit_id = int.from_bytes(code.encode(), "big")
    return ua.EUInformation(
        NamespaceUri="http://www.opcfoundation.org/UA/units/un/cefact",
        UnitId=unit_id,
        DisplayName=ua.LocalizedText(symbol),
        Description=ua.LocalizedText(symbol),
    )


@dataclass(frozen=True)
class Guard:
    """What a writable node accepts: its variant type, a check of the value (a Bad code, or None), what applies it."""

    vtype: ua.VariantType
    check: Callable[[Any], ua.StatusCode | None]
    apply: Callable[[Any], None]
    array: bool = False  # a one-dimensional array of vtype (the whole array written at once), not a scalar


class GuardedAttributes(AttributeService):
    """The server's attribute service with every write to a guarded node checked, item by item, before it lands."""

    def __init__(self, iserver: InternalServer) -> None:
        super().__init__(iserver.aspace)
        self.guards: dict[ua.NodeId, Guard] = {}
        self.closed = False  # shutting down: every write refused

    async def write(self, params: ua.WriteParameters, user: User = User(role=UserRole.Admin)) -> list[ua.StatusCode]:  # noqa: B008
        results = []
        for item in params.NodesToWrite:
            if item.NodeId not in self._aspace:
                results.append(bad(ua.StatusCodes.BadNodeIdUnknown))
                continue
            guard = self.guards.get(item.NodeId)
            if guard is None or item.AttributeId != ua.AttributeIds.Value:
                code = ua.StatusCodes.BadNotWritable if guard is not None else None
                results.append(bad(code) if code else (await self._one(item, user)))
                continue
            refusal = self._refusal(guard, item.Value)
            if refusal is not None:
                results.append(refusal)
                continue
            status = await self._one(item, user)
            if status.is_good():
                guard.apply(item.Value.Value.Value)
            results.append(status)
        return results

    def _refusal(self, guard: Guard, value: ua.DataValue | None) -> ua.StatusCode | None:
        if self.closed:
            return bad(ua.StatusCodes.BadShutdown)
        variant = None if value is None else value.Value
        if variant is None or variant.VariantType != guard.vtype or variant.is_array != guard.array:
            return bad(ua.StatusCodes.BadTypeMismatch)
        return guard.check(variant.Value)

    async def _one(self, item: ua.WriteValue, user: User) -> ua.StatusCode:
        return (await super().write(ua.WriteParameters(NodesToWrite=[item]), user))[0]


def _double_in(lo: float, hi: float) -> Callable[[Any], ua.StatusCode | None]:
    def check(value: Any) -> ua.StatusCode | None:
        return None if math.isfinite(value) and lo <= value <= hi else bad(ua.StatusCodes.BadOutOfRange)

    return check


def _doubles_in(count: int, lo: float, hi: float) -> Callable[[Any], ua.StatusCode | None]:
    """An array write's check: `count` finite values within [lo, hi]."""

    def check(values: Any) -> ua.StatusCode | None:
        if not isinstance(values, list) or len(values) != count:
            return bad(ua.StatusCodes.BadIndexRangeInvalid)
        if not all(isinstance(v, float) and math.isfinite(v) and lo <= v <= hi for v in values):
            return bad(ua.StatusCodes.BadOutOfRange)
        return None

    return check


class Controls(Protocol):
    """What the Conveyor object's methods do (the runner in `twin.serve.server` answers them)."""

    async def start(self) -> ua.StatusCode: ...
    async def stop(self) -> ua.StatusCode: ...
    async def reset(self) -> ua.StatusCode: ...
    async def step(self, n: int) -> float | ua.StatusCode: ...
    async def shutdown(self) -> ua.StatusCode: ...


class AddressSpace:
    """The nodes of one served twin and their values, written after every step (`publish`)."""

    def __init__(self, server: Server, engine: Engine, idx: int, guards: GuardedAttributes) -> None:
        self.server, self.engine, self.idx, self.guards = server, engine, idx, guards
        self.values: dict[str, Any] = {}  # node id string -> the value last written (only changes are written)
        self.vtypes: dict[str, ua.VariantType] = {}
        self.eyes: EventGenerator | None = None

    def nid(self, path: str) -> ua.NodeId:
        return ua.NodeId(ua.String(path), ua.Int16(self.idx))

    @classmethod
    async def build(cls, server: Server, engine: Engine, controls: Controls, *, mode: str) -> AddressSpace:
        """Register the namespace, make every node, hook the guarded writes into the server."""
        idx = await server.register_namespace(NAMESPACE)
        iserver = server.iserver
        guards = GuardedAttributes(iserver)
        iserver.attribute_service = guards
        space = cls(server, engine, idx, guards)
        await space._make(controls, mode)
        await space.publish()
        return space

    async def _var(
        self, parent: Node, path: str, value: Any, vtype: ua.VariantType, unit: str = "", doc: str = ""
    ) -> Node:
        name = path.rsplit(".", 1)[-1]
        node = await parent.add_variable(self.nid(path), ua.QualifiedName(name, self.idx), ua.Variant(value, vtype))
        if unit:
            await node.add_property(
                self.nid(f"{path}.EngineeringUnits"), "EngineeringUnits", _unit(unit), V.ExtensionObject
            )
        if doc:
            await node.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(ua.LocalizedText(doc))))
        self.values[path], self.vtypes[path] = value, vtype
        return node

    async def _object(self, parent: Node, path: str) -> Node:
        return await parent.add_object(self.nid(path), ua.QualifiedName(path.rsplit(".", 1)[-1], self.idx))

    async def _writable(
        self, parent: Node, path: str, value: Any, vtype: ua.VariantType, guard: Guard, **kw: str
    ) -> None:
        node = await self._var(parent, path, value, vtype, **kw)
        await node.set_writable()
        self.guards.guards[self.nid(path)] = guard

    async def _make(self, controls: Controls, mode: str) -> None:
        engine, s = self.engine, self.engine.setup.scenario
        objects = self.server.nodes.objects
        conveyor = await self._object(objects, "Conveyor")
        await self._var(conveyor, "Conveyor.Status", "ready", V.String, doc="ready|running|stopped|finished|fault")
        await self._var(conveyor, "Conveyor.Mode", mode, V.String, doc="lockstep or realtime")
        await self._var(conveyor, "Conveyor.Control", engine.control, V.String, doc="internal|external|cells")
        await self._var(conveyor, "Conveyor.Scenario", s.name, V.String)
        await self._var(conveyor, "Conveyor.Ts", engine.ts, V.Double, "s", "the control step")
        await self._var(conveyor, "Conveyor.SimTime", 0.0, V.Double, "s", "simulated time at the next step")
        await self._var(conveyor, "Conveyor.StepCount", 0, V.Int64, doc="control steps done")
        await self._var(conveyor, "Conveyor.OnSurface", [], V.Int32, doc="ids of the parcels on the surface")
        await self._var(conveyor, "Conveyor.Detail", "", V.String, doc="why the run ended or stopped")
        for name, doc in (("Lag", "how late the last step began"), ("JitterP50", ""), ("JitterP99", "")):
            await self._var(conveyor, f"Conveyor.{name}", 0.0, V.Double, "ms", doc or "step start lateness")
        await self._var(conveyor, "Conveyor.Overruns", 0, V.Int64, doc="realtime steps begun a period late")
        in_n = ua.Argument(Name="n", DataType=ua.NodeId(ua.Int32(ua.ObjectIds.UInt32)), ValueRank=-1)
        out_t = ua.Argument(Name="SimTime", DataType=ua.NodeId(ua.Int32(ua.ObjectIds.Double)), ValueRank=-1)

        async def step(parent: ua.NodeId, *args: ua.Variant) -> Any:
            if len(args) != 1 or args[0].VariantType not in (V.UInt32, V.Int32, V.UInt64, V.Int64):
                return bad(ua.StatusCodes.BadInvalidArgument)
            n = int(args[0].Value)
            if not 1 <= n <= MAX_STEPS_PER_CALL:
                return bad(ua.StatusCodes.BadOutOfRange)
            got = await controls.step(n)
            return got if isinstance(got, ua.StatusCode) else [ua.Variant(got, V.Double)]

        await conveyor.add_method(self.nid("Conveyor.Step"), ua.QualifiedName("Step", self.idx), step, [in_n], [out_t])
        for name, action in (
            ("Start", controls.start),
            ("Stop", controls.stop),
            ("Reset", controls.reset),
            ("Shutdown", controls.shutdown),
        ):
            await conveyor.add_method(self.nid(f"Conveyor.{name}"), ua.QualifiedName(name, self.idx), _no_args(action))
        if engine.flow is not None:
            await self._make_flow_rate(conveyor)
        self.parcel_folder = await self._object(objects, "Parcels")
        self.parcel_nodes: dict[int, Node] = {}
        await self._sync_parcels()
        await self._make_eyes(objects)
        await self._make_cells(objects)
        if engine.control == "external":
            await self._make_commands(objects)
        metrics = await self._object(objects, "Metrics")
        await self._var(metrics, "Metrics.RmsPos", 0.0, V.Double, "m", "RMS position error so far")
        for name, doc in (
            ("SolverFailures", "failed solves (internal control)"),
            ("Delivered", "parcels delivered (a flow)"),
            ("Collisions", "parcel collisions (a flow)"),
            ("HeldCommands", "steps a parcel (external) or the cells (cells) ran on a stale command"),
            ("WatchdogTrips", "times a watchdog stopped a slot (external) or the cells (cells)"),
        ):
            await self._var(metrics, f"Metrics.{name}", 0, V.Int64, doc=doc)
        await self._var(metrics, "Metrics.RealTimeFactor", 0.0, V.Double, doc="simulated over wall time spent stepping")

    async def _make_flow_rate(self, conveyor: Node) -> None:
        """`Conveyor.FlowRate`: a flow's arrival rate, which an order changes for the parcels still to come."""

        def check(value: Any) -> ua.StatusCode | None:
            live = self.engine.flow
            assert live is not None  # made for a flow only
            if self.engine.done:
                return bad(ua.StatusCodes.BadInvalidState)  # the run is over: nothing is still to come
            why = live.why_not_rate(float(value)) if math.isfinite(value) else "not finite"
            if why is None:
                return None
            full = "flow.pool" in why  # a rate the parcel slots cannot carry
            return bad(ua.StatusCodes.BadResourceUnavailable if full else ua.StatusCodes.BadOutOfRange)

        def order(value: Any) -> None:
            engine = self.engine
            assert engine.flow is not None
            engine.flow.set_rate(float(value), engine.episode.k)

        guard = Guard(V.Double, check, order)
        rate = self.engine.setup.scenario.flow.rate
        doc = "arrivals per hour; a write orders the parcels still to come to arrive at it"
        await self._writable(conveyor, "Conveyor.FlowRate", float(rate), V.Double, guard, unit="1/h", doc=doc)

    def _parcel_list(self) -> list[tuple[int, tuple[float, ...], float, int]]:
        """(id, size, mass, exit) of every parcel of the run: a flow's stream (a rate order grows it), or its slots."""
        setup = self.engine.setup
        if setup.flow is not None:
            return [(a.id, a.size, a.mass, a.exit) for a in setup.flow.arrivals]
        # a mesh parcel has no box edges: its footprint's extent instead
        return [(j, tuple(np.ptp(shape.footprint, axis=0)), shape.mass, -1) for j, shape in enumerate(setup.shapes)]

    async def _sync_parcels(self) -> None:
        """A node per parcel of the run: new parcels (a rate order's) get theirs, a Reset's stream drops the rest.

        Ids run 0 … n − 1, so the nodes are the run's as long as there are as many (every step's check).
        """
        if len(self.parcel_nodes) == len(self.engine.setup.parcel_shapes):
            return
        wanted = {pid: (size, mass, exit_) for pid, size, mass, exit_ in self._parcel_list()}
        gone = [p for p in self.parcel_nodes if p not in wanted]
        if gone:
            await self._delete([self.parcel_nodes.pop(pid) for pid in gone])
            prefixes = tuple(f"Parcels.{pid}." for pid in gone)
            for path in [path for path in self.values if path.startswith(prefixes)]:
                del self.values[path], self.vtypes[path]
                self.guards.guards.pop(self.nid(path), None)
        for pid, (size, mass, exit_) in wanted.items():
            if pid not in self.parcel_nodes:
                self.parcel_nodes[pid] = await self._make_parcel(pid, size, mass, exit_)

    async def _delete(self, nodes: list[Node]) -> None:
        """Delete `nodes` and everything under them, and every reference to them, in one pass over the space.

        (asyncua's own removal of the references scans the whole address space once per node deleted:
        seconds for a few parcels.)
        """
        deleted, _ = await delete_nodes(self.server.iserver.isession, nodes, True, False)
        ids = {n.nodeid for n in deleted}
        aspace = self.server.iserver.aspace
        for key in list(aspace.keys()):
            data = aspace[key]
            data.references[:] = [ref for ref in data.references if ref.NodeId not in ids]

    async def _make_parcel(self, pid: int, size: tuple[float, ...], mass: float, exit_: int) -> Node:
        base = f"Parcels.{pid}"
        node = await self._object(self.parcel_folder, base)
        for name, unit in (("X", "m"), ("Y", "m"), ("Theta", "rad"), ("Vx", "m/s"), ("Vy", "m/s"), ("Omega", "rad/s")):
            await self._var(node, f"{base}.{name}", 0.0, V.Double, unit)
        doc = "coming|waiting|on_surface|delivered|lost|rejected|cancelled"
        await self._var(node, f"{base}.Status", "", V.String, doc=doc)
        await self._var(node, f"{base}.Slot", -1, V.Int32, doc="the parcel slot it holds (-1: none)")
        await self._var(node, f"{base}.Length", float(size[0]), V.Double, "m")
        await self._var(node, f"{base}.Width", float(size[1]), V.Double, "m")
        await self._var(node, f"{base}.Mass", float(mass), V.Double, "kg")

        def check(value: Any) -> ua.StatusCode | None:
            live = self.engine.flow
            if live is None:  # a tracking scenario has no exits
                return bad(ua.StatusCodes.BadNotSupported)
            if self.engine.done:
                return bad(ua.StatusCodes.BadInvalidState)  # the run is over: its log is final
            why = live.why_not_route(pid, int(value))
            if why is None:
                return None
            return bad(ua.StatusCodes.BadOutOfRange if why.startswith("exit") else ua.StatusCodes.BadInvalidState)

        def route(value: Any) -> None:
            live = self.engine.flow
            assert live is not None  # checked first
            live.route(pid, int(value))

        guard = Guard(V.Int32, check, route)
        await self._writable(node, f"{base}.TargetExit", int(exit_), V.Int32, guard, doc="the exit it goes to")
        return node

    async def _make_eyes(self, objects: Node) -> None:
        folder = await self._object(objects, "PhotoEyes")
        for eye in self.engine.eyes.eyes:
            node = await self._object(folder, f"PhotoEyes.{eye.name}")
            await self._var(node, f"PhotoEyes.{eye.name}.Blocked", False, V.Boolean)
            await self._var(node, f"PhotoEyes.{eye.name}.Edges", 0, V.Int64, doc="state changes so far")
            for name, value in (
                ("StartX", eye.start[0]),
                ("StartY", eye.start[1]),
                ("EndX", eye.end[0]),
                ("EndY", eye.end[1]),
            ):
                await self._var(node, f"PhotoEyes.{eye.name}.{name}", float(value), V.Double, "m")
        event_type = await self.server.create_custom_event_type(
            self.idx,
            "PhotoEyeEdgeEventType",
            ua.ObjectIds.BaseEventType,
            [("Eye", V.String), ("Blocked", V.Boolean), ("SimTime", V.Double)],
        )
        await folder.set_event_notifier([ua.EventNotifier.SubscribeToEvents])
        self.eyes = await self.server.get_event_generator(event_type, folder.nodeid)

    async def _make_cells(self, objects: Node) -> None:
        """The cells: where they are, what the last step drove; with --control cells, their setpoints to write."""
        engine = self.engine
        cells, layout, commands = await self._object(objects, "Cells"), engine.setup.layout, engine.cells
        await self._var(cells, "Cells.Count", commands.count, V.Int32, doc="cells on the surface (array length)")
        for axis, name in enumerate(("X", "Y")):
            await self._var(cells, f"Cells.{name}", layout.centers[:, axis].tolist(), V.Double, "m", "cell centres")
        await self._var(cells, "Cells.Steers", commands.steers.tolist(), V.Boolean, doc="whether each cell steers")
        await self._var(cells, "Cells.Driven", [], V.Int32, doc="indices of the cells driven in the last step")
        await self._var(cells, "Cells.Setpoint", [], V.Double, "m/s", "commanded surface speed of each driven cell")
        await self._var(cells, "Cells.Measured", [], V.Double, "m/s", "achieved surface speed of each driven cell")
        if engine.control != "cells":
            return
        n, top = commands.count, commands.speed_max
        # late bound, as every guard: a Reset gives the engine new command holders
        speed = Guard(V.Double, _doubles_in(n, -top, top), lambda v: self.engine.cells.write_speed(v), array=True)
        doc = "cell-level control: every cell's signed top-surface speed along its angle"
        await self._writable(cells, "Cells.SpeedCommand", commands.speed.tolist(), V.Double, speed, unit="m/s", doc=doc)
        if commands.steers.any():
            turns = _doubles_in(n, -2.0 * math.pi, 2.0 * math.pi)
            angle = Guard(V.Double, turns, lambda v: self.engine.cells.write_angle(v), array=True)
            doc = "cell-level control: every cell's steering angle (a cell that cannot steer keeps its own)"
            now = commands.angle.tolist()
            await self._writable(cells, "Cells.AngleCommand", now, V.Double, angle, unit="rad", doc=doc)
        await self._var(cells, "Cells.Held", 0, V.Int64, doc="steps run on stale setpoints")
        await self._var(cells, "Cells.Stopped", False, V.Boolean, doc="the watchdog holds every cell stopped")

    async def _make_commands(self, objects: Node) -> None:
        folder = await self._object(objects, "Commands")
        cfg = self.engine.setup.scenario.controller
        limits = (cfg.v_max, cfg.v_max, cfg.omega_max)
        units = ("m/s", "m/s", "rad/s")
        for j in range(self.engine.task.slots):
            base = f"Commands.{j}"
            node = await self._object(folder, base)
            for axis, name in enumerate(AXES):

                def apply(value: Any, j: int = j, axis: int = axis) -> None:
                    self.engine.commands.write(j, axis, float(value))

                guard = Guard(V.Double, _double_in(-limits[axis], limits[axis]), apply)
                await self._writable(node, f"{base}.{name}", 0.0, V.Double, guard, unit=units[axis])
            await self._var(node, f"{base}.Parcel", -1, V.Int32, doc="the parcel this slot holds (-1: none)")
            await self._var(node, f"{base}.Held", 0, V.Int64, doc="steps run on a stale command")
            await self._var(node, f"{base}.Stopped", False, V.Boolean, doc="the watchdog holds its drives stopped")

    async def set(self, path: str, value: Any) -> None:
        """Write `path`'s value if it changed (a client's subscription hears of changes only)."""
        if isinstance(value, np.ndarray):
            value = value.tolist()
        if self.values.get(path) == value:
            return
        self.values[path] = value
        variant = ua.Variant(value, self.vtypes[path])
        await self.server.write_attribute_value(self.nid(path), ua.DataValue(variant))

    async def publish(self) -> None:
        """Every node's value from the engine's state after its last step."""
        engine = self.engine
        episode, obs = engine.episode, engine.obs
        await self.set("Conveyor.SimTime", engine.sim_time)
        await self.set("Conveyor.StepCount", episode.k)
        await self.set("Conveyor.OnSurface", [int(i) for i in obs.ids])
        if engine.flow is not None:
            await self.set("Conveyor.FlowRate", float(engine.flow.rate))
        await self._sync_parcels()
        await self._publish_parcels()
        log = episode.plant.log
        if log.driven:
            await self.set("Cells.Driven", [int(i) for i in log.driven[-1]])
            await self.set("Cells.Setpoint", np.hypot(*np.asarray(log.commanded[-1]).T).tolist())
            await self.set("Cells.Measured", np.hypot(*np.asarray(log.achieved[-1]).T).tolist())
        if engine.control == "cells":
            cells = engine.cells
            await self.set("Cells.SpeedCommand", cells.speed.tolist())  # what the cells hold (zeros after a Reset)
            if cells.steers.any():
                await self.set("Cells.AngleCommand", cells.angle.tolist())
            await self.set("Cells.Held", cells.held)
            await self.set("Cells.Stopped", cells.stopped)
            await self.set("Metrics.HeldCommands", cells.held)
            await self.set("Metrics.WatchdogTrips", cells.trips)
        elif engine.control == "external":
            cmds = engine.commands
            stopped = cmds.stopped()
            held_in = {int(j): pid for j, pid in zip(obs.active.tolist(), obs.ids, strict=True)}
            for j in range(engine.task.slots):
                await self.set(f"Commands.{j}.Parcel", held_in.get(j, -1))
                await self.set(f"Commands.{j}.Held", int(cmds.held[j]))
                await self.set(f"Commands.{j}.Stopped", bool(stopped[j]))
            await self.set("Metrics.HeldCommands", int(cmds.held.sum()))
            await self.set("Metrics.WatchdogTrips", int(cmds.trips.sum()))
        await self.set("Metrics.RmsPos", engine.rms_pos)
        await self.set("Metrics.SolverFailures", engine.solver_failures)
        await self.set("Metrics.RealTimeFactor", engine.sim_time / engine.wall if engine.wall > 0 else 0.0)
        flow = engine.flow
        if flow is not None:
            await self.set("Metrics.Delivered", len(flow.log.deliveries))
            await self.set("Metrics.Collisions", len(flow.log.events))
        for i, eye in enumerate(engine.eyes.eyes):
            await self.set(f"PhotoEyes.{eye.name}.Blocked", bool(engine.eyes.blocked[i]))

    async def _publish_parcels(self) -> None:
        engine, obs = self.engine, self.engine.obs
        flow = engine.flow
        slot_of = {pid: int(j) for j, pid in zip(obs.active.tolist(), obs.ids, strict=True)}
        if flow is not None:
            coming = {a.id for a in flow.pending}
            for rec in flow.log.records:
                status = "coming" if rec.id in coming else rec.status
                await self.set(f"Parcels.{rec.id}.Status", status)
                await self.set(f"Parcels.{rec.id}.TargetExit", rec.target_exit)
                if rec.id not in slot_of:
                    await self.set(f"Parcels.{rec.id}.Slot", -1)
        else:
            status = "on_surface" if not engine.done else str(engine.episode.outcome.status)
            for pid in range(engine.task.slots):
                await self.set(f"Parcels.{pid}.Status", status)
        for pid, j in slot_of.items():
            base = f"Parcels.{pid}"
            await self.set(f"{base}.Slot", j)
            for name, value in zip(("X", "Y", "Theta", "Vx", "Vy", "Omega"), obs.measured[j].tolist(), strict=True):
                await self.set(f"{base}.{name}", value)

    async def edges(self, edges: list[Edge]) -> None:
        """Each photo-eye edge as an event (its simulated time in SimTime) and in the eye's edge count."""
        gen = self.eyes
        for edge in edges:
            path = f"PhotoEyes.{edge.eye}.Edges"
            await self.set(path, int(self.values[path]) + 1)
            if gen is not None:
                event: Any = gen.event
                event.Eye, event.Blocked, event.SimTime = edge.eye, edge.blocked, edge.t
                event.Severity = 100
                await gen.trigger(message=f"{edge.eye} {'blocked' if edge.blocked else 'clear'} at {edge.t:.3f} s")


def _no_args(action: Callable[[], Awaitable[ua.StatusCode]]) -> Callable[..., Awaitable[ua.StatusCode]]:
    async def call(parent: ua.NodeId, *args: ua.Variant) -> ua.StatusCode:
        if args:
            return bad(ua.StatusCodes.BadTooManyArguments)
        return await action()

    return call
