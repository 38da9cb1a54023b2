"""The cell-kind protocol: the one seam between a conveyor cell's hardware and everything that uses it.

A cell is one driven contact point: a steerable roller, a roller that only spins, one wheel of an
omni-wheel module. Its kind says where the cells lie (`Layout`), what their actuators can deliver
(`Drives`: steering and spin, or spin along a fixed direction), how one cell is built in MuJoCo
(`add_cell`), how its joints are read, driven, parked and given faults at run time (`CellJoints`),
and how it is drawn (`CellDrawing`). The allocation reads `Drives`, the MJCF builder calls
`add_cell`, the roller bank and the contact plant use `CellJoints`, the recording draws
`CellDrawing`: none of them asks which kind it holds.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

if TYPE_CHECKING:
    import mujoco

Corner = np.ndarray | tuple[float, float]  # a box corner (x, y) [m]: an array, or two floats (the allocation's)


@dataclass(frozen=True)
class Drives:
    """What the cells' actuators deliver: a top surface speed spin · `radius` along each cell's drive direction.

    `direction` (n,) [rad] is NaN where a cell steers (it can drive any direction: steering + spin)
    and the only drive direction where it can just spin; the allocation reads these, never the kind.
    """

    radius: float  # [m]: surface speed [m/s] per spin rate [rad/s]
    direction: np.ndarray  # (n,) [rad], NaN: steerable
    # (n,) cells that hold a parcel along their direction only, letting it slide across (an omni-wheel's
    # passive rollers): the QP fits only their speed along it; None: every cell grips in every direction
    slides: np.ndarray | None = None


@dataclass(frozen=True)
class CellBuild:
    """One cell body to build: its name inside its row spec, where its body stands [m], and its faults."""

    name: str
    pos: tuple[float, float, float]
    direction: float = 0.0  # the drive direction it is built at [rad] (a steerable cell turns from 0)
    dead: bool = False  # its drive gives no torque
    seized: bool = False  # a dead drive that brakes (faults.dead_mode = "stuck")
    stuck: bool = False  # its steering is stuck (braked, no steering torque)


@dataclass(frozen=True)
class CellDrawing:
    """How the recording draws the cells: one capsule or cylinder per cell, its axis across its drive direction."""

    centers: np.ndarray  # (n, 3) axis centres [m]
    angles: np.ndarray  # (n,) drive direction at rest [rad]
    primitive: str  # "capsule" | "cylinder"
    radius: float  # [m]
    half_length: float  # of the cylinder part, the caps excluded [m]
    top: float  # height of the cells' tops, where parcels rest and paths are drawn [m]


class Layout(Protocol):
    """Where the cells are: centres (n, 2) [m] on a surface centred on the origin, and which lie near a box."""

    # read-only members, so a frozen dataclass layout satisfies them
    @property
    def centers(self) -> np.ndarray:
        """Cell centres (n, 2) [m]."""

    @property
    def pitch(self) -> float:
        """The cells' spacing [m]: each cell covers about pitch² of surface (pool sizing, guard bands)."""

    @property
    def half_extent(self) -> np.ndarray:
        """Half width and half height of the surface covered by cells (2,) [m]."""

    def cells_near(self, lo: Corner, hi: Corner) -> np.ndarray:
        """Indices of the cells whose centres lie in the axis-aligned box [lo, hi], sorted."""

    def named_rows(self) -> list[tuple[str, list[tuple[str, int]]]]:
        """The cells in the rows the full model is built in: (row prefix, [(name in row, cell index), ...])."""

    def index(self, row: float, col: float, where: str) -> int:
        """The cell a fault list names by [row, col]; ScenarioError naming `where` if there is none."""


class CellJoints(Protocol):
    """The run-time handle on the cell bodies of a compiled model (cells, or pool slots), by index.

    A cell's state while it has no body (pooled) is a row of `state_size` numbers; its column 0 is
    the drive direction it holds [rad].
    """

    names: list[str]
    body: np.ndarray  # (b,) root body of each (a pool moves it with model.body_pos)
    geom: np.ndarray  # (b,) its contact geom (named as the cell)
    state_size: int

    def angles(self, data: mujoco.MjData, bodies: np.ndarray | slice = ...) -> np.ndarray:
        """Drive directions [rad] of `bodies` now."""

    def spins(self, data: mujoco.MjData, bodies: np.ndarray) -> np.ndarray:
        """Spin rates [rad/s] of `bodies` now."""

    def drive(self, data: mujoco.MjData, bodies: np.ndarray, angle: np.ndarray, spin: np.ndarray) -> None:
        """Set the setpoints of `bodies` (waking them)."""

    def hold(self, data: mujoco.MjData, bodies: np.ndarray) -> None:
        """Stop the spin of `bodies`, holding their direction."""

    def set_angles(self, data: mujoco.MjData, bodies: np.ndarray, angles: np.ndarray) -> None:
        """Put `bodies` at drive directions `angles` [rad] (a stuck steering's angle at the start)."""

    def rest_state(self, held: np.ndarray) -> np.ndarray:
        """(n, state_size) the state of n idle cells holding drive directions `held` (n,) [rad]."""

    def idle_decay(self, dead: np.ndarray, seized: np.ndarray) -> np.ndarray:
        """(n,) time constant [s] of an idle cell's spin coming to rest, per its faults."""

    def save(self, data: mujoco.MjData, bodies: np.ndarray) -> np.ndarray:
        """(b, state_size) the state of `bodies` that leave their cells; their controls and velocities go to 0."""

    def restore(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        bodies: np.ndarray,
        state: np.ndarray,
        idle: np.ndarray,
        decay: np.ndarray,
    ) -> None:
        """Give `bodies` their cells' `state` after `idle` (b,) [s] without a body (spin time constants `decay`)."""

    def set_faults(
        self, model: mujoco.MjModel, bodies: np.ndarray, dead: np.ndarray, seized: np.ndarray, stuck: np.ndarray
    ) -> None:
        """Give `bodies` the faults (b,) of the cells they now stand at, as a full model has them built in."""

    def advance(self, model: mujoco.MjModel, data: mujoco.MjData, nstep: int) -> None:
        """Run `nstep` physics steps (`mj_step`), with whatever upkeep the cells' joints need between them."""


class CellKind(Protocol):
    """One kind of conveyor cell, made from the conveyor table (`twin.registry.CELLS` names the kinds)."""

    mount_height: float  # height of a placed cell body's origin [m]
    top: float  # height of the cells' tops, where parcels rest [m]
    reach: float  # how far outside a footprint a cell's centre can be and still touch the parcel [m]
    # how far outside a footprint a cell's centre can be and its top still carry the parcel [m] (the surface
    # plant weighs the cells within it)
    top_half: float

    def layout(self) -> Layout:
        """Where the cells are."""

    def drives(self, layout: Layout) -> Drives:
        """What each cell of `layout` can deliver."""

    def add_cell(self, spec: mujoco.MjSpec, cell: CellBuild, *, sleep: bool) -> None:
        """Add one cell's bodies, joints, contact geom (named `cell.name`) and actuators to `spec`."""

    def joints(self, model: mujoco.MjModel, names: list[str]) -> CellJoints:
        """The handle on the cell bodies `names` of a compiled model."""

    def drawing(self, layout: Layout) -> CellDrawing:
        """How to draw every cell of `layout` at rest."""
