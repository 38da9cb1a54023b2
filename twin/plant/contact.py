"""The contact-level plant: parcels on a MuJoCo roller grid, moved only through friction.

One control step sets the setpoints of the rollers near each parcel (inverse kinematics) and
runs Ts/dt physics steps inside MuJoCo, where the per-joint PIDs track them. The controller only
ever sees the measured parcel poses.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from twin.conveyor.faults import roller_faults
from twin.conveyor.ik import DriveSet, drive_set
from twin.conveyor.mjcf import build_spec, roller_name
from twin.errors import ScenarioError
from twin.plant.base import ParcelGeometry, Scene, StepLog
from twin.plant.camera import Camera
from twin.scenario import Scenario
from twin.unicycle import wrap_angle

MAX_TILT_DEG = 30.0  # a parcel tilted further has tipped over
_FATAL_WARNINGS = {
    mujoco.mjtWarning.mjWARN_BADQACC: "physics unstable (bad qacc)",
    mujoco.mjtWarning.mjWARN_BADQVEL: "physics unstable (bad qvel)",
    mujoco.mjtWarning.mjWARN_BADQPOS: "physics unstable (bad qpos)",
    mujoco.mjtWarning.mjWARN_CONTACTFULL: "contact buffer full",
    mujoco.mjtWarning.mjWARN_CNSTRFULL: "constraint buffer full",
}


def substeps_per_control(ts: float, dt: float) -> int:
    """Ts / dt, which must be a whole number: the control step is an integer multiple of the physics step."""
    n = round(ts / dt)
    if n < 1 or abs(n * dt - ts) > 1e-9 * ts:
        raise ScenarioError(
            f"conveyor.timestep = {dt}: must divide controller.ts = {ts} exactly (e.g. {ts / max(n, 1)})"
        )
    return n


class ContactPlant:
    """N parcels on the generated conveyor; same protocol as the kinematic plant."""

    def __init__(self, scenario: Scenario, start_poses: np.ndarray) -> None:
        cfg = scenario.conveyor
        self._ts = scenario.controller.ts
        self.substeps = substeps_per_control(self._ts, cfg.timestep)
        spec, self.layout, self.shapes = build_spec(scenario, start_poses)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        n = len(self.layout.centers)
        names = [roller_name(*divmod(i, self.layout.cols)) for i in range(n)]
        self._names = names
        steer_j = np.array([m.joint(f"{nm}_steer").id for nm in names])
        spin_j = np.array([m.joint(f"{nm}_spin").id for nm in names])
        self.steer_qpos, self.spin_dof = m.jnt_qposadr[steer_j], m.jnt_dofadr[spin_j]
        self.steer_dof = m.jnt_dofadr[steer_j]
        # with multi-input actuators nu != nactuator: controls are addressed through actuator_ctrladr
        self.steer_ctrl = m.actuator_ctrladr[[m.actuator(f"{nm}_steer").id for nm in names]]
        self.spin_ctrl = m.actuator_ctrladr[[m.actuator(f"{nm}_spin").id for nm in names]]
        parcel_j = [m.joint(f"parcel{j}").id for j in range(len(self.shapes))]
        self.parcel_qpos, self.parcel_dof = m.jnt_qposadr[parcel_j], m.jnt_dofadr[parcel_j]
        self.radius = cfg.roller_radius
        self.margin, self.lookahead = cfg.drive_margin, cfg.lookahead
        self.faults = roller_faults(scenario)
        stuck = ~np.isnan(self.faults.stuck_angle)
        self.data.qpos[self.steer_qpos[stuck]] = self.faults.stuck_angle[stuck]  # seized at their angle
        self._known_dead = self.faults.dead if self.faults.known and self.faults.dead.any() else None
        self._healthy = ~self.faults.dead & ~stuck
        self._known_stuck = self.faults.stuck_angle if self.faults.known and stuck.any() else None
        mujoco.mj_forward(self.model, self.data)
        self.driven = np.zeros(0, dtype=int)
        self.status = "ok"
        self.log = StepLog()
        self._steer_err: list[float] = []
        self._tilt_max = 0.0
        self._physics_s = 0.0
        self._physics_steps = 0
        self._warnings = np.array([self.data.warning[int(w)].number for w in _FATAL_WARNINGS])
        self._camera: Camera | None = None
        self._frame_every = 0

    def observe(self) -> np.ndarray:
        q = self.data.qpos
        out = np.empty((len(self.shapes), 3))
        for j, adr in enumerate(self.parcel_qpos):
            w, x, y, z = q[adr + 3 : adr + 7]
            out[j] = q[adr], q[adr + 1], np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        return out

    def parcel_velocity(self) -> np.ndarray:
        """World-frame planar velocity and yaw rate (N, 3) of each parcel's centre of mass."""
        out = np.empty((len(self.shapes), 3))
        for j, (adr, qadr) in enumerate(zip(self.parcel_dof, self.parcel_qpos, strict=True)):
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, self.data.qpos[qadr + 3 : qadr + 7])
            omega_world = rot.reshape(3, 3) @ self.data.qvel[adr + 3 : adr + 6]
            out[j] = self.data.qvel[adr], self.data.qvel[adr + 1], omega_world[2]
        return out

    def tilt_deg(self) -> np.ndarray:
        """Angle between each parcel's z axis and the vertical [deg]."""
        q = self.data.qpos
        out = np.empty(len(self.shapes))
        for j, adr in enumerate(self.parcel_qpos):
            x, y = q[adr + 4 : adr + 6]
            out[j] = np.degrees(np.arccos(np.clip(1 - 2 * (x * x + y * y), -1.0, 1.0)))
        return out

    def roller_state(self, cells: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Achieved steer angles [rad] and spin rates [rad/s] of `cells`."""
        return self.data.qpos[self.steer_qpos[cells]], self.data.qvel[self.spin_dof[cells]]

    def body_pose(self) -> np.ndarray:
        """(N, 7) parcel positions and xyzw quaternions [m]."""
        out = np.empty((len(self.shapes), 7))
        for j, adr in enumerate(self.parcel_qpos):
            q = self.data.qpos[adr : adr + 7]
            out[j] = *q[:3], q[4], q[5], q[6], q[3]
        return out

    def surface_velocity(self, angle: np.ndarray, spin: np.ndarray) -> np.ndarray:
        """Top-of-roller velocities (m, 2) [m/s] of rollers at steer `angle` [rad] spinning at `spin` [rad/s]."""
        return (spin * self.radius)[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])

    def scene(self) -> Scene:
        """Geometry read back from the compiled model, so what is drawn is what is simulated."""
        m = self.model
        roller = m.geom(self._names[0])
        centers = np.array([m.body(f"{name}_steer").pos for name in self._names])
        parcels = []
        for j in range(len(self.shapes)):
            geom = m.geom(f"parcel{j}")
            if geom.type[0] == mujoco.mjtGeom.mjGEOM_BOX:
                parcels.append(ParcelGeometry(half_size=geom.size.copy()))
                continue
            mesh = m.mesh(int(geom.dataid[0]))
            start, count = int(mesh.vertadr[0]), int(mesh.vertnum[0])
            fstart, fcount = int(mesh.faceadr[0]), int(mesh.facenum[0])
            # mesh data are in the geom frame: bring them into the body frame for drawing
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, geom.quat)
            verts = m.mesh_vert[start : start + count] @ rot.reshape(3, 3).T + geom.pos
            parcels.append(ParcelGeometry(half_size=None, vertices=verts, faces=m.mesh_face[fstart : fstart + fcount]))
        shape = "capsule" if roller.type[0] == mujoco.mjtGeom.mjGEOM_CAPSULE else "cylinder"
        return Scene(
            parcels=parcels,
            surface_half=m.geom("surface").size[:2].copy(),
            roller_centers=centers,
            roller_radius=float(roller.size[0]),
            roller_half_length=float(roller.size[1]),
            roller_shape=shape,
        )

    def step(self, u: np.ndarray, predicted: list[np.ndarray]) -> None:
        d = self.data
        poses = self.observe()
        start_pose = self.body_pose()
        current = d.qpos[self.steer_qpos]
        drive = drive_set(
            self.layout,
            self.shapes,
            poses,
            np.asarray(u, dtype=float),
            predicted,
            current,
            radius=self.radius,
            margin=self.margin,
            lookahead=self.lookahead,
            spin_dead=self._known_dead,
            stuck_angle=self._known_stuck,
        )
        released = np.setdiff1d(self.driven, drive.cells, assume_unique=True)
        d.ctrl[self.spin_ctrl[released]] = 0.0
        d.ctrl[self.steer_ctrl[released]] = current[released]  # stop and hold the angle
        d.ctrl[self.steer_ctrl[drive.cells]] = drive.angle
        d.ctrl[self.spin_ctrl[drive.cells]] = drive.spin
        # sleeping trees with actuators wake only when touched: -0.0 wakes them and changes nothing else
        for dofs in (self.steer_dof[drive.cells], self.spin_dof[drive.cells]):
            still = dofs[d.qvel[dofs] == 0.0]
            d.qvel[still] = -0.0
        self.driven = drive.cells
        start = time.perf_counter()
        mujoco.mj_step(self.model, d, nstep=self.substeps)
        self._physics_s += time.perf_counter() - start
        self._physics_steps += self.substeps
        self._measure(u, drive, start_pose)
        step = len(self.log.body_pose) - 1
        if self._camera is not None and step % self._frame_every == 0:
            self.log.frames.append((step, self._camera.render(d)))

    def enable_camera(self, fps: float) -> None:
        """Render a frame every 1/fps simulated seconds (rounded to whole control steps)."""
        self._frame_every = max(1, round(1.0 / (fps * self._ts)))
        self._camera = Camera(self.model, extent=float(np.max(self.layout.half_extent)))

    def _measure(self, u: np.ndarray, drive: DriveSet, start_pose: np.ndarray) -> None:
        """Log the finished step (all StepLog lists grow together) and check for faults."""
        vel = self.parcel_velocity()
        poses = self.observe()
        commanded = np.column_stack([u[:, 0] * np.cos(poses[:, 2]), u[:, 0] * np.sin(poses[:, 2])])
        log = self.log
        log.body_pose.append(start_pose)
        log.slip.append(np.hypot(*(commanded - vel[:, :2]).T))
        angle, spin = self.roller_state(drive.cells)
        log.driven.append(drive.cells)
        log.commanded.append(self.surface_velocity(drive.angle, drive.spin))
        log.achieved.append(self.surface_velocity(angle, spin))
        # tracking errors of the actuators that work (a faulty roller cannot follow by definition)
        healthy = self._healthy[drive.cells]
        spin_err = (drive.spin - spin)[healthy] * self.radius
        log.roller_error.append(float(np.sqrt(np.mean(spin_err**2))) if spin_err.size else 0.0)
        if healthy.any():
            self._steer_err.append(float(np.sqrt(np.mean(wrap_angle(drive.angle - angle)[healthy] ** 2))))
        tilt = self.tilt_deg()
        self._tilt_max = max(self._tilt_max, float(tilt.max()))
        self.status = self._check(poses, tilt)

    def _check(self, poses: np.ndarray, tilt: np.ndarray) -> str:
        if not np.all(np.isfinite(self.data.qpos)):
            return "physics diverged (non-finite state)"
        counts = np.array([self.data.warning[int(w)].number for w in _FATAL_WARNINGS])
        if np.any(counts > self._warnings):
            return next(
                msg for (w, msg), c, c0 in zip(_FATAL_WARNINGS.items(), counts, self._warnings, strict=True) if c > c0
            )
        half = self.layout.half_extent
        for j, pose in enumerate(poses):
            if np.any(np.abs(pose[:2]) > half):
                return f"parcel {j} left the surface at ({pose[0]:.3f}, {pose[1]:.3f}) m"
            if tilt[j] > MAX_TILT_DEG:
                return f"parcel {j} tipped over ({tilt[j]:.0f}° tilt)"
        return "ok"

    def metrics(self) -> dict[str, float | str]:
        slip = np.concatenate(self.log.slip) if self.log.slip else np.zeros(1)
        roller = np.array(self.log.roller_error) if self.log.roller_error else np.zeros(1)
        return {
            "slip_rms": float(np.sqrt(np.mean(slip**2))),
            "slip_max": float(np.max(slip)),
            "roller_speed_error_rms": float(np.sqrt(np.mean(roller**2))),
            "steer_error_rms": float(np.sqrt(np.mean(np.square(self._steer_err)))) if self._steer_err else 0.0,
            "tilt_max_deg": self._tilt_max,
            "physics_us_per_step": 1e6 * self._physics_s / max(self._physics_steps, 1),
            "physics_steps": self._physics_steps,
            "rollers": len(self.layout.centers),
        }
