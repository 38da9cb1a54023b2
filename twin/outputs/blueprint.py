"""The recording's default layout: a top-down 3-D view beside plots grouped like the paper's Fig. 3/4."""

from __future__ import annotations

import numpy as np
import rerun as rr
import rerun.blueprint as rrb


def blueprint(n_parcels: int, surface_half: np.ndarray | None, extent: float, *, camera: bool = False) -> rrb.Blueprint:
    """Top-down 3-D view beside plots grouped like the paper's Fig. 3/4; parcels translucent so the field shows."""
    if surface_half is not None:
        extent = max(extent, float(np.max(surface_half)))
    eye = rrb.EyeControls3D(
        position=(0.0, -0.35 * extent, 2.6 * extent), look_target=(0.0, 0.0, 0.0), eye_up=(0.0, 0.0, 1.0)
    )
    whole_run = rrb.VisibleTimeRanges(
        [
            rrb.VisibleTimeRange(
                "step", start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.cursor_relative()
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
        name="States vs reference",
    )
    inputs = rrb.Vertical(
        rrb.TimeSeriesView(origin="/plots/v", name="v and bounds [m/s]"),
        rrb.TimeSeriesView(origin="/plots/omega", name="ω and bounds [rad/s]"),
        name="Control actions",
    )
    errors = rrb.Vertical(
        rrb.TimeSeriesView(origin="/plots/error", name="errors e = x_ref − x"),
        rrb.TimeSeriesView(origin="/plots/slip", name="slip and roller error [m/s]"),
        rrb.TimeSeriesView(origin="/plots/timing", name="controller step [ms]"),
        name="Errors, slip, timing",
    )
    right = rrb.Vertical(
        rrb.Tabs(states, inputs, errors), rrb.TextLogView(origin="/events", name="Events"), row_shares=[4, 1]
    )
    # open at the end of the run: the whole trail is on screen and the plots are complete
    time = rrb.TimePanel(timeline="step", play_state="following", state="collapsed")
    left: rrb.View | rrb.Container = view3d
    if camera:
        left = rrb.Vertical(view3d, rrb.Spatial2DView(origin="/camera", name="MuJoCo camera"), row_shares=[3, 2])
    return rrb.Blueprint(rrb.Horizontal(left, right, column_shares=[3, 2]), time, collapse_panels=True)
