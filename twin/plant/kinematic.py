"""The paper's simulation model (Eq. 7): the Euler step plus E·w, one scalar w ~ N(0, σ²) per step.

With `plant.dynamics = "friction"` the parcels are dragged instead: each keeps its own velocity,
which moves toward the commanded surface velocity with at most the friction accelerations
(a_max = μ g, α_max from the footprint, `ParcelShape.friction_limits`), integrated in sub-steps
of Ts/10; the rollers' field is held from the start of the step, as on the contact plant.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from twin.errors import TwinError
from twin.flow.geometry import footprints_at, overlapping
from twin.models import scale_into, twist_step
from twin.planar import twist_to_body, twist_to_world
from twin.plant.base import CellSetpoints, ParcelGeometry, Scene, StepLog, left_surface, planar_body_pose
from twin.status import OK, Outcome, RunStatus

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape
    from twin.setup import Setup

E = np.array([1.0, 1.0, 0.1])  # disturbance direction of Eq. 7
FRICTION_SUBSTEPS = 10  # integration steps per control step of the friction dynamics


class KinematicPlant:
    """N independent parcels; each gets its own draw of w every step (σ² is a variance)."""

    lookahead = False  # nothing to prepare: the parcels move as commanded

    def __init__(
        self,
        initial_poses: np.ndarray,
        *,
        ts: float,
        noise_variance: float,
        seed: int,
        geometry: list[ParcelGeometry] | None = None,
        heights: np.ndarray | None = None,
        friction_limits: np.ndarray | None = None,
        surface_half: np.ndarray | None = None,
        bounded: np.ndarray | None = None,
        outline: np.ndarray | None = None,
    ) -> None:
        """`friction_limits` (N, 2) = (a_max, α_max) per parcel switches on the friction dynamics.

        `surface_half` (2,): a parcel whose centre leaves this surface ends the run as on the contact
        plant (a plant fault) — every parcel, or those `bounded` (N,) marks; None: the plane is unbounded.
        `outline` (v, 2): the surface is this polygon instead of the `surface_half` rectangle.
        """
        self._x = np.array(initial_poses, dtype=float).reshape(-1, 3)
        n = len(self._x)
        self._geometry = list(geometry or [ParcelGeometry(half_size=np.array([0.15, 0.1, 0.075]))] * n)
        self._shapes: list[ParcelShape | None] = [None] * n  # what place() put in each slot (flows)
        self._heights = np.full(n, 0.075) if heights is None else np.asarray(heights, dtype=float)
        self._limits = None if friction_limits is None else np.asarray(friction_limits, dtype=float).reshape(n, 2)
        self._velocity = np.zeros((n, 3))  # world-frame (ẋ, ẏ, ω) the parcels move at (friction dynamics)
        self._twist = np.zeros((n, 3))  # the parcel-frame twist they moved with over the last step
        self.log = StepLog()
        self._ts = ts
        self._sigma = float(np.sqrt(noise_variance))
        self._rng = np.random.default_rng(seed)
        self.outcome: Outcome = OK
        self._surface_half = None if surface_half is None else np.asarray(surface_half, dtype=float)
        self._bounded = np.ones(n, dtype=bool) if bounded is None else np.asarray(bounded, dtype=bool)
        self._outline = outline

    @classmethod
    def from_setup(cls, setup: Setup) -> KinematicPlant:
        """The scenario's parcels at their start poses, with its noise, seed and dynamics.

        The grid's surface bounds each parcel whose reference stays on it (the paper's 20 × 10 unit
        path does not, and a flow's parcels leave across the edges by design); an outline bounds every
        parcel of a tracking run (`prepare` refused references that leave it).
        """
        s = setup.scenario
        limits = None
        if s.plant.dynamics == "friction":
            limits = np.array([setup.friction_limits(j) for j in range(len(setup.shapes))])
        half = setup.layout.half_extent
        # the parcels whose references stay on the grid; a flow's leave across the edges by design
        outline = setup.outline
        bounded = [
            setup.flow is None and (outline is not None or bool(np.all(np.abs(ref.states[:, :2]) <= half)))
            for ref in setup.references
        ]
        return cls(
            setup.start_poses,
            ts=s.controller.ts,
            noise_variance=s.plant.noise_variance,
            seed=s.seed,
            geometry=[ParcelGeometry(shape.half_size, shape.vertices, shape.faces) for shape in setup.shapes],
            heights=np.array([shape.bottom for shape in setup.shapes]),
            friction_limits=limits,
            surface_half=half if any(bounded) else None,
            bounded=np.array(bounded),
            outline=outline,
        )

    def observe(self) -> np.ndarray:
        return self._x.copy()

    def twists(self) -> np.ndarray:
        """The twist commanded last (kinematic dynamics: what the parcels moved with), or the dragged velocity now."""
        if self._limits is None:
            return self._twist.copy()
        return twist_to_body(self._velocity, self._x[:, 2])

    def step(self, u: np.ndarray, cells: CellSetpoints | None = None) -> None:
        """u as commanded; cell setpoints (`cells`) have no cells to drive here: u is the twist they carry at."""
        pose = planar_body_pose(self._x)
        pose[:, 2] = self._heights  # resting on the plane z = 0
        u = np.asarray(u, dtype=float).reshape(-1, 3)
        if self._limits is None:
            self._x = twist_step(self._x, u, self._ts)
            self._twist = u.copy()
        else:
            self._drag(u, self._limits)
        if self._sigma > 0.0:
            self._x += self._sigma * self._rng.standard_normal((len(self._x), 1)) * E
        self.log.body_pose.append(pose)  # logged once the step is complete
        if self._surface_half is not None:
            self._check_surface(self._surface_half)

    def _check_surface(self, half: np.ndarray) -> None:
        """A bounded parcel past the surface's edge is a plant fault, as on the contact plant."""
        if not self.outcome.ok:
            return
        for j in np.flatnonzero(self._bounded).tolist():
            fault = left_surface(j, self._x[j], half, self._outline)
            if fault is not None:
                self.outcome = Outcome(RunStatus.PLANT_FAULT, fault)
                return

    def expect(self, predicted: Sequence[np.ndarray]) -> None:
        """Nothing to prepare (`lookahead` is false)."""

    def _drag(self, u: np.ndarray, limits: np.ndarray) -> None:
        """Friction dynamics: velocities move toward the surface's at ≤ (a_max, α_max); slip is what is left."""
        target = twist_to_world(u, self._x[:, 2])
        dt = self._ts / FRICTION_SUBSTEPS
        reach_lin, reach_ang = limits[:, 0] * dt, limits[:, 1] * dt
        for _ in range(FRICTION_SUBSTEPS):
            before = self._velocity.copy()
            self._velocity[:, :2] += scale_into(target[:, :2] - self._velocity[:, :2], reach_lin)
            self._velocity[:, 2] += np.clip(target[:, 2] - self._velocity[:, 2], -reach_ang, reach_ang)
            self._x += 0.5 * dt * (before + self._velocity)  # the velocity ramps linearly within a sub-step
        self.log.slip.append(np.hypot(*(target[:, :2] - self._velocity[:, :2]).T))

    def place(self, j: int, shape: ParcelShape, pose: np.ndarray, twist: np.ndarray, limits: np.ndarray) -> None:
        """Put parcel slot j on the surface at `pose` moving with parcel-frame `twist` (a flow's arrival)."""
        self._x[j] = pose
        self._twist[j] = twist
        self._velocity[j] = twist_to_world(twist, pose[2])
        self._heights[j] = shape.bottom
        self._geometry[j] = ParcelGeometry(shape.half_size, shape.vertices, shape.faces)
        self._shapes[j] = shape
        if self._limits is not None:
            self._limits[j] = limits

    def park(self, j: int, pose: np.ndarray) -> None:
        """Take slot j off the surface to `pose`, at rest."""
        self._x[j] = pose
        self._twist[j] = self._velocity[j] = 0.0

    def parcel_contacts(self, slots: np.ndarray) -> set[tuple[int, int]]:
        """Pairs of `slots` whose footprints overlap now (the kinematic plant's collisions)."""
        outlines = []
        for j in slots:
            shape = self._shapes[j]
            assert shape is not None, f"slot {j} holds no parcel"  # a flow asks for the slots it placed parcels in
            outlines.append(footprints_at(shape.footprint, self._x[j])[0])
        if len(outlines) < 2:
            return set()
        # only footprints whose bounding circles meet can overlap: the exact test runs on those pairs alone
        centres = np.array([o.mean(axis=0) for o in outlines])
        radii = np.array([np.linalg.norm(o - c, axis=1).max() for o, c in zip(outlines, centres, strict=True)])
        near = np.linalg.norm(centres[:, None] - centres[None], axis=-1) <= radii[:, None] + radii[None]
        return {
            (int(slots[b]), int(slots[a]))
            for b, a in zip(*np.nonzero(np.triu(near, 1)), strict=True)
            if overlapping(outlines[a][None], outlines[b][None])[0]
        }

    def metrics(self) -> dict[str, float | int]:
        """Nothing of its own: its slip (friction dynamics) is in the log."""
        return {}

    def enable_camera(self, fps: float) -> None:
        raise TwinError("--render: camera frames need the contact plant (--plant contact)")

    def scene(self) -> Scene:
        return Scene(parcels=list(self._geometry))
