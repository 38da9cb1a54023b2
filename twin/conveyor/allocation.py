"""Cell allocation, the inverse kinematics stage (paper Eq. 4, Sec. IV-E): parcel (v, ω) → cell setpoints.

A parcel moving as a rigid body with the parcel-frame twist (v_x, v_y, ω) — the unicycle's v_y is
0 — has, at a point Q of its footprint, the velocity

    v_Q = v_P + ω ẑ × (Q − P),   v_P = R(θ) (v_x, v_y),

which for v_y = 0 is the paper's Eq. 4 as printed: (P_y − Q_y, −P_x + Q_x)·θ̇ equals ω ẑ × (Q − P).
A steerable cell delivers v_Q with steer angle φ = atan2(v_Q,y, v_Q,x) and spin s = |v_Q| / r, or
equivalently with φ + π and −s; the equivalent nearest the current angle is chosen, so a
steering setpoint never moves by more than π/2. A cell with a fixed drive direction d (its kind's,
or a stuck steering's) spins at s = d · v_Q / r. What each cell can do comes from its kind's
`Drives` (`twin.cells`); this stage never asks which kind it drives.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import overload

import numpy as np

from twin.cells.base import Drives, Layout
from twin.compiled import arg, jit, warm_with
from twin.conveyor.faults import RollerFaults
from twin.conveyor.parcels import ParcelShape
from twin.conveyor.qp_allocation import QpAllocator
from twin.models import scale_into
from twin.planar import rigid_field, twist_to_world

STILL_SPEED = 1e-6  # below this roller surface speed [m/s] the steering angle is held
# The QP's pull towards the rollers' last velocities (QpAllocator's default is 1e-2): at 1e-2 the twist
# trailed every change of command, which cost free-wheeling faults 1.8 -> 3.7 mm RMS against rigid; at
# 1e-4 they match rigid (1.9 mm) and seized rollers do as well as before (conveyor, seeds 0-4).
CHANGE_WEIGHT = 1e-4


def roller_setpoints(velocity: np.ndarray, current_angle: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Steer angles and spin rates [rad, rad/s] for surface velocities (n, 2), nearest to the current angles."""
    velocity, current_angle = arg(velocity), arg(current_angle)
    # numpy's vectorised arctan2 (a compiled one, libm's, differs from it in the last bit of one value in 14)
    heading = np.arctan2(velocity[:, 1], velocity[:, 0])
    angle, spin = np.empty(len(velocity)), np.empty(len(velocity))
    _setpoints(velocity, heading, current_angle, float(radius), angle, spin)
    return angle, spin


@jit
def _setpoints(velocity, heading, current, radius, angle, spin):
    """`roller_setpoints`' loop, numpy's arithmetic term for term (in numpy: 12 µs a control step)."""
    for i in range(len(velocity)):
        speed = np.hypot(velocity[i, 0], velocity[i, 1])
        if speed < STILL_SPEED:  # no direction to steer to: held
            angle[i], spin[i] = current[i], 0.0
            continue
        # the equivalent of the heading (mod π) within ±π/2 of the current angle
        turn = np.mod(heading[i] - current[i] + 0.5 * np.pi, np.pi) - 0.5 * np.pi
        angle[i] = current[i] + turn
        flipped = np.abs(np.mod(angle[i] - heading[i] + np.pi, 2 * np.pi) - np.pi) > 0.5 * np.pi
        spin[i] = (-speed if flipped else speed) / radius


warm_with(lambda: _setpoints(np.ones((1, 2)), np.zeros(1), np.zeros(1), 1.0, np.empty(1), np.empty(1)))


