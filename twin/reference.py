"""Reference trajectories on the control grid, with the heading and the twist feed-forward they imply.

Every reference is a sequence of positions sampled every Ts; the heading θ_ref is the unwrapped
tangent (`reference.heading = "tangent"`), a constant (`"fixed"`, `reference.theta`) or a CSV file's
theta column (`"csv"`); the parcel-frame twist (v_x, v_y, ω)_ref follows from second-order finite
differences, so built-in shapes and imported CSV paths are treated identically. Along the tangent
v_y is 0 (a unicycle can follow it); a fixed heading asks for sideways motion (a holonomic parcel
can). Past its last point a reference holds its final pose with zero velocity: the MPC horizon
then asks the parcel to stop there, which is what a conveyor does at the end of a route.
"""

from __future__ import annotations

import csv
import io
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np

from twin.errors import ScenarioError
from twin.inputs import read_text
from twin.planar import to_body, wrap_scalar
from twin.registry import REFERENCES
from twin.scenario.limits import SPAN
from twin.scenario.schema import ReferenceConfig

MIN_CSV_ROWS = 2
_STILL_SPEED = 1e-9  # below this speed [m/s] the tangent is undefined and the heading is held


@dataclass(frozen=True)
class Reference:
    """A sampled reference: `states` (n, 3) = (x, y, θ) and `twist` (n, 3) = (v_x, v_y, ω) every `ts` s.

    The twist is in the parcel frame (v_x along the heading, v_y to its left).
    """

    ts: float
    states: np.ndarray
    twist: np.ndarray

    @property
    def steps(self) -> int:
        return len(self.states)

    def window(self, k: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
        """States k … k+H (H+1, 3) and twists k … k+H−1 (H, 3), held at the last pose past the end."""
        idx = np.minimum(np.arange(k, k + horizon + 1), self.steps - 1)
        states = self.states[idx]
        twist = self.twist[idx[:-1]].copy()
        twist[np.arange(k, k + horizon) >= self.steps] = 0.0
        return states, twist

    def peak_speed(self) -> tuple[float, float]:
        """Largest speed |(v_x, v_y)|_ref [m/s] and |ω_ref| [rad/s] along the reference."""
        speed = np.hypot(self.twist[:, 0], self.twist[:, 1])
        return float(np.max(speed)), float(np.max(np.abs(self.twist[:, 2])))


def from_positions(xy: np.ndarray, ts: float, theta: np.ndarray | float | None = None) -> Reference:
    """Derive θ (the unwrapped tangent unless given: one per point, or one constant) and the twist."""
    xy = np.asarray(xy, dtype=float)
    edge: Literal[1, 2] = 2 if len(xy) >= 3 else 1
    vel = np.gradient(xy, ts, axis=0, edge_order=edge)
    speed = np.hypot(vel[:, 0], vel[:, 1])
    if theta is None:
        heading = np.arctan2(vel[:, 1], vel[:, 0])
        moving = speed > _STILL_SPEED
        if not moving.any():
            heading[:] = 0.0
        else:
            # hold the last defined tangent through stops (and the first one before the start)
            idx = np.where(moving, np.arange(len(xy)), 0)
            np.maximum.accumulate(idx, out=idx)
            idx[: np.argmax(moving)] = np.argmax(moving)
            heading = heading[idx]
        theta = np.unwrap(heading)
    else:
        theta = np.unwrap(np.broadcast_to(np.asarray(theta, dtype=float), (len(xy),)))
    omega = np.gradient(theta, ts, edge_order=edge)
    # the velocity in the parcel frame: a reference driven backwards keeps its sign
    along = to_body(vel, theta)
    return Reference(ts=ts, states=np.column_stack([xy, theta]), twist=np.column_stack([along, omega]))


Heading = np.ndarray | float | None  # per point, constant, or None for the tangent


def figure8(
    n: int, ts: float, *, center: tuple[float, float], size: tuple[float, float], laps: float, theta: Heading = None
) -> Reference:
    """Lemniscate of Gerono spanning `size` (width, height), one crossing at `center`."""
    phase = 2.0 * np.pi * laps * np.arange(n) / (n - 1)
    x = center[0] + 0.5 * size[0] * np.sin(phase)
    y = center[1] + 0.5 * size[1] * np.sin(2.0 * phase)
    return from_positions(np.column_stack([x, y]), ts, theta)


def circle(
    n: int, ts: float, *, center: tuple[float, float], size: tuple[float, float], laps: float, theta: Heading = None
) -> Reference:
    """Counter-clockwise ellipse of diameters `size`, starting at its lowest point."""
    phase = -0.5 * np.pi + 2.0 * np.pi * laps * np.arange(n) / (n - 1)
    x = center[0] + 0.5 * size[0] * np.cos(phase)
    y = center[1] + 0.5 * size[1] * np.sin(phase)
    return from_positions(np.column_stack([x, y]), ts, theta)


def lane_change(
    n: int, ts: float, *, center: tuple[float, float], size: tuple[float, float], shifts: int, theta: Heading = 0.0
) -> Reference:
    """A straight run along x across size[0] with `shifts` lateral shifts of size[1], alternating up and down.

    The run is cut into 2·shifts + 1 equal parts: straight, shift, straight, …; each shift follows
    a quintic smoothstep (no jump in lateral speed or acceleration), at constant forward speed.
    """
    tau = np.linspace(0.0, 1.0, n)
    x = center[0] + size[0] * (tau - 0.5)
    part = tau * (2 * shifts + 1)
    done = np.clip(np.floor(part / 2.0 + 0.5), 0, shifts)  # shifts completed (or under way) so far
    within = np.clip(part - (2.0 * done - 1.0), 0.0, 1.0)  # progress through the current shift part
    blend = within**3 * (10.0 - 15.0 * within + 6.0 * within**2)
    # levels alternate between the bottom (even) and the top (odd) of the band
    start_level = np.mod(done - 1, 2)  # level before the current shift
    level = np.where(done == 0, 0.0, start_level + (1.0 - 2.0 * start_level) * blend)
    y = center[1] + size[1] * (level - 0.5)
    return from_positions(np.column_stack([x, y]), ts, theta)


def default_route(center: tuple[float, float], size: tuple[float, float]) -> np.ndarray:
    """A U-shaped warehouse route: along the bottom edge, up the right side, back along the top."""
    cx, cy = center
    hw, hh = 0.5 * size[0], 0.5 * size[1]
    return np.array([[cx - hw, cy - hh], [cx + hw, cy - hh], [cx + hw, cy + hh], [cx - hw, cy + hh]])


def route(n: int, ts: float, *, waypoints: np.ndarray, turn_radius: float, theta: Heading = None) -> Reference:
    """Straight segments through `waypoints` joined by circular fillets of `turn_radius`, at constant speed."""
    pts = np.asarray(waypoints, dtype=float)
    corners = _fillet_polyline(pts, turn_radius)
    seg = np.hypot(*np.diff(corners, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    target = np.linspace(0.0, s[-1], n)
    xy = np.column_stack([np.interp(target, s, corners[:, 0]), np.interp(target, s, corners[:, 1])])
    return from_positions(xy, ts, theta)


def _fillet_polyline(pts: np.ndarray, radius: float) -> np.ndarray:
    """Dense polyline of `pts` with each interior corner replaced by a tangent arc of `radius`."""
    out = [pts[0]]
    for i in range(1, len(pts) - 1):
        d_in = pts[i] - pts[i - 1]
        d_out = pts[i + 1] - pts[i]
        l_in, l_out = np.hypot(*d_in), np.hypot(*d_out)
        d_in, d_out = d_in / l_in, d_out / l_out
        turn = math.atan2(d_in[0] * d_out[1] - d_in[1] * d_out[0], float(d_in @ d_out))
        if abs(turn) < 1e-9:
            out.append(pts[i])
            continue
        cut = radius * math.tan(abs(turn) / 2.0)
        if cut > min(l_in, l_out) / 2.0 + 1e-12:
            raise ScenarioError(
                f"reference.turn_radius = {radius}: too large for the turn at waypoint {i} "
                f"(allowed ≤ {min(l_in, l_out) / 2.0 / math.tan(abs(turn) / 2.0):.4g})"
            )
        start = pts[i] - cut * d_in
        normal = np.array([-d_in[1], d_in[0]]) * math.copysign(1.0, turn)
        centre = start + radius * normal
        a0 = math.atan2(start[1] - centre[1], start[0] - centre[0])
        for a in a0 + np.linspace(0.0, turn, math.ceil(abs(turn) * 40) + 2):
            out.append(centre + radius * np.array([math.cos(a), math.sin(a)]))
    out.append(pts[-1])
    dense = [out[0]]
    for p in out[1:]:
        # subdivide long straight pieces so the arc-length interpolation stays uniform
        k = max(1, math.ceil(np.hypot(*(p - dense[-1])) / max(radius, 1e-3) * 8))
        dense.extend(dense[-1] + (p - dense[-1]) * np.arange(1, k + 1)[:, None] / k)
    return np.array(dense)


def _csv_table(path: Path, where: str) -> tuple[list[str], np.ndarray]:
    """The header and the numbers of a CSV file, one parse (numpy's C reader)."""
    label = f"{where} = {str(path)!r}"
    lines = io.StringIO(read_text(path, label))
    header = [h.strip() for h in next(csv.reader([lines.readline()]), [])]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # numpy warns about a file without data rows; counted below
            data = np.loadtxt(lines, delimiter=",", ndmin=2, dtype=float)
    except ValueError as exc:
        raise ScenarioError(f"{label}: unreadable number ({str(exc).splitlines()[0]})") from None
    repeated = sorted({h for h in header if header.count(h) > 1})
    if repeated:
        raise ScenarioError(f"{label}: column {', '.join(repeated)} appears twice; allowed: each column once")
    if data.size and data.shape[1] != len(header):
        raise ScenarioError(f"{label}: {data.shape[1]} values per row but {len(header)} columns in the header")
    return header, data


def from_csv(
    path: Path, ts: float, *, where: str = "reference.path", heading: str = "auto", theta: float = 0.0
) -> Reference:
    """Read `t,x,y[,theta]` rows at any spacing and resample them linearly onto the Ts grid.

    The heading is the file's theta column (heading = csv, or auto when the column is there), the
    path's tangent, or the constant `theta` (heading = fixed).
    """
    from twin.scenario.limits import MAX_STEPS

    label = f"{where} = {str(path)!r}"
    header, data = _csv_table(path, where)
    missing = {"t", "x", "y"} - set(header)
    if missing:
        raise ScenarioError(f"{label}: header needs t,x,y (optional theta); missing {','.join(sorted(missing))}")
    cols = ["t", "x", "y"] + (["theta"] if "theta" in header else [])
    data = data[:, [header.index(c) for c in cols]] if data.size else np.zeros((0, len(cols)))
    if len(data) < MIN_CSV_ROWS:
        raise ScenarioError(f"{label}: {len(data)} data rows, needs at least {MIN_CSV_ROWS}")
    if not np.isfinite(data).all():
        bad = int(np.argmax(~np.isfinite(data).all(axis=1))) + 2
        raise ScenarioError(f"{label}: non-finite value on line {bad}")
    t = data[:, 0]
    if np.any(np.diff(t) <= 0.0):
        bad = int(np.argmax(np.diff(t) <= 0.0)) + 3
        raise ScenarioError(f"{label}: time must strictly increase (line {bad})")
    span = float(t[-1] - t[0])
    if span / ts + 1 > MAX_STEPS:
        raise ScenarioError(
            f"{label}: spans {span:.4g} s = {span / ts:.3g} control steps; allowed: at most {MAX_STEPS} steps"
        )
    n = math.floor(span / ts + 1e-9) + 1
    if n < MIN_CSV_ROWS:
        raise ScenarioError(f"{label}: spans {span:.4g} s, shorter than one control step ({ts} s)")
    grid = t[0] + ts * np.arange(n)
    xy = np.column_stack([np.interp(grid, t, data[:, 1]), np.interp(grid, t, data[:, 2])])
    if np.max(np.abs(xy)) > SPAN:
        raise ScenarioError(f"{label}: a point lies {np.max(np.abs(xy)):.3g} m out; allowed: |x|, |y| ≤ {SPAN:g} m")
    if len(cols) == 4 and np.max(np.abs(data[:, 3])) > 1e6:
        raise ScenarioError(f"{label}: a heading of {np.max(np.abs(data[:, 3])):.3g} rad; allowed: |theta| ≤ 1e6 rad")
    if heading == "csv" and len(cols) < 4:
        raise ScenarioError(f"{label}: reference.heading = 'csv' needs a theta column; the header has none")
    if heading == "fixed":
        return from_positions(xy, ts, theta)
    use_column = len(cols) == 4 and heading in ("csv", "auto")
    return from_positions(xy, ts, np.interp(grid, t, np.unwrap(data[:, 3])) if use_column else None)


def _pair(values: tuple[float, ...]) -> tuple[float, float]:
    """A table's (x, y) or (width, height), checked to have two entries."""
    a, b = values
    return a, b


def _heading(cfg: ReferenceConfig, auto: str = "tangent") -> float | None:
    """The constant heading of a shape (heading = fixed), or None for its tangent; `auto` is the kind's default."""
    mode = auto if cfg.heading == "auto" else cfg.heading
    return cfg.theta if mode == "fixed" else None


def figure8_reference(cfg: ReferenceConfig, ts: float) -> Reference:
    return figure8(cfg.points, ts, center=_pair(cfg.center), size=_pair(cfg.size), laps=cfg.laps, theta=_heading(cfg))


def circle_reference(cfg: ReferenceConfig, ts: float) -> Reference:
    return circle(cfg.points, ts, center=_pair(cfg.center), size=_pair(cfg.size), laps=cfg.laps, theta=_heading(cfg))


def lane_change_reference(cfg: ReferenceConfig, ts: float) -> Reference:
    theta = _heading(cfg, auto="fixed")
    return lane_change(cfg.points, ts, center=_pair(cfg.center), size=_pair(cfg.size), shifts=cfg.shifts, theta=theta)


def route_reference(cfg: ReferenceConfig, ts: float) -> Reference:
    waypoints = np.array(cfg.waypoints) if cfg.waypoints else default_route(_pair(cfg.center), _pair(cfg.size))
    return route(cfg.points, ts, waypoints=waypoints, turn_radius=cfg.turn_radius, theta=_heading(cfg))


def csv_reference(cfg: ReferenceConfig, ts: float) -> Reference:
    return from_csv(Path(cfg.path), ts, heading=cfg.heading, theta=cfg.theta)


def build_reference(cfg: ReferenceConfig, ts: float, where: str = "reference") -> Reference:
    """The reference a scenario's table describes, on the control grid of period `ts` [s]."""
    try:
        return REFERENCES.load(cfg.kind)(cfg, ts)
    except ScenarioError as exc:
        # the builders name the top-level table; a parcel's own reference is named as such
        message = str(exc)
        if where != "reference" and message.startswith("reference."):
            message = where + message.removeprefix("reference")
        raise ScenarioError(message) from None


def is_closed(ref: Reference, tol: float = 1e-9) -> bool:
    """Whether the reference ends where it began, heading included (a whole lap of a figure-eight or circle)."""
    if ref.steps < 3:
        return False
    gap = ref.states[-1] - ref.states[0]
    return bool(np.hypot(gap[0], gap[1]) <= tol and abs(wrap_scalar(float(gap[2]))) <= 1e-6)


def from_phase(ref: Reference, k: int) -> Reference:
    """A closed reference begun at its sample k instead of 0: the same loop, the same duration.

    The heading stays unwrapped across the seam (the lap's net turn added to the samples moved to the
    end), and the twist is derived again, so the seam is as smooth as the rest of the loop.
    """
    if not is_closed(ref):
        raise ValueError("from_phase: the reference is not closed")
    n = ref.steps - 1  # distinct samples: the last repeats the first
    k %= n
    order = np.r_[np.arange(k, n), np.arange(0, k + 1)]
    xy = ref.states[order, :2]
    theta = ref.states[order, 2].copy()
    theta[n - k :] += ref.states[-1, 2] - ref.states[0, 2]
    return from_positions(xy, ref.ts, theta)
