"""The tables of what a scenario can choose: controllers, plants, reference kinds, cell kinds.

Scenario `choices`, the CLI's `choices`, `twin compare`, the controller shorthands and the docs'
key table are all derived from these, so adding a controller (or plant, reference or cell kind) is one
entry here plus its module. Entries name their implementation as "module:attribute" and import it
on first use, so reading a scenario never loads MuJoCo or a solver.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from twin.cells.tables import OmniwheelHexConfig
from twin.control.tables import FeedforwardConfig, LmpcConfig, NmpcConfig


@dataclass(frozen=True)
class Entry:
    """One choice: its name, what implements it, a one-line description, and its own table (if any)."""

    name: str
    target: str | type  # "module:attribute", imported on first use; or the class itself (a plug-in)
    doc: str
    table: type | None = None

    def load(self) -> Any:
        """The implementing object, imported now."""
        if not isinstance(self.target, str):
            return self.target
        module, attribute = self.target.split(":")
        return getattr(importlib.import_module(module), attribute)


class Registry(Mapping[str, Entry]):
    """Name → Entry, in declaration order."""

    def __init__(self, what: str, *entries: Entry) -> None:
        self.what = what
        self._entries = {entry.name: entry for entry in entries}

    def __getitem__(self, name: str) -> Entry:
        return self._entries[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self._entries)

    def load(self, name: str) -> Any:
        return self._entries[name].load()

    def add(self, entry: Entry) -> None:
        """Register a choice from outside the package (a plug-in): it is accepted and listed from now on.

        A plug-in's entry has no scenario table of its own (tables are part of the schema, built
        once); a name already taken is refused rather than replaced.
        """
        if entry.name in self._entries:
            raise ValueError(f"{self.what} {entry.name!r} is registered already")
        if entry.table is not None:
            raise ValueError(f"{self.what} {entry.name!r}: a plug-in has no table; keep its settings on its class")
        self._entries[entry.name] = entry


CONTROLLERS = Registry(
    "controller",
    Entry("lmpc", "twin.control.lmpc:LinearMPC", "linear MPC, a condensed QP (paper Eq. 5)", LmpcConfig),
    Entry("nmpc", "twin.control.nmpc:NonlinearMPC", "nonlinear MPC, RK4 multiple shooting (paper Eq. 6)", NmpcConfig),
    Entry(
        "feedforward",
        "twin.control.feedforward:FeedforwardController",
        "reference feed-forward plus PD on the pose error (the paper's classical baseline)",
        FeedforwardConfig,
    ),
)

# the controllers that keep separation rows against their neighbours (flow.coordination = "mpc")
SEPARATED_CONTROLLERS = ("lmpc", "nmpc")

PLANTS = Registry(
    "plant",
    Entry("kinematic", "twin.plant.kinematic:KinematicPlant", "the paper's model with its noise (Eq. 7)"),
    Entry(
        "surface",
        "twin.plant.surface:SurfacePlant",
        "MuJoCo parcels on static cell tops moving as the actuators respond (no roller bodies)",
    ),
    Entry("contact", "twin.plant.contact:ContactPlant", "MuJoCo rollers moving the parcels by friction"),
)

# the plants that simulate the parcels in MuJoCo on the cells (their checks, camera and timestep apply)
MUJOCO_PLANTS = ("surface", "contact")

REFERENCES = Registry(
    "reference",
    Entry("figure8", "twin.reference:figure8_reference", "lemniscate of Gerono spanning size"),
    Entry("circle", "twin.reference:circle_reference", "ellipse of diameters size"),
    Entry("lane_change", "twin.reference:lane_change_reference", "straight run with lateral shifts of size[1]"),
    Entry("route", "twin.reference:route_reference", "straight segments through waypoints with fillets"),
    Entry("csv", "twin.reference:csv_reference", "a CSV file t,x,y[,theta]"),
)

CELLS = Registry(
    "cell",
    Entry(
        "steerable_roller",
        "twin.cells.steerable_roller:SteerableRoller",
        "the paper's steerable rollers (steering and spin) on a rows x cols grid at pitch",
    ),
    Entry(
        "omniwheel_hex",
        "twin.cells.omniwheel_hex:OmniwheelHex",
        "Celluveyor-style hexagonal modules of side hex_side, three omni-wheels each at 120° (rows x cols modules)",
        OmniwheelHexConfig,
    ),
)
