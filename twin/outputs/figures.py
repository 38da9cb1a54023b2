"""Static PNG figures of a run, laid out like the paper's Fig. 3/4/5, for reports where no viewer goes.

They are drawn from a run folder's own files (trace.csv, metrics.json, scenario.json), so any past
run can be plotted again.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from twin import palette
from twin.cells.base import Layout
from twin.conveyor.allocation import inside
from twin.errors import TwinError, WriteError
from twin.outputs.base import series_name
from twin.outputs.files import write_atomic
from twin.outputs.trace import ADDED_COLUMNS, CSV_COLUMNS
from twin.planar import rigid_field, to_world
from twin.registry import MUJOCO_PLANTS
from twin.scenario import Scenario, from_dict
from twin.setup import Setup, prepare

FORMATS = ("png", "pdf", "svg")
_BOUND = palette.hex_color(palette.BOUND)


def _color(j: int) -> str:
    return palette.hex_color(palette.parcel_color(j))


def _read_json(path: Path) -> dict:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise TwinError(f"{path}: not a readable JSON file ({str(exc).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise TwinError(f"{path}: expected a JSON object")
    return data


def load_run(run_dir: Path) -> tuple[dict[str, np.ndarray], dict, Setup]:
    """The trace columns, the metrics and the prepared scenario stored in a run folder."""
    if not run_dir.is_dir():
        raise TwinError(f"{run_dir}: no such run folder")
    files = {name: run_dir / name for name in ("trace.csv", "metrics.json", "scenario.json")}
    missing = [name for name, path in files.items() if not path.is_file()]
    if missing:
        raise TwinError(f"{run_dir}: not a run folder (missing {', '.join(missing)})")
    metrics = _read_json(files["metrics.json"])
    if files["trace.csv"].stat().st_size == 0:
        raise TwinError(f"{files['trace.csv']}: empty")
    try:
        table = np.genfromtxt(files["trace.csv"], delimiter=",", names=True, dtype=float, ndmin=1)
    except ValueError as exc:
        raise TwinError(f"{files['trace.csv']}: unreadable ({str(exc).splitlines()[0]})") from None
    names = table.dtype.names or ()
    absent = set(CSV_COLUMNS) - set(names) - set(ADDED_COLUMNS)
    if absent:
        raise TwinError(f"{files['trace.csv']}: not a trace (missing {', '.join(sorted(absent))})")
    trace = {name: np.atleast_1d(table[name]) for name in names}
    for name in ADDED_COLUMNS:  # a run written before they existed
        trace.setdefault(name, np.zeros_like(trace["t"]))
    if len(trace["t"]) == 0 or not np.all(np.isfinite(trace["t"])):
        raise TwinError(f"{files['trace.csv']}: holds no steps to plot")
    scenario: Scenario = from_dict(_read_json(files["scenario.json"]), run_dir)
    setup = prepare(scenario)
    _check_parcel_ids(files["trace.csv"], trace["parcel"], setup)
    return trace, metrics, setup


def _check_parcel_ids(path: Path, ids: np.ndarray, setup: Setup) -> None:
    """The trace's parcel column holds the run's parcel numbers (the figures index their parcels by it)."""
    parcels = len(setup.flow.shapes) if setup.flow is not None else len(setup.references)
    bad = ids[~np.isin(ids, np.arange(parcels))]
    if bad.size:
        raise TwinError(f"{path}: parcel {bad[0]:g}; allowed: whole numbers 0 ≤ parcel < {parcels} (the run's parcels)")


def _per_parcel(trace: dict[str, np.ndarray]) -> list[dict[str, np.ndarray]]:
    ids = trace["parcel"].astype(int)
    return [{k: v[ids == j] for k, v in trace.items()} for j in range(ids.max() + 1)]


def _finish_time_plots(fig: plt.Figure, axes: np.ndarray, title: str) -> plt.Figure:
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def states_figure(parcels: list[dict[str, np.ndarray]], title: str) -> plt.Figure:
    """x, y, θ against their references (Fig. 3a/4a)."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for j, p in enumerate(parcels):
        for ax, key, label in zip(axes, ("x", "y", "theta"), ("x [m]", "y [m]", "θ [rad]"), strict=True):
            ax.plot(p["t"], p[f"{key}_ref"], "--", color="0.5", lw=1.2, label="reference" if j == 0 else None)
            ax.plot(p["t"], p[key], color=_color(j), lw=1.4, label=series_name(j, len(parcels)))
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    return _finish_time_plots(fig, axes, f"{title}: states vs reference")


