"""One palette for every view of a run: MuJoCo model, Rerun recording and figures (RGB in 0..1)."""

from __future__ import annotations

PARCELS = ((0.78, 0.6, 0.38), (0.35, 0.55, 0.8), (0.5, 0.75, 0.45), (0.8, 0.45, 0.45))
ROLLER = (0.55, 0.57, 0.6)
SURFACE = (0.2, 0.22, 0.25)
REFERENCE = (0.9, 0.9, 0.9)  # the reference path on the surface
REFERENCE_SERIES = (0.63, 0.63, 0.63)  # reference curves in plots
BOUND = (0.86, 0.31, 0.31)
COMMANDED = (1.0, 0.47, 0.12)  # commanded roller velocity (orange)
ACHIEVED = (0.16, 0.78, 1.0)  # achieved roller velocity (blue)
HORIZON = (1.0, 0.78, 0.16)  # the MPC's predicted horizon
OUTLINE = (0.3, 0.85, 0.55)  # the edge of a surface of any outline (conveyor.outline)
ESTIMATE = (0.75, 0.45, 1.0)  # the estimated pose (controller.estimator), violet
MEASURED = (1.0, 0.3, 0.6)  # the measured pose it was made from, pink
SEPARATION = (1.0, 1.0, 0.4)  # a separating line a parcel keeps to (flow.coordination = "mpc"), yellow


def parcel_color(j: int) -> tuple[float, float, float]:
    """Parcel j's colour."""
    return PARCELS[j % len(PARCELS)]


def parcel_rgba(j: int) -> list[float]:
    return [*parcel_color(j), 1.0]


def rgb8(color: tuple[float, ...]) -> tuple[int, ...]:
    """A 0..1 colour as 0..255 integers (Rerun)."""
    return tuple(round(255 * c) for c in color)


def hex_color(color: tuple[float, ...]) -> str:
    """A 0..1 colour as #rrggbb (matplotlib)."""
    return "#" + "".join(f"{round(255 * c):02x}" for c in color[:3])