@overload
def inside(points: np.ndarray, pose: np.ndarray, shape: ParcelShape, margin: float, /) -> np.ndarray: ...
@overload
def inside(
    points: np.ndarray, pose: np.ndarray, shape: ParcelShape, margin: float, other: float, /, *margins: float
) -> tuple[np.ndarray, ...]: ...
def inside(
    points: np.ndarray, pose: np.ndarray, shape: ParcelShape, *margins: float
) -> np.ndarray | tuple[np.ndarray, ...]:
    """Which of `points` (n, 2) lie under the footprint at `pose` (3,) or at any of poses (k, 3), grown by `margin`.

    Given several margins, one mask (n,) per margin comes back, in a tuple (one projection serves them all).
    """
    poses = arg(np.atleast_2d(pose))
    normals, offsets = shape.halfplanes
    masks = np.empty((len(margins), len(points)), dtype=np.bool_)
    _inside(
        arg(points),
        poses,
        arg(normals),
        arg(offsets),
        np.array(margins, dtype=float),
        masks,
    )
    return tuple(masks) if len(masks) > 1 else masks[0]


@jit
def _inside(points, poses, normals, offsets, margins, masks):
    """`inside`'s test, compiled: n·(p − P) ≤ d + margin on every edge, the edge normals n turned to each pose.

    The arithmetic is the vectorised test's, term for term (R(θ)n, then n·P and n·p, then (d + margin) + n·P),
    and on the machines tested (AMD EPYC) its masks came out bit for bit (every baseline unchanged; numpy's
    AVX-512 sine and cosine might differ by an ulp, which moves only a point exactly on an edge). The numpy
    test cost 0.13 ms a parcel and control step, most of the allocation.
    """
    edges, count = normals.shape[0], points.shape[0]
    wx, wy, along = np.empty(edges), np.empty(edges), np.empty(edges)
    masks[:] = False
    for k in range(poses.shape[0]):
        c, s = np.cos(poses[k, 2]), np.sin(poses[k, 2])
        for e in range(edges):
            wx[e] = c * normals[e, 0] - s * normals[e, 1]
            wy[e] = s * normals[e, 0] + c * normals[e, 1]
            along[e] = wx[e] * poses[k, 0] + wy[e] * poses[k, 1]
        for i in range(count):
            for q in range(margins.shape[0]):
                if masks[q, i]:
                    continue
                under = True
                for e in range(edges):
                    if not (wx[e] * points[i, 0] + wy[e] * points[i, 1] <= offsets[e] + margins[q] + along[e]):
                        under = False
                        break
                masks[q, i] = under


warm_with(
    lambda: _inside(
        np.zeros((1, 2)), np.zeros((1, 3)), np.ones((1, 2)), np.ones(1), np.zeros(1), np.empty((1, 1), bool)
    )
)


@jit
def _bounds(pose, horizon, grow):
    """The box (x0, y0, x1, y1) around a parcel's centre now and along its horizon (k, 3), grown by `grow` [m]."""
    x0 = x1 = pose[0]
    y0 = y1 = pose[1]
    for k in range(len(horizon)):
        x0, x1 = min(x0, horizon[k, 0]), max(x1, horizon[k, 0])
        y0, y1 = min(y0, horizon[k, 1]), max(y1, horizon[k, 1])
    return x0 - grow, y0 - grow, x1 + grow, y1 + grow


warm_with(lambda: _bounds(np.zeros(3), np.zeros((1, 3)), 0.1))


@jit
def _claim(points, pose, horizon, normals, offsets, margins, masks, dist):
    """One parcel's claim on the cells at `points`: `inside`'s masks and the distances (n,) from its centre.

    masks (5, n): under the footprint at `pose` (1, 3) grown by each of the four `margins` (drive,
    reach, touch, 0: beneath), then under it now or anywhere along `horizon` (k, 3) at the drive margin.
    """
    _inside(points, pose, normals, offsets, margins, masks[:4])
    along = np.empty((1, len(points)), dtype=np.bool_)
    _inside(points, horizon, normals, offsets, margins[:1], along)
    for i in range(len(points)):
        masks[4, i] = masks[0, i] or along[0, i]
        dist[i] = np.hypot(points[i, 0] - pose[0, 0], points[i, 1] - pose[0, 1])


warm_with(
    lambda: _claim(
        np.zeros((1, 2)),
        np.zeros((1, 3)),
        np.zeros((1, 3)),
        np.ones((1, 2)),
        np.ones(1),
        np.zeros(4),
        np.empty((5, 1), bool),
        np.empty(1),
    )
)


