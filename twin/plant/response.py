"""The surface plant's actuators: each cell's spin as a rate limit and a lag, its steering as a torque-limited servo.

A cell's spin follows its setpoint as a rate-limited setpoint r(t) (at most `rate` per second
towards the target) through a first-order lag of time constant `tau`: ẏ = (r − y)/τ, solved in
closed form, so a spin's state at any time follows from where it stood when its target last
changed. Its steering is a position servo behind a slew-limited setpoint whose torque saturates:
θ̈ = clip(ω²(r − θ) − ω²·lag·θ̇, ±accel), integrated per physics step as MuJoCo's implicitfast
integrates the contact plant's hinge, for the cells near a parcel (a cell nobody drives costs
nothing, whatever the size of the grid). A first-order steering lag
cannot start as slowly as the torque limit lets the real hinge: on `conveyor` its cells stood
16.5° from their setpoints after the first 50 ms against the contact plant's 22.7°, and the
parcels slipped a third less.

The numbers are the contact plant's own: `measured(kind, dt, key=...)` builds one cell of the kind as the
contact plant does (its PIDs, torque limits, inertias), steps its setpoints in MuJoCo and fits
both channels to the step responses, the steering's lag measured behind a ramp. On the default
steerable roller (measured with dt = 2 ms; tests/test_surface.py checks them against the physics):
the spin ramps at 950 rad/s² (torque limit over inertia: 915; a 0.3 m/s step in 13 ms) with
τ = 0.29 ms; the steering slews at 20 rad/s (its `steer_slewmax`), accelerates at most at
≈ 435 rad/s² (its torque limit over inertia) and trails a ramp by 20.0 ms (its kv/kp). Carrying a
parcel's share, the steering is slower: its contacts' friction brakes the hinge (`HingeDrag`,
measured on the cell pressed by a plate), and each cell is stepped under its own load.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from twin.compiled import arg, jit, warm_with
from twin.models import GRAVITY

if TYPE_CHECKING:
    import mujoco

    from twin.cells.base import CellJoints, CellKind

STEP_SPEED = 0.3  # surface speed of the measured spin step [m/s] (the default figure-eight's peak)
STEP_ANGLE = 0.5 * math.pi  # steering step measured [rad]: the largest the allocation ever asks
MEASURE_S = 0.3  # how long each step response is recorded [s]
SMALL_ANGLE = 0.05  # a small steering step [rad], where the servo is linear (its stiffness shows)
RAMP_STEER = 1.0  # the steering ramp its lag is measured on [rad/s], at most half the slew limit
PLATE_HALF = 0.01  # half thickness of the plate a loaded cell is measured under [m]
DRAG_LOAD = 10.0  # the normal load the steering's drag is measured under [N] (a 5 kg parcel on five cells)
DRAG_MASS = 5.0  # the mass of the plate pressing with it [kg] (the default parcel's)
DRAG_SLOW = 0.05  # a steering ramp where a loaded cell's contacts stick [rad/s] (the default roller's knee: 0.2)
DRAG_FAST = 10.0  # and one where they slide [rad/s], at most half the slew limit


@dataclass(frozen=True)
class Channel:
    """One actuator channel: setpoint rate limit `rate` [unit/s] (inf: none), then a lag of `tau` [s] (0: none)."""

    rate: float
    tau: float

    def at(self, y0: np.ndarray, r0: np.ndarray, target: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Output y and rate-limited setpoint r (k, m) at times `t` (k,) [s] after (y0, r0) (m,) (`follow`)."""
        return follow(y0, r0, target, np.zeros(len(y0)), np.ravel(t), _terms(self.rate, self.tau))


NO_LAG = 1e300  # 1/τ of a channel without lag: e^(−s/τ) is then 1 at s = 0 and 0 for any s > 0


def _terms(rate: float, tau: float) -> tuple[float, float, float, float]:
    """What `follow` needs of a channel (`rate` inf: no rate limit, `tau` 0: no lag): ramp slope, 1/rate, τ, 1/τ."""
    limited = math.isfinite(rate)
    return (rate if limited else 0.0), (1.0 / rate if limited else 0.0), tau, (1.0 / tau if tau > 0.0 else NO_LAG)


