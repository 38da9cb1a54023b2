"""Figures of a flow run, drawn from its folder (trace.csv, flow.csv): space–time, paths, gaps.

The space–time figure is the one flows are read by: each parcel's footprint as a band of its
extent along the flow against time, so gaps, waits and overtakes show as the space between bands.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from twin import palette
from twin.errors import TwinError
from twin.flow.geometry import footprints_at
from twin.flow.setup import FlowSetup
from twin.outputs.flow_log import FLOW_COLUMNS
from twin.setup import Setup


def _exit_color(exit_: int) -> str:
    return palette.hex_color(palette.parcel_color(exit_)) if exit_ >= 0 else "#888888"


def read_flow_csv(path: Path, parcels: int) -> list[dict[str, str]]:
    """flow.csv's rows, each checked for what the figures read, so a damaged file is refused naming its line."""
    if not path.is_file():
        raise TwinError(f"{path}: missing (a flow run writes it)")
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            records = list(reader)
            header = reader.fieldnames or []
    except (UnicodeDecodeError, csv.Error) as exc:
        raise TwinError(f"{path}: unreadable ({str(exc).splitlines()[0]})") from None
    missing = [name for name in FLOW_COLUMNS if name not in header]
    if missing:
        raise TwinError(
            f"{path}: not a flow.csv (no column {', '.join(missing[:3])}{', …' if len(missing) > 3 else ''})"
        )
    for line, record in enumerate(records, start=2):
        _check_record(path, line, record, len(header), parcels)
    return records


def _check_record(path: Path, line: int, record: dict[str, str], columns: int, parcels: int) -> None:
    """One flow.csv row: a cell per column, and numbers where the figures read them."""
    if None in record or None in record.values():
        raise TwinError(f"{path}: line {line} is ragged; allowed: {columns} cells, one per column")
    try:
        pid = int(record["id"])
        int(record["target_exit"])
        if record["status"] == "delivered" and record["gap_to_previous"]:
            int(record["exit"])
        for name in ("exit_t", "gap_to_previous"):
            _float(record[name])
    except ValueError as exc:
        raise TwinError(f"{path}: line {line}: {exc}; allowed: the numbers a flow run writes") from None
    if not 0 <= pid < parcels:
        raise TwinError(f"{path}: line {line}: id {pid}; allowed: 0 ≤ id < {parcels} (the run's parcels)")


def _float(text: str) -> float:
    return float(text) if text else math.nan


def _flow(setup: Setup) -> FlowSetup:
    """The flow of a flow run's setup (these figures are drawn for flow runs only)."""
    assert setup.flow is not None, "a flow figure of a run without [flow]"
    return setup.flow


def space_time_figure(trace: dict[str, np.ndarray], records: list[dict[str, str]], setup: Setup, title: str):
    """Along-flow extent of every footprint against time (top) and its lateral position (bottom)."""
    flow = _flow(setup)
    section = flow.section
    fig, (ax, lat) = plt.subplots(2, 1, figsize=(10, 7), sharex=True, height_ratios=[3, 2])
    ids = trace["parcel"].astype(int)
    for rec in records:
        pid = int(rec["id"])
        rows = ids == pid
        if not rows.any():
            continue
        poses = section.poses_to_flow(np.column_stack([trace["x"][rows], trace["y"][rows], trace["theta"][rows]]))
        outline = footprints_at(flow.shapes[pid].footprint, poses)
        color = _exit_color(int(rec["target_exit"]))
        t = trace["t"][rows]
        ax.fill_between(t, outline[:, :, 0].min(axis=1), outline[:, :, 0].max(axis=1), color=color, alpha=0.55, lw=0)
        ax.text(t[0], poses[0, 0], rec["id"], fontsize=6, va="center", ha="right", color="0.25")
        lat.plot(t, poses[:, 1], color=color, lw=1.0)
    hx, hy = section.half
    edges: list[tuple[float, str]] = [(-hx, "infeed edge"), (hx, "far edge")]
    if setup.outline is not None:  # the infeed edge's line, and each exit's along the flow
        edges = [(section.entry.x, "infeed edge")] + [
            (float(e.point[0]), f"exit {i}") for i, e in enumerate(section.exits)
        ]
    for y, label in edges:
        ax.axhline(y, color="0.3", lw=0.8, ls="--")
        ax.text(ax.get_xlim()[0], y, f" {label}", fontsize=7, va="bottom", color="0.3")
    for bound in (-hy, hy):
        lat.axhline(bound, color="0.3", lw=0.8, ls="--")
    ax.set_ylabel("along the flow [m]")
    lat.set_ylabel("across the flow [m]")
    lat.set_xlabel("t [s]")
    for i in range(len(section.exits)):
        ax.plot([], [], color=_exit_color(i), lw=6, alpha=0.55, label=f"to exit {i}")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    lat.grid(alpha=0.3)
    ax.set_title(f"{title}: footprints along the flow in time (bands: each parcel's extent)")
    fig.tight_layout()
    return fig


