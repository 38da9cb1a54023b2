"""Paths to an exit and the speed profiles along them: the geometry and timing a flow's plans are made of.

A path is a cubic Bézier from where a parcel is to its exit lane, a straight exit run (turning it
to the exit heading on the way), then straight out across the edge; its timing is the fastest
speed profile within the transport speed, the friction limit on acceleration and on v² κ (a
forward–backward pass over the arc length), and a crawl that delays it where it must wait. The
planner (`twin.flow.planner`) searches the timings; the path is planned apart from the velocity
along it (path–velocity decomposition, Kant & Zucker, IJRR 5(3), 1986).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.conveyor.outline import footprint_clearance
from twin.conveyor.parcels import ParcelShape
from twin.flow.geometry import footprints_at
from twin.flow.section import Exit, Section
from twin.planar import wrap_scalar

MIN_CRAWL = 0.02  # slowest planned transport speed [m/s]
DS = 0.005  # arc-length resolution of paths [m]
EXIT_ZONE = 0.6  # straight run before a far-edge exit, at the exit lane and heading [m]
OUT_RUN = 0.3  # how far past the edge a path goes beyond the footprint's reach [m]
ENTRY_RUN = 0.3  # an entering parcel's run onto the surface at speed [m]
MIN_ARM = 0.05  # shortest Bézier arm [m]


@dataclass(frozen=True)
class Profile:
    """A path sampled every DS along its arc length: flow-frame positions (n, 2), headings (n,), times (n,)."""

    xy: np.ndarray
    theta: np.ndarray
    t: np.ndarray  # time from the start of the plan [s]
    s: np.ndarray
    s_edge: float  # arc length where the centre crosses the exit edge
    s_buffer: float  # arc length before which a delay cannot be absorbed (the entry run)

    @property
    def t_edge(self) -> float:
        return float(np.interp(self.s_edge, self.s, self.t))


def _bezier(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray, n: int = 400) -> np.ndarray:
    u = np.linspace(0.0, 1.0, n)[:, None]
    return (1 - u) ** 3 * p0 + 3 * (1 - u) ** 2 * u * p1 + 3 * (1 - u) * u**2 * p2 + u**3 * p3


def _resample(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points every DS of arc length along a polyline (m, 2), with their arc lengths."""
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    keep = np.concatenate([[True], seg > 1e-12])
    points, s = points[keep], s[keep]
    grid = np.linspace(0.0, s[-1], max(math.ceil(s[-1] / DS) + 1, 2))
    return np.column_stack([np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])]), grid


def smoothstep(x: np.ndarray) -> np.ndarray:
    """5th-order smoothstep on [0, 1]: zero slope and curvature at both ends."""
    x = np.clip(x, 0.0, 1.0)
    return x**3 * (10 - 15 * x + 6 * x * x)


def _corner(start: np.ndarray, d0: np.ndarray, lane: np.ndarray, normal: np.ndarray, bend: float) -> np.ndarray | None:
    """Straight on from `start` along d0, turning where that line meets the lane's, then along `normal` to `lane`.

    The turn's arms are `bend` (a share) of the shorter straight; None when the lines do not meet ahead of both ends.
    """
    m = np.column_stack([d0, normal])
    if abs(float(np.linalg.det(m))) < 1e-6:
        return None
    t, u = np.linalg.solve(m, lane - start)  # the corner: start + t d0 = lane − u normal, both ahead when t, u > 0
    if t <= MIN_ARM or u <= MIN_ARM:
        return None
    corner = start + t * d0
    arm = max(bend * min(t, u), MIN_ARM)
    enter, leave = corner - arm * d0, corner + arm * normal
    turn = _bezier(enter, enter + (2.0 / 3.0) * arm * d0, leave - (2.0 / 3.0) * arm * normal, leave)
    return np.vstack([start, turn, lane])


