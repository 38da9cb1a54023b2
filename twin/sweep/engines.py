"""Where sweep variants run: a process pool on this machine, or a Dask cluster.

An engine takes the jobs and yields (variant, metrics) as runs finish. Ctrl-C or SIGTERM stops
handing out new jobs and stops the running ones at their next step (their outputs kept); a variant
that never started is not yielded, so the same command later runs it.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from twin.errors import TwinError
from twin.interrupt import STOP, Interrupted, catching_stops, die_with_parent
from twin.sweep.spec import Variant


@dataclass(frozen=True)
class Job:
    """What a worker needs to run one variant."""

    variant: Variant
    base: str
    overrides: list[str]
    out_dir: str


Engine = Callable[[list[Job], bool], Iterator[tuple[Variant, dict[str, Any]]]]


def run_variant(base: str, overrides: list[str], out_dir: str, keep_rrd: bool) -> dict[str, Any] | None:
    """Run one variant into `out_dir` and return its metrics, or its error; None if a stop came first.

    Top-level and plain-argument so a process pool or a Dask worker can call it. The stop handler
    covers the save too, so a stop while the files are written does not cut them short.
    """
    import twin

    with catching_stops():
        if _STOP_RELAY is not None and _STOP_RELAY.is_set():
            return None  # the sweep was stopped before this variant started
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", twin.TwinWarning)  # they are in the metrics' warnings
                result = twin.run(twin.load_scenario(base, overrides))
            twin.save(result, Path(out_dir), rrd=keep_rrd)
            return result.metrics
        except Interrupted:
            return None  # stopped before it ran: not a result, the next sweep runs it
        except Exception as exc:
            return {"status": "error", "status_detail": f"{type(exc).__name__}: {exc}".splitlines()[0]}


_STOP_RELAY: Any = None  # in a pool worker: the sweep's event that says "stop" (see _pool_worker)


def _pool_worker(stop: Any, now: Any) -> None:
    """Set up a pool worker: its own process group, signals only through the sweep's events.

    A terminal's Ctrl-C then reaches the sweep alone, and a SIGTERM to the sweep (docker, systemd)
    stops the workers as well: the sweep sets `stop` (a run ends at its next step and is saved),
    then `now` on a second signal (a run ends at once). Between runs the worker ignores signals.
    """
    global _STOP_RELAY
    _STOP_RELAY = stop
    os.setpgrp()
    die_with_parent()  # outside the sweep's process group, a killed sweep must not leave it running
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, signal.SIG_IGN)
    threading.Thread(target=_relay, args=(stop, now), daemon=True).start()


def _relay(stop: Any, now: Any) -> None:
    """Turn each event into a SIGTERM to this worker, which `catching_stops` handles during a run."""
    for event in (stop, now):
        event.wait()
        os.kill(os.getpid(), signal.SIGTERM)


def local_engine(workers: int) -> Engine:
    """A process pool on this machine (`--engine local`)."""
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    def engine(jobs: list[Job], keep_rrd: bool) -> Iterator[tuple[Variant, dict]]:
        context = multiprocessing.get_context()
        stop, now = context.Event(), context.Event()
        pool = ProcessPoolExecutor(
            max_workers=max(1, min(workers, len(jobs))), initializer=_pool_worker, initargs=(stop, now)
        )
        try:
            futures = {pool.submit(run_variant, j.base, j.overrides, j.out_dir, keep_rrd): j.variant for j in jobs}
            pending = set(futures)
            while pending:
                done, pending = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
                for future in done:
                    metrics = None if future.cancelled() else future.result()
                    if metrics is not None:
                        yield futures[future], metrics
                if STOP.requested and not stop.is_set():
                    stop.set()
                    for future in pending:
                        future.cancel()
        except KeyboardInterrupt:  # the second signal: the workers stop at once too
            now.set()
            raise
        finally:
            stop.set()
            pool.shutdown(wait=True, cancel_futures=True)

    return engine


def dask_engine(workers: int, scheduler: str | None) -> Engine:
    """Dask distributed (`--engine dask`): an existing cluster at `scheduler`, else a local cluster.

    A scheduler address is connected to at once, so an unreachable one is refused before any work.
    """
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise TwinError("--engine dask: Dask is not installed (pip install conveyor-twin[cluster])") from None
    remote = None
    if scheduler is not None:
        try:
            remote = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise TwinError(f"--scheduler {scheduler}: cannot connect ({type(exc).__name__})") from None

    def engine(jobs: list[Job], keep_rrd: bool) -> Iterator[tuple[Variant, dict]]:
        cluster = None
        if remote is None:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        try:
            with remote or Client(cluster) as client:
                futures = {
                    client.submit(run_variant, j.base, j.overrides, j.out_dir, keep_rrd, pure=False): j.variant
                    for j in jobs
                }
                for future in as_completed(futures):
                    metrics = future.result()
                    if metrics is not None:
                        yield futures[future], metrics
                    if STOP.requested:
                        client.cancel([f for f in futures if not f.done()])
                        break
        finally:
            if cluster is not None:
                cluster.close()

    return engine