def follow(
    y0: np.ndarray,
    r0: np.ndarray,
    target: np.ndarray,
    t0: np.ndarray,
    times: np.ndarray,
    terms: tuple[float, float, float, float],
) -> tuple[np.ndarray, np.ndarray]:
    """Output y and setpoint r (k, m) at `times` (k,) [s] of channels that stood at (y0, r0) (m,) at `t0` (m,).

    With the ramp r = r0 + ρt (ρ = ±rate) until r reaches `target` at T = |target − r0|/rate:
    y = r − ρτ + (y0 − r0 + ρτ)·e^(−t/τ) for t ≤ T, then y = target + (y(T) − target)·e^(−(t−T)/τ):
    one expression, y(min(t, T)) decaying towards the target for the time past T. `terms`: `_terms`'s.
    """
    y, r = np.empty((len(times), len(y0))), np.empty((len(times), len(y0)))
    _follow(
        arg(y0),
        arg(r0),
        arg(target),
        arg(t0),
        arg(times),
        *terms,
        y,
        r,
    )
    return y, r


@jit
def _follow(y0, r0, target, t0, times, rate, inv_rate, tau, inv_tau, y, r):
    """`follow`'s closed form, compiled: in numpy it cost 20 µs a call on 20 cells, twice a control step."""
    for i in range(len(y0)):
        for k in range(len(times)):
            y[k, i], r[k, i] = _follow_at(y0[i], r0[i], target[i], times[k] - t0[i], rate, inv_rate, tau, inv_tau)


@jit
def _follow_at(y0, r0, target, t, rate, inv_rate, tau, inv_tau):
    """One channel's (y, r) a time `t` after it stood at (y0, r0) aiming at `target` (`follow`)."""
    gap = target - r0
    ramp_end = abs(gap) * inv_rate  # no rate limit: the ramp ends at once
    slope = rate if gap > 0.0 else (-rate if gap < 0.0 else 0.0)
    lead = slope * tau  # how far a lagged output trails a ramp
    first = min(t, ramp_end)
    ramp = r0 + slope * first
    ramped = ramp - lead + (y0 - r0 + lead) * math.exp(-first * inv_tau)
    return target + (ramped - target) * math.exp((first - t) * inv_tau), (ramp if t < ramp_end else target)


warm_with(lambda: follow(np.zeros(1), np.zeros(1), np.ones(1), np.zeros(1), np.ones(1), _terms(1.0, 0.01)))


