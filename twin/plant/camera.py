"""Offscreen MuJoCo camera frames of the contact twin, for recordings (`--render`)."""

from __future__ import annotations

import mujoco
import numpy as np

from twin.errors import TwinError


class Camera:
    """A fixed perspective camera over the conveyor, rendering RGB frames (h, w, 3) uint8."""

    def __init__(self, model: mujoco.MjModel, *, extent: float, width: int = 640, height: int = 480) -> None:
        try:
            self._renderer = mujoco.Renderer(model, height, width)
        except Exception as exc:  # GL context creation fails with backend-specific types
            raise TwinError(
                f"--render: no OpenGL context ({type(exc).__name__}: {exc}); on a headless machine set "
                "MUJOCO_GL=egl (Debian: libegl1 libgl1-mesa-dri) or MUJOCO_GL=osmesa (libosmesa6)"
            ) from None
        self._cam = mujoco.MjvCamera()
        self._cam.lookat[:] = (0.0, 0.0, 0.0)
        self._cam.distance = 2.4 * extent
        self._cam.elevation = -55.0
        self._cam.azimuth = 90.0

    def render(self, data: mujoco.MjData) -> np.ndarray:
        self._renderer.update_scene(data, camera=self._cam)
        return self._renderer.render().copy()

    def close(self) -> None:
        self._renderer.close()
