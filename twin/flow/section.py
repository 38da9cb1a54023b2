"""The section a flow crosses, seen in the flow frame: its extent, the infeed edge and the exits.

The flow frame has x along the flow (away from the infeed edge) and y to its left, centred on the
surface; planning happens there, so every infeed edge is the same problem turned.

On a surface of its own outline (`conveyor.outline`) the infeed and the exits are points on the
outline's edges: the flow frame's x is the infeed edge's inward normal, and every exit leaves along
its edge's outward normal. The edges they lie on are open (parcels cross them from and onto the
neighbouring conveyors): `walls` is the outline with a chute beyond each open edge, the polygon the
coordinator keeps every footprint inside (with the clearance) and `outline_clearance_min` measures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.conveyor.outline import edge_at, outline_vertices, outward_normals, signed_area
from twin.errors import ScenarioError
from twin.fields import key
from twin.flow.config import EDGE_TOLERANCE, FlowConfig, edge_of, far_edge, infeed_frame

EDGE_NORMALS = {"east": (1.0, 0.0), "west": (-1.0, 0.0), "north": (0.0, 1.0), "south": (0.0, -1.0)}  # outward


@dataclass(frozen=True)
class Exit:
    """An exit in the flow frame: its point on the edge, the edge's outward unit normal, the exit heading [rad]."""

    point: np.ndarray  # (2,)
    normal: np.ndarray  # (2,)
    heading: float
    edge: str  # the world edge it lies on

    @property
    def line(self) -> float:
        """The edge's offset along the normal: a point p is past the edge when normal · p > line."""
        return float(self.normal @ self.point)


@dataclass(frozen=True)
class Infeed:
    """Where parcels enter, in the flow frame: the infeed edge's line x [m], the middle of the entries, its span.

    An entry's footprint starts just past the line, its lateral offset about `y` kept `margin` [m]
    inside the span [lo, hi].
    """

    x: float
    y: float
    lo: float
    hi: float
    margin: float


@dataclass(frozen=True)
class Crossings:
    """The edge lines a parcel leaves across (world frame): names, outward normals (e, 2), offsets (e,).

    `segments` (e, 2, 2): on an outline an edge is crossed only where its centre passes between the
    segment's ends (a line through the interior is no edge there); None: the rectangle's whole lines.
    """

    names: tuple[str, ...]
    normals: np.ndarray
    lines: np.ndarray
    segments: np.ndarray | None = None


