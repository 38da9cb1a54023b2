"""Reading the MuJoCo state of the parcels by address, and spotting a diverging simulation.

The contact plant composes these: `ParcelBodies` reads poses, velocities and tilts of the free
parcels (the cells' joints are their kind's: `twin.cells`); `physics_fault` turns MuJoCo's own
warnings into a stop reason.
"""

from __future__ import annotations

import mujoco
import numpy as np

from twin.compiled import jit, warm_with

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

    def __len__(self) -> int:
        return len(self.qpos)

    def state(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Planar poses (N, 3) = (x, y, yaw), world velocities (N, 3) = (ẋ, ẏ, ω) at the centres, tilts (N,) [deg].

        The yaw rate is the world z of the body-frame angular velocity: the rotation matrix's last row
        (from the unit quaternion) dotted with it. The tilt is the angle between the parcel's z axis
        and the vertical. One compiled read for all three (a control step's plant log needs each).
        """
        n = len(self.qpos)
        poses, velocities, yaw, tilt = np.empty((n, 3)), np.empty((n, 3)), np.empty((2, n)), np.empty(n)
        _read(data.qpos, data.qvel, self.qpos, self.dof, poses, velocities, yaw, tilt)
        # numpy's vectorised arctan2 and arccos: the compiled ones (libm's) differ from them in the last bit
        poses[:, 2] = np.arctan2(yaw[0], yaw[1])
        return poses, velocities, np.degrees(np.arccos(tilt))

    def body_poses(self, data: mujoco.MjData) -> np.ndarray:
        """(N, 7) parcel positions and xyzw quaternions [m]."""
        return data.qpos[self.qpos[:, None] + _XYZ_XYZW]


@jit
def _read(qpos, qvel, adr, dof, poses, velocities, yaw, tilt):
    """`ParcelBodies.state`'s arithmetic per free joint (qpos: position, wxyz quaternion; dofs: linear, body angular).

    Left for numpy: yaw = arctan2(yaw[0], yaw[1]) and tilt = arccos(tilt), the cosine of the tilt clipped to ±1.
    """
    for j in range(len(adr)):
        a, d = adr[j], dof[j]
        w, x, y, z = qpos[a + 3], qpos[a + 4], qpos[a + 5], qpos[a + 6]
        poses[j, 0], poses[j, 1] = qpos[a], qpos[a + 1]
        yaw[0, j] = 2 * (w * z + x * y)
        yaw[1, j] = 1 - 2 * (y * y + z * z)
        velocities[j, 0], velocities[j, 1] = qvel[d], qvel[d + 1]
        velocities[j, 2] = (
            2 * (x * z - w * y) * qvel[d + 3]
            + 2 * (y * z + w * x) * qvel[d + 4]
            + (w * w - x * x - y * y + z * z) * qvel[d + 5]
        )
        tilt[j] = min(max(1 - 2 * (x * x + y * y), -1.0), 1.0)


warm_with(
    lambda: _read(
        np.zeros(7),
        np.zeros(6),
        np.zeros(1, np.int32),
        np.zeros(1, np.int32),
        np.empty((1, 3)),
        np.empty((1, 3)),
        np.empty((2, 1)),
        np.empty(1),
    )
)


def warning_counts(data: mujoco.MjData) -> np.ndarray:
    """How often each fatal MuJoCo warning has fired so far."""
    return data.warning.number[_FATAL_INDEX]  # one vectorised read: the per-warning loop cost 20 µs a control step


def physics_fault(data: mujoco.MjData, baseline: np.ndarray) -> str | None:
    """Why the simulation cannot go on (a non-finite state or a new fatal warning), or None."""
    if not np.isfinite(data.qpos).all():
        return "physics diverged (non-finite state)"
    new = warning_counts(data) > baseline
    return next((message for message, fired in zip(_FATAL_WARNINGS.values(), new.tolist(), strict=True) if fired), None)
