"""The surface plant's actuators: each cell's steering and spin as a rate limit followed by a first-order lag.

A cell's channel (its steering angle, its spin rate) follows its setpoint as a rate-limited
setpoint r(t) (at most `rate` per second towards the target) through a first-order lag of time
constant `tau`: ẏ = (r − y)/τ. Both are solved in closed form, so a channel's state at any time
follows from where it stood when its target last changed: a cell nobody drives costs nothing,
whatever the size of the grid.

The numbers are the contact plant's own: `measured(kind, dt, key=...)` builds one cell of the kind as the
contact plant does (its PIDs, torque limits, inertias), steps its setpoints in MuJoCo and fits
(rate, tau) to the step responses. On the default steerable roller (measured with dt = 2 ms;
tests/test_surface.py checks them against the physics): the spin ramps at 950 rad/s² (torque
limit over inertia: 915; a 0.3 m/s step in 13 ms) with τ = 0.29 ms; the steering at 18.7 rad/s
(its `steer_slewmax`: 20) with τ = 14.9 ms, and a 9 % overshoot the model leaves out.
"""

from __future__ import annotations

import math
from collections.abc import Hashable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from twin.cells.base import CellKind

STEP_SPEED = 0.3  # surface speed of the measured spin step [m/s] (the default figure-eight's peak)
STEP_ANGLE = 0.5 * math.pi  # steering step measured [rad]: the largest the allocation ever asks
MEASURE_S = 0.3  # how long each step response is recorded [s]