@dataclass(frozen=True)
class Section:
    """The surface in the flow frame (half extents `half` [m]) and the world angle of the flow frame's x."""

    angle: float
    half: np.ndarray  # (2,) half length along the flow, half width (an outline: of its box about the origin)
    world_half: np.ndarray  # (2,) the surface's half extents in the world
    exits: tuple[Exit, ...]
    infeed: Infeed | None = None  # None only while the section is being made
    area: float = 0.0  # [m²]
    transit: float = 0.0  # the way from the infeed to the farthest exit, for slot and work estimates [m]
    walls: np.ndarray | None = None  # (w, 2) world: an outline with chutes beyond its open edges; None: rectangle
    crossings: Crossings | None = None
    openings: np.ndarray | None = None  # (k, 2, 2) world: an outline's open edges (infeed, exits), counter-clockwise

    @property
    def flow_walls(self) -> np.ndarray | None:
        """`walls` in the flow frame, where paths are planned (None on the rectangle)."""
        return None if self.walls is None else self.to_flow(self.walls)

    @property
    def entry(self) -> Infeed:
        assert self.infeed is not None, "a section made by Section.of has its infeed"
        return self.infeed

    def lane_offset(self, exit_: int, lateral: float, spread: float) -> float:
        """The entry offset [m] (about the infeed's middle) of a parcel for exit `exit_` in its exit's lane.

        flow.entry = "footprint": the infeed's span is cut into one lane per exit, side by side in the
        order the exits lie across the flow (an exit on a side edge that comes first further out), so
        parcels for different exits run in parallel and do not cross; the arrival's own offset
        `lateral` (within ±`spread`/2) is kept, shrunk to its lane's width.
        """
        infeed, n = self.entry, len(self.exits)
        if n == 1:
            return lateral
        order = sorted(range(n), key=lambda i: self._lane_key(self.exits[i]))
        lo, hi = infeed.lo + infeed.margin, infeed.hi - infeed.margin
        width = (hi - lo) / n
        centre = lo + (order.index(exit_) + 0.5) * width
        shrink = width / spread if spread > 0 else 0.0
        return centre - infeed.y + min(shrink, 1.0) * lateral

    @staticmethod
    def _lane_key(ex: Exit) -> tuple[float, float]:
        """Where an exit's lane lies across the flow: by its lateral place; on one side, the first exit outermost."""
        y, x = float(ex.point[1]), float(ex.point[0])
        side = float(np.sign(round(ex.normal[1], 9)))
        return (y, side * x)

    @classmethod
    def of(cls, cfg: FlowConfig, world_half: np.ndarray, outline: np.ndarray | None = None) -> Section:
        """The section of `cfg` on the rectangle ±`world_half` [m], or on `outline` (v, 2) when one is given."""
        if outline is not None:
            return _on_outline(cfg, np.asarray(world_half, dtype=float), outline)
        frame = infeed_frame(cfg.infeed_edge)
        half = np.array(world_half if frame.along_x else world_half[::-1], dtype=float)
        world_half = np.asarray(world_half, dtype=float)
        if cfg.task == "sort":
            points = [np.array(p, dtype=float) for p in cfg.exits]
        else:
            far = np.array(EDGE_NORMALS[far_edge(cfg.infeed_edge)]) * world_half
            points = [np.array(cfg.outlet, dtype=float) if cfg.outlet else far]
        section = cls(frame.angle, half, world_half, ())
        exits = []
        for p in points:
            edge = edge_of(tuple(p), tuple(world_half)) or far_edge(cfg.infeed_edge)
            normal = section.vector_to_flow(np.array(EDGE_NORMALS[edge]))
            exits.append(
                Exit(section.to_flow(p), normal, math.atan2(normal[1], normal[0]) + math.radians(cfg.heading), edge)
            )
        infeed = Infeed(-half[0], 0.0, -half[1], half[1], 0.01)
        lines = np.array([world_half[0], world_half[0], world_half[1], world_half[1]])
        crossings = Crossings(tuple(EDGE_NORMALS), np.array(list(EDGE_NORMALS.values())), lines)
        area, transit = 4.0 * half[0] * half[1], 2.0 * half[0]
        return cls(frame.angle, half, world_half, tuple(exits), infeed, area, transit, None, crossings)

    def _rot(self, angle: float) -> np.ndarray:
        c, s = math.cos(angle), math.sin(angle)
        return np.array([[c, -s], [s, c]])

    def to_flow(self, xy: np.ndarray) -> np.ndarray:
        """World points (…, 2) in the flow frame."""
        return np.asarray(xy) @ self._rot(self.angle)

    def vector_to_flow(self, v: np.ndarray) -> np.ndarray:
        return np.asarray(v) @ self._rot(self.angle)

    def to_world(self, xy: np.ndarray) -> np.ndarray:
        """Flow-frame points (…, 2) in the world."""
        return np.asarray(xy) @ self._rot(self.angle).T

    def poses_to_world(self, poses: np.ndarray) -> np.ndarray:
        """Flow-frame poses (…, 3) in the world (θ turned by the frame's angle)."""
        out = np.array(poses, dtype=float)
        out[..., :2] = self.to_world(out[..., :2])
        out[..., 2] += self.angle
        return out

    def poses_to_flow(self, poses: np.ndarray) -> np.ndarray:
        out = np.array(poses, dtype=float)
        out[..., :2] = self.to_flow(out[..., :2])
        out[..., 2] -= self.angle
        return out

    def nearest_exit(self, edge: str, point_world: np.ndarray) -> int:
        """The exit on `edge` nearest to `point_world` (2,), or −1 when the edge has none."""
        best, where = -1, math.inf
        p = self.to_flow(point_world)
        for i, ex in enumerate(self.exits):
            if ex.edge == edge and (d := float(np.linalg.norm(ex.point - p))) < where:
                best, where = i, d
        return best


CHUTE_RUN = 0.4  # how far a chute reaches past the largest parcel's diagonal beyond an open edge [m]