@dataclass(frozen=True)
class Servo:
    """A steering hinge: setpoint slewed at `rate` [rad/s], θ̈ = clip(`stiffness`·(r − θ − `lag`·θ̇), ±`accel`).

    Stepped as MuJoCo's implicitfast steps it (`advance`: the damping taken implicitly while unclamped).

    `stiffness` ω² [1/s²] is the PD's gain over the inertia, `lag` [s] its damping over its gain
    (how far it trails a ramp), `accel` [rad/s²] its torque limit over the inertia. Each may be an
    array (m,) instead: one servo per candidate `fit_servo` tries.
    """

    rate: float | np.ndarray
    accel: float | np.ndarray
    stiffness: float | np.ndarray
    lag: float | np.ndarray

    def advance(
        self,
        angle: np.ndarray,
        speed: np.ndarray,
        setpoint: np.ndarray,
        target: np.ndarray,
        dt: float,
        steps: int,
        drag: tuple[np.ndarray, np.ndarray, float] | None = None,
    ) -> np.ndarray:
        """Angles (steps + 1, m) [rad] at every physics step, the state's first, `steps` of `dt` [s] from (θ, θ̇, r).

        The state arrays (m,) are advanced in place as MuJoCo's implicitfast steps the contact plant's
        hinge: the PD's pull f = ω²(r − θ) − ω²·lag·θ̇ with its damping taken implicitly, Δθ̇ =
        dt·f/(1 + dt·ω²·lag) (stable whatever the gains), or ±accel·dt where |f| is beyond the torque
        limit (a clamped force has no velocity term). The parameters may be arrays (m,) too:
        `fit_servo` simulates every candidate at once. `drag`: what a load adds to each hinge
        (`HingeDrag.on`: added inertia (m,), cap [rad/s²] (m,), the contacts' relaxation rate [1/s]).
        """
        m = len(angle)
        inertia, cap, relax = drag if drag is not None else (np.zeros(m), np.zeros(m), 0.0)
        out = np.empty((steps + 1, m))
        loaded = (arg(inertia), arg(cap), float(relax))
        _servo_steps(angle, speed, setpoint, target, *self._params(m), *loaded, dt, out)
        return out

    def _params(self, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Rate, accel, stiffness and lag as float arrays (m,), contiguous, as the compiled loop takes them."""
        rate, accel, stiffness, lag = (
            np.full(m, v, dtype=float) if np.ndim(v) == 0 else arg(v)
            for v in (self.rate, self.accel, self.stiffness, self.lag)
        )
        return rate, accel, stiffness, lag


@jit
def _servo_steps(angle, speed, setpoint, target, rate, accel, stiffness, lag, inertia, cap, relax, dt, out):
    """`Servo.advance`'s loop, compiled: a physics step per row of `out`, per cell.

    In numpy, the per-call cost was 0.29 ms a control step on 20 cells, a fifth of the surface plant's step.
    """
    out[0] = angle
    for i in range(len(angle)):
        y, v, r = angle[i], speed[i], setpoint[i]
        for k in range(1, out.shape[0]):
            y, v, r = _hinge_step(
                y, v, r, target[i], rate[i], accel[i], stiffness[i], lag[i], inertia[i], cap[i], relax, dt
            )
            out[k, i] = y
        angle[i], speed[i], setpoint[i] = y, v, r


@jit
def _hinge_step(y, v, r, target, rate, accel, stiffness, lag, inertia, cap, relax, dt):
    """One physics step of a steering hinge (`Servo.advance`): its angle, speed and slewed setpoint after it.

    A loaded hinge (`cap` > 0) steps as `HingeDrag` says, implicitly in its new speed; past the cap
    the drag takes at most the speed there is, so it never turns the hinge back.
    """
    slew, damping = rate * dt, stiffness * lag
    r += min(max(target - r, -slew), slew)
    pull = stiffness * (r - y) - damping * v  # the PD's force over the inertia
    clamped = abs(pull) > accel  # at the torque limit: no velocity term left to take implicitly
    free = v + (accel * dt if pull > 0 else -accel * dt) if clamped else v + dt * pull / (1.0 + dt * damping)
    if cap > 0.0:  # under a load: (1 + a)·θ̈ = PD − a·relax·θ̇ while the contacts stick
        a = inertia
        drive = (accel if pull > 0 else -accel) if clamped else stiffness * (r - y)
        held = (1.0 + a) / dt + a * relax + (0.0 if clamped else damping)
        stuck = ((1.0 + a) * v / dt + drive) / held
        brake = dt * cap if clamped else dt * cap / (1.0 + dt * damping)  # implicit as the PD's damping is
        if a * abs((stuck - v) / dt + relax * stuck) <= cap:
            v = stuck
        elif abs(free) <= brake:  # sliding: braked at the cap, not turned back
            v = 0.0
        else:
            v = free - (brake if free > 0 else -brake)
    else:
        v = free
    return y + dt * v, v, r


@jit
def _aim(cells, t, angle, spin, spins, t0, spin_terms, dead, stuck, fixed, steering):
    """`CellStates.set`, compiled: each cell's spin restarts from where it stands at `t`, towards its new target."""
    rate, inv_rate, tau, inv_tau = spin_terms
    for i in range(len(cells)):
        c = cells[i]
        spins[0, c], spins[1, c] = _follow_at(
            spins[0, c], spins[1, c], spins[2, c], t - t0[c], rate, inv_rate, tau, inv_tau
        )
        t0[c] = t
        spins[2, c] = 0.0 if dead[c] else spin[i]
        steering[3, c] = fixed[c] if stuck[c] else angle[i]


@jit
def _stretches(cells, steers, spin, t0, spin_terms, times, state, servo, inertia, cap, relax, dt, lengths, spins, mean):
    """`CellStates.advance`'s loop, compiled: each of `cells`' spins at `times`, its stretches' mean directions.

    `state` (4, n): the steering's angle, speed, setpoint and target, advanced in place for the
    cells that steer; `servo` (rate, accel, stiffness, lag). A stretch's mean direction is the mean
    over its physics steps of each step's mean (the trapezoid of the step-by-step angles).
    """
    rate, inv_rate, tau, inv_tau = spin_terms
    for i in range(len(cells)):
        c = cells[i]
        for k in range(len(times)):
            spins[k, i] = _follow_at(
                spin[0, c], spin[1, c], spin[2, c], times[k] - t0[c], rate, inv_rate, tau, inv_tau
            )[0]
        y, v, r = state[0, c], state[1, c], state[2, c]
        for j in range(len(lengths)):
            total = 0.0
            for _ in range(lengths[j]):
                before = y
                if steers[c]:
                    y, v, r = _hinge_step(
                        y, v, r, state[3, c], servo[0], servo[1], servo[2], servo[3], inertia[i], cap[i], relax, dt
                    )
                total += 0.5 * (before + y)
            mean[j, i] = total / lengths[j]
        state[0, c], state[1, c], state[2, c] = y, v, r


warm_with(lambda: Servo(1.0, 1.0, 1.0, 0.01).advance(np.zeros(1), np.zeros(1), np.zeros(1), np.ones(1), 0.001, 1))


@dataclass(frozen=True)
class HingeDrag:
    """How a parcel's contacts brake a steering hinge turning under them.

    A roller turning under a parcel slides its contacts sideways (a capsule's two, at its caps'
    centres, ℓ = length/2 − radius from its own). In MuJoCo's soft friction a contact's force is
    f = −(ṡ + relax·s)/R while it sticks (relax = 2/(dmax·timeconst) of the pair's solref and
    solimp), R the regularisation, which follows MuJoCo's estimate of the pair's inverse weight
    (`body_invweight0` of the parcel plus the roller's). So while the contacts stick, the hinge
    moves as if heavier by a share a = `stick`/(w_parcel + `cell_weight`) of its inertia and damped
    by a·relax: it depends on the parcel's mass, not on the weight the cell bears. Once they slide
    the force is μ·N, and the drag the friction torque μ·N·ℓ over the inertia J: `lever`·μ·N.
    """

    stick: float  # a·(w_parcel + w_cell) [1/kg]
    cell_weight: float  # the roller's own inverse weight w_cell [1/kg]
    lever: float  # ℓ/J [1/(kg·m)]: rad/s² per newton of friction load μ·N
    relax: float  # [1/s]

    def share(self, parcel_weight: np.ndarray) -> np.ndarray:
        """The added inertia share a of a hinge under parcels of inverse weights `parcel_weight` [1/kg]."""
        return self.stick / (parcel_weight + self.cell_weight)

    def on(self, inertia: np.ndarray, friction_load: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        """What hinges with added inertia shares `inertia` and friction loads μ·N [N] get (`Servo.advance`)."""
        return inertia, self.lever * friction_load, self.relax


@dataclass(frozen=True)
class Response:
    """A cell's actuators: `spin` [rad/s] always, `steer` [rad] where the kind steers (None: a fixed direction).

    `drag`: how a parcel's weight on the cell brakes its steering (None where it does not steer).
    """

    spin: Channel
    steer: Servo | None
    drag: HingeDrag | None = None


def fit(times: np.ndarray, y: np.ndarray, step: float) -> Channel:
    """The (rate, tau) whose response from rest to `step` best matches `y` (k,) at `times` (k,) [s] (least squares).

    The rate starts from the steepest measured slope, the lag from the delay of the 50 % crossing
    behind the pure ramp; both are then refined on a grid around those guesses.
    """
    slope = float(np.max(np.diff(y) / np.diff(times)))
    half = float(times[np.argmax(y >= 0.5 * step)])
    tau0 = max(half - 0.5 * step / slope, 1e-4)
    lags = tau0 * np.geomspace(0.2, 5.0, 21)
    best: tuple[float, Channel] | None = None
    zero = np.zeros(1)
    for rate in slope * np.linspace(0.8, 1.2, 11):
        for tau in lags:
            channel = Channel(float(rate), float(tau))
            model = channel.at(zero, zero, np.array([step]), times)[0][:, 0]
            err = float(np.sum((model - y) ** 2))
            if best is None or err < best[0]:
                best = (err, channel)
    assert best is not None  # the grids are not empty
    return best[1]


def fit_servo(steps: Sequence[tuple[float, np.ndarray]], dt: float, lag: float) -> Servo:
    """The servo (lag given) best matching `steps`: responses from rest, (step [rad], angles (k,) per physics step dt).

    The first step is a large one (the slew and the torque limit show), a later one small (the
    linear servo shows: its stiffness); each step's squared error counts relative to its size. The
    slew rate starts from the steepest measured slope (and may come out infinite: no slew limit),
    the acceleration limit from the largest measured change of slope, the stiffness from a
    well-damped servo of that lag; all are refined on grids around them, every candidate simulated at once.
    """
    angles = steps[0][1]
    speed = np.diff(np.concatenate([[0.0], angles])) / dt
    rate0 = float(np.max(speed))  # above the slew limit by the hinge's own overshoot of speed
    accel0 = float(np.max(np.diff(np.concatenate([[0.0], speed])))) / dt
    stiffness0 = (2.0 * 0.9 / lag) ** 2  # ω for a damping ratio of 0.9 at this lag (2ζ/ω = lag)
    grids = [
        np.append(rate0 * np.linspace(0.6, 1.1, 11), math.inf),
        accel0 * np.linspace(0.5, 1.5, 11),
        stiffness0 * np.geomspace(0.01, 100, 41),
    ]
    spread = np.array([0.1, 0.1, 0.5])  # then ± these (relative; the stiffness's geometric) around the best
    for _ in range(8):
        rate, accel, stiffness = (g.ravel() for g in np.meshgrid(*grids, indexing="ij"))
        best = int(np.argmin(_misfit(Servo(rate, accel, stiffness, lag), steps, dt)))  # arrays: every candidate
        at = np.array([rate[best], accel[best], stiffness[best]])
        edge = [g[0] < g[-1] and v in (g[0], g[-1]) for g, v in zip(grids, at, strict=True)]
        spread = np.where(edge, spread, 0.5 * spread)  # a best on a grid's edge: re-centre at the same spread
        grids = [
            at[0] * np.linspace(1 - spread[0], 1 + spread[0], 11),
            at[1] * np.linspace(1 - spread[1], 1 + spread[1], 11),
            at[2] * np.geomspace(1 / (1 + spread[2]), 1 + spread[2], 11),
        ]
    return Servo(float(at[0]), float(at[1]), float(at[2]), lag)


def _misfit(servo: Servo, steps: Sequence[tuple[float, np.ndarray]], dt: float) -> np.ndarray:
    """Each candidate's (the servo's parameters are arrays) squared error over `steps`, each relative to its size."""
    n = len(np.atleast_1d(servo.rate))
    err = np.zeros(n)
    for step, measured_angles in steps:
        model = servo.advance(np.zeros(n), np.zeros(n), np.zeros(n), np.full(n, step), dt, len(measured_angles))
        err += np.sum((model[1:] - measured_angles[:, None]) ** 2, axis=0) / step**2
    return err


_MEASURED: dict[Hashable, Response] = {}


def measured(kind: CellKind, dt: float, *, key: Hashable, friction: float = 1.0) -> Response:
    """The response of one cell of `kind` as the contact plant simulates it at physics step `dt` [s].

    Its steering's drag is measured under a parcel of friction `friction` (the rollers'). `key`
    names the kind's settings (the conveyor table): a kind measured once is not measured again.
    """
    full = (key, friction)
    if full not in _MEASURED:
        _MEASURED[full] = _measure(kind, dt, friction)
    return _MEASURED[full]


def _measure(kind: CellKind, dt: float, friction: float) -> Response:
    """Step one cell's spin (to STEP_SPEED) and steering (by STEP_ANGLE, then by SMALL_ANGLE) from rest; fit both.

    Then the steering's drag, from the same cell pressed by DRAG_LOAD (`_drag`).
    """
    model, data, joints = cell(kind, dt)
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
    spin = fit(times, spins, spin_step)
    if not np.isnan(drives.direction).any():  # a kind that does not steer
        return Response(spin, None)
    steer = _fit_steering(model, data, joints, dt, angles)
    loaded = cell(kind, dt, normal=DRAG_LOAD, friction=friction, mass=DRAG_MASS)
    return Response(spin, steer, _drag((model, data, joints), loaded, dt, steer, friction))


def _drag(
    free: tuple[mujoco.MjModel, mujoco.MjData, CellJoints],
    loaded: tuple[mujoco.MjModel, mujoco.MjData, CellJoints],
    dt: float,
    steer: Servo,
    friction: float,
) -> HingeDrag:
    """The drag on the hinge under DRAG_LOAD, from how much longer the loaded cell trails two ramps.

    A ramp at θ̇ is trailed by lag + drag(θ̇)/(ω²·θ̇) (the servo's balance), so the extra trail gives
    the drag: behind a slow ramp (the contacts stick) a·relax/ω², behind a fast one (they slide)
    μ·N·ℓ/(J·ω²·θ̇). The slow ramp is made a quarter of the knee or less, the fast one is at most
    half the slew limit.
    """
    import mujoco

    steps = round(MEASURE_S / dt)

    def extra(ramp: float) -> float:
        return _steer_lag(*loaded, dt, ramp, steps) - _steer_lag(*free, dt, ramp, steps)

    stiffness = float(steer.stiffness)
    model = loaded[0]
    timeconst, dmax = float(model.pair_solref[0, 0]), float(model.pair_solimp[0, 1])
    if not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_REFSAFE:
        timeconst = max(timeconst, 2.0 * dt)  # MuJoCo's own floor on a time constant
    relax = 2.0 / (dmax * timeconst)  # MuJoCo's b
    fast = min(DRAG_FAST, 0.5 * float(steer.rate))
    cap = stiffness * extra(fast) * fast
    slow = DRAG_SLOW
    for _ in range(4):  # the slow ramp well below the knee cap/(a·b), which a longer lever lowers
        inertia = stiffness * extra(slow) / relax
        knee = cap / max(inertia * relax, 1e-12)
        if slow <= 0.25 * knee:
            break
        slow = 0.1 * knee
    plate, roller = (int(model.geom(name).bodyid[0]) for name in ("plate", "mc"))
    cell_weight = float(model.body_invweight0[roller, 0])
    stick = inertia * (float(model.body_invweight0[plate, 0]) + cell_weight)
    return HingeDrag(stick=stick, cell_weight=cell_weight, lever=cap / (friction * DRAG_LOAD), relax=relax)


def _fit_steering(
    model: mujoco.MjModel, data: mujoco.MjData, joints: CellJoints, dt: float, angles: np.ndarray
) -> Servo:
    """The servo fitted to the cell's steering, `angles` its first STEP_ANGLE step's (per physics step)."""
    steps = len(angles)
    ramp = min(RAMP_STEER, 0.5 * float(np.max(np.diff(angles)) / dt))  # well below the slew limit
    lag = _steer_lag(model, data, joints, dt, ramp, steps)
    window = steps
    while 10 * lag > window * dt and window < 20 * steps:  # a slow servo: record it for ten of its lags
        window = min(round(10 * lag / dt) + 1, 20 * steps)
        lag = _steer_lag(model, data, joints, dt, ramp, window)
    lag = max(lag, dt)  # an undamped servo still trails by a step
    big = angles if window == steps else steer_step(model, data, joints, STEP_ANGLE, window)
    small = steer_step(model, data, joints, SMALL_ANGLE, window)
    return fit_servo([(STEP_ANGLE, big), (SMALL_ANGLE, small)], dt, lag)


def cell(
    kind: CellKind, dt: float, *, normal: float = 0.0, friction: float = 1.0, mass: float | None = None
) -> tuple[mujoco.MjModel, mujoco.MjData, CellJoints]:
    """One cell of `kind` built as the contact plant builds its cells (PIDs, limits, inertias, implicitfast at `dt`).

    With a `normal` load [N]: a plate resting on its top, free only to rise and fall, pressing on it
    with that weight and touching it as a parcel does (condim 3, `friction`); the plate weighs
    `mass` [kg] (default normal/g), held up by gravity compensation for the rest. The model starts
    (and every reset restarts) with the plate settled on it.
    """
    import mujoco

    from twin.cells.base import CellBuild
    from twin.conveyor.mjcf import pair_friction

    spec = mujoco.MjSpec()
    spec.option.timestep = dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # as the contact plant integrates
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    row = mujoco.MjSpec()
    kind.add_cell(row, CellBuild("c", (0.0, 0.0, kind.mount_height)), sleep=False)
    spec.attach(row, frame=spec.worldbody.add_frame(), prefix="m")
    if normal > 0.0:
        plate = spec.worldbody.add_body(name="plate", pos=[0.0, 0.0, kind.top + PLATE_HALF])
        plate_mass = normal / GRAVITY if mass is None else mass
        plate.gravcomp = 1.0 - normal / (plate_mass * GRAVITY)
        plate.add_joint(name="plate", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0.0, 0.0, 1.0])
        half = 2.0 * kind.reach  # wider than any top the cell can turn
        plate.add_geom(
            name="plate",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[half, half, PLATE_HALF],
            mass=plate_mass,
            contype=0,
            conaffinity=0,
        )
        spec.add_pair(geomname1="plate", geomname2="mc", condim=3, friction=pair_friction(friction))
    model = spec.compile()
    data = mujoco.MjData(model)
    joints = kind.joints(model, ["mc"])
    if normal > 0.0:  # settle the plate, then move its body there: a reset puts it back settled
        mujoco.mj_step(model, data, nstep=round(MEASURE_S / dt))
        slide = model.joint("plate")
        model.body_pos[slide.bodyid[0], 2] += data.qpos[slide.qposadr[0]] - model.qpos0[slide.qposadr[0]]
        mujoco.mj_resetData(model, data)
    return model, data, joints


def steer_step(model: mujoco.MjModel, data: mujoco.MjData, joints: CellJoints, angle: float, steps: int) -> np.ndarray:
    """The cell's steering angles over `steps` physics steps from rest after a step of its setpoint to `angle`."""
    import mujoco

    mujoco.mj_resetData(model, data)
    one = np.zeros(1, dtype=int)
    joints.drive(data, one, np.array([angle]), np.zeros(1))
    out = np.empty(steps)
    for k in range(steps):
        joints.advance(model, data, 1)
        out[k] = joints.angles(data, one)[0]
    return out


def _steer_lag(
    model: mujoco.MjModel, data: mujoco.MjData, joints: CellJoints, dt: float, ramp: float, steps: int
) -> float:
    """How far [s] the cell's steering trails a setpoint ramping at `ramp` [rad/s] from rest, once settled.

    A steering setpoint reaches the contact plant's PID as a ramp (its slew limit turns every step of
    the allocation's into one), which the PID trails by a lag of its own: kv/kp, 20 ms on the default
    roller. Fitted to a step's settling, which its overshoot shortens, the lag would come out at
    14.9 ms, and the surface plant's parcels slipped a third less than the contact plant's.
    """
    import mujoco

    mujoco.mj_resetData(model, data)
    one = np.zeros(1, dtype=int)
    lag = np.empty(steps)
    for k in range(steps):
        joints.drive(data, one, np.array([ramp * data.time]), np.zeros(1))
        joints.advance(model, data, 1)
        lag[k] = (ramp * data.time - joints.angles(data, one)[0]) / ramp
    return float(lag[2 * steps // 3 :].mean())  # the last third, past the start's transient


class CellStates:
    """Every cell's actuators: its spin in closed form, its steering as the servo's state.

    The spin follows from where it stood when its target last changed; the steering's state (angle,
    rate, slewed setpoint, target) is advanced only for the cells near a parcel.

    `fixed` (n,) is the drive direction of a cell that cannot steer (its kind's, or a stuck
    steering's), NaN where it steers; `dead` (n,) cells never spin, whatever they are asked.
    """

    def __init__(self, response: Response, held: np.ndarray, fixed: np.ndarray, dead: np.ndarray) -> None:
        n = len(held)
        self.response, self.fixed, self.dead = response, fixed, dead
        self._stuck = ~np.isnan(fixed)
        self.t0 = np.zeros(n)
        # the spin (rad/s): output, rate-limited setpoint, target
        self.spin = np.zeros((3, n))
        self._terms = _terms(response.spin.rate, response.spin.tau)
        # the steering (rad, rad/s, rad, rad), one array the compiled loop advances, its rows by name; a
        # cell that cannot steer stands at its direction for good
        now = np.where(self._stuck, fixed, held)
        self._steering = np.stack([now, np.zeros(n), now, now])
        self._steers = ~self._stuck if response.steer is not None else np.zeros(n, dtype=bool)
        steer = response.steer
        self._servo = np.zeros(4) if steer is None else np.array([steer.rate, steer.accel, steer.stiffness, steer.lag])

    @property
    def angle_now(self) -> np.ndarray:
        """Every cell's direction now [rad] (what the allocation reads); a view of the steering's state."""
        return self._steering[0]

    @property
    def rate(self) -> np.ndarray:
        return self._steering[1]

    @property
    def setpoint(self) -> np.ndarray:
        return self._steering[2]

    @property
    def target(self) -> np.ndarray:
        return self._steering[3]

    def spins(self, cells: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Spin rates [rad/s] (k, m) of `cells` (m,) at times `t` (k,) [s] (`advance` computes them on its own)."""
        y0, r0, target = self.spin[:, cells]
        return follow(y0, r0, target, self.t0[cells], t, self._terms)[0]

    def steer(
        self,
        cells: np.ndarray,
        dt: float,
        steps: int,
        loads: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray:
        """Directions [rad] (steps + 1, m) of `cells` (m,, sorted) now and after each of `steps` physics steps of `dt`.

        Their servos advance, braked by what they carry: `loads` (added inertia share, friction
        load μ·N [N]) (m,) each (`HingeDrag`); a cell that cannot steer keeps its direction.
        """
        servo, drag = self.response.steer, self.response.drag
        steers = self._steers[cells]
        out = np.tile(self.angle_now[cells], (steps + 1, 1))
        if servo is None or not steers.any():
            return out
        braking = None if loads is None or drag is None else drag.on(loads[0][steers], loads[1][steers])
        moving = cells[steers]
        angle, rate, setpoint = self.angle_now[moving], self.rate[moving], self.setpoint[moving]
        out[:, steers] = servo.advance(angle, rate, setpoint, self.target[moving], dt, steps, braking)
        self.angle_now[moving], self.rate[moving], self.setpoint[moving] = angle, rate, setpoint
        return out

    def advance(
        self,
        cells: np.ndarray,
        times: np.ndarray,
        dt: float,
        lengths: np.ndarray,
        loads: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """`cells`' (m,) spins [rad/s] at `times` (k,) and mean directions [rad] over stretches of physics steps.

        Their steering advances by sum(`lengths`) physics steps of `dt`, braked by what each
        carries (`loads` as in `steer`); each stretch's mean direction is the trapezoid of its
        steps' angles. One compiled loop: the surface plant's whole step of actuators.
        """
        m, drag = len(cells), self.response.drag
        braking = (np.zeros(m), np.zeros(m), 0.0) if loads is None or drag is None else drag.on(*loads)
        inertia, cap, relax = braking
        if len(inertia) != m or len(cap) != m:
            raise ValueError(f"loads for {len(inertia)} cells, {m} cells to advance")
        spins, mean = np.empty((len(times), m)), np.empty((len(lengths), m))
        _stretches(
            arg(cells, np.int64), self._steers, self.spin, self.t0, self._terms, arg(times),
            self._steering, self._servo, arg(inertia), arg(cap), float(relax), float(dt),
            arg(lengths, np.int64), spins, mean,
        )  # fmt: skip
        return spins, mean

    def rest(self, cells: np.ndarray) -> None:
        """`cells` are no longer simulated (no parcel near): they stand where they are, at rest, holding it."""
        self.rate[cells] = 0.0
        self.setpoint[cells] = self.target[cells] = self.angle_now[cells]

    def set(self, cells: np.ndarray, t: float, angle: np.ndarray, spin: np.ndarray) -> None:
        """From time `t` [s], `cells` (distinct) aim at steering `angle` [rad] and `spin` [rad/s] (dead: no spin)."""
        _aim(
            arg(cells, np.int64), float(t), arg(angle), arg(spin), self.spin, self.t0,
            self._terms, self.dead, self._stuck, self.fixed, self._steering,
        )  # fmt: skip


def _warm_cells() -> None:
    """Run CellStates' compiled loops once (`twin.compiled.warm_up`)."""
    response = Response(Channel(1.0, 0.01), Servo(1.0, 1.0, 1.0, 0.01))
    states = CellStates(response, np.zeros(1), np.full(1, np.nan), np.zeros(1, bool))
    states.set(np.zeros(1, dtype=np.int64), 0.0, np.ones(1), np.ones(1))
    states.advance(np.zeros(1, dtype=np.int64), np.ones(1), 0.001, np.ones(1, dtype=np.int64))


warm_with(_warm_cells)
