"""State estimation (`controller.estimator`): a Kalman filter per parcel, predicted through the pose delay.

The sensor hands the controllers a pose that is noisy (`faults.pose_noise`) and `faults.pose_delay`
steps old. With ``kalman`` each parcel's filter runs at the time its latest measurement describes:

- predict: the pose moves one Euler step of the controller's model (`ParcelModel.pose_step`) under
  the twist commanded then, linearised at the estimate (an extended Kalman filter; the heading is the
  only nonlinearity), P ← A P Aᵀ + Q;
- update: with the measurement z of that time, the heading innovation wrapped to (−π, π],
  K = P (P + R)⁻¹, x ← x + K (z − x), P ← (I − K) P;
- then the estimate the controller receives is that pose predicted through the `pose_delay` steps
  since, under the commands of those steps (known: the episode applied them). Without noise and with
  an exact model (the kinematic plant) this is the true pose.

The twist handed on (what friction-dynamics controllers read) is the model's: the last command
(ν⁺ = u), or the measured twist before the first command.

Covariances: R = diag(pose_noise²) + R_FLOOR; Q = σ² E Eᵀ + Q_FLOOR, σ² = `plant.noise_variance`
and E = (1, 1, 0.1) the kinematic plant's disturbance direction (Eq. 7). The floors stand for
what neither key describes (the contact plant's model mismatch, a measurement without noise): a
filter told Q = R = 0 would neither move nor listen.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from twin.models import NX, ParcelModel
from twin.planar import wrap_scalar

if TYPE_CHECKING:
    from twin.scenario.schema import Scenario

ESTIMATORS = ("none", "kalman")
# model mismatch per control step, σ = 1 mm and 10 mrad: what the controller's model misses on the contact plant
Q_FLOOR = np.array([1e-3, 1e-3, 1e-2]) ** 2
# a noise-free measurement still gets σ = 10 µm and 0.1 mrad, so that its gain stays just below 1
R_FLOOR = np.array([1e-5, 1e-5, 1e-4]) ** 2


def noise_covariances(scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """(Q, R) (3, 3) each: the process noise per control step and the measurement noise, from the scenario."""
    from twin.plant.kinematic import E  # the disturbance direction the kinematic plant applies

    q = scenario.plant.noise_variance * np.outer(E, E) + np.diag(Q_FLOOR)
    r = np.diag(np.square(scenario.faults.pose_noise)) + np.diag(R_FLOOR)
    return q, r


class PoseFilter:
    """One parcel's filter: its pose at the time of its latest measurement, and the commands since."""

    def __init__(
        self, model: ParcelModel, ts: float, q: np.ndarray, r: np.ndarray, measurement: np.ndarray, *, pid: int = 0
    ) -> None:
        """Start at `measurement` (pose (3,), twist (3,)), with the measurement's covariance as its uncertainty."""
        self.model, self.ts, self.q, self.r, self.pid = model, ts, q, r, pid
        self.x = np.array(measurement[:NX], dtype=float)
        self.P = r.copy()
        self.nu = model.inputs(measurement[NX : NX + 3]) if len(measurement) >= 6 else np.zeros(model.nu)
        self.twist = np.array(measurement[NX : NX + 3], dtype=float) if len(measurement) >= 6 else np.zeros(3)
        self.pending: deque[np.ndarray] = deque()  # twists commanded since the filter's time (3,) each
        self.gain = np.zeros((NX, NX))  # the last update's K

    def commanded(self, twist: np.ndarray) -> None:
        """The twist (3,) the parcel was commanded this step."""
        self.pending.append(np.array(twist, dtype=float))
        self.twist = self.pending[-1]

    def predict(self) -> None:
        """Move the filter's time one step on, under the oldest pending command."""
        u = self.model.inputs(self.pending.popleft())
        self.x, a = self.model.pose_step(self.x, self.nu, u, self.ts)
        self.P = a @ self.P @ a.T + self.q
        self.nu = u

    def update(self, z: np.ndarray) -> None:
        """Correct with the measured pose z (3,) of the filter's time."""
        innovation = np.asarray(z[:NX], dtype=float) - self.x
        innovation[2] = wrap_scalar(float(innovation[2]))
        self.gain = self.P @ np.linalg.inv(self.P + self.r)
        self.x = self.x + self.gain @ innovation
        self.P = (np.eye(NX) - self.gain) @ self.P
        self.P = 0.5 * (self.P + self.P.T)

    def current(self) -> np.ndarray:
        """The estimate now (6,): the pose predicted through the pending commands, and the model's twist."""
        x, nu = self.x, self.nu
        for twist in self.pending:
            u = self.model.inputs(twist)
            x, _ = self.model.pose_step(x, nu, u, self.ts)
            nu = u
        return np.concatenate([x, self.twist])


class KalmanEstimator:
    """The filters of the parcels on the surface, by slot; a slot's filter starts when a parcel enters it."""

    def __init__(
        self, models: Callable[[int], ParcelModel], *, ts: float, delay: int, q: np.ndarray, r: np.ndarray
    ) -> None:
        """`models(pid)` is what parcel pid's controller predicts with; `delay` the measurement's age [steps]."""
        self.models, self.ts, self.delay, self.q, self.r = models, ts, delay, q, r
        self.filters: dict[int, PoseFilter] = {}
        self._started: dict[int, int] = {}  # slot -> the step its parcel entered

    def estimate(self, k: int, measured: np.ndarray, active: np.ndarray, ids: list[int]) -> np.ndarray:
        """Step k's estimates (slots, 6) from its measurements (slots, 6); parked slots keep their measurement."""
        out = np.array(measured, dtype=float)
        on = set()
        for j, pid in zip(active.tolist(), ids, strict=True):
            on.add(j)
            f = self.filters.get(j)
            if f is None or f.pid != pid:
                f = self.filters[j] = PoseFilter(self.models(pid), self.ts, self.q, self.r, measured[j], pid=pid)
                self._started[j] = k
            # the filter describes step k − len(pending), the measurement step max(entry, k − delay):
            # one step on (at most) and the measurement of that step folded in
            while len(f.pending) > max(0, min(self.delay, k - self._started[j])):
                f.predict()
                f.update(measured[j])
            out[j] = f.current()
        for j in [j for j in self.filters if j not in on]:  # parcels that left
            del self.filters[j], self._started[j]
        return out

    def commanded(self, u: np.ndarray, active: np.ndarray) -> None:
        """The twists (slots, 3) the episode applied this step, told to the active slots' filters."""
        for j in active.tolist():
            f = self.filters.get(j)
            if f is not None:
                f.commanded(u[j])


def make_estimator(scenario: Scenario, models: Callable[[int], ParcelModel]) -> KalmanEstimator | None:
    """The estimator `controller.estimator` names (None for "none": the controllers see the measurement)."""
    if scenario.controller.estimator == "none":
        return None
    q, r = noise_covariances(scenario)
    return KalmanEstimator(models, ts=scenario.controller.ts, delay=scenario.faults.pose_delay, q=q, r=r)