def _outward(outline: np.ndarray, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edge i's ends and its outward unit normal."""
    return outline[i], outline[(i + 1) % len(outline)], outward_normals(outline)[i]


def _on_outline(cfg: FlowConfig, world_half: np.ndarray, outline: np.ndarray) -> Section:
    """The section on an outline: infeed and exits are points on its edges (see the module's doc)."""
    where = "flow"
    if isinstance(cfg.infeed, str):
        raise ScenarioError(
            f"{key(where, 'infeed')} = {cfg.infeed!r}: on conveyor.outline the infeed is a point; "
            "allowed: [x, y] on one of the outline's edges"
        )
    p_in = np.array(cfg.infeed, dtype=float)
    i_in = edge_at(outline, p_in, EDGE_TOLERANCE)
    if i_in is None:
        raise ScenarioError(
            f"{key(where, 'infeed')} = {list(cfg.infeed)}: not on an edge of conveyor.outline; "
            "allowed: a point on one of its edges"
        )
    a, b, n_in = _outward(outline, i_in)
    angle = math.atan2(-n_in[1], -n_in[0])  # the flow runs inward across the infeed edge
    section = Section(angle, np.zeros(2), world_half, ())
    if cfg.task == "singulate" and not cfg.outlet:
        raise ScenarioError(
            f"{key(where, 'outlet')}: missing; on conveyor.outline the outlet is a point [x, y] on one of its edges "
            "(there is no far edge)"
        )
    margin = cfg.largest_radius
    exits, open_edges = [], {i_in}
    for label, point in cfg.named_points():
        p = np.array(point, dtype=float)
        i = edge_at(outline, p, EDGE_TOLERANCE)
        if i is None or i == i_in:
            raise ScenarioError(
                f"{where}.{label} = {list(point)}: not on an edge of conveyor.outline other than the infeed's (edge "
                f"{i_in}, {a.tolist()} → {b.tolist()}); allowed: a point on another of its edges"
            )
        ea, eb, normal = _outward(outline, i)
        ends = min(float(np.hypot(*(p - ea))), float(np.hypot(*(p - eb))))
        if ends < margin - EDGE_TOLERANCE:
            raise ScenarioError(
                f"{where}.{label} = {list(point)}: within {margin:.3g} m (half the largest parcel's diagonal) of "
                f"an end of its edge ({ea.tolist()} → {eb.tolist()}); allowed: at least that far from the edge's ends"
            )
        open_edges.add(i)
        n_flow = section.vector_to_flow(normal)
        heading = math.atan2(n_flow[1], n_flow[0]) + math.radians(cfg.heading)
        exits.append(Exit(section.to_flow(p), n_flow, heading, f"edge{i}"))
    if cfg.task == "sort":
        for i, q in enumerate(cfg.exits):
            if q in cfg.exits[:i]:
                raise ScenarioError(
                    f"{key(where, 'exits')}[{i}] = {list(q)}: the same point as exits[{cfg.exits.index(q)}]; "
                    "allowed: distinct exits"
                )
    width = float(np.hypot(*(b - a)))
    if cfg.lateral_spread > width:
        raise ScenarioError(
            f"{key(where, 'lateral_spread')} = {cfg.lateral_spread:g}: wider than the {width:g} m infeed edge; "
            f"allowed: ≤ {width:g} m (offsets are then kept so each footprint starts on the surface)"
        )
    for i, (l_, w, _) in enumerate(cfg.sizes):
        if math.hypot(l_, w) + 2.0 * cfg.clearance > width:
            raise ScenarioError(
                f"{key(where, 'sizes')}[{i}] = [{l_:g}, {w:g}, ...]: does not fit the {width:g} m infeed edge; "
                f"allowed: a diagonal ≤ {width - 2.0 * cfg.clearance:g} m (the edge less flow.clearance each side)"
            )
    ends_in = section.to_flow(np.array([a, b]))
    infeed_x = float(section.to_flow(p_in)[0])
    infeed = Infeed(
        infeed_x,
        float(section.to_flow(p_in)[1]),
        float(ends_in[:, 1].min()),
        float(ends_in[:, 1].max()),
        max(0.01, cfg.clearance),
    )
    walls = _with_chutes(outline, sorted(open_edges), 2.0 * margin + CHUTE_RUN)
    flow_outline = section.to_flow(outline)
    half = np.max(np.abs(flow_outline), axis=0)
    transit = max(float(np.sum(np.abs(ex.point - section.to_flow(p_in)))) for ex in exits)
    n = len(outline)
    normals = outward_normals(outline)
    lines = np.einsum("ij,ij->i", normals, outline)
    segments = np.stack([outline, np.roll(outline, -1, axis=0)], axis=1)
    crossings = Crossings(tuple(f"edge{i}" for i in range(n)), normals, lines, segments)
    openings = np.array([[outline[i], outline[(i + 1) % n]] for i in sorted(open_edges)])
    return Section(
        angle, half, world_half, tuple(exits), infeed, signed_area(outline), transit, walls, crossings, openings
    )


def _with_chutes(outline: np.ndarray, open_edges: list[int], run: float) -> np.ndarray:
    """The outline with a chute `run` [m] long beyond each open edge: the edge's ends pushed out along its normal.

    The chutes stand for the neighbouring conveyors a flow enters from and leaves onto; a chute that
    would cross the outline is refused (one line, naming the key).
    """
    out = []
    for i in range(len(outline)):
        out.append(outline[i])
        if i in open_edges:
            a, b, normal = _outward(outline, i)
            out += [a + run * normal, b + run * normal]
    try:
        return outline_vertices(np.array(out).tolist(), "flow")
    except ScenarioError:
        raise ScenarioError(
            f"flow.infeed, flow.exits: the {run:.3g} m run beyond an open edge (the neighbouring conveyor) would cross "
            "conveyor.outline; allowed: infeed and exits on edges with free space beyond them"
        ) from None