def cells_under(layout: Layout, shapes: Sequence[ParcelShape], poses: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """The cells (m,) whose centres lie under the footprints of `shapes` at `poses` (n, 3), grown by `margin` [m]."""
    cells = []
    for shape, pose in zip(shapes, poses, strict=True):
        grow = shape.radius + margin
        near = layout.cells_near(pose[:2] - grow, pose[:2] + grow)
        cells.append(near[inside(layout.centers[near], pose, shape, margin)])
    return np.concatenate(cells) if cells else np.zeros(0, dtype=int)


@dataclass(frozen=True)
class DriveSet:
    """The rollers one control step drives: cell indices (m,), owning parcel (m,), setpoints (m,).

    `reach` are the cells within the `reach` distance of a current footprint (asked for by a
    pooled plant: they need a roller body whether driven or not), sorted; empty when not asked.
    """

    cells: np.ndarray
    owner: np.ndarray
    angle: np.ndarray
    spin: np.ndarray
    reach: np.ndarray
    residual: np.ndarray | None = None  # (N,) twist each parcel's rollers cannot deliver [m/s] (qp)
    solve_ms: float = 0.0  # time in the allocation QPs this step [ms]
    # with a `touch` margin: the cells whose tops a current footprint touches, per parcel in turn (each
    # parcel's sorted), the parcel each is under and whether it bears its weight (the surface plant's
    # carrier fit and load); else empty
    touching: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    touched_by: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    bearing: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))  # touching cells centred beneath it


class QpStage:
    """The QP allocation's state across steps: the solver and every cell's last surface velocity.

    Per parcel, the rollers under its current footprint are the QP's variables (footprint weight 1;
    a free-wheeling dead one weight 0: it resists little along its rolling direction) and a seized
    one is held at zero in the fit; rollers only in the drive margin or under the lookahead keep
    the rigid field, scaled into the speed limit.
    """

    def __init__(
        self,
        points: np.ndarray,
        *,
        speed_max: float,
        seized: np.ndarray | None = None,
        freewheeling: np.ndarray | None = None,
        stuck: np.ndarray | None = None,
        slides: np.ndarray | None = None,
    ) -> None:
        """`points` (n, 2) every cell's centre; the masks (n,) are the known faults (None: none).

        `stuck` (n,) the drive direction of the cells that cannot steer (NaN where they can), `slides`
        (n,) the cells that hold a parcel along it only (their kind's `Drives.slides`).
        """
        self.allocator = QpAllocator(speed_max=speed_max, change_weight=CHANGE_WEIGHT, solver="auto")
        self.points = points
        self.speed_max = speed_max
        self.seized, self.freewheeling, self.stuck, self.slides = seized, freewheeling, stuck, slides
        self.last = np.full((len(points), 2), np.nan)

    def solve(
        self,
        cells: np.ndarray,
        under: np.ndarray,
        pose: np.ndarray,
        twist: np.ndarray,
        shape: ParcelShape,
        rigid: np.ndarray,
    ) -> tuple[np.ndarray, float, float]:
        """Velocities (m, 2) of one parcel's `cells` (`under`: beneath its footprint), the residual and solve ms."""
        velocity = scale_into(rigid, self.speed_max)
        idx = cells[under]
        if not len(idx):
            return velocity, 0.0, 0.0
        world = twist_to_world(twist, pose[2])
        weights = np.ones(len(idx)) if self.freewheeling is None else (~self.freewheeling[idx]).astype(float)
        dead = None if self.seized is None else self.seized[idx]
        result = self.allocator.allocate(
            self.points[idx],
            pose[:2],
            weights,
            world,
            shape.gyration,
            dead=dead,
            stuck_angle=None if self.stuck is None else self.stuck[idx],
            slides=None if self.slides is None else self.slides[idx],
            previous=self.last[idx],
        )
        velocity[under] = result.velocity
        self.last[cells] = velocity
        return velocity, result.residual, result.solve_ms