def path(
    start: np.ndarray, direction: np.ndarray, ex: Exit, reach: float, *, exit_zone: float, bend: float | None = None
) -> tuple:
    """Flow-frame path from `start` (x, y) leaving along `direction` (2,) to `ex`, then `reach` past its edge.

    `bend` None: one cubic from the start to the exit lane; a share in (0, 1]: straight lines that
    meet at a corner, turned on arms of that share of the shorter line (`_corner`), so the path turns
    where the surface does (an L) — when the lines meet ahead, else the cubic with arms that long.
    Returns (points (n, 2), arc lengths (n,), arc length at the start of the exit run, at the edge).
    """
    normal = ex.normal
    lane = ex.point - exit_zone * normal  # where the straight exit run begins
    ahead = float(normal @ (start - lane))
    if ahead >= -1e-9:  # already in the exit run (a replan near the edge): straight out along the normal
        curve = np.zeros((0, 2))
        run_from = start
    else:
        d0 = direction / max(np.linalg.norm(direction), 1e-12)
        cornered = None if bend is None else _corner(start, d0, lane, normal, bend)
        if cornered is not None:
            curve = cornered
        else:
            # arms of half the way along each end's direction: the curve stays within the box of its ends
            share = 0.5 if bend is None else bend
            leave = max(share * abs(float((lane - start) @ d0)), MIN_ARM)
            arrive = max(share * abs(float((lane - start) @ normal)), MIN_ARM)
            curve = _bezier(start, start + leave * d0, lane - arrive * normal, lane)
        run_from = lane
    beyond = float(normal @ (ex.point - run_from)) + reach + OUT_RUN
    run = run_from + np.linspace(0.0, beyond, max(int(beyond / DS), 2))[:, None] * normal
    points, s = _resample(np.vstack([curve, run]))
    s_lane = float(s[np.argmin(np.hypot(*(points - run_from).T))])
    s_edge = float(np.interp(0.0, points @ normal - ex.line, s)) if np.any(points @ normal > ex.line) else s[-1]
    return points, s, s_lane, s_edge


def _curvature(points: np.ndarray) -> np.ndarray:
    d = np.gradient(points, axis=0)
    dd = np.gradient(d, axis=0)
    return np.abs(d[:, 0] * dd[:, 1] - d[:, 1] * dd[:, 0]) / np.maximum(np.hypot(*d.T) ** 3, 1e-300)


def speed_profile(s: np.ndarray, limit: np.ndarray, v0: float, accel: float) -> np.ndarray:
    """The fastest speeds (n,) along arc lengths s within `limit` (n,), starting at v0, |dv/dt| ≤ accel.

    v² may grow by at most 2 a Δs: forward v_f²(s) = min_{s' ≤ s} (L(s') + 2a (s − s')), then the
    same backward on the result; each pass is one running minimum.
    """
    lim2 = limit**2
    lim2[0] = min(lim2[0], v0 * v0)
    fwd = 2 * accel * s + np.minimum.accumulate(lim2 - 2 * accel * s)
    bwd = -2 * accel * s + np.minimum.accumulate((fwd + 2 * accel * s)[::-1])[::-1]
    return np.sqrt(np.maximum(bwd, 0.0))


