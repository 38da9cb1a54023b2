"""Where sweep variants run: a process pool on this machine, or a Dask cluster.

An engine takes the jobs and yields (variant, metrics) as runs finish. Ctrl-C or SIGTERM stops
handing out new jobs (the running ones finish or stop at their next step); what finished is kept.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from twin.errors import TwinError
from twin.interrupt import STOP
from twin.sweep.spec import Variant


@dataclass(frozen=True)
class Job:
    """What a worker needs to run one variant."""

    variant: Variant
    base: str
    overrides: list[str]
    out_dir: str


Engine = Callable[[list[Job], bool], Iterator[tuple[Variant, dict[str, Any]]]]


def run_variant(base: str, overrides: list[str], out_dir: str, keep_rrd: bool) -> dict[str, Any]:
    """Run one variant into `out_dir` and return its metrics, or its error; never raises.

    Top-level and plain-argument so a process pool or a Dask worker can call it.
    """
    import twin

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", twin.TwinWarning)  # they are in the metrics' warnings
            result = twin.run(twin.load_scenario(base, overrides))
        twin.save(result, Path(out_dir), rrd=keep_rrd)
        return result.metrics
    except Exception as exc:
        return {"status": "error", "status_detail": f"{type(exc).__name__}: {exc}".splitlines()[0]}


def local_engine(workers: int) -> Engine:
    """A process pool on this machine (`--engine local`)."""
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    def engine(jobs: list[Job], keep_rrd: bool) -> Iterator[tuple[Variant, dict]]:
        with ProcessPoolExecutor(max_workers=max(1, min(workers, len(jobs)))) as pool:
            futures = {pool.submit(run_variant, j.base, j.overrides, j.out_dir, keep_rrd): j.variant for j in jobs}
            pending = set(futures)
            while pending:
                done, pending = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
                for future in done:
                    if not future.cancelled():
                        yield futures[future], future.result()
                if STOP.requested:
                    for future in pending:
                        future.cancel()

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
                    yield futures[future], future.result()
                    if STOP.requested:
                        client.cancel([f for f in futures if not f.done()])
                        break
        finally:
            if cluster is not None:
                cluster.close()

    return engine
