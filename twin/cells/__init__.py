"""Cell kinds: everything that depends on the hardware of one conveyor cell (`twin.registry.CELLS`).

A kind says where its cells are, what each cell's actuators can do, how one cell is built in MuJoCo,
how its joints are read and driven, and how it is drawn; `base.CellKind` is the protocol. The plants,
the allocation stage, the MJCF builder and the recording take a kind and never ask which one it is.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from twin.registry import CELLS

if TYPE_CHECKING:
    from twin.cells.base import CellKind
    from twin.scenario.schema import ConveyorConfig

__all__ = ["cell_kind"]


def cell_kind(cfg: ConveyorConfig) -> CellKind:
    """The cell kind `conveyor.cell` names, made from the conveyor table."""
    return CELLS.load(cfg.cell)(cfg)
