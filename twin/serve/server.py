"""`twin serve`'s server: the address space over an engine, stepped in lockstep by clients or by the clock.

Lockstep (PLCSIM's single step): simulated time advances only inside `Conveyor.Step(n)`, which returns
once the n steps are done and every node shows the state after them, so a client that reads, writes and
steps in turn is deterministic and as fast as both sides go. Realtime: the server steps itself every
Ts / rate seconds of wall-clock time (sleeping, then waiting out the last fraction of a millisecond so a
step starts on time) and reports how late each step began (Lag, JitterP50, JitterP99, Overruns).
SIGINT, SIGTERM or `Conveyor.Shutdown()` end serving; the caller then saves the run's files.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from asyncua import Server, ua

from twin.errors import TwinError
from twin.serve.address_space import AddressSpace, bad
from twin.serve.engine import Engine
from twin.serve.photo_eyes import Edge
from twin.serve.security import APP_URI, PasswordUsers, ReadOnlyAnonymous

SPIN = 0.002  # [s] the last part of a realtime wait spent polling the clock (asyncio's sleep wakes up to ~1 ms late)
SHUTDOWN_GRACE = 0.2  # [s] between refusing new work and closing the connections: a client may hang up itself
PACING_EVERY = 20  # realtime steps between updates of the jitter percentiles
IDLE = 0.02  # [s] between looks at a paused or finished realtime twin


@dataclass(frozen=True)
class ServeOptions:
    """How to serve: where, lockstep or realtime (at `rate` × wall-clock time), who controls, who may connect."""

    host: str
    port: int
    realtime: bool = False
    rate: float = 1.0
    users: dict[str, str] | None = None
    cert: Path | None = None
    key: Path | None = None

    @property
    def endpoint(self) -> str:
        return f"opc.tcp://{self.host}:{self.port}"


class Runner:
    """The Conveyor object's methods and the realtime clock, over one engine and its address space."""

    def __init__(self, engine: Engine, options: ServeOptions) -> None:
        self.engine, self.options = engine, options
        self.space: AddressSpace | None = None
        self.closing = asyncio.Event()
        self.running = asyncio.Event()  # realtime: the clock runs; lockstep: steps are accepted
        self.running.set()
        self.lateness: list[float] = []  # [s] how late each realtime step began
        self.overruns = 0
        self.epoch = 0  # Resets so far: the realtime clock starts a new schedule on each
        self._lock = asyncio.Lock()  # one step (or reset) at a time, whichever client asks

    # --- the Conveyor methods ---

    async def step(self, n: int) -> float | ua.StatusCode:
        refused = self._refused()
        if refused is not None:
            return refused
        if self.options.realtime or not self.running.is_set():
            return bad(ua.StatusCodes.BadInvalidState)  # the clock steps a realtime twin; a stopped one stays
        async with self._lock:
            edges: list[Edge] = []
            for _ in range(n):
                if self.engine.done:
                    break
                edges += self.engine.step()
            await self._published(edges)
        return self.engine.sim_time

    async def start(self) -> ua.StatusCode:
        refused = self._refused()
        if refused is None:
            self.running.set()
            await self._status()
        return refused or ua.StatusCode()

    async def stop(self) -> ua.StatusCode:
        refused = self._refused()
        if refused is None:
            self.running.clear()
            await self._status()
        return refused or ua.StatusCode()

    async def reset(self) -> ua.StatusCode:
        if self.closing.is_set():
            return bad(ua.StatusCodes.BadShutdown)
        async with self._lock:
            self.engine.reset()
            self.lateness, self.overruns = [], 0
            self.epoch += 1  # a realtime schedule starts again
            await self._published([])
        return ua.StatusCode()

    async def shutdown(self) -> ua.StatusCode:
        self.closing.set()
        return ua.StatusCode()

    def _refused(self) -> ua.StatusCode | None:
        if self.closing.is_set():
            return bad(ua.StatusCodes.BadShutdown)
        if self.engine.done:
            return bad(ua.StatusCodes.BadInvalidState)
        return None

    # --- the values clients see ---

    async def _published(self, edges: list[Edge]) -> None:
        space = self.space
        assert space is not None
        await space.publish()
        await space.edges(edges)
        await self._status()

    def status(self) -> str:
        episode = self.engine.episode
        if self.closing.is_set():
            return "shutdown"
        if not episode.outcome.ok:
            return "fault"
        if episode.done:
            return "finished"
        if not self.running.is_set():
            return "stopped"
        return "running" if self.options.realtime else "ready"

    async def _status(self) -> None:
        space = self.space
        assert space is not None
        await space.set("Conveyor.Status", self.status())
        await space.set("Conveyor.Detail", self.engine.episode.outcome.detail)

    def pacing(self) -> dict[str, float | int]:
        """The realtime pacing so far: step start lateness p50, p99 and max [ms], overruns, steps."""
        late = 1e3 * np.asarray(self.lateness) if self.lateness else np.zeros(1)
        return {
            "steps": len(self.lateness),
            "lag_ms": float(late[-1]),
            "jitter_p50_ms": float(np.percentile(late, 50)),
            "jitter_p99_ms": float(np.percentile(late, 99)),
            "lateness_max_ms": float(late.max()),
            "overruns": self.overruns,
        }

    async def _show_pacing(self) -> None:
        space = self.space
        assert space is not None
        figures = self.pacing()
        await space.set("Conveyor.Lag", figures["lag_ms"])
        await space.set("Conveyor.JitterP50", figures["jitter_p50_ms"])
        await space.set("Conveyor.JitterP99", figures["jitter_p99_ms"])
        await space.set("Conveyor.Overruns", self.overruns)

    async def pace(self) -> None:
        """Realtime: a step every Ts / rate seconds while running, until serving ends.

        The schedule starts again (from the step reached) after a pause, a finished episode or a Reset,
        so a step is never made up for; only its lateness counts.
        """
        period = self.engine.ts / self.options.rate
        anchor: float | None = None
        base, epoch = 0, self.epoch
        while not self.closing.is_set():
            if not self.running.is_set() or self.engine.done:
                anchor = None
                await asyncio.sleep(IDLE)
                continue
            if anchor is None or epoch != self.epoch:
                anchor, base, epoch = time.perf_counter(), self.engine.episode.k, self.epoch
            target = anchor + (self.engine.episode.k - base) * period
            wait = target - time.perf_counter()
            if wait > SPIN:
                await asyncio.sleep(wait - SPIN)
            while time.perf_counter() < target:
                pass
            if not self.running.is_set() or self.closing.is_set() or epoch != self.epoch or self.engine.done:
                continue
            late = time.perf_counter() - target
            self.lateness.append(late)
            self.overruns += late > period
            async with self._lock:
                edges = self.engine.step()
                await self._published(edges)
            if len(self.lateness) % PACING_EVERY == 0 or self.engine.done:
                await self._show_pacing()


