"""The parcels' bodies in the compiled model as slots: a flow's arrival takes a slot, its departure parks it.

One compiled model serves every arrival: a slot's geom takes the box's size (with its bounding
sphere and box), its body the mass and inertia (and the inverse weights the constraint solver
scales contacts by), and its contact pairs the friction of the new parcel.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from twin.conveyor.mjcf import PARK_Z
from twin.planar import to_world
from twin.plant.base import ParcelGeometry
from twin.plant.mjstate import ParcelBodies

if TYPE_CHECKING:
    from twin.conveyor.parcels import ParcelShape


class ParcelSlots:
    """Placing, parking and reading the parcel bodies of `model`/`data`; `shapes` is the plant's list, kept current."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        parcels: ParcelBodies,
        shapes: list[ParcelShape],
        roller_friction: float,
        top: float,
    ) -> None:
        self.model, self.data, self.parcels, self.shapes = model, data, parcels, shapes
        self.roller_friction, self.top = roller_friction, top

    def place(self, j: int, shape: ParcelShape, pose: np.ndarray, twist: np.ndarray) -> None:
        """Put parcel slot j (a box) on the rollers at `pose` moving with parcel-frame `twist` (a flow's arrival).

        The slot's geom takes the box's size (with its bounding sphere and box), its body the mass
        and inertia (and the inverse weights the constraint solver scales contacts by), and its
        contact pairs the friction of the new parcel: one compiled model serves every arrival.
        """
        m, d = self.model, self.data
        body, geom = self.parcels.body[j], self.parcels.geom[j]
        half = np.asarray(shape.half_size, dtype=float)
        m.geom_size[geom] = half
        m.geom_rbound[geom] = float(np.linalg.norm(half))
        m.geom_aabb[geom] = [0.0, 0.0, 0.0, *half]
        m.geom_friction[geom, 0] = shape.friction
        inertia = np.diag(shape.inertia).copy()
        m.body_mass[body] = shape.mass
        m.body_inertia[body] = inertia
        m.body_invweight0[body] = [1.0 / shape.mass, float(np.mean(1.0 / inertia))]
        dof = self.parcels.dof[j]
        m.dof_invweight0[dof : dof + 3] = 1.0 / shape.mass
        m.dof_invweight0[dof + 3 : dof + 6] = float(np.mean(1.0 / inertia))
        m.body_gravcomp[body] = 0.0
        self.shapes[j] = shape
        for pair in self.pairs_of(geom):
            other = int(m.pair_geom2[pair] if m.pair_geom1[pair] == geom else m.pair_geom1[pair])
            slot = np.flatnonzero(self.parcels.geom == other)
            if slot.size:
                mu = min(shape.friction, self.shapes[int(slot[0])].friction)
            elif m.geom(other).name.startswith("outfeed"):
                continue
            else:
                mu = min(self.roller_friction, shape.friction)
            m.pair_friction[pair, :2] = mu
        adr, vadr = self.parcels.qpos[j], self.parcels.dof[j]
        top = self.top
        d.qpos[adr : adr + 7] = [
            pose[0],
            pose[1],
            top + shape.bottom,
            np.cos(pose[2] / 2),
            0.0,
            0.0,
            np.sin(pose[2] / 2),
        ]
        vx, vy = to_world(twist[:2], pose[2])
        d.qvel[vadr : vadr + 6] = [vx, vy, -0.0, 0.0, 0.0, twist[2]]

    def park(self, j: int, pose: np.ndarray) -> None:
        """Take slot j off the surface to `pose`, at rest, floating without contacts (held by gravity compensation)."""
        m, d = self.model, self.data
        adr, vadr = self.parcels.qpos[j], self.parcels.dof[j]
        d.qpos[adr : adr + 7] = [pose[0], pose[1], PARK_Z, 1.0, 0.0, 0.0, 0.0]
        d.qvel[vadr : vadr + 6] = 0.0
        m.body_gravcomp[self.parcels.body[j]] = 1.0

    def pairs_of(self, geom: int) -> np.ndarray:
        """The contact pairs (explicit in the model) that `geom` takes part in."""
        m = self.model
        return np.flatnonzero((m.pair_geom1 == geom) | (m.pair_geom2 == geom))

    def contacts(self, slots: np.ndarray) -> set[tuple[int, int]]:
        """Pairs of `slots` whose parcels touch now, from MuJoCo's contacts."""
        d = self.data
        geoms = d.contact.geom[: d.ncon]
        dist = d.contact.dist[: d.ncon]
        slot_of = {int(self.parcels.geom[j]): int(j) for j in slots}
        out = set()
        for (g1, g2), gap in zip(geoms, dist, strict=True):
            if gap <= 0.0 and int(g1) in slot_of and int(g2) in slot_of:
                a, b = slot_of[int(g1)], slot_of[int(g2)]
                out.add((min(a, b), max(a, b)))
        return out

    def geometry(self, j: int) -> ParcelGeometry:
        """How to draw slot j's parcel, read back from the compiled model (a box, or a mesh in the body frame)."""
        m = self.model
        geom = m.geom(f"parcel{j}")
        if geom.type[0] == mujoco.mjtGeom.mjGEOM_BOX:
            return ParcelGeometry(half_size=geom.size.copy())
        mesh = m.mesh(int(geom.dataid[0]))
        start, count = int(mesh.vertadr[0]), int(mesh.vertnum[0])
        fstart, fcount = int(mesh.faceadr[0]), int(mesh.facenum[0])
        # mesh data are in the geom frame: bring them into the body frame for drawing
        rot = np.empty(9)
        mujoco.mju_quat2Mat(rot, geom.quat)
        verts = m.mesh_vert[start : start + count] @ rot.reshape(3, 3).T + geom.pos
        return ParcelGeometry(half_size=None, vertices=verts, faces=m.mesh_face[fstart : fstart + fcount])
