"""Where the wheels of a hexagonal omni-wheel surface are: pure geometry (no MuJoCo), Celluveyor-style.

Modules are regular hexagons of side a, vertex up ("pointy top"), tiled edge to edge in offset
rows: module (row, col) stands at x = (col + ½·(row mod 2))·√3a, y = row·1.5a (centre pitch √3a
to each of its six neighbours), the whole surface centred on the origin. Each module carries
three wheels on a circle of radius a/2, at 0°, 120° and 240° from its centre, each driving
tangentially (at 90°, 210°, 330°), so the three together can turn a parcel about the module as
well as move it any way. Each wheel is one cell: cell index 3·(row·cols + col) + wheel, which is
also the row-major index of [row, 3·col + wheel] in a grid of rows × 3·cols, how fault lists name
a wheel. The centres are a plain (n, 2) array, so a mask over them (an outline) can wrap it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import ScenarioError

if TYPE_CHECKING:
    from twin.cells.base import Corner

WHEELS = 3  # per module
WHEEL_ANGLES = np.radians([0.0, 120.0, 240.0])  # where each wheel stands, seen from its module's centre
DRIVE_ANGLES = WHEEL_ANGLES + 0.5 * math.pi  # its drive direction: tangential (counter-clockwise)


@dataclass(frozen=True)
class HexLayout:
    """Wheel centres (n, 2) [m] of rows × cols hexagonal modules of side `side`."""

    rows: int
    cols: int
    side: float
    centers: np.ndarray
    origin: np.ndarray  # (2,) where module (0, 0)'s centre is

    @classmethod
    def of(cls, rows: int, cols: int, side: float) -> HexLayout:
        """The layout of `rows` × `cols` modules of side `side` [m], centred on the origin."""
        step = math.sqrt(3.0) * side
        r, c = np.divmod(np.arange(rows * cols), cols)
        mx = (c + 0.5 * (r % 2)) * step
        my = r * 1.5 * side
        shift = 0.5 * step if rows > 1 else 0.0  # odd rows stand half a pitch east
        origin = -np.array([0.5 * ((cols - 1) * step + shift), 0.5 * (rows - 1) * 1.5 * side])
        wx = (mx[:, None] + 0.5 * side * np.cos(WHEEL_ANGLES)).ravel() + origin[0]
        wy = (my[:, None] + 0.5 * side * np.sin(WHEEL_ANGLES)).ravel() + origin[1]
        return cls(rows, cols, side, np.column_stack([wx, wy]), origin)

    def drive_directions(self, points: np.ndarray) -> np.ndarray:
        """(m,) drive direction [rad] of the wheels at `points` (m, 2), from where they stand in their module.

        Found from the positions alone, so it holds for any subset of the wheels (an outline's).
        """
        a, step = self.side, math.sqrt(3.0) * self.side
        row = np.rint((points[:, 1] - self.origin[1]) / (1.5 * a))  # a wheel is < 0.75·a off its row
        col = np.rint((points[:, 0] - self.origin[0]) / step - 0.5 * (row % 2))  # and < √3/2·a off its column
        mx = self.origin[0] + (col + 0.5 * (row % 2)) * step
        my = self.origin[1] + row * 1.5 * a
        return np.arctan2(points[:, 1] - my, points[:, 0] - mx) + 0.5 * math.pi

    @property
    def pitch(self) -> float:
        """√(module area / 3) [m]: each wheel covers a third of its module's (3√3/2)·a²."""
        return self.side * math.sqrt(0.5 * math.sqrt(3.0))

    @functools.cached_property
    def half_extent(self) -> np.ndarray:
        """Half width and height of the modules' bounding box [m] (hexagons included, ragged edges and all)."""
        step = math.sqrt(3.0) * self.side
        width = (self.cols + (0.5 if self.rows > 1 else 0.0)) * step
        height = (self.rows - 1) * 1.5 * self.side + 2.0 * self.side
        return 0.5 * np.array([width, height])

    def cells_near(self, lo: Corner, hi: Corner) -> np.ndarray:
        """Indices of the wheels whose centres lie in the box [lo, hi], sorted; only the modules near it are read."""
        a, step = self.side, math.sqrt(3.0) * self.side
        reach = 0.5 * a  # a wheel stands this far from its module's centre
        r0 = max(math.floor((lo[1] - reach - self.origin[1]) / (1.5 * a)), 0)
        r1 = min(math.ceil((hi[1] + reach - self.origin[1]) / (1.5 * a)), self.rows - 1)
        c0 = max(math.floor((lo[0] - reach - self.origin[0]) / step - 0.5), 0)
        c1 = min(math.ceil((hi[0] + reach - self.origin[0]) / step), self.cols - 1)
        if r0 > r1 or c0 > c1:
            return np.zeros(0, dtype=int)
        modules = (np.arange(r0, r1 + 1)[:, None] * self.cols + np.arange(c0, c1 + 1)).ravel()
        cells = (WHEELS * modules[:, None] + np.arange(WHEELS)).ravel()
        p = self.centers[cells]
        keep = (p[:, 0] >= lo[0]) & (p[:, 0] <= hi[0]) & (p[:, 1] >= lo[1]) & (p[:, 1] <= hi[1])
        return cells[keep]

    def named_rows(self) -> list[tuple[str, list[tuple[str, int]]]]:
        """Module row r{row} holds wheels c{3·col + wheel}: cell r{row}c{k} is cell row · 3·cols + k."""
        per_row = WHEELS * self.cols
        return [(f"r{row}", [(f"c{k}", row * per_row + k) for k in range(per_row)]) for row in range(self.rows)]

    def index(self, row: float, col: float, where: str) -> int:
        """The wheel [row, 3·module col + wheel] names (wheel 0, 1, 2 at 0°, 120°, 240°), refused if there is none."""
        rows, per_row = self.rows, WHEELS * self.cols
        if not (0 <= row < rows and 0 <= col < per_row) or row != int(row) or col != int(col):
            raise ScenarioError(
                f"{where} = [{row:g}, {col:g}]: not a wheel of the {rows} x {self.cols} hexagonal modules; "
                f"allowed: [row, 3·col + wheel] with row 0..{rows - 1}, 3·col + wheel 0..{per_row - 1}"
            )
        return int(row) * per_row + int(col)
