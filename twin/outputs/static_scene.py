"""What a recording holds from the start: scenario, surface, rollers, references, parcels, series styles."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

import numpy as np
import rerun as rr

from twin import palette
from twin.cells.base import CellDrawing
from twin.conveyor.outline import triangulate
from twin.outputs.base import series_name
from twin.outputs.blueprint import SERIES_COLORS, legend
from twin.plant.base import Scene

if TYPE_CHECKING:
    from twin.setup import Setup


def log_static(rec: rr.RecordingStream, setup: Setup, scene: Scene, *, camera: bool = False) -> float:
    """Log the static entities of a run; returns the height of the roller tops [m] (where paths are drawn)."""
    scenario, references = setup.scenario, setup.references
    n = len(references)
    rec.log(
        "legend",
        rr.TextDocument(legend(camera, outline=setup.outline is not None), media_type="text/markdown"),
        static=True,
    )
    rec.log(
        "meta/scenario",
        rr.TextDocument(json.dumps(scenario.to_dict(), indent=2), media_type="text/plain"),
        static=True,
    )
    z = log_surface(rec, scene, outline=setup.outline)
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
            assert geom.vertices is not None  # not a box: a mesh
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


def log_surface(
    rec: rr.RecordingStream, scene: Scene, half: np.ndarray | None = None, *, outline: np.ndarray | None = None
) -> float:
    """The world frame, the surface (the scene's, else `half` (2,) [m]) and its rollers; returns their tops' height.

    On an `outline` (v, 2) [m] the surface is that polygon, filled, and its edge is drawn over the cells' tops.
    """
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    half = scene.surface_half if scene.surface_half is not None else half
    top = scene.cells.top if scene.cells is not None else 0.0
    if outline is not None:
        plate = np.column_stack([outline, np.full(len(outline), -0.002)])
        rec.log(
            "world/surface",
            rr.Mesh3D(
                vertex_positions=plate,
                triangle_indices=triangulate(outline),
                albedo_factor=palette.rgb8(palette.SURFACE),
            ),
            static=True,
        )
        ring = np.column_stack([np.vstack([outline, outline[:1]]), np.full(len(outline) + 1, top + 2e-3)])
        rec.log(
            "world/outline", rr.LineStrips3D([ring], colors=[palette.rgb8(palette.OUTLINE)], radii=[-2.0]), static=True
        )
    elif half is not None:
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
    if scene.cells is None:
        return 0.0
    _log_rollers(rec, scene.cells)
    return scene.cells.top


def cell_pose(cells: CellDrawing, centers: np.ndarray, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where Rerun places the cells at `centers` (m, 3) turned to `angles` (m,) [rad], and their xyzw quaternions.

    q = q_z(φ) ⊗ q_x(−90°): the primitive's z axis onto y (across the drive direction), then φ about z.
    A capsule starts at its first cap centre and extends along its axis; a cylinder is placed by its centre.
    """
    half = np.sin(0.5 * angles), np.cos(0.5 * angles)
    c45 = np.sqrt(0.5)
    quats = np.column_stack([-c45 * half[1], -c45 * half[0], c45 * half[0], c45 * half[1]])
    if cells.primitive != "capsule":
        return centers, quats
    axis = np.column_stack([-np.sin(angles), np.cos(angles), np.zeros(len(angles))])
    return centers - cells.half_length * axis, quats


def _log_rollers(rec: rr.RecordingStream, cells: CellDrawing) -> None:
    n = len(cells.centers)
    where, quats = cell_pose(cells, cells.centers, cells.angles)
    # every instance needs its own length and radius: a single value is not broadcast
    common: dict[str, Any] = {  # keywords of either archetype
        "lengths": np.full(n, 2 * cells.half_length),
        "radii": np.full(n, cells.radius),
        "quaternions": quats,
        "colors": np.tile(palette.rgb8(palette.ROLLER), (n, 1)),
        "fill_mode": "solid",
    }
    if cells.primitive == "capsule":
        drawn: Any = rr.Capsules3D(translations=where, **common)
    else:
        drawn = rr.Cylinders3D(centers=where, **common)
    rec.log("world/rollers", drawn, static=True)