def drive_set(
    layout: Layout,
    shapes: list[ParcelShape],
    poses: np.ndarray,
    commands: np.ndarray,
    predicted: list[np.ndarray],
    current_angle: np.ndarray,
    *,
    radius: float,
    margin: float,
    lookahead: bool,
    spin_dead: np.ndarray | None = None,
    fixed_angle: np.ndarray | None = None,
    reach: float = 0.0,
    qp: QpStage | None = None,
    touch: float = 0.0,
) -> DriveSet:
    """Assign rollers to parcels and compute their setpoints, looking only at cells near each parcel.

    A roller under a parcel's current footprint (plus margin) belongs to it; one only under a
    predicted footprint (the MPC horizon) is pre-steered for it. When two parcels claim a roller,
    the current footprint wins over a predicted one, then the nearer parcel centre. Known faults:
    a roller with a dead spin motor (`spin_dead`) is still steered along the field, so a
    free-wheeling one rolls with the parcel, but never asked to spin; a cell with a fixed drive
    direction `fixed_angle` (its kind's, or a stuck steering's; NaN where it steers) spins at the part
    of the field along its direction.
    With `reach` > 0 the cells within that distance of a current footprint come back too (`reach`), and
    with `touch` > 0 (at most `reach`) those within that distance, per parcel (`touching`, `touched_by`).
    With a `qp` stage the surface velocities of the rollers under each footprint are its solution
    instead of the rigid field (the steering and spin of every roller then follow from them alike).
    """
    claims = []  # per parcel: (cells, priority, distance, owner)
    reached = []
    under = []  # per parcel: the cells beneath its footprint (qp)
    touching = []  # per parcel: the cells within `touch` of its footprint
    bearing = []  # per parcel: which of those have their centres beneath it
    grown = np.array([margin, reach, touch, 0.0])  # the footprint's margins, one projection for all
    for j, (shape, pose) in enumerate(zip(shapes, poses, strict=True)):
        horizon = predicted[j][1:] if lookahead else np.zeros((0, 3))
        x0, y0, x1, y1 = _bounds(arg(pose), arg(horizon), float(shape.radius + max(margin, reach)))
        cells = layout.cells_near((x0, y0), (x1, y1))
        normals, offsets = shape.halfplanes
        masks, dist = np.empty((5, len(cells)), dtype=np.bool_), np.empty(len(cells))
        _claim(
            arg(layout.centers[cells]),
            arg(poses[j : j + 1]),
            arg(horizon),
            arg(normals),
            arg(offsets),
            grown,
            masks,
            dist,
        )
        now, near, touched, beneath, keep = masks
        if touch > 0.0:
            touching.append(cells[touched])
            bearing.append(beneath[touched])
        if reach > 0.0 or touch > 0.0:  # touch without reach: the cells beneath, as before
            reached.append(cells[near])
        claims.append((cells[keep], (~now[keep]).astype(int), dist[keep], np.full(int(keep.sum()), j)))
        if qp is not None:
            under.append(cells[beneath])
    if len(claims) == 1:  # one parcel: its cells are sorted and unique already
        cells, owner = claims[0][0], claims[0][3]
    else:
        cells, priority, dist, owner = (np.concatenate(parts) for parts in zip(*claims, strict=True))
        order = np.lexsort((dist, priority, cells))  # by cell, then current-before-predicted, then nearer
        cells, owner = cells[order], owner[order]
        _, first = np.unique(cells, return_index=True)
        cells, owner = cells[first], owner[first]
    velocity = rigid_field(layout.centers[cells], poses, commands, owner)  # every parcel's at once
    residual, solve_ms = np.zeros(len(shapes)), 0.0
    if qp is not None:  # the QP's solution replaces the field under each footprint
        for j in range(len(shapes)):
            mine = owner == j
            beneath = np.isin(cells[mine], under[j], assume_unique=True)
            velocity[mine], residual[j], ms = qp.solve(
                cells[mine], beneath, poses[j], commands[j], shapes[j], velocity[mine]
            )
            solve_ms += ms
    angle, spin = roller_setpoints(velocity, current_angle[cells], radius)
    if spin_dead is not None:
        spin[spin_dead[cells]] = 0.0
    if fixed_angle is not None:
        fixed = fixed_angle[cells]
        stuck = ~np.isnan(fixed)
        angle[stuck] = fixed[stuck]
        spin[stuck] = (velocity[stuck, 0] * np.cos(fixed[stuck]) + velocity[stuck, 1] * np.sin(fixed[stuck])) / radius
    near = (reached[0] if len(reached) == 1 else np.unique(np.concatenate(reached))) if reached else np.zeros(0, int)
    extra = {}
    if touching:
        counts = [len(c) for c in touching]
        extra = {
            "touching": np.concatenate(touching),
            "touched_by": np.repeat(np.arange(len(touching)), counts),
            "bearing": np.concatenate(bearing),
        }
    return DriveSet(
        cells=cells,
        owner=owner,
        angle=angle,
        spin=spin,
        reach=near,
        residual=residual if qp is not None else None,
        solve_ms=solve_ms,
        **extra,
    )