def inputs_figure(parcels: list[dict[str, np.ndarray]], scenario: Scenario, title: str) -> plt.Figure:
    """v (and v_y, holonomic) and ω scaled to the data, their bounds drawn where in view, else named (Fig. 3b/4b)."""
    ctrl = scenario.controller
    rows = [("v", "v [m/s]", ctrl.v_max), ("omega", "ω [rad/s]", ctrl.omega_max)]
    if ctrl.model == "holonomic":
        rows.insert(1, ("v_y", "v_y [m/s]", ctrl.v_max))
    fig, axes = plt.subplots(len(rows), 1, figsize=(8, 2.5 * len(rows)), sharex=True)
    for ax, (key, label, bound) in zip(axes, rows, strict=True):
        for j, p in enumerate(parcels):
            ax.step(p["t"], p[key], where="post", color=_color(j), lw=1.2, label=series_name(j, len(parcels)))
        peak = max(float(np.max(np.abs(p[key]), initial=0.0)) for p in parcels)
        span = max(peak, 1e-9) * 1.15
        if bound <= 3.0 * span:  # a bound close to the data is drawn …
            span = max(span, bound * 1.1)
            for sign in (1, -1):
                ax.axhline(sign * bound, color=_BOUND, ls=":", lw=1.2, label="bound" if sign == 1 else None)
        else:  # … one far above it is named, so the data is not squashed under it
            ax.text(  # top left: the legend takes the top right
                0.01,
                0.95,
                f"bound ±{bound:g} (off scale)",
                transform=ax.transAxes,
                ha="left",
                va="top",
                fontsize=8,
                color=_BOUND,
            )
        ax.set_ylim(-span, span)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    return _finish_time_plots(fig, axes, f"{title}: control actions")