async def serve(engine: Engine, options: ServeOptions, *, ready: Callable[[str], None]) -> Runner:
    """Serve `engine` until SIGINT, SIGTERM or Shutdown(); `ready(endpoint)` once clients can connect."""
    logging.getLogger("asyncua").setLevel(logging.ERROR)  # a client dropping its connection is no error of ours
    server = Server(user_manager=PasswordUsers(options.users) if options.users else None)  # type: ignore[arg-type]
    await server.init()
    server.set_endpoint(options.endpoint)
    server.set_server_name("Conveyor Twin")
    await server.set_application_uri(APP_URI)
    if options.cert is not None and options.key is not None:
        await server.load_certificate(str(options.cert))
        await server.load_private_key(str(options.key))
        policies = [ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt]
    else:
        policies = [ua.SecurityPolicyType.NoSecurity]
    ruleset = ReadOnlyAnonymous() if options.users else None
    server.set_security_policy(policies, permission_ruleset=ruleset)  # type: ignore[arg-type]
    if options.users:
        server.set_identity_tokens([ua.AnonymousIdentityToken, ua.UserNameIdentityToken])
    runner = Runner(engine, options)
    runner.space = await AddressSpace.build(server, engine, runner, mode="realtime" if options.realtime else "lockstep")
    await runner._status()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, runner.closing.set)
    try:
        try:
            await server.start()
        except OSError as exc:
            raise TwinError(f"--endpoint {options.endpoint}: cannot listen there ({exc.strerror or exc})") from None
        ready(options.endpoint)
        clock = asyncio.create_task(runner.pace()) if options.realtime else None
        await runner.closing.wait()
        runner.space.guards.closed = True
        await runner._status()
        await asyncio.sleep(SHUTDOWN_GRACE)
        if clock is not None:
            clock.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await clock
            await runner._show_pacing()
        await server.stop()
    finally:
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.remove_signal_handler(sig)
    return runner


def pacing_metrics(runner: Runner) -> dict[str, Any]:
    """What metrics.json's `serve` entry holds: the mode, and for realtime the pacing achieved."""
    options = runner.options
    figures: dict[str, Any] = {"mode": "realtime" if options.realtime else "lockstep", "endpoint": options.endpoint}
    if options.realtime:
        figures.update(rate=options.rate, **runner.pacing())
    return figures