def paths_figure(trace: dict[str, np.ndarray], records: list[dict[str, str]], setup: Setup, title: str):
    """Every parcel's path over the section, coloured by its exit, with the exits marked."""
    fig, ax = plt.subplots(figsize=(10, 4.5))
    section = _flow(setup).section
    hx, hy = section.world_half
    if setup.outline is None:
        ax.add_patch(plt.Rectangle((-hx, -hy), 2 * hx, 2 * hy, fc="#eef0f3", ec="0.4", lw=1.0, zorder=0))
    else:  # the outline, and dashed the chutes beyond its open edges
        edge = palette.hex_color(palette.OUTLINE)
        ax.add_patch(plt.Polygon(setup.outline, closed=True, fc="#eef0f3", ec=edge, lw=1.8, zorder=0, label="outline"))
        assert section.walls is not None  # an outline's section has its walls
        ax.add_patch(plt.Polygon(section.walls, closed=True, fill=False, ec="0.55", lw=0.8, ls="--", zorder=0))
    ids = trace["parcel"].astype(int)
    for rec in records:
        rows = ids == int(rec["id"])
        ax.plot(trace["x"][rows], trace["y"][rows], color=_exit_color(int(rec["target_exit"])), lw=0.9, alpha=0.8)
    for i, ex in enumerate(section.exits):
        point = section.to_world(ex.point)
        ax.plot(*point, "o", color=_exit_color(i), ms=9, mec="0.2", zorder=5, label=f"exit {i}")
    ax.set_aspect("equal")
    lo, hi = np.array([-hx, -hy]), np.array([hx, hy])
    if section.walls is not None:  # the chutes reach beyond the surface
        lo, hi = np.minimum(lo, section.walls.min(axis=0)), np.maximum(hi, section.walls.max(axis=0))
    ax.set_xlim(lo[0] - 0.3, hi[0] + 0.3)
    ax.set_ylim(lo[1] - 0.3, hi[1] + 0.3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{title}: parcel paths (colour: exit)")
    fig.tight_layout()
    return fig


def gaps_figure(records: list[dict[str, str]], setup: Setup, title: str):
    """The gap to the previous parcel at each exit, with the target; paced parcels filled."""
    fig, ax = plt.subplots(figsize=(10, 3.8))
    delivered = [r for r in records if r["status"] == "delivered" and r["gap_to_previous"]]
    t = np.array([_float(r["exit_t"]) for r in delivered])
    gap = np.array([_float(r["gap_to_previous"]) for r in delivered])
    paced = np.array([r["paced"] == "1" for r in delivered], dtype=bool)
    colors = [_exit_color(int(r["exit"])) for r in delivered]
    ax.scatter(t[paced], gap[paced], c=[c for c, p in zip(colors, paced, strict=True) if p], s=28, label="paced")
    ax.scatter(
        t[~paced],
        gap[~paced],
        facecolors="none",
        edgecolors=[c for c, p in zip(colors, paced, strict=True) if not p],
        s=28,
        label="came late",
    )
    cfg = setup.scenario.flow
    if cfg.task == "singulate":
        ax.axhline(cfg.gap, color=palette.hex_color(palette.BOUND), lw=1.0, ls="--", label=f"target {cfg.gap:g} m")
        ax.axhline(0.5 * cfg.gap, color="0.5", lw=0.8, ls=":", label="double feed below")
    ax.set_xlabel("exit time [s]")
    ax.set_ylabel("gap to previous [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{title}: gaps at the exits")
    fig.tight_layout()
    return fig


def flow_figures(run_dir: Path, trace: dict[str, np.ndarray], setup: Setup, title: str) -> dict[str, plt.Figure]:
    """The figures of a flow run folder."""
    records = read_flow_csv(run_dir / "flow.csv", len(_flow(setup).shapes))
    return {
        "space_time": space_time_figure(trace, records, setup, title),
        "paths": paths_figure(trace, records, setup, title),
        "gaps": gaps_figure(records, setup, title),
    }
