"""`twin sweep`: many scenario variants, locally in a process pool or on a Dask cluster.

A sweep file names a base scenario, `[axes]` whose product is run and optionally `[sample]`
random draws (seeded) combined with every grid point:

    base = "conveyor"
    set = { "plant.kind" = "kinematic" }          # fixed overrides (optional)
    [axes]
    "parcel.mass" = [3.0, 5.0, 8.0]
    seed = [1, 2, 3]
    [sample]
    n = 8
    seed = 0
    "parcel.friction" = { uniform = [0.6, 1.2] }

Every variant is validated before anything runs; each runs in its own folder DIR/runs/<variant>,
so a re-run skips the variants already finished and a failed variant never stops the others.
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import json
import math
import time
import tomllib
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ScenarioError, TwinError
from twin.scenario import load_scenario

DISTRIBUTIONS = ("uniform", "loguniform", "normal", "integers", "choice")
SUMMARY_METRICS = ("rms_pos", "max_pos", "rms_theta", "slip_rms", "slip_max")
_TOP_KEYS = {"base", "name", "set", "axes", "sample"}


@dataclass(frozen=True)
class Variant:
    """One point of a sweep: its stable id and the values it sets (key → value)."""

    id: str
    values: dict[str, Any]

    @property
    def overrides(self) -> list[str]:
        return [f"{key}={toml_literal(value)}" for key, value in self.values.items()]


@dataclass(frozen=True)
class Sweep:
    """A validated sweep: base scenario, fixed overrides, the axis keys and every variant."""

    base: str
    name: str
    fixed: dict[str, Any]
    axes: tuple[str, ...]
    variants: tuple[Variant, ...]


def toml_literal(value: Any) -> str:
    """A value as TOML source, so a variant's override is read back exactly as it was drawn."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return (
            repr(value) if math.isfinite(value) else ("nan" if math.isnan(value) else ("inf" if value > 0 else "-inf"))
        )
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    raise TwinError(f"value {value!r}: not representable in TOML")


def _variant_id(base: str, values: dict[str, Any]) -> str:
    text = json.dumps({"base": base, "values": values}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:10]


def _draw(key: str, spec: Any, rng: np.random.Generator) -> Any:
    if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in DISTRIBUTIONS:
        raise ScenarioError(f"sample.{key} = {spec!r}: allowed: one of {{{', '.join(DISTRIBUTIONS)} = [...]}}")
    kind, args = next(iter(spec.items()))
    if not isinstance(args, list) or not args:
        raise ScenarioError(f"sample.{key}.{kind} = {args!r}: allowed: an array of parameters")
    if kind == "choice":
        return args[int(rng.integers(len(args)))]
    if len(args) != 2 or not all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in args):
        raise ScenarioError(f"sample.{key}.{kind} = {args!r}: allowed: two numbers")
    lo, hi = args
    if kind == "uniform":
        return float(rng.uniform(lo, hi))
    if kind == "loguniform":
        if lo <= 0 or hi <= 0:
            raise ScenarioError(f"sample.{key}.loguniform = {args!r}: allowed: two numbers > 0")
        return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
    if kind == "normal":
        return float(rng.normal(lo, hi))
    return int(rng.integers(int(lo), int(hi), endpoint=True))


def load_sweep(path: Path) -> Sweep:
    """Read and expand a sweep file, then validate every variant's scenario (nothing runs yet)."""
    if not path.is_file():
        raise TwinError(f"sweep {str(path)!r}: file not found")
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"sweep {str(path)!r}: invalid TOML ({exc})") from None
    for key in raw:
        if key not in _TOP_KEYS:
            raise ScenarioError(f"{key}: unknown sweep key; allowed: {', '.join(sorted(_TOP_KEYS))}")
    base = raw.get("base", "conveyor")
    if not isinstance(base, str):
        raise ScenarioError(f"base = {base!r}: allowed: a built-in scenario name or a scenario file")
    if not Path(base).is_absolute() and (path.parent / base).is_file():
        base = str((path.parent / base).resolve())  # a scenario file beside the sweep
    fixed = raw.get("set", {})
    axes = raw.get("axes", {})
    sample = dict(raw.get("sample", {}))
    for label, table in (("set", fixed), ("axes", axes), ("sample", sample)):
        if not isinstance(table, dict):
            raise ScenarioError(f"{label}: allowed: a table")
    for key, values in axes.items():
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"axes.{key} = {values!r}: allowed: a non-empty array of values")
        if len({toml_literal(v) for v in values}) < len(values):
            raise ScenarioError(f"axes.{key} = {values!r}: a value is repeated; allowed: distinct values")
    n = sample.pop("n", 0 if not sample else 1)
    sample_seed = sample.pop("seed", 0)
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise ScenarioError(f"sample.n = {n!r}: allowed: integer ≥ 0")
    rng = np.random.default_rng(sample_seed)
    draws = [{key: _draw(key, spec, rng) for key, spec in sample.items()} for _ in range(n)] or [{}]
    keys = list(axes)
    variants = []
    for point in itertools.product(*(axes[k] for k in keys)):
        for draw in draws:
            values = {**dict(zip(keys, point, strict=True)), **draw}
            variants.append(Variant(_variant_id(base, {**fixed, **values}), values))
    sweep = Sweep(
        base=base,
        name=raw.get("name", path.stem),
        fixed=fixed,
        axes=tuple(keys + list(sample)),
        variants=tuple(variants),
    )
    for i, variant in enumerate(sweep.variants):
        try:
            load_scenario(base, scenario_overrides(sweep, variant))
        except ScenarioError as exc:
            shown = ", ".join(f"{k}={toml_literal(v)}" for k, v in variant.values.items())
            raise ScenarioError(f"variant {i} ({shown or 'base'}): {exc}") from None
    return sweep


