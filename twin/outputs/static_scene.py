"""What a recording holds from the start: scenario, surface, rollers, references, parcels, series styles."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

import numpy as np
import rerun as rr

from twin import palette
from twin.outputs.base import series_name
from twin.outputs.blueprint import SERIES_COLORS, legend
from twin.plant.base import Scene

if TYPE_CHECKING:
    from twin.setup import Setup

_Z_TO_Y = rr.RotationAxisAngle(axis=(1.0, 0.0, 0.0), degrees=-90.0)


def log_static(rec: rr.RecordingStream, setup: Setup, scene: Scene, *, camera: bool = False) -> float:
    """Log the static entities of a run; returns the height of the roller tops [m] (where paths are drawn)."""
    scenario, references = setup.scenario, setup.references
    n = len(references)
    rec.log("legend", rr.TextDocument(legend(camera), media_type="text/markdown"), static=True)
    rec.log(
        "meta/scenario",
        rr.TextDocument(json.dumps(scenario.to_dict(), indent=2), media_type="text/plain"),
        static=True,
    )
    z = log_surface(rec, scene)
    for j, (ref, geom) in enumerate(zip(references, scene.parcels, strict=True)):
        color = palette.rgb8(palette.parcel_color(j))
        strip = np.column_stack([ref.states[:, :2], np.full(ref.steps, z + 1e-3)])
        rec.log(
            f"world/reference/p{j}",
            rr.LineStrips3D([strip], colors=[palette.rgb8(palette.REFERENCE)], radii=[-1.0]),
            static=True,
        )
        if geom.half_size is not None:
            shape: Any = rr.Boxes3D(half_sizes=[geom.half_size], colors=[(*color, 150)], fill_mode="solid")
        else:
            shape = rr.Mesh3D(vertex_positions=geom.vertices, triangle_indices=geom.faces, albedo_factor=(*color, 150))
        rec.log(f"world/parcels/p{j}/shape", shape, static=True)
        for name, label in (("x", "x"), ("y", "y"), ("theta", "θ")):
            rec.log(
                f"plots/{name}/p{j}_ref",
                rr.SeriesLines(
                    names=series_name(j, n, f"{label} reference"), colors=[palette.rgb8(palette.REFERENCE_SERIES)]
                ),
                static=True,
            )
            rec.log(f"plots/{name}/p{j}", rr.SeriesLines(names=series_name(j, n, label), colors=[color]), static=True)
        for name, label in (("e_x", "e_x"), ("e_y", "e_y"), ("e_theta", "e_θ"), ("position", "|e|")):
            style = rr.SeriesLines(names=series_name(j, n, label), colors=[SERIES_COLORS[name] if n == 1 else color])
            rec.log(f"plots/error/{name}/p{j}", style, static=True)
        for name, label in (("v", "v"), ("omega", "ω"), ("slip", "slip")):
            rec.log(f"plots/{name}/p{j}", rr.SeriesLines(names=series_name(j, n, label), colors=[color]), static=True)
        if scenario.controller.model == "holonomic":  # the lateral speed beside v, in the colour of the e_y series
            style = rr.SeriesLines(names=series_name(j, n, "v_y"), colors=[SERIES_COLORS["e_y"] if n == 1 else color])
            rec.log(f"plots/v/p{j}_y", style, static=True)
        for name, label in (("step_ms", "controller step"), ("solver_ms", "solver")):
            style = rr.SeriesLines(names=series_name(j, n, label), colors=[SERIES_COLORS[name]])
            rec.log(f"plots/timing/{name}/p{j}", style, static=True)
    rec.log(
        "plots/slip/roller_error",
        rr.SeriesLines(names="roller speed error (RMS)", colors=[palette.rgb8(palette.ACHIEVED)]),
        static=True,
    )
    for name, label in (("v", "v"), ("omega", "ω")):
        rec.log(
            f"plots/{name}/bound_hi",
            rr.SeriesLines(names=f"+{label} bound", colors=[palette.rgb8(palette.BOUND)]),
            static=True,
        )
        rec.log(
            f"plots/{name}/bound_lo",
            rr.SeriesLines(names=f"−{label} bound", colors=[palette.rgb8(palette.BOUND)]),
            static=True,
        )
    return z


def log_surface(rec: rr.RecordingStream, scene: Scene, half: np.ndarray | None = None) -> float:
    """The world frame, the surface (the scene's, else `half` (2,) [m]) and its rollers; returns their tops' height."""
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    half = scene.surface_half if scene.surface_half is not None else half
    if half is not None:
        rec.log(
            "world/surface",
            rr.Boxes3D(
                half_sizes=[[*half, 0.002]],
                centers=[[0, 0, -0.002]],
                colors=[palette.rgb8(palette.SURFACE)],
                fill_mode="solid",
            ),
            static=True,
        )
    if scene.roller_centers is not None:
        _log_rollers(rec, scene)
    return 2.0 * scene.roller_radius


def _log_rollers(rec: rr.RecordingStream, scene: Scene) -> None:
    c = scene.roller_centers
    n = len(c)
    r, half = scene.roller_radius, scene.roller_half_length
    # every instance needs its own length and radius: a single value is not broadcast
    common = {
        "lengths": np.full(n, 2 * half),
        "radii": np.full(n, r),
        "rotation_axis_angles": [_Z_TO_Y] * n,
        "colors": np.tile(palette.rgb8(palette.ROLLER), (n, 1)),
        "fill_mode": "solid",
    }
    if scene.roller_shape == "capsule":
        # a capsule starts at its first cap centre and extends along +z, turned here onto +y
        rollers: Any = rr.Capsules3D(translations=c - [0.0, half, 0.0], **common)
    else:
        rollers = rr.Cylinders3D(centers=c, **common)
    rec.log("world/rollers", rollers, static=True)