@dataclass(frozen=True)
class Channel:
    """One actuator channel: setpoint rate limit `rate` [unit/s] (inf: none), then a lag of `tau` [s] (0: none)."""

    rate: float
    tau: float

    def at(self, y0: np.ndarray, r0: np.ndarray, target: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Output y and rate-limited setpoint r (k, m) at times `t` (k, m) or (k, 1) [s] after (y0, r0) (m,).

        With the ramp r = r0 + ρt (ρ = ±rate) until r reaches `target` at T = |target − r0|/rate:
        y = r − ρτ + (y0 − r0 + ρτ)·e^(−t/τ) for t ≤ T, then y = target + (y(T) − target)·e^(−(t−T)/τ):
        one expression, y(min(t, T)) decaying towards the target for the time past T.
        """
        gap = target - r0
        if math.isinf(self.rate):
            ramp_end, slope = np.zeros_like(gap), np.zeros_like(gap)
        else:
            ramp_end, slope = np.abs(gap) / self.rate, np.sign(gap) * self.rate
        lead = slope * self.tau  # how far a lagged output trails a ramp
        first = np.minimum(t, ramp_end)
        ramped = r0 + slope * first - lead + (y0 - r0 + lead) * self._fade(first)
        y = target + (ramped - target) * self._fade(t - first)
        return y, np.where(t < ramp_end, r0 + slope * first, target)

    def _fade(self, s: np.ndarray) -> np.ndarray:
        """e^(−s/τ); with no lag 1 at s = 0 and 0 after."""
        return np.exp(-s / self.tau) if self.tau > 0.0 else (s <= 0.0).astype(float)


@dataclass(frozen=True)
class Response:
    """A cell's actuators: `spin` [rad/s] always, `steer` [rad] where the kind steers (None: a fixed direction)."""

    spin: Channel
    steer: Channel | None


def fit(times: np.ndarray, y: np.ndarray, step: float) -> Channel:
    """The (rate, tau) whose response from rest to `step` best matches `y` (k,) at `times` (k,) [s] (least squares).

    The rate starts from the steepest measured slope, the lag from the delay of the 50 % crossing
    behind the pure ramp; both are then refined on a grid around those guesses.
    """
    slope = float(np.max(np.diff(y) / np.diff(times)))
    half = float(times[np.argmax(y >= 0.5 * step)])
    tau0 = max(half - 0.5 * step / slope, 1e-4)
    best: tuple[float, Channel] | None = None
    zero = np.zeros(1)
    for rate in slope * np.linspace(0.8, 1.2, 11):
        for tau in tau0 * np.geomspace(0.2, 5.0, 21):
            channel = Channel(float(rate), float(tau))
            model = channel.at(zero, zero, np.array([step]), times[:, None])[0][:, 0]
            err = float(np.sum((model - y) ** 2))
            if best is None or err < best[0]:
                best = (err, channel)
    assert best is not None  # the grids are not empty
    return best[1]


_MEASURED: dict[Hashable, Response] = {}


def measured(kind: CellKind, dt: float, *, key: Hashable) -> Response:
    """The response of one unloaded cell of `kind` as the contact plant simulates it at physics step `dt` [s].

    `key` names the kind's settings (the conveyor table): a kind measured once is not measured again.
    """
    if key not in _MEASURED:
        _MEASURED[key] = _measure(kind, dt)
    return _MEASURED[key]


def _measure(kind: CellKind, dt: float) -> Response:
    """Step one cell's spin (to STEP_SPEED) and steering (by STEP_ANGLE) from rest and fit both channels."""
    import mujoco

    from twin.cells.base import CellBuild

    spec = mujoco.MjSpec()
    spec.option.timestep = dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # as the contact plant integrates
    row = mujoco.MjSpec()
    kind.add_cell(row, CellBuild("c", (0.0, 0.0, kind.mount_height)), sleep=False)
    spec.attach(row, frame=spec.worldbody.add_frame(), prefix="m")
    model = spec.compile()
    data = mujoco.MjData(model)
    joints = kind.joints(model, ["mc"])
    one = np.zeros(1, dtype=int)
    drives = kind.drives(kind.layout())
    spin_step = STEP_SPEED / drives.radius
    joints.drive(data, one, np.array([STEP_ANGLE]), np.array([spin_step]))
    steps = round(MEASURE_S / dt)
    times, spins, angles = np.empty(steps), np.empty(steps), np.empty(steps)
    for k in range(steps):
        joints.advance(model, data, 1)
        times[k] = data.time
        spins[k] = joints.spins(data, one)[0]
        angles[k] = joints.angles(data, one)[0]
    steers = bool(np.isnan(drives.direction).any())
    return Response(fit(times, spins, spin_step), fit(times, angles, STEP_ANGLE) if steers else None)


class CellStates:
    """Every cell's two channels in closed form: the state it stood in when its targets last changed, and them.

    `fixed` (n,) is the drive direction of a cell that cannot steer (its kind's, or a stuck
    steering's), NaN where it steers; `dead` (n,) cells never spin, whatever they are asked.
    """

    def __init__(self, response: Response, held: np.ndarray, fixed: np.ndarray, dead: np.ndarray) -> None:
        n = len(held)
        self.response, self.fixed, self.dead = response, fixed, dead
        self.t0 = np.zeros(n)
        self.spin = np.zeros((3, n))  # output, rate-limited setpoint, target [rad/s]
        start = np.where(np.isnan(fixed), held, fixed)
        self.angle = np.tile(start, (3, 1))  # the same for the steering [rad]
        self.angle_now = start.copy()  # every cell's direction at the end of the last step (what the allocation reads)

    def at(self, cells: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Angle, angle setpoint [rad], spin, spin setpoint [rad/s] (k, m) of `cells` (m,) at times `t` (k,) [s]."""
        dt = np.asarray(t, dtype=float)[:, None] - self.t0[cells][None]
        y0, r0, target = self.spin[:, cells]
        spin, ramp = self.response.spin.at(y0, r0, target, dt)
        if self.response.steer is None:
            angle = np.broadcast_to(self.angle[0, cells], spin.shape)
            return angle, angle, spin, ramp
        y0, r0, target = self.angle[:, cells]
        angle, aim = self.response.steer.at(y0, r0, target, dt)
        fixed = self.fixed[cells]
        stuck = ~np.isnan(fixed)
        return np.where(stuck, fixed, angle), np.where(stuck, fixed, aim), spin, ramp

    def set(self, cells: np.ndarray, t: float, angle: np.ndarray, spin: np.ndarray) -> None:
        """From time `t` [s], `cells` aim at steering `angle` [rad] and `spin` [rad/s] (a dead cell at no spin)."""
        y_a, r_a, y_s, r_s = (v[0] for v in self.at(cells, np.array([t])))
        self.t0[cells] = t
        self.angle[:2, cells] = y_a, r_a
        self.angle[2, cells] = np.where(np.isnan(self.fixed[cells]), angle, self.fixed[cells])
        self.spin[:2, cells] = y_s, r_s
        self.spin[2, cells] = np.where(self.dead[cells], 0.0, spin)
