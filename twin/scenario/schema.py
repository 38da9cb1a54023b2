"""The scenario schema: frozen dataclasses that check themselves (see `twin.fields`).

A scenario names the reference, the controller, the plant, the conveyor, the parcels and the
faults. The allowed controller, plant and reference kinds come from `twin.registry`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from twin.conveyor.outlined import outline_of, surface_layout
from twin.errors import ScenarioError
from twin.fields import Checked, key, spec
from twin.flow.config import FlowConfig
from twin.flow.section import Section
from twin.models import DYNAMICS
from twin.registry import CELLS, MUJOCO_PLANTS, PLANTS, SEPARATED_CONTROLLERS
from twin.scenario.controller_config import ControllerConfig
from twin.scenario.conveyor_config import ConveyorConfig
from twin.scenario.limits import NAME_BYTES, NAME_PATTERN
from twin.scenario.reference_config import ReferenceConfig
from twin.scenario.serve_config import SensorsConfig, ServeConfig


@dataclass(frozen=True)
class PlantConfig(Checked):
    """What the controller drives: the kinematic model with noise (Eq. 7) or the MuJoCo contact twin."""

    SECTION = "plant"
    kind: str = spec("kinematic", choices=PLANTS.names, doc="plant")
    noise_variance: float = spec(
        0.0011, lo=0.0, hi=1.0, doc="σ² of the scalar disturbance w (Eq. 7, kinematic plant); 0 disables"
    )
    dynamics: str = spec(
        "kinematic",
        choices=DYNAMICS,
        doc="kinematic plant: moves as commanded, or (friction) dragged toward the command at ≤ μ g",
    )


@dataclass(frozen=True)
class ParcelConfig(Checked):
    """A free body moved only by friction: a box, or a mesh whose mass properties trimesh computes."""

    SECTION = "parcel"
    size: tuple[float, ...] = spec((0.3, 0.2, 0.15), length=3, lo=1e-3, hi=100.0, doc="box edges (x, y, z) [m]")
    mass: float = spec(5.0, lo=1e-3, hi=1e4, doc="mass [kg]")
    friction: float = spec(1.0, lo=0.0, lo_open=True, hi=10.0, doc="sliding friction coefficient")
    mesh: str = spec("", doc="STL/OBJ file; when set it replaces the box (size is then unused)")
    mesh_scale: float = spec(1.0, lo=1e-6, hi=1e6, doc="factor from mesh units to metres")
    reference: ReferenceConfig = spec(ReferenceConfig(), doc="this parcel's own path ([[parcels]] only)")


@dataclass(frozen=True)
class FaultsConfig(Checked):
    """Faults a real conveyor has: dead rollers, stuck steering, a noisy and late pose measurement."""

    SECTION = "faults"
    dead_rollers: float | tuple[tuple[int, ...], ...] = spec(
        0.0,
        lo=0.0,
        hi=1.0,
        item_length=2,
        doc="fraction of rollers dead (drawn with the seed), or [[row, col], ...]; omniwheel_hex: "
        "[[row, 3·col + wheel], ...] (module row and column, wheel 0, 1, 2 at 0°, 120°, 240° from its centre)",
    )
    dead_mode: str = spec(
        "free", choices=("free", "stuck"), doc="a dead spin motor free-wheels, or its roller is seized (brakes)"
    )
    stuck_steering: tuple[tuple[float, ...], ...] = spec(
        (),
        item_length=3,
        doc="[[row, col, angle_rad], ...] rollers whose steering is stuck at an angle (|angle| ≤ π); "
        "only cells that steer",
    )
    known: bool = spec(True, doc="the IK knows the faults: skips dead rollers, spins stuck ones along their angle")
    pose_noise: tuple[float, ...] = spec(
        (0.0, 0.0, 0.0), length=3, lo=0.0, hi=1.0, doc="pose measurement noise σ (x, y, θ) [m, m, rad]"
    )
    pose_delay: int = spec(0, lo=0, hi=1000, doc="pose measurement delay [control steps]")

    def check(self, where: str) -> None:
        for i, (row, col, angle) in enumerate(self.stuck_steering):
            if row != int(row) or col != int(col) or row < 0 or col < 0:
                raise ScenarioError(
                    f"{key(where, 'stuck_steering')}[{i}] = [{row:g}, {col:g}, {angle:g}]: "
                    "allowed: whole row and column numbers ≥ 0"
                )
            if abs(angle) > math.pi:
                raise ScenarioError(
                    f"{key(where, 'stuck_steering')}[{i}] = [{row:g}, {col:g}, {angle:g}]: "
                    "angle out of range; allowed: |angle| ≤ π rad"
                )

    @property
    def any(self) -> bool:
        """Whether any fault is injected."""
        return bool(self.dead_rollers) or bool(self.stuck_steering) or any(self.pose_noise) or self.pose_delay > 0


@dataclass(frozen=True)
class Scenario(Checked):
    """One fully validated experiment; file paths inside it are absolute."""

    name: str = spec("scenario", doc="label used in outputs (letters, digits, space, . _ + -; at most 100)")
    seed: int = spec(0, lo=0, hi=2**63 - 1, doc="seed of every random draw")
    description: str = spec("", doc="free text")
    reference: ReferenceConfig = spec(ReferenceConfig())
    controller: ControllerConfig = spec(ControllerConfig())
    plant: PlantConfig = spec(PlantConfig())
    conveyor: ConveyorConfig = spec(ConveyorConfig())
    parcel: ParcelConfig = spec(ParcelConfig())
    parcels: tuple[ParcelConfig, ...] = spec(
        (), max_length=64, doc="several parcels, each with its own [parcels.reference]"
    )
    faults: FaultsConfig = spec(FaultsConfig())
    flow: FlowConfig = spec(FlowConfig(), doc="a stream of parcels instead of [parcel]/[[parcels]] and [reference]")
    sensors: SensorsConfig = spec(SensorsConfig(), doc="photo-eyes a served twin reports (twin serve)")
    serve: ServeConfig = spec(ServeConfig(), doc="how a served twin treats a client's commands (twin serve)")

    def check(self, where: str) -> None:
        if self.flow.on:
            # the surface its cell kind lays out
            layout = surface_layout(CELLS.load(self.conveyor.cell)(self.conveyor), self.conveyor)
            outline = outline_of(layout)
            if outline is None:
                hx, hy = (float(v) for v in layout.half_extent)
                self.flow.check_on_section((hx, hy), layout.pitch)
            else:  # infeed and exits on the outline's edges, checked as the section is laid out
                self.flow.check_sizes(layout.pitch)
                Section.of(self.flow, layout.half_extent, outline)
            if self.flow.speed > self.controller.v_max:
                raise ScenarioError(
                    f"flow.speed = {self.flow.speed:g}: above controller.v_max = {self.controller.v_max:g}, the "
                    "plans would ask more than the controllers may command; allowed: ≤ controller.v_max"
                )
            if self.flow.coordination == "mpc" and self.controller.kind not in SEPARATED_CONTROLLERS:
                raise ScenarioError(
                    f"flow.coordination = 'mpc': the separation constraints are built into the MPCs, not "
                    f"controller.kind = {self.controller.kind!r}; allowed: controller.kind = 'lmpc' or 'nmpc'"
                )
            if self.controller.model != "holonomic":
                raise ScenarioError(
                    f"controller.model = {self.controller.model!r}: a flow's plans move parcels sideways at a set "
                    "heading; allowed: 'holonomic' with [flow]"
                )
        too_long = len(self.name) > 100 or len(self.name.encode()) > NAME_BYTES
        if not NAME_PATTERN.fullmatch(self.name) or self.name in (".", "..") or too_long:
            raise ScenarioError(
                f"name = {self.name!r}: allowed: letters, digits, spaces and . _ + - "
                f"(no path separators), starting with a letter or digit, at most 100 characters and "
                f"{NAME_BYTES} bytes in UTF-8 (run folders are named after it, and a folder name holds 255 bytes)"
            )
        if self.plant.kind in MUJOCO_PLANTS and self.plant.dynamics != "kinematic":
            raise ScenarioError(
                f"plant.dynamics = {self.plant.dynamics!r}: has no effect on the {self.plant.kind} plant (its "
                "friction is MuJoCo's); allowed: with plant.kind = 'kinematic' (twin compare: add --plant kinematic)"
            )
        if self.plant.kind in MUJOCO_PLANTS:
            ts, dt = self.controller.ts, self.conveyor.timestep
            n = round(ts / dt)
            if n < 1 or abs(n * dt - ts) > 1e-9 * ts:
                raise ScenarioError(
                    f"conveyor.timestep = {dt}: must divide controller.ts = {ts} exactly; "
                    f"allowed: e.g. {ts / max(n, 1):g}"
                )

    @property
    def substeps(self) -> int:
        """Physics steps per control step, Ts / dt (checked to be whole for the contact plant)."""
        return round(self.controller.ts / self.conveyor.timestep)

    @property
    def parcel_list(self) -> tuple[ParcelConfig, ...]:
        """Every parcel with its reference: the [[parcels]] entries, or [parcel] following [reference]."""
        if self.parcels:
            return self.parcels
        return (dataclasses.replace(self.parcel, reference=self.reference),)

    def parcel_label(self, j: int) -> str:
        """How messages name parcel j: `parcel` alone, or `parcels[j]`."""
        return f"parcels[{j}]" if self.parcels else "parcel"

    def reference_label(self, j: int) -> str:
        """How messages name parcel j's reference table."""
        return f"parcels[{j}].reference" if self.parcels else "reference"

    def to_dict(self) -> dict[str, Any]:
        """Plain nested tables (JSON-ready) that `from_dict` turns back into this scenario."""
        data = dataclasses.asdict(self)
        if self.flow.on:
            for table in ("parcel", "parcels", "reference"):
                data.pop(table)
            return data
        data.pop("flow")
        if self.parcels:
            data.pop("parcel")
            data.pop("reference")
        else:
            data.pop("parcels")
            data["parcel"].pop("reference")  # the single parcel follows [reference]
        return data
