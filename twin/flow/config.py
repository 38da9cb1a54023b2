"""The `[flow]` table: a stream of parcels (arrivals, sizes, the task) instead of [parcel] and [reference].

Checks that need only the table are here; those that need the section's size (sizes that fit,
exits on an edge) are `check_on_section`, called by the scenario, which knows the conveyor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from twin.errors import ScenarioError
from twin.fields import Checked, key, spec

TASKS = ("none", "singulate", "sort")
ENTRIES = ("queue", "footprint")  # flow.entry: how the coordinator admits parcels across the infeed
EDGES = ("west", "east", "south", "north")
EDGE_TOLERANCE = 1e-6  # how far [m] an exit or outlet may lie from its edge line
MAX_WEIGHT = 1e6  # largest flow.weights entry: a hundred of them still sum (and normalise) to finite numbers
_TASK_KEYS = {"singulate": {"outlet", "gap"}, "sort": {"exits", "route"}}


@dataclass(frozen=True)
class FlowConfig(Checked):
    """Parcels arriving at `rate` across the `infeed` edge, singulated into one outlet or sorted to exits."""

    SECTION = "flow"
    task: str = spec(
        "none", choices=TASKS, doc="singulate: one outlet lane at a gap; sort: each parcel to its exit; none: no flow"
    )
    rate: float = spec(2400.0, lo=0.0, lo_open=True, hi=1e5, doc="arrival rate [parcels/hour]")
    arrival: str = spec("poisson", choices=("poisson", "periodic"), doc="random (Poisson) or evenly spaced arrivals")
    duration: float = spec(30.0, lo=0.0, lo_open=True, hi=1e5, doc="time over which parcels arrive [s]")
    drain: float = spec(
        20.0, lo=0.0, hi=1e5, doc="the run ends when the surface is empty, or this long after the last arrival [s]"
    )
    infeed: str | tuple[float, ...] = spec(
        "west",
        choices=EDGES,
        length=2,
        lo=-1e4,
        hi=1e4,
        doc="the edge parcels enter across (they move away from it), or on conveyor.outline a point [x, y] on one "
        "of its edges [m]: they enter across that edge, their lateral offsets about that point",
    )
    lateral_spread: float = spec(
        0.4, lo=0.0, hi=1e3, doc="entry offsets along the infeed edge, uniform over this width about its middle [m]"
    )
    heading_spread: float = spec(
        20.0, lo=0.0, hi=180.0, doc="entry headings, uniform over this range about the flow direction [deg]"
    )
    speed: float = spec(0.6, lo=0.0, lo_open=True, hi=10.0, doc="entry, transport and exit speed [m/s]")
    sizes: tuple[tuple[float, ...], ...] = spec(
        ((0.3, 0.2, 0.15),),
        item_length=3,
        lo=1e-3,
        hi=100.0,
        min_length=1,
        max_length=100,
        doc="box sizes [[l, w, h], ...] [m] (l along the parcel's heading)",
    )
    weights: tuple[float, ...] = spec(
        (), lo=0.0, max_length=100, doc="relative frequency of each size; empty: all sizes alike"
    )
    mass: tuple[float, ...] = spec((1.0, 5.0), length=2, lo=1e-3, hi=1e4, doc="masses, uniform in [lo, hi] [kg]")
    friction: tuple[float, ...] = spec(
        (0.5, 0.8), length=2, lo=0.0, lo_open=True, hi=10.0, doc="parcel friction coefficients, uniform in [lo, hi]"
    )
    outlet: tuple[float, ...] = spec(
        (),
        max_length=2,
        lo=-1e4,
        hi=1e4,
        doc="singulate: the outlet lane's point [x, y] on the far edge; empty: its middle",
    )
    gap: float = spec(0.2, lo=0.0, hi=100.0, doc="singulate: target gap between consecutive parcels, edge to edge [m]")
    heading: float = spec(
        0.0, lo=-180.0, hi=180.0, doc="target heading at the exit, from the exit's outward direction [deg]"
    )
    exits: tuple[tuple[float, ...], ...] = spec(
        (), item_length=2, lo=-1e4, hi=1e4, max_length=64, doc="sort: exit points [[x, y], ...] on the edges"
    )
    route: str = spec(
        "round_robin", choices=("random", "size", "round_robin"), doc="sort: which exit each parcel goes to"
    )
    planner: str = spec("reservation", choices=("reservation",), doc="the coordinator's planner")
    coordination: str = spec(
        "plans",
        choices=("plans", "mpc"),
        doc="plans: each parcel's MPC follows its plan alone; mpc: its MPC (lmpc, nmpc) also keeps its predicted "
        "footprint clear of higher-priority neighbours' over the horizon (margin from plant.noise_variance)",
    )
    entry: str = spec(
        "queue",
        choices=ENTRIES,
        doc="queue: a parcel enters a circumcircle spacing behind the one before; footprint: once its footprint "
        "(with the clearance) is clear of every plan, side by side too, a sort's parcels in their exit's lane",
    )
    clearance: float = spec(0.05, lo=0.0, hi=10.0, doc="least planned distance between two footprints [m]")
    replan: float = spec(
        0.05, lo=0.0, lo_open=True, hi=10.0, doc="a parcel this far from its plan is replanned from where it is [m]"
    )
    pool: int = spec(0, lo=0, hi=1000, doc="parcel bodies (slots) kept by the plants; 0: from rate and transit time")

    @property
    def on(self) -> bool:
        """Whether the scenario is a flow (task set)."""
        return self.task != "none"

    @property
    def infeed_edge(self) -> str:
        """The named edge of the rectangle parcels enter across (the infeed is not a point)."""
        assert isinstance(self.infeed, str), "an infeed point lies on conveyor.outline, not on a named edge"
        return self.infeed

    @property
    def largest_radius(self) -> float:
        """Half the largest footprint diagonal of the mix [m]: what turns within a lane, how far a corner reaches."""
        return max(0.5 * math.hypot(l_, w) for l_, w, _ in self.sizes)

    @property
    def size_weights(self) -> tuple[float, ...]:
        """Probabilities of each size (equal when `weights` is empty)."""
        w = self.weights or (1.0,) * len(self.sizes)
        total = sum(w)
        return tuple(x / total for x in w)

    def check(self, where: str) -> None:
        if not self.on:
            changed = [f.name for f in fields(self) if f.name != "task" and getattr(self, f.name) != f.default]
            if changed:
                raise ScenarioError(
                    f"{key(where, 'task')}: missing or 'none' while [flow] sets {', '.join(changed)}; "
                    "allowed: singulate|sort"
                )
            return
        if self.weights and len(self.weights) != len(self.sizes):
            raise ScenarioError(
                f"{key(where, 'weights')}: {len(self.weights)} weights for {len(self.sizes)} sizes; "
                "allowed: one weight per size, or [] for equal weights"
            )
        if self.weights and (sum(self.weights) <= 0.0 or max(self.weights) > MAX_WEIGHT):
            raise ScenarioError(
                f"{key(where, 'weights')} = {list(self.weights)}: allowed: 0 ≤ weight ≤ {MAX_WEIGHT:g}, "
                "summing to > 0 (they are normalised: only their ratios matter)"
            )
        for name in ("mass", "friction"):
            lo, hi = getattr(self, name)
            if lo > hi:
                raise ScenarioError(f"{key(where, name)} = [{lo:g}, {hi:g}]: allowed: [lo, hi] with lo ≤ hi")
        if self.outlet and len(self.outlet) != 2:
            raise ScenarioError(f"{key(where, 'outlet')} = {list(self.outlet)}: allowed: [x, y] or []")
        for task, keys in _TASK_KEYS.items():
            if task == self.task:
                continue
            for name in keys:
                default = next(f.default for f in fields(self) if f.name == name)
                if getattr(self, name) != default:
                    raise ScenarioError(
                        f"{key(where, name)}: has no effect with task = {self.task!r}; allowed: with task = {task!r}"
                    )
        if self.task == "sort" and not self.exits:
            raise ScenarioError(f"{key(where, 'exits')}: missing; task = 'sort' needs at least one exit [[x, y], ...]")

    def check_on_section(self, half: tuple[float, float], pitch: float, where: str = "flow") -> None:
        """Sizes that fit the section (half extents `half` [m]) and its rollers, exits on its edges."""
        if not isinstance(self.infeed, str):
            raise ScenarioError(
                f"{key(where, 'infeed')} = {list(self.infeed)}: a point needs conveyor.outline (the edges it may lie "
                f"on); allowed: one of {'|'.join(EDGES)} on the rows × cols rectangle, or a point with an outline"
            )
        frame = infeed_frame(self.infeed)
        length, width = (2 * half[0], 2 * half[1]) if frame.along_x else (2 * half[1], 2 * half[0])
        if self.lateral_spread > width:
            raise ScenarioError(
                f"{key(where, 'lateral_spread')} = {self.lateral_spread:g}: wider than the {width:g} m infeed edge; "
                f"allowed: ≤ {width:g} m (offsets are then kept so each footprint starts on the surface)"
            )
        self.check_sizes(pitch, where)
        for i, (l_, w, _) in enumerate(self.sizes):
            if max(l_, w) > 0.5 * length or math.hypot(l_, w) > width:
                raise ScenarioError(
                    f"{key(where, 'sizes')}[{i}] = [{l_:g}, {w:g}, ...]: does not fit the {length:g} m × "
                    f"{width:g} m section; allowed: a diagonal ≤ {width:g} m (it turns within the width) and "
                    f"l, w ≤ {length / 2:g} m"
                )
        if self.task == "singulate" and self.outlet:
            edge = edge_of(self.outlet, half)
            if edge != far_edge(self.infeed):
                raise ScenarioError(
                    f"{key(where, 'outlet')} = {list(self.outlet)}: not on the far ({far_edge(self.infeed)}) edge "
                    f"of the ±{half[0]:g} × ±{half[1]:g} m section; allowed: a point on that edge"
                )
        for i, point in enumerate(self.exits):
            edge = edge_of(point, half)
            if edge is None or edge == self.infeed:
                raise ScenarioError(
                    f"{key(where, 'exits')}[{i}] = {list(point)}: not on an edge of the ±{half[0]:g} × ±{half[1]:g} m "
                    f"section other than the infeed ({self.infeed}); allowed: x = ±{half[0]:g} or y = ±{half[1]:g}"
                )
            if point in self.exits[:i]:
                raise ScenarioError(
                    f"{key(where, 'exits')}[{i}] = {list(point)}: the same point as exits[{self.exits.index(point)}]; "
                    "allowed: distinct exits"
                )
        # a lane at an edge's end would carry footprints over the side edge: keep half the widest parcel clear
        margin = self.largest_radius
        for label, point in self.named_points():
            along = abs(point[1]) if edge_of(point, half) in ("east", "west") else abs(point[0])
            end = half[1] if edge_of(point, half) in ("east", "west") else half[0]
            if along > end - margin + EDGE_TOLERANCE:
                raise ScenarioError(
                    f"{where}.{label} = {list(point)}: within {margin:.3g} m (half the largest parcel's diagonal) "
                    f"of a corner; allowed: at least that far from the edge's ends"
                )

    def check_sizes(self, pitch: float, where: str = "flow") -> None:
        """Every size at least the cell pitch across, or it would fall between the cells."""
        for i, (l_, w, _) in enumerate(self.sizes):
            if min(l_, w) < pitch:
                raise ScenarioError(
                    f"{key(where, 'sizes')}[{i}] = [{l_:g}, {w:g}, ...]: narrower than the {pitch:g} m roller "
                    f"pitch, it would fall between the rollers; allowed: l, w ≥ conveyor.pitch"
                )

    def named_points(self) -> list[tuple[str, tuple[float, ...]]]:
        """The exits (or the outlet) the table gives, with the key that names each."""
        named = [("outlet", self.outlet)] if self.task == "singulate" and self.outlet else []
        return named + [(f"exits[{i}]", p) for i, p in enumerate(self.exits)]


@dataclass(frozen=True)
class InfeedFrame:
    """The flow frame: x along the flow (away from the infeed edge), y to its left; `angle` is its x in the world."""

    angle: float

    @property
    def along_x(self) -> bool:
        """Whether the flow runs along the world's x axis (west or east infeed)."""
        return abs(math.sin(self.angle)) < 0.5


_ANGLES = {"west": 0.0, "east": math.pi, "south": 0.5 * math.pi, "north": -0.5 * math.pi}
_OPPOSITE = {"west": "east", "east": "west", "south": "north", "north": "south"}


def infeed_frame(infeed: str) -> InfeedFrame:
    return InfeedFrame(_ANGLES[infeed])


def far_edge(infeed: str) -> str:
    return _OPPOSITE[infeed]


def edge_of(point: tuple[float, ...], half: tuple[float, float]) -> str | None:
    """The edge `point` [x, y] lies on (within EDGE_TOLERANCE and inside its span), or None."""
    x, y = point
    hx, hy = half
    if abs(y) <= hy + EDGE_TOLERANCE:
        if abs(x - hx) <= EDGE_TOLERANCE:
            return "east"
        if abs(x + hx) <= EDGE_TOLERANCE:
            return "west"
    if abs(x) <= hx + EDGE_TOLERANCE:
        if abs(y - hy) <= EDGE_TOLERANCE:
            return "north"
        if abs(y + hy) <= EDGE_TOLERANCE:
            return "south"
    return None