def _times(s: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Time at each arc length: exact for a constant acceleration between samples (Δt = 2 Δs / (v₁ + v₂))."""
    v = np.maximum(v, 1e-6)
    return np.concatenate([[0.0], np.cumsum(2 * np.diff(s) / (v[1:] + v[:-1]))])


@dataclass(frozen=True)
class Motion:
    """What a plan starts from: a flow-frame pose (3,), a speed [m/s] and a direction of travel (2,)."""

    pose: np.ndarray
    speed: float
    direction: np.ndarray


@dataclass(frozen=True)
class Route:
    """A path to an exit with its speed limits: what stays the same while a plan's timing is searched."""

    points: np.ndarray  # (n, 2) flow frame, every DS
    s: np.ndarray
    theta: np.ndarray  # heading along the path
    limit: np.ndarray  # speed limit along the path [m/s] (transport speed, lateral friction)
    s_lane: float
    s_edge: float
    v0: float
    accel: float
    speed: float
    buffer_from: float  # arc length before which no delay is taken: the entry run, and room to brake


BENDS = (1.0, 0.7, 0.5, 0.35, 0.25, 0.15)  # turns tried on an outline, from the widest to the tightest
_CHECK_EVERY = 4  # path samples between two footprints checked against the walls


def route(
    motion: Motion,
    ex: Exit,
    shape: ParcelShape,
    *,
    speed: float,
    accel: float,
    entering: bool,
    walls: np.ndarray | None = None,
    clearance: float = 0.0,
) -> Route:
    """The path from `motion` to `ex` and `shape.radius` past its edge, turning to the exit heading on the way.

    An entering parcel first runs onto the surface at speed (a delay is taken after that entry run).
    With `walls` (w, 2) (an outline's, in the flow frame) the first of the one-cubic path and the
    cornered paths of `BENDS` whose footprint keeps `clearance` [m] from them is taken (the clearest
    one if none does): a path that turns through the outline's interior where a wide curve would
    cut a corner off it.
    """
    exit_zone = min(EXIT_ZONE, 0.5 * _room(motion, ex))
    turn = wrap_scalar(ex.heading - motion.pose[2])
    best: tuple[float, tuple] | None = None
    for bend in (None, *BENDS) if walls is not None else (None,):
        shaped = path(motion.pose[:2], motion.direction, ex, shape.radius, exit_zone=exit_zone, bend=bend)
        if walls is None:
            best = (0.0, shaped)
            break
        points, s, s_lane, _ = shaped
        theta = motion.pose[2] + turn * smoothstep(s / max(s_lane, 1e-9))
        poses = np.column_stack([points, theta])[::_CHECK_EVERY]
        least = float(np.min(footprint_clearance(walls, footprints_at(shape.footprint, poses))))
        if best is None or least > best[0]:
            best = (least, shaped)
        if least >= clearance:
            best = (least, shaped)
            break
    assert best is not None  # at least the one-cubic path was made
    points, s, s_lane, s_edge = best[1]
    limit = np.minimum(speed, np.sqrt(accel / np.maximum(_curvature(points), 1e-12)))
    theta = motion.pose[2] + turn * smoothstep(s / max(s_lane, 1e-9))
    # a delay is taken after the entry run, and never before the parcel could brake to a crawl
    brake = motion.speed**2 / (2.0 * accel)
    entry_run = max(min(0.3 * s_lane, ENTRY_RUN) if entering else 0.0, brake)
    return Route(points, s, theta, limit, s_lane, s_edge, motion.speed, accel, speed, entry_run)


def route_along(states: np.ndarray, motion: Motion, section: Section, ex: Exit, *, speed: float, accel: float) -> Route:
    """The rest of a plan's path, world `states` (n, 3) from now, starting at `motion.speed`: to time it again."""
    rest = section.poses_to_flow(states)
    points, s = _resample(rest[:, :2])
    seg = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(rest[:, :2], axis=0).T))])
    theta = np.interp(s, seg, rest[:, 2]) if len(seg) > 1 else np.full(len(s), rest[0, 2])
    past = points @ ex.normal - ex.line
    s_edge = float(np.interp(0.0, past, s)) if np.any(past > 0) and past[0] < 0 else float(s[-1])
    s_lane = max(s_edge - EXIT_ZONE, 0.0)
    limit = np.minimum(speed, np.sqrt(accel / np.maximum(_curvature(points), 1e-12)))
    brake = motion.speed**2 / (2.0 * accel)
    return Route(points, s, theta, limit, s_lane, s_edge, motion.speed, accel, speed, brake)


def timed(r: Route, *, delay: float = 0.0, hold_until: float = math.inf) -> Profile:
    """The fastest timing along `r`, reaching the edge `delay` s later than it could.

    The delay is taken by crawling uniformly between the entry run and `hold_until` (arc length;
    at most the start of the exit run): the parcel waits before the place where it would meet another.
    """
    middle = (r.s >= r.buffer_from) & (r.s <= min(r.s_lane, hold_until))

    def times(crawl: float) -> np.ndarray:
        capped = np.where(middle, np.minimum(r.limit, crawl), r.limit) if crawl < r.speed else r.limit
        return _times(r.s, speed_profile(r.s, capped.copy(), r.v0, r.accel))

    t = times(r.speed)
    if delay > 0.0 and middle.any():
        target = float(np.interp(r.s_edge, r.s, t)) + delay
        lo, hi = MIN_CRAWL, r.speed  # bisection on the crawl speed over the middle: arrive at target, not before
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if float(np.interp(r.s_edge, r.s, times(mid))) > target else (lo, mid)
        t = times(lo)
    return Profile(r.points, r.theta, t, r.s, r.s_edge, r.buffer_from)


def _room(motion: Motion, ex: Exit) -> float:
    """Distance from the start to the exit edge along the exit's normal [m]."""
    return max(float(ex.line - ex.normal @ motion.pose[:2]), 0.0)


def sample(prof: Profile, section: Section, ts: float) -> tuple[np.ndarray, np.ndarray]:
    """World states (n, 3) every ts along a profile, and the arc length reached at each (n,)."""
    times = np.arange(0.0, prof.t[-1], ts)
    s = np.interp(times, prof.t, prof.s)
    xy = np.column_stack([np.interp(s, prof.s, prof.xy[:, 0]), np.interp(s, prof.s, prof.xy[:, 1])])
    theta = np.interp(s, prof.s, prof.theta)
    return section.poses_to_world(np.column_stack([xy, theta])), s
