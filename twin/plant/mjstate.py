"""Reading the MuJoCo state of the parcels by address, and spotting a diverging simulation.

The contact plant composes these: `ParcelBodies` reads poses, velocities and tilts of the free
parcels (the cells' joints are their kind's: `twin.cells`); `physics_fault` turns MuJoCo's own
warnings into a stop reason.
"""

from __future__ import annotations

import mujoco
import numpy as np

_FATAL_WARNINGS = {
    mujoco.mjtWarning.mjWARN_BADQACC: "physics unstable (bad qacc)",
    mujoco.mjtWarning.mjWARN_BADQVEL: "physics unstable (bad qvel)",
    mujoco.mjtWarning.mjWARN_BADQPOS: "physics unstable (bad qpos)",
    mujoco.mjtWarning.mjWARN_CONTACTFULL: "contact buffer full",
    mujoco.mjtWarning.mjWARN_CNSTRFULL: "constraint buffer full",
}
_FATAL_INDEX = np.array([int(w) for w in _FATAL_WARNINGS])
_XYZ_XYZW = np.array([0, 1, 2, 4, 5, 6, 3])  # a free joint's qpos (x, y, z, w, x, y, z) as position and xyzw


class ParcelBodies:
    """The free joints of parcels parcel0 … parcel{n−1}."""

    def __init__(self, model: mujoco.MjModel, n: int) -> None:
        joints = [model.joint(f"parcel{j}").id for j in range(n)]
        self.qpos = model.jnt_qposadr[joints]
        self.dof = model.jnt_dofadr[joints]
        self.body = np.array([model.body(f"parcel{j}").id for j in range(n)], dtype=int)
        self.geom = np.array([model.geom(f"parcel{j}").id for j in range(n)], dtype=int)
        self._qpos7 = self.qpos[:, None] + np.arange(7)  # each free joint's qpos: position, wxyz quaternion
        self._dof6 = self.dof[:, None] + np.arange(6)  # and its dofs: linear, then body-frame angular velocity

    def __len__(self) -> int:
        return len(self.qpos)

    def poses(self, data: mujoco.MjData) -> np.ndarray:
        """Planar poses (N, 3) = (x, y, yaw) [m, m, rad]."""
        q = data.qpos[self._qpos7]  # one gather: (N, 7) position and wxyz quaternion
        w, qx, qy, qz = q[:, 3], q[:, 4], q[:, 5], q[:, 6]
        return np.column_stack([q[:, 0], q[:, 1], np.arctan2(2 * (w * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))])

    def velocities(self, data: mujoco.MjData, which: np.ndarray | None = None) -> np.ndarray:
        """World-frame planar velocity and yaw rate (N, 3) of each parcel's centre of mass (or of parcels `which`).

        The yaw rate is the world z of the body-frame angular velocity: the rotation matrix's last row
        (from the unit quaternion) dotted with it, for every parcel at once.
        """
        qpos7, dof6 = (self._qpos7, self._dof6) if which is None else (self._qpos7[which], self._dof6[which])
        q, v = data.qpos[qpos7], data.qvel[dof6]
        w, x, y, z = q[:, 3], q[:, 4], q[:, 5], q[:, 6]
        omega_z = (
            2 * (x * z - w * y) * v[:, 3] + 2 * (y * z + w * x) * v[:, 4] + (w * w - x * x - y * y + z * z) * v[:, 5]
        )
        return np.column_stack([v[:, 0], v[:, 1], omega_z])

    def tilts_deg(self, data: mujoco.MjData) -> np.ndarray:
        """Angle between each parcel's z axis and the vertical [deg]."""
        q = data.qpos
        x, y = q[self.qpos + 4], q[self.qpos + 5]
        return np.degrees(np.arccos(np.clip(1 - 2 * (x * x + y * y), -1.0, 1.0)))

    def body_poses(self, data: mujoco.MjData) -> np.ndarray:
        """(N, 7) parcel positions and xyzw quaternions [m]."""
        return data.qpos[self.qpos[:, None] + _XYZ_XYZW]


def warning_counts(data: mujoco.MjData) -> np.ndarray:
    """How often each fatal MuJoCo warning has fired so far."""
    return data.warning.number[_FATAL_INDEX]  # one vectorised read: the per-warning loop cost 20 µs a control step


def physics_fault(data: mujoco.MjData, baseline: np.ndarray) -> str | None:
    """Why the simulation cannot go on (a non-finite state or a new fatal warning), or None."""
    if not np.all(np.isfinite(data.qpos)):
        return "physics diverged (non-finite state)"
    counts = warning_counts(data)
    for message, count, before in zip(_FATAL_WARNINGS.values(), counts, baseline, strict=True):
        if count > before:
            return message
    return None
