"""The cells at work in a recording: the surface velocities commanded and achieved (Fig. 5), the driven cells.

Each batch of steps is sent as columns: one arrow per driven cell and step, partitioned by step,
and the driven cells turned to their achieved direction and coloured by their spin.
"""

from __future__ import annotations

import numpy as np
import rerun as rr

from twin import palette
from twin.cells.base import CellDrawing
from twin.outputs.static_scene import cell_pose
from twin.plant.base import StepLog

ARROW_SCALE = 0.5  # drawn length of a cell velocity arrow per m/s [s]


def send_cells_at_work(
    rec: rr.RecordingStream,
    index: list,
    log: StepLog,
    steps: tuple[int, int],
    drawing: CellDrawing,
    *,
    z: float,
    speed_bound: float,
) -> None:
    """Fig. 5 at every step of `steps` (a, b): commanded and achieved surface velocity arrows at the driven cells.

    `z` is the surface's height [m], `speed_bound` the speed [m/s] a cell's colour saturates at.
    """
    a, b = steps
    counts = [len(cells) for cells in log.driven[a:b]]
    cells = np.concatenate(log.driven[a:b]) if sum(counts) else np.zeros(0, dtype=int)
    origins = np.column_stack([drawing.centers[cells, :2], np.full(len(cells), z + 6e-3)])
    for name, values, color in (
        ("commanded", log.commanded, palette.rgb8(palette.COMMANDED)),
        ("achieved", log.achieved, palette.rgb8(palette.ACHIEVED)),
    ):
        vec = np.concatenate(values[a:b]) if sum(counts) else np.zeros((0, 2))
        vectors = np.column_stack([vec * ARROW_SCALE, np.zeros(len(vec))])
        cols = rr.Arrows3D.columns(vectors=vectors, origins=origins, colors=[color] * len(vec)).partition(counts)
        rec.send_columns(f"world/field/{name}", index, cols)
    rec.send_columns("plots/slip/roller_error", index, rr.Scalars.columns(scalars=log.roller_error[a:b]))
    if len(log.roller_angle) >= b:
        _send_driven(rec, index, log, (a, b), cells, counts, drawing, speed_bound)


def _send_driven(
    rec: rr.RecordingStream,
    index: list,
    log: StepLog,
    steps: tuple[int, int],
    cells: np.ndarray,
    counts: list[int],
    drawing: CellDrawing,
    speed_bound: float,
) -> None:
    """The driven cells as they are: turned to their achieved direction, coloured by their spin."""
    a, b = steps
    angle = np.concatenate(log.roller_angle[a:b]) if sum(counts) else np.zeros(0)
    spin = np.concatenate(log.roller_spin[a:b]) if sum(counts) else np.zeros(0)
    where, quats = cell_pose(drawing, drawing.centers[cells], angle)
    speed = np.abs(spin) * drawing.radius
    level = np.sqrt(np.clip(speed / max(speed_bound, 1e-9), 0.0, 1.0))[:, None]
    colors = (1 - level) * np.array(palette.rgb8(palette.ROLLER)) + level * np.array(palette.rgb8(palette.COMMANDED))
    n = len(cells)
    common = {
        "quaternions": quats,
        "lengths": np.full(n, 2 * drawing.half_length),
        "radii": np.full(n, 1.08 * drawing.radius),  # just over the idle cell drawn beneath
        "colors": colors.astype(np.uint8),
        "fill_mode": ["solid"] * n,
    }
    if drawing.primitive == "capsule":
        columns = rr.Capsules3D.columns(translations=where, **common)
    else:
        columns = rr.Cylinders3D.columns(centers=where, **common)
    rec.send_columns("world/rollers/driven", index, columns.partition(counts))