def errors_figure(parcels: list[dict[str, np.ndarray]], title: str) -> plt.Figure:
    """Position error |e_xy| [mm] and heading error e_θ [deg] over time, on axes of their own."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for j, p in enumerate(parcels):
        axes[0].plot(
            p["t"], 1e3 * np.hypot(p["e_x"], p["e_y"]), color=_color(j), lw=1.2, label=series_name(j, len(parcels))
        )
        axes[1].plot(p["t"], np.degrees(p["e_theta"]), color=_color(j), lw=1.2, label=series_name(j, len(parcels)))
    axes[0].set_ylabel("position error |e| [mm]")
    axes[1].set_ylabel("heading error e_θ [deg]")
    for ax in axes:
        ax.grid(alpha=0.3)
    return _finish_time_plots(fig, axes, f"{title}: tracking errors")


def slip_figure(parcels: list[dict[str, np.ndarray]], title: str) -> plt.Figure:
    """|commanded − achieved parcel velocity| [mm/s]; the scale leaves out the start-up transient's peak."""
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for j, p in enumerate(parcels):
        ax.plot(p["t"], 1e3 * p["slip"], color=_color(j), lw=1.2, label=series_name(j, len(parcels)))
    settled = np.concatenate([1e3 * p["slip"][len(p["slip"]) // 20 :] for p in parcels])
    if settled.size:
        ax.set_ylim(0.0, max(float(np.percentile(settled, 99.5)) * 1.3, 1e-6))
    ax.set_ylabel("slip [mm/s]")
    ax.grid(alpha=0.3)
    return _finish_time_plots(fig, np.array([ax]), f"{title}: slip (start-up peak off scale)")


def _draw_surface(ax: plt.Axes, layout: Layout, contact: bool, outline: np.ndarray | None = None) -> Layout | None:
    """The surface under the paths: its outline on every plant (it bounds the parcels), cells on the contact plant."""
    if outline is not None:
        edge = palette.hex_color(palette.OUTLINE)
        ax.add_patch(plt.Polygon(outline, closed=True, fc="#eef0f3", ec=edge, lw=1.8, zorder=0, label="outline"))
    if not contact:
        return None
    if outline is None:
        hx, hy = layout.half_extent
        ax.add_patch(plt.Rectangle((-hx, -hy), 2 * hx, 2 * hy, fc="#eef0f3", ec="0.4", lw=1.0, zorder=0))
    ax.plot(layout.centers[:, 0], layout.centers[:, 1], ".", color="0.72", ms=2, zorder=1)
    return layout


def path_figure(parcels: list[dict[str, np.ndarray]], setup: Setup, title: str, contact: bool) -> plt.Figure:
    """The path over the surface with heading arrows (Fig. 3c/4c)."""
    fig, ax = plt.subplots(figsize=(7, 6))
    _draw_surface(ax, setup.layout, contact, setup.outline)
    for j, p in enumerate(parcels):
        ax.plot(p["x_ref"], p["y_ref"], "--", color="0.45", lw=1.0, label="reference" if j == 0 else None)
        ax.plot(p["x"], p["y"], color=_color(j), lw=1.6, label=series_name(j, len(parcels), "path"))
        every = max(len(p["x"]) // 25, 1)
        ax.quiver(
            p["x"][::every],
            p["y"][::every],
            np.cos(p["theta"][::every]),
            np.sin(p["theta"][::every]),
            color=_color(j),
            scale=30,
            width=0.004,
            zorder=3,
        )
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{title}: path over the surface (arrows: heading)")
    fig.tight_layout()
    return fig


def field_figure(parcels: list[dict[str, np.ndarray]], setup: Setup, title: str, step: int) -> plt.Figure:
    """Commanded roller velocities at one instant, from the inverse kinematics (Fig. 5)."""
    fig, ax = plt.subplots(figsize=(7, 6))
    layout = setup.layout
    _draw_surface(ax, layout, True, setup.outline)
    for j, (p, shape) in enumerate(zip(parcels, setup.shapes, strict=True)):
        k = min(step, len(p["t"]) - 1)
        pose = np.array([p["x"][k], p["y"][k], p["theta"][k]])
        under = inside(layout.centers, pose, shape, setup.scenario.conveyor.drive_margin)
        pts = layout.centers[under]
        vel = rigid_field(pts, pose, np.array([p["v"][k], p["v_y"][k], p["omega"][k]]))
        # the fastest roller's arrow spans one pitch
        scale = max(float(np.max(np.hypot(vel[:, 0], vel[:, 1]), initial=0.0)), 1e-9) / layout.pitch
        ax.quiver(
            pts[:, 0],
            pts[:, 1],
            vel[:, 0],
            vel[:, 1],
            color=_color(j),
            angles="xy",
            scale_units="xy",
            scale=scale,
            width=0.005,
            zorder=4,
        )
        reach = max(0.4, 3.0 * shape.radius)
        if j == 0:
            ax.set_xlim(pose[0] - reach, pose[0] + reach)
            ax.set_ylim(pose[1] - reach, pose[1] + reach)
        outline = to_world(np.vstack([shape.footprint, shape.footprint[:1]]), pose[2]) + pose[:2]
        ax.plot(outline[:, 0], outline[:, 1], color="0.2", lw=1.2, zorder=5)
        ax.plot(p["x_ref"], p["y_ref"], "--", color="0.6", lw=0.8, zorder=2)
        ax.set_title(
            f"{title}: roller velocity field at t = {p['t'][k]:.2f} s "
            f"(v = {p['v'][k]:.2f} m/s, ω = {p['omega'][k]:.2f} rad/s)",
            fontsize=10,
        )
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    return fig


def write_figures(run_dir: Path, *, field_step: int | None = None, fmt: str = "png", dpi: int = 110) -> list[Path]:
    """Write states, inputs, errors, path (and field, slip for a contact run) figures into `run_dir`."""
    if fmt not in FORMATS:
        raise TwinError(f"--format {fmt}: allowed: one of {'|'.join(FORMATS)}")
    if not 20 <= dpi <= 1200:
        raise TwinError(f"--dpi {dpi}: allowed: 20 ≤ dpi ≤ 1200")
    trace, metrics, setup = load_run(run_dir)
    scenario = setup.scenario
    title = (
        f"{metrics.get('scenario', scenario.name)} — {str(metrics.get('controller', '')).upper()} on "
        f"{metrics.get('plant', scenario.plant.kind)}"
    )
    contact = metrics.get("plant") in MUJOCO_PLANTS  # a MuJoCo run has slip and a roller field
    if setup.flow is not None:
        if field_step is not None:
            raise TwinError("--step: a flow run has no roller-field figure (it has space_time, paths, gaps)")
        from twin.outputs.flow_figures import flow_figures

        return _save_figures(flow_figures(run_dir, trace, setup, title), run_dir, fmt, dpi)
    if field_step is not None and not contact:
        raise TwinError("--step: only a contact run has a roller-field figure")
    parcels = _per_parcel(trace)
    figures = {
        "states": states_figure(parcels, title),
        "inputs": inputs_figure(parcels, scenario, title),
        "errors": errors_figure(parcels, title),
        "path": path_figure(parcels, setup, title, contact),
    }
    if contact and "slip" in trace:
        figures["slip"] = slip_figure(parcels, title)
    if contact:
        # by default the instant of the sharpest turn, where the field differs most from a uniform one
        k = field_step if field_step is not None else int(np.argmax(np.abs(parcels[0]["omega"])))
        if k >= len(parcels[0]["t"]):
            raise TwinError(
                f"--step {k}: the run has {len(parcels[0]['t'])} steps; allowed: 0..{len(parcels[0]['t']) - 1}"
            )
        figures["field"] = field_figure(parcels, setup, title, k)
    return _save_figures(figures, run_dir, fmt, dpi)


def _save_figures(figures: dict[str, plt.Figure], run_dir: Path, fmt: str, dpi: int) -> list[Path]:
    written = []
    for name, fig in figures.items():
        path = run_dir / f"{name}.{fmt}"
        try:
            write_atomic(path, functools.partial(_save_figure, fig, dpi=dpi, fmt=fmt))
        except OSError as exc:
            raise WriteError(f"{path}: writing the figure failed ({exc.strerror or exc})") from None
        finally:
            plt.close(fig)
        written.append(path)
    return written


def _save_figure(fig: plt.Figure, path: Path, *, dpi: int, fmt: str) -> None:
    fig.savefig(path, dpi=dpi, format=fmt)
