"""Where the cells of a square grid are: pure geometry (no MuJoCo), shared by the plants, the IK and the plots."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import ScenarioError

if TYPE_CHECKING:
    from twin.cells.base import Corner
    from twin.scenario.schema import ConveyorConfig


@dataclass(frozen=True)
class GridLayout:
    """Where the cells are: cell centres (n, 2) [m], row-major, surface centred on the origin."""

    rows: int
    cols: int
    pitch: float
    centers: np.ndarray

    @classmethod
    def of(cls, cfg: ConveyorConfig) -> GridLayout:
        xs = (np.arange(cfg.cols) - 0.5 * (cfg.cols - 1)) * cfg.pitch
        ys = (np.arange(cfg.rows) - 0.5 * (cfg.rows - 1)) * cfg.pitch
        gx, gy = np.meshgrid(xs, ys)
        return cls(cfg.rows, cfg.cols, cfg.pitch, np.column_stack([gx.ravel(), gy.ravel()]))

    @functools.cached_property
    def half_extent(self) -> np.ndarray:
        """Half width and half height of the surface covered by cells [m]."""
        return 0.5 * self.pitch * np.array([self.cols, self.rows])

    def cells_near(self, lo: Corner, hi: Corner) -> np.ndarray:
        """Indices of the cells whose centres lie in the axis-aligned box [lo, hi], row-major (no scan of the grid)."""
        hx, hy = self._half
        c0 = max(math.floor((lo[0] + hx) / self.pitch - 0.5), 0)
        r0 = max(math.floor((lo[1] + hy) / self.pitch - 0.5), 0)
        c1 = min(math.ceil((hi[0] + hx) / self.pitch - 0.5), self.cols - 1)
        r1 = min(math.ceil((hi[1] + hy) / self.pitch - 0.5), self.rows - 1)
        if c0 > c1 or r0 > r1:
            return np.zeros(0, dtype=int)
        return self._indices[r0 : r1 + 1, c0 : c1 + 1].ravel()

    @functools.cached_property
    def _half(self) -> tuple[float, float]:
        """`half_extent` as two floats (the allocation asks for the cells near each parcel every step)."""
        hx, hy = self.half_extent.tolist()
        return hx, hy

    @functools.cached_property
    def _indices(self) -> np.ndarray:
        """Every cell's row-major index, (rows, cols): a box of cells is a slice of it (read-only: shared)."""
        indices = np.arange(self.rows * self.cols).reshape(self.rows, self.cols)
        indices.flags.writeable = False  # cells_near may hand out a view of it
        return indices

    def named_rows(self) -> list[tuple[str, list[tuple[str, int]]]]:
        """Row r{row} holds cells c{col}: the full model's cell r{row}c{col} is cell row · cols + col."""
        return [
            (f"r{row}", [(f"c{col}", row * self.cols + col) for col in range(self.cols)]) for row in range(self.rows)
        ]

    def index(self, row: float, col: float, where: str) -> int:
        """The row-major index of (row, col), refused when it is not a cell of the grid."""
        rows, cols = self.rows, self.cols
        if not (0 <= row < rows and 0 <= col < cols) or row != int(row) or col != int(col):
            raise ScenarioError(
                f"{where} = [{row:g}, {col:g}]: not a cell of the {rows} x {cols} grid; "
                f"allowed: row 0..{rows - 1}, col 0..{cols - 1}"
            )
        return int(row) * cols + int(col)