def scenario_overrides(sweep: Sweep, variant: Variant) -> list[str]:
    """The fixed overrides, then the variant's own."""
    return [f"{key}={toml_literal(value)}" for key, value in sweep.fixed.items()] + variant.overrides


def run_variant(base: str, overrides: list[str], out_dir: str, keep_rrd: bool) -> dict[str, Any]:
    """Run one variant into `out_dir` and return its metrics, or its error; never raises.

    Top-level and plain-argument so a process pool or a Dask worker can call it.
    """
    from twin.output import write_result
    from twin.record import NullRecorder, RerunRecorder
    from twin.sim import run

    out = Path(out_dir)
    try:
        scenario = load_scenario(base, overrides)
        recorder = RerunRecorder(path=out / "run.rrd", recording_id=out.name) if keep_rrd else NullRecorder()
        result = run(scenario, recorder=recorder)
        write_result(out, result)
        return result.metrics
    except Exception as exc:  # a failed variant is recorded, never fatal to the sweep
        return {"status": f"error: {type(exc).__name__}: {exc}".splitlines()[0]}


def flatten(metrics: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested metrics as dotted columns (step_ms.median, parcels.0.rms_pos, ...)."""
    out: dict[str, Any] = {}
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, f"{name}."))
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            for i, item in enumerate(value):
                out.update(flatten(item, f"{name}.{i}."))
        elif isinstance(value, list):
            out[name] = "; ".join(map(str, value))
        else:
            out[name] = value
    return out


@dataclass(frozen=True)
class Job:
    """What a worker needs to run one variant."""

    variant: Variant
    base: str
    overrides: list[str]
    out_dir: str


Engine = Callable[[list[Job], bool], Iterator[tuple[Variant, dict[str, Any]]]]


def local_engine(workers: int) -> Engine:
    """A process pool on this machine (`--engine local`)."""
    from concurrent.futures import ProcessPoolExecutor, as_completed

    def engine(jobs: list[Job], keep_rrd: bool) -> Iterator[tuple[Variant, dict]]:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(run_variant, j.base, j.overrides, j.out_dir, keep_rrd): j.variant for j in jobs}
            for future in as_completed(futures):
                yield futures[future], future.result()

    return engine


def dask_engine(workers: int, scheduler: str | None) -> Engine:
    """Dask distributed (`--engine dask`): an existing cluster at `scheduler`, else a local cluster."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise TwinError("--engine dask: Dask is not installed (pip install conveyor-twin[cluster])") from None

    def engine(jobs: list[Job], keep_rrd: bool) -> Iterator[tuple[Variant, dict]]:
        cluster = None
        if scheduler is None:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        try:
            with Client(scheduler or cluster) as client:
                futures = {
                    client.submit(run_variant, j.base, j.overrides, j.out_dir, keep_rrd, pure=False): j.variant
                    for j in jobs
                }
                for future in as_completed(futures):
                    yield futures[future], future.result()
        finally:
            if cluster is not None:
                cluster.close()

    return engine


def run_sweep(
    sweep: Sweep,
    out: Path,
    engine: Engine,
    *,
    keep_rrd: bool = False,
    progress: Callable[[int, int], None] | None = None,
) -> list[dict[str, Any]]:
    """Run every unfinished variant, then write results.csv (+ .parquet), summary and plots."""
    runs = out / "runs"
    rows: dict[str, dict[str, Any]] = {}
    jobs = []
    for variant in sweep.variants:
        folder = runs / variant.id
        done = folder / "metrics.json"
        previous = json.loads(done.read_text()) if done.is_file() else None
        if previous is not None and previous.get("status") != "interrupted":
            rows[variant.id] = _row(sweep, variant, previous)  # resume: finished variants are not run again
        else:
            jobs.append(Job(variant, sweep.base, scenario_overrides(sweep, variant), str(folder)))
    if progress:
        progress(len(rows), len(sweep.variants))
    started = time.perf_counter()
    for variant, metrics in engine(jobs, keep_rrd):
        rows[variant.id] = _row(sweep, variant, metrics)
        if metrics.get("status", "").startswith("error"):
            (runs / variant.id).mkdir(parents=True, exist_ok=True)
            (runs / variant.id / "error.txt").write_text(metrics["status"] + "\n")
        if progress:
            progress(len(rows), len(sweep.variants))
    ordered = [rows[v.id] for v in sweep.variants]
    write_results(out, sweep, ordered, ran=len(jobs), seconds=time.perf_counter() - started)
    return ordered


def _row(sweep: Sweep, variant: Variant, metrics: dict[str, Any]) -> dict[str, Any]:
    row: dict[str, Any] = {
        key: toml_literal(variant.values[key]) if isinstance(variant.values[key], list) else variant.values[key]
        for key in sweep.axes
    }
    row["variant"] = variant.id
    row["status"] = metrics.get("status", "unknown")
    row.update({k: v for k, v in flatten(metrics).items() if k != "status"})
    return row


def write_results(out: Path, sweep: Sweep, rows: list[dict[str, Any]], *, ran: int, seconds: float) -> None:
    """results.csv (and results.parquet with pyarrow), summary.json/.md and one PNG per axis."""
    from twin.output import write_atomic, write_json

    columns: list[str] = []
    for row in rows:
        columns += [c for c in row if c not in columns]

    def write_csv(tmp: Path) -> None:
        with tmp.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=columns)
            writer.writeheader()
            writer.writerows(rows)

    write_atomic(out / "results.csv", write_csv)
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist([{c: _scalar(row.get(c)) for c in columns} for row in rows])
        write_atomic(out / "results.parquet", lambda tmp: pq.write_table(table, tmp))
    except ImportError:
        pass
    summary = summarize(sweep, rows)
    summary["ran"], summary["seconds"] = ran, seconds
    summary["throughput_per_min"] = 60.0 * ran / seconds if seconds > 0 and ran else None
    write_json(out / "summary.json", summary)
    plot_axes(out, sweep, rows)


