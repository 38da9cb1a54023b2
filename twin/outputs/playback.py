"""Reading recordings back: what `twin inspect` prints and what the tests compare against trace.csv."""

from __future__ import annotations

import json
import warnings
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import TwinError, WriteError


@dataclass
class EntityInfo:
    """Rows and components logged on one entity path."""

    rows: int = 0
    static: bool = False
    components: set[str] = field(default_factory=set)
    timelines: set[str] = field(default_factory=set)


@dataclass
class Recording:
    """A recording's stored scenario and metrics, its entities, and whether it carries a blueprint."""

    path: Path
    scenario: dict[str, Any]
    metrics: dict[str, Any]
    entities: dict[str, EntityInfo]
    has_blueprint: bool
    _chunks: list[Any]

    def column(self, entity: str, component: str) -> tuple[np.ndarray, list[Any]]:
        """(steps, values) of one component on one entity, sorted by step."""
        steps: list[int] = []
        values: list[Any] = []
        for chunk in self._chunks:
            if chunk.entity_path != entity:
                continue
            batch = chunk.to_record_batch()
            if component not in batch.schema.names or "step" not in batch.schema.names:
                continue
            steps.extend(batch.column("step").to_pylist())
            values.extend(batch.column(component).to_pylist())
        order = np.argsort(steps, kind="stable")
        return np.asarray(steps)[order], [values[i] for i in order]

    def static(self, entity: str, component: str) -> list[Any]:
        """The values of one component logged statically on `entity` (e.g. the outline's strip), last write first."""
        for chunk in reversed(self._chunks):
            if chunk.entity_path == entity and chunk.is_static:
                batch = chunk.to_record_batch()
                if component in batch.schema.names:
                    return batch.column(component).to_pylist()[-1]
        return []

    def text(self, entity: str) -> str | None:
        """The static text document logged on `entity` (the legend, the metrics report, …), if any."""
        return _static_text(self._chunks, entity)

    def scalars(self, entity: str) -> tuple[np.ndarray, np.ndarray]:
        """(steps, values) of a Scalars series."""
        steps, values = self.column(entity, "Scalars:scalars")
        return steps, np.array([v[0] for v in values], dtype=float)


def _static_text(chunks: list[Any], entity: str) -> str | None:
    for chunk in chunks:
        if chunk.entity_path == entity and chunk.is_static:
            batch = chunk.to_record_batch()
            if "TextDocument:text" in batch.schema.names:
                return batch.column("TextDocument:text").to_pylist()[-1][0]
    return None


def check_recording(path: Path, shown: Path) -> None:
    """Raise WriteError unless `path` reads back whole: a writer that hit a full disk or a size limit left it short.

    Every recording is read back before it takes its name: the proof that what was written decodes.
    """
    import rerun.chunk as rc

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for _ in rc.RrdReader(str(path)).store().stream():
                pass
    except Exception as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise WriteError(f"{shown}: the recording did not read back whole ({first})") from None


RRD_MAGIC = b"RRF"  # every Rerun file starts with it (then a format version: RRF2 today)


def check_rrd_header(path: Path) -> None:
    """Refuse a file that is not a Rerun recording (checked from its header, so a large one costs nothing)."""
    try:
        with path.open("rb") as fh:
            head = fh.read(len(RRD_MAGIC))
    except OSError as exc:
        raise TwinError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if head != RRD_MAGIC:
        raise TwinError(f"{path}: not a Rerun recording (no RRF header); allowed: an .rrd file written by Rerun")


def read_recording(path: Path) -> Recording:
    """Load an .rrd written by `twin run` (any Rerun recording is accepted; missing metadata reads as empty)."""
    import rerun.chunk as rc

    if not path.is_file():
        raise TwinError(f"{path}: no such recording")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a damaged file's own complaints: the exception below says it
            reader = rc.RrdReader(str(path))
        chunks = list(reader.store().stream())
        has_blueprint = bool(reader.blueprints())
    except Exception as exc:  # the reader raises its own types for truncated or foreign files
        raise TwinError(f"{path}: not a readable Rerun recording ({exc})") from None
    entities: dict[str, EntityInfo] = defaultdict(EntityInfo)
    for chunk in chunks:
        info = entities[chunk.entity_path]
        info.rows += chunk.num_rows
        info.static |= chunk.is_static
        info.timelines.update(chunk.timeline_names)
        batch = chunk.to_record_batch()
        info.components.update(n for n in batch.schema.names if ":" in n)
    scenario = _static_text(chunks, "/meta/scenario")
    metrics = _static_text(chunks, "/meta/metrics")
    return Recording(
        path=path,
        scenario=json.loads(scenario) if scenario else {},
        metrics=json.loads(metrics) if metrics else {},
        entities=dict(entities),
        has_blueprint=has_blueprint,
        _chunks=chunks,
    )
