"""A surface of any outline: the cells of a kind's layout that lie wholly inside `conveyor.outline`.

`surface_layout` is where every stage gets its layout from the cell kind: without an outline it is
the kind's own layout (today's rectangle, unchanged); with one it is an `OutlinedLayout`, the Layout
protocol over the kind's layout with the cells outside removed. Any kind's layout works, so a new
kind gets outlines for free: the plants, the pool, the MJCF builder and the recording only see
the kept cells, numbered 0..n−1 in the kind's order, still named as the kind names them.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.conveyor.outline import boundary_distance, contains, outline_vertices
from twin.errors import ScenarioError

if TYPE_CHECKING:
    from twin.cells.base import CellKind, Corner, Layout
    from twin.scenario.schema import ConveyorConfig

_TOUCH = 1e-9  # a cell whose footprint touches the outline from inside still counts as wholly inside [m]


@dataclass(frozen=True)
class OutlinedLayout:
    """The cells of `inner` whose footprint (radius `reach` about the centre) lies inside `outline` (v, 2).

    `half_extent` stays the inner layout's: the rectangle the cells were chosen from, which holds
    the outline (parking places, the camera and the drawn base plate are laid out from it).
    """

    inner: Layout
    outline: np.ndarray  # (v, 2) counter-clockwise [m]
    keep: np.ndarray  # (n_inner,) bool: which inner cells are built

    @classmethod
    def of(cls, inner: Layout, outline: np.ndarray, reach: float, where: str = "conveyor.outline") -> OutlinedLayout:
        """Keep the cells wholly inside; refuse an outline off the inner layout's surface or holding no whole cell."""
        half = np.asarray(inner.half_extent, dtype=float)
        off = np.flatnonzero(np.any(np.abs(outline) > half + _TOUCH, axis=1))
        if off.size:
            i = int(off[0])
            raise ScenarioError(
                f"{where}: vertex {outline[i].tolist()} lies outside the ±{half[0]:g} × ±{half[1]:g} m surface the "
                "cells are laid out on; allowed: vertices within it (raise conveyor.rows, conveyor.cols)"
            )
        centers = np.asarray(inner.centers, dtype=float)
        keep = contains(outline, centers) & (boundary_distance(outline, centers) >= reach - _TOUCH)
        if not keep.any():
            raise ScenarioError(
                f"{where}: holds no whole cell (a cell reaches {reach:.3g} m about its centre); "
                "allowed: an outline with at least one cell wholly inside"
            )
        return cls(inner, outline, keep)

    @functools.cached_property
    def inner_index(self) -> np.ndarray:
        """(n,) the inner layout's index of each kept cell, ascending."""
        return np.flatnonzero(self.keep)

    @functools.cached_property
    def _index_of(self) -> np.ndarray:
        """(n_inner,) the kept index of each inner cell, −1 where it is not built."""
        out = np.full(len(self.keep), -1, dtype=int)
        out[self.inner_index] = np.arange(len(self.inner_index))
        return out

    @functools.cached_property
    def centers(self) -> np.ndarray:
        """Kept cell centres (n, 2) [m]."""
        return np.asarray(self.inner.centers)[self.inner_index]

    @property
    def pitch(self) -> float:
        return self.inner.pitch

    @property
    def half_extent(self) -> np.ndarray:
        """The inner layout's half extents [m]: a box that holds the outline and every kept cell."""
        return self.inner.half_extent

    def cells_near(self, lo: Corner, hi: Corner) -> np.ndarray:
        """The kept cells the inner layout finds in [lo, hi], in kept indices (sorted, as the map is increasing)."""
        mapped = self._index_of[self.inner.cells_near(lo, hi)]
        return mapped[mapped >= 0]

    def named_rows(self) -> list[tuple[str, list[tuple[str, int]]]]:
        """The inner layout's rows with the cells outside removed (and rows left empty dropped)."""
        rows = []
        for prefix, named in self.inner.named_rows():
            kept = [(name, int(self._index_of[cell])) for name, cell in named if self.keep[cell]]
            if kept:
                rows.append((prefix, kept))
        return rows

    def index(self, row: float, col: float, where: str) -> int:
        """The kept index of the inner layout's cell [row, col]; refused when that cell lies outside the outline."""
        cell = self.inner.index(row, col, where)
        if not self.keep[cell]:
            raise ScenarioError(
                f"{where} = [{row:g}, {col:g}]: that cell lies outside conveyor.outline, it is not built; "
                "allowed: a cell wholly inside the outline"
            )
        return int(self._index_of[cell])


def surface_layout(kind: CellKind, cfg: ConveyorConfig) -> Layout:
    """The cells a run builds: the kind's layout, clipped to `cfg.outline` when one is given."""
    inner = kind.layout()
    if not cfg.outline:
        return inner
    return OutlinedLayout.of(inner, outline_vertices(cfg.outline), kind.reach)


def outline_of(layout: Layout) -> np.ndarray | None:
    """The outline (v, 2) a layout is clipped to, or None for the kind's own rectangle."""
    return layout.outline if isinstance(layout, OutlinedLayout) else None