def _scalar(value: Any) -> Any:
    return value if value is None or isinstance(value, (bool, int, float, str)) else str(value)


def summarize(sweep: Sweep, rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per axis and value: median, p90 and max of the tracking and slip metrics over the variants."""
    ok = [r for r in rows if r["status"] == "ok"]
    out: dict[str, Any] = {"variants": len(rows), "ok": len(ok), "failed": len(rows) - len(ok), "axes": {}}
    metrics = [m for m in SUMMARY_METRICS if any(m in r for r in ok)]
    for axis in sweep.axes:
        table = {}
        for value in dict.fromkeys(str(r[axis]) for r in rows):
            group = [r for r in ok if str(r[axis]) == value]
            table[value] = {m: _stats([r[m] for r in group if m in r]) for m in metrics} | {"n": len(group)}
        out["axes"][axis] = table
    return out


def _stats(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"median": None, "p90": None, "max": None}
    arr = np.asarray(values, dtype=float)
    return {"median": float(np.median(arr)), "p90": float(np.percentile(arr, 90)), "max": float(np.max(arr))}


def plot_axes(out: Path, sweep: Sweep, rows: list[dict[str, Any]]) -> list[Path]:
    """One PNG per axis: every variant's tracking (and slip) metric against the axis value."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok"]
    shown = [m for m in ("rms_pos", "slip_rms") if any(m in r for r in ok)]
    written: list[Path] = []
    if not shown:
        return written  # no variant finished: nothing to plot
    (out / "plots").mkdir(parents=True, exist_ok=True)
    for axis in sweep.axes:
        fig, axes = plt.subplots(1, len(shown), figsize=(5 * len(shown), 4), squeeze=False)
        labels = list(dict.fromkeys(str(r[axis]) for r in rows))
        numeric = all(isinstance(r[axis], (int, float)) and not isinstance(r[axis], bool) for r in ok)
        for ax, metric in zip(axes[0], shown, strict=True):
            xs = [r[axis] if numeric else labels.index(str(r[axis])) for r in ok if metric in r]
            ys = [r[metric] for r in ok if metric in r]
            ax.plot(xs, ys, "o", alpha=0.7)
            if not numeric:
                ax.set_xticks(range(len(labels)), labels, rotation=30)
            ax.set_xlabel(axis)
            ax.set_ylabel(metric)
            ax.grid(alpha=0.3)
        fig.suptitle(f"{sweep.name}: {', '.join(shown)} vs {axis}")
        fig.tight_layout()
        path = out / "plots" / f"{axis.replace('/', '_')}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written
