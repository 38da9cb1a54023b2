"""The recording's default layout: a top-down 3-D view beside plots grouped like the paper's Fig. 3/4.

Every time series runs on `sim_time` [s]; errors are split into position [m] and heading [rad];
a legend says what the colours of the 3-D view mean, and a tab holds the metrics and scenario.
"""

from __future__ import annotations

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from twin import palette

TIMELINE = "sim_time"


def legend(camera: bool, *, outline: bool = False) -> str:
    """What the 3-D view shows, in the words a user needs (a Markdown text panel)."""
    lines = [
        "**Conveyor view**",
        "- orange arrows: **commanded** roller surface velocity (0.5 s of travel per arrow)",
        "- blue arrows: **achieved** roller surface velocity",
        "- yellow line: the MPC's **predicted horizon**",
        "- cells (rollers or wheels) under and around a parcel turn to their drive direction; their colour is the spin "
        "(grey idle → orange at the speed bound)",
        "- grey line: the reference; dots: the parcel's trail up to the time cursor",
    ]
    if outline:
        lines.append("- green line: the surface's **outline** (conveyor.outline): only cells wholly inside are built")
    if camera:
        lines.append("- below: the MuJoCo camera")
    return "\n".join(lines)


def blueprint(
    n_parcels: int,
    surface_half: np.ndarray | None,
    extent: float,
    *,
    camera: bool = False,
    slip_range: tuple[float, float] | None = None,
) -> rrb.Blueprint:
    """Top-down 3-D view and legend beside tabs of plots; parcels translucent so the field shows.

    `slip_range` [m/s] fixes the slip plot's axis (a start-up spike would flatten the rest).
    """
    if surface_half is not None:
        extent = max(extent, float(np.max(surface_half)))
    eye = rrb.EyeControls3D(
        position=(0.0, -0.35 * extent, 2.6 * extent), look_target=(0.0, 0.0, 0.0), eye_up=(0.0, 0.0, 1.0)
    )
    whole_run = rrb.VisibleTimeRanges(
        [
            rrb.VisibleTimeRange(
                TIMELINE, start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.cursor_relative()
            )
        ]
    )
    # trails show every position up to the time cursor; everything else shows the current step
    view3d = rrb.Spatial3DView(
        origin="/world",
        name="Conveyor (top-down)",
        eye_controls=eye,
        line_grid=False,
        overrides={f"/world/trails/p{j}": [whole_run, rr.Points3D.from_fields(radii=-2.0)] for j in range(n_parcels)},
    )
    states = rrb.Vertical(
        *(
            rrb.TimeSeriesView(origin=f"/plots/{s}", name=name)
            for s, name in (("x", "x vs x_ref [m]"), ("y", "y vs y_ref [m]"), ("theta", "θ vs θ_ref [rad]"))
        ),
        rrb.TimeSeriesView(
            origin="/plots/error", contents=["+ /plots/error/position/**"], name="tracking error |e| [m]"
        ),
        row_shares=[3, 3, 3, 2],
        name="States vs reference",
    )
    inputs = rrb.Vertical(
        rrb.TimeSeriesView(origin="/plots/v", name="v (and v_y, holonomic) and bounds [m/s]"),
        rrb.TimeSeriesView(origin="/plots/omega", name="ω and bounds [rad/s]"),
        name="Control actions",
    )
    slip_axis = rrb.ScalarAxis(range=slip_range) if slip_range else None
    errors = rrb.Vertical(
        rrb.TimeSeriesView(
            origin="/plots/error",
            contents=["+ /plots/error/e_x/**", "+ /plots/error/e_y/**", "+ /plots/error/position/**"],
            name="position errors e_x, e_y, |e| [m]",
        ),
        rrb.TimeSeriesView(
            origin="/plots/error", contents=["+ /plots/error/e_theta/**"], name="heading error e_θ [rad]"
        ),
        rrb.TimeSeriesView(origin="/plots/slip", name="slip and roller speed error [m/s]", axis_y=slip_axis),
        rrb.TimeSeriesView(origin="/plots/timing", name="controller step and solver [ms]"),
        name="Errors, slip, timing",
    )
    report = rrb.Horizontal(
        rrb.TextDocumentView(origin="/meta/report", name="Metrics (Table II and more)"),
        rrb.TextDocumentView(origin="/meta/scenario", name="Scenario"),
        name="Metrics and scenario",
    )
    right = rrb.Vertical(
        rrb.Tabs(states, inputs, errors, report), rrb.TextLogView(origin="/events", name="Events"), row_shares=[6, 1]
    )
    left: rrb.View | rrb.Container = rrb.Vertical(
        view3d, rrb.TextDocumentView(origin="/legend", name="Legend"), row_shares=[5, 1]
    )
    if camera:
        left = rrb.Vertical(
            view3d,
            rrb.TextDocumentView(origin="/legend", name="Legend"),
            rrb.Spatial2DView(origin="/camera", name="MuJoCo camera"),
            row_shares=[6, 2, 4],
        )
    # open at the end of the run: the whole trail is on screen and the plots are complete
    time = rrb.TimePanel(timeline=TIMELINE, play_state="following", state="collapsed")
    return rrb.Blueprint(rrb.Horizontal(left, right, column_shares=[3, 2]), time, collapse_panels=True)


SERIES_COLORS = {
    "e_x": palette.rgb8((0.35, 0.55, 0.8)),
    "e_y": palette.rgb8((0.5, 0.75, 0.45)),
    "e_theta": palette.rgb8((0.8, 0.45, 0.45)),
    "position": palette.rgb8((0.9, 0.9, 0.9)),
    "step_ms": palette.rgb8((0.35, 0.55, 0.8)),
    "solver_ms": palette.rgb8((1.0, 0.6, 0.2)),
}
