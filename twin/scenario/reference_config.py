"""The `[reference]` table: which path a parcel follows, and only the keys its kind reads."""

from __future__ import annotations

import math
from dataclasses import dataclass

from twin.errors import ScenarioError
from twin.fields import Checked, key, spec
from twin.registry import REFERENCES
from twin.scenario.limits import MAX_STEPS, SPAN

# the reference keys each kind reads; a key given for a kind that ignores it is refused (it would do nothing)
_HEADING_KEYS = {"heading", "theta"}
REFERENCE_KEYS = {
    "figure8": {"kind", "points", "center", "size", "laps"} | _HEADING_KEYS,
    "circle": {"kind", "points", "center", "size", "laps"} | _HEADING_KEYS,
    "lane_change": {"kind", "points", "center", "size", "shifts"} | _HEADING_KEYS,
    "route": {"kind", "points", "center", "size", "turn_radius", "waypoints"} | _HEADING_KEYS,
    "csv": {"kind", "path"} | _HEADING_KEYS,
}
HEADINGS = ("auto", "tangent", "fixed", "csv")


@dataclass(frozen=True)
class ReferenceConfig(Checked):
    """Which path the parcel must follow; shapes are scaled into `size` around `center` [m]."""

    SECTION = "reference"
    kind: str = spec("figure8", choices=REFERENCES.names, doc="reference shape")
    points: int = spec(800, lo=2, hi=MAX_STEPS, doc="run length in control steps (csv: the file's time span sets it)")
    path: str = spec("", doc="CSV file with header t,x,y[,theta] (kind = csv)")
    center: tuple[float, ...] = spec((0.0, 0.0), length=2, lo=-SPAN, hi=SPAN, doc="shape centre [m]")
    size: tuple[float, ...] = spec(
        (20.0, 10.0), length=2, lo=0.0, lo_open=True, hi=SPAN, doc="shape extent (width, height) [m]"
    )
    laps: float = spec(1.0, lo=0.0, lo_open=True, hi=100.0, doc="laps of figure8/circle over the run")
    shifts: int = spec(1, lo=1, hi=1000, doc="lane_change: lateral shifts of size[1] along the run")
    heading: str = spec(
        "auto",
        choices=HEADINGS,
        doc="tangent: along the path; fixed: theta; csv: the file's theta column; auto: csv's column if any, "
        "fixed for lane_change, else tangent",
    )
    theta: float = spec(0.0, lo=-1e3, hi=1e3, doc="the constant heading for heading = fixed [rad]")
    turn_radius: float = spec(2.0, lo=0.0, lo_open=True, hi=SPAN, doc="route fillet radius [m]")
    waypoints: tuple[tuple[float, ...], ...] = spec(
        (),
        item_length=2,
        lo=-SPAN,
        hi=SPAN,
        max_length=10_000,
        doc="route corners [[x, y], ...]; empty: a U route filling size",
    )

    @property
    def fixed_heading(self) -> bool:
        """Whether the heading is the constant `theta` (heading = fixed, or auto on a lane change)."""
        return self.heading == "fixed" or (self.heading == "auto" and self.kind == "lane_change")

    def check(self, where: str) -> None:
        if self.theta != 0.0 and not self.fixed_heading:
            raise ScenarioError(
                f"{key(where, 'theta')} = {self.theta:g}: has no effect with heading = {self.heading!r} "
                f"on kind = {self.kind!r}; allowed: with heading = 'fixed'"
            )
        if self.kind == "lane_change" and self.points < 5 * (2 * self.shifts + 1):
            raise ScenarioError(
                f"{key(where, 'points')} = {self.points}: too few for {self.shifts} shift(s); "
                f"allowed: at least 5 points per straight and shift, ≥ {5 * (2 * self.shifts + 1)}"
            )
        if self.heading == "csv" and self.kind != "csv":
            raise ScenarioError(
                f"{key(where, 'heading')} = 'csv': kind = {self.kind!r} has no theta column; "
                "allowed: csv only with kind = csv (tangent, fixed or auto otherwise)"
            )
        if self.kind == "csv" and not self.path:
            raise ScenarioError(f"{key(where, 'path')}: missing; kind = csv needs a CSV file with header t,x,y[,theta]")
        if self.waypoints and len(self.waypoints) < 2:
            raise ScenarioError(
                f"{key(where, 'waypoints')}: {len(self.waypoints)} point(s); allowed: at least 2 [[x, y], ...]"
            )
        for i in range(1, len(self.waypoints)):
            if math.dist(self.waypoints[i - 1], self.waypoints[i]) < 1e-9:
                raise ScenarioError(
                    f"{key(where, 'waypoints')}[{i}] = {list(self.waypoints[i])}: repeats the point before it; "
                    "allowed: consecutive waypoints that differ"
                )
