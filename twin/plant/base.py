"""The protocol every plant answers, so a scenario runs unchanged on any of them, and what it reports.

Plants hand out plain values (arrays and small dataclasses), never simulator objects: the recorder
and the plots are written against these, not against MuJoCo.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from twin.cells.base import CellDrawing
from twin.conveyor.outline import contains
from twin.status import Outcome

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape


@dataclass(frozen=True)
class ParcelGeometry:
    """How to draw one parcel, in its body frame: a box (half edges) or a triangle mesh [m]."""

    half_size: np.ndarray | None
    vertices: np.ndarray | None = None
    faces: np.ndarray | None = None


@dataclass(frozen=True)
class CellSetpoints:
    """Every cell's setpoints as a cell-level controller wrote them (`twin serve --control cells`).

    `angle` (n,) [rad] the steering angle (a cell that cannot steer drives along its own direction
    whatever is written), `speed` (n,) [m/s] the signed top-surface speed along it.
    """

    angle: np.ndarray
    speed: np.ndarray


@dataclass(frozen=True)
class Scene:
    """Static geometry of a run: the surface and its cells (none on the kinematic plant) and the parcels."""

    parcels: list[ParcelGeometry]
    surface_half: np.ndarray | None = None  # (2,) half width and height of the surface
    cells: CellDrawing | None = None  # how the cell kind draws every cell


@dataclass
class StepLog:
    """What a plant did in each control step, for recordings and figures (one entry per step).

    `body_pose` is taken at the start of the step (the instant of the trace row); the roller
    entries are the setpoints applied during the step and the state reached at its end.
    """

    body_pose: list[np.ndarray] = field(default_factory=list)  # (N, 7): x, y, z, qx, qy, qz, qw
    driven: list[np.ndarray] = field(default_factory=list)  # (m,) roller cells driven
    commanded: list[np.ndarray] = field(default_factory=list)  # (m, 2) commanded surface velocity [m/s]
    achieved: list[np.ndarray] = field(default_factory=list)  # (m, 2) achieved surface velocity [m/s]
    slip: list[np.ndarray] = field(default_factory=list)  # (N,) |commanded − achieved parcel velocity|
    residual: list[np.ndarray] = field(default_factory=list)  # (N,) twist the rollers could not deliver (qp)
    roller_error: list[float] = field(default_factory=list)  # RMS roller surface-speed error [m/s]
    roller_angle: list[np.ndarray] = field(default_factory=list)  # (m,) achieved steer angle of each driven roller
    roller_spin: list[np.ndarray] = field(default_factory=list)  # (m,) achieved spin rate [rad/s] of each
    frames: list[tuple[int, np.ndarray]] = field(default_factory=list)  # (step, RGB image) with --render
    steer_error: list[float] = field(default_factory=list)  # RMS steer error of the healthy driven rollers (NaN: none)
    tilt_max_deg: list[float] = field(default_factory=list)  # the most tilted parcel's tilt [deg]
    allocation_ms: list[float] = field(default_factory=list)  # the QP allocation's solve per parcel [ms]
    actuated: bool = False  # the plant drives actuators (roller entries and their errors are logged)


def planar_body_pose(poses: np.ndarray) -> np.ndarray:
    """(N, 7) positions and xyzw quaternions of planar poses (N, 3) lying at z = 0."""
    half = 0.5 * poses[:, 2]
    zeros = np.zeros(len(poses))
    return np.column_stack([poses[:, 0], poses[:, 1], zeros, zeros, zeros, np.sin(half), np.cos(half)])


def off_surface(poses: np.ndarray, half_extent: np.ndarray, outline: np.ndarray | None = None) -> np.ndarray:
    """Which of the parcels at `poses` (…, 3) have their centre past the surface's edge (…).

    On an `outline` (v, 2) the surface is the polygon: a parcel whose centre of mass is off it falls.
    """
    xy = poses[..., :2]
    return ~contains(outline, xy) if outline is not None else np.any(np.abs(xy) > half_extent, axis=-1)


def left_surface(j: int, pose: np.ndarray, half_extent: np.ndarray, outline: np.ndarray | None = None) -> str | None:
    """Why parcel j ends a run when its centre is past the surface's edge (a plant fault), else None."""
    if off_surface(pose, half_extent, outline):
        return f"parcel {j} left the surface at ({pose[0]:.3f}, {pose[1]:.3f}) m"
    return None


class Plant(Protocol):
    """Advances N parcel slots by one control period under surface twists u (N, 3); reports poses and twists.

    Everything the episode core (`twin.episode`) and a flow's task call on a plant is declared here.
    """

    outcome: Outcome  # ok, or why the run must stop (a plant fault)
    log: StepLog  # one `body_pose` entry per completed step: the steps a run counts (and slip, residual alike)
    lookahead: bool  # whether `expect` is used: the plant prepares for the controllers' horizons

    def observe(self) -> np.ndarray:
        """True poses (N, 3) = (x [m], y [m], θ [rad]); the sensor turns them into measurements."""

    def twists(self) -> np.ndarray:
        """True parcel-frame twists (N, 3) = (v_x [m/s], v_y [m/s], ω [rad/s])."""

    def expect(self, predicted: Sequence[np.ndarray]) -> None:
        """The horizons (H+1, 3) each parcel is expected to follow in the coming step (when `lookahead`)."""

    def step(self, u: np.ndarray, cells: CellSetpoints | None = None) -> None:
        """Apply the commanded surface twists u (N, 3) = (v_x, v_y, ω) in each parcel's frame for one period.

        With `cells` a plant with cells drives them at those setpoints instead of allocating u (then
        the twist the setpoints carry each parcel at); the kinematic plant moves the parcels at u.
        """

    def place(self, j: int, shape: ParcelShape, pose: np.ndarray, twist: np.ndarray, limits: np.ndarray) -> None:
        """Put parcel slot j on the surface at `pose` with parcel-frame `twist`, friction `limits` (a_max, α_max)."""

    def park(self, j: int, pose: np.ndarray) -> None:
        """Take slot j off the surface to `pose`, at rest (a flow's parcel that has left)."""

    def parcel_contacts(self, slots: np.ndarray) -> set[tuple[int, int]]:
        """Pairs (a < b) of `slots` whose parcels touch now: a flow's collisions."""

    def metrics(self) -> dict[str, float | int]:
        """The plant's own figures for metrics.json (what its log cannot tell; empty for none)."""

    def scene(self) -> Scene:
        """The static geometry to draw."""

    def enable_camera(self, fps: float) -> None:
        """Render camera frames into the log at `fps` frames per simulated second."""