@dataclass(frozen=True)
class RollerAllocation:
    """The IK stage of a contact plant: the layout, the parcels' shapes, the drive margins, what cells can do.

    Called once per control step with the parcels' poses, their commands and the MPC horizons
    (the lookahead), it returns the rollers to drive and their setpoints.
    """

    layout: Layout
    shapes: tuple[ParcelShape, ...]
    radius: float
    margin: float
    lookahead: bool
    spin_dead: np.ndarray | None = None
    fixed_angle: np.ndarray | None = None  # (n,) drive direction of cells that cannot steer (NaN: steers)
    reach: float = 0.0  # also report the cells this close to a current footprint (pooled rollers)
    touch: float = 0.0  # and those this close, per parcel (the surface plant's loads; at most `reach`)
    qp: QpStage | None = None  # conveyor.allocation = "qp"

    @classmethod
    def of(
        cls,
        layout: Layout,
        shapes: tuple[ParcelShape, ...],
        faults: RollerFaults,
        drives: Drives,
        *,
        margin: float,
        lookahead: bool,
        reach: float = 0.0,
        method: str = "rigid",
        speed_max: float = 0.0,
        touch: float = 0.0,
    ) -> RollerAllocation:
        """The stage for a layout of cells that deliver `drives`; it knows the faults only when told (`faults.known`).

        `method` = "qp" solves for the surface velocities (within `speed_max` [m/s], 0: none).
        """
        stuck = ~np.isnan(faults.stuck_angle)
        fixed = drives.direction.copy()
        if faults.known:
            fixed[stuck] = faults.stuck_angle[stuck]  # a stuck steering drives along its angle only
        fixed_angle = fixed if (~np.isnan(fixed)).any() else None
        qp = None
        if method == "qp":
            dead = faults.dead if faults.known and faults.dead.any() else None
            seized = dead if faults.dead_mode == "stuck" else None
            qp = QpStage(
                layout.centers,
                speed_max=speed_max or np.inf,
                seized=seized,
                freewheeling=dead if seized is None else None,
                stuck=fixed_angle,
                slides=drives.slides,
            )
        return cls(
            layout,
            shapes,
            drives.radius,
            margin,
            lookahead,
            spin_dead=faults.dead if faults.known and faults.dead.any() else None,
            fixed_angle=fixed_angle,
            reach=reach,
            qp=qp,
            touch=min(touch, reach),
        )

    def __call__(
        self, poses: np.ndarray, commands: np.ndarray, predicted: list[np.ndarray], current_angle: np.ndarray
    ) -> DriveSet:
        """Rollers and setpoints for parcels at `poses` (N, 3) under twist `commands` (N, 3)."""
        return drive_set(
            self.layout,
            list(self.shapes),
            poses,
            commands,
            predicted,
            current_angle,
            radius=self.radius,
            margin=self.margin,
            lookahead=self.lookahead,
            spin_dead=self.spin_dead,
            fixed_angle=self.fixed_angle,
            reach=self.reach,
            qp=self.qp,
            touch=self.touch,
        )
